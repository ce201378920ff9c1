#!/usr/bin/env python3
"""Export a drillcosim scenario as an SSP 1.0 package and run it with fmpy's SSP master.

    .venv/bin/python scripts/ssp.py SCENARIO.toml --ssp OUT.ssp --out OUT.csv

The package is written by `drillcosim export` (target/release/drillcosim, or $DRILLCOSIM; see
the SSP section of scenarios/README.md): `SystemStructure.ssd` with one ssd:Component per FMU
instance (connectors: the connected inputs and outputs and the recorded outputs), the
connections (an ssc:LinearTransformation where the scenario has a gain/offset), per component an
ssd:ParameterBinding to `resources/<instance>.ssv` with the scenario's start values, the FMUs
in `resources/`, and the master-only settings as the com.drillcosim.scenario annotation, which
fmpy ignores.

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
import os
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from pymaster import Scenario, ScenarioError, load_scenario  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
DRILLCOSIM = pathlib.Path(os.environ.get("DRILLCOSIM", ROOT / "target" / "release" / "drillcosim"))


def write_ssp(sc: Scenario, path: pathlib.Path) -> None:
    """Write the .ssp with `drillcosim export` (the one SSP writer of the project)."""
    if not DRILLCOSIM.is_file():
        raise ScenarioError(
            f"{DRILLCOSIM} does not exist: build it (cargo build --release -p drillcosim) or set DRILLCOSIM"
        )
    path.parent.mkdir(parents=True, exist_ok=True)
    p = subprocess.run([str(DRILLCOSIM), "export", str(sc.file), "-o", str(path)],
                       capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        raise ScenarioError(f"{sc.file}: drillcosim export failed: {p.stderr.strip()}")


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
