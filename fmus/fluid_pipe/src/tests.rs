//! Physics checks: Galerkin integrals, eigenvalues of the linearised pipe (natural frequencies,
//! divergence at u0 = π), Floquet parametric resonance, energy conservation and balance, the
//! post-buckling equilibrium, and the default experiment's regime.

use crate::galerkin::{b, c, d, lambda, mode_shape, mode_slope};
use crate::*;
use nalgebra::DMatrix;
use std::f64::consts::PI;

// ---------- helpers ----------

/// One classical RK4 step of the model from τ = `t`.
fn rk4_step(p: &Params, inp: &Inputs, t: f64, x: &mut [f64], h: f64) {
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

/// Integrates the model from `x` over [t0, t0 + steps·h] with fixed-step RK4.
fn run(p: &Params, inp: &Inputs, x: &mut [f64], t0: f64, h: f64, steps: usize) {
    for k in 0..steps {
        rk4_step(p, inp, t0 + k as f64 * h, x, h);
    }
}

/// Composite Simpson rule on [0, 1] with `m` (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, m: usize) -> f64 {
    let h = 1.0 / m as f64;
    let mut s = f(0.0) + f(1.0);
    for k in 1..m {
        s += if k % 2 == 1 { 4.0 } else { 2.0 } * f(k as f64 * h);
    }
    s * h / 3.0
}

/// First-order system matrix A = [[0, I], [−K, −C]] of the linearised pipe at steady flow u.
fn system_matrix(p: &Params, u: f64) -> DMatrix<f64> {
    let n = p.n_modes;
    let (cm, km) = linear_matrices(p, u, 0.0);
    DMatrix::from_fn(2 * n, 2 * n, |r, s| match (r < n, s < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(s - n == r)),
        (false, true) => -km[(r - n) * n + s],
        (false, false) => -cm[(r - n) * n + (s - n)],
    })
}

fn eigenvalues(a: &DMatrix<f64>) -> Vec<nalgebra::Complex<f64>> {
    a.clone().complex_eigenvalues().iter().copied().collect()
}

fn max_real_part(p: &Params, u: f64) -> f64 {
    eigenvalues(&system_matrix(p, u))
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Lowest natural frequency of the undamped flowing pipe at steady flow u < π.
fn lowest_frequency(p: &Params, u: f64) -> f64 {
    let undamped = Params {
        alpha: 0.0,
        ..p.clone()
    };
    eigenvalues(&system_matrix(&undamped, u))
        .iter()
        .map(|z| z.im)
        .filter(|w| *w > 1e-9)
        .fold(f64::INFINITY, f64::min)
}

/// Parameters of the pure linear pipe (no κ, no springs) with N modes.
fn linear_pipe(n: usize, alpha: f64) -> Params {
    Params {
        n_modes: n,
        alpha,
        kappa: 0.0,
        k_a: 0.0,
        k_b: 0.0,
        ..Params::default()
    }
}

fn steady(u0: f64) -> Inputs {
    Inputs {
        u0,
        mu: 0.0,
        ..Inputs::default()
    }
}

// ---------- Galerkin integrals and matrix structure ----------

#[test]
fn galerkin_integrals_match_quadrature() {
    // Simpson with 2000 intervals: error ≈ h⁴·max|f''''|/180 ≤ (5e-4)⁴·(8π)⁶·... < 1e-9 for
    // modes up to 4, so 1e-8 absolute separates a right closed form from any wrong one
    // (the entries are O(1)…O(100)).
    let m = 2000;
    for i in 1..=4 {
        for j in 1..=4 {
            let bq = simpson(|x| mode_shape(i, x) * mode_slope(j, x), m);
            let curv = |x: f64| -lambda(j).powi(2) * mode_shape(j, x);
            let cq = simpson(|x| mode_shape(i, x) * curv(x), m);
            let dq = simpson(|x| x * mode_shape(i, x) * curv(x), m);
            assert!((b(i, j) - bq).abs() < 1e-8, "b{i}{j}: {} vs {bq}", b(i, j));
            assert!((c(i, j) - cq).abs() < 1e-8, "c{i}{j}: {} vs {cq}", c(i, j));
            assert!((d(i, j) - dq).abs() < 1e-8, "d{i}{j}: {} vs {dq}", d(i, j));
        }
    }
    // Hand values: b12 = −8/3, d11 = −π²/2, d12 = 4·π·(2π)³·2/(3π²)² = 64/9.
    assert!((b(1, 2) + 8.0 / 3.0).abs() < 1e-12);
    assert!((d(1, 1) + PI * PI / 2.0).abs() < 1e-12);
    assert!((d(1, 2) - 64.0 / 9.0).abs() < 1e-12);
}

#[test]
fn matrix_symmetries() {
    let n = 8;
    for i in 1..=n {
        for j in 1..=n {
            // Gyroscopic b is skew-symmetric (so it does no work) and vanishes for even i + j.
            assert!((b(i, j) + b(j, i)).abs() < 1e-12 * b(i, j).abs().max(1.0));
            // c is diagonal.
            if i != j {
                assert_eq!(c(i, j), 0.0);
            }
            // d_ij = −λ_j² m_ij with m_ij = ∫2ξ sin sin symmetric: d_ij/λ_j² is symmetric.
            let (sij, sji) = (d(i, j) / lambda(j).powi(2), d(j, i) / lambda(i).powi(2));
            assert!((sij - sji).abs() < 1e-12);
            if i != j && (i + j) % 2 == 0 {
                assert_eq!(b(i, j), 0.0);
                assert_eq!(d(i, j), 0.0);
            }
        }
    }
    // Assembled matrices: undamped C is skew, steady-flow K symmetric; u̇ makes K non-symmetric
    // (the (1 − ξ) term is not self-adjoint), which the check below must detect.
    let p = linear_pipe(n, 0.0);
    let (cm, km) = linear_matrices(&p, 2.5, 0.0);
    let (_, km_acc) = linear_matrices(&p, 2.5, 3.0);
    let mut asym = 0.0_f64;
    for i in 0..n {
        for j in 0..n {
            assert!((cm[i * n + j] + cm[j * n + i]).abs() < 1e-12);
            assert!((km[i * n + j] - km[j * n + i]).abs() < 1e-9);
            asym = asym.max((km_acc[i * n + j] - km_acc[j * n + i]).abs());
        }
    }
    assert!(
        asym > 1.0,
        "u̇ term should break the symmetry of K, max asym {asym}"
    );
}

#[test]
fn derivatives_equal_quadrature_projection_of_eq5() {
    // Evaluate every term of eq 5 on a grid from the modal fields and project onto φ_i by
    // Simpson: independent of the closed forms b, c, d and of the S bookkeeping.
    let p = Params {
        n_modes: 3,
        alpha: 0.01,
        kappa: 300.0,
        k_a: 2e3,
        k_b: 5e2,
        xi_a: 0.3,
        xi_b: 0.8,
        beta: 0.3,
        ..Params::default()
    };
    let inp = Inputs {
        u0: 2.0,
        mu: 0.3,
        omega: 5.0,
        ..Inputs::default()
    };
    let t = 0.37;
    let x = [0.02, -0.013, 0.004, 0.3, 0.5, -0.7];
    let mut dx = [0.0; 6];
    derivatives(&p, t, &x, &inp, &mut dx);

    let fl = flow(&p, t, &inp);
    let (q, qd) = x.split_at(3);
    let field = |v: &[f64], k: u32, xi: f64| -> f64 {
        // k-th ξ-derivative of Σ φ_r v_r, k ∈ {0, 1, 2, 4}.
        (0..3)
            .map(|r| {
                let l = lambda(r + 1);
                let base = match k {
                    0 => mode_shape(r + 1, xi),
                    1 => mode_slope(r + 1, xi),
                    2 => -l * l * mode_shape(r + 1, xi),
                    _ => l.powi(4) * mode_shape(r + 1, xi),
                };
                base * v[r]
            })
            .sum()
    };
    let m = 4000;
    let s = simpson(|xi| field(q, 1, xi).powi(2), m);
    let s_dot_half = simpson(|xi| field(q, 1, xi) * field(qd, 1, xi), m);
    let sb = p.beta.sqrt();
    for i in 1..=3 {
        let residual = |xi: f64| {
            let eta2 = field(q, 2, xi);
            p.alpha * field(qd, 4, xi)
                + field(q, 4, xi)
                + (fl.u * fl.u + sb * fl.u_dot * (1.0 - xi)) * eta2
                + 2.0 * sb * fl.u * field(qd, 1, xi)
                - p.kappa * eta2 * s
                - 2.0 * p.alpha * p.kappa * eta2 * s_dot_half
        };
        let mut force = simpson(|xi| residual(xi) * mode_shape(i, xi), m);
        force += p.k_a * field(q, 0, p.xi_a).powi(3) * mode_shape(i, p.xi_a)
            + p.k_b * field(q, 0, p.xi_b).powi(3) * mode_shape(i, p.xi_b);
        // Simpson error with m = 4000 on O(10⁴) integrands is < 1e-6; 1e-6·scale is far below
        // the size of any single term (e.g. the u̇ term ≈ 10).
        let scale = force.abs().max(1.0);
        assert!(
            (dx[3 + i - 1] + force).abs() < 1e-6 * scale,
            "mode {i}: rhs {} vs projection {}",
            dx[3 + i - 1],
            -force
        );
        assert_eq!(dx[i - 1], qd[i - 1]);
    }
}

// ---------- linear stability ----------

#[test]
fn natural_frequencies_without_flow_are_r_pi_squared() {
    for n in [2, 4, 8] {
        let p = linear_pipe(n, 0.0);
        let mut w: Vec<f64> = eigenvalues(&system_matrix(&p, 0.0))
            .iter()
            .map(|z| {
                // Undamped, no flow: purely imaginary up to rounding of ‖A‖ ≈ λ_N⁴.
                assert!(z.re.abs() < 1e-9 * lambda(n).powi(4), "Re = {}", z.re);
                z.im
            })
            .filter(|w| *w > 0.0)
            .collect();
        w.sort_by(f64::total_cmp);
        assert_eq!(w.len(), n);
        for (r, wr) in w.iter().enumerate() {
            let exact = lambda(r + 1).powi(2);
            // Relative 1e-10: Schur rounding (~1e-16·‖A‖) is far smaller.
            assert!(
                (wr - exact).abs() < 1e-10 * exact,
                "N={n} r={}: {wr} vs {exact}",
                r + 1
            );
        }
    }
}

#[test]
fn divergence_at_u0_equal_pi() {
    for n in [2, 4] {
        let p = linear_pipe(n, 0.005);
        // Just below π every mode is damped; just above, K has one negative eigenvalue so
        // det A = det K < 0 forces a real positive eigenvalue (gyroscopic terms cannot
        // stabilise an odd number of negative stiffnesses).
        let below = max_real_part(&p, 0.99 * PI);
        let above = max_real_part(&p, 1.01 * PI);
        assert!(below < 0.0, "N={n}: max Re at 0.99π = {below}");
        assert!(above > 0.0, "N={n}: max Re at 1.01π = {above}");
        let positive_real = eigenvalues(&system_matrix(&p, 1.01 * PI))
            .iter()
            .any(|z| z.re > 0.0 && z.im.abs() < 1e-9);
        assert!(positive_real, "N={n}: divergence must be a real eigenvalue");
        // At exactly π the lowest eigenvalue is zero (K_11 = π⁴ − π²·π² = 0).
        let smallest = eigenvalues(&system_matrix(&p, PI))
            .iter()
            .map(|z| z.norm())
            .fold(f64::INFINITY, f64::min);
        assert!(smallest < 1e-8, "N={n}: |λ|min at π = {smallest}");
    }
}

/// Largest Floquet multiplier modulus of the linearised pulsating-flow pipe, from the monodromy
/// matrix built column by column with RK4 (2000 steps per period).
fn max_floquet_multiplier(p: &Params, u0: f64, mu: f64, omega: f64) -> f64 {
    let n = n_states(p);
    let inp = Inputs {
        u0,
        mu,
        omega,
        ..Inputs::default()
    };
    let period = 2.0 * PI / omega;
    let steps = 2000;
    let mut mono = DMatrix::<f64>::zeros(n, n);
    for col in 0..n {
        let mut x = vec![0.0; n];
        x[col] = 1.0;
        run(p, &inp, &mut x, 0.0, period / steps as f64, steps);
        mono.column_mut(col).copy_from_slice(&x);
    }
    eigenvalues(&mono)
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max)
}

#[test]
fn parametric_resonance_near_twice_the_flowing_frequency() {
    let p = linear_pipe(2, 0.001);
    let (u0, mu) = (2.0, 0.1);
    let w1 = lowest_frequency(&p, u0);
    // Flowing pipe: ω₁(2) ≈ 7.6, well below the no-flow π² = 9.87.
    assert!(w1 > 7.0 && w1 < 8.0, "ω₁(u0=2) = {w1}");
    let at_resonance = max_floquet_multiplier(&p, u0, mu, 2.0 * w1);
    let low = max_floquet_multiplier(&p, u0, mu, 1.5 * w1);
    let high = max_floquet_multiplier(&p, u0, mu, 2.5 * w1);
    let no_flow_guess = max_floquet_multiplier(&p, u0, mu, 2.0 * PI * PI);
    // Mathieu estimate: growth ≈ ω₁(ε/4 − ζ), ε = 2μu0²π²/ω₁² ≈ 0.14, ζ = απ⁴/(2ω₁) ≈ 0.006,
    // so |ρ| ≈ e^{0.2·T} ≈ 1.09 at 2ω₁; off resonance damping gives |ρ| < 1. RK4 error over
    // one period at 2000 steps is ~1e-10, negligible against these margins.
    assert!(at_resonance > 1.02, "|ρ| at 2ω₁ = {at_resonance}");
    assert!(low < 1.0, "|ρ| at 1.5ω₁ = {low}");
    assert!(high < 1.0, "|ρ| at 2.5ω₁ = {high}");
    assert!(no_flow_guess < 1.0, "|ρ| at 2π² = {no_flow_guess}");
}

// ---------- energy ----------

#[test]
fn nonlinear_conservative_system_conserves_energy() {
    for (n, u0) in [(2, 0.0), (4, 0.0), (2, 2.0)] {
        // u0 = 0 as asked; u0 = 2 with steady flow checks that the Coriolis term does no work.
        let p = Params {
            n_modes: n,
            alpha: 0.0,
            kappa: 5000.0,
            k_a: 2e5,
            k_b: 5e4,
            ..Params::default()
        };
        let inp = steady(u0);
        let mut x = vec![0.0; 2 * n];
        // Large enough that stretching dominates: membrane ≈ 2.0 vs bending ≈ 0.4 at τ = 0.
        x[0] = 0.05;
        x[1] = -0.02;
        x[n] = 0.1;
        let e0 = energy(&p, &x, u0).total;
        let en = energy(&p, &x, u0);
        assert!(en.membrane > en.bending, "test should exercise κ: {en:?}");
        let h = 2e-5;
        let mut worst = 0.0_f64;
        for k in 0..50 {
            run(&p, &inp, &mut x, k as f64 * 1000.0 * h, h, 1000);
            worst = worst.max((energy(&p, &x, u0).total - e0).abs() / e0);
        }
        // τ = 1 spans several periods of every mode; RK4 at h = 2e-5 (h·ω_max ≈ 0.005 for
        // N = 4 with κ-stiffening, ω_max ≈ 240) has a local energy error ~(hω)⁵ per step, i.e.
        // ≲1e-11 over the run; 1e-9 leaves margin while a non-conservative term (e.g. a wrong
        // sign in h or f, or a non-skew b) would show at the 1e-2 level.
        assert!(worst < 1e-9, "N={n} u0={u0}: relative energy drift {worst}");
    }
}

#[test]
fn damped_energy_follows_the_power_balance() {
    // Steady flow, α > 0: E(τ) − E(0) = −∫ dissipation dτ (trapezoid in τ on the RK4 grid).
    let p = Params {
        k_a: 1e5,
        ..Params::default()
    };
    let inp = steady(2.0);
    let mut x = vec![0.02, 0.005, 0.0, 0.2];
    let e0 = energy(&p, &x, 2.0).total;
    let h = 1e-4;
    let mut dissipated = 0.0;
    let mut d_prev = dissipation(&p, &x);
    for k in 0..40000 {
        run(&p, &inp, &mut x, k as f64 * h, h, 1);
        let d_now = dissipation(&p, &x);
        dissipated += 0.5 * h * (d_prev + d_now);
        d_prev = d_now;
    }
    let e1 = energy(&p, &x, 2.0).total;
    // Trapezoid error ~ h²/12·∫|D''| ≲ 1e-9·(2ω₁)²·∫D ≈ 2e-7 of ∫D (D oscillates at 2ω₁ ≈ 15;
    // the fast mode 2 decays within τ ≈ 0.3); measured 6e-7, allow 1e-5.
    let lost = e0 - e1;
    assert!(
        lost > 0.5 * e0,
        "damping should remove most energy over τ = 4: {lost} of {e0}"
    );
    assert!(
        (lost - dissipated).abs() < 1e-5 * dissipated,
        "lost {lost} vs dissipated {dissipated}"
    );
}

// ---------- nonlinear statics and the default experiment ----------

#[test]
fn post_buckled_equilibrium_matches_closed_form() {
    // Above π, mode 1 alone balances π⁴q − u0²π²q + κπ²q·π²q² = 0: q² = (u0² − π²)/(κπ²).
    let p = Params::default();
    let u0 = 4.0;
    let q1 = ((u0 * u0 - PI * PI) / (p.kappa * PI * PI)).sqrt();
    let x = [q1, 0.0, 0.0, 0.0];
    let mut dx = [1.0; 4];
    derivatives(&p, 0.0, &x, &steady(u0), &mut dx);
    // Each term is ~π⁴q1 ≈ 1; cancellation leaves rounding only.
    assert!(dx.iter().all(|v| v.abs() < 1e-12), "{dx:?}");
    // Midspan displacement of the buckled shape: √2·q1 ≈ 0.0158.
    assert!((displacement(&p, &x, 0.5) - 2f64.sqrt() * q1).abs() < 1e-15);
}

fn poincare_midspan(p: &Params, inp: &Inputs, periods: usize, keep: usize) -> Vec<f64> {
    let period = 2.0 * PI / inp.omega;
    let sub = (period / 1e-3).ceil() as usize;
    let h = period / sub as f64;
    let mut x = initial_state(p);
    let mut points = Vec::new();
    for k in 0..periods {
        run(p, inp, &mut x, k as f64 * period, h, sub);
        if k >= periods - keep {
            points.push(displacement(p, &x, 0.5));
        }
    }
    points
}

#[test]
fn period_two_response_at_omega_21() {
    // Seed Fig. 5b: periodic-2 motion at ω = 21 (u0 = 4, μ = 0.4, defaults otherwise).
    let p = Params::default();
    let inp = Inputs {
        omega: 21.0,
        ..Inputs::default()
    };
    let pts = poincare_midspan(&p, &inp, 300, 20);
    // Period 2: every other Poincaré point coincides (to 1e-8 of the ≈0.02 amplitude: the
    // transient decays at ≈ −1 per τ over 90 τ), consecutive ones do not.
    for k in 2..pts.len() {
        assert!((pts[k] - pts[k - 2]).abs() < 1e-8, "{pts:?}");
    }
    assert!((pts[1] - pts[0]).abs() > 1e-3, "{pts:?}");
}

#[test]
fn default_experiment_is_chaotic() {
    // Seed Fig. 5a: chaotic motion at ω = 8. Nearby trajectories separate by orders of
    // magnitude (LLE ≈ +1.2 per τ, so 1e-9 grows to ≥ 1e-4 within ~10 τ) while the motion stays
    // bounded, and the Poincaré points do not repeat.
    let p = Params::default();
    let inp = Inputs::default();
    let period = 2.0 * PI / inp.omega;
    let sub = (period / 1e-3).ceil() as usize;
    let h = period / sub as f64;
    let mut x = initial_state(&p);
    run(&p, &inp, &mut x, 0.0, h, 100 * sub);
    let mut y = x.clone();
    y[0] += 1e-9;
    let t0 = 100.0 * period;
    run(&p, &inp, &mut x, t0, h, 20 * sub);
    run(&p, &inp, &mut y, t0, h, 20 * sub);
    let sep = (displacement(&p, &x, 0.5) - displacement(&p, &y, 0.5)).abs() + (x[0] - y[0]).abs();
    assert!(sep > 1e-4, "separation after 20 periods: {sep}");
    assert!(x.iter().all(|v| v.abs() < 10.0), "bounded: {x:?}");
    let pts = poincare_midspan(&p, &inp, 160, 40);
    let mut sorted = pts.clone();
    sorted.sort_by(f64::total_cmp);
    let distinct = sorted.windows(2).filter(|w| w[1] - w[0] > 1e-6).count() + 1;
    assert!(distinct > 30, "distinct Poincaré points: {distinct}");
}

// ---------- interface ----------

#[test]
fn direct_flow_mode_matches_pulsating() {
    let p = Params::default();
    let inp = Inputs::default();
    let t = 0.123;
    let fl = flow(&p, t, &inp);
    let direct = Params {
        flow_mode: FlowMode::Direct,
        ..p.clone()
    };
    let inp_direct = Inputs {
        u: fl.u,
        u_dot: fl.u_dot,
        ..Inputs::default()
    };
    let x = [0.01, -0.004, 0.2, 0.1];
    let (mut a, mut bb) = ([0.0; 4], [0.0; 4]);
    derivatives(&p, t, &x, &inp, &mut a);
    derivatives(&direct, 99.0, &x, &inp_direct, &mut bb);
    assert_eq!(a, bb);
    // u = u0(1 + μ sin ωτ) by hand.
    assert!((fl.u - 4.0 * (1.0 + 0.4 * (8.0 * t).sin())).abs() < 1e-15);
}

#[test]
fn outputs_and_displacement_field() {
    let p = Params {
        n_modes: 3,
        ..Params::default()
    };
    let x = [0.1, 0.2, 0.3, 1.0, 2.0, 3.0];
    let o = outputs(&p, 0.0, &x, &Inputs::default());
    let r2 = 2f64.sqrt();
    // φ_r(½) = √2 sin(rπ/2) = √2, 0, −√2; pinned ends give zero.
    assert!((o.eta_050 - r2 * (0.1 - 0.3)).abs() < 1e-15);
    assert!((o.eta_dot_050 - r2 * (1.0 - 3.0)).abs() < 1e-14);
    assert!(displacement(&p, &x, 0.0).abs() < 1e-15 && displacement(&p, &x, 1.0).abs() < 1e-15);
    assert!((o.eta_a - displacement(&p, &x, p.xi_a)).abs() < 1e-15);
    assert_eq!(o.q, vec![0.1, 0.2, 0.3]);
    assert_eq!(o.q_dot, vec![1.0, 2.0, 3.0]);
    assert_eq!(n_states(&p), 6);
    assert_eq!(initial_state(&p), vec![p.q1_init, 0.0, 0.0, 0.0, 0.0, 0.0]);
}

#[test]
fn validation_names_the_parameter() {
    assert_eq!(Params::default().validate(), Ok(()));
    let bad = |p: Params, name: &str| {
        let e = p.validate().unwrap_err();
        assert!(e.starts_with(name), "{e}");
    };
    bad(
        Params {
            n_modes: 0,
            ..Params::default()
        },
        "n_modes = 0",
    );
    bad(
        Params {
            n_modes: MAX_MODES + 1,
            ..Params::default()
        },
        "n_modes",
    );
    bad(
        Params {
            beta: 1.5,
            ..Params::default()
        },
        "beta = 1.5",
    );
    bad(
        Params {
            alpha: -1.0,
            ..Params::default()
        },
        "alpha = -1",
    );
    bad(
        Params {
            kappa: f64::NAN,
            ..Params::default()
        },
        "kappa = NaN",
    );
    bad(
        Params {
            xi_b: 1.2,
            ..Params::default()
        },
        "xi_b",
    );
    bad(
        Params {
            k_a: -3.0,
            ..Params::default()
        },
        "k_a",
    );
    assert_eq!(
        Params {
            n_modes: 16,
            ..Params::default()
        }
        .validate(),
        Ok(())
    );
}

#[test]
fn compiled_rhs_equals_the_reference() {
    // The FMU's precomputed right-hand side against `derivatives` (which evaluates every
    // Galerkin integral and mode shape per call), for several N, with and without supports and
    // in both flow modes. They differ only in how constant products are grouped, so they agree
    // to rounding: 1e-13 of the largest acceleration (terms here are ≤ 1e3 times it at most:
    // λ_5⁴ q ≈ 6e4·0.02 against accelerations of O(10³)).
    for n in 1..=5 {
        for (k_a, k_b, mode) in [
            (0.0, 0.0, FlowMode::Pulsating),
            (2e5, 3e3, FlowMode::Pulsating),
            (1e4, 0.0, FlowMode::Direct),
        ] {
            let p = Params {
                n_modes: n,
                beta: 0.35,
                alpha: 0.002,
                kappa: 5000.0,
                xi_a: 0.3,
                xi_b: 0.8,
                k_a,
                k_b,
                flow_mode: mode,
                ..Params::default()
            };
            let inp = Inputs {
                u0: 4.0,
                mu: 0.4,
                omega: 21.0,
                u: 3.1,
                u_dot: -2.5,
            };
            let compiled = Compiled::new(&p);
            for (s, t) in [(1.0, 0.0), (-0.7, 0.37), (0.3, 11.2)] {
                let x: Vec<f64> = (0..2 * n)
                    .map(|k| s * 0.02 * (1.0 + k as f64).sin() * if k < n { 1.0 } else { 20.0 })
                    .collect();
                let (mut a, mut b) = (vec![0.0; 2 * n], vec![0.0; 2 * n]);
                derivatives(&p, t, &x, &inp, &mut a);
                compiled.derivatives(flow(&p, t, &inp), &x, &mut b);
                let scale = a.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                for k in 0..2 * n {
                    assert!(
                        (a[k] - b[k]).abs() <= 1e-13 * scale,
                        "N {n}, k_a {k_a}, {mode:?}, t {t}, component {k}: {} vs {}",
                        a[k],
                        b[k]
                    );
                }
            }
        }
    }
}
