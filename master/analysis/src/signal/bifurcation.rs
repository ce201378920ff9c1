//! The data of a bifurcation diagram: for each run of a parameter sweep, after the transient,
//! the values of a coordinate at its Poincaré points (seed 001 plots the displacement at the
//! centre of the string against the forcing frequency this way). Running the sweep is the
//! master's job; this takes the series it produced.

use super::poincare::{
    classify_motion, crossing_section, derivative, stroboscopic_section, Direction, Motion,
    Tolerance,
};
use super::{check_positive, check_same_len, SignalError};

/// One run of a sweep: the parameter value and the recorded series.
#[derive(Debug, Clone, Copy)]
pub struct SweepRun<'a> {
    pub parameter: f64,
    /// Time in s, increasing.
    pub t: &'a [f64],
    /// The coordinate plotted on the ordinate.
    pub x: &'a [f64],
    /// Forcing period in s, for [`Sampling::Stroboscopic`] (it often depends on the parameter).
    pub period: Option<f64>,
    /// Section variable for [`Sampling::Crossing`]; `None`: the rate of `x` (by differences).
    pub section: Option<&'a [f64]>,
}

/// Where along each run the points are taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sampling {
    /// At `(k + phase)·period` from t = 0 (the run's `period`; `phase` a fraction of it), i.e.
    /// at a fixed phase of the forcing.
    Stroboscopic { phase: f64 },
    /// Where the section variable crosses `level` in `direction`.
    Crossing { level: f64, direction: Direction },
    /// At the local maxima of `x` (refined by a parabola through three samples): the usual
    /// choice for an autonomous system.
    Maxima,
}

/// The points of one parameter value.
#[derive(Debug, Clone, PartialEq)]
pub struct BifurcationBranch {
    pub parameter: f64,
    /// Values of `x` at the Poincaré points after the transient.
    pub points: Vec<f64>,
    /// Period-n or not, from the points' clusters (tolerance relative to the range of `x`).
    pub motion: Motion,
    /// Period-n, or for a non-periodic section the 0–1 test's call (quasi-periodic or chaotic).
    pub verdict: Verdict,
}

/// What a branch's section says.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    /// n clusters visited cyclically, the cycle seen at least twice.
    Periodic(usize),
    /// Non-periodic, 0–1 test K ≤ 0.5 (a torus).
    QuasiPeriodic { k: f64 },
    /// Non-periodic, 0–1 test K > 0.5.
    Chaotic { k: f64 },
    /// Non-periodic with [`MIN_TENTATIVE_POINTS`] ≤ n < [`MIN_ZERO_ONE_POINTS`] section points:
    /// the 0–1 test's call, to be confirmed on a longer record.
    Tentative {
        chaotic: bool,
        k: f64,
        points: usize,
    },
    /// Fewer than [`MIN_TENTATIVE_POINTS`] section points and no repeating cycle: no call;
    /// `distinct` of the `points` are distinct within the tolerance.
    TooFew { points: usize, distinct: usize },
}

/// Section points the 0–1 test needs before it is trusted (N/10 = 10 lags at least).
pub const MIN_ZERO_ONE_POINTS: usize = 100;

/// Section points below which the 0–1 test is not run at all (N/10 = 3 lags, the fewest its
/// correlation of mean-square displacement with lag can use).
pub const MIN_TENTATIVE_POINTS: usize = 30;

impl Verdict {
    /// From the cluster count and, if non-periodic, the 0–1 test of the points (32 c's,
    /// seed 1: deterministic).
    pub fn of(motion: Motion, points: &[f64]) -> Verdict {
        let n = points.len();
        match motion {
            Motion::Periodic(p) => Verdict::Periodic(p),
            Motion::NonPeriodic { distinct } if n < MIN_TENTATIVE_POINTS => Verdict::TooFew {
                points: n,
                distinct,
            },
            Motion::NonPeriodic { .. } => {
                let z = crate::chaos::zero_one_test(points, 32, 1);
                if n < MIN_ZERO_ONE_POINTS {
                    Verdict::Tentative {
                        chaotic: z.chaotic(),
                        k: z.k,
                        points: n,
                    }
                } else if z.chaotic() {
                    Verdict::Chaotic { k: z.k }
                } else {
                    Verdict::QuasiPeriodic { k: z.k }
                }
            }
        }
    }
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Verdict::Periodic(n) => write!(f, "period-{n}"),
            Verdict::QuasiPeriodic { k } => write!(f, "quasi-periodic (0-1 test K = {k:.2})"),
            Verdict::Chaotic { k } => write!(f, "chaotic (0-1 test K = {k:.2})"),
            Verdict::Tentative { chaotic, k, points } => write!(
                f,
                "{} (tentative: 0-1 test K = {k:.2} on only {points} section points, < {MIN_ZERO_ONE_POINTS}; record longer to confirm)",
                if *chaotic { "chaotic?" } else { "quasi-periodic?" }
            ),
            Verdict::TooFew { points, distinct } if points == distinct && *points > 0 => write!(
                f,
                "too few points: {points} section points, all distinct (no repetition within the tolerance, so not period-{points}); n < {MIN_TENTATIVE_POINTS} for the 0-1 test"
            ),
            Verdict::TooFew { points, distinct } => write!(
                f,
                "too few points: {points} section points ({distinct} distinct, no cycle seen twice); n < {MIN_TENTATIVE_POINTS} for the 0-1 test"
            ),
        }
    }
}

/// A bifurcation diagram's data, one branch per run, in the order given.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BifurcationDiagram {
    pub branches: Vec<BifurcationBranch>,
}

impl BifurcationDiagram {
    /// All `(parameter, x)` pairs, for a scatter plot.
    pub fn scatter(&self) -> Vec<(f64, f64)> {
        self.branches
            .iter()
            .flat_map(|b| b.points.iter().map(move |&x| (b.parameter, x)))
            .collect()
    }
}

/// Options of [`bifurcation_diagram`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BifurcationOptions {
    /// Seconds discarded at the start of each run.
    pub transient: f64,
    /// Clustering tolerance for the period count, as a fraction of the range of `x`.
    pub tolerance: f64,
    /// Largest period reported as periodic.
    pub max_period: usize,
}

impl Default for BifurcationOptions {
    fn default() -> Self {
        BifurcationOptions {
            transient: 0.0,
            tolerance: 1e-3,
            max_period: 32,
        }
    }
}

/// The Poincaré points of each run, after the transient.
pub fn bifurcation_diagram(
    runs: &[SweepRun],
    sampling: Sampling,
    opts: &BifurcationOptions,
) -> Result<BifurcationDiagram, SignalError> {
    let mut branches = Vec::with_capacity(runs.len());
    for run in runs {
        check_same_len(run.t.len(), run.x.len())?;
        let Some(&t_first) = run.t.first() else {
            branches.push(BifurcationBranch {
                parameter: run.parameter,
                points: Vec::new(),
                motion: Motion::NonPeriodic { distinct: 0 },
                verdict: Verdict::TooFew {
                    points: 0,
                    distinct: 0,
                },
            });
            continue;
        };
        let t_start = t_first + opts.transient;
        let skip = run.t.partition_point(|&t| t < t_start);
        let (t, x) = (&run.t[skip..], &run.x[skip..]);
        let points = match sampling {
            Sampling::Stroboscopic { phase } => {
                let period = run.period.ok_or_else(|| {
                    SignalError::BadParameter(format!(
                        "stroboscopic sampling needs the forcing period of the run at parameter {}",
                        run.parameter
                    ))
                })?;
                check_positive("period", period)?;
                let t0 = ((t_start / period - phase).ceil() + phase) * period;
                stroboscopic_section(t, x, x, t0, period)?
                    .points
                    .into_iter()
                    .map(|p| p[0])
                    .collect()
            }
            Sampling::Crossing { level, direction } => {
                let s = match run.section {
                    Some(s) => {
                        check_same_len(run.t.len(), s.len())?;
                        s[skip..].to_vec()
                    }
                    None if t.len() >= 3 => derivative(t, x)?,
                    None => Vec::new(),
                };
                if s.is_empty() {
                    Vec::new()
                } else {
                    crossing_section(t, x, x, &s, level, direction)?
                        .points
                        .into_iter()
                        .map(|p| p[0])
                        .collect()
                }
            }
            Sampling::Maxima => local_maxima(x),
        };
        let as_2d: Vec<[f64; 2]> = points.iter().map(|&v| [v, 0.0]).collect();
        let tol = Tolerance::relative(opts.tolerance, x, &[0.0]);
        let motion = classify_motion(&as_2d, tol, opts.max_period);
        let verdict = Verdict::of(motion, &points);
        branches.push(BifurcationBranch {
            parameter: run.parameter,
            points,
            motion,
            verdict,
        });
    }
    Ok(BifurcationDiagram { branches })
}

/// Local maxima of a uniformly sampled `x`, each refined by the vertex of the parabola through it
/// and its neighbours.
pub fn local_maxima(x: &[f64]) -> Vec<f64> {
    (1..x.len().saturating_sub(1))
        .filter(|&i| x[i] > x[i - 1] && x[i] >= x[i + 1])
        .map(|i| {
            let (a, b, c) = (x[i - 1], x[i], x[i + 1]);
            let curv = a - 2.0 * b + c;
            if curv < 0.0 {
                b - (c - a) * (c - a) / (8.0 * curv)
            } else {
                b
            }
        })
        .collect()
}
