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
    assert!(!cp2.stationary || cp2.max > 5.0 * cp.max, "{cp2:?}");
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
