//! Seed-000 law, eqs 1–4: cutting and wear-flat friction loads from the depth of cut h.

use crate::params::Params;
use crate::smooth::{smooth_sign, step};
use crate::{Inputs, Outputs};

/// Loads for the raw depth of cut `h_raw = x1(t) − x1(t − t_n)` (eq 6), m.
///
/// * h = max(h_raw, 0): off bottom nothing is cut (MODELS.md decision).
/// * P_c = z r ζ ε h (eq 1), M_c = ½ z r² ε h (eq 2).
/// * P_fr = ½ z r l σ [1 + sgn(ẋ1)]·c(h) (eq 3), M_fr = ¼ z r² ξ μ l σ [1 + sgn(ẋ1)]·c(h)
///   (eq 4), sgn = [`smooth_sign`] of half-width `v_eps_axial`, and the contact factor
///   c(h) = s(h, 0, 0, h_contact, 1) switches friction off when the bit is not in contact.
/// * The reactive moment M = (M_c + M_fr)·sgn(φ̇1) (half-width `omega_eps`) resists the
///   rotation in either direction and vanishes at rest, so it never drives a stopped bit.
pub fn loads(p: &Params, u: &Inputs, h_raw: f64) -> Outputs {
    let z = p.z as f64;
    let h = if h_raw.is_finite() {
        h_raw.max(0.0)
    } else {
        0.0
    };
    let contact = step(h, 0.0, 0.0, p.h_contact, 1.0);
    let axial = 1.0 + smooth_sign(u.v1, p.v_eps_axial);
    let p_cut = z * p.r * p.zeta * p.epsilon * h;
    let m_cut = 0.5 * z * p.r * p.r * p.epsilon * h;
    let p_fric = 0.5 * z * p.r * p.l * p.sigma * axial * contact;
    let m_fric = 0.25 * z * p.r * p.r * p.xi * p.mu * p.l * p.sigma * axial * contact;
    let wob = p_cut + p_fric;
    let m = (m_cut + m_fric) * smooth_sign(u.omega, p.omega_eps);
    Outputs {
        wob,
        m_reactive: m,
        force_bit: -wob,
        torque_bit: -m,
        tob: m.abs(),
        p_cut,
        p_fric,
        m_cut,
        m_fric,
        h,
        h_raw: if h_raw.is_finite() { h_raw } else { 0.0 },
        contact,
        delta_c: 0.0,
        rop: 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn drilling(v1: f64, omega: f64) -> Inputs {
        Inputs {
            v1,
            omega,
            ..Inputs::default()
        }
    }

    /// Relative comparison; every value below is a product of at most ~8 doubles, so 1e-14.
    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-14 * b.abs().max(1.0)
    }

    #[test]
    fn each_term_matches_the_hand_computed_value() {
        let p = Params::default();
        let h = 2e-4;
        let o = loads(&p, &drilling(1e-3, 10.0), h);
        // z r ζ ε h = 4·0.05·0.6·50e6·2e-4 = 1200 N.
        assert!(close(o.p_cut, 1200.0), "{}", o.p_cut);
        // ½ z r² ε h = 0.5·4·0.0025·50e6·2e-4 = 50 N·m.
        assert!(close(o.m_cut, 50.0), "{}", o.m_cut);
        // ½ z r l σ·2 = 4·0.05·0.5e-3·50e6 = 5000 N (ẋ1 beyond the band: sgn = 1, h ≫ h_contact).
        assert!(close(o.p_fric, 5000.0), "{}", o.p_fric);
        // ¼ z r² ξ μ l σ·2 = 0.5·4·0.0025·1·0.6·0.5e-3·50e6 = 75 N·m.
        assert!(close(o.m_fric, 75.0), "{}", o.m_fric);
        assert!(close(o.wob, 6200.0) && close(o.force_bit, -6200.0));
        // Forward rotation: M = +125 N·m, torque on the bit −125 N·m (resisting).
        assert!(close(o.m_reactive, 125.0) && close(o.torque_bit, -125.0) && close(o.tob, 125.0));
    }

    #[test]
    fn friction_needs_downward_motion_and_contact() {
        let p = Params::default();
        // Moving up (ẋ1 < −v_eps): [1 + sgn] = 0, only cutting remains.
        let o = loads(&p, &drilling(-1e-3, 10.0), 2e-4);
        assert_eq!(o.p_fric, 0.0);
        assert!(close(o.wob, 1200.0));
        // ẋ1 = 0: [1 + sgn(0)] = 1, half the friction (the regularised sign is 0 there).
        let o = loads(&p, &drilling(0.0, 10.0), 2e-4);
        assert!(close(o.p_fric, 2500.0));
        // Half-way up the contact ramp (h = h_contact/2): c = ½.
        let o = loads(&p, &drilling(1e-3, 10.0), 0.5 * p.h_contact);
        assert!(close(o.contact, 0.5) && close(o.p_fric, 2500.0));
    }

    #[test]
    fn off_bottom_gives_zero_loads() {
        let p = Params::default();
        for h in [0.0, -1e-3, f64::NEG_INFINITY, f64::NAN] {
            let o = loads(&p, &drilling(1e-3, 10.0), h);
            assert_eq!(
                (o.wob, o.m_reactive, o.tob, o.h),
                (0.0, 0.0, 0.0, 0.0),
                "h = {h}"
            );
        }
    }

    #[test]
    fn torque_resists_rotation_and_vanishes_at_rest() {
        let p = Params::default();
        let fwd = loads(&p, &drilling(1e-3, 10.0), 2e-4);
        let back = loads(&p, &drilling(1e-3, -10.0), 2e-4);
        let rest = loads(&p, &drilling(1e-3, 0.0), 2e-4);
        assert!(fwd.torque_bit < 0.0 && back.torque_bit > 0.0);
        assert_eq!(fwd.torque_bit, -back.torque_bit);
        assert_eq!(rest.torque_bit, 0.0);
        // Inside the band the torque is ∝ ω at rate 1.5/ω_eps·(M_c+M_fr): a viscous hold.
        let slow = loads(&p, &drilling(1e-3, 1e-4), 2e-4);
        let expect = -(50.0 + 75.0) * 1.5 * 1e-4 / p.omega_eps;
        // The cubic term is (1e-3)² relative: 1e-5 relative tolerance.
        assert!((slow.torque_bit - expect).abs() < 1e-5 * expect.abs());
    }
}
