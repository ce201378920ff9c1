//! `drillcosim analyze` refuses what it cannot do with an exit-2 error that says why, instead
//! of panicking, blocking or allocating without bound: delays, dimensions and windows outside
//! what the record supports, section periods below a sample, FIFOs, broken and short CSVs.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

/// Runs the binary; (exit code, stderr). A child still running after 60 s is killed and the
/// test fails (the FIFO case must not block) — a hang guard, not a timing threshold.
fn drillcosim(args: &[&str]) -> (Option<i32>, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_drillcosim"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    for _ in 0..600 {
        if let Some(status) = child.try_wait().unwrap() {
            let out = child.wait_with_output().unwrap();
            return (
                status.code(),
                String::from_utf8_lossy(&out.stderr).into_owned(),
            );
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    child.kill().unwrap();
    panic!("drillcosim {args:?} did not finish");
}

/// Exit 2, no panic, and every `needles` in the message.
fn refused(args: &[&str], needles: &[&str]) {
    let (code, err) = drillcosim(args);
    assert_eq!(code, Some(2), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {n:?} not in {err}");
    }
}

/// A 3000-sample chaotic series (the logistic map at r = 4, one sample per time unit).
fn logistic_csv(path: &Path) {
    let mut text = String::from("time [s],x\n");
    let mut x: f64 = 0.3;
    for k in 0..3000 {
        x = 4.0 * x * (1.0 - x);
        text.push_str(&format!("{k},{x}\n"));
    }
    std::fs::write(path, text).unwrap();
}

#[test]
fn chaos_options_outside_the_record_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("logistic.csv");
    logistic_csv(&csv);
    let c = csv.to_str().unwrap();
    let out = dir.path().join("plots");
    let o = out.to_str().unwrap();
    let base = ["analyze", "chaos", c, "-c", "x", "--out", o];
    let with = |extra: &[&'static str]| -> Vec<&str> {
        base.iter().copied().chain(extra.iter().copied()).collect()
    };
    refused(&with(&["--tau", "0"]), &["--tau 0", "between 1 and 150"]);
    refused(&with(&["--tau", "1000000"]), &["--tau 1000000"]);
    refused(&with(&["--m", "0"]), &["--m 0"]);
    refused(&with(&["--m", "1000"]), &["--m 1000"]);
    refused(&with(&["--theiler", "100000"]), &["--theiler 100000"]);
    refused(&with(&["--every", "0"]), &["--every 0"]);
    refused(&with(&["--every", "1000"]), &["--every 1000"]);
    // The risk index: too many sets for the record, bad delay.
    let risk = |extra: &[&'static str]| -> Vec<&str> {
        ["analyze", "risk", c, "-c", "x", "--out", o]
            .iter()
            .copied()
            .chain(extra.iter().copied())
            .collect()
    };
    refused(&risk(&["--sets", "100"]), &["--sets 100"]);
    refused(&risk(&["--tau", "0", "--m", "2"]), &["--tau 0"]);
    refused(&risk(&["--tau", "1", "--m", "0"]), &["--m 0"]);
    // And the defaults still work on the same file.
    let (code, err) = drillcosim(&base);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn section_periods_windows_and_spectrogram_settings_are_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("logistic.csv");
    logistic_csv(&csv);
    let c = csv.to_str().unwrap();
    let o = dir.path().join("plots");
    let o = o.to_str().unwrap();
    let poincare = |period: &'static str| {
        vec![
            "analyze", "poincare", c, "-c", "x", "--out", o, "--period", period,
        ]
    };
    // A period far below the sample interval would ask for ~1e303 section points.
    refused(&poincare("1e-300"), &["--period 1e-300", "sample interval"]);
    refused(&poincare("0"), &["--period 0"]);
    refused(&poincare("NaN"), &["--period NaN"]);
    refused(&poincare("1e9"), &["--period 1000000000"]);
    // One row per forcing period (a stroboscopic record): the period equals the sample
    // interval up to rounding, and is accepted.
    let strobe = dir.path().join("strobe.csv");
    let p = std::f64::consts::TAU / 2.5;
    let mut text = String::from("time,x\n");
    for k in 0..400 {
        text.push_str(&format!("{:?},{}\n", k as f64 * p, (k % 2) as f64));
    }
    std::fs::write(&strobe, text).unwrap();
    let p_arg = format!("{p:?}");
    let (code, err) = drillcosim(&[
        "analyze",
        "poincare",
        strobe.to_str().unwrap(),
        "-c",
        "x",
        "--out",
        o,
        "--period",
        &p_arg,
    ]);
    assert_eq!(code, Some(0), "{err}");
    refused(
        &[
            "analyze", "poincare", c, "-c", "x", "--out", o, "--plane", "x=inf",
        ],
        &["--plane x=inf"],
    );
    refused(
        &[
            "analyze", "spectrum", c, "-c", "x", "--out", o, "--from", "10", "--to", "5",
        ],
        &["--from 10 --to 5"],
    );
    for (opt, value) in [
        ("--segment", "0"),
        ("--segment", "1e-9"),
        ("--segment", "1e12"),
        ("--overlap", "1"),
        ("--fmax", "-1"),
    ] {
        let arg = format!("{opt}={value}");
        refused(
            &["analyze", "spectrogram", c, "-c", "x", "--out", o, &arg],
            &[opt],
        );
    }
    refused(
        &["analyze", "bands", c, "-c", "x", "--band", "a:5:1"],
        &["--band a:5:1"],
    );
}

#[test]
fn fifos_broken_and_short_csvs_are_exit_2_errors_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = d.join("plots");
    let o = o.to_str().unwrap();
    let spectrum = |file: &Path| {
        let (code, err) = drillcosim(&[
            "analyze",
            "spectrum",
            file.to_str().unwrap(),
            "-c",
            "x",
            "--out",
            o,
        ]);
        assert_eq!(code, Some(2), "{}: {err}", file.display());
        assert!(!err.contains("panicked"), "{err}");
        assert!(
            err.contains(&file.display().to_string()),
            "{}: {err}",
            file.display()
        );
        err
    };
    // A FIFO: refused without opening it (opening would wait for a writer forever).
    let fifo = d.join("pipe.csv");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    // SAFETY: mkfifo on a path we own, NUL-terminated.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let err = spectrum(&fifo);
    assert!(err.contains("not a regular file"), "{err}");
    // A folder.
    let err = spectrum(d);
    assert!(err.contains("not a regular file"), "{err}");
    // A missing file.
    spectrum(&d.join("missing.csv"));
    // A bad value: line and column named.
    let bad = d.join("bad.csv");
    std::fs::write(&bad, "time,x\n0,1\n0.1,2\n0.2,abc\n0.3,4\n").unwrap();
    let err = spectrum(&bad);
    assert!(
        err.contains("line 4") && err.contains("column x") && err.contains("abc"),
        "{err}"
    );
    // A ragged row.
    let ragged = d.join("ragged.csv");
    std::fs::write(&ragged, "time,x\n0,1\n0.1\n0.2,3\n").unwrap();
    let err = spectrum(&ragged);
    assert!(err.contains("line 3"), "{err}");
    // Header only, one row, an empty file, invalid UTF-8, a truncated last line.
    for (name, bytes) in [
        ("header.csv", b"time,x\n".to_vec()),
        ("one_row.csv", b"time,x\n0,1\n".to_vec()),
        ("empty.csv", Vec::new()),
        (
            "binary.csv",
            vec![0xff, 0xfe, 0x00, 0x12, b'\n', 0x80, b',', 0x81],
        ),
    ] {
        let p = d.join(name);
        std::fs::write(&p, bytes).unwrap();
        spectrum(&p);
    }
    // Time steps so uneven that resampling at the median step would explode: refused.
    let uneven = d.join("uneven.csv");
    let mut text = String::from("time,x\n");
    for k in 0..10 {
        text.push_str(&format!("{},{k}\n", k as f64 * 1e-9));
    }
    text.push_str("1e6,0\n");
    std::fs::write(&uneven, text).unwrap();
    let err = spectrum(&uneven);
    assert!(err.contains("resample"), "{err}");
    // A sweep folder whose index.csv is a FIFO.
    let sweep = d.join("sweep");
    std::fs::create_dir(&sweep).unwrap();
    let c = std::ffi::CString::new(sweep.join("index.csv").to_str().unwrap()).unwrap();
    // SAFETY: as above.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    refused(
        &[
            "analyze",
            "bifurcation",
            sweep.to_str().unwrap(),
            "-c",
            "x",
            "--out",
            o,
        ],
        &["index.csv", "not a regular file"],
    );
}
