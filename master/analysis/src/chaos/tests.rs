//! Validation against systems with known invariants, generated here (own RK4 for Lorenz).
//! Each test uses ≤ 20k points. Tolerances are stated next to each assertion together with
//! the reason; the reference values are the literature's (Sprott, "Chaos and Time-Series
//! Analysis", Table A.1; Grassberger & Procaccia 1983).

use super::*;

/// Lorenz (σ = 10, ρ = 28, β = 8/3) by classical RK4 with step `h`, x-coordinate sampled
/// every step after a transient of 20 time units.
pub(crate) fn lorenz_x(n: usize, h: f64) -> Vec<f64> {
    let f = |s: [f64; 3]| {
        [
            10.0 * (s[1] - s[0]),
            s[0] * (28.0 - s[2]) - s[1],
            s[0] * s[1] - 8.0 / 3.0 * s[2],
        ]
    };
    let add =
        |a: [f64; 3], b: [f64; 3], c: f64| [a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2]];
    let mut s = [1.0, 1.0, 20.0];
    let skip = (20.0 / h) as usize;
    let mut out = Vec::with_capacity(n);
    for i in 0..skip + n {
        let k1 = f(s);
        let k2 = f(add(s, k1, h / 2.0));
        let k3 = f(add(s, k2, h / 2.0));
        let k4 = f(add(s, k3, h));
        for d in 0..3 {
            s[d] += h / 6.0 * (k1[d] + 2.0 * k2[d] + 2.0 * k3[d] + k4[d]);
        }
        if i >= skip {
            out.push(s[0]);
        }
    }
    out
}

pub(crate) fn henon_x(n: usize) -> Vec<f64> {
    let (mut x, mut y) = (0.1, 0.1);
    let mut out = Vec::with_capacity(n);
    for i in 0..n + 1000 {
        let xn = 1.0 - 1.4 * x * x + y;
        y = 0.3 * x;
        x = xn;
        if i >= 1000 {
            out.push(x);
        }
    }
    out
}

fn logistic(n: usize) -> Vec<f64> {
    let mut x: f64 = 0.3;
    let mut out = Vec::with_capacity(n);
    for i in 0..n + 100 {
        x = 4.0 * x * (1.0 - x);
        if i >= 100 {
            out.push(x);
        }
    }
    out
}

/// Gaussian white noise (64-bit LCG + Box–Muller), reproducible.
pub(crate) fn white_noise(n: usize, mut seed: u64) -> Vec<f64> {
    let mut u = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| (-2.0 * u().ln()).sqrt() * (2.0 * std::f64::consts::PI * u()).cos())
        .collect()
}

#[test]
fn lorenz_delay_dimension_lle_d2() {
    let dt = 0.01;
    let x = lorenz_x(20_000, dt);
    // Mutual information: the first minimum of I(τ) for Lorenz x at this sampling lies near
    // 0.15–0.2 time units (Fraser & Swinney style estimate); accept 8–25 samples.
    let tau = delay_by_mutual_information(&x, 60, 16).expect("MI minimum");
    eprintln!("lorenz tau {tau}");
    assert!((8..=25).contains(&tau), "tau {tau}");
    let c = cao(&x, tau, 7, 100, 0.05);
    eprintln!("lorenz cao E1 {:?} E2 {:?} m {:?}", c.e1, c.e2, c.m);
    // The Lorenz attractor (D ≈ 2.06) unfolds in 3 dimensions; Cao's E1 saturates at 3
    // (occasionally judged 4 on a short record).
    let m = c.m.expect("Cao m");
    assert!((3..=4).contains(&m), "m {m}");
    // LLE: reference 0.9056 per time unit. Rosenstein on 200 time units of one coordinate
    // typically lands within ±10 %; we allow 12 %.
    let p = LyapParams {
        m: 5,
        tau,
        theiler: 100,
        traj_len: 300,
        max_refs: None,
        fit: LyapFit::Auto {
            min_len: 50,
            rel_tol: 0.15,
        },
        subsample: false,
    };
    let l = largest_lyapunov(&x, Some(dt), &p);
    let lle = l.per_second.unwrap();
    eprintln!("lorenz lle {lle} fit {:?}", l.fit);
    assert!((lle - 0.906).abs() < 0.12 * 0.906, "lle {lle}");
    assert!((l.per_sample - lle * dt).abs() < 1e-12);
    // D2: reference 2.05 ± 0.01. GP with 20k points, 2000 references, m = 5: a plateau within
    // ±10 % of its mean; accept 2.05 ± 0.15 (finite-N and lacunarity bias are ~0.1).
    let d = correlation_dimension(
        &x,
        &D2Params {
            m: 5,
            tau,
            theiler: 100,
            ..D2Params::default()
        },
    );
    let d2 = d.d2.expect("plateau");
    let s = d.scaling.unwrap();
    eprintln!("lorenz d2 {d2} over r {}..{}", d.radii[s.lo], d.radii[s.hi]);
    assert!((d2 - 2.05).abs() < 0.15, "d2 {d2}");
    // Deterministic flow: κ close to 1.
    let kg = kaplan_glass_test(&x, 3, tau, 8, 7);
    eprintln!("lorenz kaplan-glass {kg:?}");
    // Deterministic flow: κ ≈ 1 and far above the surrogate's (excess > 0.8).
    assert!(kg.data.kappa > 0.95 && kg.excess > 0.8, "{kg:?}");
}

#[test]
fn henon_lle_d2() {
    let x = henon_x(20_000);
    // LLE: reference 0.4189 per iteration. Map, m = 2, τ = 1: the curve is linear for ~8
    // steps before saturating; ±0.04 (10 %).
    let p = LyapParams {
        m: 2,
        tau: 1,
        theiler: 5,
        traj_len: 15,
        max_refs: None,
        fit: LyapFit::Auto {
            min_len: 5,
            rel_tol: 0.1,
        },
        subsample: false,
    };
    let l = largest_lyapunov(&x, None, &p);
    eprintln!(
        "henon lle {} fit {:?} curve {:?}",
        l.per_sample, l.fit, l.curve
    );
    assert!((l.per_sample - 0.42).abs() < 0.04, "lle {}", l.per_sample);
    // D2: reference 1.21 (Grassberger–Procaccia 1983: 1.21 ± 0.01). Accept ±0.08.
    let d = correlation_dimension(
        &x,
        &D2Params {
            m: 2,
            tau: 1,
            ..D2Params::default()
        },
    );
    let d2 = d.d2.expect("plateau");
    eprintln!("henon d2 {d2} scaling {:?}", d.scaling);
    assert!((d2 - 1.21).abs() < 0.08, "d2 {d2}");
    let kg = kaplan_glass_test(&x, 2, 1, 16, 7);
    eprintln!("henon kaplan-glass {kg:?}");
    assert!(kg.data.kappa > 0.95 && kg.excess > 0.8, "{kg:?}");
}

#[test]
fn logistic_lle_is_ln2() {
    let x = logistic(20_000);
    let p = LyapParams {
        m: 1,
        tau: 1,
        theiler: 0,
        traj_len: 12,
        max_refs: None,
        fit: LyapFit::Auto {
            min_len: 4,
            rel_tol: 0.1,
        },
        subsample: false,
    };
    let l = largest_lyapunov(&x, None, &p);
    eprintln!(
        "logistic lle {} fit {:?} curve {:?}",
        l.per_sample, l.fit, l.curve
    );
    // ln 2 = 0.6931 exactly; nearest neighbours at ~1e-5 leave ~10 doubling steps: ±5 %.
    assert!(
        (l.per_sample - std::f64::consts::LN_2).abs() < 0.05 * std::f64::consts::LN_2,
        "lle {}",
        l.per_sample
    );
}

#[test]
fn white_noise_has_no_dimension_and_no_determinism() {
    let x = white_noise(20_000, 42);
    // D2 of noise does not saturate: the slope follows m. For each m the estimated slope (where
    // one is found at all) must be ≥ 0.8·m — no finite plateau independent of m.
    for m in [2usize, 4, 6] {
        let d = correlation_dimension(
            &x,
            &D2Params {
                m,
                tau: 1,
                ..D2Params::default()
            },
        );
        eprintln!("noise m {m} d2 {:?}", d.d2);
        if let Some(d2) = d.d2 {
            assert!(d2 > 0.8 * m as f64, "m {m}: d2 {d2}");
        }
    }
    let kg = kaplan_glass_test(&x, 3, 1, 8, 7);
    eprintln!("noise kaplan-glass {kg:?}");
    // Excess κ over the shuffled surrogate ≈ 0 for random data (sampling spread with ~20k
    // passes in ~200 boxes is a few 0.01): |excess| < 0.1.
    assert!(kg.excess.abs() < 0.1, "{kg:?}");
    // Mutual information of white noise falls to ~0 at lag 1 and stays (histogram bias only).
    let mi = mutual_information(&x, 5, 16);
    assert!(mi[1] < 0.02 && mi[0] > 2.0, "{mi:?}");
}

#[test]
fn cross_prediction_flags_a_change_of_dynamics() {
    // Stationary: 20 segments of the Hénon map.
    let x = henon_x(10_000);
    let cp = cross_prediction(&x, 2, 1, 10, 4, 1, 5);
    eprintln!("henon cross-prediction mean {} max {}", cp.mean, cp.max);
    assert!(cp.stationary && cp.max < 0.2, "{cp:?}");
    // Non-stationary: Hénon for the first half, white noise (same variance) for the second.
    let mut y = henon_x(5_000);
    let sd = (y.iter().map(|v| v * v).sum::<f64>() / y.len() as f64).sqrt();
    y.extend(white_noise(5_000, 1).iter().map(|v| v * sd));
    let cp2 = cross_prediction(&y, 2, 1, 10, 4, 1, 5);
    eprintln!("mixed cross-prediction mean {} max {}", cp2.mean, cp2.max);
    assert!(!cp2.stationary && cp2.max > 5.0 * cp.max, "{cp2:?}");
}

#[test]
fn correlation_sum_matches_brute_force() {
    let x = henon_x(1500);
    let p = D2Params {
        m: 3,
        tau: 1,
        theiler: 3,
        radii: Some(vec![0.01, 0.05, 0.1, 0.5]),
        max_refs: None,
        ..D2Params::default()
    };
    let d = correlation_dimension(&x, &p);
    let e = Embedding::new(&x, 3, 1);
    let n = e.len();
    for (k, &r) in [0.01, 0.05, 0.1, 0.5].iter().enumerate() {
        let mut cnt = 0u64;
        let mut tot = 0u64;
        for i in 0..n {
            for j in 0..n {
                if i.abs_diff(j) > 3 {
                    tot += 1;
                    let dd = Norm::Euclidean.reduced(e.point(i), e.point(j), f64::INFINITY);
                    if dd.sqrt() < r {
                        cnt += 1;
                    }
                }
            }
        }
        assert_eq!(d.pairs[k], cnt);
        assert_eq!(d.total_pairs, tot);
    }
}

/// Rössler (a = b = 0.2, c = 5.7) by RK4 with step `h`, x sampled every `every` steps after
/// 200 time units of transient.
pub(crate) fn rossler_x(n: usize, h: f64, every: usize) -> Vec<f64> {
    let f = |s: [f64; 3]| [-s[1] - s[2], s[0] + 0.2 * s[1], 0.2 + s[2] * (s[0] - 5.7)];
    let add =
        |a: [f64; 3], b: [f64; 3], c: f64| [a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2]];
    let mut s = [1.0, 1.0, 0.0];
    let skip = (200.0 / h) as usize;
    let mut out = Vec::with_capacity(n);
    let mut i = 0usize;
    while out.len() < n {
        let k1 = f(s);
        let k2 = f(add(s, k1, h / 2.0));
        let k3 = f(add(s, k2, h / 2.0));
        let k4 = f(add(s, k3, h));
        for d in 0..3 {
            s[d] += h / 6.0 * (k1[d] + 2.0 * k2[d] + 2.0 * k3[d] + k4[d]);
        }
        i += 1;
        if i > skip && (i - skip).is_multiple_of(every) {
            out.push(s[0]);
        }
    }
    out
}

/// AR(1) x_{t+1} = φ x_t + e_t with Gaussian e_t.
fn ar1(n: usize, phi: f64, seed: u64) -> Vec<f64> {
    let e = white_noise(n + 1000, seed);
    let mut x = 0.0;
    let mut out = Vec::with_capacity(n);
    for (i, v) in e.iter().enumerate() {
        x = phi * x + v;
        if i >= 1000 {
            out.push(x);
        }
    }
    out
}

/// `analyze` with no options, one series: prints what it chose and found.
fn auto(name: &str, x: &[f64], dt: f64) -> ChaosReport {
    let r = analyze(
        x,
        &AutoOptions {
            dt: Some(dt),
            ..Default::default()
        },
    )
    .unwrap();
    eprintln!(
        "{name}: τ {} ({:?}), m {} (Cao settled {}), Theiler {}, mean period {:.1} | LLE {:.4}/s over steps {}..{} of {} | D2 {:?}, at m+2 {:?}, low-dimensional {} | cross-prediction interaction {:.3} → stationary {}",
        r.tau, r.delay, r.m, r.cao_settled, r.theiler, r.mean_period,
        r.lyapunov.per_second.unwrap(), r.lyapunov.fit.lo, r.lyapunov.fit.hi, r.lyapunov.curve.len(),
        r.d2.d2, r.d2_check.d2, r.low_dimensional,
        r.stationarity.interaction, r.stationarity.stationary
    );
    r
}

// Defaults with no options: the literature values are Sprott's Table A.1 (LLE, base e;
// correlation dimension) and Grassberger & Procaccia 1983 for Hénon. The goal is LLE within
// 10 % and D2 within 0.15: those are the tolerances below unless a comment says otherwise.

#[test]
fn auto_defaults_on_maps() {
    // Hénon: LLE 0.4189 per iteration, D2 1.21. The delay must be 1 (the MI's histogram
    // noise put its "first minimum" at 21–25).
    let r = auto("henon", &henon_x(20_000), 1.0);
    assert_eq!(r.tau, 1);
    assert!((r.lyapunov.per_sample - 0.4189).abs() < 0.1 * 0.4189);
    assert!((r.d2.d2.unwrap() - 1.21).abs() < 0.15);
    assert!(r.low_dimensional && r.stationarity.stationary);
    // Logistic map at r = 4: LLE ln 2, D2 1 (an absolutely continuous invariant density; its
    // 1/√ edges give C(r) ~ r ln(1/r), which pulls the fitted slope a little below 1).
    let r = auto("logistic", &logistic(20_000), 1.0);
    assert_eq!(r.tau, 1);
    let ln2 = std::f64::consts::LN_2;
    assert!((r.lyapunov.per_sample - ln2).abs() < 0.1 * ln2);
    assert!((r.d2.d2.unwrap() - 1.0).abs() < 0.15);
    assert!(r.low_dimensional && r.stationarity.stationary);
}

#[test]
fn auto_defaults_on_lorenz() {
    // Lorenz: LLE 0.9056, D2 2.05; 30k points at dt = 0.01 (the case: the old defaults
    // fitted the early steep part, 1.68, and called this stationary series "not stationary").
    let r = auto("lorenz", &lorenz_x(30_000, 0.01), 0.01);
    let lle = r.lyapunov.per_second.unwrap();
    assert!((lle - 0.9056).abs() < 0.1 * 0.9056, "{lle}");
    assert!((r.d2.d2.unwrap() - 2.05).abs() < 0.15);
    // The fit window starts after the steep first ~0.8 time units and ends before saturation.
    assert!(r.lyapunov.fit.lo >= 50 && r.lyapunov.fit.hi + 200 < r.lyapunov.curve.len());
    assert!(r.low_dimensional);
    assert!(r.stationarity.stationary, "{:?}", r.stationarity);
}

#[test]
fn auto_defaults_on_rossler() {
    // Rössler (a = b = 0.2, c = 5.7), x coordinate sampled every 0.1 time units, 20k samples
    // (2000 time units, ~340 turns). Literature: LLE 0.0714 per time unit, D2 1.991 ± 0.065
    // (Sprott, "Chaos and Time-Series Analysis", 2003, Table A.1 — exponents from the equations,
    // in natural-log units per time unit, so comparable to our per-second figure with dt = 0.1).
    // Goal tolerances: LLE within 10 %, D2 within 0.15. Before the neighbours were aligned
    // between samples the fit gave 0.053 (the along-flow sampling offset dominated the initial
    // separation); before the highest plateau was taken D2 was 1.82 (a crossover plateau).
    let r = auto("rossler", &rossler_x(20_000, 0.01, 10), 0.1);
    let lle = r.lyapunov.per_second.unwrap();
    assert!((lle - 0.0714).abs() < 0.1 * 0.0714, "{lle}");
    let d2 = r.d2.d2.unwrap();
    assert!((d2 - 1.99).abs() < 0.15, "{d2}");
    assert!(r.low_dimensional && r.stationarity.stationary);
}

#[test]
fn auto_defaults_on_noise() {
    // White and AR(1) (φ = 0.95) noise: no low-dimensional D2 — where a slope is found at m it
    // keeps growing at m + 2 (or has no plateau there), and it is high in any case.
    for (name, x) in [
        ("white", white_noise(20_000, 3)),
        ("ar1", ar1(20_000, 0.95, 5)),
    ] {
        let r = auto(name, &x, 1.0);
        assert!(!r.low_dimensional, "{name}");
        if let Some(d) = r.d2.d2 {
            assert!(d > 3.0, "{name}: {d}");
        }
        assert!(r.stationarity.stationary, "{name}");
    }
}

#[test]
fn subsample_alignment_removes_the_along_flow_offset() {
    // Same Rössler record and parameters, neighbours aligned between samples or not: the
    // unaligned fit is dragged down by the non-growing offset along the flow (0.053 against
    // 0.0714 with the automatic choices), the aligned one is within 10 %.
    let x = rossler_x(20_000, 0.01, 10);
    let lle = |subsample| {
        let mut l = largest_lyapunov(
            &x,
            Some(0.1),
            &LyapParams {
                m: 4,
                tau: 11,
                theiler: 57,
                traj_len: 600,
                max_refs: Some(5000),
                fit: LyapFit::Range(100, 350),
                subsample,
            },
        );
        l.per_second.take().unwrap()
    };
    let (plain, aligned) = (lle(false), lle(true));
    eprintln!("rossler lle plain {plain}, aligned {aligned}");
    assert!((aligned - 0.0714).abs() < 0.1 * 0.0714, "{aligned}");
    assert!(aligned > plain + 0.005, "{plain} {aligned}");
}

#[test]
fn scaling_region_is_the_highest_plateau() {
    // Synthetic C(r): slope 2 over radii 10⁻³…10⁻² (10 radii), 1.5 over 10⁻²…1 (20 radii).
    // The longest flat stretch is the lower one; D2 is the higher (the small-scale limit; the
    // lower plateau stands for a crossover such as an attractor's finite band).
    let radii: Vec<f64> = (0..31)
        .map(|k| 1e-3 * 10f64.powf(k as f64 / 10.0))
        .collect();
    let lnc = |r: f64| {
        if r <= 1e-2 {
            2.0 * (r / 1e-2).ln()
        } else {
            1.5 * (r / 1e-2).ln()
        }
    };
    let c: Vec<f64> = radii.iter().map(|&r| 0.05 * lnc(r).exp()).collect();
    let pairs: Vec<u64> = c.iter().map(|&v| (v * 1e9) as u64).collect();
    let (scaling, _) = super::dimension::scaling_region(&radii, &pairs, &c, &D2Params::default());
    let f = scaling.unwrap();
    assert!((f.slope - 2.0).abs() < 0.05 && f.hi <= 11, "{f:?}");
}

#[test]
fn delay_search_follows_a_slow_oscillation() {
    // Rössler x at 400 samples per time unit (a turn of ~6 time units is ~2400 samples, like a
    // 0.04 Hz oscillation sampled at 100 Hz): neither the MI minimum nor the 1/e lag lies within
    // the old fixed 200 lags, so the defaults gave no delay at all.
    let x = rossler_x(40_000, 0.0025, 1);
    assert!(choose_delay(&x, DELAY_LAGS).is_none());
    let d = find_delay(&x).unwrap();
    // The same rule at dt = 0.1 picks the 1/e lag, 1.1 time units (test above); here the same
    // time within the sampling of the MI/ACF curves: 1.0–1.6 (the MI minimum is near a quarter
    // turn, 1.5; a wiggle of the MI estimate at 242 samples, 0.6, must not count).
    let t = d.tau as f64 * 0.0025;
    assert!((1.0..=1.6).contains(&t), "{d:?}");
    let mi = find_mi_delay(&x).unwrap();
    assert!(mi >= d.tau && (mi as f64 * 0.0025) < 2.0, "{mi}");
    // The Theiler window covers the decorrelation time (≥ the 1/e lag) and the mean period.
    let w = default_theiler(&x, mean_period(&x));
    assert!(
        w >= d.acf_lag.unwrap() && w as f64 >= mean_period(&x).floor(),
        "{w}"
    );
    // A record too short to show the lag: an error that says how far it looked.
    let e = find_delay(&x[..3000]).unwrap_err();
    assert!(e.contains("150 lags"), "{e}");
}

#[test]
fn autocorrelation_by_fft_matches_the_direct_sum() {
    let x = henon_x(1000);
    let r = autocorrelation(&x, 30);
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let var: f64 = x.iter().map(|v| (v - mean).powi(2)).sum();
    for (k, &rk) in r.iter().enumerate() {
        let s: f64 = (0..x.len() - k)
            .map(|t| (x[t] - mean) * (x[t + k] - mean))
            .sum();
        assert!((rk - s / var).abs() < 1e-12, "lag {k}: {rk} vs {}", s / var);
    }
    assert_eq!(r.len(), 31);
    assert_eq!(autocorrelation(&x[..5], 30).len(), 5);
}

#[test]
fn linear_region_skips_the_steep_start_and_the_plateau() {
    // A synthetic divergence curve: slope 3 for 10 steps, slope 1 for 60, then flat.
    let curve: Vec<f64> = (0..150)
        .map(|k| {
            let k = k as f64;
            if k < 10.0 {
                3.0 * k
            } else if k < 70.0 {
                30.0 + (k - 10.0)
            } else {
                90.0
            }
        })
        .collect();
    let (f, w) = linear_region(&curve, 2, 10, 0.2);
    assert_eq!(w, FitWindow::Linear);
    assert!((f.slope - 1.0).abs() < 1e-9, "{f:?}");
    assert!(f.lo >= 10 && f.hi <= 70 && f.hi - f.lo >= 50, "{f:?}");
}

#[test]
fn zero_one_test_tells_chaos_from_quasi_periodic_and_periodic() {
    // Chaos: the logistic map at r = 4 and the Hénon map. Gottwald & Melbourne report K within
    // a few 0.01 of 1 for N ~ 1000–5000; accept K > 0.8.
    // Lorenz: a flow, so the test gets the successive maxima of x (the Lorenz map), a map as
    // a Poincaré section would give; oversampling a flow makes p, q too smooth (G&M 2009 §4).
    let lx = lorenz_x(200_000, 0.01);
    let maxima: Vec<f64> = (1..lx.len() - 1)
        .filter(|&i| lx[i] > lx[i - 1] && lx[i] >= lx[i + 1])
        .map(|i| lx[i])
        .collect();
    assert!(maxima.len() > 1000, "{}", maxima.len());
    for (name, x) in [
        ("logistic", logistic(3000)),
        ("henon", henon_x(3000)),
        ("lorenz maxima", maxima),
    ] {
        let z = zero_one_test(&x, 32, 1);
        eprintln!("{name}: K = {}", z.k);
        assert!(z.k > 0.8 && z.chaotic(), "{name}: {z:?}");
    }
    // Quasi-periodic: two incommensurate frequencies (a torus section); periodic: period 3.
    // Both regular: K within a few 0.01 of 0; accept K < 0.2.
    let qp: Vec<f64> = (0..3000)
        .map(|n| {
            let n = n as f64;
            (n * 0.5 * (5f64.sqrt() - 1.0)).sin() + 0.5 * (n * std::f64::consts::SQRT_2).cos()
        })
        .collect();
    let p3: Vec<f64> = (0..3000).map(|n| [0.1, 0.7, -0.4][n % 3]).collect();
    for (name, x) in [("quasi-periodic", qp), ("period-3", p3)] {
        let z = zero_one_test(&x, 32, 1);
        eprintln!("{name}: K = {}", z.k);
        assert!(z.k < 0.2 && !z.chaotic(), "{name}: {z:?}");
    }
    // A constant section (period 1): K = 0.
    assert_eq!(zero_one_test(&[0.3; 500], 32, 1).k, 0.0);
}

#[test]
fn linear_region_of_a_curve_without_finite_values_is_undefined() {
    // An exactly periodic series: every neighbour distance is 0, ln 0 = −∞ throughout.
    let (f, w) = linear_region(&[f64::NEG_INFINITY; 40], 2, 4, 0.2);
    assert!(f.slope.is_nan() && w == FitWindow::Undefined);
    assert!(linear_region(&[0.5], 1, 4, 0.2).0.slope.is_nan());
    // Two finite points make a line without a residual: not a fit either.
    let (f, w) = linear_region(&[f64::NEG_INFINITY, 0.5, 2.5, f64::NEG_INFINITY], 1, 4, 0.2);
    assert!(f.slope.is_nan() && w == FitWindow::Undefined, "{f:?}");
}

#[test]
fn linear_region_of_a_flat_oscillating_curve_is_flat() {
    // A limit cycle's divergence curve: flat, swinging with the orbit's phase (±0.3). The old
    // rule took the first upswing as the "rising part" and fitted a positive slope over 4–9
    // steps of it; now the curve is called flat and the line goes through all of it.
    let curve: Vec<f64> = (0..400)
        .map(|k| -2.0 + 0.3 * (std::f64::consts::TAU * k as f64 / 50.0).sin())
        .collect();
    let (f, w) = linear_region(&curve, 12, 50, 0.2);
    assert_eq!(w, FitWindow::Flat, "{f:?}");
    assert_eq!((f.lo, f.hi), (0, 399));
    assert!(f.slope.abs() < 1e-3, "{f:?}");
}

#[test]
fn linear_region_never_fits_fewer_than_three_points_or_a_creeping_stretch() {
    // Saturates after two steps: the rising part is widened to 3 points.
    let mut curve = vec![0.0, 3.0, 6.0];
    curve.extend([6.0; 30]);
    let (f, w) = linear_region(&curve, 1, 5, 0.2);
    assert!(f.hi - f.lo >= 2, "{f:?}");
    assert!(
        (f.slope - 3.0).abs() < 1e-9 && w == FitWindow::Rising,
        "{f:?} {w:?}"
    );
    // A steep rise (slope 1 over 20 steps) followed by a long, steady creep (slope 0.01 over
    // 200 steps) still below 90 % of the rise: the creep is the longest steady stretch, but
    // its slope is under a tenth of the rising part's mean, so it is not the linear region.
    let curve: Vec<f64> = (0..300)
        .map(|k| {
            let k = k as f64;
            if k < 20.0 {
                k
            } else if k < 220.0 {
                20.0 + 0.01 * (k - 20.0)
            } else {
                30.0
            }
        })
        .collect();
    let (f, w) = linear_region(&curve, 1, 5, 0.2);
    assert_eq!(w, FitWindow::Linear);
    assert!((f.slope - 1.0).abs() < 0.05 && f.hi <= 21, "{f:?}");
}
