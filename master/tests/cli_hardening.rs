//! The command line under abuse: Ctrl-C mid-run, outputs that would overwrite inputs, FMUs
//! whose GUID does not match their binary. Needs dist/fmi2 (scripts/build_fmus.sh).

mod common;

use common::dist_fmu;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A TorsionChain run long enough to be interrupted (10^8 steps).
fn long_scenario(dir: &Path, out: &Path) -> PathBuf {
    let p = dir.join("long.toml");
    std::fs::write(
        &p,
        format!(
            "[simulation]\nstop = 1e5\nstep = 1e-3\n[fmus.chain]\npath = {:?}\n[output]\nfile = {:?}\n",
            dist_fmu("TorsionChain.fmu").display(),
            out.display().to_string()
        ),
    )
    .unwrap();
    p
}

#[cfg(unix)]
#[test]
fn ctrl_c_finishes_the_row_flushes_cleans_up_and_exits_130() {
    let dir = tempfile::tempdir().unwrap();
    let tmp = dir.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let out = dir.path().join("long.csv");
    let scn = long_scenario(dir.path(), &out);
    let mut child = Command::new(env!("CARGO_BIN_EXE_drillcosim"))
        .args(["run", "--quiet", &scn.display().to_string()])
        .env("TMPDIR", &tmp)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the run is under way (rows are being written), then interrupt it.
    let t0 = std::time::Instant::now();
    while std::fs::metadata(&out).map_or(0, |m| m.len()) < 200_000 {
        assert!(t0.elapsed().as_secs() < 120, "the run never got going");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) };
    let status = child.wait().unwrap();
    let mut err = String::new();
    std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(
        err.contains("interrupted") && err.contains("rows kept"),
        "{err}"
    );
    // Every row complete: as many fields as the header, the file ends with a newline.
    let csv = std::fs::read_to_string(&out).unwrap();
    assert!(csv.ends_with('\n'));
    let mut lines = csv.lines();
    let width = lines.next().unwrap().split(',').count();
    let mut rows = 0;
    for l in lines {
        assert_eq!(l.split(',').count(), width, "a cut row: {l:?}");
        assert!(l.split(',').all(|x| x.parse::<f64>().is_ok()), "{l:?}");
        rows += 1;
    }
    assert!(rows > 100, "{rows} rows");
    // The unpacked FMU is gone.
    let left: Vec<_> = std::fs::read_dir(&tmp).unwrap().collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

#[test]
fn a_results_path_that_is_not_a_csv_is_refused_and_the_file_kept() {
    let dir = tempfile::tempdir().unwrap();
    let scn = long_scenario(dir.path(), &dir.path().join("x.csv"));
    let before = std::fs::read(&scn).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_drillcosim"))
        .args([
            "run",
            "--quiet",
            "--out",
            &scn.display().to_string(),
            &scn.display().to_string(),
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_ne!(out.status.code(), Some(0), "{err}");
    assert!(err.contains(".csv"), "{err}");
    assert_eq!(
        std::fs::read(&scn).unwrap(),
        before,
        "the scenario was overwritten"
    );
}

/// `validate` instantiates every FMU: a modelDescription GUID that differs from the binary's
/// is an error there, not a surprise at run time.
#[test]
fn validate_refuses_a_guid_that_differs_from_the_binary() {
    let dir = tempfile::tempdir().unwrap();
    let src = std::fs::read(dist_fmu("TorsionChain.fmu")).unwrap();
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(src)).unwrap();
    let p = dir.path().join("guid.fmu");
    let mut w = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
    for i in 0..z.len() {
        let mut e = z.by_index(i).unwrap();
        let name = e.name().unwrap().to_string();
        let mut data = Vec::new();
        std::io::Read::read_to_end(&mut e, &mut data).unwrap();
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(data).unwrap();
            let at = xml.find("guid=\"{").unwrap() + 7;
            let mut x = xml.into_bytes();
            x[at] = if x[at] == b'0' { b'1' } else { b'0' };
            data = x;
        }
        w.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        w.write_all(&data).unwrap();
    }
    w.finish().unwrap();
    let scn = dir.path().join("s.toml");
    std::fs::write(
        &scn,
        format!(
            "[simulation]\nstop = 1.0\nstep = 0.1\n[fmus.chain]\npath = {:?}\n",
            p.display().to_string()
        ),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_drillcosim"))
        .args(["validate", &scn.display().to_string()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("GUID") && err.contains("s.toml"), "{err}");
}

/// `--count 18446744073709551615` panicked (capacity overflow), 2^40 aborted on allocation,
/// `--jobs 20000` started 16,000 threads: each is now an exit-2 message before anything runs.
#[test]
fn sweep_sizes_beyond_reason_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scn = long_scenario(dir.path(), &dir.path().join("x.csv"));
    let scn = scn.display().to_string();
    let base = [
        "sweep",
        scn.as_str(),
        "--parameter",
        "chain.T_drive",
        "--from",
        "0",
        "--to",
        "1",
    ];
    for (extra, needle) in [
        (["--count", "18446744073709551615"], "--count"),
        (["--count", "1099511627776"], "--count"),
        (["--count", "0"], "--count"),
        (["--jobs", "20000"], "--jobs"),
        (["--ensemble", "0"], "--ensemble"),
        (["--ensemble", "20000"], "--ensemble"),
        (["--periods", "0"], "--periods"),
        (["--periods", "100000000"], "--periods"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_drillcosim"))
            .args(base)
            .args(extra)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {err}");
        assert!(
            err.contains(needle) && !err.contains("panicked"),
            "{extra:?}: {err}"
        );
    }
}

/// `run --stop/--step` replace the scenario's: the same bounds as a scenario's own step.
#[test]
fn run_stop_and_step_overrides_are_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let scn = long_scenario(dir.path(), &dir.path().join("x.csv"));
    let scn = scn.display().to_string();
    for (extra, needle) in [
        (["--step", "1e-300"], "steps"),
        (["--step", "0"], "--step"),
        (["--stop", "-1"], "--stop"),
        (["--stop", "inf"], "--stop"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_drillcosim"))
            .args(["run", scn.as_str()])
            .args(extra)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {err}");
        assert!(
            err.contains(needle) && !err.contains("panicked"),
            "{extra:?}: {err}"
        );
    }
}

/// One run path for every option: `--profile` takes `--set` like a plain run (it was refused),
/// and the profiled result equals the plain one.
#[test]
fn profile_and_set_combine() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu(dir.path(), "delayed_hold", "hold.c", "DelayedHold");
    let scen = dir.path().join("p.toml");
    std::fs::write(
        &scen,
        format!(
            "[simulation]\nstop = 1.0\nstep = 0.01\n[fmus.m]\npath = '{}'\n[output]\nvariables = [\"m.a\"]\n",
            fmu.display()
        ),
    )
    .unwrap();
    let run = |extra: &[&str], csv: &str| {
        let out = dir.path().join(csv);
        let r = Command::new(env!("CARGO_BIN_EXE_drillcosim"))
            .arg("run")
            .arg(&scen)
            .arg("--out")
            .arg(&out)
            .args(["-q", "--set", "m.w=3"])
            .args(extra)
            .output()
            .unwrap();
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        (
            std::fs::read_to_string(out).unwrap(),
            String::from_utf8_lossy(&r.stdout).to_string(),
        )
    };
    let (state_plain, state_profiled) = (dir.path().join("a.txt"), dir.path().join("b.txt"));
    let arg = |p: &Path| p.to_str().unwrap().to_string();
    let (plain, _) = run(&["--save-state", &arg(&state_plain)], "plain.csv");
    let (profiled, json) = run(
        &["--profile", "--save-state", &arg(&state_profiled)],
        "profiled.csv",
    );
    assert_eq!(plain, profiled);
    // --save-state works in a profiled run too (it was refused), with the same end state.
    let state = std::fs::read_to_string(&state_plain).unwrap();
    assert!(!state.is_empty());
    assert_eq!(state, std::fs::read_to_string(&state_profiled).unwrap());
    assert!(json.contains("\"steps\""), "{json}");
    // a = w t with w = 3 by --set: 3 at t = 1 s.
    let last = plain.lines().last().unwrap();
    assert_eq!(last, "1.0,3.0", "{last}");
}
