//! Bad inputs get a clear error naming the file, line, element or variable at fault — and a
//! run that fails keeps the results written so far. Needs dist/fmi2 (scripts/build_fmus.sh).

use drillcosim::fmu_file::FmuFile;
mod common;

use common::dist_fmu;
use drillcosim::scenario;
use drillcosim::slave::Fmu;
use std::io::Write;
use std::path::{Path, PathBuf};

fn zip_with(path: &Path, entries: &[(&str, &[u8])]) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, data) in entries {
        z.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(data).unwrap();
    }
    z.finish().unwrap();
}

fn err_of<T>(r: Result<T, String>) -> String {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => e,
    }
}

fn model_description() -> Vec<u8> {
    std::fs::read(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescriptions/TwoMassTool.xml"),
    )
    .unwrap()
}

#[test]
fn a_truncated_fmu_is_not_a_valid_zip() {
    let dir = tempfile::tempdir().unwrap();
    let bytes = std::fs::read(dist_fmu("TwoMassTool.fmu")).unwrap();
    let p = dir.path().join("cut.fmu");
    std::fs::write(&p, &bytes[..bytes.len() / 3]).unwrap();
    let e = err_of(FmuFile::open(&p));
    assert!(
        e.contains("cut.fmu") && e.contains("not a valid FMU"),
        "{e}"
    );
}

#[test]
fn a_zip_with_path_traversal_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("evil.fmu");
    zip_with(
        &p,
        &[
            ("modelDescription.xml", &model_description()),
            ("../../escaped.txt", b"x"),
        ],
    );
    let e = err_of(FmuFile::open(&p));
    assert!(e.contains("escape") && e.contains("escaped.txt"), "{e}");
    assert!(!dir.path().join("escaped.txt").exists() && !Path::new("/tmp/escaped.txt").exists());
}

#[test]
fn malformed_xml_names_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.fmu");
    zip_with(
        &p,
        &[(
            "modelDescription.xml",
            b"<fmiModelDescription fmiVersion=\"2.0\" modelName=",
        )],
    );
    let e = err_of(FmuFile::open(&p));
    assert!(
        e.contains("bad.fmu!/modelDescription.xml") && e.contains("invalid modelDescription.xml"),
        "{e}"
    );
    // Well-formed but missing a required attribute: the attribute is named.
    zip_with(&p, &[("modelDescription.xml", b"<fmiModelDescription fmiVersion=\"2.0\" modelName=\"x\"><ModelVariables/></fmiModelDescription>")]);
    let e = err_of(FmuFile::open(&p));
    assert!(e.contains("guid"), "{e}");
    // An FMI 2.0 description relabelled 3.0 is read as FMI 3.0, which it is not: the FMI 3.0
    // requirement it misses is named.
    let v3 = String::from_utf8(model_description())
        .unwrap()
        .replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
    zip_with(&p, &[("modelDescription.xml", v3.as_bytes())]);
    let e = err_of(FmuFile::open(&p));
    assert!(
        e.contains("invalid FMI 3.0 modelDescription.xml") && e.contains("instantiationToken"),
        "{e}"
    );
    // A version this importer does not know.
    let v4 = String::from_utf8(model_description())
        .unwrap()
        .replace("fmiVersion=\"2.0\"", "fmiVersion=\"4.0\"");
    zip_with(&p, &[("modelDescription.xml", v4.as_bytes())]);
    let e = err_of(FmuFile::open(&p));
    assert!(
        e.contains("fmiVersion=\"4.0\" is not supported (FMI 2.0 and 3.0)"),
        "{e}"
    );
}

#[test]
fn a_missing_binary_for_this_platform_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("nobin.fmu");
    zip_with(
        &p,
        &[
            ("modelDescription.xml", &model_description()),
            ("binaries/win64/TwoMassTool.dll", b"MZ"),
        ],
    );
    let e = err_of(Fmu::open(&p).map(|_| ()));
    assert!(
        e.contains("no binary for this platform") && e.contains("binaries/linux64/TwoMassTool.so"),
        "{e}"
    );
}

/// A scenario in a temp dir pointing at the real FMUs; returns its path.
fn scenario(dir: &Path, body: &str) -> PathBuf {
    let text = format!(
        "{body}\n[simulation]\nstop = 0.1\nstep = 0.01\n\n[fmus.chain]\npath = \"{}\"\n\n[fmus.bit]\npath = \"{}\"\n[fmus.bit.start]\nlaw = 1\nkinematics = 0\n",
        dist_fmu("TorsionChain.fmu").display(),
        dist_fmu("BitRock.fmu").display()
    );
    let p = dir.join("s.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn load_err(body: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    err_of(scenario::load(&scenario(dir.path(), body)).map(|_| ()))
}

#[test]
fn an_unknown_variable_in_a_connection_names_line_and_variable() {
    let e = load_err(
        "connections = [\n  \"chain.omega -> bit.omega\",\n  \"chain.nope -> bit.omega_top\",\n]",
    );
    assert!(
        e.contains("s.toml:3:") && e.contains("\"nope\"") && e.contains("TorsionChain"),
        "{e}"
    );
    let e = load_err("connections = [\"chain.omega -> drill.omega\"]");
    assert!(e.contains("no instance named \"drill\""), "{e}");
}

#[test]
fn causality_type_and_unit_mismatches_are_errors() {
    let e = load_err("connections = [\"bit.omega -> chain.T_bit\"]");
    assert!(e.contains("bit.omega is a input, not an output"), "{e}");
    let e = load_err("connections = [\"chain.omega -> bit.F_w\"]");
    assert!(
        e.contains("unit mismatch") && e.contains("rad/s") && e.contains("\"N\""),
        "{e}"
    );
    let e = load_err("connections = [\"chain.omega -> bit.omega\", \"chain.Omega -> bit.omega\"]");
    assert!(e.contains("driven twice"), "{e}");
    // A Real where an Integer is declared: the variable and the value are named.
    let dir = tempfile::tempdir().unwrap();
    let p = scenario(dir.path(), "");
    let text = std::fs::read_to_string(&p)
        .unwrap()
        .replace("law = 1", "law = 1.5");
    std::fs::write(&p, text).unwrap();
    let e = err_of(scenario::load(&p).map(|_| ()));
    assert!(
        e.contains("fmus.bit.start.law") && e.contains("Integer") && e.contains("1.5"),
        "{e}"
    );
}

#[test]
fn broken_toml_and_bad_settings_name_the_line() {
    let e = load_err("connections = [\"chain.omega -> bit.omega\"\n");
    assert!(e.contains("s.toml") && e.contains("line"), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let p = scenario(dir.path(), "");
    std::fs::write(
        &p,
        std::fs::read_to_string(&p)
            .unwrap()
            .replace("step = 0.01", "step = -1.0"),
    )
    .unwrap();
    let e = err_of(scenario::load(&p).map(|_| ()));
    assert!(e.contains("s.toml:") && e.contains("step = -1"), "{e}");
    std::fs::write(
        &p,
        std::fs::read_to_string(&p)
            .unwrap()
            .replace("step = -1.0", "step = 0.01\nalgoritm = \"jacobi\""),
    )
    .unwrap();
    let e = err_of(scenario::load(&p).map(|_| ()));
    assert!(e.contains("algoritm"), "unknown keys are errors: {e}");
}

#[test]
fn a_failing_run_names_instance_variable_and_time_and_keeps_results() {
    // An overflowing conversion gain: the BHA starts at rest (0 · 1e308 = 0), so the first
    // rows are fine; once it turns, the bit's speed input becomes infinite and is refused.
    let dir = tempfile::tempdir().unwrap();
    let body = "connections = [\"chain.Omega -> bit.omega_top\", \"bit.T_bit -> chain.T_bit\"]\n\
                [[connection]]\nfrom = \"chain.omega\"\nto = \"bit.omega\"\ngain = 1e308\n";
    let p = scenario(dir.path(), body);
    let plan = scenario::load(&p).unwrap();
    let out = dir.path().join("r.csv");
    let e = err_of(drillcosim::run(&plan, &Default::default(), &out, &mut |_| {}).map(|_| ()));
    assert!(
        e.contains("bit:") && e.contains("omega = -inf") && e.contains("(step from t = "),
        "{e}"
    );
    assert!(e.contains("results so far kept"), "{e}");
    let csv = std::fs::read_to_string(&out).unwrap();
    assert!(csv.starts_with("time [s],chain."), "{csv}");
    assert!(
        csv.lines().count() >= 2,
        "the rows before the failure are kept: {csv}"
    );
}

/// Runs the `drillcosim` binary; returns (exit code, stderr). A crash has no exit code.
fn drillcosim(args: &[&str]) -> (Option<i32>, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_drillcosim"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// An FMU like TwoMassTool.fmu whose binary is replaced by `binary` (and its modelDescription
/// by `xml`, when given).
fn repacked(dir: &Path, name: &str, binary: &[u8], xml: Option<&str>) -> PathBuf {
    let md = model_description();
    let p = dir.join(name);
    zip_with(
        &p,
        &[
            ("modelDescription.xml", xml.map_or(&md[..], str::as_bytes)),
            ("binaries/linux64/TwoMassTool.so", binary),
        ],
    );
    p
}

/// A binary cut to 64 KiB used to kill `info` and `run` with SIGBUS inside dlopen; now it is
/// refused before loading, exit 2, naming the .fmu and the binary.
#[test]
fn a_truncated_or_foreign_binary_is_refused_before_loading() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = std::fs::read(dist_fmu("TwoMassTool.fmu")).unwrap();
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(fmu)).unwrap();
    let mut so = Vec::new();
    std::io::Read::read_to_end(
        &mut z.by_name("binaries/linux64/TwoMassTool.so").unwrap(),
        &mut so,
    )
    .unwrap();
    let cut = repacked(dir.path(), "cut.fmu", &so[..64 << 10], None);
    for cmd in ["info", "validate"] {
        let target = if cmd == "info" {
            cut.display().to_string()
        } else {
            let scn = dir.path().join("s.toml");
            std::fs::write(
                &scn,
                format!(
                    "[simulation]\nstop = 1.0\nstep = 0.1\n[fmus.tool]\npath = {:?}\n",
                    cut.display().to_string()
                ),
            )
            .unwrap();
            scn.display().to_string()
        };
        let (code, err) = drillcosim(&[cmd, &target]);
        assert_eq!(code, Some(2), "{cmd}: {err}");
        assert!(
            err.contains("cut.fmu") && err.contains("TwoMassTool.so") && err.contains("truncated"),
            "{cmd}: {err}"
        );
    }
    let mut arm = so.clone();
    arm[18..20].copy_from_slice(
        &(if cfg!(target_arch = "x86_64") {
            183u16
        } else {
            62
        })
        .to_le_bytes(),
    );
    let foreign = repacked(dir.path(), "arm.fmu", &arm, None);
    let (code, err) = drillcosim(&["info", &foreign.display().to_string()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("arm.fmu") && err.contains("built for"),
        "{err}"
    );
}

/// `modelIdentifier="../../outside"` joined the binary path unchecked: run loaded a library
/// from outside the FMU. FMI requires a C identifier there.
#[test]
fn a_model_identifier_that_is_not_a_c_identifier_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let xml = String::from_utf8(model_description()).unwrap();
    for bad in ["../../outside", "Two Mass", "9lives", ""] {
        let evil = xml.replace(
            "modelIdentifier=\"TwoMassTool\"",
            &format!("modelIdentifier=\"{bad}\""),
        );
        assert_ne!(evil, xml);
        let p = repacked(dir.path(), "evil.fmu", b"", Some(&evil));
        let e = err_of(FmuFile::open(&p).map(|_| ()));
        assert!(
            e.contains("evil.fmu") && e.contains("not a C identifier"),
            "{bad}: {e}"
        );
    }
}

#[test]
fn model_descriptions_that_break_the_standard_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let xml = String::from_utf8(model_description()).unwrap();
    let start = xml.find("<ModelVariables>").unwrap();
    let end = xml.find("</ModelVariables>").unwrap() + "</ModelVariables>".len();
    let cases = [
        (
            format!("{}{}", &xml[..start], &xml[end..]),
            "ModelVariables",
        ),
        (
            xml.replacen("causality=\"parameter\"", "causality=\"sometimes\"", 1),
            "unknown causality",
        ),
        (
            xml.replacen("variability=\"fixed\"", "variability=\"wobbly\"", 1),
            "unknown variability",
        ),
        (
            xml.replacen("<Real start=\"", "<Real start=\"x", 1),
            "not a number",
        ),
        (
            xml.replacen("derivative=\"", "derivative=\"9999", 1),
            "does not index",
        ),
    ];
    for (text, needle) in cases {
        assert_ne!(text, xml, "{needle}: the mutation did not apply");
        let p = repacked(dir.path(), "md.fmu", b"", Some(&text));
        let e = err_of(FmuFile::open(&p).map(|_| ()));
        assert!(e.contains("md.fmu") && e.contains(needle), "{needle}: {e}");
    }
}

/// In every shipped scenario, a bad stop, step or every is reported at the exact line of its
/// key — the first textual match used to win, often a comment. The expected line is found here
/// independently: the one line where the key starts a statement.
#[test]
fn errors_in_shipped_scenarios_name_the_exact_line_of_the_key() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let dist = root.join("dist/fmi2").canonicalize().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let mut checked = 0;
    for entry in std::fs::read_dir(root.join("scenarios")).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        // FMU paths made absolute on their own lines, so the copy keeps every line number.
        let text = std::fs::read_to_string(&p)
            .unwrap()
            .replace("\"../dist/fmi2/", &format!("\"{}/", dist.display()));
        for (key, bad) in [("stop", "-1.0"), ("step", "-1.0"), ("every", "0")] {
            let lines: Vec<&str> = text.lines().collect();
            let hits: Vec<usize> = (0..lines.len())
                .filter(|&i| {
                    let l = lines[i].trim_start();
                    l.strip_prefix(key)
                        .is_some_and(|r| r.trim_start().starts_with('='))
                })
                .collect();
            let [line] = hits[..] else { continue };
            let mut mutated: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            mutated[line] = format!("{key} = {bad}");
            let q = dir.path().join(p.file_name().unwrap());
            std::fs::write(&q, mutated.join("\n")).unwrap();
            let e = err_of(scenario::load(&q).map(|_| ()));
            let want = format!("{}:{}:", q.display(), line + 1);
            assert!(
                e.starts_with(&want),
                "{}: {key}: {e} (want {want})",
                p.display()
            );
            checked += 1;
        }
    }
    assert!(checked >= 20, "only {checked} keys checked");
}

#[test]
fn start_values_outside_their_bounds_and_special_files_are_refused_at_load() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dist_fmu("TwoMassTool.fmu");
    let scn = dir.path().join("s.toml");
    std::fs::write(
        &scn,
        format!("[simulation]\nstop = 1.0\nstep = 0.1\n\n[fmus.tool]\npath = {:?}\n[fmus.tool.start]\n# m1 is the bit mass\nm1 = -5.0\n", fmu.display().to_string()),
    )
    .unwrap();
    let e = err_of(scenario::load(&scn).map(|_| ()));
    assert!(
        e.contains("s.toml:9:") && e.contains("m1") && e.contains("outside"),
        "{e}"
    );
    // A tiny step that would mean 2^64 steps, an absurd iteration cap, a NaN delay gain.
    for (extra, needle) in [
        ("[simulation]\nstop = 1.0\nstep = 5e-324\n", "more than"),
        (
            "[simulation]\nstop = 1.0\nstep = 0.1\niterations = 9223372036854775807\n",
            "iterations",
        ),
    ] {
        std::fs::write(
            &scn,
            format!(
                "{extra}[fmus.tool]\npath = {:?}\n",
                fmu.display().to_string()
            ),
        )
        .unwrap();
        let e = err_of(scenario::load(&scn).map(|_| ()));
        assert!(e.contains("s.toml:") && e.contains(needle), "{e}");
    }
    #[cfg(unix)]
    {
        let fifo = dir.path().join("fifo.toml");
        let c = std::ffi::CString::new(fifo.display().to_string()).unwrap();
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        let e = err_of(scenario::load(&fifo).map(|_| ()));
        assert!(e.contains("not a regular file"), "{e}");
        let e = err_of(FmuFile::open(&fifo).map(|_| ()));
        assert!(e.contains("not a regular file"), "{e}");
    }
}

/// Meaningless algorithm combinations are refused at load with the line of the key: an
/// explicit Gauss–Seidel with iterations > 1 (iterated steps are Jacobi sweeps) and Newton
/// coupling with one iteration. The default algorithm with iterations > 1 stays valid.
#[test]
fn meaningless_algorithm_combinations_are_refused_with_their_line() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dist_fmu("TwoMassTool.fmu");
    let scn = dir.path().join("a.toml");
    let write = |sim: &str| {
        std::fs::write(
            &scn,
            format!(
                "[simulation]\nstop = 1.0\nstep = 0.1\n{sim}\n[fmus.tool]\npath = {:?}\n",
                fmu.display().to_string()
            ),
        )
        .unwrap();
    };
    write("iterations = 3\nalgorithm = \"gauss-seidel\"");
    let e = err_of(scenario::load(&scn).map(|_| ()));
    assert!(
        e.contains("a.toml:5:") && e.contains("gauss-seidel\" with iterations = 3"),
        "{e}"
    );
    write("iteration = \"newton\"");
    let e = err_of(scenario::load(&scn).map(|_| ()));
    assert!(
        e.contains("a.toml:4:") && e.contains("needs iterations > 1"),
        "{e}"
    );
    write("iterations = 3\nalgorithm = \"jacobi\"");
    scenario::load(&scn).unwrap();
    write("iterations = 3");
    scenario::load(&scn).unwrap();
}
