#!/usr/bin/env python3
"""Export a drillcosim scenario as an SSP 1.0 package and run it with fmpy's SSP master.

    .venv/bin/python scripts/ssp.py SCENARIO.toml --ssp OUT.ssp --out OUT.csv

The package holds `SystemStructure.ssd` (one ssd:Component per FMU instance with its
connectors, the connections, a LinearTransformation where the scenario has a gain/offset, and
per component an ssd:ParameterBinding to `resources/<instance>.ssv`, an SSV parameter set with
the scenario's start values under the FMU's variable names) and the FMUs in `resources/`.

fmpy 0.3.32's SSP master (`fmpy.ssp.simulation.simulate_ssp`), as read from its source, is a
different algorithm from drillcosim's (scenarios/README.md); this script runs it unchanged:

* Initialisation: per component instantiate, fmi2SetupExperiment(start, no stop time), the
  parameter set, fmi2EnterInitializationMode and fmi2ExitInitializationMode straight away.
  There is no initial propagation: connected inputs keep their start values through
  initialisation, and every connector value starts at 0.0, so the **first step runs with all
  connected inputs = 0.0** (not the sources' initial outputs); the second step uses the outputs
  at t_1. After that it is plain Jacobi with zoh.
* Stepping: per component in declaration order: set its input connectors from the connector
  values, fmi2DoStep(t, h), read its output connectors; the connections are applied only after
  every component stepped (Jacobi). No foh (no fmi2SetRealInputDerivatives), no Gauss-Seidel,
  no iteration; `algorithm`, `extrapolation` and `iterations` of the scenario have no effect.
* Time: a running sum `time += step`, loop `while time < stop` (so there can be one step more
  or less than round((stop-start)/step)); each row is stamped with the time at the *start* of
  the step although it holds the values after it.
* The ParameterBindings in the SSD are parsed but not applied by simulate_ssp: parameters are
  applied only from its `parameter_set` argument, with names `<component>.<variable>` matched
  by string prefix. This script reads the package's own bindings back with fmpy's `read_ssd`
  and passes them as that argument. (Booleans are applied as `value != 0.0` on the string, so
  they would all be true: refused here; instance names that are a prefix of another are
  refused too.)
* Connection transformations (gain, offset) are parsed but not applied: a scenario with a gain
  other than 1 or an offset other than 0 is refused for the run (the .ssp is still written).

The CSV has the same format as `drillcosim run` (header `time [s]`, `instance.variable [unit]`,
repr(float) values), with these differences: no row at the start time (fmpy records only after
steps), rows stamped t_{k+1} = start + (k+1)*step (the time their values belong to) for the
first round((stop-start)/step) steps fmpy made, every `every`-th step plus the last; only
outputs and connected inputs can be recorded (fmpy records connectors), and a recorded input
shows the value of its source *after* the step (what the next step will use).
"""
from __future__ import annotations

import argparse
import csv
import pathlib
import sys
import zipfile
from xml.sax.saxutils import quoteattr

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from pymaster import Scenario, ScenarioError, Variable, load_scenario  # noqa: E402

NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


def _type_element(prefix: str, var: Variable) -> str:
    unit = f" unit={quoteattr(var.unit)}" if var.unit and var.type == "Real" else ""
    return f"<{prefix}:{var.type}{unit}/>"


def _connectors(sc: Scenario) -> list[list[tuple[Variable, str]]]:
    """Connectors of each instance: connected inputs, connected and recorded outputs."""
    per: list[dict[int, tuple[Variable, str]]] = [{} for _ in sc.instances]
    for c in sc.connections:
        per[c.src].setdefault(c.src_var.vr, (c.src_var, "output"))
        per[c.dst].setdefault(c.dst_var.vr, (c.dst_var, "input"))
    for i, v in sc.recorded:
        if v.causality == "output":
            per[i].setdefault(v.vr, (v, "output"))
    return [list(d.values()) for d in per]


def _ssv(name: str, starts: list[tuple[Variable, object]]) -> str:
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssv:ParameterSet xmlns:ssv="{NS["ssv"]}" version="1.0" name={quoteattr(name)}>',
        "  <ssv:Parameters>",
    ]
    for var, value in starts:
        if var.type == "Real":
            body = f"<ssv:Real value={quoteattr(repr(float(value)))}{' unit=' + quoteattr(var.unit) if var.unit else ''}/>"
        elif var.type in ("Integer", "Enumeration"):
            body = f'<ssv:Integer value="{int(value)}"/>'
        elif var.type == "Boolean":
            body = f'<ssv:Boolean value="{"true" if value else "false"}"/>'
        else:
            body = f"<ssv:String value={quoteattr(str(value))}/>"
        lines.append(f"    <ssv:Parameter name={quoteattr(var.name)}>{body}</ssv:Parameter>")
    lines += ["  </ssv:Parameters>", "</ssv:ParameterSet>", ""]
    return "\n".join(lines)


def _units(sc: Scenario, connectors) -> str:
    used = {v.unit for cs in connectors for v, _ in cs if v.unit and v.type == "Real"}
    used |= {v.unit for s in sc.instances for v, _ in s.starts if v.unit and v.type == "Real"}
    defs = {}
    for s in sc.instances:
        for u in s.model_description.unitDefinitions:
            if u.name in used and u.name not in defs:
                b = u.baseUnit
                attrs = ""
                if b is not None:
                    for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad"):
                        if getattr(b, k):
                            attrs += f' {k}="{getattr(b, k)}"'
                    if b.factor != 1.0:
                        attrs += f' factor="{b.factor!r}"'
                    if b.offset != 0.0:
                        attrs += f' offset="{b.offset!r}"'
                defs[u.name] = f"    <ssc:Unit name={quoteattr(u.name)}><ssc:BaseUnit{attrs}/></ssc:Unit>"
    if not defs:
        return ""
    return "  <ssd:Units>\n" + "\n".join(defs[k] for k in sorted(defs)) + "\n  </ssd:Units>\n"


def system_structure(sc: Scenario) -> str:
    """The SystemStructure.ssd of the scenario."""
    connectors = _connectors(sc)
    name = sc.file.stem
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssd:SystemStructureDescription xmlns:ssc="{NS["ssc"]}" xmlns:ssd="{NS["ssd"]}"'
        f' xmlns:ssv="{NS["ssv"]}" version="1.0" name={quoteattr(name)}>',
        f"  <ssd:System name={quoteattr(name)} description={quoteattr(sc.description)}>",
        "    <ssd:Elements>",
    ]
    for s, cs in zip(sc.instances, connectors):
        out.append(
            f'      <ssd:Component name={quoteattr(s.name)} type="application/x-fmu-sharedlibrary"'
            f' source={quoteattr("resources/" + s.path.name)} implementation="CoSimulation">'
        )
        if cs:
            out.append("        <ssd:Connectors>")
            for v, kind in cs:
                out.append(f"          <ssd:Connector name={quoteattr(v.name)} kind=\"{kind}\">"
                           f"{_type_element('ssc', v)}</ssd:Connector>")
            out.append("        </ssd:Connectors>")
        if s.starts:
            out += [
                "        <ssd:ParameterBindings>",
                f'          <ssd:ParameterBinding type="application/x-ssp-parameter-set"'
                f' source={quoteattr("resources/" + s.name + ".ssv")}/>',
                "        </ssd:ParameterBindings>",
            ]
        out.append("      </ssd:Component>")
    out.append("    </ssd:Elements>")
    if sc.connections:
        out.append("    <ssd:Connections>")
        for c in sc.connections:
            attrs = (f"startElement={quoteattr(sc.instances[c.src].name)} startConnector={quoteattr(c.src_var.name)}"
                     f" endElement={quoteattr(sc.instances[c.dst].name)} endConnector={quoteattr(c.dst_var.name)}")
            if c.gain == 1.0 and c.offset == 0.0:
                out.append(f"      <ssd:Connection {attrs}/>")
            else:
                out.append(f"      <ssd:Connection {attrs}>"
                           f'<ssc:LinearTransformation factor="{c.gain!r}" offset="{c.offset!r}"/>'
                           "</ssd:Connection>")
        out.append("    </ssd:Connections>")
    out.append("  </ssd:System>")
    units = _units(sc, connectors)
    if units:
        out.append(units.rstrip("\n"))
    out.append(f'  <ssd:DefaultExperiment startTime="{sc.start!r}" stopTime="{sc.stop!r}"/>')
    out += ["</ssd:SystemStructureDescription>", ""]
    return "\n".join(out)


def write_ssp(sc: Scenario, path: pathlib.Path) -> None:
    """Write the .ssp (a zip): SystemStructure.ssd, resources/<Model>.fmu, resources/<inst>.ssv."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", system_structure(sc))
        written = set()
        for s in sc.instances:
            if s.path.name not in written:
                prev = next((o for o in sc.instances if o.path.name == s.path.name and o.path != s.path), None)
                if prev is not None:
                    raise ScenarioError(f"{sc.file}: two different FMUs named {s.path.name} ({prev.path}, {s.path})")
                z.write(s.path, "resources/" + s.path.name, compress_type=zipfile.ZIP_STORED)
                written.add(s.path.name)
            if s.starts:
                z.writestr(f"resources/{s.name}.ssv", _ssv(s.name, s.starts))


def _check_runnable(sc: Scenario) -> None:
    """Refuse what fmpy 0.3.32's SSP master would silently get wrong."""
    for c in sc.connections:
        if c.gain != 1.0 or c.offset != 0.0:
            raise ScenarioError(
                f"{sc.file}: connection {c.label} has gain {c.gain} / offset {c.offset}, which fmpy's"
                " SSP master parses but does not apply"
            )
    names = [s.name for s in sc.instances]
    for a in names:
        for b in names:
            if a != b and b.startswith(a):
                raise ScenarioError(
                    f"{sc.file}: instance name '{a}' is a prefix of '{b}': fmpy's SSP master matches"
                    " parameters by name prefix and would apply those of one to the other"
                )
    for s in sc.instances:
        for v, value in s.starts:
            if v.type == "Boolean":
                raise ScenarioError(
                    f"{sc.file}: start value of {s.name}.{v.name}: fmpy's SSP master applies Booleans"
                    " as value != 0.0 on the SSV string, i.e. always true"
                )
            if v.type == "Enumeration":
                raise ScenarioError(f"{sc.file}: start value of {s.name}.{v.name}: Enumerations are not supported here")
    for i, v in sc.recorded:
        connected_input = any(c.dst == i and c.dst_var.vr == v.vr for c in sc.connections)
        if v.causality != "output" and not connected_input:
            raise ScenarioError(
                f"{sc.file}: [output] variable {sc.instances[i].name}.{v.name} ({v.causality}) cannot be"
                " recorded by fmpy's SSP master: it records only connectors (outputs, connected inputs)"
            )


def run_ssp(sc: Scenario, ssp_path: pathlib.Path, out_path: pathlib.Path) -> int:
    """Run the .ssp with fmpy's simulate_ssp and write the CSV; returns the number of steps fmpy made."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd

    _check_runnable(sc)
    ssd = read_ssd(str(ssp_path))  # validates against the SSP 1.0 schema
    params = ParameterSet(name="bindings")
    for comp in find_components(ssd.system):
        for binding in comp.parameterBindings:
            for pset in binding.parameterValues:
                for p in pset.parameters:
                    params.parameters.append(Parameter(name=f"{comp.name}.{p.name}", type=p.type, value=p.value))
    result = simulate_ssp(str(ssp_path), start_time=sc.start, stop_time=sc.stop, step_size=sc.step,
                          parameter_set=params)
    n = sc.steps
    made = len(result)
    if made < n:
        print(f"ssp: warning: fmpy's running-sum time made {made} steps, not {n}", file=sys.stderr)
    columns = [f"{sc.instances[i].name}.{v.name}" for i, v in sc.recorded]
    out_path.parent.mkdir(parents=True, exist_ok=True)
    with open(out_path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(sc.header())
        last = min(made, n)
        for k in range(last):
            if (k + 1) % sc.every == 0 or k + 1 == last:
                row = result[k]
                w.writerow([repr(sc.start + (k + 1) * sc.step)] + [repr(float(row[c])) for c in columns])
    return made


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", type=pathlib.Path, help="scenario TOML file")
    ap.add_argument("--ssp", type=pathlib.Path, required=True, help="the .ssp package to write")
    ap.add_argument("--out", type=pathlib.Path, default=None,
                    help="CSV of fmpy's SSP run (omit to only write the .ssp)")
    args = ap.parse_args(argv)
    try:
        sc = load_scenario(args.scenario)
        write_ssp(sc, args.ssp)
        print(f"ssp: wrote {args.ssp}")
        if args.out is not None:
            made = run_ssp(sc, args.ssp, args.out)
            print(f"ssp: wrote {args.out} (fmpy SSP master: {made} steps, Jacobi, zoh)")
    except ScenarioError as e:
        print(f"ssp: error: {e}", file=sys.stderr)
        return 1
    except Exception as e:  # noqa: BLE001 - fmpy raises plain Exceptions (schema, FMI calls)
        print(f"ssp: error: {args.scenario}: fmpy's SSP master failed: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
