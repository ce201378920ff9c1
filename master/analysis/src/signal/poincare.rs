//! Phase portraits, Poincaré sections (stroboscopic and plane crossings, both interpolated) and
//! the count of distinct section points that tells periodic motion (period n: n points) from
//! quasi-periodic or chaotic motion (many points).

use super::{check_finite, check_positive, check_same_len, SignalError};

/// A phase portrait: a coordinate against its rate.
#[derive(Debug, Clone, PartialEq)]
pub struct PhasePortrait {
    pub x: Vec<f64>,
    pub v: Vec<f64>,
}

/// The derivative of `x` over time `t` (increasing, not necessarily uniform): at each interior
/// sample the derivative of the parabola through it and its two neighbours (the central
/// difference `(x[i+1]−x[i−1])/(2h)` for uniform steps), at the ends the one-sided three-point
/// formula. Second-order accurate throughout.
pub fn derivative(t: &[f64], x: &[f64]) -> Result<Vec<f64>, SignalError> {
    check_same_len(t.len(), x.len())?;
    let n = t.len();
    if n < 3 {
        return Err(SignalError::TooShort { needed: 3, got: n });
    }
    if let Some(i) = (1..n).find(|&i| t[i] <= t[i - 1]) {
        return Err(SignalError::BadParameter(format!(
            "time must increase strictly: t[{}] = {} ≥ t[{i}] = {}",
            i - 1,
            t[i - 1],
            t[i]
        )));
    }
    let quad = |i: usize, at: f64| -> f64 {
        let (ta, tb, tc) = (t[i], t[i + 1], t[i + 2]);
        let (xa, xb, xc) = (x[i], x[i + 1], x[i + 2]);
        xa * ((at - tb) + (at - tc)) / ((ta - tb) * (ta - tc))
            + xb * ((at - ta) + (at - tc)) / ((tb - ta) * (tb - tc))
            + xc * ((at - ta) + (at - tb)) / ((tc - ta) * (tc - tb))
    };
    Ok((0..n)
        .map(|i| match i {
            0 => quad(0, t[0]),
            i if i == n - 1 => quad(n - 3, t[n - 1]),
            i => quad(i - 1, t[i]),
        })
        .collect())
}

/// The phase portrait of `x`, with its rate `v` when the results have it (e.g. `omega` for
/// `phi`), else by [`derivative`].
pub fn phase_portrait(
    t: &[f64],
    x: &[f64],
    v: Option<&[f64]>,
) -> Result<PhasePortrait, SignalError> {
    check_same_len(t.len(), x.len())?;
    let v = match v {
        Some(v) => {
            check_same_len(x.len(), v.len())?;
            v.to_vec()
        }
        None => derivative(t, x)?,
    };
    Ok(PhasePortrait { x: x.to_vec(), v })
}

/// `x` linearly interpolated at each of `times` (`t` increasing; times outside `[t₀, t_end]`
/// are left out, so the result may be shorter).
pub fn interpolate_at(t: &[f64], x: &[f64], times: &[f64]) -> Vec<f64> {
    times
        .iter()
        .filter_map(|&tq| interpolate_one(t, x, tq))
        .collect()
}

fn interpolate_one(t: &[f64], x: &[f64], tq: f64) -> Option<f64> {
    let n = t.len();
    if n == 0 || !(tq >= t[0] && tq <= t[n - 1]) {
        return None;
    }
    // First index with t[j] > tq; the interval is [j−1, j].
    let j = t.partition_point(|&tj| tj <= tq);
    if j == n {
        return Some(x[n - 1]);
    }
    let (t0, t1) = (t[j - 1], t[j]);
    let f = (tq - t0) / (t1 - t0);
    Some(x[j - 1] + f * (x[j] - x[j - 1]))
}

/// A Poincaré section: points in the plane of two variables, with the time of each.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Section {
    pub time: Vec<f64>,
    pub points: Vec<[f64; 2]>,
}

/// Stroboscopic section: `(x, y)` interpolated at `t0 + k·period`, `k = 0, 1, …`, within the
/// series. For a forced system, `period` is the forcing period and `t0` the end of the
/// transient (choose it on the forcing's phase you want).
pub fn stroboscopic_section(
    t: &[f64],
    x: &[f64],
    y: &[f64],
    t0: f64,
    period: f64,
) -> Result<Section, SignalError> {
    check_positive("period", period)?;
    check_same_len(t.len(), x.len())?;
    check_same_len(t.len(), y.len())?;
    let mut section = Section::default();
    let Some(&t_end) = t.last() else {
        return Ok(section);
    };
    let start = t0.max(t[0]);
    let mut k = ((start - t0) / period).ceil().max(0.0) as u64;
    loop {
        let tk = t0 + k as f64 * period;
        if tk > t_end {
            break;
        }
        if let (Some(xk), Some(yk)) = (interpolate_one(t, x, tk), interpolate_one(t, y, tk)) {
            section.time.push(tk);
            section.points.push([xk, yk]);
        }
        k += 1;
    }
    Ok(section)
}

/// Which crossings of a level count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Direction {
    /// From below to above.
    #[default]
    Rising,
    /// From above to below.
    Falling,
    Both,
}

/// The crossings of `s` through `level` in `direction`, each as (index `i`, fraction `f` of the
/// way from sample `i` to `i+1`), by linear interpolation.
fn crossings(s: &[f64], level: f64, direction: Direction) -> Vec<(usize, f64)> {
    let mut out = Vec::new();
    for i in 0..s.len().saturating_sub(1) {
        let (a, b) = (s[i] - level, s[i + 1] - level);
        let rising = a < 0.0 && b >= 0.0;
        let falling = a > 0.0 && b <= 0.0;
        let take = match direction {
            Direction::Rising => rising,
            Direction::Falling => falling,
            Direction::Both => rising || falling,
        };
        if take {
            out.push((i, a / (a - b)));
        }
    }
    out
}

/// Interpolated times at which `s` crosses `level` in `direction`.
pub fn crossing_times(
    t: &[f64],
    s: &[f64],
    level: f64,
    direction: Direction,
) -> Result<Vec<f64>, SignalError> {
    check_same_len(t.len(), s.len())?;
    Ok(crossings(s, level, direction)
        .into_iter()
        .map(|(i, f)| t[i] + f * (t[i + 1] - t[i]))
        .collect())
}

/// Plane-crossing section: `(x, y)` interpolated where the section variable `s` crosses `level`
/// in `direction`. With `s = y` it is the section of the `(x, y)` plane by the line `y = level`
/// (then every point has `y = level`); with `s` a third variable it is a true Poincaré plane.
pub fn crossing_section(
    t: &[f64],
    x: &[f64],
    y: &[f64],
    s: &[f64],
    level: f64,
    direction: Direction,
) -> Result<Section, SignalError> {
    for len in [x.len(), y.len(), s.len()] {
        check_same_len(t.len(), len)?;
    }
    check_finite(s)?;
    let mut section = Section::default();
    for (i, f) in crossings(s, level, direction) {
        let lerp = |v: &[f64]| v[i] + f * (v[i + 1] - v[i]);
        section.time.push(lerp(t));
        section.points.push([lerp(x), lerp(y)]);
    }
    Ok(section)
}

/// How close two section points must be, per coordinate, to count as the same point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    pub x: f64,
    pub y: f64,
}

impl Tolerance {
    /// `fraction` of the extent of the trajectory `(x, y)` in each coordinate (the trajectory, not
    /// the section: a period-1 section has no extent of its own). `fraction = 1e-3` suits clean
    /// simulated results.
    pub fn relative(fraction: f64, x: &[f64], y: &[f64]) -> Tolerance {
        let extent = |v: &[f64]| {
            let (lo, hi) = v
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &a| {
                    (lo.min(a), hi.max(a))
                });
            if hi > lo {
                hi - lo
            } else {
                1.0
            }
        };
        Tolerance {
            x: fraction * extent(x),
            y: fraction * extent(y),
        }
    }
}

/// A group of section points within the tolerance of its first point.
#[derive(Debug, Clone, PartialEq)]
pub struct Cluster {
    /// Mean of the member points.
    pub centre: [f64; 2],
    pub count: usize,
}

/// Group the points into clusters: each point joins the first cluster whose first point is
/// within `tol` in both coordinates, else starts a new one. Returns the clusters (in order of
/// first appearance) and the cluster index of each point.
fn cluster(points: &[[f64; 2]], tol: Tolerance) -> (Vec<Cluster>, Vec<usize>) {
    let mut seeds: Vec<[f64; 2]> = Vec::new();
    let mut sums: Vec<([f64; 2], usize)> = Vec::new();
    let mut labels = Vec::with_capacity(points.len());
    for p in points {
        let found = seeds
            .iter()
            .position(|s| (p[0] - s[0]).abs() <= tol.x && (p[1] - s[1]).abs() <= tol.y);
        let c = match found {
            Some(c) => c,
            None => {
                seeds.push(*p);
                sums.push(([0.0, 0.0], 0));
                seeds.len() - 1
            }
        };
        sums[c].0[0] += p[0];
        sums[c].0[1] += p[1];
        sums[c].1 += 1;
        labels.push(c);
    }
    let clusters = sums
        .into_iter()
        .map(|(s, n)| Cluster {
            centre: [s[0] / n as f64, s[1] / n as f64],
            count: n,
        })
        .collect();
    (clusters, labels)
}

/// The distinct points of a section: clusters within `tol`. Period-n motion gives n.
pub fn distinct_points(points: &[[f64; 2]], tol: Tolerance) -> Vec<Cluster> {
    cluster(points, tol).0
}

/// The kind of motion a Poincaré section shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Motion {
    /// Period-n: n distinct points visited in a fixed cyclic order, the cycle seen at least
    /// twice (every point repeated within the tolerance).
    Periodic(usize),
    /// More than `max_period` distinct points, no cyclic order, or a cycle not yet seen twice
    /// (e.g. n points all distinct): quasi-periodic (a closed curve), chaotic (a scattered set)
    /// or too short a record to tell; `distinct` is the number of clusters.
    NonPeriodic { distinct: usize },
}

/// Classify a section: periodic with period `n ≤ max_period` when the points form `n` clusters
/// visited in a repeating cycle that is seen at least twice (2n points or more), else
/// non-periodic. N points that are all distinct show no repetition at all, so they are no
/// evidence of period N, however small N is.
pub fn classify_motion(points: &[[f64; 2]], tol: Tolerance, max_period: usize) -> Motion {
    let (clusters, labels) = cluster(points, tol);
    let n = clusters.len();
    if n == 0 {
        return Motion::NonPeriodic { distinct: 0 };
    }
    let cyclic = labels.windows(n + 1).all(|w| w[0] == w[n]);
    if n <= max_period && labels.len() >= 2 * n && cyclic {
        Motion::Periodic(n)
    } else {
        Motion::NonPeriodic { distinct: n }
    }
}
