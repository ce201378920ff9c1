#!/usr/bin/env python3
"""Benchmark: the drillcosim master against fmpy's SSP master on the same coupled scenario, in
one run on one machine. Prints each master's total time, the time inside FMU calls, its own
overhead per communication step (total minus FMU time), and the ratios.

Both run Jacobi with held inputs (all fmpy's SSP master can do) on the seed-002 system
(TorsionChain + BitRock (Spanos) + RssActuator). FMU time is measured around the C calls
themselves: in drillcosim by `drillcosim run --profile`; in fmpy by wrapping the ctypes function
objects of every FMU2Slave (so fmpy's Python argument handling counts as *its* overhead, and the
wrapper's own cost as FMU time: conservative for fmpy). drillcosim's profiled overhead includes
the cost of its own timers (~40 ns a call): it is printed with and without that cost (upper and
lower bounds), and its unprofiled wall time beside it.

    .venv/bin/python scripts/bench_masters.py [--stop 10] [--repeat 3]
    .venv/bin/python scripts/bench_masters.py --trivial   # the whole step, two trivial C FMUs
"""
import argparse
import json
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

import pymaster  # noqa: E402
import ssp  # noqa: E402

DRILLCOSIM = ROOT / "target" / "release" / "drillcosim"
SCENARIO = ROOT / "scenarios" / "seed002_rss_chain.toml"


class TimedFunction:
    """A ctypes function with the attributes fmpy reads, timing every call."""

    clock = 0.0

    def __init__(self, f):
        self.f = f
        self.argnames, self.argtypes, self.restype = f.argnames, f.argtypes, f.restype

    def __call__(self, *args):
        t = time.perf_counter()
        try:
            return self.f(*args)
        finally:
            TimedFunction.clock += time.perf_counter() - t


def timed_fmpy_ssp(scenario: pathlib.Path, work: pathlib.Path) -> dict:
    import fmpy.fmi2
    import fmpy.ssp.simulation as simulation

    # fmpy picks the FMI version from the class name's prefix: keep "FMU2".
    class FMU2TimedSlave(fmpy.fmi2.FMU2Slave):
        def __init__(self, **kw):
            super().__init__(**kw)
            self._functions = {k: TimedFunction(f) for k, f in self._functions.items()}

    sc = pymaster.load_scenario(scenario)
    package = work / "bench.ssp"
    ssp.write_ssp(sc, package)
    original = simulation.FMU2Slave
    simulation.FMU2Slave = FMU2TimedSlave
    TimedFunction.clock = 0.0
    try:
        t = time.perf_counter()
        steps = ssp.run_ssp(sc, package, work / "ssp.csv")
        total = time.perf_counter() - t
    finally:
        simulation.FMU2Slave = original
    return {"steps": steps, "total_s": total, "fmu_s": TimedFunction.clock}


def drillcosim(scenario: pathlib.Path, out: pathlib.Path, profile: bool) -> dict:
    cmd = [str(DRILLCOSIM), "run", str(scenario), "--out", str(out), "-q"] + (["--profile"] if profile else [])
    t = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, check=True)
    wall = time.perf_counter() - t
    return json.loads(p.stdout) if profile else {"wall_s": wall}


def trivial_fmu(work: pathlib.Path) -> pathlib.Path:
    """master/tests/delayed/delayed.c as an FMU that cannot interpolate (x' = u, a hand-written
    C FMU outside our Rust runtime): the trivial third-party-style FMU of the step benchmark."""
    import zipfile

    src = ROOT / "master" / "tests" / "delayed_hold"
    so = work / "DelayedHold.so"
    subprocess.run(["cc", "-shared", "-fPIC", "-O2", "-std=c99", "-o", str(so), str(src / "hold.c"), "-lm"],
                   check=True)
    fmu = work / "DelayedHold.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(src / "modelDescription.xml", "modelDescription.xml")
        z.write(so, "binaries/linux64/DelayedHold.so")
    return fmu


def child_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def trivial(args) -> int:
    """The whole communication step with two trivial FMUs (a.x -> b.u, b.x -> a.u, Jacobi,
    zoh, 1 ms, one recorded output) in both masters: CPU per step from the difference of a run
    of T and one of 2T (process start, FMU loading and instantiation cancel)."""
    work = pathlib.Path(tempfile.mkdtemp(prefix="bench-trivial-"))
    fmu = trivial_fmu(work)

    def scenario(stop: float) -> pathlib.Path:
        p = work / f"trivial_{stop:g}.toml"
        p.write_text(
            f'connections = ["a.x -> b.u", "b.x -> a.u"]\n[simulation]\nstop = {stop}\nstep = 1e-3\n'
            f'algorithm = "jacobi"\n[fmus.a]\npath = "{fmu}"\n[fmus.b]\npath = "{fmu}"\n'
            f'[fmus.b.start]\nx0 = 0.5\n[output]\nvariables = ["a.x"]\n'
        )
        return p

    t1, t2 = args.trivial_stop, 2 * args.trivial_stop
    steps = round((t2 - t1) / 1e-3)

    def ours(stop: float) -> float:
        c = child_cpu()
        subprocess.run([str(DRILLCOSIM), "run", str(scenario(stop)), "--out", str(work / "o.csv"), "-q"],
                       check=True, capture_output=True)
        return child_cpu() - c

    def theirs(stop: float) -> float:
        sc = pymaster.load_scenario(scenario(stop))
        package = work / f"t{stop:g}.ssp"
        ssp.write_ssp(sc, package)
        c = time.process_time()
        ssp.run_ssp(sc, package, work / "f.csv")
        return time.process_time() - c

    o = [ours(t2) - ours(t1) for _ in range(args.repeat)]
    f = [theirs(t2) - theirs(t1) for _ in range(max(1, args.repeat // 2))]
    o_us = statistics.median(o) / steps * 1e6
    f_us = statistics.median(f) / steps * 1e6
    print(f"two trivial C FMUs (x' = u each, a.x -> b.u, b.x -> a.u), Jacobi, 1 ms, one recorded output; "
          f"CPU per step from {t2:g} s minus {t1:g} s runs ({steps} steps)")
    print(f"  drillcosim {o_us:.3f} us/step (runs {', '.join(f'{x / steps * 1e6:.3f}' for x in o)})")
    print(f"  fmpy SSP   {f_us:.2f} us/step (runs {', '.join(f'{x / steps * 1e6:.2f}' for x in f)})")
    print(f"  ratio {f_us / o_us:.0f}x")
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=10.0, help="simulated seconds (1 ms steps)")
    ap.add_argument("--repeat", type=int, default=3, help="drillcosim repetitions (median)")
    ap.add_argument("--trivial", action="store_true",
                    help="instead: the whole step with two trivial C FMUs in both masters")
    ap.add_argument("--trivial-stop", type=float, default=100.0,
                    help="--trivial: the shorter run's simulated seconds (the longer is twice that)")
    args = ap.parse_args()
    if not DRILLCOSIM.is_file():
        print(f"{DRILLCOSIM} missing: run scripts/build_fmus.sh", file=sys.stderr)
        return 2
    if args.trivial:
        return trivial(args)
    work = pathlib.Path(tempfile.mkdtemp(prefix="bench-"))
    text = SCENARIO.read_text().replace('algorithm = "gauss-seidel"', 'algorithm = "jacobi"')
    text = text.replace("stop = 60.0", f"stop = {args.stop}").replace("../dist/", f"{ROOT}/dist/")
    text = text.replace('file = "../results/seed002_rss_chain.csv"', f'file = "{work}/ours.csv"')
    scenario = work / "bench.toml"
    scenario.write_text(text)

    ours = [drillcosim(scenario, work / "ours.csv", True) for _ in range(args.repeat)]
    ours = sorted(ours, key=lambda r: r["total_s"])[len(ours) // 2]
    plain = statistics.median(drillcosim(scenario, work / "plain.csv", False)["wall_s"] for _ in range(args.repeat))
    fm = timed_fmpy_ssp(scenario, work)

    n = ours["steps"]
    ours_over = ours["overhead_s"] / n * 1e6
    fm_over = (fm["total_s"] - fm["fmu_s"]) / fm["steps"] * 1e6
    rows = [
        ("steps", f"{n}", f"{fm['steps']}", ""),
        ("total time [s]", f"{ours['total_s']:.4f}", f"{fm['total_s']:.3f}", f"{fm['total_s'] / ours['total_s']:.0f}x"),
        ("inside FMU calls [s]", f"{ours['fmu_s']:.4f}", f"{fm['fmu_s']:.3f}", ""),
        ("master overhead per step [us]", f"{ours_over:.3f}", f"{fm_over:.1f}", f"{fm_over / ours_over:.0f}x"),
        ("  less the timers' own cost [us]", f"{ours['overhead_without_timers_per_step_us']:.3f}", "", ""),
        ("overhead share of total", f"{ours['overhead_s'] / ours['total_s']:.1%}", f"{1 - fm['fmu_s'] / fm['total_s']:.1%}", ""),
        ("  less the timers' own cost", f"{ours['overhead_without_timers_per_step_us'] * n / 1e6 / ours['total_s']:.1%}", "", ""),
    ]
    print(f"seed-002 scenario (TorsionChain + BitRock + RssActuator), Jacobi, 1 ms steps, {args.stop} s simulated")
    print(f"{'':32s}{'drillcosim':>14s}{'fmpy SSP':>14s}{'ratio':>10s}")
    for r in rows:
        print(f"{r[0]:32s}{r[1]:>14s}{r[2]:>14s}{r[3]:>10s}")
    print(f"drillcosim without profiling: {plain:.4f} s wall (process start and FMU loading included)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
