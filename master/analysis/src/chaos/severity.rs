//! Vibration severity I_c = a_rms^1.5 · t_d^0.5 (seed 002 §5, eq 26, after its ref. [42]) and
//! the drill-string integrity failure risk F_r of seed 002 eq 27.

/// Severity of one data set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Severity {
    /// RMS acceleration a_rms = √(1/t_d ∫₀^{t_d} a² dt) (eq 26), trapezoidal rule.
    pub a_rms: f64,
    /// Duration t_d = (N − 1)·dt, seconds.
    pub t_d: f64,
    /// I_c = a_rms^1.5 · t_d^0.5 (units: (m/s²)^1.5 · s^0.5 for a in m/s²).
    pub i_c: f64,
}

/// Severity index of an acceleration record `a` sampled every `dt` seconds (N ≥ 2).
pub fn severity(a: &[f64], dt: f64) -> Severity {
    assert!(a.len() >= 2 && dt > 0.0);
    let t_d = (a.len() - 1) as f64 * dt;
    let integral: f64 = a
        .windows(2)
        .map(|w| 0.5 * (w[0] * w[0] + w[1] * w[1]) * dt)
        .sum();
    let a_rms = (integral / t_d).sqrt();
    Severity {
        a_rms,
        t_d,
        i_c: a_rms.powf(1.5) * t_d.sqrt(),
    }
}

/// Risk index F_r of seed 002 eq 27 over consecutive data sets n = 0 … N−1 with largest
/// Lyapunov exponents `lle[n]` and severities `sev[n]`:
/// term_n = ((L_n − L_{n+1})/L_n + 1) · a_rms,n^1.5 · t_d,n^0.5 for n = 0 … N−2, and
/// F_r = Σ term_n. The equation leaves open whose a_rms and t_d multiply the LLE change; we
/// take data set n's (the one the change starts from). `cumulative[n]` is F_r after n+1
/// terms, the running index plotted in the seed's Fig. 15.
#[derive(Clone, Debug, PartialEq)]
pub struct RiskIndex {
    /// Per-data-set terms.
    pub terms: Vec<f64>,
    /// Running sum of the terms.
    pub cumulative: Vec<f64>,
    /// F_r, the total.
    pub total: f64,
}

/// F_r from per-data-set LLEs and severities (same length, ≥ 2; L_n ≠ 0).
pub fn risk_index(lle: &[f64], sev: &[Severity]) -> RiskIndex {
    assert!(lle.len() == sev.len() && lle.len() >= 2);
    let terms: Vec<f64> = (0..lle.len() - 1)
        .map(|n| ((lle[n] - lle[n + 1]) / lle[n] + 1.0) * sev[n].i_c)
        .collect();
    let mut acc = 0.0;
    let cumulative: Vec<f64> = terms
        .iter()
        .map(|t| {
            acc += t;
            acc
        })
        .collect();
    RiskIndex {
        total: acc,
        terms,
        cumulative,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn severity_of_a_sine_and_risk_arithmetic() {
        // a = A sin(ωt) over whole periods: a_rms = A/√2.
        let dt = 1e-3;
        let a: Vec<f64> = (0..=10_000)
            .map(|i| 3.0 * (2.0 * std::f64::consts::PI * 5.0 * i as f64 * dt).sin())
            .collect();
        let s = severity(&a, dt);
        assert!((s.t_d - 10.0).abs() < 1e-12);
        assert!((s.a_rms - 3.0 / 2f64.sqrt()).abs() < 1e-9);
        assert!((s.i_c - s.a_rms.powf(1.5) * 10f64.sqrt()).abs() < 1e-12);
        // Constant LLE: every factor is 1, F_r = Σ I_c of the first N−1 sets.
        let r = risk_index(&[0.5, 0.5, 0.5], &[s, s, s]);
        assert!((r.total - 2.0 * s.i_c).abs() < 1e-12);
        // LLE halves: factor (0.5 − 0.25)/0.5 + 1 = 1.5.
        let r = risk_index(&[0.5, 0.25], &[s, s]);
        assert!((r.terms[0] - 1.5 * s.i_c).abs() < 1e-12);
        assert_eq!(r.cumulative, vec![r.total]);
    }
}
