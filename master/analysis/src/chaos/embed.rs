//! Delay embedding (seed 002 eq 28), the delay τ from the first minimum of the mutual
//! information, and the embedding dimension m from Cao's method (eqs 29–30).

use super::kdtree::{KdTree, Norm};
use rayon::prelude::*;

/// A delay embedding of a scalar series: vector `i` is
/// `(x[i], x[i+τ], …, x[i+(m−1)τ])` for `i = 0 … n − 1 − (m−1)τ`.
///
/// Seed 002 eq 28 writes the same vectors backwards in time (`x_i, x_{i−τ}, …`); the two differ
/// only by an index shift. The forward form is the one nolds uses, so indices match it.
/// The coordinates are stored flat (`len × m`): O(m·n) memory, no N×N anything.
#[derive(Clone, Debug)]
pub struct Embedding {
    /// Embedding dimension m.
    pub m: usize,
    /// Delay τ in samples.
    pub tau: usize,
    /// Flat coordinates, `m` per vector.
    pub coords: Vec<f64>,
}

impl Embedding {
    /// Embeds `x`; panics when `m == 0`, `tau == 0` or the series is shorter than one vector.
    pub fn new(x: &[f64], m: usize, tau: usize) -> Self {
        assert!(m >= 1 && tau >= 1, "embedding needs m ≥ 1 and τ ≥ 1");
        let span = (m - 1) * tau;
        assert!(
            x.len() > span,
            "series of {} samples is too short for m = {m}, τ = {tau}",
            x.len()
        );
        let len = x.len() - span;
        let mut coords = Vec::with_capacity(len * m);
        for i in 0..len {
            for k in 0..m {
                coords.push(x[i + k * tau]);
            }
        }
        Embedding { m, tau, coords }
    }

    /// Number of embedded vectors.
    pub fn len(&self) -> usize {
        self.coords.len() / self.m
    }

    /// True when there are no vectors.
    pub fn is_empty(&self) -> bool {
        self.coords.is_empty()
    }

    /// Vector `i`.
    #[inline]
    pub fn point(&self, i: usize) -> &[f64] {
        &self.coords[i * self.m..(i + 1) * self.m]
    }

    /// The first `n` vectors as a flat slice.
    pub fn head(&self, n: usize) -> &[f64] {
        &self.coords[..n * self.m]
    }
}

/// Mutual information I(τ) (nats) between `x[t]` and `x[t+τ]` for `τ = 0 … max_lag`, from a
/// 2-D histogram with `bins × bins` equal-width boxes over the range of `x` (the estimator of
/// TISEAN's `mutual`). O(n · max_lag) time, O(bins²) memory.
pub fn mutual_information(x: &[f64], max_lag: usize, bins: usize) -> Vec<f64> {
    assert!(bins >= 2);
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let width = (hi - lo).max(f64::MIN_POSITIVE);
    let bin: Vec<usize> = x
        .iter()
        .map(|&v| (((v - lo) / width * bins as f64) as usize).min(bins - 1))
        .collect();
    (0..=max_lag.min(x.len().saturating_sub(2)))
        .into_par_iter()
        .map(|lag| {
            let n = x.len() - lag;
            let mut joint = vec![0u32; bins * bins];
            let mut pa = vec![0u32; bins];
            let mut pb = vec![0u32; bins];
            for t in 0..n {
                let (a, b) = (bin[t], bin[t + lag]);
                joint[a * bins + b] += 1;
                pa[a] += 1;
                pb[b] += 1;
            }
            let nf = n as f64;
            let mut mi = 0.0;
            for a in 0..bins {
                for b in 0..bins {
                    let c = joint[a * bins + b];
                    if c > 0 {
                        let p = c as f64 / nf;
                        mi += p * (p * nf * nf / (pa[a] as f64 * pb[b] as f64)).ln();
                    }
                }
            }
            mi
        })
        .collect()
}

/// The delay at the first minimum of a mutual-information curve on its own scale: a local
/// minimum (`mi[τ] < mi[τ−1]`, `mi[τ] ≤ mi[τ+1]`) that no value within ±max(1, τ/2) of τ
/// undercuts by more than 1 % of `mi[τ]`; `None` when there is none whose whole neighbourhood
/// lies inside the curve.
///
/// A plain local minimum is not enough on a finely sampled flow: the histogram estimate falls
/// in tiny steps with wiggles of its own (Rössler x at 400 samples per time unit shows one at
/// 242 samples, 10 % above the values a hundred lags on, well before the quarter-turn minimum
/// near 550). The 1 % lets a flat bottom count from its first point (Lorenz x at dt = 0.01,
/// 16 bins: 0.7847 at 17, 0.7841 at 19). The neighbourhood scales with τ, so the rule does not
/// depend on the sampling rate.
pub fn first_minimum(mi: &[f64]) -> Option<usize> {
    (1..mi.len().saturating_sub(1)).find(|&t| {
        let h = (t / 2).max(1);
        let floor = mi[t] - 0.01 * mi[t].abs();
        t + h < mi.len()
            && mi[t] < mi[t - 1]
            && mi[t] <= mi[t + 1]
            && mi[t - h..=t + h].iter().all(|&v| v >= floor)
    })
}

/// The delay τ for an embedding: first minimum of the mutual information (histogram with
/// `bins` boxes, lags up to `max_lag`); `None` if there is none in that range.
pub fn delay_by_mutual_information(x: &[f64], max_lag: usize, bins: usize) -> Option<usize> {
    first_minimum(&mutual_information(x, max_lag, bins))
}

/// Result of Cao's method for d = 1 … d_max.
#[derive(Clone, Debug)]
pub struct Cao {
    /// The dimensions d the entries below refer to (1 … d_max).
    pub d: Vec<usize>,
    /// E1(d) = E(d+1)/E(d): stops changing once d is a sufficient embedding dimension.
    pub e1: Vec<f64>,
    /// E2(d) = E*(d+1)/E*(d): stays ≈ 1 for every d on random data, not on deterministic data.
    pub e2: Vec<f64>,
    /// The chosen dimension: the smallest d with E1(d) ≥ 1 − `tol`·… see [`cao`].
    pub m: Option<usize>,
}

/// Cao's method (Cao 1997; seed 002 eqs 29–30) for the embedding dimension, delay `tau`,
/// dimensions 1 … `d_max`, with the maximum norm as Cao prescribes.
///
/// For each d and each vector y_i(d) with nearest neighbour y_n(d) (excluding `|i − n| ≤ theiler`
/// and zero distances, as Cao does for repeated points):
/// a(i,d) = ‖y_i(d+1) − y_n(d+1)‖ / ‖y_i(d) − y_n(d)‖, E(d) = mean a(i,d),
/// E*(d) = mean |x_{i+dτ} − x_{n+dτ}| (this is what seed 002's eq 29 calls E1),
/// E1(d) = E(d+1)/E(d), E2(d) = E*(d+1)/E*(d).
/// The chosen m is the smallest d where E1 has levelled off: |E1(d+1) − E1(d)| < `tol` and
/// E1(d) ≥ 0.8 (0.05 is a good `tol`). Neighbour searches use a k-d tree (near n log n).
pub fn cao(x: &[f64], tau: usize, d_max: usize, theiler: usize, tol: f64) -> Cao {
    assert!(d_max >= 1);
    // E(d) and E*(d) for d = 1 ..= d_max + 1, all over the same vectors (those that exist in
    // dimension d_max + 2, so that y_i(d+1) exists for every d used).
    let count = x
        .len()
        .checked_sub((d_max + 1) * tau)
        .filter(|&c| c > 2 * theiler + 2)
        .expect("series too short for Cao's method with these parameters");
    let mut e = Vec::new();
    let mut estar = Vec::new();
    for d in 1..=d_max + 1 {
        let emb = Embedding::new(&x[..count + (d - 1) * tau], d, tau);
        let tree = KdTree::new(emb.head(count), d, Norm::Max);
        let (sum_a, sum_s, used) = (0..count)
            .into_par_iter()
            .map(|i| {
                let q = emb.point(i);
                match tree.nearest(q, |j, dist| j.abs_diff(i) > theiler && dist > 0.0) {
                    Some((j, dist)) => {
                        let ext = (x[i + d * tau] - x[j + d * tau]).abs();
                        (dist.max(ext) / dist, ext, 1usize)
                    }
                    None => (0.0, 0.0, 0),
                }
            })
            .reduce(|| (0.0, 0.0, 0), |a, b| (a.0 + b.0, a.1 + b.1, a.2 + b.2));
        let used = used.max(1) as f64;
        e.push(sum_a / used);
        estar.push(sum_s / used);
    }
    let e1: Vec<f64> = (0..d_max).map(|k| e[k + 1] / e[k]).collect();
    let e2: Vec<f64> = (0..d_max).map(|k| estar[k + 1] / estar[k]).collect();
    let m = (0..d_max.saturating_sub(1))
        .find(|&k| (e1[k + 1] - e1[k]).abs() < tol && e1[k] >= 0.8)
        .map(|k| k + 1);
    Cao {
        d: (1..=d_max).collect(),
        e1,
        e2,
        m,
    }
}
