//! Chaos identification (seed 002 §4 and §7, eqs 26–34) over plain `&[f64]` series:
//!
//! - [`Embedding`]: delay embedding (eq 28); [`mutual_information`] / [`first_minimum`] for the
//!   delay τ; [`cao`] (E1, E2; eqs 29–30) for the dimension m;
//! - [`largest_lyapunov`]: Rosenstein's largest Lyapunov exponent (eq 31) — the mean log
//!   divergence curve, a Theiler window, and a fit over a linear region found automatically or
//!   given; per sample and per second;
//! - [`correlation_dimension`]: Grassberger–Procaccia C(r) (eqs 32–33) and D2 (eq 34) over an
//!   automatically found scaling region (of the maximal runs of radii with enough pairs whose
//!   local slope is flat within a tolerance, the highest), with subsampled reference points;
//! - [`kaplan_glass`] determinism statistic (and [`kaplan_glass_test`] against a shuffled surrogate), [`cross_prediction`] stationarity test;
//! - [`zero_one_test`]: the 0–1 test for chaos (quasi-periodic vs chaotic without an embedding);
//! - [`severity`] I_c = a_rms^1.5 · t_d^0.5 and [`risk_index`] F_r (eq 27).
//!
//! Every neighbour search goes through [`KdTree`] (see its module for why a k-d tree at m = 6–10
//! and what it costs): no N×N matrices, memory O(m·N), and near N log N time on
//! low-dimensional data. Conventions follow nolds 0.5.2 where it has the same measure
//! (forward embedding, Euclidean norm, strict `d < r`, Rosenstein's curve as a mean of logs),
//! so `tests/python/test_chaos_vs_nolds.py` can compare like with like.

mod auto;
mod determinism;
mod dimension;
mod embed;
mod fit;
mod kdtree;
mod lyapunov;
mod severity;
#[cfg(test)]
mod tests;
mod zero_one;

pub use auto::{
    analyze, analyze_lle, autocorrelation, check_options, choose_delay, default_theiler,
    find_delay, find_mi_delay, linear_region, lyapunov_auto, mean_period, stationarity_test,
    AutoOptions, ChaosReport, DelayChoice, FitWindow, DELAY_LAGS, MAX_EMBEDDING, MIN_RISE,
};
pub use determinism::{
    cross_prediction, kaplan_glass, kaplan_glass_test, CrossPrediction, DeterminismTest,
    KaplanGlass,
};
pub use dimension::{
    correlation_dimension, default_radii, fit_over, CorrelationDimension, D2Params,
};
pub use embed::{
    cao, delay_by_mutual_information, first_minimum, mutual_information, Cao, Embedding,
};
pub use fit::{fit_line, flat_slope_range, local_slopes, LineFit};
pub use kdtree::{KdTree, Norm};
pub use lyapunov::{fit_curve, largest_lyapunov, LyapFit, LyapParams, Lyapunov};
pub use severity::{risk_index, severity, RiskIndex, Severity};
pub use zero_one::{zero_one_test, ZeroOne};
