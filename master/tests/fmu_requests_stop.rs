//! An FMU that ends the simulation itself: `tests/stopper/stopper.c`, a hand-written C FMU,
//! returns fmi2Discard with fmi2Terminated at `stop_at` (FMI 2.0 §4.2.3). The master stops there,
//! records the final row at fmi2LastSuccessfulTime, exits 0 and says which instance stopped and
//! when — as fmpy does on the same FMU. A discard without a terminate request, fmi2Pending and
//! fmi2Error are failures (exit 1) that keep every row written before them.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scenario(dir: &Path, fmu: &Path, instances: &[(&str, i32, f64)], every: usize) -> PathBuf {
    let mut text = format!(
        "[simulation]\nstart = 0.0\nstop = 20.0\nstep = 0.1\n\n[output]\nevery = {every}\nvariables = [{}]\n",
        instances
            .iter()
            .map(|(n, _, _)| format!("\"{n}.x\""))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for (name, behaviour, stop_at) in instances {
        text += &format!(
            "\n[fmus.{name}]\npath = '{}'\n[fmus.{name}.start]\nbehaviour = {behaviour}\nstop_at = {stop_at:?}\n",
            fmu.display()
        );
    }
    let p = dir.join("stop.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn run(scenario: &Path, out: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_drillcosim"))
        .arg("run")
        .arg(scenario)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

/// The CSV's rows (header skipped) as numbers.
fn rows(csv: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(csv)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

fn setup(name: &str) -> (PathBuf, PathBuf) {
    let dir = std::env::temp_dir().join(format!("drillcosim_stop_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let fmu = common::build_c_fmu(&dir, "stopper", "stopper.c", "Stopper");
    (dir, fmu)
}

#[test]
fn a_terminate_request_ends_the_run_at_the_last_successful_time() {
    let (dir, fmu) = setup("terminate");
    for every in [1, 4] {
        let out = dir.join(format!("every{every}.csv"));
        let r = run(&scenario(&dir, &fmu, &[("m", 0, 9.05)], every), &out);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(0), "{err}");
        assert!(
            err.contains("m ended the simulation at t = 9.05 s"),
            "{err}"
        );
        let rows = rows(&out);
        // Rows every `every` steps up to 9.0 s, then the final row at 9.05 s.
        let regular = 90 / every + 1;
        assert_eq!(rows.len(), regular + 1, "every = {every}");
        let last = rows.last().unwrap();
        assert_eq!(last[0], 9.05);
        assert!((last[1] - 9.05).abs() < 1e-12, "x = {}", last[1]);
        let before = &rows[rows.len() - 2];
        assert!((before[0] - (regular - 1) as f64 * 0.1 * every as f64).abs() < 1e-9);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_other_units_keep_the_outputs_of_the_last_communication_point() {
    let (dir, fmu) = setup("two");
    let out = dir.join("two.csv");
    let r = run(
        &scenario(&dir, &fmu, &[("a", 0, 9.05), ("b", 0, 100.0)], 1),
        &out,
    );
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(0), "{err}");
    assert!(
        err.contains("a ended the simulation at t = 9.05 s"),
        "{err}"
    );
    let rows = rows(&out);
    let last = rows.last().unwrap();
    assert_eq!(last[0], 9.05);
    assert!((last[1] - 9.05).abs() < 1e-12);
    assert!(
        (last[2] - 9.0).abs() < 1e-12,
        "b as read at t = 9 s: {}",
        last[2]
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn discard_without_terminate_pending_and_error_fail_and_keep_the_rows() {
    let (dir, fmu) = setup("fail");
    for (behaviour, needle) in [
        (1, "returned fmi2Discard without asking to terminate"),
        (
            2,
            "returned fmi2Pending: asynchronous steps are not supported",
        ),
        (3, "fmi2DoStep at t = 9 s returned fmi2Error"),
    ] {
        let out = dir.join(format!("b{behaviour}.csv"));
        let r = run(&scenario(&dir, &fmu, &[("m", behaviour, 9.05)], 1), &out);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(1), "behaviour {behaviour}: {err}");
        assert!(err.contains(needle), "behaviour {behaviour}: {err}");
        let rows = rows(&out);
        assert_eq!(rows.len(), 91, "rows 0 to 9 s kept");
        assert!((rows[90][0] - 9.0).abs() < 1e-9);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// fmpy, on the same FMU, stops at the same time with the same last row.
#[test]
fn fmpy_stops_where_the_master_stops() {
    let python = common::root().join(".venv/bin/python");
    assert!(python.is_file(), "run scripts/setup_venv.sh");
    let (dir, fmu) = setup("fmpy");
    let out = dir.join("master.csv");
    let r = run(&scenario(&dir, &fmu, &[("m", 0, 9.05)], 1), &out);
    assert_eq!(r.status.code(), Some(0));
    let ours = rows(&out);
    let script = format!(
        "import fmpy\nr = fmpy.simulate_fmu(r'{}', stop_time=20.0, step_size=0.1, output_interval=0.1, output=['x'])\nprint(len(r), repr(float(r['time'][-1])), repr(float(r['x'][-1])))\n",
        fmu.display()
    );
    let py = Command::new(python).arg("-c").arg(script).output().unwrap();
    assert!(
        py.status.success(),
        "{}",
        String::from_utf8_lossy(&py.stderr)
    );
    let text = String::from_utf8_lossy(&py.stdout);
    // fmpy prints the FMU's log messages first; the figures are on the last line.
    let f: Vec<f64> = text
        .lines()
        .last()
        .unwrap_or_default()
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(f[0] as usize, ours.len(), "fmpy: {text}");
    assert_eq!(f[1], ours.last().unwrap()[0]);
    assert_eq!(f[2], ours.last().unwrap()[1]);
    let _ = std::fs::remove_dir_all(&dir);
}
