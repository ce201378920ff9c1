//! The delay buffer: feeds an input with a past value of an output. Two kinds:
//! - fixed delay τ: y(t − τ);
//! - state-dependent delay defined by an angle: y(t*) at the **latest** past time t* at which
//!   another output a had the value a(t) − Δ (seed 000 eq 6: the depth of cut
//!   h = x1(t) − x1(t − t_n) with φ1(t) − φ1(t − t_n) = 2π/z).
//!
//! Samples are stored at accepted communication points with their rates (the FMU's
//! derivative outputs where it has them, else finite differences), and read back by cubic
//! Hermite interpolation. Memory is bounded: samples older than any lookup can reach are
//! trimmed. Before the start the history is the source held at its start value (a bit resting
//! on a flat bottom): a lookup that reaches before the first sample returns the first value.
//! When the angle history is not monotonic (stick-slip, back-rotation) the latest crossing is
//! used; a buffer keeps `reach` radians of angle below the furthest angle reached minus Δ, so
//! back-rotation deeper than that is resolved against the oldest kept sample.
//!
//! The angle kind has a second rule, [`Rule::Extremum`]: the angle is a coordinate of period Δ
//! and the delayed value is the largest (or smallest) y of **every earlier pass** at the
//! present coordinate, y(t*) over all past t* with a(t*) = a(t) − kΔ for any integer k (k = 0
//! only for passes before the present monotone run of a, so the present pass never counts),
//! and never beyond the held first value. Samples trimmed from the exact history are folded
//! into a fixed-size table over one period (`bins` cells, linear between cell centres) that
//! keeps the extremum seen at each coordinate, so memory stays bounded and nothing once reached
//! is forgotten.

use std::collections::VecDeque;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub y: f64,
    pub dy: f64,
    /// Angle and its rate (angle kind only).
    pub a: f64,
    pub da: f64,
}

/// The delayed signal over one coming communication step [t, t + h], from the buffer (a delay
/// of at least one step reaches only recorded history): its value at t and t + h and its mean
/// over the step (Simpson's rule on the buffer's interpolant, exact for its cubic Hermite
/// segments; composite about the one slope break the master makes itself, where the lookup
/// leaves the held value before the start). The representations passed to a unit:
/// - [`Window::mean`], held by a unit that cannot interpolate inputs: the step's integral of the
///   input is exact, which makes the coupling second order (the value at t is first);
/// - [`Window::quadratic`]: the quadratic from v0 to v1 with that mean, u(t + τ) = v0 + u1 τ +
///   u2 τ²/2 (for smooth signals the quadratic through the values at t, t + h/2, t + h);
/// - [`Window::linear_slope`]: the line from v0 with that mean, for units that take only
///   first-order input derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Window {
    pub v0: f64,
    pub mean: f64,
    pub v1: f64,
    pub h: f64,
}

impl Window {
    /// A signal held at `v` (the initial propagation: no history yet).
    pub fn constant(v: f64) -> Window {
        Window {
            v0: v,
            mean: v,
            v1: v,
            h: 1.0,
        }
    }

    /// First and second derivative at t of the quadratic from v0 to v1 with the window's mean.
    pub fn quadratic(&self) -> (f64, f64) {
        let c = 3.0 * (self.v0 + self.v1 - 2.0 * self.mean);
        let b = self.v1 - self.v0 - c;
        (b / self.h, 2.0 * c / (self.h * self.h))
    }

    /// Slope of the line from v0 whose mean over the step is the window's.
    pub fn linear_slope(&self) -> f64 {
        2.0 * (self.mean - self.v0) / self.h
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Fixed { tau: f64 },
    Angle { delta: f64, reach: f64, rule: Rule },
}

/// Which past passes define the delayed value of an angle delay.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Rule {
    /// y at the latest past time at which a was a(t) − Δ.
    #[default]
    Latest,
    /// The extremum of y over every earlier pass at a(t) modulo Δ (module docs); `max` picks
    /// the largest, else the smallest; `bins` cells per period hold the folded old history.
    Extremum { max: bool, bins: usize },
}

/// A maximal run of segments whose sample angles are monotone (non-strictly) in one direction.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Run {
    /// Absolute index of the run's first sample.
    start: u64,
    /// −1, 0 (no angle change yet), +1.
    dir: i8,
    /// Largest Hermite spread (4/27)(|a'0| + |a'1|)·Δt of its segments: a segment's angle stays
    /// within its end values widened by its spread. Never lowered, so always an upper bound.
    spread: f64,
}

#[derive(Clone, Debug)]
pub struct DelayBuffer {
    kind: Kind,
    samples: VecDeque<Sample>,
    first: Sample,
    a_max: f64,
    cap: usize,
    /// Samples dropped by the hard cap although a lookup might still have needed them.
    pub truncated: bool,
    /// Monotone runs of a over the kept segments, oldest first (the last is the present pass):
    /// inside a run the sample angles are sorted, so lookups bisect instead of scanning.
    runs: VecDeque<Run>,
    /// Samples dropped from the front so far (absolute index of `samples[0]`).
    popped: u64,
    /// Extremum rule: the folded old history, one cell per Δ/bins of the coordinate.
    folded: Vec<Option<f64>>,
}

/// Cubic Hermite on [0, 1] with end values p0, p1 and end slopes m0, m1 (already × h).
fn hermite(s: f64, p0: f64, m0: f64, p1: f64, m1: f64) -> (f64, f64) {
    let (s2, s3) = (s * s, s * s * s);
    let v = (2.0 * s3 - 3.0 * s2 + 1.0) * p0
        + (s3 - 2.0 * s2 + s) * m0
        + (-2.0 * s3 + 3.0 * s2) * p1
        + (s3 - s2) * m1;
    let d = (6.0 * s2 - 6.0 * s) * p0
        + (3.0 * s2 - 4.0 * s + 1.0) * m0
        + (-6.0 * s2 + 6.0 * s) * p1
        + (3.0 * s2 - 2.0 * s) * m1;
    (v, d)
}

/// Value and time derivative of the signal (y or a) between two samples at time t.
fn interpolate(s0: &Sample, s1: &Sample, t: f64, angle: bool) -> (f64, f64) {
    let h = s1.t - s0.t;
    if h <= 0.0 {
        return if angle { (s1.a, s1.da) } else { (s1.y, s1.dy) };
    }
    let x = ((t - s0.t) / h).clamp(0.0, 1.0);
    let (v, d) = if angle {
        hermite(x, s0.a, s0.da * h, s1.a, s1.da * h)
    } else {
        hermite(x, s0.y, s0.dy * h, s1.y, s1.dy * h)
    };
    (v, d / h)
}

impl DelayBuffer {
    /// Default hard cap on stored samples (bounded memory when the angle stalls for long).
    pub const CAP: usize = 1_000_000;

    pub fn new(kind: Kind, first: Sample) -> Self {
        let mut samples = VecDeque::new();
        samples.push_back(first);
        DelayBuffer {
            kind,
            samples,
            first,
            a_max: first.a,
            cap: Self::CAP,
            truncated: false,
            runs: VecDeque::new(),
            popped: 0,
            folded: match kind {
                Kind::Angle {
                    rule: Rule::Extremum { bins, .. },
                    ..
                } => vec![None; bins.max(2)],
                _ => Vec::new(),
            },
        }
    }

    pub fn with_cap(mut self, cap: usize) -> Self {
        self.cap = cap.max(2);
        self
    }

    pub fn len(&self) -> usize {
        self.samples.len()
    }

    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// Records an accepted communication point (time must increase) and trims what no lookup
    /// can reach any more.
    pub fn push(&mut self, s: Sample) {
        if let Some(last) = self.samples.back() {
            if s.t <= last.t {
                return;
            }
        }
        if let Some(last) = self.samples.back() {
            let dir = (s.a - last.a).partial_cmp(&0.0).map_or(0, |o| o as i8);
            let spread = 4.0 / 27.0 * (last.da.abs() + s.da.abs()) * (s.t - last.t);
            let start = self.popped + self.samples.len() as u64 - 1;
            match self.runs.back_mut() {
                Some(r) if dir == 0 || r.dir == 0 || r.dir == dir => {
                    if r.dir == 0 {
                        r.dir = dir;
                    }
                    r.spread = r.spread.max(spread);
                }
                _ => self.runs.push_back(Run { start, dir, spread }),
            }
        }
        self.a_max = self.a_max.max(s.a);
        self.samples.push_back(s);
        match self.kind {
            Kind::Fixed { tau } => {
                while self.samples.len() > 2 && self.samples[1].t <= s.t - tau {
                    self.samples.pop_front();
                }
            }
            Kind::Angle { delta, reach, .. } => {
                let floor = self.a_max - delta - reach;
                while self.samples.len() > 2
                    && self.samples[0].a < floor
                    && self.samples[1].a < floor
                {
                    self.drop_front();
                }
            }
        }
        if self.samples.len() > self.cap {
            self.drop_front();
            self.truncated = true;
        }
    }

    /// Drops the oldest sample; with the extremum rule its segment is folded first.
    fn drop_front(&mut self) {
        if let (
            Kind::Angle {
                delta,
                rule: Rule::Extremum { max, .. },
                ..
            },
            Some(s0),
            Some(s1),
        ) = (self.kind, self.samples.front(), self.samples.get(1))
        {
            let (s0, s1) = (*s0, *s1);
            self.fold(&s0, &s1, delta, max);
        }
        self.samples.pop_front();
        self.popped += 1;
        while self.runs.len() > 1 && self.runs[1].start <= self.popped {
            self.runs.pop_front();
        }
    }

    /// Segment range [first, end) of run `r` among the kept samples.
    fn run_segments(&self, r: usize) -> (usize, usize) {
        let last = self.samples.len() - 1;
        let first = self.runs[r].start.saturating_sub(self.popped) as usize;
        let end = self
            .runs
            .get(r + 1)
            .map_or(last, |n| (n.start - self.popped) as usize);
        (first.min(last), end.min(last))
    }

    /// Segments [lo, hi) of run `r` whose Hermite angle may take `target`: those whose end
    /// values come within the run's spread of it (sorted inside the run, so by bisection).
    fn candidates(&self, r: usize, target: f64) -> (usize, usize) {
        let (first, end) = self.run_segments(r);
        if first >= end {
            return (first, first);
        }
        let run = &self.runs[r];
        let sgn = if run.dir < 0 { -1.0 } else { 1.0 };
        let eps = 1e-12 * (1.0 + target.abs());
        let key = |j: usize| sgn * self.samples[j].a;
        let lo_v = sgn * target - run.spread - eps;
        let hi_v = sgn * target + run.spread + eps;
        let lo = partition(first + 1, end + 1, |j| key(j) < lo_v) - 1;
        let hi = partition(first, end, |j| key(j) <= hi_v);
        (lo, hi.max(lo))
    }

    /// Folds the segment s0 → s1 into the table: every cell centre (j + ½)·Δ/bins crossed by
    /// a (the chord, linear in a) takes y interpolated linearly in a, if more extreme. At most
    /// 4 periods of a jump are folded (a table over one period holds no more).
    fn fold(&mut self, s0: &Sample, s1: &Sample, delta: f64, max: bool) {
        let da = s1.a - s0.a;
        if da == 0.0 || !da.is_finite() {
            return;
        }
        let n = self.folded.len() as i64;
        let w = delta / n as f64;
        let (lo, hi) = (s0.a.min(s1.a), s0.a.max(s1.a));
        let j_first = (lo / w - 0.5).ceil() as i64;
        let j_last = (hi / w - 0.5).ceil() as i64 - 1;
        let j_first = j_first.max(j_last - 4 * n + 1);
        for j in j_first..=j_last {
            let u = (j as f64 + 0.5) * w;
            let y = s0.y + (u - s0.a) / da * (s1.y - s0.y);
            let cell = &mut self.folded[j.rem_euclid(n) as usize];
            *cell = Some(match *cell {
                Some(c) if max => c.max(y),
                Some(c) => c.min(y),
                None => y,
            });
        }
    }

    /// The folded table at coordinate a (any unwrapped value), linear between cell centres.
    fn folded_at(&self, a: f64, delta: f64) -> Option<f64> {
        let n = self.folded.len() as i64;
        if n == 0 {
            return None;
        }
        let y = a / (delta / n as f64) - 0.5;
        let j0 = y.floor();
        let f = y - j0;
        let j0 = j0 as i64;
        let v0 = self.folded[j0.rem_euclid(n) as usize];
        let v1 = self.folded[(j0 + 1).rem_euclid(n) as usize];
        match (v0, v1) {
            (Some(a), Some(b)) => Some(a + f * (b - a)),
            (Some(a), None) | (None, Some(a)) => Some(a),
            (None, None) => None,
        }
    }

    /// The delayed value and its time derivative for the present state `now` (its t, and for the
    /// angle kind its a and da).
    pub fn value(&self, now: &Sample) -> (f64, f64) {
        match self.kind {
            Kind::Fixed { tau } => self.at_time(now.t - tau),
            Kind::Angle {
                delta,
                rule: Rule::Latest,
                ..
            } => self.at_angle(now.a - delta, now.da),
            Kind::Angle {
                delta,
                rule: Rule::Extremum { max, .. },
                ..
            } => self.extremum(now.a, now.da, delta, max),
        }
    }

    /// The delayed signal over the step [now.t, now.t + h] ([`Window`]). The present angle is
    /// extrapolated over the step by its Taylor polynomial, a + a'·τ + a''·τ²/2 with the
    /// source's rate a' and the curvature `dda` (the caller's estimate; error O(h³) in the
    /// angle with an O(h) estimate); a fixed delay needs neither.
    pub fn window(&self, now: &Sample, dda: f64, h: f64) -> Window {
        let at = |dt: f64| {
            let s = Sample {
                t: now.t + dt,
                a: now.a + now.da * dt + 0.5 * dda * dt * dt,
                da: now.da + dda * dt,
                ..*now
            };
            self.value(&s).0
        };
        let simpson = |a: f64, va: f64, b: f64, vb: f64| (va + 4.0 * at(0.5 * (a + b)) + vb) / 6.0;
        let (v0, v1) = (at(0.0), at(h));
        let mean = match self.leaves_start(now, dda, h) {
            Some(k) => {
                let vk = at(k);
                (k * simpson(0.0, v0, k, vk) + (h - k) * simpson(k, vk, h, v1)) / h
            }
            None => simpson(0.0, v0, h, v1),
        };
        Window { v0, mean, v1, h }
    }

    /// Where inside (0, h) after now.t the lookup leaves the held first value (a slope break
    /// of the delayed signal): the fixed delay's t − τ passing the first sample, or the latest
    /// rule's extrapolated a − Δ passing the first angle while the first sample is kept.
    fn leaves_start(&self, now: &Sample, dda: f64, h: f64) -> Option<f64> {
        if self.samples[0].t != self.first.t {
            return None;
        }
        let k = match self.kind {
            Kind::Fixed { tau } => self.first.t + tau - now.t,
            Kind::Angle {
                delta,
                rule: Rule::Latest,
                ..
            } => {
                // a(τ) − Δ − a_first = 0 by Newton from the linear estimate.
                let g = now.a - delta - self.first.a;
                if g >= 0.0 || now.da <= 0.0 {
                    return None;
                }
                let mut k = -g / now.da;
                for _ in 0..4 {
                    let d = now.da + dda * k;
                    if d <= 0.0 {
                        return None;
                    }
                    k -= (g + now.da * k + 0.5 * dda * k * k) / d;
                }
                k
            }
            Kind::Angle { .. } => return None,
        };
        (k > 1e-9 * h && k < h * (1.0 - 1e-9)).then_some(k)
    }

    /// The extremum of y over every earlier pass at coordinate `a` modulo Δ (module docs),
    /// with its slope: the winning crossing's dy·da_now/da, 0 for the held first value and the
    /// folded table. Each segment is solved only for the images a − kΔ its Hermite angle can
    /// reach (the end values widened by (4/27)(|m0| + |m1|), an exact bound).
    fn extremum(&self, a: f64, da_now: f64, delta: f64, max: bool) -> (f64, f64) {
        let better = |y: f64, best: f64| if max { y > best } else { y < best };
        let mut best = (self.first.y, 0.0);
        if let Some(y) = self.folded_at(a, delta) {
            if better(y, best.0) {
                best = (y, 0.0);
            }
        }
        let last_run = self.runs.len().saturating_sub(1);
        for r in 0..self.runs.len() {
            let (first, end) = self.run_segments(r);
            if first >= end {
                continue;
            }
            let sp = self.runs[r].spread;
            let (a0, a1) = (self.samples[first].a, self.samples[end].a);
            let eps = 1e-12 * (1.0 + a.abs());
            let lo = a0.min(a1) - sp - eps;
            let hi = a0.max(a1) + sp + eps;
            let k_min = ((a - hi) / delta).ceil() as i64;
            let k_max = ((a - lo) / delta).floor() as i64;
            // A run spanning more than 64 periods holds a jump: its 64 nearest only.
            for k in k_min.max(k_max - 64)..=k_max {
                if k == 0 && r == last_run {
                    continue;
                }
                let target = a - k as f64 * delta;
                let (i0, i1) = self.candidates(r, target);
                for i in i0..i1 {
                    let (s0, s1) = (&self.samples[i], &self.samples[i + 1]);
                    let spread = 4.0 / 27.0 * (s0.da.abs() + s1.da.abs()) * (s1.t - s0.t);
                    if target < s0.a.min(s1.a) - spread - eps
                        || target > s0.a.max(s1.a) + spread + eps
                    {
                        continue;
                    }
                    for t in roots(s0, s1, target) {
                        let (y, slope) = at_crossing(s0, s1, t, da_now);
                        if better(y, best.0) {
                            best = (y, slope);
                        }
                    }
                }
            }
        }
        best
    }

    fn at_time(&self, t: f64) -> (f64, f64) {
        if t <= self.samples[0].t {
            // Before the history (or the start): the source held at its first value.
            return (self.samples[0].y, 0.0);
        }
        let n = self.samples.len();
        let last = &self.samples[n - 1];
        if t >= last.t {
            return (last.y, last.dy);
        }
        // First sample with time > t; the segment is [i − 1, i].
        let i = self.samples.partition_point(|s| s.t <= t);
        interpolate(&self.samples[i - 1], &self.samples[i], t, false)
    }

    /// Latest crossing of angle `target`, searched from the newest segment back.
    fn at_angle(&self, target: f64, da_now: f64) -> (f64, f64) {
        let n = self.samples.len();
        for i in (1..n).rev() {
            let (s0, s1) = (&self.samples[i - 1], &self.samples[i]);
            // The Hermite angle stays within its end values widened by (4/27)(|m0| + |m1|): skip
            // the root search on segments that cannot reach the target (most of them).
            let spread = 4.0 / 27.0 * (s0.da.abs() + s1.da.abs()) * (s1.t - s0.t);
            let eps = 1e-12 * (1.0 + target.abs());
            if target < s0.a.min(s1.a) - spread - eps || target > s0.a.max(s1.a) + spread + eps {
                continue;
            }
            if let Some(t) = latest_root(s0, s1, target) {
                return at_crossing(s0, s1, t, da_now);
            }
        }
        // No crossing in the kept history: the angle has not yet come round one Δ since the
        // start (flat initial bottom), or it reaches back beyond what was kept.
        let first = if self.samples[0].t == self.first.t {
            &self.first
        } else {
            &self.samples[0]
        };
        (first.y, 0.0)
    }
}

#[cfg(test)]
impl DelayBuffer {
    /// `extremum` by a plain scan of every segment (no run index): the tests' check that the
    /// index skips no crossing.
    fn extremum_brute(&self, a: f64, da_now: f64, delta: f64, max: bool) -> (f64, f64) {
        let better = |y: f64, best: f64| if max { y > best } else { y < best };
        let mut best = (self.first.y, 0.0);
        if let Some(y) = self.folded_at(a, delta) {
            if better(y, best.0) {
                best = (y, 0.0);
            }
        }
        let present = self.runs.back().map_or(u64::MAX, |r| r.start);
        for i in 1..self.samples.len() {
            let (s0, s1) = (&self.samples[i - 1], &self.samples[i]);
            let in_present = self.popped + (i as u64 - 1) >= present;
            for k in -20i64..=20 {
                if k == 0 && in_present {
                    continue;
                }
                for t in roots(s0, s1, a - k as f64 * delta) {
                    let (y, slope) = at_crossing(s0, s1, t, da_now);
                    if better(y, best.0) {
                        best = (y, slope);
                    }
                }
            }
        }
        best
    }
}

/// The first j in [lo, hi) with `pred(j)` false, given `pred` true then false over the range.
fn partition(mut lo: usize, mut hi: usize, pred: impl Fn(usize) -> bool) -> usize {
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if pred(mid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The delayed value at the crossing time t* in segment (s0, s1), and its rate in present
/// time: d/dt y(t*(t)) with a(t*) = a(t) − Δ, so dt*/dt = a'(t)/a'(t*).
fn at_crossing(s0: &Sample, s1: &Sample, t: f64, da_now: f64) -> (f64, f64) {
    let (y, dy) = interpolate(s0, s1, t, false);
    let (_, da) = interpolate(s0, s1, t, true);
    let slope = if da.abs() > 1e-12 {
        dy * da_now / da
    } else {
        0.0
    };
    (y, slope)
}

/// Every time in [s0.t, s1.t] at which the Hermite angle equals `target`, ascending. The cubic
/// is split at its stationary points into monotone pieces and each piece holding a sign change
/// is bisected to machine precision, so no crossing is missed (two crossings close together
/// included).
fn roots(s0: &Sample, s1: &Sample, target: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let h = s1.t - s0.t;
    if h <= 0.0 {
        return out;
    }
    // a(s) = c0 + c1 s + c2 s² + c3 s³ on s ∈ [0, 1].
    let (p0, m0, p1, m1) = (s0.a, s0.da * h, s1.a, s1.da * h);
    let c = [
        p0 - target,
        m0,
        -3.0 * p0 - 2.0 * m0 + 3.0 * p1 - m1,
        2.0 * p0 + m0 - 2.0 * p1 + m1,
    ];
    // At the segment ends the samples' own angles, not the rounded cubic: consecutive
    // segments then agree on the sign at their shared sample, so a target equal to a sample's
    // angle up to rounding is found in one of them (the polynomial's ±1 ulp at s = 1 could
    // leave the crossing between the two).
    let f = |s: f64| {
        if s == 0.0 {
            p0 - target
        } else if s == 1.0 {
            p1 - target
        } else {
            c[0] + s * (c[1] + s * (c[2] + s * c[3]))
        }
    };
    // Stationary points: 3 c3 s² + 2 c2 s + c1 = 0.
    let mut knots = vec![0.0];
    let (qa, qb, qc) = (3.0 * c[3], 2.0 * c[2], c[1]);
    let scale = qa.abs().max(qb.abs()).max(qc.abs());
    let mut keep = |s: f64| {
        if s > 0.0 && s < 1.0 {
            knots.push(s);
        }
    };
    if scale > 0.0 {
        if qa.abs() <= 1e-14 * scale {
            if qb != 0.0 {
                keep(-qc / qb);
            }
        } else {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let q = -0.5 * (qb + qb.signum() * disc.sqrt());
                if q != 0.0 {
                    keep(q / qa);
                    keep(qc / q);
                }
            }
        }
    }
    knots.push(1.0);
    knots.sort_by(f64::total_cmp);
    for w in knots.windows(2) {
        let (mut a, mut b) = (w[0], w[1]);
        let (fa, fb) = (f(a), f(b));
        if fa == 0.0 && out.last().is_none_or(|&l: &f64| l < a) {
            out.push(a);
        }
        if fa * fb < 0.0 {
            let rising = fb > 0.0;
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if (f(m) > 0.0) == rising {
                    b = m;
                } else {
                    a = m;
                }
            }
            out.push(0.5 * (a + b));
        }
    }
    if f(1.0) == 0.0 && out.last().is_none_or(|&l| l < 1.0) {
        out.push(1.0);
    }
    out.into_iter().map(|s| s0.t + s * h).collect()
}

/// The latest time in [s0.t, s1.t] at which the Hermite angle equals `target`, if any: the
/// last of [`roots`], which splits the cubic at its extrema (a scan of sub-intervals misses two
/// crossings inside one of them).
fn latest_root(s0: &Sample, s1: &Sample, target: f64) -> Option<f64> {
    roots(s0, s1, target).last().copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64, y: f64, dy: f64, a: f64, da: f64) -> Sample {
        Sample { t, y, dy, a, da }
    }

    #[test]
    fn hermite_reproduces_cubics_exactly() {
        // y = t³ − 2t, sampled with exact slopes, is reproduced everywhere.
        let y = |t: f64| t * t * t - 2.0 * t;
        let dy = |t: f64| 3.0 * t * t - 2.0;
        let mut b = DelayBuffer::new(
            Kind::Fixed { tau: 100.0 },
            sample(0.0, y(0.0), dy(0.0), 0.0, 0.0),
        );
        for k in 1..=10 {
            let t = k as f64 * 0.3;
            b.push(sample(t, y(t), dy(t), 0.0, 0.0));
        }
        for t in [0.05, 0.7, 1.234, 2.9] {
            let (v, d) = b.at_time(t);
            assert!(
                (v - y(t)).abs() < 1e-13 && (d - dy(t)).abs() < 1e-12,
                "{t}: {v} {d}"
            );
        }
    }

    #[test]
    fn fixed_delay_trims_to_what_it_can_reach() {
        let mut b = DelayBuffer::new(Kind::Fixed { tau: 0.5 }, sample(0.0, 0.0, 1.0, 0.0, 0.0));
        for k in 1..=100_000 {
            let t = k as f64 * 1e-3;
            b.push(sample(t, t, 1.0, 0.0, 0.0));
        }
        assert!(b.len() <= 502, "{}", b.len());
        let (v, _) = b.value(&sample(100.0, 0.0, 0.0, 0.0, 0.0));
        assert!((v - 99.5).abs() < 1e-12);
        // Before the start: the first value, held.
        let c = DelayBuffer::new(Kind::Fixed { tau: 2.0 }, sample(0.0, 7.0, 1.0, 0.0, 0.0));
        assert_eq!(c.value(&sample(1.0, 0.0, 0.0, 0.0, 0.0)), (7.0, 0.0));
    }

    #[test]
    fn constant_feed_and_speed_give_the_analytic_depth_of_cut() {
        // x = v t, φ = ω t: x(t*) with φ(t*) = φ(t) − Δ is x(t) − v Δ/ω.
        let (v, w, delta) = (1e-3, 10.0, std::f64::consts::TAU / 4.0);
        let mut b = DelayBuffer::new(
            Kind::Angle {
                delta,
                reach: delta,

                rule: Rule::Latest,
            },
            sample(0.0, 0.0, v, 0.0, w),
        );
        for k in 1..=2000 {
            let t = k as f64 * 1e-3;
            b.push(sample(t, v * t, v, w * t, w));
        }
        let now = sample(2.0, 2.0 * v, v, 20.0, w);
        let (x, slope) = b.value(&now);
        assert!((x - (2.0 * v - v * delta / w)).abs() < 1e-15, "{x}");
        assert!((slope - v).abs() < 1e-12, "{slope}");
        // Bounded: only about one Δ + reach of angle is kept.
        assert!(b.len() < 400, "{}", b.len());
        // Before one passage: the flat initial bottom at x(0).
        let mut c = DelayBuffer::new(
            Kind::Angle {
                delta,
                reach: delta,

                rule: Rule::Latest,
            },
            sample(0.0, 0.3, v, 0.0, w),
        );
        for k in 1..=50 {
            let t = k as f64 * 1e-3;
            c.push(sample(t, 0.3 + v * t, v, w * t, w));
        }
        assert_eq!(c.value(&sample(0.05, 0.3 + 0.05 * v, v, 0.5, w)).0, 0.3);
    }

    #[test]
    fn back_rotation_takes_the_latest_crossing() {
        // φ rises to 3, falls back to 1, rises again to 2.5; x = t (a time stamp).
        let phi = |t: f64| {
            if t < 3.0 {
                t
            } else if t < 5.0 {
                3.0 - (t - 3.0)
            } else {
                1.0 + (t - 5.0)
            }
        };
        let dphi = |t: f64| {
            if t < 3.0 {
                1.0
            } else if t < 5.0 {
                -1.0
            } else {
                1.0
            }
        };
        let run_to = |end: f64| {
            let mut b = DelayBuffer::new(
                Kind::Angle {
                    delta: 0.5,
                    reach: 5.0,

                    rule: Rule::Latest,
                },
                sample(0.0, 0.0, 1.0, 0.0, 1.0),
            );
            let mut k = 0;
            while (k as f64) * 0.01 < end - 1e-9 {
                k += 1;
                let t = k as f64 * 0.01;
                b.push(sample(t, t, 1.0, phi(t), dphi(t)));
            }
            b
        };
        // Rotating back at t = 4.5 (φ = 1.5): the angle 1.0 was last passed at t = 1 (rising);
        // the falling branch has not reached it yet.
        let (x, _) = run_to(4.5).value(&sample(4.5, 4.5, 1.0, 1.5, -1.0));
        assert!((x - 1.0).abs() < 1e-9, "{x}");
        // At t = 6.5 (φ = 2.5) the angle 2.0 was passed at t = 2 (rising), t = 4 (falling) and
        // t = 6 (rising again): the latest, t = 6, is the trace ahead of the cutter.
        let (x, _) = run_to(6.5).value(&sample(6.5, 6.5, 1.0, 2.5, 1.0));
        assert!((x - 6.0).abs() < 1e-9, "{x}");
    }

    #[test]
    fn a_stalled_angle_is_bounded_by_the_cap() {
        let mut b = DelayBuffer::new(
            Kind::Angle {
                delta: 1.0,
                reach: 1.0,

                rule: Rule::Latest,
            },
            sample(0.0, 0.0, 0.0, 0.0, 0.0),
        )
        .with_cap(1000);
        for k in 1..=10_000 {
            b.push(sample(k as f64, 0.0, 0.0, 5.0, 0.0));
        }
        assert!(b.len() <= 1000 && b.truncated);
    }

    fn extremum(delta: f64, reach: f64) -> Kind {
        Kind::Angle {
            delta,
            reach,
            rule: Rule::Extremum {
                max: true,
                bins: 512,
            },
        }
    }

    #[test]
    fn extremum_equals_latest_for_a_monotone_source_and_stays_bounded() {
        // x = v t, φ = ω t: x increases, so the largest earlier pass is the latest one,
        // x(t) − v Δ/ω, for 1e5 samples; memory stays at about Δ + reach of angle.
        let (v, w, delta) = (1e-3, 10.0, std::f64::consts::TAU / 4.0);
        let mut b = DelayBuffer::new(extremum(delta, delta), sample(0.0, 0.0, v, 0.0, w));
        for k in 1..=100_000 {
            let t = k as f64 * 1e-3;
            b.push(sample(t, v * t, v, w * t, w));
            assert!(b.len() < 400, "{}", b.len());
        }
        let t = 100.0;
        let (x, slope) = b.value(&sample(t, v * t, v, w * t, w));
        // Hermite is exact on the line; rounding of x ~ 0.1 m: 1e-15.
        assert!((x - (v * t - v * delta / w)).abs() < 1e-15, "{x}");
        assert!((slope - v).abs() < 1e-12, "{slope}");
    }

    #[test]
    fn extremum_keeps_the_deepest_pass_through_a_bounce() {
        // One period Δ takes tp = Δ/ω. y rises by 2 over the first period, falls to 0.2 within
        // a quarter period, hovers, then rises at 1 per period from 2 tp.
        let (w, delta) = (10.0, std::f64::consts::TAU / 4.0);
        let tp = delta / w;
        let y = move |t: f64| {
            if t <= tp {
                2.0 * t / tp
            } else if t <= 1.25 * tp {
                2.0 - 1.8 * (t - tp) / (0.25 * tp)
            } else if t <= 2.0 * tp {
                0.2
            } else {
                0.2 + (t - 2.0 * tp) / tp
            }
        };
        let dy = move |t: f64| {
            if t <= tp {
                2.0 / tp
            } else if t <= 1.25 * tp {
                -1.8 / (0.25 * tp)
            } else if t <= 2.0 * tp {
                0.0
            } else {
                1.0 / tp
            }
        };
        let dt = tp / 100.0; // the kinks fall on samples
        let mut b = DelayBuffer::new(extremum(delta, delta), sample(0.0, 0.0, dy(0.0), 0.0, w));
        let mut l = DelayBuffer::new(
            Kind::Angle {
                delta,
                reach: delta,
                rule: Rule::Latest,
            },
            sample(0.0, 0.0, dy(0.0), 0.0, w),
        );
        for k in 1..=250 {
            let t = k as f64 * dt;
            b.push(sample(t, y(t), dy(t), w * t, w));
            l.push(sample(t, y(t), dy(t), w * t, w));
        }
        let t = 2.5 * tp;
        let now = sample(t, y(t), dy(t), w * t, w);
        // Latest: one period back the source hovered at 0.2. Extremum: two periods back it
        // reached 1.0 at this coordinate (the crossings are ≥ 25 samples from the kinks, so
        // Hermite is exact up to rounding: 1e-12).
        assert!((l.value(&now).0 - 0.2).abs() < 1e-12);
        let (x, _) = b.value(&now);
        assert!((x - y(t - 2.0 * tp)).abs() < 1e-12, "{x}");
    }

    #[test]
    fn extremum_counts_earlier_passes_of_the_same_angle_not_the_present_one() {
        // φ rises to 3, falls back to 1, rises again; y = t (a time stamp), Δ = 10 (no other
        // image in range): only the k = 0 passes matter.
        let phi = |t: f64| {
            if t < 3.0 {
                t
            } else if t < 5.0 {
                6.0 - t
            } else {
                t - 4.0
            }
        };
        let dphi = |t: f64| if (3.0..5.0).contains(&t) { -1.0 } else { 1.0 };
        let run_to = |end: f64| {
            let mut b = DelayBuffer::new(extremum(10.0, 10.0), sample(0.0, 0.0, 1.0, 0.0, 1.0));
            let mut k = 0;
            while (k as f64) * 0.01 < end - 1e-9 {
                k += 1;
                let t = k as f64 * 0.01;
                b.push(sample(t, t, 1.0, phi(t), dphi(t)));
            }
            b
        };
        // Forward, first pass at t = 2.5: no earlier pass at φ = 2.5, the held first value.
        assert_eq!(run_to(2.5).value(&sample(2.5, 2.5, 1.0, 2.5, 1.0)).0, 0.0);
        // Back-rotating at t = 4.5 (φ = 1.5): the forward pass at t = 1.5 counts, the present
        // backward pass does not.
        let (x, _) = run_to(4.5).value(&sample(4.5, 4.5, 1.0, 1.5, -1.0));
        assert!((x - 1.5).abs() < 1e-9, "{x}");
        // Forward again at t = 6 (φ = 2): passes at t = 2 and 4; the largest y is 4.
        let (x, _) = run_to(6.0).value(&sample(6.0, 6.0, 1.0, 2.0, 1.0));
        assert!((x - 4.0).abs() < 1e-9, "{x}");
    }

    #[test]
    fn roots_finds_two_close_crossings() {
        // a(t) = (t − 0.5)² on [0, 1] from exact values and slopes: a = 0.01 at t = 0.4, 0.6,
        // both inside one sixth of the segment (a sub-interval scan sees no sign change).
        let s0 = sample(0.0, 0.0, 0.0, 0.25, -1.0);
        let s1 = sample(1.0, 0.0, 0.0, 0.25, 1.0);
        let r = roots(&s0, &s1, 0.01);
        assert_eq!(r.len(), 2, "{r:?}");
        assert!(
            (r[0] - 0.4).abs() < 1e-12 && (r[1] - 0.6).abs() < 1e-12,
            "{r:?}"
        );
        // The latest crossing is the second one (a scan of six sub-intervals found none).
        let latest = latest_root(&s0, &s1, 0.01).unwrap();
        assert!((latest - 0.6).abs() < 1e-12, "{latest}");
        assert_eq!(
            latest_root(&s0, &s1, -0.01),
            None,
            "below the minimum: no crossing"
        );
    }

    #[test]
    fn a_target_on_a_sample_angle_is_found() {
        // a = 2π t sampled every 10 ms, y = 1 − t: targets a(t + 1) − 2π land on sample
        // angles up to rounding; each must find its crossing (the cubic's value at the
        // segment end, off by an ulp, once left it between two segments: the held first value
        // came back).
        let w = std::f64::consts::TAU;
        let kind = Kind::Angle {
            delta: w,
            reach: w,
            rule: Rule::Latest,
        };
        let at = |t: f64| sample(t, 1.0 - t, -1.0, w * t, w);
        let mut b = DelayBuffer::new(kind, at(0.0));
        for k in 1..=200 {
            b.push(at(k as f64 * 0.01));
        }
        for k in 1..=100 {
            let t = 1.0 + k as f64 * 0.01;
            let (y, _) = b.value(&sample(t, 0.0, 0.0, w * t, w));
            assert!((y - (2.0 - t)).abs() < 1e-12, "t = {t}: {y}");
        }
    }

    #[test]
    fn extremum_folds_old_history_and_the_cap_bounds_a_stall() {
        // Turning at ω for 1 s, then stalled for 1e4 samples: the cap drops the exact history,
        // the folded table still holds the passes (y = 2 + sin of the angle, linear in the
        // angle between cell centres to 1e-4 at 512 cells of Δ/512).
        let (w, delta) = (10.0, 1.0);
        let yf = |a: f64| 2.0 + (std::f64::consts::TAU * a / delta).sin() * 1e-3;
        let mut b = DelayBuffer::new(extremum(delta, delta), sample(0.0, yf(0.0), 0.0, 0.0, w))
            .with_cap(100);
        for k in 1..=1000 {
            let t = k as f64 * 1e-3;
            let a = w * t;
            b.push(sample(t, yf(a), 0.0, a, w));
        }
        for k in 1..=10_000 {
            let t = 1.0 + k as f64 * 1e-3;
            b.push(sample(t, 0.0, 0.0, w, 0.0));
            assert!(b.len() <= 100);
        }
        assert!(b.truncated);
        let (x, _) = b.value(&sample(12.0, 0.0, 0.0, w + 0.3, 0.0));
        assert!((x - yf(0.3)).abs() < 1e-6, "{x} vs {}", yf(0.3));
    }

    #[test]
    fn run_index_equals_a_full_scan() {
        // Stick-slip with reversals (speed 6 ± 9 rad/s at 1.5 Hz) and a bouncing source: the
        // indexed extremum equals a scan of every segment bit for bit.
        let delta = std::f64::consts::FRAC_PI_2;
        let m = |t: f64| {
            let w = std::f64::consts::TAU * 1.5;
            let c = std::f64::consts::TAU * 19.0;
            (
                6.0 * t + 9.0 / w * (w * t).sin(),
                6.0 + 9.0 * (w * t).cos(),
                1e-3 * t + 3e-4 * (c * t).sin(),
                1e-3 + 3e-4 * c * (c * t).cos(),
            )
        };
        let at = |t: f64| {
            let (a, da, y, dy) = m(t);
            sample(t, y, dy, a, da)
        };
        let mut b = DelayBuffer::new(extremum(delta, delta), at(0.0));
        let mut checked = 0;
        for k in 1..=6000 {
            let t = k as f64 * 7e-4;
            b.push(at(t));
            if k % 7 == 0 {
                let now = at(t + 2e-4);
                for da in [0.0, 0.4, -0.9] {
                    let probe = now.a + da;
                    assert_eq!(
                        b.extremum(probe, now.da, delta, true),
                        b.extremum_brute(probe, now.da, delta, true),
                        "t = {t}"
                    );
                    checked += 1;
                }
            }
        }
        assert!(checked > 2000);
    }
}
