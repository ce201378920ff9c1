//! Integer, Boolean and String variables through the master: recorded, connected between equal types,
//! set from the scenario and `--set`; mismatched types refused with the line at fault. The FMU
//! is the hand-written C FMU `tests/stopper/stopper.c` (Integer output count = steps + base,
//! Integer input base, Boolean output done = terminated && armed, Boolean input armed, String
//! input label and String output message = "<label> <count>").

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn setup(name: &str) -> (PathBuf, PathBuf) {
    let dir = std::env::temp_dir().join(format!("drillcosim_typed_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let fmu = common::build_c_fmu(&dir, "stopper", "stopper.c", "Stopper");
    (dir, fmu)
}

fn write(dir: &Path, fmu: &Path, connections: &str, extra: &str) -> PathBuf {
    let text = format!(
        r#"connections = [{connections}]

[simulation]
start = 0.0
stop = 10.0
step = 0.1
algorithm = "jacobi"

[fmus.a]
path = '{fmu}'
[fmus.a.start]
stop_at = 100.0

[fmus.b]
path = '{fmu}'
[fmus.b.start]
stop_at = 3.05
{extra}
[output]
variables = ["a.count", "b.count", "a.done", "b.done", "b.armed"]
"#,
        fmu = fmu.display()
    );
    let p = dir.join("typed.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn drillcosim(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_drillcosim"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn integer_and_boolean_outputs_are_recorded_and_connected() {
    let (dir, fmu) = setup("run");
    let scenario = write(
        &dir,
        &fmu,
        r#""a.count -> b.base", "a.done -> b.armed""#,
        "",
    );
    let out = dir.join("typed.csv");
    let r = drillcosim(&[
        "run".as_ref(),
        scenario.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(0), "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(
        header.contains("a.count [1]") && header.contains("b.done [1]"),
        "{header}"
    );
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    // Row 0 after the initial propagation, rows at 0.1 … 3.0, the final row at 3.05.
    assert_eq!(rows.len(), 32);
    for (n, row) in rows.iter().enumerate().take(31) {
        // Jacobi: b.base is a.count at t_k = k, so b.count(t_n) = n + (n − 1); 0 at the start.
        let b = if n == 0 { 0 } else { 2 * n - 1 };
        assert_eq!(row[1], n.to_string(), "a.count at row {n}");
        assert_eq!(row[2], b.to_string(), "b.count at row {n}");
        assert_eq!((&row[3][..], &row[4][..], &row[5][..]), ("0", "0", "0"));
    }
    // b ends the run at 3.05 s: its base was set from a.count(3.0) = 30, its steps stay 30; it
    // has terminated but is disarmed by a.done = false, so b.done is false (true if the Boolean
    // connection had not reached it: armed starts true).
    let last = &rows[31];
    assert_eq!(last[0], "3.05");
    assert_eq!((&last[1][..], &last[2][..]), ("30", "60"));
    assert_eq!((&last[3][..], &last[4][..], &last[5][..]), ("0", "0", "0"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_unarmed_stopper_reports_done_and_set_reaches_booleans() {
    let (dir, fmu) = setup("set");
    let scenario = write(&dir, &fmu, "", "armed = true\n");
    let out = dir.join("set.csv");
    let r = drillcosim(&[
        "run".as_ref(),
        scenario.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
        "--set".as_ref(),
        "b.base=5".as_ref(),
    ]);
    assert_eq!(
        r.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&r.stderr)
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let last: Vec<&str> = text.lines().last().unwrap().split(',').collect();
    assert_eq!(last[0], "3.05");
    assert_eq!(last[2], "35", "30 steps + base 5 from --set");
    assert_eq!((last[4], last[5]), ("1", "1"), "b terminated while armed");
    for bad in ["b.armed=2", "b.base=1.5"] {
        let r = drillcosim(&[
            "run".as_ref(),
            scenario.as_os_str(),
            "--out".as_ref(),
            out.as_os_str(),
            "--set".as_ref(),
            bad.as_ref(),
        ]);
        assert_eq!(r.status.code(), Some(2), "--set {bad}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn mismatched_types_are_refused_at_their_line() {
    let (dir, fmu) = setup("bad");
    for (conn, needle) in [
        (r#""a.x -> b.base""#, "type mismatch (Real -> Integer)"),
        (
            r#""a.done -> b.base""#,
            "type mismatch (Boolean -> Integer)",
        ),
    ] {
        let scenario = write(&dir, &fmu, conn, "");
        let r = drillcosim(&["validate".as_ref(), scenario.as_os_str()]);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{err}");
        assert!(err.contains(needle), "{err}");
        assert!(err.contains("typed.toml:1"), "the connections line: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn string_variables_take_start_values_set_connections_and_csv_columns() {
    let (dir, fmu) = setup("string");
    // a.message = "<a.label> <a.count>" drives b.label; b.message shows what b received.
    let text = format!(
        r#"connections = ["a.message -> b.label"]

[simulation]
stop = 1.0
step = 0.5
algorithm = "jacobi"

[fmus.a]
path = '{fmu}'
[fmus.a.start]
label = "drill, bit"

[fmus.b]
path = '{fmu}'

[output]
variables = ["a.count", "a.message", "b.label", "b.message"]
"#,
        fmu = fmu.display()
    );
    let scenario = dir.join("string.toml");
    std::fs::write(&scenario, text).unwrap();
    let out = dir.join("string.csv");
    let run = |extra: &[&str]| {
        let mut args: Vec<&std::ffi::OsStr> = vec![
            "run".as_ref(),
            scenario.as_os_str(),
            "--out".as_ref(),
            out.as_os_str(),
        ];
        args.extend(extra.iter().map(std::ffi::OsStr::new));
        drillcosim(&args)
    };
    let r = run(&[]);
    assert_eq!(
        r.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&r.stderr)
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "time [s],a.count [1],a.message [1],b.label [1],b.message [1]"
    );
    // Jacobi: b's label is a's message at t_k; texts with a comma are quoted.
    assert_eq!(
        lines[1],
        r#"0.0,0,"drill, bit 0","drill, bit 0","drill, bit 0 0""#
    );
    assert_eq!(
        lines[2],
        r#"0.5,1,"drill, bit 1","drill, bit 0","drill, bit 0 1""#
    );
    assert_eq!(
        lines[3],
        r#"1.0,2,"drill, bit 2","drill, bit 1","drill, bit 1 2""#
    );
    // --set gives a String its text (a number's syntax is not required).
    let r = run(&["--set", "a.label=mud=motor"]);
    assert_eq!(
        r.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&r.stderr)
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        csv.lines().nth(1).unwrap(),
        "0.0,0,mud=motor 0,mud=motor 0,mud=motor 0 0"
    );
    // A String into an Integer is a type mismatch; a number for a String start is refused.
    std::fs::write(
        dir.join("bad.toml"),
        std::fs::read_to_string(&scenario)
            .unwrap()
            .replace("a.message -> b.label", "a.message -> b.base"),
    )
    .unwrap();
    let r = drillcosim(&["validate".as_ref(), dir.join("bad.toml").as_os_str()]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.contains("type mismatch (String -> Integer)"), "{err}");
    std::fs::write(
        dir.join("bad2.toml"),
        std::fs::read_to_string(&scenario)
            .unwrap()
            .replace(r#"label = "drill, bit""#, "label = 3"),
    )
    .unwrap();
    let r = drillcosim(&["validate".as_ref(), dir.join("bad2.toml").as_os_str()]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(
        err.contains("bad2.toml:11") && err.contains("a String variable takes a string"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
