//! Smooth replacements for `sign()` and the cubic step of seed 002 eq 25.
//!
//! Every function here is C¹ (continuous with a continuous first derivative), finite for every
//! finite input and exact outside its transition band, so hand-computed values are exact there.

/// The cubic step `s(x, x0, h0, x1, h1)` of seed 002 eq 25.
///
/// `h0` for `x ≤ x0`, `h1` for `x ≥ x1`, and `h0 + (h1 − h0)·Δ²(3 − 2Δ)` with
/// `Δ = (x − x0)/(x1 − x0)` in between. Its slope is zero at both knots, so it joins the
/// constant branches with a continuous derivative. Guard: if `x1 ≤ x0` (no band) it is a plain
/// jump at `x0`, never a division by zero.
pub fn step(x: f64, x0: f64, h0: f64, x1: f64, h1: f64) -> f64 {
    if x <= x0 {
        return h0;
    }
    if x >= x1 || x1 <= x0 {
        return h1;
    }
    let d = (x - x0) / (x1 - x0);
    h0 + (h1 - h0) * d * d * (3.0 - 2.0 * d)
}

/// Regularised `sign(v)` with transition half-width `width > 0`.
///
/// `y(3 − y²)/2` with `y = v/width` clamped to [−1, 1]: odd, exactly ±1 for `|v| ≥ width`,
/// slope `1.5/width` at `v = 0` and zero slope at `|v| = width` (C¹). The linear part at zero
/// makes a load multiplied by it act like a stiff viscous damper at rest, which holds a stopped
/// body (it can creep only at speeds below `width`) instead of the weak quadratic onset a
/// cubic step from zero would give. Guard: `width ≤ 0` falls back to the plain sign with
/// `sign(0) = 0`.
pub fn smooth_sign(v: f64, width: f64) -> f64 {
    if width <= 0.0 || !width.is_finite() {
        return if v > 0.0 {
            1.0
        } else if v < 0.0 {
            -1.0
        } else {
            0.0
        };
    }
    let y = (v / width).clamp(-1.0, 1.0);
    0.5 * y * (3.0 - y * y)
}

/// Magnitude `m(x)`, `x ≥ 0`, of the smoothed Coulomb–Stribeck curve (MODELS.md decision
/// "Friction curve (eqs 22–25)"): rises from 0 at 0 to `mu_s` at `v_s`, falls to `mu_d` at
/// `v_d`, and stays at `mu_d` beyond (eq 22).
pub fn friction_magnitude(x: f64, mu_s: f64, mu_d: f64, v_s: f64, v_d: f64) -> f64 {
    let x = x.abs();
    if x < v_s {
        step(x, 0.0, 0.0, v_s, mu_s)
    } else {
        step(x, v_s, mu_s, v_d, mu_d)
    }
}

/// Magnitude `m(x)`, `x ≥ 0`, of the stick-step curve ([`crate::FrictionLaw::StickStep`]):
/// `μ_s·smooth_sign(x, v_s)` below `v_s` — the single cubic step s(v, −v_s, μ_s, v_s, −μ_s) of
/// eq 25 across zero, linear at 0 with slope 1.5 μ_s/v_s — then the same Stribeck fall to `mu_d`
/// at `v_d` as [`friction_magnitude`]. C¹ everywhere (zero slope at v_s and v_d).
pub fn stick_friction_magnitude(x: f64, mu_s: f64, mu_d: f64, v_s: f64, v_d: f64) -> f64 {
    let x = x.abs();
    if x < v_s {
        mu_s * smooth_sign(x, v_s)
    } else {
        step(x, v_s, mu_s, v_d, mu_d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central-difference slope.
    fn slope(f: impl Fn(f64) -> f64, x: f64, dx: f64) -> f64 {
        (f(x + dx) - f(x - dx)) / (2.0 * dx)
    }

    #[test]
    fn step_hits_its_knots_and_midpoint() {
        assert_eq!(step(-1.0, 0.0, 2.0, 1.0, 5.0), 2.0);
        assert_eq!(step(0.0, 0.0, 2.0, 1.0, 5.0), 2.0);
        assert_eq!(step(1.0, 0.0, 2.0, 1.0, 5.0), 5.0);
        assert_eq!(step(7.0, 0.0, 2.0, 1.0, 5.0), 5.0);
        // Δ = 1/2: Δ²(3 − 2Δ) = 1/2, so the midpoint value is the mean of h0 and h1.
        assert_eq!(step(0.5, 0.0, 2.0, 1.0, 5.0), 3.5);
        // Δ = 1/4: 1/16 · 5/2 = 5/32.
        assert!((step(0.25, 0.0, 2.0, 1.0, 5.0) - (2.0 + 3.0 * 5.0 / 32.0)).abs() < 1e-15);
        // Degenerate band: a jump, no NaN.
        assert_eq!(step(1.0, 1.0, 0.0, 1.0, 3.0), 0.0);
        assert_eq!(step(1.0 + 1e-12, 1.0, 0.0, 1.0, 3.0), 3.0);
    }

    #[test]
    fn step_is_c1_at_its_knots() {
        let f = |x| step(x, 1.0, 2.0, 3.0, -1.0);
        // One-sided slopes over dx = 1e-6 at a knot differ from the true (zero) slope by
        // O(|s''|·dx) = 6·|a|/(x1−x0)²·dx ≈ 5e-6: allow 1e-5.
        for knot in [1.0, 3.0] {
            let left = (f(knot) - f(knot - 1e-6)) / 1e-6;
            let right = (f(knot + 1e-6) - f(knot)) / 1e-6;
            assert!(
                left.abs() < 1e-5 && right.abs() < 1e-5,
                "{knot}: {left} {right}"
            );
        }
    }

    #[test]
    fn smooth_sign_values_and_slope() {
        assert_eq!(smooth_sign(0.0, 0.1), 0.0);
        assert_eq!(smooth_sign(0.1, 0.1), 1.0);
        assert_eq!(smooth_sign(-5.0, 0.1), -1.0);
        // y = 1/2: (1/2)(3 − 1/4)/2 = 11/16.
        assert!((smooth_sign(0.05, 0.1) - 11.0 / 16.0).abs() < 1e-15);
        // Slope at zero 1.5/width = 15; the cubic term contributes −1.5 y²/width ≈ 1.5e-9 at
        // dx = 1e-6, far below the 1e-6 tolerance.
        assert!((slope(|v| smooth_sign(v, 0.1), 0.0, 1e-6) - 15.0).abs() < 1e-6);
        // Zero slope where it saturates (C¹): the slope grows linearly from 0 at the knot to
        // 3·dx/width² = 3e-4 at dx = 1e-6 inside, so the one-sided quotient is 1.5e-4; a kink
        // would show as O(1/width) = O(10).
        let left = (smooth_sign(0.1, 0.1) - smooth_sign(0.1 - 1e-6, 0.1)) / 1e-6;
        assert!(left.abs() < 2e-4, "{left}");
        assert_eq!(smooth_sign(-3.0, 0.0), -1.0);
    }
}
