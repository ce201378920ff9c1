//! Steering force, pad torque: hand-computed values, sign, and ω = 0.

use rss_actuator::{pad_friction, pad_phase, pad_torque, steering_force, Inputs, PadPhase, Params};
use std::f64::consts::{FRAC_PI_6, PI, TAU};

#[test]
fn steering_force_matches_eq18_in_newtons() {
    let p = Params::default();
    // 5 MPa: 5.4275·5 + 0.1057 = 27.2432 kN.
    assert!((steering_force(&p, 5e6) - 27_243.2).abs() < 1e-9);
    // 0 MPa: the fit's intercept, 105.7 N.
    assert!((steering_force(&p, 0.0) - 105.7).abs() < 1e-12);
    // 12 MPa: 65.1300 + 0.1057 = 65.2357 kN.
    assert!((steering_force(&p, 12e6) - 65_235.7).abs() < 1e-9);
    // Below −0.1057/5.4275 MPa the fit would go negative: clamped.
    assert_eq!(steering_force(&p, -1e6), 0.0);
}

#[test]
fn pad_torque_matches_hand_computed_values() {
    let p = Params::default();
    // Rotation phase 3·π/6 = π/2: sin = 1, full pad load.
    let u = Inputs {
        dp: 5e6,
        omega: 2.0,
        phi_b: FRAC_PI_6,
    };
    let load = pad_torque(&p, 0.0, &u);
    assert!((load.phase - PI / 2.0).abs() < 1e-15);
    assert!((load.normal_force - 27_243.2).abs() < 1e-9);
    // ω = 2 > v_d: μ_d = 0.3; T_Y = −27243.2·0.3·0.0841 = −687.345936 N·m.
    assert!((load.t_y + 687.345_936).abs() < 1e-9, "{}", load.t_y);
    // ω = −0.05 (half of v_s): Δ = 0.5, m = 0.35·0.25·2 = 0.175, torque positive (resists
    // negative rotation): +27243.2·0.175·0.0841 = +400.951_796.
    let u2 = Inputs { omega: -0.05, ..u };
    assert!((pad_torque(&p, 0.0, &u2).t_y - 400.951_796).abs() < 1e-9);
    // ω = 0.55, midway on [v_s, v_d]: m = 0.35 − 0.05·0.5 = 0.325;
    // phase 3·π/18 = π/6: N = 0.5·27243.2 = 13621.6; T_Y = −13621.6·0.325·0.0841 = −372.312_382.
    let u3 = Inputs {
        omega: 0.55,
        phi_b: PI / 18.0,
        ..u
    };
    assert!((pad_torque(&p, 0.0, &u3).t_y + 372.312_382).abs() < 1e-9);
    // Phase in the negative half (3φ_b = 3π/2): no pad pushes, no torque.
    let u4 = Inputs {
        phi_b: PI / 2.0,
        ..u
    };
    assert_eq!(pad_torque(&p, 0.0, &u4).normal_force, 0.0);
    assert_eq!(pad_torque(&p, 0.0, &u4).t_y, 0.0);
}

#[test]
fn friction_curve_meets_the_seed_points_and_is_continuous() {
    let p = Params::default();
    assert_eq!(pad_friction(&p, 0.0), 0.0);
    assert!((pad_friction(&p, p.v_s) - p.mu_s).abs() < 1e-15);
    assert!((pad_friction(&p, p.v_d) - p.mu_d).abs() < 1e-15);
    assert_eq!(pad_friction(&p, 50.0), p.mu_d);
    // Continuity across the joints: steps of 1e-9 change m by at most slope·1e-9 (slope
    // ≤ 1.5·μ_s/v_s ≈ 5.3 1/(rad/s)).
    for x in [p.v_s, p.v_d] {
        let jump = (pad_friction(&p, x + 1e-9) - pad_friction(&p, x - 1e-9)).abs();
        assert!(jump < 1e-8, "jump {jump} at {x}");
    }
}

#[test]
fn pad_torque_always_resists_rotation() {
    for phase in [
        PadPhase::Rotation,
        PadPhase::Eq13Consistent,
        PadPhase::Eq13Literal,
    ] {
        let p = Params {
            phase,
            ..Params::default()
        };
        for i in 0..400 {
            let omega = 10.0 * ((i as f64) / 200.0 - 1.0).powi(3) + 1e-7 * (i as f64 - 200.0);
            let phi_b = 0.37 * i as f64;
            let t = 1e-4 * i as f64;
            let load = pad_torque(
                &p,
                t,
                &Inputs {
                    dp: 3e6,
                    omega,
                    phi_b,
                },
            );
            assert!(load.normal_force >= 0.0);
            assert!(load.t_y * omega <= 0.0, "T_Y = {} at ω = {omega}", load.t_y);
            if load.normal_force > 1.0 && omega.abs() > 1e-3 {
                assert!(load.t_y * omega < 0.0, "no resistance at ω = {omega}");
            }
        }
    }
}

#[test]
fn no_nan_at_zero_speed() {
    for phase in [
        PadPhase::Rotation,
        PadPhase::Eq13Consistent,
        PadPhase::Eq13Literal,
    ] {
        let p = Params {
            phase,
            ..Params::default()
        };
        for omega in [0.0, -0.0, 1e-300, -1e-300] {
            let load = pad_torque(
                &p,
                0.3,
                &Inputs {
                    dp: 5e6,
                    omega,
                    phi_b: 0.5,
                },
            );
            assert!(load.t_y.is_finite() && load.t_y.abs() < 1e-200, "{load:?}");
        }
    }
}

#[test]
fn phase_modes_use_their_frequencies() {
    let p = Params {
        phase: PadPhase::Eq13Consistent,
        ..Params::default()
    };
    let f = rss_actuator::f_f_consistent(&p);
    assert!((pad_phase(&p, 0.25 / f, 9.0) - PI / 2.0).abs() < 1e-12);
    let p = Params {
        phase: PadPhase::Eq13Literal,
        k_s: 1.2e-4,
        ..Params::default()
    };
    let f = rss_actuator::f_f_literal(&p);
    assert!((pad_phase(&p, 1e-3, 9.0) - 1e-3 / (TAU * f)).abs() < 1e-9);
}

#[test]
fn validation_rejects_bad_values() {
    Params::default().validate().unwrap();
    let bad = [
        (
            Params {
                m_a: 0.0,
                ..Params::default()
            },
            "M_a",
        ),
        (
            Params {
                m_p: -12.5,
                ..Params::default()
            },
            "M_p",
        ),
        (
            Params {
                k_s: 0.0,
                ..Params::default()
            },
            "K_s",
        ),
        (
            Params {
                pad_radius: f64::NAN,
                ..Params::default()
            },
            "pad_radius",
        ),
        (
            Params {
                v_d: 0.05,
                ..Params::default()
            },
            "v_d",
        ),
        (
            Params {
                n_pads: 0,
                ..Params::default()
            },
            "n_pads",
        ),
        (
            Params {
                c_v: -1.0,
                ..Params::default()
            },
            "c_v",
        ),
    ];
    for (p, name) in bad {
        let err = p.validate().expect_err(name);
        assert!(err.contains(name), "'{err}' should name {name}");
    }
}
