#!/usr/bin/env python3
"""A `drillcosim sweep` on a Dask cluster: one task per parameter point, each running
`drillcosim run` on that point, collected into the same folder layout as `drillcosim sweep`
(`index.csv` + `point_<kkkk>.csv`), so `drillcosim analyze bifurcation DIR` reads it.

    .venv/bin/python scripts/dask_sweep.py SCENARIO --parameter inst.var --from A --to B \
        --count N [--scheduler ADDRESS] [--workers W] [--binary PATH] --out DIR

Without --scheduler a LocalCluster is started (W worker processes, one thread each; default:
the number of cores). With --scheduler (e.g. tcp://10.0.0.5:8786) the tasks go to that
cluster's workers.

What each task does: it gets the scenario as TOML text (FMU paths made absolute, the output
file left to --out), writes it to a temporary folder on the worker, runs
`drillcosim run FILE --out TMP.csv --quiet` there and returns the CSV's bytes and the error (if
the run failed: its stderr; the rows written so far are kept, as `drillcosim sweep` keeps
them). The client writes point_<k>.csv as results arrive and index.csv at the end. So the
workers need the drillcosim binary and the FMUs at the same absolute paths as the client (a
shared file system or an identical install), but no shared output folder.

The parameter point is passed with `drillcosim run --set inst.var=value` when the binary has
that flag, which is the same override path `drillcosim sweep` takes; with an older binary the
value is written into the scenario copy's `[fmus.<inst>.start]` table instead. Both give the
same numbers: the override only replaces one start value.

The points are `drillcosim sweep`'s: from + (to - from) k / (N - 1), the same floating-point
operations, and index.csv prints them as Rust's `{:?}` does, so the folder is byte-identical
to `drillcosim sweep`'s for the same binary and inputs (tests/python/test_dask_sweep.py).

Exit codes as drillcosim: 0 done, 1 some point failed (listed), 2 bad input.
"""

import argparse
import decimal
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time
import tomllib
import xml.etree.ElementTree as ET
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
DEFAULT_BINARY = ROOT / "target" / "release" / "drillcosim"


class BadInput(Exception):
    pass


# ---------------------------------------------------------------- the points, as the master


def linspace(a, b, n):
    """`drillcosim::sweep::linspace`, operation for operation."""
    if n <= 0:
        return []
    if n == 1:
        return [a]
    return [a + (b - a) * float(k) / float(n - 1) for k in range(n)]


def rust_debug_f64(v):
    """Rust's `format!("{:?}", v)` for an f64: the shortest round-trip digits, in plain
    decimal (with `.0` if integral) for 1e-4 <= |v| < 1e16 and 0, else as `<m>e<exp>`."""
    if math.isnan(v):
        return "NaN"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if v == 0.0:
        return "-0.0" if math.copysign(1.0, v) < 0 else "0.0"
    sign = "-" if v < 0 else ""
    _, ds, exp = decimal.Decimal(repr(abs(v))).as_tuple()
    digits = "".join(map(str, ds))
    point = len(digits) + exp  # value = 0.<digits> * 10^point
    digits = digits.rstrip("0")
    if 1e-4 <= abs(v) < 1e16:
        if point <= 0:
            return f"{sign}0.{'0' * -point}{digits}"
        if point >= len(digits):
            return f"{sign}{digits}{'0' * (point - len(digits))}.0"
        return f"{sign}{digits[:point]}.{digits[point:]}"
    mant = digits[0] + ("." + digits[1:] if len(digits) > 1 else "")
    return f"{sign}{mant}e{point - 1}"


# ---------------------------------------------------------------- scenario copies (TOML)

_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k):
    return k if _BARE.match(k) else json.dumps(k)


def _value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)  # round-trips exactly; TOML reads 1e-05
    if isinstance(v, str):
        return json.dumps(v)  # a valid TOML basic string (\" \\ \n \uXXXX escapes)
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + "}"
    raise BadInput(f"cannot write {v!r} ({type(v).__name__}) to TOML")


def _is_table_array(v):
    return isinstance(v, list) and v and all(isinstance(x, dict) for x in v)


def to_toml(doc, prefix=()):
    """Serialises what tomllib read (no dates in scenarios): plain keys first, then tables and
    arrays of tables, in the file's order."""
    lines = []
    for k, v in doc.items():
        if not isinstance(v, dict) and not _is_table_array(v):
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in doc.items():
        path = prefix + (k,)
        name = ".".join(_key(p) for p in path)
        if isinstance(v, dict):
            lines.append(f"\n[{name}]")
            lines.append(to_toml(v, path))
        elif _is_table_array(v):
            for item in v:
                lines.append(f"\n[[{name}]]")
                lines.append(to_toml(item, path))
    return "\n".join(x for x in lines if x != "")


def variable_type(fmu_path, var):
    """(type, causality, initial) of `var` from the FMU's modelDescription.xml."""
    with zipfile.ZipFile(fmu_path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    for sv in root.iter("ScalarVariable"):
        if sv.get("name") == var:
            ty = next((c.tag for c in sv if c.tag in
                       ("Real", "Integer", "Boolean", "String", "Enumeration")), None)
            return ty, sv.get("causality", "local"), sv.get("initial")
    return None


def prepare(scenario, parameter):
    """The scenario as a dict with absolute FMU paths and no output file, and the parameter's
    FMI type; BadInput with the master's kind of message if the parameter cannot be set."""
    scenario = pathlib.Path(scenario)
    try:
        doc = tomllib.loads(scenario.read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise BadInput(f"{scenario}: {e}")
    base = scenario.resolve().parent
    fmus = doc.get("fmus", {})
    for name, entry in fmus.items():
        if isinstance(entry, dict) and "path" in entry:
            entry["path"] = str(pathlib.Path(os.path.normpath(base / entry["path"])))
    doc.get("output", {}).pop("file", None)
    inst, dot, var = parameter.partition(".")
    if not dot:
        raise BadInput(f'"{parameter}" must be "instance.variable"')
    if inst not in fmus:
        raise BadInput(f'{parameter}: no instance named "{inst}"')
    found = variable_type(fmus[inst]["path"], var)
    if found is None:
        raise BadInput(f'{parameter}: {fmus[inst]["path"]} has no variable "{var}"')
    ty, causality, initial = found
    if causality not in ("parameter", "input") and initial not in ("exact", "approx"):
        raise BadInput(f"{parameter} ({causality}) has no settable start value")
    if ty == "String":
        raise BadInput(f"{parameter} is a String")
    return doc, ty


def check_value(parameter, ty, value):
    if ty != "Real" and value != math.floor(value):
        raise BadInput(f"{parameter} is a {ty}: {value} is not an integer")
    if not math.isfinite(value):
        raise BadInput(f"{parameter} = {value} is not finite")


def typed(ty, value):
    if ty == "Real":
        return float(value)
    if ty == "Boolean":
        return value != 0.0
    return int(value)


def has_set_flag(binary):
    try:
        out = subprocess.run([str(binary), "run", "--help"], capture_output=True, text=True,
                             timeout=30).stdout
    except OSError as e:
        raise BadInput(f"{binary}: {e}")
    return "--set" in out


# ---------------------------------------------------------------- one task (on a worker)


def run_point(binary, toml_text, set_arg):
    """Runs one point; returns (csv bytes or None, error or None). Runs on a Dask worker."""
    with tempfile.TemporaryDirectory(prefix="drillcosim_point_") as tmp:
        scen = pathlib.Path(tmp) / "point.toml"
        out = pathlib.Path(tmp) / "point.csv"
        scen.write_text(toml_text)
        cmd = [binary, "run", str(scen), "--out", str(out), "--quiet"]
        if set_arg is not None:
            cmd += ["--set", set_arg]
        p = subprocess.run(cmd, capture_output=True, text=True)
        data = out.read_bytes() if out.exists() else None
        if p.returncode == 0:
            return data, None
        err = p.stderr.strip().splitlines()
        msg = " ".join(line for line in err if line.startswith("error:")) or " ".join(err)
        return data, (msg.removeprefix("error: ") or f"exit code {p.returncode}")


# ---------------------------------------------------------------- the sweep


def sweep(scenario, parameter, a, b, count, out, scheduler=None, workers=None,
          binary=DEFAULT_BINARY, log=print, override="auto"):
    """Runs the sweep on Dask; returns the list of (k, value, error). `override`: "set"
    (`drillcosim run --set`), "toml" (the value in the scenario copy) or "auto" (--set when the
    binary has it)."""
    from dask.distributed import Client, LocalCluster, as_completed

    binary = str(pathlib.Path(binary).resolve())
    doc, ty = prepare(scenario, parameter)
    values = linspace(a, b, count)
    for v in values[:1]:  # as drillcosim sweep: the parameter is checked once, before any run
        check_value(parameter, ty, v)
    if override not in ("auto", "set", "toml"):
        raise BadInput(f"override {override!r}: auto, set or toml")
    use_set = override == "set" or (override == "auto" and has_set_flag(binary))
    inst, _, var = parameter.partition(".")
    jobs = []
    for k, v in enumerate(values):
        if use_set:
            # Rust parses repr's shortest digits back to the same f64.
            jobs.append((k, v, to_toml(doc), f"{parameter}={v!r}"))
        else:
            d = json.loads(json.dumps(doc))  # deep copy
            d["fmus"][inst].setdefault("start", {})[var] = typed(ty, v)
            jobs.append((k, v, to_toml(d), None))
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    errors = {}
    t0 = time.time()
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                               processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        futures = {}
        for k, v, text, set_arg in jobs:
            try:
                check_value(parameter, ty, v)
            except BadInput as e:
                errors[k] = str(e)
                continue
            f = client.submit(run_point, binary, text, set_arg, pure=False,
                              key=f"drillcosim-point-{k}-{time.time_ns()}")
            futures[f] = k
        done = 0
        for f in as_completed(list(futures)):
            k = futures[f]
            try:
                data, err = f.result()
            except Exception as e:  # the task itself failed (worker lost, …)
                data, err = None, f"task failed: {e}"
            if data is not None:
                (out / f"point_{k:04}.csv").write_bytes(data)
            if err is not None:
                errors[k] = err
            done += 1
            log(f"{done}/{len(futures)} runs, {time.time() - t0:.1f} s", file=sys.stderr)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    with open(out / "index.csv", "w", newline="") as f:
        f.write(f"point,{parameter},file,error\n")
        for k, v in enumerate(values):
            err = errors.get(k, "").replace('"', "'").replace("\n", "'")
            f.write(f'{k},{rust_debug_f64(v)},point_{k:04}.csv,"{err}"\n')
    return [(k, v, errors.get(k)) for k, v in enumerate(values)]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--parameter", required=True, help='"instance.variable"')
    ap.add_argument("--from", dest="a", type=float, required=True)
    ap.add_argument("--to", dest="b", type=float, required=True)
    ap.add_argument("--count", type=int, default=11)
    ap.add_argument("--scheduler", help="address of a Dask scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, help="LocalCluster worker processes (default: cores)")
    ap.add_argument("--binary", default=str(DEFAULT_BINARY), help="the drillcosim binary")
    ap.add_argument("--out", help="output folder (default: results/<scenario>_dask_sweep)")
    ap.add_argument("--override", choices=["auto", "set", "toml"], default="auto",
                    help="pass the point with `run --set` or in the scenario copy (auto: --set "
                         "when the binary has it)")
    args = ap.parse_args(argv)
    out = args.out or pathlib.Path("results") / f"{pathlib.Path(args.scenario).stem}_dask_sweep"
    t0 = time.time()
    try:
        results = sweep(args.scenario, args.parameter, args.a, args.b, args.count, out,
                        args.scheduler, args.workers, args.binary,
                        log=lambda *a, **k: None, override=args.override)
    except BadInput as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"{args.scenario}: {len(results)} runs of {args.parameter} in [{args.a}, {args.b}] "
          f"in {time.time() - t0:.1f} s → {out}/index.csv", file=sys.stderr)
    failed = [r for r in results if r[2]]
    for k, v, e in failed:
        print(f"  point {k} ({args.parameter} = {v}): {e}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
