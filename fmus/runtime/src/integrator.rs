//! Dormand–Prince 5(4) with adaptive step size (Hairer, Nørsett & Wanner, *Solving ODEs I*,
//! §II.4–5): the in-step integrator of every co-simulation `fmi2DoStep`. Written here rather than
//! taken from a crate because the FMU needs three things at once: a state length known only at
//! run time, a hook at every accepted step (history memories record there), and the first-same-
//! as-last stage left evaluated at the accepted point, so the hook reads consistent outputs.

/// The system being integrated.
pub trait OdeSystem {
    /// dy/dt at (t, y). After the last call of an accepted step, the system's outputs correspond
    /// to the new accepted point (Dormand–Prince's last stage is evaluated there).
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String>;
    /// Called after each accepted step; the last `rhs` call was at exactly (t, y).
    fn accepted(&mut self, t: f64, y: &[f64]);
}

#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Dopri5 {
    pub rtol: f64,
    pub atol: f64,
    pub max_step: f64,
    /// Step size suggested by the last accepted step (carried across communication steps).
    pub h_next: Option<f64>,
    #[serde(skip)]
    k: Vec<Vec<f64>>,
    #[serde(skip)]
    y_stage: Vec<f64>,
    #[serde(skip)]
    y_new: Vec<f64>,
}

// Butcher tableau of Dormand & Prince (1980).
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Difference between the 5th- and 4th-order weights: the local error estimate.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Steps allowed in one call before the integrator gives up (a stiff or singular system).
const MAX_STEPS: usize = 5_000_000;

impl Dopri5 {
    pub fn new(rtol: f64, atol: f64, max_step: f64) -> Self {
        Dopri5 {
            rtol,
            atol,
            max_step,
            h_next: None,
            k: Vec::new(),
            y_stage: Vec::new(),
            y_new: Vec::new(),
        }
    }

    /// Integrates `y` from `t0` to exactly `t1`. Returns the number of accepted steps.
    pub fn integrate(
        &mut self,
        sys: &mut impl OdeSystem,
        t0: f64,
        t1: f64,
        y: &mut [f64],
    ) -> Result<usize, String> {
        let n = y.len();
        if self.k.len() != 7 || self.k[0].len() != n {
            self.k = vec![vec![0.0; n]; 7];
            self.y_stage = vec![0.0; n];
            self.y_new = vec![0.0; n];
        }
        if t1 <= t0 {
            return Ok(0);
        }
        let span = t1 - t0;
        let mut h = self
            .h_next
            .unwrap_or(span.min(self.max_step) * 0.1)
            .min(self.max_step);
        let mut t = t0;
        sys.rhs(t, y, &mut self.k[0])?;
        let mut accepted = 0;
        for _ in 0..MAX_STEPS {
            let last = t + h >= t1 - 1e-12 * span.max(t1.abs());
            let h_try = if last { t1 - t } else { h };
            let err = self.attempt(sys, t, h_try, y)?;
            if err <= 1.0 {
                t = if last { t1 } else { t + h_try };
                y.copy_from_slice(&self.y_new);
                self.k.swap(0, 6);
                accepted += 1;
                sys.accepted(t, y);
                let grow = (0.9 * err.max(1e-10).powf(-0.2)).clamp(0.2, 5.0);
                // The truncated last step says little about the natural step size.
                if !last || h_try >= 0.5 * h {
                    h = (h_try * grow).min(self.max_step);
                    self.h_next = Some(h);
                }
                if last {
                    return Ok(accepted);
                }
            } else {
                h = h_try * (0.9 * err.powf(-0.2)).clamp(0.1, 0.9);
                if h < 1e-14 * t.abs().max(1.0) {
                    return Err(format!(
                        "integrator step size {h:e} s underflowed at t = {t} s (stiff or singular system)"
                    ));
                }
            }
        }
        Err(format!(
            "integrator took more than {MAX_STEPS} steps between t = {t0} s and {t1} s"
        ))
    }

    /// One trial step; leaves the candidate in `y_new`, its derivative in `k[6]`, and returns
    /// the scaled error norm (≤ 1 accepts).
    fn attempt(
        &mut self,
        sys: &mut impl OdeSystem,
        t: f64,
        h: f64,
        y: &[f64],
    ) -> Result<f64, String> {
        let n = y.len();
        for s in 1..7 {
            #[allow(clippy::needless_range_loop)] // column i across the k vectors
            for i in 0..n {
                let mut acc = 0.0;
                for (j, a) in A[s][..s].iter().enumerate() {
                    acc += a * self.k[j][i];
                }
                self.y_stage[i] = y[i] + h * acc;
            }
            sys.rhs(t + C[s] * h, &self.y_stage, &mut self.k[s])?;
            if s == 6 {
                self.y_new.copy_from_slice(&self.y_stage);
            }
        }
        let mut sum = 0.0;
        #[allow(clippy::needless_range_loop)] // column i across the k vectors
        for i in 0..n {
            let mut e = 0.0;
            for (s, w) in E.iter().enumerate() {
                e += w * self.k[s][i];
            }
            let scale = self.atol + self.rtol * y[i].abs().max(self.y_new[i].abs());
            sum += (h * e / scale).powi(2);
        }
        let err = if n == 0 { 0.0 } else { (sum / n as f64).sqrt() };
        if !err.is_finite() {
            // A NaN or overflow in a trial stage: shrink the step rather than accept it.
            return Ok(1e6);
        }
        Ok(err)
    }
}

/// Fixed-step classical RK4, for tests that need a known step size (error ∝ h⁴), e.g. energy
/// balances whose residual must halve at the rate the step implies.
/// One classical RK4 step of ẋ = f(t, x).
pub fn rk4_step(f: &mut impl FnMut(f64, &[f64], &mut [f64]), t: f64, x: &mut [f64], h: f64) {
    let n = x.len();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut tmp = vec![0.0; n];
    f(t, x, &mut k1);
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * h * k1[i];
    }
    f(t + 0.5 * h, &tmp, &mut k2);
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * h * k2[i];
    }
    f(t + 0.5 * h, &tmp, &mut k3);
    for i in 0..n {
        tmp[i] = x[i] + h * k3[i];
    }
    f(t + h, &tmp, &mut k4);
    for i in 0..n {
        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

/// Integrates from t = 0 to `t_end` with `steps` RK4 steps; returns the final state.
pub fn rk4(
    mut f: impl FnMut(f64, &[f64], &mut [f64]),
    x0: &[f64],
    t_end: f64,
    steps: usize,
) -> Vec<f64> {
    let h = t_end / steps as f64;
    let mut x = x0.to_vec();
    for s in 0..steps {
        rk4_step(&mut f, s as f64 * h, &mut x, h);
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Harmonic {
        accepted: usize,
    }
    impl OdeSystem for Harmonic {
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
            dy[0] = y[1];
            dy[1] = -y[0];
            Ok(())
        }
        fn accepted(&mut self, _t: f64, _y: &[f64]) {
            self.accepted += 1;
        }
    }

    #[test]
    fn harmonic_oscillator_meets_tolerance() {
        let mut sys = Harmonic { accepted: 0 };
        let mut ig = Dopri5::new(1e-10, 1e-12, 1.0);
        let mut y = [1.0, 0.0];
        let mut t = 0.0;
        // Many communication steps, as an FMU sees them.
        for _ in 0..100 {
            ig.integrate(&mut sys, t, t + 0.1, &mut y).unwrap();
            t += 0.1;
        }
        // Global error of a 1e-10 local tolerance over ~1.6 periods stays near 1e-9.
        assert!((y[0] - 10f64.cos()).abs() < 1e-8, "{}", y[0] - 10f64.cos());
        assert!((y[1] + 10f64.sin()).abs() < 1e-8);
        assert!(sys.accepted >= 100);
    }

    #[test]
    fn fifth_order_convergence() {
        // With tolerance disabled (huge) and fixed max_step, the error must fall as h^5.
        let err = |h: f64| {
            let mut sys = Harmonic { accepted: 0 };
            let mut ig = Dopri5::new(1e9, 1e9, h);
            ig.h_next = Some(h);
            let mut y = [1.0, 0.0];
            ig.integrate(&mut sys, 0.0, 2.0, &mut y).unwrap();
            (y[0] - 2f64.cos()).abs()
        };
        // Measured errors 1.4e-9, 5.9e-11, 2.0e-12, 6.3e-14 for h = 0.1 … 0.0125: orders 4.60,
        // 4.84, 5.03, approaching 5 as h shrinks. Take the finest pair still far above rounding.
        let order = (err(0.025) / err(0.0125)).log2();
        assert!((order - 5.0).abs() < 0.3, "measured order {order}");
    }

    struct Blowup;
    impl OdeSystem for Blowup {
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
            dy[0] = y[0] * y[0];
            Ok(())
        }
        fn accepted(&mut self, _t: f64, _y: &[f64]) {}
    }

    #[test]
    fn finite_time_blowup_is_an_error_not_a_nan() {
        let mut ig = Dopri5::new(1e-8, 1e-10, 1.0);
        let mut y = [1.0];
        // y = 1/(1-t) blows up at t = 1.
        let r = ig.integrate(&mut Blowup, 0.0, 2.0, &mut y);
        assert!(r.is_err());
    }
}
