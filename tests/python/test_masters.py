"""Cross-checks of the co-simulation masters on the scenarios in tests/python/scenarios:

* scripts/pymaster.py (fmpy FMU2Slave, the contract of scenarios/README.md re-implemented
  independently) against drillcosim's Rust master (`target/release/drillcosim run`): the same
  FMU binaries get the same calls with the same arguments, so the numbers must be identical;
* fmpy's own SSP master (scripts/ssp.py) against both, to a tolerance derived from how its
  algorithm differs (first step with zero inputs, running-sum time; see scripts/ssp.py);
* pymaster's own contract details (Gauss-Seidel order, errors, time grid, iteration cap).

Scenarios: TorsionChain (field scale) + Spanos BitRock, chain.omega -> bit.omega,
chain.Omega -> bit.omega_top, bit.T_bit -> chain.T_bit, 2 s at h = 1 ms.
"""
from __future__ import annotations

import math
import pathlib
import subprocess
import sys

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = pathlib.Path(__file__).resolve().parent / "scenarios"
DRILLCOSIM = ROOT / "target" / "release" / "drillcosim"
sys.path.insert(0, str(ROOT / "scripts"))

import pymaster  # noqa: E402
import ssp  # noqa: E402

ALL = ["chain_bit_gs", "chain_bit_jacobi", "chain_bit_foh", "chain_bit_iter", "chain_bit_rest",
       "chain_bit_gs_foh_gain",
       "chain_bit_iter_foh"]
CHAIN_OUTPUTS = ["chain.Omega", "chain.omega", "chain.twist"]

# pymaster vs drillcosim: both print shortest round-trip decimal (Python repr, Rust Display), so
# the CSV text round trip is exact and identical FMU calls give identical float64 values. The
# slack of a few ulps only covers a formatter that loses the last digit; any difference in the
# call sequence (order, inputs, times, slopes) shows up far above it within a few steps.
MAX_ULPS = 4


# ------------------------------------------------------------------------------- helpers


def read_csv(path: pathlib.Path) -> tuple[list[str], np.ndarray]:
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return header, data


def column(header: list[str], data: np.ndarray, name: str) -> np.ndarray:
    for k, h in enumerate(header):
        if h.split(" [")[0] == name:
            return data[:, k]
    raise KeyError(f"no column {name} in {header}")


def ulps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance in units in the last place (0 for equal values, also +0 vs -0)."""
    ia = a.astype(np.float64).view(np.int64)
    ib = b.astype(np.float64).view(np.int64)
    # map the sign-magnitude IEEE order onto a monotone integer line
    ia = np.where(ia < 0, np.int64(-(2**63)) - ia, ia)
    ib = np.where(ib < 0, np.int64(-(2**63)) - ib, ib)
    return np.abs(ia - ib)


@pytest.fixture(scope="session")
def runs(tmp_path_factory):
    """Runs each master at most once per scenario per session: runs(kind, name) -> CSV path."""
    out = tmp_path_factory.mktemp("masters")
    cache: dict[tuple[str, str], pathlib.Path] = {}

    def get(kind: str, name: str) -> pathlib.Path:
        key = (kind, name)
        if key in cache:
            return cache[key]
        scenario = SCENARIOS / f"{name}.toml"
        csv = out / f"{kind}_{name}.csv"
        if kind == "py":
            sc = pymaster.load_scenario(scenario)
            pymaster.Master(sc).run(csv)
        elif kind == "ssp":
            sc = pymaster.load_scenario(scenario)
            package = out / f"{name}.ssp"
            ssp.write_ssp(sc, package)
            ssp.run_ssp(sc, package, csv)
        elif kind == "rust":
            if not DRILLCOSIM.is_file():
                pytest.fail(
                    f"drillcosim's master is not built: {DRILLCOSIM} does not exist "
                    "(cargo build --release -p drillcosim); this cross-check needs it",
                    pytrace=False,
                )
            p = subprocess.run([str(DRILLCOSIM), "run", str(scenario), "--out", str(csv)],
                               capture_output=True, text=True, timeout=120)
            if p.returncode != 0 or not csv.is_file():
                pytest.fail(f"`drillcosim run {scenario} --out {csv}` failed (exit {p.returncode}):\n"
                            f"{p.stdout}\n{p.stderr}", pytrace=False)
        else:
            raise ValueError(kind)
        cache[key] = csv
        return csv

    return get


def chain_parameters() -> dict[str, float]:
    """J_s, J_b, K_t, K_b, p of TorsionChain with params = 1 (field scale), read from the FMU."""
    path = ROOT / "dist" / "fmi2" / "TorsionChain.fmu"
    md = fmpy.read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = fmpy.extract(str(path))
    f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="params")
    f.instantiate()
    try:
        f.setupExperiment(startTime=0.0)
        f.setInteger([vr["params"]], [1])
        f.enterInitializationMode()
        f.exitInitializationMode()
        names = ["J_s", "J_b", "K_t", "K_b"]
        values = dict(zip(names, f.getReal([vr[n] for n in names])))
        values["p"] = f.getInteger([vr["p"]])[0]
        f.terminate()
    finally:
        f.freeInstance()
    return values


def write_scenario(tmp_path: pathlib.Path, text: str) -> pathlib.Path:
    """A scenario in tmp_path whose FMU paths point at dist/fmi2."""
    p = tmp_path / "s.toml"
    p.write_text(text.replace("DIST", str(ROOT / "dist" / "fmi2")))
    return p


BASE = """
connections = [CONNECTIONS]
[simulation]
stop = 0.05
step = 1e-3
[fmus.chain]
path = "DIST/TorsionChain.fmu"
[fmus.chain.start]
params = 1
T_drive = 3.5e3
[fmus.bit]
path = "DIST/BitRock.fmu"
[fmus.bit.start]
law = 1
kinematics = 0
"""


def base(connections='"chain.omega -> bit.omega", "bit.T_bit -> chain.T_bit"', extra=""):
    return BASE.replace("CONNECTIONS", connections) + extra


# ------------------------------------------------------------------ pymaster vs drillcosim


@pytest.mark.parametrize("name", ALL)
def test_pymaster_equals_drillcosim(runs, name):
    """Same FMU binaries, same call sequence => the same float64 numbers (to MAX_ULPS)."""
    rust_h, rust = read_csv(runs("rust", name))
    py_h, py = read_csv(runs("py", name))
    assert rust_h == py_h, "headers differ"
    assert rust.shape == py.shape, f"rows/columns differ: drillcosim {rust.shape}, pymaster {py.shape}"
    assert np.array_equal(rust[:, 0], py[:, 0]), "time columns differ"
    d = ulps(rust, py)
    worst = {h: int(d[:, k].max()) for k, h in enumerate(py_h) if d[:, k].max() > MAX_ULPS}
    if worst:
        k = int(np.argmax(d.max(axis=1)))
        pytest.fail(f"{name}: drillcosim and pymaster differ by more than {MAX_ULPS} ulps: {worst};"
                    f" first large difference at t = {py[k, 0]}")


# --------------------------------------------------------------- fmpy's SSP master vs ours


def test_ssp_equals_pymaster_from_rest(runs):
    """Starting at rest, every connected output is 0 at t = 0, so fmpy's SSP master (first step
    with inputs 0.0, then Jacobi zoh) makes the same calls as our Jacobi zoh, except that it
    passes a running-sum time to fmi2DoStep (k*h and the sum differ by ~k ulps of t). The
    models are autonomous, so that only moves the integrator's internal points by ulps: the
    outputs agree to round-off, 1e-12 of their range (measured: 1.2e-15)."""
    py_h, py = read_csv(runs("py", "chain_bit_rest"))
    ssp_h, sp = read_csv(runs("ssp", "chain_bit_rest"))
    assert py_h == ssp_h
    py = py[1:]  # fmpy records no row at the start time
    assert np.array_equal(py[:, 0], sp[:, 0])
    for name in ["chain.Omega", "chain.omega", "chain.twist", "bit.T_bit", "bit.delta_c"]:
        a, b = column(py_h, py, name), column(ssp_h, sp, name)
        scale = max(np.abs(a).max(), 1e-300)
        assert np.abs(a - b).max() <= 1e-12 * scale, (name, np.abs(a - b).max(), scale)


def ssp_bounds(reference_header, reference, step) -> dict[str, float]:
    """How far fmpy's SSP run may be from ours when the chain is moving at t = 0.

    The only difference in what the FMUs see: fmpy's first step runs with every connected
    input 0.0, so the chain gets T_bit = 0 in step 0, and the bit gets omega = 0 in step 0,
    answers T_bit = 0 (sgn 0) at t_1, so the chain misses step 1's bit torque too. Ours
    propagates the initial state before the first step (TorsionChain reports its initial speeds
    in initialisation mode), so the chain feels T_bit from step 0. Two missed steps: an angular
    impulse dL = 2 h |T_bit| on the BHA. In the passive
    (damped) chain, the energy of the difference between the runs starts at dL^2/(2 J_b) and
    does not grow, so
        |d omega| <= dL/J_b,  |d Omega| <= dL/sqrt(J_b J_s),  |d twist| <= dL/sqrt(J_b K_eff)
    with K_eff = 1/(p/K_t + 1/K_b) (the springs in series; sum k_l dth_l^2 >= K_eff (sum dth_l)^2).
    The Spanos law is not passive: its Stribeck slope (2/3) r_h F_w dmu/domega ~ 47 N.m.s/rad at
    omega ~ 2.4 rad/s nearly cancels c_bha = 50, so the difference can grow by at most
    exp(sigma t) ~ 1.2 over 2 s: the bounds get a factor 1.5. The bit torque itself moves by
    (dT/domega)*|d omega| ~ 0.6 N.m: bounded by 1e-3 of its size. Measured (Jacobi and GS),
    of the bounds before the margin: omega 0.96, Omega 0.54, twist 0.61 (the same fractions as
    with one missed step before the initial propagation was fixed: the mechanism is right)."""
    q = chain_parameters()
    k_eff = 1.0 / (q["p"] / q["K_t"] + 1.0 / q["K_b"])
    t_bit = np.abs(column(reference_header, reference, "bit.T_bit")).max()
    dl = 2.0 * step * t_bit
    margin = 1.5
    return {
        "chain.omega": margin * dl / q["J_b"],
        "chain.Omega": margin * dl / math.sqrt(q["J_b"] * q["J_s"]),
        "chain.twist": margin * dl / math.sqrt(q["J_b"] * k_eff),
        "bit.T_bit": 1e-3 * t_bit,
    }


def compare_ssp(ref_h, ref, ssp_h, sp, step, label):
    ref = ref[1:]  # no start row from fmpy
    assert ref.shape == sp.shape, f"{label}: shapes {ref.shape} vs {sp.shape}"
    assert np.array_equal(ref[:, 0], sp[:, 0])
    bounds = ssp_bounds(ref_h, ref, step)
    report = {}
    for name, bound in bounds.items():
        d = np.abs(column(ref_h, ref, name) - column(ssp_h, sp, name)).max()
        report[name] = (d, bound)
    bad = {k: v for k, v in report.items() if v[0] > v[1]}
    assert not bad, f"{label}: fmpy SSP master differs by more than the bound (diff, bound): {bad}"
    return report


def test_ssp_close_to_pymaster_moving(runs):
    """fmpy's SSP master vs the contract's Jacobi, chain turning at t = 0: within ssp_bounds."""
    ref_h, ref = read_csv(runs("py", "chain_bit_jacobi"))
    ssp_h, sp = read_csv(runs("ssp", "chain_bit_jacobi"))
    compare_ssp(ref_h, ref, ssp_h, sp, 1e-3, "pymaster jacobi")


@pytest.mark.parametrize("name", ["chain_bit_jacobi", "chain_bit_gs", "chain_bit_rest"])
def test_ssp_close_to_drillcosim(runs, name):
    """fmpy's SSP master vs drillcosim. Jacobi: only the first-step impulse (ssp_bounds).
    Gauss-Seidel: plus the O(h) Jacobi/GS splitting difference, measured 6e-7 rad/s (against
    1.8e-2 for the impulse bound), so the same bounds. From rest: round-off (as vs pymaster)."""
    ref_h, ref = read_csv(runs("rust", name))
    ssp_h, sp = read_csv(runs("ssp", name))
    if name == "chain_bit_rest":
        ref = ref[1:]
        for col in ["chain.Omega", "chain.omega", "chain.twist", "bit.T_bit"]:
            a, b = column(ref_h, ref, col), column(ssp_h, sp, col)
            assert np.abs(a - b).max() <= 1e-12 * np.abs(a).max(), col
    else:
        compare_ssp(ref_h, ref, ssp_h, sp, 1e-3, f"drillcosim {name}")


def test_ssp_package_is_valid_ssp(tmp_path):
    """The .ssp validates against the SSP 1.0 schema (fmpy's read_ssd) and carries the
    components, connections and start values of the scenario."""
    from fmpy.ssp.ssd import find_components, read_ssd

    sc = pymaster.load_scenario(SCENARIOS / "chain_bit_jacobi.toml")
    package = tmp_path / "x.ssp"
    ssp.write_ssp(sc, package)
    doc = read_ssd(str(package))
    comps = find_components(doc.system)
    assert [c.name for c in comps] == ["chain", "bit"]
    assert [c.source for c in comps] == ["resources/TorsionChain.fmu", "resources/BitRock.fmu"]
    conns = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in doc.system.connections}
    assert conns == {("chain", "omega", "bit", "omega"), ("chain", "Omega", "bit", "omega_top"),
                     ("bit", "T_bit", "chain", "T_bit")}
    values = {p.name: p.value for p in comps[0].parameterBindings[0].parameterValues[0].parameters}
    assert values == {"params": "1", "initial_speed": "8.0", "T_drive": "3500.0"}


def test_ssp_refuses_what_fmpy_would_ignore(tmp_path):
    """A gain (LinearTransformation) is written to the .ssp but fmpy's SSP master ignores it:
    running is refused with a message naming the connection."""
    text = base(connections='"bit.T_bit -> chain.T_bit"',
                extra='[[connection]]\nfrom = "chain.omega"\nto = "bit.omega"\ngain = 2.0\n')
    sc = pymaster.load_scenario(write_scenario(tmp_path, text))
    ssp.write_ssp(sc, tmp_path / "g.ssp")
    from fmpy.ssp.ssd import read_ssd

    read_ssd(str(tmp_path / "g.ssp"))  # the ssc:LinearTransformation is schema-valid
    with pytest.raises(pymaster.ScenarioError, match=r"chain\.omega -> bit\.omega.*gain"):
        ssp.run_ssp(sc, tmp_path / "g.ssp", tmp_path / "g.csv")


# ------------------------------------------------------------------ pymaster's own contract


def test_gauss_seidel_order():
    order = pymaster.gauss_seidel_order
    assert order(3, [(0, 1), (1, 2)]) == [0, 1, 2]
    assert order(3, [(2, 1), (1, 0)]) == [2, 1, 0]
    assert order(2, [(0, 1), (1, 0)]) == [0, 1]  # cycle: the one declared first
    assert order(2, [(1, 0), (0, 1), (1, 0)]) == [0, 1]
    assert order(3, [(2, 0), (0, 1), (1, 0)]) == [2, 0, 1]  # feeder first, then the cycle
    assert order(2, [(1, 1), (1, 0)]) == [1, 0]  # self-loop ignored
    # At each choice the ready instance declared first: 1 frees 0, which then precedes 2, 3.
    assert order(4, [(1, 0)]) == [1, 0, 2, 3]


def test_time_grid_header_and_round_trip(runs):
    """Rows at t = start + k*every*step exactly (no running sum), the last at stop; header
    `time [s]`, `instance.variable [unit]`; values parse back to the same floats."""
    path = runs("py", "chain_bit_gs")
    header, data = read_csv(path)
    assert header == ["time [s]", "chain.Omega [rad/s]", "chain.omega [rad/s]", "chain.twist [rad]",
                      "bit.T_bit [N.m]", "bit.omega [rad/s]", "bit.delta_c [m]"]
    assert data.shape[0] == 201
    assert list(data[:, 0]) == [0.0 + (10 * k) * 1e-3 for k in range(201)]
    with open(path) as f:
        f.readline()
        for line in f:
            for text in line.rstrip("\n").split(","):
                assert repr(float(text)) == text


def test_every_keeps_the_last_step(tmp_path):
    p = write_scenario(tmp_path, base(extra='[output]\nevery = 20\nvariables = ["chain.omega"]\n'))
    sc = pymaster.load_scenario(p)
    pymaster.Master(sc).run(tmp_path / "o.csv")
    _, data = read_csv(tmp_path / "o.csv")
    assert list(data[:, 0]) == [0.0, 0.02, 0.04, 0.05]


def test_iteration_cap_is_counted(tmp_path):
    """tolerance = 0 never converges: every step hits the cap and is counted."""
    p = write_scenario(tmp_path, base().replace("step = 1e-3", "step = 1e-3\niterations = 2\ntolerance = 0.0"))
    sc = pymaster.load_scenario(p)
    assert pymaster.Master(sc).run(tmp_path / "o.csv") == sc.steps == 50


def test_iterated_and_foh_coupling_are_higher_order(runs):
    """Iterated coupling (converged: an implicit step) and foh agree with each other much better
    than either with zoh Jacobi (O(h) coupling error): a plausibility check of both paths."""
    h, it = read_csv(runs("py", "chain_bit_iter"))
    _, fo = read_csv(runs("py", "chain_bit_foh"))
    _, ja = read_csv(runs("py", "chain_bit_jacobi"))
    for name in CHAIN_OUTPUTS:
        a, b, c = (column(h, x, name) for x in (it, fo, ja))
        assert np.abs(a - b).max() < 0.05 * np.abs(a - c).max(), name


def test_unit_mismatch_needs_a_gain(tmp_path):
    p = write_scenario(tmp_path, base(connections='"chain.omega -> bit.v1"'))
    with pytest.raises(pymaster.ScenarioError) as e:
        pymaster.load_scenario(p)
    msg = str(e.value)
    assert str(p) in msg and "chain.omega" in msg and "bit.v1" in msg and "unit" in msg
    ok = base(connections="", extra='[[connection]]\nfrom = "chain.omega"\nto = "bit.v1"\ngain = 0.05\n')
    sc = pymaster.load_scenario(write_scenario(tmp_path, ok))
    assert sc.connections[0].gain == 0.05


@pytest.mark.parametrize("connections, words", [
    ('"chain.nope -> bit.omega"', ["chain", "nope"]),
    ('"drill.omega -> bit.omega"', ["drill"]),
    ('"chain.omega -> bit.omega", "chain.Omega -> bit.omega"', ["bit.omega", "already connected"]),
    ('"chain.T_drive -> bit.F_w"', ["chain.T_drive", "not an output"]),
    ('"chain.omega => bit.omega"', ["chain.omega => bit.omega"]),
])
def test_scenario_errors_name_the_culprit(tmp_path, connections, words):
    p = write_scenario(tmp_path, base(connections=connections))
    with pytest.raises(pymaster.ScenarioError) as e:
        pymaster.load_scenario(p)
    for w in [str(p)] + words:
        assert w in str(e.value)


def test_fmu_error_names_instance_and_time(tmp_path):
    p = write_scenario(tmp_path, base().replace("T_drive = 3.5e3", "T_drive = 1e305"))
    sc = pymaster.load_scenario(p)
    out = tmp_path / "o.csv"
    with pytest.raises(pymaster.SimulationError, match=r"instance 'chain': fmi2DoStep at t = 0\.0 s"):
        pymaster.Master(sc).run(out)
    assert out.read_text().startswith("time [s],")  # the CSV so far is kept


def test_cli(tmp_path):
    out = tmp_path / "cli.csv"
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "pymaster.py"),
                        str(SCENARIOS / "chain_bit_jacobi.toml"), "--out", str(out)],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert out.is_file()
    bad = subprocess.run([sys.executable, str(ROOT / "scripts" / "pymaster.py"), str(tmp_path / "none.toml"),
                          "--out", str(out)], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 1 and "none.toml" in bad.stderr
