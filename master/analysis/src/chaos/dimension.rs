//! Correlation sum C(r) and correlation dimension D2 by Grassberger–Procaccia (seed 002
//! eqs 32–34), with subsampled reference points and a k-d tree so that the cost is
//! O(refs · N) at worst and never needs a distance matrix.

use super::embed::Embedding;
use super::fit::{fit_line, local_slopes, maximal_flat_runs, LineFit};
use super::kdtree::{KdTree, Norm};
use rayon::prelude::*;

/// Parameters of [`correlation_dimension`].
#[derive(Clone, Debug)]
pub struct D2Params {
    /// Embedding dimension m.
    pub m: usize,
    /// Delay τ in samples.
    pub tau: usize,
    /// Pairs with |i − j| ≤ `theiler` are not counted (0 = only i = j excluded).
    pub theiler: usize,
    /// Radii, ascending. `None`: 60 radii geometric from 10⁻³ to 2 times the series' standard
    /// deviation × √m (the Euclidean diameter scale of the embedded cloud).
    pub radii: Option<Vec<f64>>,
    /// Use at most this many reference points (evenly strided); `None` = all vectors
    /// (exact all-pairs sum, as nolds — only for small series).
    pub max_refs: Option<usize>,
    /// Scaling region: a run of radii (the highest of the maximal such runs, see
    /// `scaling_region`) whose local slopes stay within ±`rel_tol` of their mean…
    pub rel_tol: f64,
    /// …over at least this many consecutive radii…
    pub min_len: usize,
    /// …using only radii with at least this many pairs counted (statistical floor) and
    /// C(r) ≤ `max_c` (above it the cloud's size, not its dimension, bends the curve).
    /// Default 1000: between neighbouring default radii (ratio 1.12) about a quarter of the
    /// pairs are new, so at 1000 pairs the local slope carries ~1/√250 ≈ 6 % counting noise,
    /// within the 10 % flatness tolerance; at 200 it is ~14 %, and a "flat" run is luck.
    pub min_pairs: u64,
    /// Upper limit on C(r) for the scaling region.
    pub max_c: f64,
}

impl Default for D2Params {
    fn default() -> Self {
        D2Params {
            m: 4,
            tau: 1,
            theiler: 0,
            radii: None,
            max_refs: Some(2000),
            rel_tol: 0.1,
            min_len: 8,
            min_pairs: 1000,
            max_c: 0.2,
        }
    }
}

/// Result of [`correlation_dimension`].
#[derive(Clone, Debug)]
pub struct CorrelationDimension {
    /// Radii r.
    pub radii: Vec<f64>,
    /// Number of ordered pairs (reference, any) closer than r, excluding the Theiler window.
    pub pairs: Vec<u64>,
    /// Number of ordered pairs considered in total (the normalisation of C).
    pub total_pairs: u64,
    /// C(r) = pairs / total_pairs.
    pub c: Vec<f64>,
    /// Local slope d ln C / d ln r at each radius (NaN where C = 0).
    pub local_slope: Vec<f64>,
    /// Scaling region found: indices `lo ..= hi` into `radii`, and the line fitted to
    /// (ln r, ln C) over it; `None` when no flat stretch exists (e.g. noise at large m).
    pub scaling: Option<LineFit>,
    /// D2: slope of the fit over the scaling region (`None` without one).
    pub d2: Option<f64>,
    /// Reference points used.
    pub refs: usize,
}

/// Default radii for [`D2Params::radii`] `= None`.
pub fn default_radii(x: &[f64], m: usize) -> Vec<f64> {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
    let hi = 2.0 * sd * (m as f64).sqrt();
    let lo = 1e-3 * hi;
    let k = 60;
    (0..k)
        .map(|i| lo * (hi / lo).powf(i as f64 / (k - 1) as f64))
        .collect()
}

/// Correlation sums C(r) and the correlation dimension of `x`.
///
/// For each reference vector i (all, or `max_refs` evenly strided) the k-d tree visits every
/// vector j closer than the largest radius with |i − j| > `theiler` and adds one to the count
/// of each radius r > ‖y_i − y_j‖ (Euclidean). C(r) = count / (number of eligible pairs).
/// With all references this is eq 32 exactly (without nolds' self-pairs, see
/// `tests/python/test_chaos_vs_nolds.py`). Cost O(refs · N_within(r_max)) ≤ O(refs · N).
pub fn correlation_dimension(x: &[f64], p: &D2Params) -> CorrelationDimension {
    let emb = Embedding::new(x, p.m, p.tau);
    let n = emb.len();
    let radii = p.radii.clone().unwrap_or_else(|| default_radii(x, p.m));
    assert!(!radii.is_empty() && radii.windows(2).all(|w| w[0] < w[1]));
    let tree = KdTree::new(&emb.coords, p.m, Norm::Euclidean);
    let stride = p.max_refs.map_or(1, |r| n.div_ceil(r.max(1)));
    let refs: Vec<usize> = (0..n).step_by(stride).collect();
    let red: Vec<f64> = radii.iter().map(|&r| r * r).collect();
    let rmax = *red.last().unwrap();
    let nr = radii.len();
    let (hist, total) = refs
        .par_iter()
        .fold(
            || (vec![0u64; nr], 0u64),
            |(mut h, mut t), &i| {
                tree.within(emb.point(i), rmax, |j, d| {
                    if j.abs_diff(i) > p.theiler {
                        // First radius with d < r²: that pair counts for it and all larger.
                        h[red.partition_point(|&r| r <= d)] += 1;
                    }
                });
                let lo = i.saturating_sub(p.theiler);
                let hi = (i + p.theiler).min(n - 1);
                t += (n - (hi - lo + 1)) as u64;
                (h, t)
            },
        )
        .reduce(
            || (vec![0; nr], 0),
            |(mut a, ta), (b, tb)| {
                for k in 0..nr {
                    a[k] += b[k];
                }
                (a, ta + tb)
            },
        );
    let mut pairs = Vec::with_capacity(nr);
    let mut acc = 0u64;
    for h in hist {
        acc += h;
        pairs.push(acc);
    }
    let c: Vec<f64> = pairs.iter().map(|&k| k as f64 / total as f64).collect();
    let (scaling, local_slope) = scaling_region(&radii, &pairs, &c, p);
    CorrelationDimension {
        d2: scaling.map(|f| f.slope),
        radii,
        pairs,
        total_pairs: total,
        c,
        local_slope,
        scaling,
        refs: refs.len(),
    }
}

/// Local slopes of ln C(ln r) and the scaling region among radii with enough pairs and C below
/// `max_c`: of the maximal flat stretches (none inside another) the one with the largest
/// fitted slope. What bends a finite record's local slope away from D2 bends it down: the
/// attractor's extent and folds at large r (Rössler x, m = 4: 1.99 at r ≲ 0.3, 1.76 at r ≈ 1 —
/// the longest flat stretch spans both and gave 1.82), sparse neighbours at small r in a high
/// embedding (Lorenz x at m = 5, 20k points: 1.6 for r < 0.3, 2.08 for 0.5–3). A lower plateau
/// is a crossover, not the dimension.
pub(crate) fn scaling_region(
    radii: &[f64],
    pairs: &[u64],
    c: &[f64],
    p: &D2Params,
) -> (Option<LineFit>, Vec<f64>) {
    let ok: Vec<usize> = (0..radii.len()).filter(|&k| pairs[k] > 0).collect();
    let mut slope = vec![f64::NAN; radii.len()];
    if ok.len() < 2 {
        return (None, slope);
    }
    let lr: Vec<f64> = ok.iter().map(|&k| radii[k].ln()).collect();
    let lc: Vec<f64> = ok.iter().map(|&k| c[k].ln()).collect();
    let ls = local_slopes(&lr, &lc);
    for (i, &k) in ok.iter().enumerate() {
        slope[k] = ls[i];
    }
    let allowed = |i: usize| pairs[ok[i]] >= p.min_pairs && c[ok[i]] <= p.max_c;
    let fit = maximal_flat_runs(&ls, p.min_len.max(2), p.rel_tol, allowed)
        .into_iter()
        .map(|(lo, hi)| LineFit {
            lo: ok[lo],
            hi: ok[hi],
            ..fit_line(&lr, &lc, lo, hi)
        })
        .filter(|f| f.slope > 0.0)
        .max_by(|a, b| a.slope.total_cmp(&b.slope));
    (fit, slope)
}

/// Fits ln C against ln r over radii `lo ..= hi` (those with C > 0), like nolds' `corr_dim`
/// with `fit="poly"` over its whole radius list.
pub fn fit_over(cd: &CorrelationDimension, lo: usize, hi: usize) -> Option<LineFit> {
    let ok: Vec<usize> = (lo..=hi).filter(|&k| cd.pairs[k] > 0).collect();
    if ok.len() < 2 {
        return None;
    }
    let lr: Vec<f64> = ok.iter().map(|&k| cd.radii[k].ln()).collect();
    let lc: Vec<f64> = ok.iter().map(|&k| cd.c[k].ln()).collect();
    Some(fit_line(&lr, &lc, 0, ok.len() - 1))
}
