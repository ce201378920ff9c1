//! Spanos law, seed 002 eqs 19–25, as settled in MODELS.md.
//!
//! Speeds: the friction coefficient μ and the sign of the cutting torque use the **bit** speed
//! ω (eq 19 writes μ(ω)); the rate of penetration (eq 21) and the cut depth (eq 20) use the
//! **top** (rotary-table) speed Ω, as printed.

use crate::params::FrictionLaw;
use crate::params::Params;
use crate::smooth::{friction_magnitude, smooth_sign, stick_friction_magnitude};
use crate::{Inputs, Outputs};

/// Smoothed Coulomb–Stribeck friction coefficient (eqs 22–25 as settled):
/// μ(v) = −sign(v)·m(|v|), m(x) = s(x, 0, 0, v_s, μ_s) below v_s, s(x, v_s, μ_s, v_d, μ_d) up to
/// v_d, μ_d beyond. μ(0) = 0, μ(±v_s) = ∓μ_s, μ(±v_d) = ∓μ_d, and C¹ everywhere (m(0) = 0 and
/// m'(0) = 0, so the sign flip at 0 is smooth).
///
/// With [`FrictionLaw::StickStep`] the branch below v_s is instead the single step
/// s(v, −v_s, μ_s, v_s, −μ_s) through μ(0) = 0 and μ(∓v_s) = ±μ_s, linear at 0 (a stop).
pub fn mu(v: f64, p: &Params) -> f64 {
    let m = match p.friction_law {
        FrictionLaw::CubicOnset => friction_magnitude(v, p.mu_s, p.mu_d, p.v_s, p.v_d),
        FrictionLaw::StickStep => stick_friction_magnitude(v, p.mu_s, p.mu_d, p.v_s, p.v_d),
    };
    if v > 0.0 {
        -m
    } else if v < 0.0 {
        m
    } else {
        0.0
    }
}

/// Rate of penetration r_p of eq 21 in m/s, clamped ≥ 0: e1·F_w·√Ω + e2 in m/h (F_w in N,
/// Ω in rad/s), divided by 3600. Ω ≤ 0 uses √0 (no rotation, no penetration from it).
pub fn rate_of_penetration(p: &Params, f_w: f64, omega_top: f64) -> f64 {
    let rp_m_per_h = p.e1 * f_w * omega_top.max(0.0).sqrt() + p.e2;
    if rp_m_per_h.is_finite() {
        rp_m_per_h.max(0.0) / 3600.0
    } else {
        0.0
    }
}

/// Average cut depth per revolution δ_c = 2π r_p/Ω (eq 20), m; 0 when r_p ≤ 0 or
/// Ω ≤ `omega_min` (no division by a vanishing speed).
pub fn cut_depth(p: &Params, f_w: f64, omega_top: f64) -> f64 {
    let rp = rate_of_penetration(p, f_w, omega_top);
    if rp <= 0.0 || omega_top <= p.omega_min {
        0.0
    } else {
        2.0 * std::f64::consts::PI * rp / omega_top
    }
}

/// T_bit = F_w[(2/3) r_h μ(ω) − ζ √(r_h δ_c)·sgn(ω)] (eq 19 with both terms resisting),
/// sgn = [`smooth_sign`] of half-width v_s. For ω ≥ 0 this is the MODELS.md form
/// −F_w[(2/3) r_h m(|ω|) + ζ √(r_h δ_c) sgn(ω)]; for ω < 0 the friction term keeps resisting
/// (μ(ω) carries the sign). F_w ≤ 0 (off bottom) gives zero torque.
pub fn loads(p: &Params, u: &Inputs) -> Outputs {
    let f_w = if u.f_w.is_finite() {
        u.f_w.max(0.0)
    } else {
        0.0
    };
    let omega = if u.omega.is_finite() { u.omega } else { 0.0 };
    let delta_c = cut_depth(p, f_w, u.omega_top);
    let friction = f_w * (2.0 / 3.0) * p.r_h * mu(omega, p);
    let cutting = -f_w * p.zeta_spanos * (p.r_h * delta_c).sqrt() * smooth_sign(omega, p.v_s);
    let t_bit = friction + cutting;
    Outputs {
        wob: f_w,
        m_reactive: -t_bit,
        force_bit: -f_w,
        torque_bit: t_bit,
        tob: t_bit.abs(),
        p_cut: 0.0,
        p_fric: 0.0,
        m_cut: cutting.abs(),
        m_fric: friction.abs(),
        h: 0.0,
        h_raw: 0.0,
        contact: if f_w > 0.0 { 1.0 } else { 0.0 },
        delta_c,
        rop: rate_of_penetration(p, f_w, u.omega_top),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inputs(f_w: f64, omega: f64, omega_top: f64) -> Inputs {
        Inputs {
            f_w,
            omega,
            omega_top,
            ..Inputs::default()
        }
    }

    #[test]
    fn friction_curve_meets_the_seed_points() {
        let p = Params::spanos();
        assert_eq!(mu(0.0, &p), 0.0);
        assert_eq!(mu(p.v_s, &p), -p.mu_s);
        assert_eq!(mu(-p.v_s, &p), p.mu_s);
        assert_eq!(mu(p.v_d, &p), -p.mu_d);
        assert_eq!(mu(-p.v_d, &p), p.mu_d);
        assert_eq!(mu(50.0, &p), -p.mu_d);
        // Midpoint of the Stribeck fall: mean of μ_s and μ_d.
        let mid = 0.5 * (p.v_s + p.v_d);
        assert!((mu(mid, &p) + 0.5 * (p.mu_s + p.mu_d)).abs() < 1e-15);
        // Odd.
        for v in [0.03, 0.4, 2.0] {
            assert_eq!(mu(v, &p), -mu(-v, &p));
        }
    }

    #[test]
    fn friction_curve_is_c1_at_every_knot() {
        let p = Params::spanos();
        let f = |v| mu(v, &p);
        // One-sided difference quotients over dx differ from the one-sided derivatives by
        // ≤ max|μ''|·dx/2; max|μ''| = 6·μ_s/v_s² = 210 (below v_s), so with dx = 1e-7 the error
        // is ≤ 1.1e-5. A kink of the printed eqs 23–24 would show as an O(1) jump.
        let dx = 1e-7;
        for knot in [-p.v_d, -p.v_s, 0.0, p.v_s, p.v_d] {
            let left = (f(knot) - f(knot - dx)) / dx;
            let right = (f(knot + dx) - f(knot)) / dx;
            assert!(
                (left - right).abs() < 2.5e-5,
                "knot {knot}: {left} vs {right}"
            );
            // The derivative at every knot is zero (flat joins of the cubic steps).
            assert!(left.abs() < 2.5e-5, "knot {knot}: slope {left}");
        }
        // Continuity of the derivative across the whole range: the largest change of the
        // difference quotient between neighbouring points stays O(μ''·dx).
        let n = 20_000;
        let (a, b) = (-1.5 * p.v_d, 1.5 * p.v_d);
        let h = (b - a) / n as f64;
        let mut prev = (f(a + h) - f(a)) / h;
        for i in 1..n {
            let x = a + i as f64 * h;
            let d = (f(x + h) - f(x)) / h;
            // |Δ slope| ≤ max|μ''|·2h = 210·2·1.5e-4 = 0.063.
            assert!((d - prev).abs() < 0.07, "slope jump at {x}");
            prev = d;
        }
    }

    fn stick() -> Params {
        Params {
            friction_law: FrictionLaw::StickStep,
            v_s: 0.02,
            v_d: 6.0,
            ..Params::spanos()
        }
    }

    #[test]
    fn stick_step_meets_the_seed_points_and_is_linear_at_zero() {
        let p = stick();
        assert_eq!(mu(0.0, &p), 0.0);
        assert_eq!(mu(p.v_s, &p), -p.mu_s);
        assert_eq!(mu(-p.v_s, &p), p.mu_s);
        assert_eq!(mu(p.v_d, &p), -p.mu_d);
        assert_eq!(mu(-p.v_d, &p), p.mu_d);
        // The branch below v_s is eq 25's single step s(v, −v_s, μ_s, v_s, −μ_s).
        for v in [-0.015, -0.004, 0.001, 0.01, 0.019] {
            let s = crate::step(v, -p.v_s, p.mu_s, p.v_s, -p.mu_s);
            assert!((mu(v, &p) - s).abs() < 1e-15, "{v}");
        }
        // Slope at 0: −1.5 μ_s/v_s = −26.25; the cubic term changes the central quotient by
        // 1.5 μ_s dx²/v_s³ = 6.6e-9 at dx = 1e-6, far below the 1e-6 tolerance.
        let dx = 1e-6;
        let slope = (mu(dx, &p) - mu(-dx, &p)) / (2.0 * dx);
        assert!((slope + 1.5 * p.mu_s / p.v_s).abs() < 1e-6, "{slope}");
        // C¹ at ±v_s and ±v_d: one-sided quotients over dx = 1e-7 differ by O(μ''·dx)
        // (μ'' ≤ 3 μ_s/v_s² = 2625 below v_s → 2.6e-4); a kink would be O(μ_s/v_s) = O(10).
        let f = |v| mu(v, &p);
        let dx = 1e-7;
        for knot in [-p.v_d, -p.v_s, p.v_s, p.v_d] {
            let left = (f(knot) - f(knot - dx)) / dx;
            let right = (f(knot + dx) - f(knot)) / dx;
            assert!(
                (left - right).abs() < 5e-4,
                "knot {knot}: {left} vs {right}"
            );
        }
    }

    /// The stop: one body J ω̇ = T + T_bit(ω) under a constant torque T below the static limit
    /// T_s = F_w (2/3) r_h μ_s settles at ω* with m(ω*) = T/(F_w (2/3) r_h). With the stick
    /// step, y(3 − y²)/2 ≥ y on [0, 1] gives ω* ≤ v_s·T/T_s (a stop to within that bound);
    /// with the cubic onset 3y² − 2y³ ≤ 3y² gives ω* ≥ v_s·√(T/(3 T_s)): at T = T_s/4,
    /// 0.29 v_s, against ≤ 0.25 v_s (and ≈ (2/3)·0.25 v_s = 0.17 v_s in fact).
    #[test]
    fn a_loaded_bit_stops_with_the_stick_step_and_creeps_with_the_cubic_onset() {
        let f_w = 10.0;
        let settle = |p: &Params, t_drive: f64| {
            let (j, h) = (0.0318, 1e-5);
            let mut w: f64 = 0.0;
            for _ in 0..200_000 {
                let tb = loads(p, &inputs(f_w, w, 0.0)).torque_bit;
                w += h * (t_drive + tb) / j;
            }
            w
        };
        let p = stick();
        let t_s = f_w * (2.0 / 3.0) * p.r_h * p.mu_s;
        let w_stick = settle(&p, 0.25 * t_s);
        // Exact creep speed: y(3 − y²)/2 = 1/4 → y = 0.16744 (Newton on the cubic).
        let mut y: f64 = 0.25;
        for _ in 0..50 {
            y -= (0.5 * y * (3.0 - y * y) - 0.25) / (1.5 * (1.0 - y * y));
        }
        // Explicit Euler at h = 1e-5 s against a time constant J/(1.5 T_s/v_s) = 2.3e-3 s:
        // 2 s are ~870 time constants, so ω has reached ω* to rounding.
        assert!(
            (w_stick - y * p.v_s).abs() < 1e-9 * p.v_s,
            "{w_stick} vs {}",
            y * p.v_s
        );
        assert!(w_stick <= 0.25 * p.v_s);
        let q = Params {
            friction_law: FrictionLaw::CubicOnset,
            ..stick()
        };
        let w_creep = settle(&q, 0.25 * t_s);
        assert!(w_creep >= p.v_s * (0.25f64 / 3.0).sqrt(), "{w_creep}");
        assert!(w_creep > 1.7 * w_stick, "{w_creep} vs {w_stick}");
        // Above the static limit no equilibrium below v_s exists: the bit breaks away.
        assert!(settle(&p, 1.01 * t_s) > p.v_s);
    }

    #[test]
    fn field_point_of_the_models_decision() {
        // F_w = 100 kN, Ω = ω = 10 rad/s (MODELS.md): r_p = 1.57e-5·1e5·√10 − 0.658 m/h.
        let p = Params::spanos();
        let rp_h = 1.57 * 10f64.sqrt() - 0.658;
        let o = loads(&p, &inputs(1e5, 10.0, 10.0));
        assert!((o.rop * 3600.0 - rp_h).abs() < 1e-12);
        assert!((rp_h - 4.3068).abs() < 1e-4);
        let delta_c = 2.0 * std::f64::consts::PI * rp_h / 3600.0 / 10.0;
        assert!((o.delta_c - delta_c).abs() < 1e-15);
        assert!((o.delta_c - 0.75168e-3).abs() < 1e-7, "δ_c = {}", o.delta_c);
        // ω = 10 > v_d: μ = −μ_d, sgn = 1.
        let t = -1e5 * ((2.0 / 3.0) * 0.1555 * 0.3 + 0.01 * (0.1555 * delta_c).sqrt());
        assert!((o.torque_bit - t).abs() < 1e-9, "{} vs {t}", o.torque_bit);
        assert!((o.torque_bit + 3120.8).abs() < 0.1, "{}", o.torque_bit);
        assert_eq!(o.wob, 1e5);
        assert_eq!(o.force_bit, -1e5);
        assert_eq!(o.m_reactive, -o.torque_bit);
    }

    #[test]
    fn guards_keep_values_finite() {
        let p = Params::spanos();
        // Ω → 0: r_p = e2 < 0 → δ_c = 0, only friction.
        for omega_top in [0.0, 1e-300, -5.0, 1e-4] {
            let o = loads(&p, &inputs(1e5, 10.0, omega_top));
            assert_eq!(o.delta_c, 0.0);
            assert!(o.torque_bit.is_finite());
            assert!((o.torque_bit + 1e5 * (2.0 / 3.0) * 0.1555 * 0.3).abs() < 1e-9);
        }
        // e2 > 0 would give r_p > 0 at Ω → 0: δ_c is forced to 0 below omega_min.
        let q = Params {
            e2: 1.0,
            ..Params::spanos()
        };
        assert_eq!(cut_depth(&q, 1e5, 1e-6), 0.0);
        assert!(cut_depth(&q, 1e5, 2e-3) > 0.0 && cut_depth(&q, 1e5, 2e-3).is_finite());
        // Low WOB: r_p < 0 → δ_c = 0.
        assert_eq!(cut_depth(&p, 1e3, 10.0), 0.0);
        // Off bottom: no torque. NaN WOB is treated as off bottom.
        for f_w in [0.0, -1e4, f64::NAN] {
            let o = loads(&p, &inputs(f_w, 10.0, 10.0));
            assert_eq!((o.torque_bit, o.wob), (0.0, 0.0));
        }
    }

    #[test]
    fn torque_resists_in_both_directions_and_vanishes_at_rest() {
        let p = Params::spanos();
        let fwd = loads(&p, &inputs(1e5, 10.0, 10.0));
        let back = loads(&p, &inputs(1e5, -10.0, 10.0));
        assert!(fwd.torque_bit < 0.0 && back.torque_bit > 0.0);
        assert_eq!(fwd.torque_bit, -back.torque_bit);
        assert_eq!(loads(&p, &inputs(1e5, 0.0, 10.0)).torque_bit, 0.0);
        // At ω = v_s the friction part is μ_s: the static peak.
        let o = loads(&p, &inputs(1e5, p.v_s, 10.0));
        assert!((o.m_fric - 1e5 * (2.0 / 3.0) * 0.1555 * 0.35).abs() < 1e-9);
    }
}
