//! The 0–1 test for chaos (Gottwald & Melbourne 2004; the correlation method of Gottwald &
//! Melbourne 2009, "On the implementation of the 0–1 test for chaos", SIAM J. Appl. Dyn. Syst.
//! 8, 129–145): K ≈ 0 for regular (periodic or quasi-periodic) motion, K ≈ 1 for chaos. It
//! needs no embedding, so it decides what a Poincaré section's cluster count cannot: whether a
//! non-periodic section is a torus (quasi-periodic) or a strange attractor.

/// Result of [`zero_one_test`].
#[derive(Clone, Debug, PartialEq)]
pub struct ZeroOne {
    /// Median of K_c over the frequencies c.
    pub k: f64,
    /// K_c per frequency.
    pub per_c: Vec<f64>,
}

impl ZeroOne {
    /// K > 0.5: chaotic; else regular.
    pub fn chaotic(&self) -> bool {
        self.k > 0.5
    }
}

/// The 0–1 test of the series `x` (e.g. successive Poincaré values), correlation method:
/// for each of `n_c` frequencies c in (π/5, 4π/5) (drawn from a seeded generator, as the
/// authors do to avoid resonances with the data's own frequencies),
/// p_n = Σ_{j≤n} x_j cos jc, q_n = Σ_{j≤n} x_j sin jc, the mean-square displacement
/// M_c(n) = ⟨(p_{j+n} − p_j)² + (q_{j+n} − q_j)²⟩_j for n ≤ N/10, its oscillatory part removed,
/// D_c(n) = M_c(n) − ⟨x⟩² (1 − cos nc)/(1 − cos c), and K_c the correlation of (n, D_c(n)).
/// K is the median of K_c. Time O(n_c · N²/10); at most the last 5000 values are used.
pub fn zero_one_test(x: &[f64], n_c: usize, seed: u64) -> ZeroOne {
    let x = &x[x.len().saturating_sub(5000)..];
    let n = x.len();
    let ncut = n / 10;
    if ncut < 3 {
        return ZeroOne {
            k: f64::NAN,
            per_c: Vec::new(),
        };
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    let scale = mean.abs().max(sd).max(f64::MIN_POSITIVE);
    if sd <= 1e-12 * scale {
        // Constant (a fixed point or period 1 on the section): regular.
        return ZeroOne {
            k: 0.0,
            per_c: Vec::new(),
        };
    }
    let mut state = seed ^ 0x2545_F491_4F6C_DD1D;
    let mut uniform = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let ns: Vec<f64> = (1..=ncut).map(|k| k as f64).collect();
    let mut per_c: Vec<f64> = (0..n_c.max(1))
        .map(|_| {
            let c = std::f64::consts::PI * (0.2 + 0.6 * uniform());
            let (mut p, mut q) = (vec![0.0; n], vec![0.0; n]);
            let (mut sp, mut sq) = (0.0, 0.0);
            for (j, &v) in x.iter().enumerate() {
                let a = (j + 1) as f64 * c;
                sp += v * a.cos();
                sq += v * a.sin();
                p[j] = sp;
                q[j] = sq;
            }
            let d: Vec<f64> = (1..=ncut)
                .map(|k| {
                    let m = (0..n - k)
                        .map(|j| (p[j + k] - p[j]).powi(2) + (q[j + k] - q[j]).powi(2))
                        .sum::<f64>()
                        / (n - k) as f64;
                    m - mean * mean * (1.0 - (k as f64 * c).cos()) / (1.0 - c.cos())
                })
                .collect();
            correlation(&ns, &d)
        })
        .collect();
    per_c.retain(|v| v.is_finite());
    let mut sorted = per_c.clone();
    sorted.sort_by(f64::total_cmp);
    let k = match sorted.len() {
        0 => f64::NAN,
        m if m % 2 == 1 => sorted[m / 2],
        m => 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]),
    };
    ZeroOne { k, per_c }
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let ma = a.iter().sum::<f64>() / n;
    let mb = b.iter().sum::<f64>() / n;
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    sab / (saa * sbb).sqrt()
}
