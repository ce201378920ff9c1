//! The co-simulation of both seed-000 scenarios converges to the monolithic reference as the
//! communication step shrinks, at the measured order (asserted loosely).

use seed000_reference::{convergence, solve, Options, Point, Setup};
use std::path::{Path, PathBuf};

const STOP: f64 = 2.0;
const DT_OUT: f64 = 8e-4;
const STEPS: [f64; 4] = [4e-4, 2e-4, 1e-4, 5e-5];

fn scenario(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(name)
}

/// A scratch directory, removed when the test ends.
fn out_dir(tag: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("seed000_reference_{tag}_"))
        .tempdir()
        .unwrap()
}

fn print(tag: &str, points: &[Point]) {
    println!("{tag}: h, error (max |y - y_ref| / range, y = x1, v1, phi1, w1), order");
    for p in points {
        println!("  {:.1e}  {:.4e}  {:?}", p.step, p.error, p.order);
    }
}

/// Measured at STOP = 2 s with the physical defaults (issue #10), h = 4e-4, 2e-4, 1e-4, 5e-5.
/// Since Gauss–Seidel + foh interpolates the inputs from sources already stepped (issue #14; it
/// extrapolated from their t_{k+1} values before, a one-step lead: first order, errors 9.96e-3 …
/// 1.25e-3 internal and 7.95e-3 … 8.80e-4 external), the coupling is second order overall:
/// internal 3.77e-4, 2.60e-4, 7.62e-5, 5.59e-6 (pairwise orders 0.53, 1.77, 3.77; overall
/// 2.02), external 2.99e-3, 5.06e-4, 1.70e-4, 3.74e-5 (2.56, 1.57, 2.19; overall 2.11). The
/// external run uses a constraint tolerance of 1e-13 m here: with the default 1e-10 m the
/// multiplier's rate condition |ġ| ≤ tol/h loosens as h shrinks and leaves a floor (3.7e-4 at
/// 5e-5 s, the error then grows) that is the solver's, not the coupling's.
/// Asserted loosely: the error falls at every halving, each pairwise order is at least 0.7 of
/// the smallest measured one (`pair`), the overall order at least 0.7 of the measured one
/// (`overall`), and the finest error is below 3 % of the signal ranges.
fn check(tag: &str, points: &[Point], pair: f64, overall: f64) {
    print(tag, points);
    for w in points.windows(2) {
        assert!(w[1].error < w[0].error, "{tag}: error grew {w:?}");
        let o = w[1].order.unwrap();
        assert!(o >= 0.7 * pair, "{tag}: order {o} < 0.7 * {pair}");
    }
    let (first, last) = (points[0], points[points.len() - 1]);
    let o = (first.error / last.error).ln() / (first.step / last.step).ln();
    println!("  {tag}: overall order {o:.3}");
    assert!(
        o >= 0.7 * overall,
        "{tag}: overall order {o} < 0.7 * {overall}"
    );
    assert!(last.error < 0.03, "{tag}: finest error {}", last.error);
}

#[test]
fn cosimulation_converges_to_the_monolithic_reference() {
    let mut internal = drillcosim::scenario::load(&scenario("seed000_internal.toml")).unwrap();
    let mut external = drillcosim::scenario::load(&scenario("seed000_external.toml")).unwrap();
    let setup = Setup::from_plan(&internal).unwrap();
    let other = Setup::from_plan(&external).unwrap();
    // Both scenarios are the same continuous problem.
    assert_eq!(setup.tool, other.tool);
    assert_eq!(setup.bit, other.bit);
    assert_eq!(setup.initial, other.initial);
    let opts = Options {
        dt_out: DT_OUT,
        ..Options::default()
    };
    let reference = solve(&setup, &opts, STOP).unwrap();
    // The seed's phenomenon: a torsional vibration of the bit (ε = 50 MPa at 10 m/h and 60 rpm
    // is beyond the stability boundary): the bit speed swings from below half to over 1.5 times
    // the spindle speed (2π rad/s) once the tool has wound up.
    let w1 = reference.column("tool.w1 [rad/s]").unwrap();
    let (lo, hi) = w1[w1.len() / 4..]
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(l, h), x| (l.min(*x), h.max(*x)));
    println!("w1 in [{lo}, {hi}] rad/s after {} s", STOP / 4.0);
    assert!(
        lo < 3.0 && hi > 9.5,
        "no torsional vibration: w1 in [{lo}, {hi}]"
    );

    let tmp = out_dir("internal");
    let dir = tmp.path();
    let pi = convergence(
        &mut internal,
        &reference,
        &STEPS,
        STOP,
        DT_OUT,
        dir,
        "internal",
    )
    .unwrap();
    // The solver's tolerance below the coupling error at every step (see above).
    for k in &mut external.constraints {
        k.tolerance = 1e-13;
    }
    let tmp = out_dir("external");
    let dir = tmp.path();
    let pe = convergence(
        &mut external,
        &reference,
        &STEPS,
        STOP,
        DT_OUT,
        dir,
        "external",
    )
    .unwrap();
    check("internal", &pi, 0.53, 2.02);
    check("external", &pe, 1.57, 2.11);
}
