//! The packager's check (`fmu_package --check`) on real binaries that gcc and MinGW-w64 build
//! here: a Linux shared library and a Windows DLL exporting every FMI 2.0 function pass; the
//! same with two functions left out are refused, naming both; a DLL that needs the MinGW
//! runtime DLL libgcc_s_seh-1.dll is refused, naming it. The compilers come from
//! scripts/install_system_deps.sh: a missing one fails the test.

use std::path::{Path, PathBuf};
use std::process::Command;

/// FMI 2.0.4's functions (fmi2Functions.h), written out here independently of the packager's
/// list, so that a name missing from or wrong in that list fails this test.
const FMI2: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

const DESCRIPTION: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Probe" guid="{0}">
  <ModelExchange modelIdentifier="Probe"/>
  <CoSimulation modelIdentifier="Probe"/>
  <ModelVariables/>
  <ModelStructure/>
</fmiModelDescription>
"#;

/// C source defining `names` as exported functions (what they do does not matter here);
/// `extra` is appended.
fn source(names: &[&str], extra: &str) -> String {
    let mut s = String::from(
        "#ifdef _WIN32\n#define EXPORT __declspec(dllexport)\n#else\n\
         #define EXPORT __attribute__((visibility(\"default\")))\n#endif\n",
    );
    for n in names {
        s.push_str(&format!("EXPORT int {n}(void) {{ return 0; }}\n"));
    }
    s.push_str(extra);
    s
}

fn build(dir: &Path, name: &str, compiler: &str, code: &str, flags: &[&str]) -> PathBuf {
    let c = dir.join(format!("{name}.c"));
    std::fs::write(&c, code).unwrap();
    let out = dir.join(name);
    let status = Command::new(compiler)
        .args(["-shared", "-fPIC", "-O1", "-o"])
        .arg(&out)
        .arg(&c)
        .args(flags)
        .status()
        .unwrap_or_else(|e| panic!("{compiler}: {e} (scripts/install_system_deps.sh installs it)"));
    assert!(status.success(), "{compiler} failed on {name}");
    out
}

/// `fmu_package --check`: (success, stdout + stderr).
fn check(binary: &Path, description: &Path) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fmu_package"))
        .arg("--check")
        .arg(binary)
        .arg(description)
        .output()
        .unwrap();
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    (out.status.success(), text)
}

#[test]
fn incomplete_exports_and_foreign_dlls_are_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let md = dir.path().join("modelDescription.xml");
    std::fs::write(&md, DESCRIPTION).unwrap();
    let without: Vec<&str> = FMI2
        .iter()
        .copied()
        .filter(|n| *n != "fmi2DoStep" && *n != "fmi2GetRealStatus")
        .collect();
    for (compiler, ext) in [("gcc", "so"), ("x86_64-w64-mingw32-gcc", "dll")] {
        let full = build(
            dir.path(),
            &format!("full.{ext}"),
            compiler,
            &source(FMI2, ""),
            &[],
        );
        let (ok, text) = check(&full, &md);
        assert!(ok, "{compiler}: {text}");
        assert!(text.contains("all 44 required functions"), "{text}");
        let part = build(
            dir.path(),
            &format!("part.{ext}"),
            compiler,
            &source(&without, ""),
            &[],
        );
        let (ok, text) = check(&part, &md);
        assert!(!ok, "{compiler}: an incomplete library passed: {text}");
        assert!(
            text.contains("2 of 44 required functions missing: fmi2DoStep, fmi2GetRealStatus"),
            "{compiler}: {text}"
        );
    }
    // 128-bit division is libgcc's __divti3: linked against the shared libgcc, the DLL imports
    // libgcc_s_seh-1.dll, which Windows does not have.
    let divide = "EXPORT __int128 probe_divide(__int128 a, __int128 b) { return a / b; }\n";
    let foreign = build(
        dir.path(),
        "foreign.dll",
        "x86_64-w64-mingw32-gcc",
        &source(FMI2, divide),
        &["-shared-libgcc"],
    );
    let (ok, text) = check(&foreign, &md);
    assert!(!ok, "a DLL importing the MinGW runtime passed: {text}");
    assert!(
        text.contains("imports DLLs that Windows does not ship: libgcc_s_seh-1.dll"),
        "{text}"
    );
    // The same with libgcc linked statically (as rustc links it for x86_64-pc-windows-gnu)
    // passes. (MinGW's gcc links a DLL against the shared libgcc by default.)
    let fixed = build(
        dir.path(),
        "static.dll",
        "x86_64-w64-mingw32-gcc",
        &source(FMI2, divide),
        &["-static-libgcc"],
    );
    let (ok, text) = check(&fixed, &md);
    assert!(ok, "{text}");
}
