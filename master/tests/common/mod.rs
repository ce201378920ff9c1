//! Helpers shared by the master's integration tests.
#![allow(dead_code)] // each test binary uses its own subset

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `drillcosim` CLI built with these tests.
pub fn drillcosim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_drillcosim"))
        .args(args)
        .output()
        .unwrap()
}

/// A finished command's standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// `dist/fmi2/<name>`, built by scripts/build_fmus.sh.
pub fn dist_fmu(name: &str) -> PathBuf {
    let p = root().join("dist/fmi2").join(name);
    assert!(
        p.is_file(),
        "{} missing: run scripts/build_fmus.sh",
        p.display()
    );
    p
}

/// Compiles the hand-written C FMU `tests/<dir>/<c_file>` with its `modelDescription.xml` (and
/// the files of `tests/<dir>/resources`, if any) into `out/<identifier>.fmu` (linux64 binary).
/// Warnings fail the test: the C is held to -Wall -Wextra.
pub fn build_c_fmu(out: &Path, dir: &str, c_file: &str, identifier: &str) -> PathBuf {
    build_c_fmu_in(out, dir, c_file, identifier, "linux64")
}

/// [`build_c_fmu`] for an FMI 3.0 FMU: the binary goes to FMI 3.0's `binaries/x86_64-linux`.
pub fn build_c_fmu3(out: &Path, dir: &str, c_file: &str, identifier: &str) -> PathBuf {
    build_c_fmu_in(out, dir, c_file, identifier, "x86_64-linux")
}

fn build_c_fmu_in(
    out: &Path,
    dir: &str,
    c_file: &str,
    identifier: &str,
    platform: &str,
) -> PathBuf {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(dir);
    let so = out.join(format!("{identifier}.so"));
    let cc = Command::new("cc")
        .args([
            "-shared", "-fPIC", "-O2", "-std=c99", "-Wall", "-Wextra", "-o",
        ])
        .arg(&so)
        .arg(src.join(c_file))
        .arg("-lm")
        .output()
        .expect("cannot run cc (a C compiler is needed for this test)");
    assert!(
        cc.status.success(),
        "cc failed:\n{}",
        String::from_utf8_lossy(&cc.stderr)
    );
    assert!(
        cc.stderr.is_empty(),
        "cc warnings:\n{}",
        String::from_utf8_lossy(&cc.stderr)
    );
    let fmu = out.join(format!("{identifier}.fmu"));
    let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let mut files = vec![
        (
            "modelDescription.xml".to_string(),
            src.join("modelDescription.xml"),
        ),
        (format!("binaries/{platform}/{identifier}.so"), so),
    ];
    if let Ok(dir) = std::fs::read_dir(src.join("resources")) {
        for e in dir {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            files.push((format!("resources/{name}"), p));
        }
    }
    for (name, file) in files {
        z.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(&std::fs::read(file).unwrap()).unwrap();
    }
    z.finish().unwrap();
    fmu
}

/// Method of steps for ẋ = −x(t − 1), x = 1 for t ≤ 0, exact:
/// x(t) = Σ_{k=0}^{n} (−1)^k (t − (k−1))^k / k! on [n−1, n].
pub fn method_of_steps(t: f64) -> f64 {
    let n = t.floor() as i32 + 1;
    let mut sum = 0.0;
    let mut fact = 1.0;
    for k in 0..=n {
        if k > 0 {
            fact *= k as f64;
        }
        let s = t - (k - 1) as f64;
        if s >= 0.0 {
            sum += (-1f64).powi(k) * s.powi(k) / fact;
        }
    }
    sum
}
