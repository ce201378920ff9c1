"""The drillcosim Python package (master/python, built into .venv by scripts/setup_venv.sh)
against the CLI it wraps (target/release/drillcosim):

* ``run``: every recorded value bit for bit equal to the CLI's CSV (parsed exactly: the master
  writes the shortest text that reads back as the same float64, and Python's float() is
  correctly rounded), headers, units and descriptions from the modelDescriptions, pandas;
* ``sweep``: every run of fixed, continuation, ensemble and per-period sweeps equal to the
  CLI's sweep, its index.csv order and values;
* errors: the master's messages as exceptions (the CLI prints the same text);
* analysis: the numbers ``drillcosim analyze`` prints equal to the package's (same Rust
  functions on the same float64s), and sanity checks against known values: the logistic map's
  LLE ln 2, Hénon's D2 1.21, the 0–1 test, a sine's spectral line.
"""
from __future__ import annotations

import csv
import math
import pathlib
import re
import signal
import subprocess
import sys
import time
import warnings
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import drillcosim

ROOT = pathlib.Path(__file__).resolve().parents[2]
DRILLCOSIM = ROOT / "target" / "release" / "drillcosim"
SCENARIOS = pathlib.Path(__file__).resolve().parent / "scenarios"


def cli(*args, check=True) -> subprocess.CompletedProcess:
    r = subprocess.run([str(DRILLCOSIM), *map(str, args)], capture_output=True, text=True,
                       cwd=ROOT)
    if check and r.returncode != 0:
        raise AssertionError(f"drillcosim {' '.join(map(str, args))}: {r.returncode}\n{r.stderr}")
    return r


def read_exact(path: pathlib.Path) -> tuple[list[str], np.ndarray]:
    """The CSV with every field through float(): exact for the master's shortest round-trip
    text (and for its integers, NaN and inf)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]], dtype=np.float64)


def assert_bitwise(a: np.ndarray, b: np.ndarray, what: str) -> None:
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    assert a.shape == b.shape, f"{what}: shapes {a.shape} {b.shape}"
    # The CSV writes every NaN as "NaN" (no payload or sign): NaN must meet NaN there.
    nan = np.isnan(b)
    assert np.array_equal(np.isnan(a), nan), f"{what}: NaNs differ"
    same = a[~nan].view(np.uint64) == b[~nan].view(np.uint64)
    if not same.all():
        k = int(np.argmin(same))
        raise AssertionError(f"{what}: {np.count_nonzero(~same)} values differ, first "
                             f"{a[~nan][k]!r} vs {b[~nan][k]!r}")


def assert_same_as_csv(r: drillcosim.Results, path: pathlib.Path) -> int:
    header, data = read_exact(path)
    assert header == ["time [s]", *r.headers]
    assert data.shape == (len(r.time), 1 + len(r.names))
    assert_bitwise(r.time, data[:, 0], "time")
    for k, name in enumerate(r.names):
        assert_bitwise(r[name], data[:, 1 + k], name)
    return data.size


# ------------------------------------------------------------------------------------ run

RUNS = [
    # (scenario, --set, extra CLI options): plain Gauss-Seidel, iterative + first-order hold
    # with a start value overridden, and the full string (delay buffer, Morse-cone constraint,
    # four FMUs) shortened with --stop.
    ("tests/python/scenarios/chain_bit_gs.toml", {}, {}),
    ("tests/python/scenarios/chain_bit_iter_foh.toml", {"chain.T_drive": 3.6e3}, {}),
    ("scenarios/full_string.toml", {"chain.T_drive": 640.0}, {"stop": 2.0}),
    ("scenarios/seed002_baseline.toml", {}, {"stop": 3.0, "step": 2e-3}),
]


@pytest.mark.parametrize("scenario,set,opts", RUNS, ids=[pathlib.Path(s).stem for s, _, _ in RUNS])
def test_run_is_bitwise_the_cli(tmp_path, scenario, set, opts):
    out = tmp_path / "cli.csv"
    args = ["run", ROOT / scenario, "--out", out, "--quiet"]
    for k, v in set.items():
        args += ["--set", f"{k}={v!r}"]
    for k, v in opts.items():
        args += [f"--{k}", repr(v)]
    printed = cli(*args).stderr.splitlines()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = drillcosim.run(ROOT / scenario, set=set, **opts)
    # The CLI's warnings (e.g. the iterative coupling's cap) as RuntimeWarnings, same text.
    assert [str(w.message) for w in caught] == [
        ln.removeprefix("warning: ") for ln in printed if ln.startswith("warning: ")]
    n = assert_same_as_csv(r, out)
    assert n > 1000
    assert r.stats["rows"] == len(r.time)


def test_end_state_is_the_clis_save_state(tmp_path):
    scenario = SCENARIOS / "chain_bit_gs.toml"
    state = tmp_path / "state.txt"
    cli("run", scenario, "--out", tmp_path / "x.csv", "--quiet", "--save-state", state)
    r = drillcosim.run(scenario)
    want = dict(line.split("=", 1) for line in state.read_text().splitlines())
    assert list(r.end_state) == list(want)
    for k, v in want.items():
        assert r.end_state[k] == float(v), k


def test_integer_columns_units_descriptions_and_pandas(tmp_path):
    # The chain + bit scenario also recording two Integer parameters of BitRock.
    text = (SCENARIOS / "chain_bit_gs.toml").read_text()
    text = text.replace("../../../dist", str(ROOT / "dist"))
    text = text.replace('"bit.delta_c"]', '"bit.delta_c", "bit.law", "bit.kinematics"]')
    scenario = tmp_path / "typed.toml"
    scenario.write_text(text)
    out = tmp_path / "typed.csv"
    cli("run", scenario, "--out", out, "--quiet", "--set", "bit.law=1")
    r = drillcosim.run(scenario, set={"bit.law": 1})
    assert_same_as_csv(r, out)
    assert r.types["bit.law"] == "Integer" and np.all(r["bit.law"] == 1.0)
    # Units and descriptions as the modelDescriptions give them; headers as the CLI writes.
    md = {}
    for model, inst in (("TorsionChain", "chain"), ("BitRock", "bit")):
        for v in ET.parse(ROOT / "modelDescriptions" / f"{model}.xml").iter("ScalarVariable"):
            ty = next(iter(v))
            md[f"{inst}.{v.get('name')}"] = (ty.get("unit") or "1", v.get("description") or "")
    for name in r.names:
        assert (r.units[name], r.descriptions[name]) == md[name], name
        assert r.label(name) == next(h for h in r.headers if h.startswith(name + " ["))
    assert r.units["chain.Omega"] == "rad/s" and r.units["time"] == "s"
    assert r["chain.Omega [rad/s]"] is r["chain.Omega"]
    assert list(r) == ["time", *r.names] and len(r) == 1 + len(r.names)
    assert_bitwise(r.to_numpy(), read_exact(out)[1], "to_numpy")
    pd = pytest.importorskip("pandas")
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == ["time", *r.names]
    for name in r:
        assert_bitwise(df[name].to_numpy(), r[name], f"DataFrame {name}")
    assert df.attrs["units"]["chain.Omega"] == "rad/s"
    assert r.to_pandas(index=True).index.name == "time"
    # The exact reader gives the same numbers back from the CLI's file.
    back = drillcosim.read_csv(out)
    assert back.names == r.names and back.units == r.units
    for name in r:
        assert_bitwise(back[name], r[name], f"read_csv {name}")


# ----------------------------------------------------------------------------------- errors


def cli_error(*args) -> str:
    r = cli(*args, check=False)
    assert r.returncode != 0
    line = r.stderr.strip().splitlines()[-1]
    return re.sub(r"^(error|simulation failed): ", "", line)


def c_fmu(tmp_path: pathlib.Path, folder: str, source: str, model: str,
          platform: str) -> pathlib.Path:
    """The C test FMU master/tests/<folder>/<source> built with gcc and zipped with its
    modelDescription.xml (`platform`: linux64 for FMI 2.0, x86_64-linux for FMI 3.0)."""
    import zipfile
    src = ROOT / "master" / "tests" / folder
    so = tmp_path / f"{model}.so"
    subprocess.run(["gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-shared", "-fPIC",
                    "-o", str(so), str(src / source), "-lm"], check=True)
    fmu = tmp_path / f"{model}.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(src / "modelDescription.xml", "modelDescription.xml")
        z.write(so, f"binaries/{platform}/{model}.so")
    return fmu


def stopper_fmu(tmp_path: pathlib.Path) -> pathlib.Path:
    """master/tests/stopper (Integer, Boolean and String variables), FMI 2.0."""
    return c_fmu(tmp_path, "stopper", "stopper.c", "Stopper", "linux64")


def test_string_variables_take_text_in_set_and_come_back_as_text(tmp_path):
    fmu = stopper_fmu(tmp_path)
    scenario = tmp_path / "string.toml"
    scenario.write_text(f"""connections = ["a.message -> b.label"]
[simulation]
stop = 1.0
step = 0.5
algorithm = "jacobi"
[fmus.a]
path = '{fmu}'
[fmus.b]
path = '{fmu}'
[output]
variables = ["a.count", "a.message", "b.message"]
""")
    out = tmp_path / "string.csv"
    cli("run", scenario, "--out", out, "--quiet", "--set", "a.label=bit, A")
    r = drillcosim.run(scenario, set={"a.label": "bit, A"})
    with open(out, newline="") as f:
        rows = list(csv.reader(f))[1:]
    assert r.types["a.message"] == "String"
    # The texts are the CLI's, row by row (its CSV quotes the comma).
    assert list(r["a.message"]) == [row[2] for row in rows] == ["bit, A 0", "bit, A 1", "bit, A 2"]
    assert list(r["b.message"]) == [row[3] for row in rows]
    assert list(r["b.message"]) == ["bit, A 0 0", "bit, A 0 1", "bit, A 1 2"]
    assert_bitwise(r["a.count"], [float(row[1]) for row in rows], "a.count")
    # Text for a number, a number for a String: the master's messages.
    with pytest.raises(drillcosim.ScenarioError, match="is a Integer, not a String"):
        drillcosim.run(scenario, set={"a.base": "three"})
    with pytest.raises(drillcosim.ScenarioError, match="is a String: give text"):
        drillcosim.run(scenario, set={"a.label": 3.0})


def arrays3_fmu(tmp_path: pathlib.Path) -> pathlib.Path:
    """master/tests/fmi3_arrays (FMI 3.0: arrays u, k, y of n elements, n a UInt64 structural
    parameter set in configuration mode)."""
    return c_fmu(tmp_path, "fmi3_arrays", "arrays3.c", "Arrays3", "x86_64-linux")


def test_structural_parameters_in_set_size_the_arrays(tmp_path):
    fmu = arrays3_fmu(tmp_path)
    scenario = tmp_path / "arrays.toml"
    # y[7] exists only at n >= 7: the scenario resolves at the size set gives.
    scenario.write_text(f"""connections = ["a.y[7] -> b.u[7]"]
[simulation]
stop = 1.0
step = 0.01
[fmus.a]
path = '{fmu}'
[fmus.a.start]
w = 1.0
[fmus.b]
path = '{fmu}'
[output]
variables = ["a.y[7]", "a.sum", "b.y[7]"]
""")
    out = tmp_path / "arrays.csv"
    cli("run", scenario, "--out", out, "--quiet", "--set", "a.n=8", "--set", "b.n=7")
    r = drillcosim.run(scenario, set={"a.n": 8, "b.n": 7})
    headers, table = read_exact(out)
    assert r.names == ["a.y[7]", "a.sum", "b.y[7]"]
    for k, name in enumerate(r.names):
        assert_bitwise(r[name], table[:, k + 1], name)
    # k_i = i (the FMU's defaults at n = 8), w = 1: a.sum(1) = 36, a.y[7](1) = 7.
    assert abs(r["a.sum"][-1] - 36.0) < 1e-12 and abs(r["a.y[7]"][-1] - 7.0) < 1e-12
    with pytest.raises(drillcosim.ScenarioError, match=r"17 is outside the declared range \[1, 16\]"):
        drillcosim.run(scenario, set={"a.n": 17, "b.n": 7})
    with pytest.raises(drillcosim.ScenarioError, match=r'no variable "y\[7\]"'):
        drillcosim.run(scenario)


def test_errors_carry_the_masters_messages(tmp_path):
    scenario = SCENARIOS / "chain_bit_gs.toml"
    out = tmp_path / "x.csv"
    with pytest.raises(drillcosim.ScenarioError) as e:
        drillcosim.run(scenario, set={"chain.no_such_variable": 1.0})
    assert str(e.value) == cli_error("run", scenario, "--out", out, "--set",
                                     "chain.no_such_variable=1")
    assert "no_such_variable" in str(e.value)
    with pytest.raises(drillcosim.ScenarioError) as e:
        drillcosim.run(tmp_path / "missing.toml")
    assert str(e.value) == cli_error("run", tmp_path / "missing.toml", "--out", out)
    with pytest.raises(drillcosim.ScenarioError, match="step > 0"):
        drillcosim.run(scenario, step=-1.0)
    with pytest.raises(drillcosim.DrillcosimError):
        drillcosim.run(scenario, set={"nodot": 1.0})
    # A drive torque that makes the chain's integrator underflow in the first step: the run
    # fails (the CLI's exit code 1) with the master's message; the CLI adds where it kept the
    # rows, the exception carries them (the row at t = 0).
    r = cli("run", scenario, "--out", out, "--set", "chain.T_drive=1e300", check=False)
    assert r.returncode == 1, r.stderr
    with pytest.raises(drillcosim.SimulationError) as e:
        drillcosim.run(scenario, set={"chain.T_drive": 1e300})
    assert "underflowed" in str(e.value)
    assert f"{e.value} (results so far kept in {out})" == cli_error(
        "run", scenario, "--out", out, "--set", "chain.T_drive=1e300")
    assert isinstance(e.value.results, drillcosim.Results)
    assert_same_as_csv(e.value.results, out)
    assert len(e.value.results.time) == 1


CHILD = """
import signal, sys, drillcosim
# A child of a background job inherits SIGINT ignored (bash without job control), and Python
# then installs no handler: restore the default, as an interactive session has it.
signal.signal(signal.SIGINT, signal.default_int_handler)
print("go", flush=True)
try:
    drillcosim.run(sys.argv[1], stop=2e4)     # 2e7 steps: minutes, far past the signal
    print("finished")
except KeyboardInterrupt:
    print("interrupted")
"""


def test_ctrl_c_stops_a_run():
    # SIGINT once the child is inside run(): the master's step loop sees it at its next check
    # and the call raises KeyboardInterrupt (the timeout only guards against a hang).
    child = subprocess.Popen([sys.executable, "-c", CHILD,
                              str(ROOT / "scenarios/seed002_baseline.toml")],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    assert child.stdout.readline().strip() == "go"
    time.sleep(1.0)
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=300)
    assert out.strip() == "interrupted", err


# ------------------------------------------------------------------------------------ sweep

DUFFING = ROOT / "scenarios" / "duffing_sweep.toml"
SWEEPS = [
    ("fixed", ["--count", "3"], dict(count=3)),
    ("both", ["--count", "3", "--continuation", "both"], dict(count=3, continuation="both")),
    ("ensemble", ["--count", "2", "--ensemble", "2", "--perturb", "duffing.x=-1:1", "--seed", "7"],
     dict(count=2, ensemble=2, perturb={"duffing.x": (-1.0, 1.0)}, seed=7)),
    ("periods", ["--count", "2", "--periods", "30", "--steps-per-period", "40",
                 "--continuation", "up"],
     dict(count=2, periods=30, steps_per_period=40, continuation="up")),
]


@pytest.mark.parametrize("name,args,kwargs", SWEEPS, ids=[s[0] for s in SWEEPS])
def test_sweep_is_bitwise_the_cli(tmp_path, name, args, kwargs):
    out = tmp_path / "cli"
    cli("sweep", DUFFING, "--parameter", "duffing.omega", "--from", "1.4", "--to", "2.2",
        "--jobs", "2", "--out", out, *args)
    s = drillcosim.sweep(DUFFING, "duffing.omega", 1.4, 2.2, jobs=2, **kwargs)
    with open(out / "index.csv", newline="") as f:
        index = list(csv.DictReader(f))
    assert len(s.runs) == len(index) > 0
    assert s.out is None and not s.failed
    for run, row in zip(s.runs, index):
        assert run.index == int(row["point"]) and run.value == float(row["duffing.omega"])
        assert run.branch == row.get("branch", "fixed")
        assert run.member == int(row.get("member", 0))
        assert pathlib.Path(run.file).name == row["file"]
        assert_same_as_csv(run.results, out / row["file"])
    assert set(s.units) == {"duffing.x", "duffing.v"}


def test_bifurcation_is_the_clis(tmp_path):
    # Duffing up and down in ω, stroboscopic at each run's 2π/ω after 100 s: the CLI's lines
    # (verdict and all: the runs are short, so "too few points" here).
    out = tmp_path / "cli"
    cli("sweep", DUFFING, "--parameter", "duffing.omega", "--from", "1.3", "--to", "2.3",
        "--count", "3", "--continuation", "both", "--jobs", "2", "--out", out)
    text = cli("analyze", "bifurcation", out, "-c", "duffing.x", "--angular-frequency",
               "--transient", "100", "--out", tmp_path).stdout
    s = drillcosim.sweep(DUFFING, "duffing.omega", 1.3, 2.3, count=3, continuation="both")
    b = drillcosim.bifurcation(s, "duffing.x", angular_frequency=True, transient=100.0)
    ours = [f"  duffing.omega = {x.value:<12.6f} {x.branch + f' (member {x.member})':<16} "
            f"{x.verdict}" for x in b]
    assert [ln for ln in text.splitlines() if ln.startswith("  duffing.omega")] == ours
    # The large and the small response coexist at ω = 1.8 (the up branch on the large one).
    mid = [x for x in b if x.value == s.values[1]]
    assert [x.branch for x in mid] == ["up", "down"]
    assert abs(mid[0].points).max() > 1.5 > 0.5 > abs(mid[1].points).max()


def test_sweep_into_a_folder_matches_the_cli_layout(tmp_path):
    out = tmp_path / "py"
    s = drillcosim.sweep(DUFFING, "duffing.omega", values=[1.5, 2.0], out=out, load=False)
    assert s.out == str(out)
    assert sorted(p.name for p in out.iterdir()) == ["index.csv", "point_0000.csv",
                                                     "point_0001.csv"]
    assert all(r.results is None for r in s)
    with pytest.raises(drillcosim.ScenarioError, match="no instance"):
        drillcosim.sweep(DUFFING, "nobody.omega", 1.0, 2.0, count=2)
    with pytest.raises(drillcosim.ScenarioError, match="perturb"):
        drillcosim.sweep(DUFFING, "duffing.omega", 1.0, 2.0, count=2, ensemble=2)


# --------------------------------------------------------------------------------- analysis


@pytest.fixture(scope="module")
def stick_slip(tmp_path_factory):
    """3 s of seed 002's baseline (stick-slip), the CLI's CSV and the package's results."""
    out = tmp_path_factory.mktemp("seed002") / "seed002.csv"
    cli("run", ROOT / "scenarios/seed002_baseline.toml", "--out", out, "--quiet",
        "--stop", "20")
    return out, drillcosim.read_csv(out)


def test_spectrum_peaks_are_the_clis(stick_slip, tmp_path):
    out, r = stick_slip
    text = cli("analyze", "spectrum", out, "-c", "chain.omega", "--out", tmp_path).stdout
    dt = float(re.search(r"at dt = (\S+) s", text).group(1))
    assert dt == r.time[1] - r.time[0]
    spec = drillcosim.spectrum(r["chain.omega"], dt)
    assert f"resolution {spec.resolution:.4f} Hz" in text
    lines = [ln.strip() for ln in text.splitlines()[2:] if re.match(r"^\s+\d", ln)]
    ours = [f"{p.frequency:.4f} {rust_e(p.amplitude_corrected, 6)}" for p in spec.peaks(0.05, 8)]
    assert [" ".join(ln.split()) for ln in lines] == ours and ours


def rust_e(x: float, digits: int) -> str:
    """Rust's `{:.Ne}`: 4.630563e0 where Python's `.Ne` prints 4.630563e+00."""
    mantissa, exp = f"{x:.{digits}e}".split("e")
    return f"{mantissa}e{int(exp)}"


def test_spectrum_of_a_sine_reads_its_amplitude():
    # A sine of amplitude 0.7 exactly on bin 50 of 1000 samples: the Hann-windowed one-sided
    # amplitude reads 0.7 to round-off (scaling 2/Σw), the frequency 50/(N·dt).
    n, dt = 1000, 0.01
    t = np.arange(n) * dt
    x = 0.7 * np.sin(2 * np.pi * 5.0 * t) + 3.0
    spec = drillcosim.spectrum(x, dt)
    k = int(np.argmax(spec.amplitude))
    assert spec.frequency[k] == pytest.approx(5.0, abs=1e-12)
    assert spec.amplitude[k] == pytest.approx(0.7, rel=1e-12)
    assert spec.peaks()[0].frequency == pytest.approx(5.0, abs=1e-9)
    bands = drillcosim.band_energy(spec, [("line", 4.0, 6.0), ("rest", 6.0, 50.0)])
    assert bands[0]["fraction"] > 0.999
    sg = drillcosim.spectrogram(x, dt, 2.0)
    assert sg.amplitude.shape == (len(sg.time), len(sg.frequency))
    with pytest.raises(drillcosim.AnalysisError, match="window"):
        drillcosim.spectrum(x, dt, window="nope")
    with pytest.raises(drillcosim.AnalysisError, match="too short"):
        drillcosim.spectrum(x[:3], dt)


def test_poincare_is_the_clis(tmp_path):
    # The Duffing oscillator at ω = 1.2: the CLI's stroboscopic section at the forcing period.
    out = tmp_path / "duffing.csv"
    omega = 1.2
    # 300 s: the transient (decay time 2/δ = 20 s) is gone from 150 s on.
    cli("run", DUFFING, "--out", out, "--quiet", "--set", f"duffing.omega={omega!r}",
        "--stop", "300")
    period = 2 * math.pi / omega
    text = cli("analyze", "poincare", out, "-c", "duffing.x", "--rate", "duffing.v",
               "--period", repr(period), "--from", "150", "--out", tmp_path).stdout
    r = drillcosim.read_csv(out)
    keep = r.time >= 150.0
    p = drillcosim.poincare(r.time[keep], r["duffing.x"][keep], r["duffing.v"][keep],
                            period=period)
    assert f"duffing.x: {len(p.section.time)} section points, {p.text}" in text
    assert p.motion.periodic and p.motion.period == 1 and p.kind == "periodic"
    # Plane crossings: x through 0 rising; the crossing times one forcing period apart.
    times = drillcosim.crossing_times(r.time[keep], r["duffing.x"][keep], 0.0)
    assert np.diff(times) == pytest.approx(period, rel=1e-3)
    sec = drillcosim.crossing_section(r.time, r["duffing.x"], r["duffing.v"], r["duffing.x"], 0.0)
    assert np.all(np.abs(sec.points[:, 0]) < 1e-12) and np.all(sec.points[:, 1] >= 0)


def logistic(n: int) -> np.ndarray:
    """The logistic map at r = 4 from 0.3, 100 iterations dropped (as the Rust tests)."""
    x, out = 0.3, []
    for i in range(n + 100):
        x = 4.0 * x * (1.0 - x)
        if i >= 100:
            out.append(x)
    return np.array(out)


def henon(n: int) -> np.ndarray:
    x, y, out = 0.1, 0.1, []
    for i in range(n + 1000):
        x, y = 1.0 - 1.4 * x * x + y, 0.3 * x
        if i >= 1000:
            out.append(x)
    return np.array(out)


def test_chaos_report_is_the_clis(tmp_path):
    # The Hénon map through a CSV (time = iteration): `analyze chaos` and chaos() on the same
    # float64s print the same numbers.
    x = henon(5000)
    path = tmp_path / "henon.csv"
    path.write_text("time [s],x [1]\n" + "".join(f"{k}.0,{float(v)!r}\n" for k, v in enumerate(x)))
    text = cli("analyze", "chaos", path, "-c", "x", "--out", tmp_path).stdout
    r = drillcosim.chaos(drillcosim.read_csv(path)["x"], dt=1.0)
    lle = r.lyapunov
    assert f"delay τ = {r.tau}" in text and f"embedding m = {r.m}" in text
    assert f"Theiler window {r.theiler}" in text
    assert f"{lle.per_sample:.6f} per sample" in text
    assert f"steps {lle.fit.lo}–{lle.fit.hi} of {len(lle.curve)}, {lle.refs} reference" in text
    assert f"D2 = {r.d2.d2:.4f} at m = {r.m}" in text
    assert f"κ = {r.kaplan_glass['kappa']:.3f}" in text
    assert f"mean δ {r.stationarity['mean']:.4f}" in text


def test_known_values():
    # Logistic map at r = 4: LLE ln 2 exactly. Rosenstein at m = 1 over a 12-step curve
    # (the Rust test's parameters): neighbours at ~1e-5 leave ~10 doublings, ±5 %.
    ln2 = math.log(2)
    x = logistic(20_000)
    l = drillcosim.largest_lyapunov(x, m=1, tau=1, traj_len=12, min_len=4)
    assert abs(l.per_sample - ln2) < 0.05 * ln2, l
    # With every choice from the data (delay, Cao's m, horizon, window): within 10 %.
    a = drillcosim.lle(x, dt=1.0)
    assert a.tau == 1 and abs(a.per_second - ln2) < 0.1 * ln2
    # Hénon: D2 = 1.21 ± 0.01 (Grassberger & Procaccia 1983); the estimator's spread at 20k
    # points ±0.08 (the Rust test's bound).
    h = henon(20_000)
    d = drillcosim.correlation_dimension(h, m=2)
    assert d.d2 is not None and abs(d.d2 - 1.21) < 0.08, d.d2
    # The 0–1 test (Gottwald & Melbourne 2004/2009): K near 1 for chaos, near 0 for a
    # quasi-periodic and a period-3 series (accept > 0.8 and < 0.2).
    assert drillcosim.zero_one_test(logistic(3000)).k > 0.8
    n = np.arange(3000.0)
    qp = np.sin(n * 0.5 * (math.sqrt(5) - 1)) + 0.5 * np.cos(n * math.sqrt(2))
    assert drillcosim.zero_one_test(qp).k < 0.2
    assert drillcosim.zero_one_test(np.tile([0.1, 0.7, -0.4], 1000)).k < 0.2
    assert drillcosim.classify_motion(np.tile([[0.1, 1.0], [0.7, 2.0], [-0.4, 3.0]], (10, 1)),
                                      (1e-9, 1e-9)).period == 3
    assert drillcosim.find_delay(h)["tau"] == 1
    assert drillcosim.cao(h)["m"] == 2
    assert abs(drillcosim.mean_period(logistic(20_000)) - 4.0) < 0.5
    with pytest.raises(drillcosim.AnalysisError, match="500"):
        drillcosim.chaos(x[:100])
    with pytest.raises(drillcosim.AnalysisError, match="Theiler"):
        drillcosim.largest_lyapunov(x[:50], theiler=40)


# --------------------------------------------------------------------------------- the docs


def test_worked_example_in_the_readme_prints_what_it_says():
    """master/python/README.md's example, run as it stands: every output its comments show
    (the inline comment of a print line up to a colon, and the comment lines under it; "…"
    marks lines left out) begins a line it prints."""
    text = (ROOT / "master" / "python" / "README.md").read_text()
    code = re.search(r"## A worked example.*?```python\n(.*?)```", text, re.S).group(1)
    expected, after_print = [], False
    for line in code.splitlines():
        stripped = line.strip()
        if stripped.startswith("print(") and "#" in line:
            expected.append(line.split("#", 1)[1].strip().split(":")[0])
            after_print = True
        elif stripped.startswith("# ") and line.startswith(" " * 20) and after_print:
            expected.append(stripped[2:])
        elif stripped and not stripped.startswith("#"):
            after_print = stripped.startswith("print(")
    expected = [e for e in expected if "…" not in e]
    assert len(expected) >= 10
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    printed = [" ".join(ln.split()) for ln in r.stdout.splitlines()]
    for e in expected:
        e = " ".join(e.split())
        assert any(p.startswith(e) for p in printed), f"{e!r} not in\n{r.stdout}"
