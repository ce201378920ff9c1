//! Poincaré section of the midspan displacement and a largest-Lyapunov-exponent estimate.
//!
//! `cargo run --release -p fluid_pipe --example poincare -- [u0 mu omega k_a k_b periods]`
//! Defaults: the default experiment. Prints η(0.5) and ∂η/∂τ(0.5) once per forcing period
//! (after a transient of half the periods), then the LLE per unit τ (Benettin, two nearby
//! trajectories, renormalised every period).

use fluid_pipe::{derivatives, displacement, initial_state, n_states, velocity, Inputs, Params};

fn rk4_step(p: &Params, t: f64, x: &mut [f64], h: f64, inp: &Inputs) {
    let n = x.len();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut y = vec![0.0; n];
    derivatives(p, t, x, inp, &mut k1);
    (0..n).for_each(|i| y[i] = x[i] + 0.5 * h * k1[i]);
    derivatives(p, t + 0.5 * h, &y, inp, &mut k2);
    (0..n).for_each(|i| y[i] = x[i] + 0.5 * h * k2[i]);
    derivatives(p, t + 0.5 * h, &y, inp, &mut k3);
    (0..n).for_each(|i| y[i] = x[i] + h * k3[i]);
    derivatives(p, t + h, &y, inp, &mut k4);
    (0..n).for_each(|i| x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
}

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let mut inp = Inputs::default();
    let mut p = Params::default();
    let get = |k: usize, d: f64| args.get(k).copied().unwrap_or(d);
    inp.u0 = get(0, inp.u0);
    inp.mu = get(1, inp.mu);
    inp.omega = get(2, inp.omega);
    p.k_a = get(3, p.k_a);
    p.k_b = get(4, p.k_b);
    let periods = get(5, 400.0) as usize;
    p.validate().expect("parameters");

    let period = 2.0 * std::f64::consts::PI / inp.omega;
    let sub = ((period / 1e-3).ceil() as usize).max(50);
    let h = period / sub as f64;
    let mut x = initial_state(&p);
    let d0 = 1e-9;
    let mut y = x.clone();
    y[0] += d0;
    let mut log_sum = 0.0;
    let mut t = 0.0;
    for k in 0..periods {
        for _ in 0..sub {
            rk4_step(&p, t, &mut x, h, &inp);
            rk4_step(&p, t, &mut y, h, &inp);
            t += h;
        }
        let dist = x
            .iter()
            .zip(&y)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            .sqrt();
        if k >= periods / 2 {
            log_sum += (dist / d0).ln();
            println!(
                "{:.6e} {:.6e}",
                displacement(&p, &x, 0.5),
                velocity(&p, &x, 0.5)
            );
        }
        let n = n_states(&p);
        (0..n).for_each(|i| y[i] = x[i] + (y[i] - x[i]) * d0 / dist.max(1e-300));
    }
    let span = (periods - periods / 2) as f64 * period;
    eprintln!("LLE ≈ {:.4} per unit τ", log_sum / span);
}
