//! FMI 3.0 structural parameters set by the master, on the hand-written C FMU
//! `tests/fmi3_arrays/arrays3.c`: Float64 arrays u, k, y of n elements, n a UInt64 structural
//! parameter (start 3, 1 … 16) the FMU accepts only in configuration mode and that resets the
//! arrays to its defaults (u = 0, k_i = i) at a new size; x' = k .* (u + w) exactly per step.
//!
//! * the scenario's `n = 8` (and `--set a.n=8`) sizes the arrays, the connections, the recorded
//!   columns and the whole-array start values, against the closed form (the FMU's default
//!   k_i = i at the new size, which the description does not list, read back and kept);
//! * `n = 3` given equals the default run bit for bit (configuration mode entered and left);
//! * an element that exists only at the larger size is refused at the default size, with the
//!   file and line; out-of-range, negative and fractional values are refused;
//! * a sweep over n runs each point at its own size; a continuation over it is refused;
//! * Newton and fixed-point coupling (FMU state saved and restored every iteration) over
//!   elements of the resized arrays converge to the implicit step's closed form;
//! * the C FMU itself refuses fmi3SetUInt64 outside configuration mode and
//!   fmi3EnterConfigurationMode outside Instantiated (so the runs above show the master's calls
//!   are in the legal order).

mod common;

use common::{drillcosim, stderr};
use std::path::{Path, PathBuf};

/// Runs `scenario` with extra arguments, returning the CSV text.
fn run(scenario: &Path, out: &Path, extra: &[&str]) -> String {
    let mut args = vec![
        "run",
        scenario.to_str().unwrap(),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = drillcosim(&args);
    assert!(o.status.success(), "{}: {}", scenario.display(), stderr(&o));
    std::fs::read_to_string(out).unwrap()
}

/// Runs `scenario` expecting bad input (exit 2), returning the message.
fn refused(scenario: &Path, extra: &[&str]) -> String {
    let mut args = vec!["run", scenario.to_str().unwrap(), "--quiet", "--out"];
    let out = scenario.with_extension("csv");
    args.push(out.to_str().unwrap());
    args.extend_from_slice(extra);
    let o = drillcosim(&args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    stderr(&o)
}

fn rows(csv: &str) -> Vec<Vec<f64>> {
    csv.lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

const H: f64 = 0.01;
const STEPS: usize = 100;

/// `a` and `b` at n = 8 (lines with `n = 8` marked so that a test can drop them), a's elements
/// driven by a whole-array start, one element of b's k given (the others the FMU's defaults),
/// `a.y[7] → b.u[7]`, elements that exist only at n = 8 recorded.
fn resized_scenario(fmu: &Path, with_n: bool) -> String {
    let n = if with_n { "n = 8\n" } else { "" };
    format!(
        r#"connections = ["a.y[7] -> b.u[7]"]
[simulation]
stop = {stop}
step = {H}
algorithm = "gauss-seidel"
[output]
variables = ["a.y[1]", "a.y[8]", "a.sum", "b.y[6]", "b.y[7]", "b.y[8]"]
[fmus.a]
path = "{fmu}"
[fmus.a.start]
{n}u = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
[fmus.b]
path = "{fmu}"
[fmus.b.start]
{n}"u[6]" = 1.0
"k[7]" = 0.5
"#,
        stop = H * STEPS as f64,
        fmu = fmu.display()
    )
}

#[test]
fn a_structural_parameter_sizes_arrays_connections_recording_and_start_values() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu3(dir.path(), "fmi3_arrays", "arrays3.c", "Arrays3");
    let s8 = write(dir.path(), "s8.toml", &resized_scenario(&fmu, true));
    let csv = run(&s8, &dir.path().join("s8.csv"), &[]);
    assert_eq!(
        csv.lines().next().unwrap(),
        "time [s],a.y[1] [m],a.y[8] [m],a.sum [1],b.y[6] [m],b.y[7] [m],b.y[8] [m]"
    );
    let table = rows(&csv);
    assert_eq!(table.len(), STEPS + 1);
    for (n, r) in table.iter().enumerate() {
        let t = n as f64 * H;
        // Sums of n equal terms h k u: exact up to n roundings, ~n · 1e-16 relative.
        let close = |got: f64, want: f64, what: &str| {
            assert!(
                (got - want).abs() <= 1e-13 * (1.0 + want.abs()),
                "row {n}: {what} = {got}, closed form {want}"
            );
        };
        // a: k_i = i (the FMU's defaults at n = 8), u_i = i: y_i = i² t, Σ i² = 204.
        close(r[1], t, "a.y[1]");
        close(r[2], 64.0 * t, "a.y[8]");
        close(r[3], 204.0 * t, "a.sum");
        // b.k[6] = 6 is the FMU's default (not in the description at n = 8): read back before
        // the whole k was written with k[7] = 0.5; b.u[6] = 1 given, the rest of u its default 0.
        close(r[4], 6.0 * t, "b.y[6]");
        // Gauss–Seidel, a first: b's step from t_k takes a.y[7](t_{k+1}) = 49 t_{k+1}, held:
        // b.y[7](t_n) = 0.5 h Σ_{j=1..n} 49 t_j = 0.5 · 49 h² n(n+1)/2.
        close(
            r[5],
            0.5 * 49.0 * H * H * (n * (n + 1)) as f64 / 2.0,
            "b.y[7]",
        );
        assert_eq!(r[6], 0.0, "b.y[8]: u[8] = 0 and w = 0");
    }
    // The same sizes from the command line: the same numbers, byte for byte.
    let bare = write(dir.path(), "bare.toml", &resized_scenario(&fmu, false));
    let by_set = run(
        &bare,
        &dir.path().join("set.csv"),
        &["--set", "a.n=8", "--set", "b.n=8"],
    );
    assert!(
        by_set == csv,
        "--set a.n=8 b.n=8 differs from n = 8 in the file"
    );
    // --set after the resize may name an element that exists only at the new size.
    let more = run(
        &bare,
        &dir.path().join("more.csv"),
        &["--set", "b.u[8]=2", "--set", "a.n=8", "--set", "b.n=8"],
    );
    let last = rows(&more).pop().unwrap();
    assert!(
        (last[6] - 8.0 * 2.0 * 1.0).abs() < 1e-13 * 16.0,
        "b.y[8] = {}",
        last[6]
    );

    // Without the sizes, the 8 values of a's u are refused at its line, then (with a whole
    // array of 3) the connection from an element that exists only at n = 8.
    let e = refused(&bare, &[]);
    assert!(
        e.contains("bare.toml:11:") && e.contains("8 values for the 3 elements of u[n] (n = 3)"),
        "{e}"
    );
    let three = resized_scenario(&fmu, false)
        .replace(
            "u = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]",
            "u = [1.0, 2.0, 3.0]",
        )
        .replace("\"u[6]\"", "\"u[2]\"")
        .replace("\"k[7]\"", "\"k[3]\"");
    let three = write(dir.path(), "three.toml", &three);
    let e = refused(&three, &[]);
    assert!(
        e.contains("three.toml:1:") && e.contains("a.y[7]") && e.contains("no variable \"y[7]\""),
        "{e}"
    );
}

#[test]
fn n_given_at_its_start_equals_the_default_run_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu3(dir.path(), "fmi3_arrays", "arrays3.c", "Arrays3");
    let text = format!(
        r#"connections = ["a.y[1] -> b.u[3]"]
[simulation]
stop = 1.0
step = {H}
[output]
variables = ["a.y[1]", "a.y[3]", "a.sum", "b.y[3]"]
[fmus.a]
path = "{fmu}"
[fmus.a.start]
"u[1]" = 1.0
"u[3]" = 3.0
w = 0.5
[fmus.b]
path = "{fmu}"
[fmus.b.start]
"k[3]" = 0.5
"#,
        fmu = fmu.display()
    );
    let s = write(dir.path(), "s.toml", &text);
    let default = run(&s, &dir.path().join("d.csv"), &[]);
    let given = run(
        &s,
        &dir.path().join("g.csv"),
        &["--set", "a.n=3", "--set", "b.n=3"],
    );
    assert!(given == default, "n = 3 given differs from the default");
    let last = rows(&default).pop().unwrap();
    // a.y[3] = 3 (3 + 0.5) t at t = 1.
    assert!((last[2] - 10.5).abs() < 1e-12, "a.y[3] = {}", last[2]);
    let given_in_file = write(
        dir.path(),
        "g.toml",
        &text.replace("w = 0.5", "w = 0.5\nn = 3"),
    );
    assert!(run(&given_in_file, &dir.path().join("gf.csv"), &[]) == default);
}

#[test]
fn out_of_range_negative_and_fractional_sizes_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu3(dir.path(), "fmi3_arrays", "arrays3.c", "Arrays3");
    let with = |n: &str| {
        format!(
            "[simulation]\nstop = 0.1\nstep = 0.01\n[fmus.a]\npath = \"{}\"\n[fmus.a.start]\nn = {n}\n",
            fmu.display()
        )
    };
    for (n, says) in [
        ("17", "17 is outside the declared range [1, 16]"),
        ("0", "0 is outside the declared range [1, 16]"),
        ("-1", "-1 is negative"),
        ("2.5", "a structural parameter takes a whole number"),
        ("true", "a structural parameter takes a whole number"),
    ] {
        let s = write(dir.path(), "bad.toml", &with(n));
        let e = refused(&s, &[]);
        assert!(
            e.contains("bad.toml:7:") && e.contains("fmus.a.start.n") && e.contains(says),
            "n = {n}: {e}"
        );
    }
    let s = write(dir.path(), "ok.toml", &with("4"));
    for (arg, says) in [
        ("a.n=17", "17 is outside the declared range [1, 16]"),
        ("a.n=2.5", "2.5 is not a whole number"),
        ("a.n=-3", "-3 is negative"),
        ("a.n=x", "\"x\" is not a number"),
    ] {
        let e = refused(&s, &["--set", arg]);
        assert!(
            e.contains(&format!("--set {arg}:")) && e.contains(says),
            "{arg}: {e}"
        );
    }
    let o = drillcosim(&["validate", s.to_str().unwrap()]);
    assert!(o.status.success(), "n = 4: {}", stderr(&o));
    let shown = String::from_utf8_lossy(&o.stdout);
    assert!(
        shown.contains("a.n = 4 (structural parameter, start 3"),
        "{shown}"
    );
}

#[test]
fn a_sweep_over_n_runs_each_point_at_its_own_size() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu3(dir.path(), "fmi3_arrays", "arrays3.c", "Arrays3");
    let s = write(
        dir.path(),
        "sweep.toml",
        &format!(
            r#"[simulation]
stop = 1.0
step = {H}
[output]
variables = ["a.sum", "a.y[1]"]
[fmus.a]
path = "{fmu}"
[fmus.a.start]
w = 1.0
"#,
            fmu = fmu.display()
        ),
    );
    let out = dir.path().join("sw");
    let o = drillcosim(&[
        "sweep",
        s.to_str().unwrap(),
        "--parameter",
        "a.n",
        "--from",
        "1",
        "--to",
        "5",
        "--count",
        "5",
        "--jobs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let index = std::fs::read_to_string(out.join("index.csv")).unwrap();
    assert_eq!(index.lines().count(), 6, "{index}");
    for n in 1..=5usize {
        let csv = std::fs::read_to_string(out.join(format!("point_{:04}.csv", n - 1))).unwrap();
        let last = rows(&csv).pop().unwrap();
        // u = 0, w = 1, k_i = i: sum(t) = n(n+1)/2 · t, y[1] = t, at t = 1.
        let want = (n * (n + 1)) as f64 / 2.0;
        assert!(
            (last[1] - want).abs() < 1e-12 * want,
            "n = {n}: sum = {}",
            last[1]
        );
        assert!((last[2] - 1.0).abs() < 1e-12);
    }
    // Fractional points are refused before any run; a continuation cannot carry states
    // across sizes.
    for (extra, says) in [
        (
            vec!["--from", "1", "--to", "2", "--count", "3"],
            "1.5 is not a whole number",
        ),
        (
            vec![
                "--from",
                "1",
                "--to",
                "2",
                "--count",
                "2",
                "--continuation",
                "up",
            ],
            "a.n is a structural parameter",
        ),
    ] {
        let mut args = vec![
            "sweep",
            s.to_str().unwrap(),
            "--parameter",
            "a.n",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend(extra);
        let o = drillcosim(&args);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains(says), "{}", stderr(&o));
    }
}

#[test]
fn newton_and_fixed_point_coupling_roll_the_resized_fmus_back() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu3(dir.path(), "fmi3_arrays", "arrays3.c", "Arrays3");
    let scenario = |iteration: &str| {
        format!(
            r#"connections = ["a.y[8] -> b.u[8]", "b.y[8] -> a.u[8]"]
[simulation]
stop = 1.0
step = {H}
algorithm = "jacobi"
iterations = 50
iteration = "{iteration}"
tolerance = 1e-13
[output]
variables = ["a.y[8]", "b.y[8]", "a.y[1]"]
[fmus.a]
path = "{fmu}"
[fmus.a.start]
n = 8
w = 1.0
[fmus.b]
path = "{fmu}"
[fmus.b.start]
n = 8
"#,
            fmu = fmu.display()
        )
    };
    // Converged, each step is implicit in the coupled elements (inputs held at their end-of-step
    // values, the FMU cannot interpolate): with c = k_8 = 8 (the FMU's default at n = 8),
    // X_a = x_a + h c (X_b + 1), X_b = x_b + h c X_a.
    let c = 8.0;
    let mut expected = vec![(0.0f64, 0.0f64)];
    let (mut xa, mut xb) = (0.0f64, 0.0f64);
    for _ in 0..100 {
        let na = (xa + H * c * (xb + 1.0)) / (1.0 - H * H * c * c);
        xb += H * c * na;
        xa = na;
        expected.push((xa, xb));
    }
    for iteration in ["fixed-point", "newton"] {
        let s = write(
            dir.path(),
            &format!("{iteration}.toml"),
            &scenario(iteration),
        );
        let table = rows(&run(&s, &dir.path().join(format!("{iteration}.csv")), &[]));
        assert_eq!(table.len(), 101);
        for (k, (r, (ea, eb))) in table.iter().zip(&expected).enumerate() {
            // Converged to tolerance 1e-13 per step, over 100 steps.
            for (got, want, what) in [(r[1], ea, "a.y[8]"), (r[2], eb, "b.y[8]")] {
                assert!(
                    (got - want).abs() <= 1e-10 * (1.0 + want.abs()),
                    "{iteration}, step {k}: {what} = {got}, closed form {want}"
                );
            }
            // a.y[1] = k_1 w t, untouched by the loop.
            assert!((r[3] - k as f64 * H).abs() < 1e-13, "{iteration}: a.y[1]");
        }
        assert!(expected[100].0 > 1.0, "a moving solution");
    }
}

#[test]
fn the_test_fmu_enforces_configuration_mode() {
    use drillcosim::fmi3::Api;
    use fmu_runtime::abi3::*;
    let dir = tempfile::tempdir().unwrap();
    common::build_c_fmu3(dir.path(), "fmi3_arrays", "arrays3.c", "Arrays3");
    // SAFETY: our own test library; the calls follow its signatures.
    unsafe {
        let api = Api::load(&dir.path().join("Arrays3.so")).unwrap();
        let c = api.instantiate_co_simulation.unwrap()(
            c"t".as_ptr(),
            c"{arrays3-test-0001}".as_ptr(),
            c"".as_ptr(),
            0,
            0,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        let (enter, exit) = (
            api.enter_configuration_mode.unwrap(),
            api.exit_configuration_mode.unwrap(),
        );
        let set = api.set_uint64.unwrap();
        let vr = 6u32;
        assert_eq!(
            set(c, &vr, 1, &5, 1),
            FMI3_ERROR,
            "n outside configuration mode"
        );
        assert_eq!(exit(c), FMI3_ERROR, "not in configuration mode");
        assert_eq!(enter(c), FMI3_OK);
        assert_eq!(set(c, &vr, 1, &17, 1), FMI3_ERROR, "n above its max");
        assert_eq!(set(c, &vr, 1, &5, 1), FMI3_OK);
        assert_eq!(exit(c), FMI3_OK);
        assert_eq!(
            (api.enter_initialization_mode)(c, 0, 0.0, 0.0, 0, 0.0),
            FMI3_OK
        );
        assert_eq!(
            enter(c),
            FMI3_ERROR,
            "configuration mode from initialisation"
        );
        let k = 2u32;
        let mut values = [0.0; 5];
        assert_eq!((api.get_float64)(c, &k, 1, values.as_mut_ptr(), 5), FMI3_OK);
        assert_eq!(
            values,
            [1.0, 2.0, 3.0, 4.0, 5.0],
            "k reset to its defaults at n = 5"
        );
        (api.free_instance)(c);
    }
}

#[test]
fn ssp_carries_structural_parameters_as_ssv_integer() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu3(dir.path(), "fmi3_arrays", "arrays3.c", "Arrays3");
    let s8 = write(dir.path(), "s8.toml", &resized_scenario(&fmu, true));
    let reference = run(&s8, &dir.path().join("s8.csv"), &[]);
    let ssp = dir.path().join("s8.ssp");
    let o = drillcosim(&["export", s8.to_str().unwrap(), "-o", ssp.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    // The package's connectors and parameters name elements that exist only at n = 8: read
    // after the component's n.
    let got = run(&ssp, &dir.path().join("ssp.csv"), &[]);
    assert!(got == reference, "the SSP run differs from the TOML run");
    // Unpacked as a bare .ssd, with n out of range in a's parameter set: refused at its line.
    let bare = dir.path().join("bare");
    zip::ZipArchive::new(std::fs::File::open(&ssp).unwrap())
        .unwrap()
        .extract(&bare)
        .unwrap();
    let ssv = bare.join("resources/a.ssv");
    let text = std::fs::read_to_string(&ssv).unwrap();
    let line = text
        .lines()
        .position(|l| l.contains("name=\"n\"><ssv:Integer value=\"8\"/>"))
        .expect("n as ssv:Integer")
        + 1;
    std::fs::write(
        &ssv,
        text.replace("<ssv:Integer value=\"8\"/>", "<ssv:Integer value=\"17\"/>"),
    )
    .unwrap();
    let e = refused(&bare.join("SystemStructure.ssd"), &[]);
    assert!(
        e.contains(&format!("a.ssv:{line}:"))
            && e.contains("a.n: 17 is outside the declared range [1, 16]"),
        "{e}"
    );
}

#[test]
fn an_fmu_refusing_a_structural_parameter_is_named_with_instance_and_parameter() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu3(dir.path(), "fmi3_arrays", "arrays3.c", "Arrays3");
    // The same binary, its description declaring a wider range than the FMU accepts (1 … 16).
    let wide = dir.path().join("Wide.fmu");
    {
        let mut from = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
        let mut to = zip::ZipWriter::new(std::fs::File::create(&wide).unwrap());
        for i in 0..from.len() {
            let mut f = from.by_index(i).unwrap();
            let name = f.name().unwrap().to_string();
            let mut bytes = Vec::new();
            std::io::Read::read_to_end(&mut f, &mut bytes).unwrap();
            if name == "modelDescription.xml" {
                let text = String::from_utf8(bytes).unwrap();
                assert!(text.contains("max=\"16\""));
                bytes = text.replace("max=\"16\"", "max=\"20\"").into_bytes();
            }
            to.start_file(name, zip::write::SimpleFileOptions::default())
                .unwrap();
            std::io::Write::write_all(&mut to, &bytes).unwrap();
        }
        to.finish().unwrap();
    }
    let s = write(
        dir.path(),
        "wide.toml",
        &format!(
            "[simulation]\nstop = 0.1\nstep = 0.01\n[fmus.pipe7]\npath = \"{}\"\n[fmus.pipe7.start]\nn = 18\n",
            wide.display()
        ),
    );
    let o = drillcosim(
        &["run", s.to_str().unwrap(), "--quiet", "--out"]
            .iter()
            .copied()
            .chain([dir.path().join("w.csv").to_str().unwrap()])
            .collect::<Vec<_>>(),
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("pipe7: fmi3SetUInt64 of structural parameter n = 18 (configuration mode) returned fmi3Error")
            && e.contains("n outside [1, 16]"),
        "{e}"
    );
}
