//! `drillcosim analyze` end to end on a CSV it did not write: the numbers it prints and the
//! plots it writes.

use std::path::Path;
use std::process::Command;

fn drillcosim(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_drillcosim"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `drillcosim analyze <what> <csv> -c <column> <extra…> [--out <out>]`.
fn analyze(
    what: &str,
    csv: &Path,
    column: &str,
    extra: &[&str],
    out: Option<&Path>,
) -> (bool, String, String) {
    let mut args = vec!["analyze", what, csv.to_str().unwrap(), "-c", column];
    args.extend_from_slice(extra);
    if let Some(o) = out {
        args.extend(["--out", o.to_str().unwrap()]);
    }
    drillcosim(&args)
}

#[test]
fn spectrum_bands_and_poincare_from_a_foreign_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("signal.csv");
    // 0.5 Hz amplitude 2 (stick-slip band) and 3 Hz amplitude 0.5 (loading band), 100 Hz, 40 s.
    let mut text = String::from("t,torque (N.m)\n");
    for k in 0..4000 {
        let t = k as f64 * 0.01;
        let y = 2.0 * (std::f64::consts::TAU * 0.5 * t).sin()
            + 0.5 * (std::f64::consts::TAU * 3.0 * t).sin();
        text.push_str(&format!("{t},{y}\n"));
    }
    std::fs::write(&csv, text).unwrap();
    let out = dir.path().join("plots");
    let (ok, stdout, stderr) = analyze("spectrum", &csv, "torque", &[], Some(&out));
    assert!(ok, "{stderr}");
    // The two largest peaks, frequency and amplitude, in that order (Hann, 0.025 Hz bins: the
    // tones sit on bins, so the corrected amplitudes are within 1 %).
    let peaks: Vec<(f64, f64)> = stdout
        .lines()
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|w| w.parse().ok())
                .collect();
            (v.len() == 2).then(|| (v[0], v[1]))
        })
        .collect();
    assert!(peaks.len() >= 2, "{stdout}");
    assert!(
        (peaks[0].0 - 0.5).abs() < 0.01 && (peaks[0].1 - 2.0).abs() < 0.02,
        "{peaks:?}"
    );
    assert!(
        (peaks[1].0 - 3.0).abs() < 0.01 && (peaks[1].1 - 0.5).abs() < 0.005,
        "{peaks:?}"
    );
    for ext in ["png", "svg"] {
        let p = out.join(format!("signal_torque_spectrum.{ext}"));
        assert!(
            std::fs::metadata(&p)
                .map(|m| m.len() > 1000)
                .unwrap_or(false),
            "{} missing",
            p.display()
        );
    }
    let (ok, stdout, stderr) = analyze("bands", &csv, "torque", &[], None);
    assert!(ok, "{stderr}");
    // Power splits as amplitude²: 4 : 0.25 → 94.1 % below 1 Hz, 5.9 % in 1–5 Hz.
    let frac = |band: &str| -> f64 {
        let line = stdout.lines().find(|l| l.contains(band)).unwrap();
        line.split_whitespace()
            .rev()
            .nth(1)
            .unwrap()
            .parse()
            .unwrap()
    };
    assert!((frac("stick-slip") - 94.12).abs() < 0.5, "{stdout}");
    assert!((frac("loading") - 5.88).abs() < 0.5, "{stdout}");
    // Stroboscopic at the 2 s period of the slow tone: the 3 Hz tone repeats too → period 1.
    let (ok, stdout, stderr) = analyze("poincare", &csv, "torque", &["--period", "2"], Some(&out));
    assert!(ok, "{stderr}");
    assert!(stdout.contains("period-1"), "{stdout}");
    // A column that is not there: a clear error listing what is, exit code 2.
    let (ok, _, stderr) = analyze("spectrum", &csv, "rpm", &[], None);
    assert!(
        !ok && stderr.contains("rpm") && stderr.contains("torque"),
        "{stderr}"
    );
}

#[test]
fn chaos_metrics_of_the_logistic_map_and_the_risk_index() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("logistic.csv");
    // x_{n+1} = 4 x_n (1 − x_n): LLE = ln 2 per iteration; one iteration per "second".
    let mut text = String::from("time [s],x [1]\n");
    let mut x: f64 = 0.3141;
    for n in 0..6000 {
        text.push_str(&format!("{n},{x}\n"));
        x = 4.0 * x * (1.0 - x);
    }
    std::fs::write(&csv, text).unwrap();
    let out = dir.path().join("plots");
    let (ok, stdout, stderr) = analyze(
        "chaos",
        &csv,
        "x",
        &["--tau", "1", "--m", "2", "--theiler", "1"],
        Some(&out),
    );
    assert!(ok, "{stderr}");
    let line = stdout
        .lines()
        .find(|l| l.contains("largest Lyapunov exponent"))
        .unwrap();
    let lle: f64 = line
        .split(':')
        .nth(1)
        .unwrap()
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap();
    // The library's own validation holds Rosenstein to ±5 % of ln 2 on this map.
    assert!(
        (lle - std::f64::consts::LN_2).abs() < 0.05 * std::f64::consts::LN_2,
        "{stdout}"
    );
    assert!(out.join("logistic_x_lle.png").is_file() && out.join("logistic_x_d2.svg").is_file());
    // Too few samples for the requested embedding: a clear error, no panic. τ beyond its
    // bound: the option named; each within its bound but together too long for the record:
    // the estimators' own message.
    for (tau, m, says) in [("500", "10", "--tau 500"), ("140", "25", "delay vectors")] {
        let (ok, _, stderr) = analyze(
            "chaos",
            &csv,
            "x",
            &["--tau", tau, "--m", m, "--to", "3000"],
            None,
        );
        assert!(
            !ok && stderr.contains(says) && !stderr.contains("panicked"),
            "{stderr}"
        );
    }
    let (ok, stdout, stderr) = analyze(
        "risk",
        &csv,
        "x",
        &["--sets", "3", "--tau", "1", "--m", "2"],
        Some(&out),
    );
    assert!(ok, "{stderr}");
    assert!(stdout.contains("risk index F_r ="), "{stdout}");
}

#[test]
fn chaos_with_no_options_on_the_henon_map() {
    // The case: the old default delay (first MI minimum) was τ = 25 here, LLE 7.7e-4.
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("henon.csv");
    let mut text = String::from("time [s],x [1]\n");
    let (mut x, mut y) = (0.1f64, 0.1f64);
    for n in 0..11_000 {
        let xn = 1.0 - 1.4 * x * x + y;
        y = 0.3 * x;
        x = xn;
        if n >= 1000 {
            text.push_str(&format!("{},{x}\n", n - 1000));
        }
    }
    std::fs::write(&csv, text).unwrap();
    let out = dir.path().join("plots");
    let (ok, stdout, stderr) = analyze("chaos", &csv, "x", &[], Some(&out));
    assert!(ok, "{stderr}");
    assert!(stdout.contains("delay τ = 1 "), "{stdout}");
    let num_after = |key: &str| -> f64 {
        let l = stdout.lines().find(|l| l.contains(key)).unwrap();
        let rest = &l[l.find(key).unwrap() + key.len()..];
        rest.trim_start_matches([':', ' ', '='])
            .split_whitespace()
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    // Literature: LLE 0.4189 per iteration, D2 1.21; the goal tolerances (10 %, 0.15).
    let lle = num_after("exponent (Rosenstein)");
    let d2 = num_after("D2 =");
    assert!((lle - 0.4189).abs() < 0.1 * 0.4189, "{stdout}");
    assert!((d2 - 1.21).abs() < 0.15, "{stdout}");
    assert!(
        stdout.contains("low-dimensional") && stdout.contains("→ stationary"),
        "{stdout}"
    );
    assert!(out.join("henon_x_lle.svg").is_file() && out.join("henon_x_d2.png").is_file());
    // The plots carry the fitted line and the scaling region.
    let svg = std::fs::read_to_string(out.join("henon_x_lle.svg")).unwrap();
    assert!(
        svg.contains("linear region"),
        "no fit in the divergence plot"
    );
    let svg = std::fs::read_to_string(out.join("henon_x_d2.svg")).unwrap();
    assert!(svg.contains("scaling region"), "no fit in the C(r) plot");
}

/// `analyze bifurcation --lle` on a sweep folder written here: a run of the logistic map at
/// r = 4 (one sample per unit time, sampled at --period 1) is called chaotic by the 0–1 test and
/// its LLE comes out near ln 2 per unit time; a period-2 run is called period-2.
#[test]
fn bifurcation_verdicts_and_lle_per_point() {
    let dir = tempfile::tempdir().unwrap();
    let sweep = dir.path().join("sweep");
    std::fs::create_dir(&sweep).unwrap();
    let mut logistic = String::from("time [s],x\n");
    let mut x: f64 = 0.3;
    for k in 0..3000 {
        x = 4.0 * x * (1.0 - x);
        logistic.push_str(&format!("{k},{x}\n"));
    }
    let mut p2 = String::from("time [s],x\n");
    for k in 0..3000 {
        p2.push_str(&format!("{k},{}\n", if k % 2 == 0 { 0.2 } else { 0.7 }));
    }
    std::fs::write(sweep.join("point_0000.csv"), logistic).unwrap();
    std::fs::write(sweep.join("point_0001.csv"), p2).unwrap();
    std::fs::write(
        sweep.join("index.csv"),
        "point,r,file,error\n0,4.0,point_0000.csv,\"\"\n1,3.2,point_0001.csv,\"\"\n",
    )
    .unwrap();
    let out = dir.path().join("plots");
    let (ok, stdout, stderr) = analyze(
        "bifurcation",
        &sweep,
        "x",
        &["--period", "1", "--lle"],
        Some(&out),
    );
    assert!(ok, "{stderr}");
    let lines: Vec<&str> = stdout.lines().filter(|l| l.contains("r = ")).collect();
    assert_eq!(lines.len(), 2, "{stdout}");
    assert!(lines[0].contains("chaotic (0-1 test K = 1.00)"), "{stdout}");
    assert!(
        lines[1].contains("period-2") && lines[1].contains("LLE undefined"),
        "{stdout}"
    );
    let lle: f64 = lines[0]
        .split("LLE ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("{stdout}"));
    // The chaos defaults hold Rosenstein within 10 % of ln 2 on this map (chaos/tests.rs).
    assert!(
        (lle - std::f64::consts::LN_2).abs() < 0.1 * std::f64::consts::LN_2,
        "{stdout}"
    );
}
