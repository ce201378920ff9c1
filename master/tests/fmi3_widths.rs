//! FMI 3.0's numeric types through the master, on the hand-written C FMU
//! `tests/fmi3_types/widths3.c` (each integer width and Float32 passed through, a Float32
//! array, a Float64 sum of the inputs, a UInt64 beyond 2^53, a Binary output):
//!
//! * start values at each type's extremes reach a second instance through connections and
//!   are recorded exactly (Int8 −128 … UInt32 4294967295, Int64 and UInt64 at ±2^53, Float32
//!   0.1 as its f32 value); Float32 → Float64 and UInt8 → Int64 connections convert exactly;
//! * values a type cannot hold are refused naming the variable and the type: start values
//!   (TOML and `--set`; a Float32 beyond its largest value), a connection that carries 255 into
//!   an Int8, a UInt64 read beyond the
//!   2^53 the master carries exactly, and a Binary variable named in a connection;
//! * the FMU opens `resources/data.txt` under the resourcePath the master gives (FMI 3.0: an
//!   absolute path with a trailing separator, not FMI 2.0's URI) and refuses to instantiate
//!   otherwise;
//! * `drillcosim info` shows the FMI 3.0 type names and lists the Binary as not carried.

mod common;

use common::{drillcosim, stderr};
use std::path::{Path, PathBuf};
use std::process::Output;

/// `drillcosim run scenario -q --out out extra…`.
fn run_to(scenario: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "run",
        scenario.to_str().unwrap(),
        "-q",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    drillcosim(&args)
}

/// As [`run_to`], for a run that must fail: its message.
fn failure(scenario: &Path, out: &Path, extra: &[&str]) -> String {
    let o = run_to(scenario, out, extra);
    assert!(!o.status.success(), "{} {extra:?} ran", scenario.display());
    stderr(&o)
}

const OUTPUTS: [&str; 11] = [
    "g[1]",
    "g[2]",
    "o_i8",
    "o_u8",
    "o_i16",
    "o_u16",
    "o_u32",
    "o_i64",
    "o_u64",
    "sum",
    "resource_byte",
];

/// Two instances a → b (every output of a into the input of its type on b) and c fed across
/// types; a's inputs at the extremes of their types.
fn scenario(dir: &Path, fmu: &Path, extra_connection: &str, record: &str) -> PathBuf {
    let text = format!(
        r#"description = "FMI 3.0 types a -> b"
connections = [
    "a.g[1] -> b.f",
    "a.o_i8 -> b.i8",
    "a.o_u8 -> b.u8",
    "a.o_i16 -> b.i16",
    "a.o_u16 -> b.u16",
    "a.o_u32 -> b.u32",
    "a.o_i64 -> b.i64",
    "a.o_u64 -> b.u64",
    "a.o_u8 -> c.i64",
    {extra_connection}
]
[simulation]
stop = 0.3
step = 0.1
[fmus.a]
path = "{fmu}"
[fmus.a.start]
f = 0.1
i8 = -128
u8 = 255
i16 = -32768
u16 = 65535
u32 = 4294967295
i64 = -9007199254740992
u64 = 9007199254740992
[fmus.b]
path = "{fmu}"
[fmus.c]
path = "{fmu}"
[output]
variables = [{record}]
"#,
        fmu = fmu.display()
    );
    let p = dir.join("widths.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn b_outputs() -> String {
    let mut v: Vec<String> = OUTPUTS.iter().map(|o| format!("\"b.{o}\"")).collect();
    v.push("\"c.sum\"".into());
    v.join(", ")
}

fn build(dir: &Path) -> PathBuf {
    common::build_c_fmu3(dir, "fmi3_types", "widths3.c", "Widths3")
}

#[test]
fn every_width_reaches_the_next_instance_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = build(dir.path());
    let s = scenario(dir.path(), &fmu, "", &b_outputs());
    let out = dir.path().join("w.csv");
    let o = run_to(&s, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(&out).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), OUTPUTS.len() + 2, "{header:?}");
    let f = 0.1f32 as f64; // the Float32 start, widened exactly
    let sum_b = f
        + (-128.0)
        + 255.0
        + (-32768.0)
        + 65535.0
        + 4294967295.0
        + (-9007199254740992.0)
        + 9007199254740992.0;
    // c gets only u8 (255) as its Int64 input; its Float32 f keeps its start 0.5.
    let sum_c = 0.5 + 255.0;
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 4);
    for row in rows {
        let v: Vec<&str> = row.split(',').collect();
        let expect = [
            f.to_string(),
            (2.0 * f).to_string(),
            "-128".into(),
            "255".into(),
            "-32768".into(),
            "65535".into(),
            "4294967295".into(),
            "-9007199254740992".into(),
            "9007199254740992".into(),
            sum_b.to_string(),
            "90".into(),
            sum_c.to_string(),
        ];
        for (k, e) in expect.iter().enumerate() {
            let (got, want): (f64, f64) = (v[k + 1].parse().unwrap(), e.parse().unwrap());
            assert_eq!(got, want, "{}: {} vs {e}", header[k + 1], v[k + 1]);
        }
    }
}

#[test]
fn values_a_type_cannot_hold_are_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = build(dir.path());
    let s = scenario(dir.path(), &fmu, "", "\"b.sum\"");
    let r = dir.path().join("r.csv");
    let run = |extra: &[&str]| failure(&s, &r, extra);
    let e = run(&["--set", "a.i8=128"]);
    assert!(
        e.contains("a.i8 = 128 does not fit its type Int8 (integers from -128 to 127)"),
        "{e}"
    );
    let e = run(&["--set", "a.u64=9007199254740994"]);
    assert!(e.contains("a.u64") && e.contains("UInt64"), "{e}");
    let e = run(&["--set", "a.f=1e39"]);
    assert!(
        e.contains("a.f: 1000000000000000000000000000000000000000 is beyond the largest Float32"),
        "{e}"
    );
    let e = run(&["--set", "a.u16=-1"]);
    assert!(e.contains("UInt16 (integers from 0 to 65535)"), "{e}");
    // In the TOML: the file and line.
    let text = std::fs::read_to_string(&s)
        .unwrap()
        .replace("i8 = -128", "i8 = -129");
    std::fs::write(&s, text).unwrap();
    let e = run(&[]);
    assert!(
        e.contains("widths.toml:") && e.contains("-129 does not fit its type Int8"),
        "{e}"
    );

    // A connection carrying a's UInt8 255 into c's Int8: refused when written, naming it.
    let s = scenario(dir.path(), &fmu, "\"a.o_u8 -> c.i8\",", "\"b.sum\"");
    let out = dir.path().join("c.csv");
    let e = failure(&s, &out, &[]);
    assert!(
        e.contains("c.i8: 255 is not a value of its type Int8 (an integer from -128 to 127)"),
        "{e}"
    );
    assert!(out.is_file(), "results so far kept");

    // A UInt64 output beyond 2^53 is not rounded into the results.
    let s = scenario(dir.path(), &fmu, "", "\"a.big\"");
    let e = failure(&s, &out, &[]);
    assert!(
        e.contains("a.big: fmi3GetUInt64 read 18446744073709551615, beyond the ±2^53"),
        "{e}"
    );

    // Binary is not carried: named as such.
    let s = scenario(dir.path(), &fmu, "\"a.blob -> b.f\",", "\"b.sum\"");
    let o = drillcosim(&["validate", s.to_str().unwrap()]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("blob") && e.contains("(Binary)"), "{e}");
}

#[test]
fn info_names_the_fmi3_types() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = build(dir.path());
    let o = drillcosim(&["info", fmu.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    let row = |name: &str| {
        text.lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("no row {name}:\n{text}"))
            .split_whitespace()
            .collect::<Vec<_>>()
    };
    for (name, ty) in [
        ("f", "Float32"),
        ("g[2]", "Float32"),
        ("i8", "Int8"),
        ("o_u8", "UInt8"),
        ("i16", "Int16"),
        ("u16", "UInt16"),
        ("u32", "UInt32"),
        ("i64", "Int64"),
        ("u64", "UInt64"),
        ("sum", "Float64"),
        ("resource_byte", "Int32"),
    ] {
        assert_eq!(row(name)[3], ty, "{name}");
    }
    assert!(
        text.contains("not carried by this master") && text.contains("\"blob\" (Binary)"),
        "{text}"
    );
}

#[test]
fn the_resource_path_is_fmi3s_absolute_path_with_a_trailing_separator() {
    // resource_byte is read from resources/data.txt at instantiation: 'Z' = 90 (checked above
    // through the results). Without the file the FMU refuses to instantiate, and the master
    // says so with the FMU's message.
    let dir = tempfile::tempdir().unwrap();
    let fmu = build(dir.path());
    let stripped = dir.path().join("NoResources.fmu");
    {
        let mut zin = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
        let mut z = zip::ZipWriter::new(std::fs::File::create(&stripped).unwrap());
        for k in 0..zin.len() {
            let f = zin.by_index(k).unwrap();
            if !f.name().unwrap().starts_with("resources/") {
                z.raw_copy_file(f).unwrap();
            }
        }
        z.finish().unwrap();
    }
    let s = scenario(dir.path(), &stripped, "", "\"b.sum\"");
    let out = dir.path().join("n.csv");
    let e = failure(&s, &out, &[]);
    assert!(
        e.contains("cannot open resources/data.txt under the resourcePath"),
        "{e}"
    );
}
