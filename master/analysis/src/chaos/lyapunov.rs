//! Largest Lyapunov exponent by Rosenstein's method (Rosenstein, Collins & De Luca 1993;
//! seed 002 §7.2, eq 31), with the semantics of nolds' `lyap_r` so the two can be compared.

use super::embed::Embedding;
use super::fit::{fit_line, flat_slope_range, LineFit};
use super::kdtree::{KdTree, Norm};
use rayon::prelude::*;

/// How the straight line is fitted to the mean log-divergence curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LyapFit {
    /// Fit over steps `lo ..= hi` of the curve (nolds fits `fit_offset ..= trajectory_len−1`).
    Range(usize, usize),
    /// Find the linear region: the longest run of at least `min_len` steps over which the
    /// local slope (centred difference over ±max(1, min_len/6) steps) stays within ±`rel_tol`
    /// (relative) of its mean over the run; the line is then fitted over that run. The
    /// saturated plateau has a slope near zero, so relative flatness excludes it by itself.
    Auto {
        /// Shortest accepted window, in steps.
        min_len: usize,
        /// Allowed RMS residual relative to the curve's range.
        rel_tol: f64,
    },
}

/// Parameters of [`largest_lyapunov`].
#[derive(Clone, Copy, Debug)]
pub struct LyapParams {
    /// Embedding dimension m.
    pub m: usize,
    /// Delay τ in samples.
    pub tau: usize,
    /// Theiler window: neighbours must satisfy |i − j| > `theiler` (samples); use about one
    /// mean period for flows (nolds' `min_tsep` default).
    pub theiler: usize,
    /// Length of the divergence curve in steps (nolds' `trajectory_len`).
    pub traj_len: usize,
    /// Use at most this many reference points (evenly strided); `None` = all (as nolds).
    pub max_refs: Option<usize>,
    /// How to fit the slope.
    pub fit: LyapFit,
    /// Align each neighbour to its closest approach between samples (a sampled flow; see
    /// [`largest_lyapunov`]). Off for maps, where samples have no "between".
    pub subsample: bool,
}

impl Default for LyapParams {
    fn default() -> Self {
        LyapParams {
            m: 10,
            tau: 1,
            theiler: 0,
            traj_len: 20,
            max_refs: None,
            fit: LyapFit::Auto {
                min_len: 5,
                rel_tol: 0.1,
            },
            subsample: false,
        }
    }
}

/// Result of [`largest_lyapunov`].
#[derive(Clone, Debug)]
pub struct Lyapunov {
    /// Mean log divergence ⟨ln d_i(k)⟩ for k = 0 … traj_len−1 (zero distances skipped, as
    /// nolds does; `-inf` where every distance was zero).
    pub curve: Vec<f64>,
    /// The fitted line; `lo ..= hi` is the fit range in steps.
    pub fit: LineFit,
    /// λ per sample (slope of the curve).
    pub per_sample: f64,
    /// λ per second (per sample / dt), when a sampling step was given.
    pub per_second: Option<f64>,
    /// Number of reference points used.
    pub refs: usize,
    /// What the automatic fit window is (set by `lyapunov_auto`; `None` for a fit over a
    /// given range or by [`LyapFit::Auto`]).
    pub window: Option<super::auto::FitWindow>,
}

/// Rosenstein's largest Lyapunov exponent of `x` sampled every `dt` (seconds, optional).
///
/// Vectors i = 0 … M−L (M embedded vectors, L = `traj_len`) each get their nearest neighbour j
/// in that same set with |i − j| > `theiler` (Euclidean norm, k-d tree: no distance matrix);
/// d_i(k) = ‖y_{i+k} − y_{j+k}‖ and the curve is the mean of ln d_i(k) over i. Its slope in the
/// linear region is λ in 1/sample. Memory O(m·N); time ≈ N log N for low-dimensional data.
///
/// With `subsample` the neighbour's trajectory is shifted in time by a fraction s ∈ [−1, 1] of
/// a sample, to the point of closest approach to y_i (two Gauss–Newton steps on the 4-point
/// cubic interpolation of the series), and d_i(k) = ‖y_{i+k} − y(j+s+k)‖. On a sampled flow the
/// nearest *sample* of another pass of the orbit sits up to half a sampling step along the flow
/// from the closest point; that offset neither grows nor shrinks (the flow direction has
/// exponent 0), so where it dominates the transverse one (a slowly diverging flow sampled
/// coarsely, e.g. Rössler at dt = 0.1: offset ~0.5, transverse ~0.03) the curve rises at well
/// under λ until the transverse part has grown past it, and the fit underestimates λ.
pub fn largest_lyapunov(x: &[f64], dt: Option<f64>, p: &LyapParams) -> Lyapunov {
    let emb = Embedding::new(x, p.m, p.tau);
    let total = emb.len();
    let ntraj = total
        .checked_sub(p.traj_len.saturating_sub(1))
        .filter(|&n| n > 2 * p.theiler + 1)
        .expect("series too short for these Lyapunov parameters");
    let tree = KdTree::new(emb.head(ntraj), p.m, Norm::Euclidean);
    let stride = p.max_refs.map_or(1, |r| ntraj.div_ceil(r.max(1)));
    let refs: Vec<usize> = (0..ntraj).step_by(stride).collect();
    let l = p.traj_len;
    let (sums, counts) = refs
        .par_iter()
        .fold(
            || (vec![0.0f64; l], vec![0usize; l]),
            |(mut s, mut c), &i| {
                if let Some((j, _)) = tree.nearest(emb.point(i), |j, _| j.abs_diff(i) > p.theiler) {
                    // Interpolation needs samples j + k + (m−1)τ − 2 … + 2 for every k.
                    let fits = j >= 2 && j + l + (p.m - 1) * p.tau + 2 < x.len();
                    let s_off = if p.subsample && fits {
                        closest_approach(x, emb.point(i), j, p.m, p.tau)
                    } else {
                        0.0
                    };
                    for k in 0..l {
                        let d = if s_off == 0.0 {
                            Norm::Euclidean
                                .reduced(emb.point(i + k), emb.point(j + k), f64::INFINITY)
                                .sqrt()
                        } else {
                            let t = (j + k) as f64 + s_off;
                            emb.point(i + k)
                                .iter()
                                .enumerate()
                                .map(|(c, &a)| (a - cubic(x, t + (c * p.tau) as f64).0).powi(2))
                                .sum::<f64>()
                                .sqrt()
                        };
                        if d > 0.0 {
                            s[k] += d.ln();
                            c[k] += 1;
                        }
                    }
                }
                (s, c)
            },
        )
        .reduce(
            || (vec![0.0; l], vec![0; l]),
            |(mut s, mut c), (s2, c2)| {
                for k in 0..l {
                    s[k] += s2[k];
                    c[k] += c2[k];
                }
                (s, c)
            },
        );
    let curve: Vec<f64> = sums
        .iter()
        .zip(&counts)
        .map(|(&s, &c)| {
            if c > 0 {
                s / c as f64
            } else {
                f64::NEG_INFINITY
            }
        })
        .collect();
    let fit = fit_curve(&curve, p.fit);
    Lyapunov {
        per_sample: fit.slope,
        per_second: dt.map(|dt| fit.slope / dt),
        curve,
        fit,
        refs: refs.len(),
        window: None,
    }
}

/// The 4-point (Lagrange) cubic through x[f−1 … f+2], f = ⌊t⌋, at t: value and derivative.
/// The caller keeps 1 ≤ f and f + 2 < x.len().
fn cubic(x: &[f64], t: f64) -> (f64, f64) {
    let f = t.floor();
    let u = t - f;
    let f = f as usize;
    let (a, b, c, d) = (x[f - 1], x[f], x[f + 1], x[f + 2]);
    // Basis polynomials at nodes −1, 0, 1, 2.
    let w = [
        -u * (u - 1.0) * (u - 2.0) / 6.0,
        (u + 1.0) * (u - 1.0) * (u - 2.0) / 2.0,
        -(u + 1.0) * u * (u - 2.0) / 2.0,
        (u + 1.0) * u * (u - 1.0) / 6.0,
    ];
    let dw = [
        -(3.0 * u * u - 6.0 * u + 2.0) / 6.0,
        (3.0 * u * u - 4.0 * u - 1.0) / 2.0,
        -(3.0 * u * u - 2.0 * u - 2.0) / 2.0,
        (3.0 * u * u - 1.0) / 6.0,
    ];
    (
        w[0] * a + w[1] * b + w[2] * c + w[3] * d,
        dw[0] * a + dw[1] * b + dw[2] * c + dw[3] * d,
    )
}

/// The time shift s ∈ [−1, 1] (samples) that brings the delay vector at j + s closest to `yi`:
/// Gauss–Newton on ‖yi − y(j+s)‖² with the cubic interpolation of each coordinate.
fn closest_approach(x: &[f64], yi: &[f64], j: usize, m: usize, tau: usize) -> f64 {
    let mut s = 0.0;
    for _ in 0..3 {
        let (mut num, mut den) = (0.0, 0.0);
        for (c, &a) in yi.iter().enumerate().take(m) {
            let (v, dv) = cubic(x, (j + c * tau) as f64 + s);
            num += (a - v) * dv;
            den += dv * dv;
        }
        if den <= 0.0 {
            break;
        }
        s = (s + num / den).clamp(-1.0, 1.0);
    }
    s
}

/// Fits the divergence curve according to `how` (finite points only).
pub fn fit_curve(curve: &[f64], how: LyapFit) -> LineFit {
    let ks: Vec<f64> = (0..curve.len()).map(|k| k as f64).collect();
    match how {
        LyapFit::Range(lo, hi) => fit_line(&ks, curve, lo, hi.min(curve.len() - 1)),
        LyapFit::Auto { min_len, rel_tol } => {
            let finite: Vec<usize> = (0..curve.len()).filter(|&k| curve[k].is_finite()).collect();
            let first = *finite.first().expect("no finite divergence values");
            let last = *finite.last().unwrap();
            let y = &curve[first..=last];
            if y.iter().any(|v| !v.is_finite()) || y.len() < 3 {
                return fit_line(&ks, curve, first, last);
            }
            // Local slopes smoothed over ±h steps (h grows with the window asked for, so
            // sampling noise on a finely sampled flow does not break the run).
            let h = (min_len / 6).max(1);
            let n = y.len();
            let slopes: Vec<f64> = (0..n)
                .map(|k| {
                    let (a, b) = (k.saturating_sub(h), (k + h).min(n - 1));
                    (y[b] - y[a]) / (b - a) as f64
                })
                .collect();
            match flat_slope_range(&slopes, min_len.max(2), rel_tol, |_| true) {
                Some((lo, hi)) => fit_line(&ks, curve, first + lo, first + hi),
                // No stretch is linear enough: fall back to the whole finite curve.
                None => fit_line(&ks, curve, first, last),
            }
        }
    }
}
