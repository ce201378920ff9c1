//! The master runs an FMU this project did not write: `tests/third_party/torque_source.c`, a
//! hand-written FMI 2.0 Co-Simulation FMU in C (its own types, modelDescription.xml, state
//! machine, RK4 substeps; per-type value references) is compiled here with `cc`, zipped into a
//! `.fmu` and coupled with our `dist/fmi2/TorsionChain.fmu` (chain.omega -> load.w,
//! load.T -> chain.T_bit). Every run is repeated by `scripts/pymaster.py`, an independent master
//! on fmpy's FMU2Slave following the same contract (scenarios/README.md), and fmpy validates
//! the C FMU and simulates it on its own.
//!
//! Tolerance of the cross-check: none. Both masters drive the same binaries with the same
//! sequence of FMI calls and the same arguments (t_k = start + k·h, inputs 1.0·y + 0.0, the
//! same slopes), so IEEE-754 arithmetic gives identical bits, and both CSVs print floats in
//! shortest round-trip form; any difference at all means the call sequences differ.
//!
//! Needs `cc`, dist/fmi2 (scripts/build_fmus.sh) and the venv (scripts/setup_venv.sh).

mod common;

use common::{dist_fmu, root};
use drillcosim::algorithm::Stats;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

/// Load parameters of the scenarios (also set in the TOML).
const C_LOAD: f64 = 0.5; // N·m·s/rad
const TAU: f64 = 0.05; // s
/// Chain: the default (lab-scale) inertias, stiffer links, and these ground dampers.
const C_TOP: f64 = 0.01; // N·m·s/rad
const C_BHA: f64 = 0.02; // N·m·s/rad
const T_DRIVE: f64 = 1.0; // N·m
const STEP: f64 = 1e-2; // s
const STOP: f64 = 30.0; // s

fn python() -> PathBuf {
    let p = root().join(".venv/bin/python");
    assert!(
        p.is_file(),
        "{} missing: run scripts/setup_venv.sh",
        p.display()
    );
    p
}

/// Compiles torque_source.c into `dir` and packs `dir/TorqueSource.fmu`.
fn build_torque_source(dir: &Path) -> PathBuf {
    common::build_c_fmu(dir, "third_party", "torque_source.c", "TorqueSource")
}

/// A scenario coupling the chain (declared first: it leads the Gauss–Seidel cycle) and the load.
fn write_scenario(
    dir: &Path,
    name: &str,
    load: &Path,
    algorithm: &str,
    iterations: usize,
    step: f64,
    every: usize,
) -> PathBuf {
    let text = format!(
        r#"description = "TorsionChain + a third-party C FMU (TorqueSource) as the bit load"
connections = ["chain.omega -> load.w", "load.T -> chain.T_bit"]

[simulation]
start = 0.0
stop = {STOP:?}
step = {step:?}
algorithm = "{algorithm}"
iterations = {iterations}
tolerance = 1e-8

[fmus.chain]
path = '{chain}'
[fmus.chain.start]
initial_twist = 0.0
T_drive = {T_DRIVE:?}
K_t = 20.0
K_b = 20.0
C_t = 0.05
C_b = 0.05
c_top = {C_TOP:?}
c_bha = {C_BHA:?}

[fmus.load]
path = '{load}'
[fmus.load.start]
c = {C_LOAD:?}
tau = {TAU:?}
T0 = 0.0
n_sub = 8

[output]
every = {every}
variables = ["chain.Omega", "chain.omega", "chain.T_bit", "chain.P_in", "load.w", "load.T", "load.P"]
"#,
        chain = dist_fmu("TorsionChain.fmu").display(),
        load = load.display(),
    );
    let p = dir.join(format!("{name}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

/// Column indices in the recorded CSV (time first).
const OMEGA_TOP: usize = 1;
const OMEGA: usize = 2;
const T_BIT: usize = 3;
const P_IN: usize = 4;
const LOAD_W: usize = 5;
const LOAD_T: usize = 6;
const LOAD_P: usize = 7;

struct Table {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn read_csv(path: &Path) -> Table {
    let mut r = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|rec| {
            rec.unwrap()
                .iter()
                .map(|x| x.parse::<f64>().unwrap())
                .collect()
        })
        .collect();
    Table { header, rows }
}

fn run_drillcosim(scenario: &Path, out: &Path) -> Stats {
    let plan = drillcosim::scenario::load(scenario).unwrap();
    drillcosim::run(&plan, &Default::default(), out, &mut |_| {})
        .unwrap()
        .stats
}

fn spawn_pymaster(scenario: &Path, out: &Path) -> Child {
    let script = root().join("scripts/pymaster.py");
    assert!(script.is_file(), "{} missing", script.display());
    Command::new(python())
        .arg(script)
        .arg(scenario)
        .arg("--out")
        .arg(out)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Waits for pymaster; returns its stdout.
fn finish(child: Child) -> String {
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "pymaster failed:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Largest |difference| between the two results; panics on a different shape.
fn max_difference(a: &Table, b: &Table) -> f64 {
    assert_eq!(a.header, b.header);
    assert_eq!(a.rows.len(), b.rows.len());
    let mut worst = 0.0f64;
    for (ra, rb) in a.rows.iter().zip(&b.rows) {
        assert_eq!(ra.len(), rb.len());
        for (x, y) in ra.iter().zip(rb) {
            worst = worst.max((x - y).abs());
        }
    }
    worst
}

/// Runs `scenario` with drillcosim and pymaster (in parallel) and requires identical numbers.
fn cross_check(dir: &Path, scenario: &Path) -> (Table, Stats, String) {
    let py_out = dir.join("pymaster.csv");
    let rs_out = dir.join("drillcosim.csv");
    let child = spawn_pymaster(scenario, &py_out);
    let stats = run_drillcosim(scenario, &rs_out);
    let py_stdout = finish(child);
    let (rs, py) = (read_csv(&rs_out), read_csv(&py_out));
    assert_eq!(rs.rows.len(), (STOP / STEP).round() as usize + 1);
    let d = max_difference(&rs, &py);
    eprintln!("{}: drillcosim vs fmpy max |Δ| = {d:e}", scenario.display());
    assert_eq!(d, 0.0, "drillcosim and pymaster differ");
    (rs, stats, py_stdout)
}

/// The load's equation over one step with its input held at `w`: the exact solution of
/// dT/dt = (−c·w − T)/τ (the FMU's RK4 substeps agree with it to ~1e-9).
fn lag_step(t_before: f64, w: f64, h: f64) -> f64 {
    -C_LOAD * w + (t_before + C_LOAD * w) * (-h / TAU).exp()
}

/// The load law in the coupled rows: each recorded torque follows from the previous one with
/// the speed the load was given over the step (recorded as load.w), and P = T·w.
fn check_load_law(t: &Table) {
    for k in 0..t.rows.len() - 1 {
        let (a, b) = (&t.rows[k], &t.rows[k + 1]);
        let expect = lag_step(a[LOAD_T], b[LOAD_W], STEP);
        let scale = 1.0 + b[LOAD_T].abs() + C_LOAD * b[LOAD_W].abs();
        assert!(
            (b[LOAD_T] - expect).abs() <= 1e-8 * scale,
            "t = {}: T = {}, the lag law gives {expect}",
            b[0],
            b[LOAD_T]
        );
        assert_eq!(b[LOAD_P], b[LOAD_T] * b[LOAD_W], "P = T·w at t = {}", b[0]);
    }
}

/// After the spin-up, constant T_drive is balanced by the load and the chain's ground dampers
/// (the link dashpots carry no torque at a common speed): ω = T_drive/(c + c_top + c_bha).
fn check_steady_state(t: &Table) {
    let last = t.rows.last().unwrap();
    let omega = T_DRIVE / (C_LOAD + C_TOP + C_BHA);
    for (col, what) in [(OMEGA_TOP, "Omega"), (OMEGA, "omega"), (LOAD_W, "load.w")] {
        assert!(
            (last[col] - omega).abs() <= 1e-9 * omega,
            "{what} = {} at the end, balance gives {omega}",
            last[col]
        );
    }
    assert!((last[LOAD_T] + C_LOAD * omega).abs() <= 1e-9);
    // Power in = power dissipated by the ground dampers (the load's share is T_bit·omega).
    let p_ground = (C_TOP + C_BHA) * omega * omega;
    assert!(
        (last[P_IN] - p_ground).abs() <= 1e-8,
        "P_in = {}, expected {p_ground}",
        last[P_IN]
    );
    // It did spin up: at t = 1 s the string is well under way but not there yet.
    let one = &t.rows[(1.0 / STEP).round() as usize];
    assert!(one[OMEGA_TOP] > 0.2 * omega && one[OMEGA_TOP] < 0.95 * omega);
}

#[test]
fn fmpy_validates_the_c_fmu_and_simulates_its_lag() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = build_torque_source(dir.path());
    // fmpy: schema/model-structure validation, its own simulate_fmu (input held at w = 2),
    // and a few FMI calls through FMU2Slave (version, platform, state round trip, serialise).
    let snippet = r#"
import math, sys, shutil
import fmpy
from fmpy.validation import validate_fmu
from fmpy.fmi2 import FMU2Slave
fmu = sys.argv[1]
print("problems", validate_fmu(fmu))
r = fmpy.simulate_fmu(fmu, start_values={"w": 2.0, "T0": 0.3, "n_sub": 4}, stop_time=0.5,
                      output_interval=0.01)
err = max(abs(T - (-0.5 * 2.0 + (0.3 + 0.5 * 2.0) * math.exp(-t / 0.05)))
          for t, T in zip(r["time"], r["T"]))
print("lag_error", err)
md = fmpy.read_model_description(fmu)
d = fmpy.extract(fmu)
s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="TorqueSource", instanceName="x")
s.instantiate()
print("version", s.getVersion(), "platform", s.getTypesPlatform())
s.setupExperiment(startTime=0.0)
s.setReal([1], [3.0])
s.enterInitializationMode(); s.exitInitializationMode()
s.doStep(0.0, 0.1)
st = s.getFMUstate()
s.doStep(0.1, 0.1); a = s.getReal([2])[0]
s.setFMUstate(st)
s.doStep(0.1, 0.1); b = s.getReal([2])[0]
print("rollback_equal", a == b, a)
try:
    s.serializeFMUstate(st); print("serialize", "accepted")
except Exception:
    print("serialize", "refused")
try:
    s.doStep(0.0, 0.1); print("wrong_time", "accepted")
except Exception:
    print("wrong_time", "refused")
s.freeFMUstate(st); s.terminate(); s.freeInstance(); shutil.rmtree(d, ignore_errors=True)
"#;
    let out = Command::new(python())
        .args(["-c", snippet])
        .arg(&fmu)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    eprintln!("{text}");
    let field = |key: &str| {
        text.lines()
            .find_map(|l| l.strip_prefix(key).map(|v| v.trim().to_string()))
            .unwrap_or_else(|| panic!("no {key} in\n{text}"))
    };
    assert_eq!(field("problems"), "[]", "fmpy validation");
    // RK4, 4 substeps of 2.5 ms per 10 ms step, τ = 50 ms: error ~ (h/τ)^5/120 per substep.
    let lag: f64 = field("lag_error").parse().unwrap();
    assert!(lag < 1e-7, "fmpy simulate_fmu: lag error {lag}");
    assert_eq!(field("version"), "2.0 platform default");
    assert!(field("rollback_equal").starts_with("True"));
    assert_eq!(field("serialize"), "refused");
    assert_eq!(field("wrong_time"), "refused");
}

#[test]
fn gauss_seidel_with_the_c_fmu_matches_fmpy_and_the_balance() {
    let dir = tempfile::tempdir().unwrap();
    let load = build_torque_source(dir.path());
    let s = write_scenario(dir.path(), "gs", &load, "gauss-seidel", 1, STEP, 1);
    let (t, stats, _) = cross_check(dir.path(), &s);
    assert_eq!(stats.unconverged, 0);
    // Gauss–Seidel order chain, load: the chain steps on load.T(t_k), the load on omega(t_k+1).
    for k in 0..t.rows.len() - 1 {
        let (a, b) = (&t.rows[k], &t.rows[k + 1]);
        assert_eq!(b[T_BIT], a[LOAD_T], "chain.T_bit at t = {}", b[0]);
        assert_eq!(b[LOAD_W], b[OMEGA], "load.w at t = {}", b[0]);
    }
    assert_eq!(t.rows[0][LOAD_W], t.rows[0][OMEGA]); // initial propagation
    check_load_law(&t);
    check_steady_state(&t);
}

#[test]
fn jacobi_with_the_c_fmu_matches_fmpy() {
    let dir = tempfile::tempdir().unwrap();
    let load = build_torque_source(dir.path());
    let s = write_scenario(dir.path(), "jacobi", &load, "jacobi", 1, STEP, 1);
    let (t, _, _) = cross_check(dir.path(), &s);
    // Jacobi: both step on the other's outputs at t_k.
    for k in 0..t.rows.len() - 1 {
        let (a, b) = (&t.rows[k], &t.rows[k + 1]);
        assert_eq!(b[T_BIT], a[LOAD_T], "chain.T_bit at t = {}", b[0]);
        assert_eq!(b[LOAD_W], a[OMEGA], "load.w at t = {}", b[0]);
    }
    check_load_law(&t);
    check_steady_state(&t);
}

#[test]
fn iterative_coupling_with_the_c_fmu_matches_fmpy_and_is_more_accurate() {
    let dir = tempfile::tempdir().unwrap();
    let load = build_torque_source(dir.path());
    let s = write_scenario(dir.path(), "iter", &load, "jacobi", 5, STEP, 1);
    let (t, stats, py_stdout) = cross_check(dir.path(), &s);
    // The same number of steps hit the 5-sweep cap in both masters.
    assert!(
        py_stdout.contains(&format!("{} step(s) not converged", stats.unconverged)),
        "drillcosim: {} unconverged steps; pymaster: {py_stdout}",
        stats.unconverged
    );
    check_steady_state(&t);
    // Against a 10× finer Gauss–Seidel run (drillcosim only), the iterated coupling at h is far
    // more accurate than plain Jacobi at h (which lags one step in both directions).
    let fine = write_scenario(
        dir.path(),
        "fine",
        &load,
        "gauss-seidel",
        1,
        STEP / 10.0,
        10,
    );
    let reference = dir.path().join("fine.csv");
    run_drillcosim(&fine, &reference);
    let jac = write_scenario(dir.path(), "jac", &load, "jacobi", 1, STEP, 1);
    let jac_out = dir.path().join("jac.csv");
    run_drillcosim(&jac, &jac_out);
    let (reference, jacobi) = (read_csv(&reference), read_csv(&jac_out));
    let error = |r: &Table| {
        r.rows
            .iter()
            .zip(&reference.rows)
            .map(|(a, b)| (a[OMEGA] - b[OMEGA]).abs())
            .fold(0.0, f64::max)
    };
    let (e_iter, e_jac) = (error(&t), error(&jacobi));
    eprintln!("max |omega − fine reference|: iterative {e_iter:e}, Jacobi {e_jac:e}");
    assert!(e_iter < 0.1 * e_jac, "iterative {e_iter} vs Jacobi {e_jac}");
}
