//! Straight-line fits and the automatic choice of a scaling / linear region.

/// Least-squares line `y = slope·x + intercept` through the points `lo ..= hi`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineFit {
    /// Slope.
    pub slope: f64,
    /// Intercept.
    pub intercept: f64,
    /// Root-mean-square residual of the fit.
    pub rms_residual: f64,
    /// First index of the fitted range (inclusive).
    pub lo: usize,
    /// Last index of the fitted range (inclusive).
    pub hi: usize,
}

/// Least-squares line through `(x[k], y[k])` for `k = lo ..= hi` (at least two points).
pub fn fit_line(x: &[f64], y: &[f64], lo: usize, hi: usize) -> LineFit {
    assert!(hi > lo && hi < x.len() && x.len() == y.len());
    let n = (hi - lo + 1) as f64;
    let mx = x[lo..=hi].iter().sum::<f64>() / n;
    let my = y[lo..=hi].iter().sum::<f64>() / n;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for k in lo..=hi {
        sxx += (x[k] - mx) * (x[k] - mx);
        sxy += (x[k] - mx) * (y[k] - my);
    }
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let ss: f64 = (lo..=hi)
        .map(|k| (y[k] - slope * x[k] - intercept).powi(2))
        .sum();
    LineFit {
        slope,
        intercept,
        rms_residual: (ss / n).sqrt(),
        lo,
        hi,
    }
}

/// Local slopes of `y(x)`: centred differences inside, one-sided at the ends.
pub fn local_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|k| {
            let (a, b) = match (k, n) {
                (_, 0..=1) => return f64::NAN,
                (0, _) => (0, 1),
                (k, n) if k == n - 1 => (k - 1, k),
                (k, _) => (k - 1, k + 1),
            };
            (y[b] - y[a]) / (x[b] - x[a])
        })
        .collect()
}

/// Every range `lo ..= hi` (at least `min_len` points, all indices accepted by `allowed`)
/// over which the local slopes stay within `rel_tol` (relative) of their mean over that range,
/// with its relative spread, in order of `lo` then `hi`.
pub(crate) fn flat_runs(
    slopes: &[f64],
    min_len: usize,
    rel_tol: f64,
    allowed: impl Fn(usize) -> bool,
) -> Vec<(usize, usize, f64)> {
    let mut runs = Vec::new();
    for lo in 0..slopes.len() {
        let (mut s, mut smin, mut smax) = (0.0, f64::INFINITY, f64::NEG_INFINITY);
        for (hi, &v) in slopes.iter().enumerate().skip(lo) {
            if !v.is_finite() || !allowed(hi) {
                break;
            }
            s += v;
            smin = smin.min(v);
            smax = smax.max(v);
            let mean = s / (hi - lo + 1) as f64;
            let spread = (smax - mean).max(mean - smin);
            if spread > rel_tol * mean.abs() {
                break;
            }
            if hi - lo + 1 >= min_len {
                runs.push((lo, hi, spread / mean.abs()));
            }
        }
    }
    runs
}

/// The longest range `lo ..= hi` (at least `min_len` points, all indices accepted by `allowed`)
/// over which the local slopes stay within `rel_tol` (relative) of their mean over that range;
/// ties go to the range with the smaller slope spread. Returns `None` if no range qualifies.
/// O(n²) in the number of curve points (tens to hundreds), not in the data length.
pub fn flat_slope_range(
    slopes: &[f64],
    min_len: usize,
    rel_tol: f64,
    allowed: impl Fn(usize) -> bool,
) -> Option<(usize, usize)> {
    let mut best: Option<(usize, usize, f64)> = None;
    for (lo, hi, spread) in flat_runs(slopes, min_len, rel_tol, allowed) {
        let better = match best {
            None => true,
            Some((blo, bhi, bsp)) => {
                let (len, blen) = (hi - lo + 1, bhi - blo + 1);
                len > blen || (len == blen && spread < bsp)
            }
        };
        if better {
            best = Some((lo, hi, spread));
        }
    }
    best.map(|(lo, hi, _)| (lo, hi))
}

/// The maximal ranges among [`flat_runs`]: those not inside another one.
pub(crate) fn maximal_flat_runs(
    slopes: &[f64],
    min_len: usize,
    rel_tol: f64,
    allowed: impl Fn(usize) -> bool,
) -> Vec<(usize, usize)> {
    let runs = flat_runs(slopes, min_len, rel_tol, allowed);
    let inside = |a: &(usize, usize, f64), b: &(usize, usize, f64)| {
        (b.0, b.1) != (a.0, a.1) && b.0 <= a.0 && a.1 <= b.1
    };
    runs.iter()
        .filter(|a| !runs.iter().any(|b| inside(a, b)))
        .map(|&(lo, hi, _)| (lo, hi))
        .collect()
}
