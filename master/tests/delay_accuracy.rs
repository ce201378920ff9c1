//! Delay accuracy on FMUs of our own (issue #14 item 3): ẋ = −x(t − 1), x = 1 for t ≤ 0, as one
//! hand-written C FMU (tests/delayed/delayed.c: ẋ = u, a = w t) and one `[[delay]]` u = −x(t*),
//! against the method of steps (exact, piecewise polynomial). Both kinds of FMU:
//! - DelayedHold cannot interpolate inputs: the master holds the mean of the delayed signal
//!   over the step (it is in the buffer since the delay ≥ the step);
//! - DelayedInterp interpolates to second order (RK4 sub-steps on u0 + u1 τ + u2 τ²/2): the
//!   master passes the quadratic with the buffer's values at both ends of the step and its mean.
//!
//! and both kinds of delay: fixed (time = 1) and angle-defined (a = 2π t, delta = 2π, so
//! t* = t − 1 again and the same exact solution applies).

mod common;

use std::path::Path;

#[derive(Clone, Copy, Debug)]
enum Delay {
    Fixed,
    Angle,
}

/// Max |x − exact| over the recorded points of [0, 5] s.
fn error(dir: &Path, fmu: &Path, delay: Delay, h: f64) -> f64 {
    let tau = match delay {
        Delay::Fixed => "time = 1.0".to_string(),
        Delay::Angle => format!("angle = \"m.a\"\ndelta = {:?}", std::f64::consts::TAU),
    };
    run_error(dir, fmu, &tau, std::f64::consts::TAU, h, &[])
}

/// As [`error`] with the delay's own lines, the FMU's w and `--set` overrides.
fn run_error(dir: &Path, fmu: &Path, tau: &str, w: f64, h: f64, set: &[(&str, f64)]) -> f64 {
    let text = format!(
        "[simulation]\nstop = 5.0\nstep = {h:?}\nalgorithm = \"jacobi\"\n\n\
         [fmus.m]\npath = '{}'\n[fmus.m.start]\nw = {w:?}\n\n\
         [[delay]]\nfrom = \"m.x\"\nto = \"m.u\"\n{tau}\ngain = -1.0\n\n\
         [output]\nvariables = [\"m.x\"]\n",
        fmu.display(),
    );
    let scen = dir.join("delay.toml");
    std::fs::write(&scen, text).unwrap();
    let plan = drillcosim::scenario::load(&scen).unwrap();
    let overrides: Vec<_> = set
        .iter()
        .map(|(name, x)| plan.override_start(name, *x).unwrap())
        .collect();
    let csv = dir.join("delay.csv");
    drillcosim::run(
        &plan,
        &drillcosim::RunOptions::overriding(&overrides),
        &csv,
        &mut |_| {},
    )
    .unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut rows = 0;
    let err = text
        .lines()
        .skip(1)
        .map(|l| {
            rows += 1;
            let (t, x) = l.split_once(',').unwrap();
            let (t, x): (f64, f64) = (t.parse().unwrap(), x.parse().unwrap());
            (x - common::method_of_steps(t)).abs()
        })
        .fold(0.0, f64::max);
    assert_eq!(rows, (5.0 / h).round() as usize + 1);
    err
}

/// Errors at h, h/2, h/4 and the mean observed order.
fn orders(dir: &Path, fmu: &Path, delay: Delay, h: f64) -> (Vec<f64>, f64) {
    let e: Vec<f64> = [h, h / 2.0, h / 4.0]
        .iter()
        .map(|&h| error(dir, fmu, delay, h))
        .collect();
    let order = ((e[0] / e[1]).log2() + (e[1] / e[2]).log2()) / 2.0;
    (e, order)
}

fn fmus(dir: &Path) -> [(&'static str, std::path::PathBuf); 2] {
    [
        (
            "hold",
            common::build_c_fmu(dir, "delayed_hold", "hold.c", "DelayedHold"),
        ),
        (
            "interp",
            common::build_c_fmu(dir, "delayed_interp", "interp.c", "DelayedInterp"),
        ),
    ]
}

#[test]
fn reference_is_the_method_of_steps() {
    // Continuity at the knots and known values: x(1) = 0, x(2) = −1/2, x(3) = −1/6 + ... .
    assert_eq!(common::method_of_steps(0.5), 0.5);
    assert!(common::method_of_steps(1.0).abs() < 1e-15);
    assert!((common::method_of_steps(2.0) + 0.5).abs() < 1e-15);
    for knot in [1.0, 2.0, 3.0, 4.0] {
        let (l, r) = (
            common::method_of_steps(knot - 1e-12),
            common::method_of_steps(knot + 1e-12),
        );
        assert!((l - r).abs() < 1e-11, "{knot}: {l} {r}");
    }
}

#[test]
fn delay_errors_at_one_millisecond() {
    let dir = tempfile::tempdir().unwrap();
    for (kind, fmu) in fmus(dir.path()) {
        for delay in [Delay::Fixed, Delay::Angle] {
            let e = error(dir.path(), &fmu, delay, 1e-3);
            eprintln!("{kind} {delay:?}: max error at h = 1e-3 over 5 s: {e:.3e}");
            let bound = if kind == "hold" { 1e-6 } else { 1e-8 };
            assert!(e <= bound, "{kind} {delay:?}: {e:e} > {bound:e}");
        }
    }
}

#[test]
fn delay_convergence_orders() {
    let dir = tempfile::tempdir().unwrap();
    for (kind, fmu) in fmus(dir.path()) {
        for delay in [Delay::Fixed, Delay::Angle] {
            let (e, order) = orders(dir.path(), &fmu, delay, 0.02);
            eprintln!("{kind} {delay:?}: errors at h = 0.02, 0.01, 0.005: {e:?}, order {order:.2}");
            // The windows align with the buffer's samples (1 s is a multiple of h), so each
            // step's input integral is the Hermite segment's, h(x_j + x_j+1)/2 + h²(m_j −
            // m_j+1)/12, with m the FMU's der(x) output at the samples. Hold: the held mean of
            // the previous step, O(h) off but smoothly, so m_j − m_j+1 is O(h²) off: O(h⁴) per
            // step, order 3. Interp: der(x) is the quadratic's end value, the buffer's own
            // sample, so the slopes are as good as x and the end-corrected trapezoid leaves
            // O(h⁵) per step: order 4. Bands ±0.3 (measured 3.00 and 4.00).
            let expected = if kind == "hold" { 3.0 } else { 4.0 };
            assert!(
                (order - expected).abs() < 0.3,
                "{kind} {delay:?}: order {order}, expected {expected}"
            );
        }
    }
}

#[test]
fn an_angle_delay_equals_the_fixed_one_when_the_angle_is_time() {
    // a = 2π t, delta = 2π: t* = t − 1 exactly, so both lookups give the same run (up to the
    // rounding of 2π t − 2π, 1e-15 relative, carried through the Hermite: 1e-13).
    let dir = tempfile::tempdir().unwrap();
    for (kind, fmu) in fmus(dir.path()) {
        let fixed = error(dir.path(), &fmu, Delay::Fixed, 0.01);
        let angle = error(dir.path(), &fmu, Delay::Angle, 0.01);
        assert!(
            (fixed - angle).abs() < 1e-13,
            "{kind}: {fixed:e} vs {angle:e}"
        );
    }
}

#[test]
fn delay_fields_follow_parameters_and_set() {
    // delta = m.w (written as a product and quotient) with a = w t: the delay is delta / w =
    // 1 s for every w only if delta is read from the FMU after --set (w = 2π in the scenario,
    // then 3 by --set).
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu(dir.path(), "delayed_hold", "hold.c", "DelayedHold");
    let lines = "angle = \"m.a\"\ndelta = \"m.w * 2 / 2.0\"\nreach = \"m.w\"";
    let tau = std::f64::consts::TAU;
    for w in [tau, 3.0] {
        let e = run_error(dir.path(), &fmu, lines, tau, 0.01, &[("m.w", w)]);
        // The exact solution at h = 0.01 (hold: 7e-8, delay_convergence_orders).
        assert!(e < 1e-7, "w = {w}: error {e:e}");
    }
    // A number stays a number: delta = 2π with w = 3 is a delay of 2.09 s, far off.
    let e = run_error(
        dir.path(),
        &fmu,
        &format!("angle = \"m.a\"\ndelta = {tau:?}"),
        tau,
        0.01,
        &[("m.w", 3.0)],
    );
    assert!(e > 0.1, "{e}");
    // A fixed time from a product of numbers and pi only.
    let e = run_error(dir.path(), &fmu, "time = \"pi / pi\"", tau, 0.01, &[]);
    assert!(e < 1e-7, "{e:e}");
}

#[test]
fn delay_field_errors_name_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::build_c_fmu(dir.path(), "delayed_hold", "hold.c", "DelayedHold");
    for (lines, needle) in [
        (
            "time = \"m.x * 2\"",
            "m.x must be a Real or Integer parameter",
        ),
        (
            "time = \"2 + m.w\"",
            "is not a number, pi or instance.parameter",
        ),
        ("time = \"m.nope\"", "has no variable \"nope\""),
    ] {
        let text = format!(
            "[simulation]\nstop = 1.0\nstep = 0.01\n\n[fmus.m]\npath = '{}'\n\n\
             [[delay]]\nfrom = \"m.x\"\nto = \"m.u\"\n{lines}\n",
            fmu.display()
        );
        let scen = dir.path().join("bad.toml");
        std::fs::write(&scen, text).unwrap();
        let err = drillcosim::scenario::load(&scen).err().unwrap();
        assert!(
            err.contains(needle) && err.contains("bad.toml:11:"),
            "{err}"
        );
    }
    // A parameter product that evaluates to 0 is refused when evaluated.
    let text = format!(
        "[simulation]\nstop = 1.0\nstep = 0.01\n\n[fmus.m]\npath = '{}'\n[fmus.m.start]\nw = 0.0\n\n\
         [[delay]]\nfrom = \"m.x\"\nto = \"m.u\"\ntime = \"m.w\"\n",
        fmu.display()
    );
    let scen = dir.path().join("zero.toml");
    std::fs::write(&scen, text).unwrap();
    let plan = drillcosim::scenario::load(&scen).unwrap();
    let err = drillcosim::run(
        &plan,
        &Default::default(),
        &dir.path().join("zero.csv"),
        &mut |_| {},
    )
    .err()
    .unwrap();
    assert!(
        err.contains("time = \"m.w\" = 0 must be finite and > 0"),
        "{err}"
    );
    // A delay shorter than the step (here m.w = 0.005 s < h = 0.01 s) is refused when evaluated.
    let short = dir.path().join("short.toml");
    std::fs::write(
        &short,
        std::fs::read_to_string(&scen)
            .unwrap()
            .replace("w = 0.0", "w = 0.005"),
    )
    .unwrap();
    let plan = drillcosim::scenario::load(&short).unwrap();
    let err = drillcosim::run(
        &plan,
        &Default::default(),
        &dir.path().join("short.csv"),
        &mut |_| {},
    )
    .err()
    .unwrap();
    assert!(
        err.contains("delay m.x -> m.u: the delay time 0.005 s is shorter than the communication step 0.01 s"),
        "{err}"
    );
}

/// seed000_external.toml's delay reads `delta = "2 * pi / bit.z"` (an Integer parameter):
/// with `--set bit.z=2` the master's cutter pitch follows the bit's, so the depth of cut the
/// bit reports agrees with seed000_internal.toml, where BitRock keeps its own profile memory
/// with its own z; the hard-coded π/2 of before does not.
#[test]
fn the_seed000_cutter_pitch_follows_set_bit_z() {
    let dir = tempfile::tempdir().unwrap();
    let dist = common::root().join("dist/fmi2");
    common::dist_fmu("BitRock.fmu");
    let mean_h = |name: &str, edit: &dyn Fn(String) -> String| {
        let text = std::fs::read_to_string(common::root().join("scenarios").join(name)).unwrap();
        let text = edit(text)
            .replace("\nstop = 60.0", "\nstop = 1.0")
            .replace("\"../dist/fmi2/", &format!("\"{}/", dist.display()));
        let scen = dir.path().join(name);
        std::fs::write(&scen, text).unwrap();
        let plan = drillcosim::scenario::load(&scen).unwrap();
        let set = plan.override_start("bit.z", 2.0).unwrap();
        let csv = dir.path().join("z.csv");
        drillcosim::run(
            &plan,
            &drillcosim::RunOptions::overriding(&[set]),
            &csv,
            &mut |_| {},
        )
        .unwrap();
        let series = drillcosim_analysis::csv_series::Series::read(&csv).unwrap();
        let h = series.values("bit.h").unwrap();
        let late: Vec<f64> = series
            .time
            .iter()
            .zip(h)
            .filter(|(t, _)| **t >= 0.5)
            .map(|(_, h)| *h)
            .collect();
        late.iter().sum::<f64>() / late.len() as f64
    };
    let internal = mean_h("seed000_internal.toml", &|t| t);
    let external = mean_h("seed000_external.toml", &|t| t);
    let fixed = mean_h("seed000_external.toml", &|t| {
        t.replace("delta = \"2 * pi / bit.z\"", "delta = 1.5707963267948966")
    });
    eprintln!("z = 2: mean depth of cut over 0.5-1 s: internal {internal:e}, external {external:e}, hard-coded pi/2 {fixed:e}");
    // Measured: internal 9.7574e-4, external 9.7588e-4 m (1.5e-4 apart: two first-order
    // couplings of one problem, seed000_reference), hard-coded 6.85e-4 m (30 % off).
    assert!(
        (external / internal - 1.0).abs() < 0.01,
        "{external} vs {internal}"
    );
    assert!(
        (fixed / internal - 1.0).abs() > 0.1,
        "{fixed} vs {internal}"
    );
}
