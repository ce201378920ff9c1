//! Defaults that work on any series: the delay, dimension, Theiler window, divergence horizon
//! and fit windows chosen from the data, so that `drillcosim analyze chaos` with no options
//! gives the literature's numbers on maps and flows alike (see `tests.rs`, `auto_*`).
//!
//! - Delay τ: the smaller of the first minimum of the mutual information and the first lag
//!   where the autocorrelation falls below 1/e. On a map the autocorrelation is already small at
//!   lag 1, so τ = 1 (the MI of a map has no meaningful minimum: its histogram noise makes
//!   "first minimum" land anywhere, e.g. τ = 25 on Hénon); on a finely sampled flow the MI
//!   minimum comes first (Lorenz), on a near-sinusoidal flow the 1/e lag (Rössler).
//! - Theiler window: the larger of the mean period (1 / mean frequency of the power
//!   spectrum, as nolds' `min_tsep`) and the 1/e autocorrelation time, so that temporally
//!   correlated neighbours never pass for dynamical ones (Theiler 1986; what makes AR(1) noise
//!   look low-dimensional otherwise).
//! - Dimension m: Cao's E1 (tolerance 0.05); where E1 never settles, m = 10.
//! - Divergence horizon: grown (doubling) until the mean log divergence has saturated, i.e.
//!   the fitted line ends well before the horizon and the curve is flat after it.
//! - LLE fit window: [`linear_region`], the longest stretch of the rising curve whose local
//!   slope (smoothed over about half a mean period) stays within ±`rel_tol` of its mean; the
//!   early steep part (neighbours turning into the unstable direction) and the plateau both
//!   fall outside it.
//! - D2: the Grassberger–Procaccia scaling region (the highest maximal flat run of local slopes
//!   over radii with ≥ 1000 pairs) at m, and again at m + 2; the dimension is
//!   called low when a plateau exists at both and they agree (saturation with m): noise gives
//!   slopes that follow m.

use super::determinism::{cross_prediction, CrossPrediction};
use super::dimension::{correlation_dimension, CorrelationDimension, D2Params};
use super::embed::{cao, first_minimum, mutual_information};
use super::fit::{fit_line, flat_slope_range, LineFit};
use super::lyapunov::{largest_lyapunov, LyapFit, LyapParams, Lyapunov};
use realfft::RealFftPlanner;

/// Normalised autocorrelation r(k) = Σ (x_t − x̄)(x_{t+k} − x̄) / Σ (x_t − x̄)², k = 0 … max_lag,
/// through a zero-padded FFT: O(n log n) whatever `max_lag` is.
pub fn autocorrelation(x: &[f64], max_lag: usize) -> Vec<f64> {
    let n = x.len();
    if n == 0 {
        return Vec::new();
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let len = (2 * n).next_power_of_two();
    let mut buf: Vec<f64> = x.iter().map(|v| v - mean).collect();
    buf.resize(len, 0.0);
    let mut planner = RealFftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(len);
    let inv = planner.plan_fft_inverse(len);
    let mut spec = fwd.make_output_vec();
    let lags = max_lag.min(n - 1) + 1;
    if fwd.process(&mut buf, &mut spec).is_err() {
        return vec![0.0; lags];
    }
    for c in spec.iter_mut() {
        *c = realfft::num_complex::Complex::new(c.norm_sqr(), 0.0);
    }
    let mut out = inv.make_output_vec();
    if inv.process(&mut spec, &mut out).is_err() || out[0] <= 0.0 {
        return vec![0.0; lags];
    }
    let var = out[0];
    out[..lags].iter().map(|v| v / var).collect()
}

/// Mean period in samples: 1 / (power-weighted mean frequency) of the one-sided periodogram
/// of the mean-removed series (nolds' `min_tsep` rule). A map with a flat spectrum gives ≈ 4.
pub fn mean_period(x: &[f64]) -> f64 {
    let n = x.len();
    if n < 4 {
        return 1.0;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n);
    let mut out = fft.make_output_vec();
    if fft.process(&mut buf, &mut out).is_err() {
        return 1.0;
    }
    let (mut sp, mut sfp) = (0.0, 0.0);
    for (k, c) in out.iter().enumerate().skip(1) {
        let p = c.norm_sqr();
        sp += p;
        sfp += p * k as f64 / n as f64;
    }
    if sfp > 0.0 {
        sp / sfp
    } else {
        n as f64
    }
}

/// Why a delay was chosen.
#[derive(Clone, Debug, PartialEq)]
pub struct DelayChoice {
    /// The delay in samples.
    pub tau: usize,
    /// First minimum of the mutual information, if any within the lags looked at.
    pub mi_minimum: Option<usize>,
    /// First lag with autocorrelation below 1/e, if any.
    pub acf_lag: Option<usize>,
}

/// The delay: min(first MI minimum, first lag with autocorrelation < 1/e), lags up to
/// `max_lag`; `None` when neither exists (a series correlated beyond `max_lag`).
pub fn choose_delay(x: &[f64], max_lag: usize) -> Option<DelayChoice> {
    let mi = mutual_information(x, max_lag, 64);
    let mi_minimum = first_minimum(&mi);
    let acf = autocorrelation(x, max_lag);
    let acf_lag = (1..acf.len()).find(|&k| acf[k] < (-1.0f64).exp());
    let tau = match (mi_minimum, acf_lag) {
        (Some(a), Some(b)) => a.min(b),
        (Some(a), None) => a,
        (None, Some(b)) => b,
        (None, None) => return None,
    };
    Some(DelayChoice {
        tau: tau.max(1),
        mi_minimum,
        acf_lag,
    })
}

/// Lags searched first for the delay; the search doubles from here (see [`find_delay`]).
pub const DELAY_LAGS: usize = 200;

/// The delay of [`choose_delay`] with a lag range that follows the series: from
/// [`DELAY_LAGS`] lags, doubled until the mutual-information minimum or the 1/e
/// autocorrelation lag appears, up to a twentieth of the record (the largest τ accepted, see
/// [`check_options`]). A fixed cap misses a slow oscillation sampled finely (a 0.05 Hz
/// stick-slip at 100 Hz decorrelates after ~400 samples). Since τ is the smaller of the two
/// lags (and each is the *first* of its kind), widening the range never changes a delay
/// already found.
pub fn find_delay(x: &[f64]) -> Result<DelayChoice, String> {
    growing_lags(x, |lags| choose_delay(x, lags)).map_err(|limit| {
        format!(
            "neither a mutual-information minimum nor an autocorrelation below 1/e within {limit} lags (a twentieth of the {} samples): give --tau",
            x.len()
        )
    })
}

/// The first mutual-information minimum alone (seed 002's delay), over the same growing lag
/// range as [`find_delay`].
pub fn find_mi_delay(x: &[f64]) -> Result<usize, String> {
    growing_lags(x, |lags| first_minimum(&mutual_information(x, lags, 64))).map_err(|limit| {
        format!(
            "no mutual-information minimum within {limit} lags (a twentieth of the {} samples): give --tau",
            x.len()
        )
    })
}

/// `search(lags)` for lags = [`DELAY_LAGS`], doubled, … up to n/20; `Err(n/20)` if it never
/// finds anything.
fn growing_lags<T>(x: &[f64], search: impl Fn(usize) -> Option<T>) -> Result<T, usize> {
    let limit = (x.len() / 20).max(2);
    let mut lags = DELAY_LAGS.min(limit);
    loop {
        if let Some(d) = search(lags) {
            return Ok(d);
        }
        if lags >= limit {
            return Err(limit);
        }
        lags = (2 * lags).min(limit);
    }
}

/// The Theiler window from the data: the larger of the mean period and the first lag with
/// autocorrelation below 1/e (searched up to a twentieth of the record, which it is when the
/// autocorrelation never falls that low).
pub fn default_theiler(x: &[f64], mean_period: f64) -> usize {
    let limit = (x.len() / 20).max(2);
    let acf = autocorrelation(x, limit);
    let decorrelation = (1..acf.len())
        .find(|&k| acf[k] < (-1.0f64).exp())
        .unwrap_or(limit);
    (mean_period.ceil() as usize).max(decorrelation)
}

/// What the fit window of a divergence curve is (see [`linear_region`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitWindow {
    /// A linear region: at least `min_len` steps of the rising curve with a steady slope.
    Linear,
    /// No steady stretch: the whole rising part (at least 3 points), a rougher estimate.
    Rising,
    /// The curve never rises by [`MIN_RISE`] e-folds: no exponential divergence is resolved
    /// (a periodic or quasi-periodic orbit, or neighbours already at the attractor's size);
    /// the line through the whole curve, slope ≈ 0.
    Flat,
    /// Fewer than 3 finite points: no line, NaN slope.
    Undefined,
}

impl FitWindow {
    /// A short phrase for reports.
    pub fn describe(self) -> &'static str {
        match self {
            FitWindow::Linear => "linear region",
            FitWindow::Rising => "no steady stretch: whole rising part, rough",
            FitWindow::Flat => "flat curve: no exponential divergence resolved, λ ≈ 0",
            FitWindow::Undefined => "undefined: fewer than 3 finite points",
        }
    }
}

/// Smallest rise (e-folds) of a divergence curve, from its start to its highest point, that
/// counts as exponential divergence. On a limit cycle the nearest-neighbour distance only
/// swings with the orbit's phase (well under a factor e); a chaotic curve rises from the
/// neighbour distance to the attractor's size, several e-folds (Rössler at 20k points 4.4,
/// Hénon 5.7, Lorenz 4.2).
pub const MIN_RISE: f64 = 1.0;

/// The linear region of a mean log-divergence curve, the line fitted over it, and what kind of
/// window it is.
///
/// Local slopes are centred differences over ±`half_width` steps. The saturation level is the
/// curve's maximum; only the rising part below 90 % of the rise from the start counts. Within
/// it, the fit window is the longest run of at least `min_len` steps whose slopes stay within
/// ±`rel_tol` (relative) of their mean and above a tenth of the rising part's mean slope (so a
/// creeping, near-zero-slope stretch never passes for the linear region; ties: the flatter
/// one) — [`FitWindow::Linear`]. Without such a run the line is fitted over the whole rising
/// part, at least 3 points ([`FitWindow::Rising`]); a curve that never rises by [`MIN_RISE`]
/// is [`FitWindow::Flat`], fitted over all of it; fewer than 3 finite points are
/// [`FitWindow::Undefined`].
pub fn linear_region(
    curve: &[f64],
    half_width: usize,
    min_len: usize,
    rel_tol: f64,
) -> (LineFit, FitWindow) {
    let ks: Vec<f64> = (0..curve.len()).map(|k| k as f64).collect();
    // No finite value (every neighbour pair coincides: an exactly repeating orbit) or too few
    // for a line with a residual: NaN slope.
    let undefined = (
        LineFit {
            slope: f64::NAN,
            intercept: f64::NAN,
            rms_residual: f64::NAN,
            lo: 0,
            hi: 0,
        },
        FitWindow::Undefined,
    );
    let Some(first) = curve.iter().position(|v| v.is_finite()) else {
        return undefined;
    };
    let last = first
        + curve[first..]
            .iter()
            .take_while(|v| v.is_finite())
            .count()
            .saturating_sub(1);
    if last < first + 2 {
        return undefined;
    }
    let y = &curve[first..=last];
    let n = y.len();
    let (kmax, ymax) =
        y.iter().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |a, (k, &v)| if v > a.1 { (k, v) } else { a },
        );
    let y0 = y[0];
    if ymax - y0 < MIN_RISE {
        return (fit_line(&ks, curve, first, last), FitWindow::Flat);
    }
    let ceiling = y0 + 0.9 * (ymax - y0);
    // The rising part: up to the first point above the ceiling, at least 3 points.
    let end = (0..=kmax)
        .find(|&k| y[k] > ceiling)
        .unwrap_or(kmax)
        .max(2)
        .min(n - 1);
    let h = half_width.max(1);
    let slopes: Vec<f64> = (0..=end)
        .map(|k| {
            let (a, b) = (k.saturating_sub(h), (k + h).min(n - 1));
            (y[b] - y[a]) / (b - a) as f64
        })
        .collect();
    let floor = 0.1 * (y[end] - y0) / end as f64;
    let steep = |k: usize| slopes[k] > floor.max(0.0);
    match flat_slope_range(&slopes, min_len.max(3), rel_tol, steep) {
        Some((lo, hi)) => (
            fit_line(&ks, curve, first + lo, first + hi),
            FitWindow::Linear,
        ),
        None => (fit_line(&ks, curve, first, first + end), FitWindow::Rising),
    }
}

/// What the caller fixes; everything left `None` is chosen from the data.
#[derive(Clone, Copy, Debug, Default)]
pub struct AutoOptions {
    /// Delay τ in samples.
    pub tau: Option<usize>,
    /// Embedding dimension m.
    pub m: Option<usize>,
    /// Theiler window in samples.
    pub theiler: Option<usize>,
    /// Sampling step (s) for per-second exponents.
    pub dt: Option<f64>,
}

/// Everything `analyze chaos` reports, with the choices made.
#[derive(Clone, Debug)]
pub struct ChaosReport {
    /// Delay used, and why (`None` when given).
    pub tau: usize,
    pub delay: Option<DelayChoice>,
    /// Embedding dimension used; `cao_settled` is false when Cao's E1 never levelled off and
    /// the fallback m = 10 was used.
    pub m: usize,
    pub cao_settled: bool,
    /// Theiler window used.
    pub theiler: usize,
    /// Mean period in samples.
    pub mean_period: f64,
    /// Rosenstein LLE with the fit window found by [`linear_region`].
    pub lyapunov: Lyapunov,
    /// D2 at m and at m + 2.
    pub d2: CorrelationDimension,
    pub d2_check: CorrelationDimension,
    /// True when both have a scaling region and agree within 0.1 + 0.05·D2 (saturation).
    pub low_dimensional: bool,
    /// Cross-prediction stationarity test.
    pub stationarity: CrossPrediction,
}

/// A series whose mean period spans at least this many samples is treated as a sampled flow
/// (the LLE aligns neighbours between samples, [`LyapParams::subsample`]); a 4-point cubic
/// interpolates a sinusoid at 10 samples per period to ~1 %. Maps have mean periods of 2–5
/// samples (Hénon 3.1, logistic 4.0, white noise 4.0).
pub const FLOW_SAMPLES: f64 = 10.0;

/// The LLE with a divergence horizon grown until the curve saturates (doubling from
/// max(20, 4 mean periods) up to a quarter of the vectors) and the fit over [`linear_region`].
pub fn lyapunov_auto(
    x: &[f64],
    dt: Option<f64>,
    m: usize,
    tau: usize,
    theiler: usize,
    mean_period: f64,
) -> Lyapunov {
    let vectors = x.len().saturating_sub((m - 1) * tau);
    let cap = (vectors / 4).max(8);
    let mut traj_len = ((4.0 * mean_period).ceil() as usize).max(20).min(cap);
    // Smooth the local slopes over about half a mean period (a flow's divergence curve carries
    // the orbit's modulation), at least ±1 step; windows at least a mean period long.
    let half = ((mean_period / 4.0).round() as usize).max(1);
    let min_len = ((mean_period).round() as usize).max(4);
    loop {
        let p = LyapParams {
            m,
            tau,
            theiler,
            traj_len,
            max_refs: Some(5000),
            fit: LyapFit::Range(0, 1),
            subsample: mean_period >= FLOW_SAMPLES,
        };
        let mut l = largest_lyapunov(x, dt, &p);
        let (fit, window) = linear_region(&l.curve, half, min_len, 0.2);
        l.fit = fit;
        l.window = Some(window);
        l.per_sample = fit.slope;
        l.per_second = dt.map(|dt| fit.slope / dt);
        if fit.slope.is_nan() || window == FitWindow::Flat {
            return l;
        }
        // Saturated: after the fit window the curve rises by less than a third of what the
        // line would predict over the rest of the horizon.
        let n = l.curve.len();
        let rest = (n - 1 - fit.hi) as f64;
        let rise_after = l.curve[n - 1] - l.curve[fit.hi];
        let saturated = rest >= 0.3 * n as f64 && rise_after < 0.34 * fit.slope * rest;
        if saturated || traj_len >= cap {
            return l;
        }
        traj_len = (traj_len * 2).min(cap);
    }
}

/// Largest embedding dimension accepted: beyond it every estimator here is starved of
/// neighbours at any record length the tools handle.
pub const MAX_EMBEDDING: usize = 30;

/// The given τ, m and Theiler window within what a record of `n` samples can support: τ ≥ 1
/// and at most n/20 (Cao's method embeds up to m = 11), 1 ≤ m ≤ [`MAX_EMBEDDING`], Theiler
/// window below n/4.
pub fn check_options(n: usize, opts: &AutoOptions) -> Result<(), String> {
    if let Some(t) = opts.tau {
        if t == 0 || t > (n / 20).max(1) {
            return Err(format!(
                "τ = {t}: the delay is between 1 and {} samples for a record of {n} (a twentieth of it)",
                (n / 20).max(1)
            ));
        }
    }
    if let Some(m) = opts.m {
        if m == 0 || m > MAX_EMBEDDING {
            return Err(format!(
                "m = {m}: the embedding dimension is between 1 and {MAX_EMBEDDING}"
            ));
        }
    }
    if let Some(w) = opts.theiler {
        if w >= n / 4 {
            return Err(format!(
                "Theiler window {w}: below a quarter of the record ({} samples)",
                n / 4
            ));
        }
    }
    if let Some(dt) = opts.dt {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(format!("sampling interval {dt}: must be finite and > 0"));
        }
    }
    Ok(())
}

/// The full analysis with defaults chosen from the data (see the module documentation).
pub fn analyze(x: &[f64], opts: &AutoOptions) -> Result<ChaosReport, String> {
    if x.len() < 500 {
        return Err(format!(
            "{} samples: the chaos metrics need at least 500",
            x.len()
        ));
    }
    check_options(x.len(), opts)?;
    let (tau, delay) = match opts.tau {
        Some(t) => (t, None),
        None => {
            let d = find_delay(x)?;
            (d.tau, Some(d))
        }
    };
    let period = mean_period(x);
    let theiler = opts.theiler.unwrap_or_else(|| default_theiler(x, period));
    let (m, cao_settled) = match opts.m {
        Some(m) => (m, true),
        None => {
            let c = cao(x, tau, 10, theiler.min(x.len() / 20), 0.05);
            match c.m {
                Some(m) => (m, true),
                None => (10, false),
            }
        }
    };
    let vectors = x.len().saturating_sub((m + 1) * tau);
    if vectors < 2 * theiler + 100 {
        return Err(format!(
            "{} samples give {vectors} delay vectors at m = {m}, τ = {tau}; with a Theiler window of {theiler} the estimators need at least {}: a longer record, or smaller --tau/--m/--theiler",
            x.len(),
            2 * theiler + 100
        ));
    }
    let lyapunov = lyapunov_auto(x, opts.dt, m, tau, theiler, period);
    let d2p = |m| D2Params {
        m,
        tau,
        theiler,
        ..D2Params::default()
    };
    let d2 = correlation_dimension(x, &d2p(m));
    let d2_check = correlation_dimension(x, &d2p(m + 2));
    let low_dimensional = match (d2.d2, d2_check.d2) {
        (Some(a), Some(b)) => (a - b).abs() <= 0.1 + 0.05 * a,
        _ => false,
    };
    let stationarity = stationarity_test(x, m, tau, theiler);
    Ok(ChaosReport {
        tau,
        delay,
        m,
        cao_settled,
        theiler,
        mean_period: period,
        lyapunov,
        d2,
        d2_check,
        low_dimensional,
        stationarity,
    })
}

/// Cross-prediction over 5 segments, predicting τ steps ahead (about a quarter period on a
/// flow, one step on a map: an error dominated by the dynamics, not by interpolation noise)
/// from the 4 nearest neighbours.
pub fn stationarity_test(x: &[f64], m: usize, tau: usize, theiler: usize) -> CrossPrediction {
    let segments = 5;
    let seg = x.len() / segments;
    let theiler = theiler.min(seg / 8);
    cross_prediction(x, m, tau, segments, 4, tau.max(1), theiler)
}

/// The largest Lyapunov exponent alone with the defaults of [`analyze`] (delay, Theiler
/// window, Cao's m, divergence horizon and linear region all from the data): what
/// `analyze bifurcation --lle` prints per run. Returns the exponent, τ and m.
pub fn analyze_lle(x: &[f64], dt: Option<f64>) -> Result<(Lyapunov, usize, usize), String> {
    if x.len() < 500 {
        return Err(format!("{} samples: need at least 500", x.len()));
    }
    let tau = find_delay(x)?.tau;
    let period = mean_period(x);
    let theiler = default_theiler(x, period);
    let m = cao(x, tau, 10, theiler.min(x.len() / 20), 0.05)
        .m
        .unwrap_or(10);
    let vectors = x.len().saturating_sub((m + 1) * tau);
    if vectors < 2 * theiler + 100 {
        return Err(format!(
            "too short: {vectors} delay vectors at m = {m}, τ = {tau}, Theiler {theiler}"
        ));
    }
    Ok((lyapunov_auto(x, dt, m, tau, theiler, period), tau, m))
}
