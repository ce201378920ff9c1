//! SSP 1.0 in and out (`drillcosim run system.ssp`, `drillcosim export`):
//! * a scenario with master-only couplings (seed000_external: a delay and a constraint)
//!   exported and run as `.ssp` writes the CSV of the TOML run byte for byte (the annotation
//!   carries them; the same scenario loader resolves both);
//! * SSPs written by hand from the SSP 1.0 schema (master/tests/ssp/): resource and inline
//!   .ssv, system-level bindings with a prefix, parameter and connection unit conversion,
//!   geometry and foreign annotations; each equals its TOML twin byte for byte;
//! * clear errors for what is not supported, naming the element and `file:line`, and for
//!   broken packages.
//!
//! Needs dist/fmi2 (scripts/build_fmus.sh) and `cc` (the rpm fixture FMU).

mod common;

use common::{dist_fmu, root};
use std::io::Write;
use std::path::{Path, PathBuf};

fn fixture(rel: &str) -> PathBuf {
    root().join("master/tests/ssp").join(rel)
}

/// Zips `files` (name in the package, file on disk) into `out`.
fn zip(out: &Path, files: &[(&str, PathBuf)]) -> PathBuf {
    let mut z = zip::ZipWriter::new(std::fs::File::create(out).unwrap());
    for (name, file) in files {
        z.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(&std::fs::read(file).unwrap()).unwrap();
    }
    z.finish().unwrap();
    out.to_path_buf()
}

/// Zips an SSD text with the chain/bit resources of the hand-written fixture.
fn package(dir: &Path, name: &str, ssd: &str) -> PathBuf {
    let ssd_path = dir.join(format!("{name}.ssd"));
    std::fs::write(&ssd_path, ssd).unwrap();
    zip(
        &dir.join(format!("{name}.ssp")),
        &[
            ("SystemStructure.ssd", ssd_path),
            (
                "resources/chain.ssv",
                fixture("handwritten/resources/chain.ssv"),
            ),
            ("resources/TorsionChain.fmu", dist_fmu("TorsionChain.fmu")),
            ("resources/BitRock.fmu", dist_fmu("BitRock.fmu")),
        ],
    )
}

fn handwritten_ssd() -> String {
    std::fs::read_to_string(fixture("handwritten/SystemStructure.ssd")).unwrap()
}

/// Runs a plan to `out` and returns the CSV bytes.
fn run(plan: &drillcosim::scenario::Plan, out: &Path) -> Vec<u8> {
    drillcosim::run(plan, &Default::default(), out, &mut |_| {}).unwrap();
    std::fs::read(out).unwrap()
}

fn load_err(path: &Path) -> String {
    match drillcosim::ssp::load(path, None) {
        Ok(_) => panic!("{} loaded but should not", path.display()),
        Err(e) => e,
    }
}

#[test]
fn export_then_run_equals_the_toml_run_with_delay_and_constraint() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = root().join("scenarios/seed000_external.toml");
    let ssp = dir.path().join("seed000.ssp");
    drillcosim::ssp::export(&scenario, &ssp).unwrap();
    let mut from_ssp = drillcosim::ssp::load(&ssp, None).unwrap();
    let mut from_toml = drillcosim::scenario::load(&scenario).unwrap();
    // The annotation brought the couplings and settings back.
    assert_eq!(from_ssp.delays.len(), 1);
    assert_eq!(from_ssp.constraints.len(), 1);
    assert_eq!(from_ssp.sim.step, from_toml.sim.step);
    assert_eq!(from_ssp.sim.extrapolation, from_toml.sim.extrapolation);
    assert_eq!(from_ssp.every, 10);
    assert_eq!(from_ssp.description, from_toml.description);
    // 0.4 s (2000 steps) is enough for every coupling to act: the bit cuts from the first step.
    from_ssp.sim.stop = 0.4;
    from_toml.sim.stop = 0.4;
    let a = run(&from_ssp, &dir.path().join("ssp.csv"));
    let b = run(&from_toml, &dir.path().join("toml.csv"));
    assert_eq!(String::from_utf8_lossy(&a).lines().count(), 1 + 201);
    assert!(
        a == b,
        "run seed000.ssp and run seed000_external.toml differ"
    );
}

/// What a plan resolves to, for comparing two plans.
fn resolved(p: &drillcosim::scenario::Plan) -> String {
    let starts: Vec<(String, Vec<(String, f64)>)> = p
        .instances
        .iter()
        .map(|i| {
            (
                i.name.clone(),
                i.starts.iter().map(|(v, x)| (v.name.clone(), *x)).collect(),
            )
        })
        .collect();
    format!(
        "{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{}",
        p.sim,
        starts,
        p.connections,
        p.delays,
        p.constraints,
        p.recorded,
        p.order,
        p.every,
        p.description
    )
}

#[test]
fn every_shipped_scenario_exports_and_reads_back_to_the_same_plan() {
    let dir = tempfile::tempdir().unwrap();
    let mut n = 0;
    for folder in ["scenarios", "tests/python/scenarios"] {
        for entry in std::fs::read_dir(root().join(folder)).unwrap() {
            let toml = entry.unwrap().path();
            if toml.extension().is_none_or(|e| e != "toml") {
                continue;
            }
            let ssp = dir.path().join("x.ssp");
            drillcosim::ssp::export(&toml, &ssp).unwrap_or_else(|e| panic!("{e}"));
            let a = drillcosim::scenario::load(&toml).unwrap();
            let b = drillcosim::ssp::load(&ssp, None).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(resolved(&a), resolved(&b), "{}", toml.display());
            n += 1;
        }
    }
    assert!(n >= 20, "{n} scenarios");
}

#[test]
fn exported_package_reads_back_to_the_same_scenario() {
    // A second export of what the SSP reads as gives the same SSD (a fixed point).
    let dir = tempfile::tempdir().unwrap();
    let first = dir.path().join("a.ssp");
    drillcosim::ssp::export(&root().join("scenarios/seed000_external.toml"), &first).unwrap();
    let text = drillcosim::ssp::to_scenario_text(&first, None).unwrap();
    assert!(
        text.contains("[[delay]]") && text.contains("constraints = "),
        "{text}"
    );
    assert!(
        text.contains("T_bit") && text.contains("delay_source = 2"),
        "{text}"
    );
    let ssd = |p: &Path| {
        let mut z = zip::ZipArchive::new(std::fs::File::open(p).unwrap()).unwrap();
        let mut s = String::new();
        std::io::Read::read_to_string(&mut z.by_name("SystemStructure.ssd").unwrap(), &mut s)
            .unwrap();
        s
    };
    let s = ssd(&first);
    assert!(s.contains("type=\"com.drillcosim.scenario\""));
    assert!(s.contains("<ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"60.0\"/>"));
    assert!(s.contains("source=\"resources/tool.ssv\""));
}

#[test]
fn a_hand_written_ssp_runs_as_its_toml_twin() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = package(dir.path(), "hand", &handwritten_ssd());
    let plan = drillcosim::ssp::load(&ssp, None).unwrap();
    // Step: the smallest FMU DefaultExperiment stepSize (BitRock's); kN and kN.m converted.
    assert_eq!(plan.sim.step, 1e-3);
    let starts: Vec<(String, f64)> = plan
        .instances
        .iter()
        .flat_map(|i| {
            i.starts
                .iter()
                .map(|(v, x)| (format!("{}.{}", i.name, v.name), *x))
        })
        .collect();
    let want = [
        ("chain.params", 1.0),
        ("chain.initial_speed", 8.0),
        ("chain.T_drive", 3500.0),
        ("bit.law", 1.0),
        ("bit.kinematics", 0.0),
        ("bit.F_w", 120000.0),
    ];
    assert_eq!(
        starts,
        want.map(|(k, v)| (k.to_string(), v)).to_vec(),
        "start values from the resource .ssv, the inline sets and the system binding"
    );
    let twin = drillcosim::scenario::load(&fixture("handwritten.toml")).unwrap();
    let a = run(&plan, &dir.path().join("ssp.csv"));
    let b = run(&twin, &dir.path().join("toml.csv"));
    assert!(a == b, "hand-written SSP and its TOML twin differ");

    // The same SSD as a bare .ssd, its FMUs in a folder beside its own (`..`, as libcosim's
    // example SSDs name theirs).
    let bare = dir.path().join("bare");
    std::fs::create_dir_all(bare.join("sys/resources")).unwrap();
    std::fs::create_dir_all(bare.join("fmus")).unwrap();
    let ssd = handwritten_ssd()
        .replace("resources/TorsionChain.fmu", "../fmus/TorsionChain.fmu")
        .replace("resources/BitRock.fmu", "./../fmus/BitRock.fmu");
    std::fs::write(bare.join("sys/system.ssd"), ssd).unwrap();
    for (to, from) in [
        (
            "sys/resources/chain.ssv",
            fixture("handwritten/resources/chain.ssv"),
        ),
        ("fmus/TorsionChain.fmu", dist_fmu("TorsionChain.fmu")),
        ("fmus/BitRock.fmu", dist_fmu("BitRock.fmu")),
    ] {
        std::fs::copy(from, bare.join(to)).unwrap();
    }
    let plan = drillcosim::ssp::load(&bare.join("sys/system.ssd"), None).unwrap();
    assert!(run(&plan, &dir.path().join("bare.csv")) == b);

    // --step wins over the FMUs' default.
    let plan = drillcosim::ssp::load(&ssp, Some(2e-3)).unwrap();
    assert_eq!(plan.sim.step, 2e-3);
}

#[test]
fn a_connection_between_units_is_converted() {
    let dir = tempfile::tempdir().unwrap();
    let load_fmu = common::build_c_fmu(
        dir.path(),
        "ssp/torque_rpm",
        "../../third_party/torque_source.c",
        "TorqueSource",
    );
    let ssp = zip(
        &dir.path().join("rpm.ssp"),
        &[
            ("SystemStructure.ssd", fixture("rpm/SystemStructure.ssd")),
            ("resources/TorsionChain.fmu", dist_fmu("TorsionChain.fmu")),
            ("resources/TorqueSource.fmu", load_fmu.clone()),
        ],
    );
    let plan = drillcosim::ssp::load(&ssp, None).unwrap();
    let c = &plan.connections[0];
    // rad/s → rpm: value_SI = 1 · omega = (pi/30) · w.
    assert_eq!(c.gain, 1.0 / 0.10471975511965977);
    assert_eq!(c.offset, 0.0);
    assert_eq!(plan.connections[1].gain, 1.0);
    // Against the same system in TOML with that gain written out.
    let toml = format!(
        "[simulation]\nstop = 0.2\nstep = 1e-3\nalgorithm = \"jacobi\"\n\n[[connection]]\nfrom = \"chain.omega\"\nto = \"load.w\"\ngain = {:?}\n\n[[connection]]\nfrom = \"load.T\"\nto = \"chain.T_bit\"\n\n[fmus.chain]\npath = {:?}\n[fmus.chain.start]\ninitial_speed = 6.0\nT_drive = 20.0\n\n[fmus.load]\npath = {:?}\n",
        1.0 / 0.10471975511965977,
        dist_fmu("TorsionChain.fmu"),
        load_fmu
    );
    let toml_path = dir.path().join("rpm.toml");
    std::fs::write(&toml_path, toml).unwrap();
    let twin = drillcosim::scenario::load(&toml_path).unwrap();
    let a = run(&plan, &dir.path().join("a.csv"));
    let b = run(&twin, &dir.path().join("b.csv"));
    assert!(a == b);

    // Without the rpm definition the units cannot be converted: refused, naming both.
    let ssd = std::fs::read_to_string(fixture("rpm/SystemStructure.ssd")).unwrap();
    let broken = ssd.replace(
        "    <ssc:Unit name=\"rpm\"><ssc:BaseUnit s=\"-1\" rad=\"1\" factor=\"0.10471975511965977\"/></ssc:Unit>\n",
        "",
    );
    assert_ne!(broken, ssd);
    let p = dir.path().join("norpm.ssd");
    std::fs::write(&p, broken).unwrap();
    let ssp = zip(
        &dir.path().join("norpm.ssp"),
        &[
            ("SystemStructure.ssd", p),
            ("resources/TorsionChain.fmu", dist_fmu("TorsionChain.fmu")),
            ("resources/TorqueSource.fmu", load_fmu),
        ],
    );
    let e = load_err(&ssp);
    assert!(
        e.contains("SystemStructure.ssd:")
            && e.contains("chain.omega -> load.w")
            && e.contains("\"rpm\" is not defined in ssd:Units"),
        "{e}"
    );
}

/// The hand-written SSD with `from` replaced by `to` (which must occur).
fn variant(from: &str, to: &str) -> String {
    let s = handwritten_ssd();
    assert!(s.contains(from), "{from:?} is not in the fixture");
    s.replacen(from, to, 1)
}

/// The 1-based line of the first occurrence of `needle` in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    1 + text[..text.find(needle).unwrap()].matches('\n').count()
}

#[test]
fn unsupported_elements_are_refused_by_name_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let elements = "    <Elements>\n";
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "nested",
            variant(
                elements,
                "    <Elements>\n      <System name=\"sub\"/>\n",
            ),
            "<ssd:System> is not supported: nested systems",
        ),
        (
            "dictionary",
            variant(
                "    <SystemGeometry",
                "    <SignalDictionaries><SignalDictionary name=\"d\"/></SignalDictionaries>\n    <SystemGeometry",
            ),
            "<ssd:SignalDictionaries> is not supported: signal dictionaries",
        ),
        (
            "mapping",
            variant(
                "source=\"resources/chain.ssv\"/>",
                "source=\"resources/chain.ssv\"><ParameterMapping source=\"m.ssm\"/></ParameterBinding>",
            ),
            "<ssd:ParameterMapping> is not supported: parameter mappings (ssm)",
        ),
        (
            "system connectors",
            variant(
                "    <ElementGeometry x1=\"0\"",
                "    <Connectors><Connector name=\"u\" kind=\"input\"/></Connectors>\n    <ElementGeometry x1=\"0\"",
            ),
            "<ssd:Connector> is not supported: connectors of the system itself",
        ),
        (
            "mapping transformation",
            variant(
                "endConnector=\"omega_top\"/>",
                "endConnector=\"omega_top\"><c:IntegerMappingTransformation><c:MapEntry source=\"1\" target=\"2\"/></c:IntegerMappingTransformation></Connection>",
            ),
            "<ssc:IntegerMappingTransformation> is not supported: connection chain.Omega -> bit.omega_top: only ssc:LinearTransformation",
        ),
        (
            "nested ssp",
            variant(
                "source=\"resources/TorsionChain.fmu\"",
                "type=\"application/x-ssp-package\" source=\"resources/TorsionChain.fmu\"",
            ),
            "<ssd:Component> is not supported: component \"chain\" of type \"application/x-ssp-package\"",
        ),
        (
            "model exchange",
            variant("implementation=\"CoSimulation\"", "implementation=\"ModelExchange\""),
            "implementation=\"ModelExchange\"",
        ),
        (
            "string parameter",
            variant(
                "<v:Integer value=\"0\"/>",
                "<v:Enumeration value=\"zero\"/>",
            ),
            "<ssv:Enumeration> parameter \"kinematics\" is not supported",
        ),
        (
            "inout",
            variant(
                "name=\"omega_top\" kind=\"input\"",
                "name=\"omega_top\" kind=\"inout\"",
            ),
            "connector bit.omega_top of kind \"inout\"",
        ),
    ];
    for (what, ssd, want) in cases {
        let p = package(dir.path(), &what.replace(' ', "_"), &ssd);
        let e = load_err(&p);
        eprintln!("{what}: {e}");
        assert!(e.contains(want), "{what}: {e}");
        // The message starts with the SSD's file:line (a number).
        let after = e
            .split("SystemStructure.ssd:")
            .nth(1)
            .unwrap_or_else(|| panic!("{what}: {e}"));
        let line: usize = after
            .split(':')
            .next()
            .unwrap()
            .parse()
            .unwrap_or_else(|_| panic!("{what}: {e}"));
        assert!(
            line > 1 && line <= ssd.lines().count(),
            "{what}: line {line}: {e}"
        );
    }
    // The line is the element's own.
    let ssd = variant(elements, "    <Elements>\n      <System name=\"sub\"/>\n");
    let e = load_err(&package(dir.path(), "line", &ssd));
    let want = line_of(&ssd, "<System name=\"sub\"");
    assert!(e.contains(&format!("SystemStructure.ssd:{want}: ")), "{e}");
}

#[test]
fn wrong_systems_are_refused_with_what_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "unit mismatch",
            variant(
                "<Connector name=\"T_bit\" kind=\"output\"><c:Real unit=\"N.m\"/>",
                "<Connector name=\"T_bit\" kind=\"output\"><c:Real unit=\"N\"/>",
            ),
            "connector bit.T_bit has unit \"N\" but the FMU variable has \"N.m\"",
        ),
        (
            "kind",
            variant(
                "name=\"omega\" kind=\"output\"",
                "name=\"omega\" kind=\"input\"",
            ),
            "connector chain.omega has kind \"input\" but the FMU variable is a output",
        ),
        (
            "unknown parameter",
            variant("name=\"F_w\"", "name=\"F_ww\""),
            "parameter \"F_ww\": component \"bit\" has no variable \"F_ww\"",
        ),
        (
            "parameter unit",
            variant("unit=\"kN\"/></v:Parameter>", "unit=\"kN.s\"/></v:Parameter>"),
            "unit \"kN.s\" is not defined in ssd:Units",
        ),
        (
            "undeclared connector",
            variant(
                "endConnector=\"omega_top\"",
                "endConnector=\"F_w\"",
            ),
            "endConnector=\"F_w\": component \"bit\" declares no such ssd:Connector",
        ),
        (
            "missing fmu",
            variant("resources/BitRock.fmu", "resources/Bit.fmu"),
            "the package has no file \"resources/Bit.fmu\"",
        ),
        (
            "parent path",
            variant("resources/BitRock.fmu", "../BitRock.fmu"),
            "\"../BitRock.fmu\": `..` would leave the package",
        ),
        (
            "annotation field",
            variant(
                "  <Annotations>\n    <c:Annotation type=\"org.example.tool\">",
                "  <Annotations>\n    <c:Annotation type=\"com.drillcosim.scenario\"><s>\n[[delay]]\nfrom = \"chain.omega\"\nto = \"bit.omega\"\ntime = 0.1\nlag = 2\n</s></c:Annotation>\n    <c:Annotation type=\"org.example.tool\">",
            ),
            "SystemStructure.ssd:84: in the com.drillcosim.scenario annotation, at `lag = 2`: unknown field `lag`",
        ),
        (
            "no stop",
            variant(
                "<DefaultExperiment startTime=\"0\" stopTime=\"0.5\"/>",
                "<DefaultExperiment startTime=\"0\"/>",
            ),
            "no ssd:DefaultExperiment stopTime",
        ),
        (
            "version",
            variant("version=\"1.0\" name=\"HandWritten\"", "version=\"2.0\" name=\"HandWritten\""),
            "version \"2.0\": this master reads SSP 1.0",
        ),
        (
            "annotation stop",
            variant(
                "  <Annotations>\n    <c:Annotation type=\"org.example.tool\">",
                "  <Annotations>\n    <c:Annotation type=\"com.drillcosim.scenario\"><s>\n[simulation]\nstop = 3.0\n</s></c:Annotation>\n    <c:Annotation type=\"org.example.tool\">",
            ),
            "simulation.stop belongs in ssd:DefaultExperiment",
        ),
        (
            "annotation key",
            variant(
                "  <Annotations>\n    <c:Annotation type=\"org.example.tool\">",
                "  <Annotations>\n    <c:Annotation type=\"com.drillcosim.scenario\"><s>\n[fmus.x]\npath = \"x.fmu\"\n</s></c:Annotation>\n    <c:Annotation type=\"org.example.tool\">",
            ),
            "annotation may hold",
        ),
        (
            "master check",
            // Checks of the scenario loader apply: an input driven twice.
            variant(
                "      <Connection startElement=\"chain\" startConnector=\"Omega\" endElement=\"bit\" endConnector=\"omega_top\"/>",
                "      <Connection startElement=\"chain\" startConnector=\"Omega\" endElement=\"bit\" endConnector=\"omega\"/>",
            ),
            "bit.omega is driven twice",
        ),
    ];
    for (what, ssd, want) in cases {
        let p = package(dir.path(), &what.replace(' ', "_"), &ssd);
        let e = load_err(&p);
        eprintln!("{what}: {e}");
        assert!(e.contains(want), "{what}: {e}");
    }
}

#[test]
fn broken_packages_name_the_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    // Not a zip.
    let p = dir.path().join("junk.ssp");
    std::fs::write(&p, b"PK\x03\x04 definitely not a zip").unwrap();
    let e = load_err(&p);
    assert!(
        e.contains("junk.ssp: not a valid SSP package (zip archive)"),
        "{e}"
    );
    // A zip without SystemStructure.ssd.
    let p = zip(
        &dir.path().join("empty.ssp"),
        &[(
            "resources/chain.ssv",
            fixture("handwritten/resources/chain.ssv"),
        )],
    );
    let e = load_err(&p);
    assert!(e.contains("no file \"SystemStructure.ssd\""), "{e}");
    // An SSD cut short, and one with a mismatched end tag on line 30.
    let ssd = handwritten_ssd();
    let cut = &ssd[..ssd.find("    <Connections>").unwrap()];
    let e = load_err(&package(dir.path(), "cut", cut));
    assert!(
        e.contains("SystemStructure.ssd:") && e.contains("never closed"),
        "{e}"
    );
    let mut lines: Vec<&str> = ssd.lines().collect();
    lines[29] = "      </Wrong>";
    let e = load_err(&package(dir.path(), "tag", &lines.join("\n")));
    assert!(
        e.contains("SystemStructure.ssd:30: not well-formed XML"),
        "{e}"
    );
    // A broken .ssv names its own file and line.
    let ssv_dir = dir.path().join("ssv");
    std::fs::create_dir_all(&ssv_dir).unwrap();
    let bad_ssv = ssv_dir.join("chain.ssv");
    std::fs::write(
        &bad_ssv,
        std::fs::read_to_string(fixture("handwritten/resources/chain.ssv"))
            .unwrap()
            .replace("value=\"8\"", "value=\"fast\""),
    )
    .unwrap();
    let ssd_path = ssv_dir.join("s.ssd");
    std::fs::write(&ssd_path, handwritten_ssd()).unwrap();
    let p = zip(
        &dir.path().join("ssv.ssp"),
        &[
            ("SystemStructure.ssd", ssd_path),
            ("resources/chain.ssv", bad_ssv),
            ("resources/TorsionChain.fmu", dist_fmu("TorsionChain.fmu")),
            ("resources/BitRock.fmu", dist_fmu("BitRock.fmu")),
        ],
    );
    let e = load_err(&p);
    assert!(
        e.contains("ssv.ssp/resources/chain.ssv:6:")
            && e.contains("\"fast\" is not a finite number"),
        "{e}"
    );
    // The root must be an SSD.
    let e = load_err(&package(
        dir.path(),
        "root",
        "<?xml version=\"1.0\"?>\n<fmiModelDescription/>\n",
    ));
    assert!(e.contains("not ssd:SystemStructureDescription"), "{e}");
}

#[test]
fn cli_runs_and_exports_ssp() {
    let dir = tempfile::tempdir().unwrap();
    let exe = env!("CARGO_BIN_EXE_drillcosim");
    let ssp = dir.path().join("h.ssp");
    let out = std::process::Command::new(exe)
        .args(["export"])
        .arg(fixture("handwritten.toml"))
        .arg("-o")
        .arg(&ssp)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for (file, csv) in [
        (ssp.clone(), "a.csv"),
        (fixture("handwritten.toml"), "b.csv"),
    ] {
        let out = std::process::Command::new(exe)
            .args(["run", "-q"])
            .arg(&file)
            .arg("--out")
            .arg(dir.path().join(csv))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    assert!(
        std::fs::read(dir.path().join("a.csv")).unwrap()
            == std::fs::read(dir.path().join("b.csv")).unwrap()
    );
    let out = std::process::Command::new(exe)
        .args(["validate"])
        .arg(&ssp)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Broken input: exit 2 with the message.
    let junk = dir.path().join("junk.ssp");
    std::fs::write(&junk, "not a zip").unwrap();
    let out = std::process::Command::new(exe)
        .args(["run", "-q"])
        .arg(&junk)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a valid SSP package"));
}

/// String start values travel as `<ssv:String>` (quotes and a comma in the text kept) and a
/// String → String connection as an ordinary connection: the SSP run equals the TOML run.
#[test]
fn string_parameters_and_connections_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu(dir.path(), "stopper", "stopper.c", "Stopper");
    let scenario = dir.path().join("strings.toml");
    std::fs::write(
        &scenario,
        format!(
            "connections = [\"a.message -> b.label\"]\n\n[simulation]\nstop = 1.0\nstep = 0.5\n\
             algorithm = \"jacobi\"\n\n[fmus.a]\npath = '{fmu}'\n[fmus.a.start]\n\
             label = 'say \"bit\", A & <B>'\n\n[fmus.b]\npath = '{fmu}'\n\n\
             [output]\nvariables = [\"a.message\", \"b.message\"]\n",
            fmu = fmu.display()
        ),
    )
    .unwrap();
    let ssp = dir.path().join("strings.ssp");
    drillcosim::ssp::export(&scenario, &ssp).unwrap();
    let from_ssp = drillcosim::ssp::load(&ssp, None).unwrap();
    assert_eq!(
        from_ssp.instances[0].text_starts[0].1,
        "say \"bit\", A & <B>"
    );
    let a = run(&from_ssp, &dir.path().join("ssp.csv"));
    let b = run(
        &drillcosim::scenario::load(&scenario).unwrap(),
        &dir.path().join("toml.csv"),
    );
    assert!(String::from_utf8_lossy(&a).contains("\"say \"\"bit\"\", A & <B> 2\""));
    assert!(a == b, "the SSP run and the TOML run differ");
}
