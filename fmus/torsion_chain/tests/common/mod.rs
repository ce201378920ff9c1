//! Test helpers: a fixed-step RK4 and a finite-difference-free Jacobian of a linear rhs.
#![allow(dead_code)]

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
