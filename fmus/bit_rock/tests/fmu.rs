//! BitRock through the FMU's own co-simulation step (the code path an importer drives, minus the
//! C ABI): the regenerative depth of cut, the profile memory in the FMU state, and finite
//! outputs in the degenerate cases.

use bit_rock::{BitRock, V};
use fmu_runtime::instance::Instance;
use fmu_runtime::testing::cosim;
use std::f64::consts::TAU;

type Fmu = Instance<BitRock>;

fn run_to(f: &mut Fmu, t_end: f64, h: f64) {
    while f.s.time < t_end - 1e-12 {
        f.step(h).unwrap();
    }
}

/// Every variable of the table, read through the FMI getter.
fn all_values(f: &mut Fmu) -> Vec<f64> {
    (0..V::TABLE.len())
        .map(|vr| {
            let ty = V::TABLE[vr].ty;
            let mut out = [f64::NAN];
            f.get("all", &[vr as u32], ty, &mut out).unwrap();
            out[0]
        })
        .collect()
}

/// Constant feed v and speed ω, prescribed kinematics: h = v·2π/(zω) once a pitch has turned,
/// v·t before (the initial flat bottom).
#[test]
fn regenerative_depth_for_constant_feed_and_speed() {
    for (z, v, w) in [(4, 1e-3, 10.0), (3, 2.5e-3, 7.0)] {
        let set = [
            (V::kinematics, 1.0),
            (V::x_amp, 0.0),
            (V::z, z as f64),
            (V::v1, v),
            (V::omega, w),
        ];
        let mut f = cosim::<BitRock, V>(1e-8, &set).unwrap();
        let t_n = TAU / (z as f64 * w);
        run_to(&mut f, 0.1, 0.01);
        // Before the first passage (t = 0.1 s < t_n): h = x1 − x1(0) = v·t.
        let early = f.value(V::h);
        assert!((early - v * 0.1).abs() < 1e-15, "z = {z}: h(0.1) = {early}");
        run_to(&mut f, 1.0, 0.01);
        let h = f.value(V::h);
        let exact = v * t_n;
        // Hermite is exact on the straight line x(φ); x1 and φ1 are integrated exactly (constant
        // derivatives), so only rounding remains: measured |h − v t_n| = 2.1e-18 m (z = 4) and 7.7e-18 m
        // (z = 3). A wrong pitch or a lookup at the wrong angle is off by ≥ 1e-5 m.
        eprintln!(
            "z = {z}: h = {h:e} m, v t_n = {exact:e} m, diff {:e}",
            h - exact
        );
        assert!((h - exact).abs() < 1e-15, "z = {z}: h = {h} vs {exact}");
        assert!((f.value(V::x_ref) - v * (1.0 - t_n)).abs() < 1e-15);
        // The loads are eqs 1–4 at that h (default r, ζ, ε; full friction, h ≫ h_contact).
        let p_cut = z as f64 * 0.05 * 0.6 * 50e6 * exact;
        let p_fric = z as f64 * 0.05 * 0.5e-3 * 50e6;
        let wob = f.value(V::WOB);
        assert!((wob - (p_cut + p_fric)).abs() < 1e-9 * wob, "WOB = {wob}");
        assert_eq!(f.value(V::F_bit), -wob);
        assert!(f.value(V::T_bit) < 0.0);
    }
}

/// The same through the coupled path: kinematics = 0, x1 and φ1 set by the test as a master
/// would, every communication step (inputs held over the step).
#[test]
fn regenerative_depth_with_kinematics_from_the_inputs() {
    let (v, w) = (1e-3, 10.0);
    let set = [(V::kinematics, 0.0), (V::v1, v), (V::omega, w)];
    let mut f = cosim::<BitRock, V>(1e-8, &set).unwrap();
    let dt = 2e-3;
    for k in 0..500 {
        let t = k as f64 * dt;
        f.set_real(V::x1, v * t).unwrap();
        f.set_real(V::phi1, w * t).unwrap();
        f.step(dt).unwrap();
    }
    // The inputs of t = 0.998 s are held at t = 1 s; every history sample has the same shift
    // of one step, which a straight line does not see: measured |h − v t_n| = 1.5e-19 m.
    let h = f.value(V::h);
    let exact = v * TAU / (4.0 * w);
    eprintln!("coupled: h = {h:e} m, v t_n = {exact:e} m");
    assert!((h - exact).abs() < 1e-15, "h = {h} vs {exact}");

    // Communication steps longer than t_n = 0.157 s: the crossing lies between two samples
    // 2 rad apart; measured |h − v t_n| = 3.8e-19 m (straight line again).
    let mut f = cosim::<BitRock, V>(1e-8, &set).unwrap();
    for k in 0..10 {
        let t = k as f64 * 0.2;
        f.set_real(V::x1, v * t).unwrap();
        f.set_real(V::phi1, w * t).unwrap();
        f.step(0.2).unwrap();
    }
    let h = f.value(V::h);
    eprintln!("coupled, 0.2 s steps: h − v t_n = {:e} m", h - exact);
    assert!((h - exact).abs() < 1e-15, "long steps: h = {h} vs {exact}");

    // Nothing connected: x1 and φ1 stay at their start values while v1 and ω say the bit
    // moves. The held point is not a new one, so h stays 0 (recording or looking up the held
    // point at its own time gave h = 1.6e-4 m after 2 s: a spurious Hermite wiggle).
    let mut f = cosim::<BitRock, V>(1e-8, &set).unwrap();
    run_to(&mut f, 2.0, 2e-3);
    assert_eq!(f.value(V::h_raw), 0.0);
    assert_eq!(
        f.s.model.as_ref().and_then(|m| m.memory()).map(|m| m.len()),
        Some(1)
    );
}

/// With the default axial vibration a·sin(2πft) on top of the feed, the latest-rule depth is
/// h_raw = v t_n + a[sin 2πft − sin 2πf(t − t_n)], negative (off bottom) part of the time; the
/// deepest rule (the default) compares with the deepest of all earlier passes,
/// h_raw = x(t) − max(x(t0), max_k x(t − k t_n)), k ≥ 1.
#[test]
fn regenerative_depth_under_axial_vibration() {
    for rule in [0.0, 1.0] {
        let mut f =
            cosim::<BitRock, V>(1e-8, &[(V::kinematics, 1.0), (V::depth_rule, rule)]).unwrap();
        let (v, a, fr, t_n) = (1e-3, 0.15e-3, 2.0, TAU / 40.0);
        let w = TAU * fr;
        let x = |t: f64| v * t + a * (w * t).sin();
        let (mut worst, mut off, mut lifted) = (0.0f64, 0, 0);
        for _ in 0..2000 {
            f.step(1e-3).unwrap();
            let t = f.s.time;
            if t < t_n + 1e-3 {
                continue;
            }
            let exact = if rule == 0.0 {
                x(t) - x(t - t_n)
            } else {
                let mut surface = x(0.0);
                let mut k = 1.0;
                while t - k * t_n >= 0.0 {
                    surface = surface.max(x(t - k * t_n));
                    k += 1.0;
                }
                x(t) - surface
            };
            worst = worst.max((f.value(V::h_raw) - exact).abs());
            if exact < -1e-6 {
                off += 1;
                assert_eq!(f.value(V::h), 0.0);
                assert_eq!(f.value(V::WOB), 0.0);
            }
            if f.value(V::v_bit) < -1e-4 {
                lifted += 1;
            }
        }
        // Samples every 1 ms (one internal step per communication step); the Hermite error of
        // the sine is below a (2πf dt)⁴/384 ≈ 1e-14 m: measured worst 8.6e-16 m. A lookup one
        // sample off in time would be off by up to a·2πf·1 ms ≈ 2e-6 m. The deepest rule's
        // older passes come from the folded surface (linear in φ over cells of (π/2)/512 rad,
        // i.e. 0.3 ms at 10 rad/s): its error is below a (2πf·0.3 ms)²/8 ≈ 2.7e-11 m.
        eprintln!(
            "rule {rule}: worst |h_raw − exact| = {worst:e} m, {off} steps off bottom, {lifted} lifting"
        );
        let tol = if rule == 0.0 { 1e-13 } else { 3e-11 };
        assert!(worst < tol, "rule {rule}: worst {worst:e}");
        // The default shows the off-bottom clamp and the upward motion (friction switched off).
        assert!(off > 100 && lifted > 100, "off {off}, lifted {lifted}");
    }
}

/// Save at t1, run to t2, restore, rerun: bitwise the same outputs, through the in-memory FMU
/// state and through its serialized bytes restored into a fresh instance (whose own memory
/// knows nothing of the history, so a memory missing from the state shows up as a difference).
#[test]
fn profile_memory_round_trips_through_the_fmu_state() {
    let watch = [V::h, V::h_raw, V::x_ref, V::F_bit, V::T_bit, V::P_fric];
    for (source, rule) in [(0.0, 0.0), (0.0, 1.0), (1.0, 0.0)] {
        let set = [(V::delay_source, source), (V::depth_rule, rule)];
        let mut f = cosim::<BitRock, V>(1e-8, &set).unwrap();
        run_to(&mut f, 0.5, 1e-3);
        let saved = f.snapshot();
        let bytes = Instance::<BitRock>::serialize(&saved).unwrap();
        let held = saved
            .model
            .as_ref()
            .and_then(|m| m.memory())
            .map(|m| m.len());
        assert!(
            held.unwrap_or(0) > 50,
            "the state must carry a history: {held:?}"
        );
        let trace = |f: &mut Fmu| {
            let mut out = Vec::new();
            for _ in 0..500 {
                f.step(1e-3).unwrap();
                out.extend(watch.iter().map(|&id| f.value(id).to_bits()));
            }
            out
        };
        let first = trace(&mut f);
        f.restore(&saved).unwrap();
        assert_eq!(
            trace(&mut f),
            first,
            "restore, source {source}, rule {rule}"
        );

        let mut fresh = cosim::<BitRock, V>(1e-8, &set).unwrap();
        let back = Instance::<BitRock>::deserialize(&bytes).unwrap();
        fresh.restore(&back).unwrap();
        assert_eq!(
            trace(&mut fresh),
            first,
            "deserialize, source {source}, rule {rule}"
        );
        // The history matters: h moved over the traced second half.
        let hs: Vec<f64> = first
            .chunks(watch.len())
            .map(|c| f64::from_bits(c[0]))
            .collect();
        let spread = hs.iter().cloned().fold(f64::MIN, f64::max)
            - hs.iter().cloned().fold(f64::MAX, f64::min);
        assert!(spread > 1e-4, "h spread {spread:e}");
    }
}

/// ω = 0, off bottom and the Spanos guards: every variable stays finite and the loads vanish
/// where they must.
#[test]
fn outputs_finite_at_rest_and_off_bottom() {
    let check = |set: &[(V, f64)], what: &str| -> Fmu {
        let mut f = cosim::<BitRock, V>(1e-8, set).unwrap();
        for _ in 0..100 {
            // doStep itself fails if any variable becomes non-finite.
            f.step(0.01).unwrap_or_else(|e| panic!("{what}: {e}"));
            let bad: Vec<usize> = all_values(&mut f)
                .iter()
                .enumerate()
                .filter(|(_, x)| !x.is_finite())
                .map(|(i, _)| i)
                .collect();
            assert!(bad.is_empty(), "{what}: non-finite {bad:?}");
        }
        f
    };
    // Feed without rotation: no cutter passage ever, h = x1 − x1(0) = v t, no torque at rest.
    let mut f = check(&[(V::omega, 0.0), (V::x_amp, 0.0)], "omega = 0");
    assert!((f.value(V::h) - 1e-3).abs() < 1e-15);
    assert_eq!(f.value(V::T_bit), 0.0);
    // Nothing moves at all.
    let mut f = check(&[(V::omega, 0.0), (V::v1, 0.0), (V::x_amp, 0.0)], "at rest");
    assert_eq!((f.value(V::h), f.value(V::T_bit)), (0.0, 0.0));
    // Pulled off bottom while rotating: no contact, no loads.
    for rule in [0.0, 1.0] {
        let set = [(V::v1, -1e-3), (V::x_amp, 0.0), (V::depth_rule, rule)];
        let mut f = check(&set, "off bottom");
        let loads = [V::h, V::WOB, V::F_bit, V::T_bit, V::contact];
        assert!(loads.iter().all(|&id| f.value(id) == 0.0), "rule {rule}");
        assert!(f.value(V::h_raw) < 0.0);
    }
    // Coupled mode with nothing connected (x1 never moves), and a stuck bit.
    check(
        &[(V::kinematics, 0.0), (V::omega, 0.0)],
        "coupled, omega = 0",
    );
    // Spanos: no weight, no top speed, no bit speed.
    for (fw, top, w) in [(0.0, 10.0, 10.0), (1e5, 0.0, 0.0), (1e5, 10.0, 0.0)] {
        let set = [
            (V::law, 1.0),
            (V::F_w, fw),
            (V::omega_top, top),
            (V::omega, w),
        ];
        let mut f = check(&set, "Spanos");
        if top == 0.0 {
            assert_eq!(f.value(V::delta_c), 0.0);
        }
        if fw == 0.0 || w == 0.0 {
            assert_eq!(f.value(V::T_bit), 0.0, "F_w {fw}, omega {w}");
        }
    }
    // Spanos at the field point of MODELS.md (F_w = 100 kN, Ω = ω = 10 rad/s): −3120.8 N·m.
    let mut f = check(&[(V::law, 1.0)], "Spanos field point");
    assert!(
        (f.value(V::T_bit) + 3120.8).abs() < 0.1,
        "{}",
        f.value(V::T_bit)
    );
}

/// A bad mode switch is refused at initialisation with the variable named.
#[test]
fn bad_parameters_are_named() {
    let err = cosim::<BitRock, V>(1e-8, &[(V::v_d, 0.05)]).err().unwrap();
    assert!(err.contains("v_d"), "{err}");
    let err = cosim::<BitRock, V>(1e-8, &[(V::law, 2.0)]).err().unwrap();
    assert!(err.contains("law"), "{err}");
}
