"""SSP round trip between drillcosim and fmpy 0.3.32's SSP master (`fmpy.ssp.simulation`).

`drillcosim export SCENARIO.toml -o x.ssp` writes the package; `drillcosim run x.ssp` and
fmpy's `simulate_ssp(x.ssp)` run it. fmpy's master is Jacobi with held inputs whose first step
sees every connected input as 0.0 and whose time is a running sum (scripts/ssp.py's docstring);
drillcosim runs the scenario's Jacobi/zoh. What "the same result" means:

* from rest (tests/python/scenarios/chain_bit_rest.toml: every connected output is 0 at t = 0,
  so the first step's inputs agree), the two masters make the same FMU calls except that fmpy
  passes t = sum of steps to fmi2DoStep instead of k*h (a few ulps of t apart); the models are
  autonomous, so the outputs agree to round-off: within 1e-12 of each column's range;
* moving at t = 0 (chain_bit_jacobi.toml), fmpy's zero first-step inputs are an angular
  impulse on the chain: within the bounds test_masters.ssp_bounds derives for it.

fmpy records the connectors after each step stamped with the step's start time; its row k holds
the values at t_{k+1}, drillcosim's row j (every = 10) those at t_{10 j}: row j ↔ fmpy row 10j−1.
"""
from __future__ import annotations

import pathlib
import subprocess

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd

from test_masters import read_csv, column, ssp_bounds

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = pathlib.Path(__file__).resolve().parent / "scenarios"
DRILLCOSIM = ROOT / "target" / "release" / "drillcosim"
OUTPUTS = ["chain.Omega", "chain.omega", "chain.twist", "bit.T_bit", "bit.delta_c"]
STEP, STOP, EVERY = 1e-3, 2.0, 10


def drillcosim(*args: str) -> None:
    if not DRILLCOSIM.is_file():
        pytest.fail(f"{DRILLCOSIM} is not built (cargo build --release -p drillcosim)", pytrace=False)
    p = subprocess.run([str(DRILLCOSIM), *args], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, f"drillcosim {' '.join(args)}: exit {p.returncode}\n{p.stderr}"


def fmpy_run(package: pathlib.Path) -> np.ndarray:
    """fmpy's SSP master on the package, with the package's own parameter bindings (read by
    fmpy's read_ssd; simulate_ssp applies only its parameter_set argument)."""
    ssd = read_ssd(str(package))
    params = ParameterSet(name="bindings")
    for comp in find_components(ssd.system):
        for binding in comp.parameterBindings:
            for pset in binding.parameterValues:
                for p in pset.parameters:
                    params.parameters.append(Parameter(name=f"{comp.name}.{p.name}", type=p.type, value=p.value))
    assert params.parameters, "the package binds the scenario's start values"
    return simulate_ssp(str(package), start_time=0.0, stop_time=STOP, step_size=STEP, parameter_set=params)


@pytest.fixture(scope="module")
def round_trip(tmp_path_factory):
    out = tmp_path_factory.mktemp("ssp")
    cache = {}

    def get(name: str):
        if name not in cache:
            scenario = SCENARIOS / f"{name}.toml"
            package = out / f"{name}.ssp"
            drillcosim("export", str(scenario), "-o", str(package))
            drillcosim("run", "-q", str(package), "--out", str(out / f"{name}_ssp.csv"))
            drillcosim("run", "-q", str(scenario), "--out", str(out / f"{name}_toml.csv"))
            cache[name] = (out / f"{name}_ssp.csv", out / f"{name}_toml.csv", fmpy_run(package))
        return cache[name]

    return get


def aligned(dc_h, dc, fm):
    """drillcosim rows j >= 1 and fmpy's rows 10 j − 1, on the same time grid."""
    n = (len(fm) // EVERY) * EVERY
    idx = np.arange(EVERY - 1, n, EVERY)
    dc = dc[1 : 1 + len(idx)]
    assert len(dc) == len(idx) == round(STOP / STEP) // EVERY
    # fmpy stamps the start of the step: t_k + h is the time of the values (running sum).
    assert np.allclose(fm["time"][idx] + STEP, dc[:, 0], rtol=0, atol=1e-12)
    return dc, idx


@pytest.mark.parametrize("name", ["chain_bit_rest", "chain_bit_jacobi"])
def test_ssp_runs_as_its_scenario_bitwise(round_trip, name):
    """`run x.ssp` of the exported package writes the same CSV as `run x.toml`, byte for byte:
    the SSP reads back into the same plan (instances, start values, connections, settings)."""
    ssp_csv, toml_csv, _ = round_trip(name)
    assert ssp_csv.read_bytes() == toml_csv.read_bytes()


def test_fmpy_runs_the_export_like_drillcosim_from_rest(round_trip):
    """From rest: fmpy's SSP master and drillcosim's Jacobi agree to round-off (1e-12 of each
    output's range; measured 1.2e-15)."""
    ssp_csv, _, fm = round_trip("chain_bit_rest")
    dc_h, dc = read_csv(ssp_csv)
    dc, idx = aligned(dc_h, dc, fm)
    worst = 0.0
    for name in OUTPUTS:
        a, b = column(dc_h, dc, name), fm[name][idx]
        scale = max(np.abs(a).max(), 1e-300)
        assert scale > 0 and np.abs(a).max() > 0, f"{name} does not move: the check would be empty"
        rel = np.abs(a - b).max() / scale
        worst = max(worst, rel)
        assert rel <= 1e-12, (name, rel)
    print(f"max relative difference fmpy vs drillcosim from rest: {worst:.3g}")


def test_fmpy_runs_the_export_within_the_impulse_bound_when_moving(round_trip):
    """Moving at t = 0: fmpy's zero first-step inputs, within test_masters.ssp_bounds."""
    ssp_csv, _, fm = round_trip("chain_bit_jacobi")
    dc_h, dc = read_csv(ssp_csv)
    dc, idx = aligned(dc_h, dc, fm)
    bounds = ssp_bounds(dc_h, dc, STEP)
    for name, bound in bounds.items():
        d = np.abs(column(dc_h, dc, name) - fm[name][idx]).max()
        assert d <= bound, (name, d, bound)
        print(f"{name}: max |fmpy - drillcosim| = {d:.3g} (bound {bound:.3g})")


def test_annotation_is_schema_valid_and_ignored_by_fmpy(tmp_path):
    """A package with master-only couplings (seed000_external: a delay and a constraint) passes
    fmpy's SSP 1.0 schema validation; fmpy sees the components and connections, not the
    annotation."""
    package = tmp_path / "seed000.ssp"
    drillcosim("export", str(ROOT / "scenarios" / "seed000_external.toml"), "-o", str(package))
    ssd = read_ssd(str(package))  # validates against the schema
    assert [c.name for c in find_components(ssd.system)] == ["tool", "bit"]
    assert len(ssd.system.connections) == 6


@pytest.mark.parametrize("fixture", ["handwritten", "rpm"])
def test_hand_written_fixtures_are_valid_ssp(tmp_path, fixture):
    """The hand-written SSDs of master/tests/ssp (run by master/tests/ssp.rs) validate against
    the SSP 1.0 schema that fmpy ships, and fmpy reads the same components, connections and
    parameter values from them."""
    import zipfile

    src = ROOT / "master" / "tests" / "ssp" / fixture
    package = tmp_path / f"{fixture}.ssp"
    with zipfile.ZipFile(package, "w") as z:
        z.write(src / "SystemStructure.ssd", "SystemStructure.ssd")
        for f in (src / "resources").glob("*") if (src / "resources").is_dir() else []:
            z.write(f, f"resources/{f.name}")
    ssd = read_ssd(str(package))  # validates against the schema
    comps = {c.name: c for c in find_components(ssd.system)}
    if fixture == "handwritten":
        assert list(comps) == ["chain", "bit"]
        inline = {p.name: p.value for p in comps["bit"].parameterBindings[0].parameterValues[0].parameters}
        assert inline == {"law": "1", "kinematics": "0", "F_w": "120"}
        assert len(ssd.system.connections) == 3
    else:
        assert list(comps) == ["chain", "load"]
        assert {u.name for u in ssd.units} == {"N.m", "rad/s", "rpm"}
