//! The paper's narrow friction bands (the bit's smooth signs over 1e-4 m/s and 0.1 rad/s act as
//! dampers of ~4e7 N·s/m on a ~510 kg effective mass): explicit coupling is unstable above
//! h ≈ 3e-5 s, Newton coupling of the bit loads resolves them at 1 ms.

use drillcosim::coupling::Method;
use seed000_reference::{cosimulate, error, set_start, solve, Options, Setup, KINEMATICS};
use std::path::Path;

/// Explicit Gauss–Seidel and Newton coupling of `scenario` with the paper's narrow bands, h = 1
/// ms over 0.5 s: their errors against the monolithic reference (of the signal ranges).
fn explicit_and_newton_errors(scenario: &str, tag: &str) -> (f64, f64) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(scenario);
    let mut plan = drillcosim::scenario::load(&path).unwrap();
    set_start(&mut plan, "bit.v_eps_axial", 1e-4).unwrap();
    set_start(&mut plan, "bit.omega_eps", 0.1).unwrap();
    let (stop, h, dt_out) = (0.5, 1e-3, 1e-3);
    let setup = Setup::from_plan(&plan).unwrap();
    let opts = Options {
        dt_out,
        ..Options::default()
    };
    let reference = solve(&setup, &opts, stop).unwrap();
    let tmp = tempfile::Builder::new()
        .prefix(&format!("seed000_newton_{tag}_"))
        .tempdir()
        .unwrap();
    let dir = tmp.path();

    plan.sim.method = Method::GaussSeidel;
    let explicit = cosimulate(&mut plan, h, stop, dt_out, &dir.join("gs.csv")).unwrap();
    let e_explicit = error(&explicit, &reference, &KINEMATICS).unwrap();

    plan.sim.method = Method::Newton {
        iterations: 20,
        tolerance: 1e-9,
    };
    let newton = cosimulate(&mut plan, h, stop, dt_out, &dir.join("newton.csv")).unwrap();
    (e_explicit, error(&newton, &reference, &KINEMATICS).unwrap())
}

#[test]
fn newton_coupling_resolves_the_narrow_friction_bands_that_explicit_coupling_cannot() {
    let (e_explicit, e_newton) = explicit_and_newton_errors("seed000_internal.toml", "int");
    println!("narrow bands, h = 1 ms, 0.5 s: explicit Gauss-Seidel error {e_explicit:.3e}, Newton {e_newton:.3e} (of the signal ranges)");
    // Measured: explicit ~2 (it is wrong by the whole range: the friction "damper" is integrated
    // unstably), Newton ~4e-2 (1 s run; 2e-3 at 0.2 ms). Asserted: explicit beyond 50 % of the
    // range, Newton within 10 %, i.e. at least 5× better.
    assert!(
        e_explicit > 0.5,
        "explicit coupling unexpectedly accurate: {e_explicit}"
    );
    assert!(e_newton < 0.1, "Newton coupling error {e_newton}");
    assert!(e_newton * 5.0 < e_explicit);
}

#[test]
fn newton_coupling_nests_the_masters_morse_cone_constraint() {
    // The external path: TwoMassTool in constraint = 1, the cone solved by the master inside
    // every Newton evaluation (separate FMU state slots), with the paper's narrow bands.
    let (e_explicit, e_newton) = explicit_and_newton_errors("seed000_external.toml", "ext");
    println!("external cone, narrow bands, h = 1 ms, 0.5 s: explicit {e_explicit:.3e}, Newton {e_newton:.3e}");
    // Measured: explicit 0.85, Newton 6.0e-3 at 1 ms (internal path 8.9e-3). Until the Broyden
    // solver kept its best iterate at the iteration cap (session 6) the external path had a floor
    // of 0.27: the last secant step at the cap overshot. Asserted as for the internal path:
    // within 10 % of the range and at least 5× better than explicit.
    assert!(e_newton < 0.1, "{e_newton}");
    assert!(e_newton * 5.0 < e_explicit, "{e_newton} vs {e_explicit}");
}
