//! Determinism and stationarity: the Kaplan–Glass statistic (Kaplan & Glass 1992; seed 002
//! §4.3, Fig. 13) and the cross-prediction stationarity test (Schreiber 1997; seed 002 Fig. 12).

use super::embed::Embedding;
use super::kdtree::{KdTree, Norm};
use rayon::prelude::*;
use std::collections::HashMap;

/// Result of [`kaplan_glass`].
#[derive(Clone, Debug)]
pub struct KaplanGlass {
    /// κ: mean over boxes visited by ≥ 2 passes of (V̄² − 1/n)/(1 − 1/n), weighted by the
    /// number of passes n. V̄ is the length of the mean unit direction of the n passes. κ → 1
    /// for a deterministic flow (all passes through a box leave in the same direction), κ ≈ 0
    /// for a random process (E[V̄²] = 1/n for random unit vectors).
    pub kappa: f64,
    /// Plain mean of V̄ over the same boxes (seed 002's "average length of all directional
    /// vectors"; biased upwards by 1/√n for random data — κ removes that bias).
    pub mean_length: f64,
    /// Boxes that entered the statistic.
    pub boxes: usize,
    /// Passes counted in those boxes.
    pub passes: usize,
}

/// Kaplan–Glass determinism statistic of `x` embedded with (`m`, `tau`), the embedding's
/// bounding box cut into `boxes_per_dim` equal slices per coordinate (only occupied boxes are
/// stored, in a hash map: memory O(N), time O(N·m)).
///
/// A pass is a maximal run of consecutive vectors in one box; its direction is the unit vector
/// from the first vector of the run to the first vector after it (the exit point).
pub fn kaplan_glass(x: &[f64], m: usize, tau: usize, boxes_per_dim: usize) -> KaplanGlass {
    assert!(boxes_per_dim >= 1);
    let emb = Embedding::new(x, m, tau);
    let n = emb.len();
    let mut lo = vec![f64::INFINITY; m];
    let mut hi = vec![f64::NEG_INFINITY; m];
    for i in 0..n {
        for (k, &v) in emb.point(i).iter().enumerate() {
            lo[k] = lo[k].min(v);
            hi[k] = hi[k].max(v);
        }
    }
    let b = boxes_per_dim as f64;
    let key = |i: usize| -> Vec<u16> {
        emb.point(i)
            .iter()
            .enumerate()
            .map(|(k, &v)| {
                let w = (hi[k] - lo[k]).max(f64::MIN_POSITIVE);
                (((v - lo[k]) / w * b) as usize).min(boxes_per_dim - 1) as u16
            })
            .collect()
    };
    // Per box: sum of unit vectors and number of passes.
    let mut acc: HashMap<Vec<u16>, (Vec<f64>, usize)> = HashMap::new();
    let mut start = 0;
    let mut cur = key(0);
    for i in 1..n {
        let k = key(i);
        if k != cur {
            let (a, e) = (emb.point(start), emb.point(i));
            let norm = a
                .iter()
                .zip(e)
                .map(|(p, q)| (q - p) * (q - p))
                .sum::<f64>()
                .sqrt();
            if norm > 0.0 {
                let entry = acc.entry(cur).or_insert_with(|| (vec![0.0; m], 0));
                for (s, (p, q)) in entry.0.iter_mut().zip(a.iter().zip(e)) {
                    *s += (q - p) / norm;
                }
                entry.1 += 1;
            }
            start = i;
            cur = k;
        }
    }
    let (mut wsum, mut ksum, mut lsum, mut boxes, mut passes) = (0.0, 0.0, 0.0, 0usize, 0usize);
    for (sum, cnt) in acc.values() {
        if *cnt < 2 {
            continue;
        }
        let nf = *cnt as f64;
        let v2 = sum.iter().map(|s| s * s).sum::<f64>() / (nf * nf);
        ksum += nf * (v2 - 1.0 / nf) / (1.0 - 1.0 / nf);
        wsum += nf;
        lsum += v2.sqrt();
        boxes += 1;
        passes += cnt;
    }
    KaplanGlass {
        kappa: if wsum > 0.0 { ksum / wsum } else { f64::NAN },
        mean_length: if boxes > 0 {
            lsum / boxes as f64
        } else {
            f64::NAN
        },
        boxes,
        passes,
    }
}

/// Result of [`cross_prediction`].
#[derive(Clone, Debug)]
pub struct CrossPrediction {
    /// Number of segments S.
    pub segments: usize,
    /// δ_gh, row-major S×S: RMS error predicting segment h from segment g's neighbours,
    /// relative to the standard deviation of the whole series.
    pub errors: Vec<f64>,
    /// Mean, minimum and maximum of δ_gh.
    pub mean: f64,
    /// Minimum δ_gh.
    pub min: f64,
    /// Maximum δ_gh.
    pub max: f64,
    /// The seed's criterion: max δ_gh < 2 × mean ("the maximal cross-prediction error is not
    /// one time larger than the average"). It reads segment-to-segment sampling spread as
    /// non-stationarity: on 30k points of the (stationary) Lorenz flow max/mean is 2.1.
    pub seed_criterion: bool,
    /// Largest |interaction| of ln δ_gh after removing a row effect (how good segment g is as
    /// a predictor) and a column effect (how hard segment h is to predict), i.e. the residual
    /// of the additive two-way model ln δ_gh = a_g + b_h + e_gh.
    pub interaction: f64,
    /// Stationary: `interaction` < ln 2 — no pair of segments predicts the other more than a
    /// factor 2 worse than their own qualities explain. A change of dynamics makes the old
    /// segments poor predictors of the new ones only (an interaction); Lorenz gives 0.38,
    /// Hénon followed by noise 1.2.
    pub stationary: bool,
}

/// Max |e_gh| of the additive two-way model of ln δ (S×S, row-major).
fn log_interaction(errors: &[f64], s: usize) -> f64 {
    let l: Vec<f64> = errors.iter().map(|e| e.max(1e-300).ln()).collect();
    let all = l.iter().sum::<f64>() / l.len() as f64;
    let row = |g: usize| (0..s).map(|h| l[g * s + h]).sum::<f64>() / s as f64;
    let col = |h: usize| (0..s).map(|g| l[g * s + h]).sum::<f64>() / s as f64;
    (0..s * s)
        .map(|gh| (l[gh] - row(gh / s) - col(gh % s) + all).abs())
        .fold(0.0, f64::max)
}

/// Cross-prediction stationarity test: the series is cut into `segments` non-overlapping
/// pieces; for every pair (g, h) each vector of h is predicted `horizon` steps ahead by the
/// mean future of its `k` nearest neighbours in g (a locally constant predictor; for g = h,
/// neighbours within `theiler` samples are excluded). One k-d tree per segment: time
/// O(S · N log(N/S)), memory O(N·m + S²).
pub fn cross_prediction(
    x: &[f64],
    m: usize,
    tau: usize,
    segments: usize,
    k: usize,
    horizon: usize,
    theiler: usize,
) -> CrossPrediction {
    assert!(segments >= 1 && k >= 1 && horizon >= 1);
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    let seg_len = n / segments;
    let span = (m - 1) * tau + horizon;
    assert!(
        seg_len > span + k + 2 * theiler,
        "segments too short for these parameters"
    );
    // Per segment: embedding of vectors that have a future inside the segment.
    let embs: Vec<Embedding> = (0..segments)
        .map(|s| Embedding::new(&x[s * seg_len..(s + 1) * seg_len - horizon], m, tau))
        .collect();
    let trees: Vec<KdTree> = embs
        .iter()
        .map(|e| KdTree::new(&e.coords, m, Norm::Euclidean))
        .collect();
    let future = |s: usize, i: usize| x[s * seg_len + i + (m - 1) * tau + horizon];
    let errors: Vec<f64> = (0..segments * segments)
        .into_par_iter()
        .map(|gh| {
            let (g, h) = (gh / segments, gh % segments);
            let mut ss = 0.0;
            let cnt = embs[h].len();
            for i in 0..cnt {
                let nb = trees[g].k_nearest(embs[h].point(i), k, |j, _| {
                    g != h || j.abs_diff(i) > theiler
                });
                let pred = nb.iter().map(|&(j, _)| future(g, j)).sum::<f64>() / nb.len() as f64;
                ss += (pred - future(h, i)).powi(2);
            }
            (ss / cnt as f64).sqrt() / sd
        })
        .collect();
    let meanerr = errors.iter().sum::<f64>() / errors.len() as f64;
    let min = errors.iter().cloned().fold(f64::INFINITY, f64::min);
    let max = errors.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let interaction = log_interaction(&errors, segments);
    CrossPrediction {
        segments,
        mean: meanerr,
        min,
        max,
        seed_criterion: max < 2.0 * meanerr,
        interaction,
        stationary: interaction < std::f64::consts::LN_2,
        errors,
    }
}

/// Kaplan–Glass κ of the data against κ of a random shuffle of the same values.
#[derive(Clone, Debug)]
pub struct DeterminismTest {
    /// κ of the data.
    pub data: KaplanGlass,
    /// κ of a shuffled surrogate (same distribution, no temporal order).
    pub surrogate: KaplanGlass,
    /// (κ − κ_surrogate)/(1 − κ_surrogate): ≈ 0 for a random process, → 1 for determinism.
    pub excess: f64,
}

/// [`kaplan_glass`] of `x` and of a shuffled surrogate (reproducible for a given `seed`).
///
/// Why the surrogate: in a delay embedding the displacement y_{i+1} − y_i of a *random* series
/// has a mean that depends on the box (its first m−1 components are differences of the box's
/// own coordinates, the last regresses to the mean), so κ of white noise at m = 3 is ≈ 0.7,
/// not 0. Seed 002's "κ ≈ 0 for a random system" holds for the excess over the shuffled
/// surrogate, which carries exactly that embedding bias and nothing else.
pub fn kaplan_glass_test(
    x: &[f64],
    m: usize,
    tau: usize,
    boxes_per_dim: usize,
    seed: u64,
) -> DeterminismTest {
    let data = kaplan_glass(x, m, tau, boxes_per_dim);
    let mut s = x.to_vec();
    let mut state = seed ^ 0x9E37_79B9_7F4A_7C15;
    for i in (1..s.len()).rev() {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let j = ((state >> 33) as usize) % (i + 1);
        s.swap(i, j);
    }
    let surrogate = kaplan_glass(&s, m, tau, boxes_per_dim);
    let excess = (data.kappa - surrogate.kappa) / (1.0 - surrogate.kappa);
    DeterminismTest {
        data,
        surrogate,
        excess,
    }
}
