//! The bit's own bottom-hole profile: the history of accepted samples (t, φ1, x1, φ̇1, ẋ1) that
//! turns eq 6, h(t) = x1(t) − x1(t − t_n), into a lookup.
//!
//! * Recent history is kept exactly, as samples joined by cubic Hermite segments (values and
//!   stored velocities), so a lookup is 4th-order accurate in the sample spacing.
//! * Older history is folded into a fixed-size surface over the angle modulo one cutter pitch
//!   2π/z (`bins` cells, linear in φ within a segment): the latest and the deepest x1 seen at
//!   each angle. All cutters are identical and evenly spaced, so a cutter at angle θ meets the
//!   rock left at every earlier angle θ − k·2π/z.
//! * Initial history: before the first sample the bottom is flat at the first sample's x1
//!   (the rock surface at t0), so h = x1 − x1(t0) until one cutter passage has happened.
//!
//! Memory is bounded: a sample is dropped once the samples after it still cover one pitch
//! plus `back_reach` of angle below the current angle (and `t_delay` of time, for the fixed
//! delay), and in any case when more than `max_samples` are stored (long sticking).

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use crate::hermite::Cubic;
use crate::params::{DelaySource, DepthRule, Params};

/// One accepted point of the bit's motion.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// φ1, bit angle, rad (unwrapped).
    pub phi: f64,
    /// x1, bit axial position, m (positive into the rock).
    pub x: f64,
    /// φ̇1, bit angular speed, rad/s.
    pub omega: f64,
    /// ẋ1, bit axial speed, m/s.
    pub v: f64,
}

/// What the memory must be able to answer, taken from [`Params`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MemoryConfig {
    /// 2π/z, rad.
    pub pitch: f64,
    /// Angle kept exactly beyond one pitch, rad.
    pub back_reach: f64,
    /// Fixed delay to keep, s.
    pub t_delay: f64,
    /// Keep one pitch + back_reach of angle (state-dependent delay).
    pub keep_angle: bool,
    /// Keep t_delay of time (fixed delay).
    pub keep_time: bool,
    /// Hard cap on stored samples.
    pub max_samples: usize,
    /// Cells of the long-term surface per pitch.
    pub bins: usize,
}

impl MemoryConfig {
    pub fn from_params(p: &Params) -> Self {
        Self {
            pitch: p.pitch(),
            back_reach: p.back_reach,
            t_delay: p.t_delay,
            keep_angle: p.delay_source == DelaySource::ProfileAngle,
            keep_time: p.delay_source == DelaySource::FixedDelay,
            max_samples: p.max_samples.max(16),
            bins: p.profile_bins.max(2),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Entry {
    s: Sample,
    seq: u64,
}

/// A maximal run of segments whose sample angles are monotone (non-strictly) in one direction.
/// It indexes the history for lookups: inside a run the sample angles are sorted, so the
/// segments that can hold an angle are found by bisection.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Run {
    /// Sequence number of the run's first sample (its first segment starts there).
    start: u64,
    /// −1, 0 (no angle change yet), +1.
    dir: i8,
    /// Largest Hermite spread (4/27)(|ω0| + |ω1|)·Δt of the run's segments, rad: a segment's
    /// φ1 stays within its end values widened by its spread (see `may_reach`). Never lowered
    /// when the run loses old segments, so it stays an upper bound.
    spread: f64,
}

/// Bottom-hole profile memory. `Clone` + serde so FMU state get/set round-trips it exactly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProfileMemory {
    cfg: MemoryConfig,
    ring: VecDeque<Entry>,
    /// Monotone queue (increasing φ) of (seq, φ): the minimum φ of the ring in O(1).
    min_phi: VecDeque<(u64, f64)>,
    next_seq: u64,
    /// Monotone runs of φ covering the ring's segments, oldest first; the last is the
    /// current passage.
    runs: VecDeque<Run>,
    initial: Sample,
    phi_lo_ever: f64,
    phi_hi_ever: f64,
    latest_bins: Vec<Option<f64>>,
    deep_bins: Vec<Option<f64>>,
    truncated: bool,
}

impl ProfileMemory {
    /// Memory for the parameters `p`, starting at the initial bit state `initial`.
    pub fn new(p: &Params, initial: Sample) -> Self {
        Self::with_config(MemoryConfig::from_params(p), initial)
    }

    pub fn with_config(cfg: MemoryConfig, initial: Sample) -> Self {
        let bins = cfg.bins;
        let mut m = Self {
            cfg,
            ring: VecDeque::new(),
            min_phi: VecDeque::new(),
            next_seq: 0,
            runs: VecDeque::new(),
            initial,
            phi_lo_ever: initial.phi,
            phi_hi_ever: initial.phi,
            latest_bins: vec![None; bins],
            deep_bins: vec![None; bins],
            truncated: false,
        };
        m.push(initial);
        m
    }

    pub fn config(&self) -> &MemoryConfig {
        &self.cfg
    }
    /// The initial sample (defines the initial flat bottom x1(t0)).
    pub fn initial(&self) -> Sample {
        self.initial
    }
    /// Number of samples held exactly.
    pub fn len(&self) -> usize {
        self.ring.len()
    }
    /// Never true: the memory always holds at least the initial or the latest sample.
    pub fn is_empty(&self) -> bool {
        self.ring.is_empty()
    }
    /// The newest recorded sample.
    pub fn last(&self) -> Sample {
        self.ring.back().map_or(self.initial, |e| e.s)
    }
    /// True once the `max_samples` cap dropped a sample that a lookup could still have
    /// needed; such lookups then use the long-term surface (angle) or the oldest sample (time).
    pub fn truncated(&self) -> bool {
        self.truncated
    }

    /// Record an accepted sample. A sample at the time of the newest one replaces it; a sample
    /// before it first discards the newer samples (a rollback). Non-finite samples are ignored.
    pub fn record(&mut self, s: Sample) {
        let finite = [s.t, s.phi, s.x, s.omega, s.v]
            .iter()
            .all(|v| v.is_finite());
        if !finite {
            return;
        }
        if self.ring.back().is_some_and(|e| e.s.t >= s.t) {
            while self.ring.len() > 1 && self.ring.back().is_some_and(|e| e.s.t >= s.t) {
                self.ring.pop_back();
            }
            if self.ring.back().is_some_and(|e| e.s.t >= s.t) {
                self.ring.pop_back();
            }
            self.rebuild_indices();
        }
        self.push(s);
        self.trim();
    }

    /// Hermite spread of the segment a → b, rad.
    fn spread(a: &Sample, b: &Sample) -> f64 {
        4.0 / 27.0 * (a.omega.abs() + b.omega.abs()) * (b.t - a.t)
    }

    /// Extend the runs by the segment from `back` (sequence `back_seq`) to `s`.
    fn extend_runs(runs: &mut VecDeque<Run>, back: &Sample, back_seq: u64, s: &Sample) {
        let dir = (s.phi - back.phi).partial_cmp(&0.0).map_or(0, |o| o as i8);
        let spread = Self::spread(back, s);
        match runs.back_mut() {
            Some(r) if dir == 0 || r.dir == 0 || r.dir == dir => {
                if r.dir == 0 {
                    r.dir = dir;
                }
                r.spread = r.spread.max(spread);
            }
            _ => runs.push_back(Run {
                start: back_seq,
                dir,
                spread,
            }),
        }
    }

    fn push(&mut self, s: Sample) {
        if let Some(back) = self.ring.back() {
            let (b, seq) = (back.s, back.seq);
            Self::extend_runs(&mut self.runs, &b, seq, &s);
        }
        let seq = self.next_seq;
        self.next_seq += 1;
        while self.min_phi.back().is_some_and(|&(_, p)| p >= s.phi) {
            self.min_phi.pop_back();
        }
        self.min_phi.push_back((seq, s.phi));
        self.ring.push_back(Entry { s, seq });
        self.phi_lo_ever = self.phi_lo_ever.min(s.phi);
        self.phi_hi_ever = self.phi_hi_ever.max(s.phi);
    }

    /// Recompute the min-queue and the runs after a rollback (rare, O(n)).
    fn rebuild_indices(&mut self) {
        self.min_phi.clear();
        for e in &self.ring {
            while self.min_phi.back().is_some_and(|&(_, p)| p >= e.s.phi) {
                self.min_phi.pop_back();
            }
            self.min_phi.push_back((e.seq, e.s.phi));
        }
        self.runs.clear();
        for w in 1..self.ring.len() {
            let (a, b) = (self.ring[w - 1], self.ring[w]);
            Self::extend_runs(&mut self.runs, &a.s, a.seq, &b.s);
        }
    }

    /// Segment range [first, end) of run `r` (index into `runs`) in the ring.
    fn run_segments(&self, r: usize) -> (usize, usize) {
        let front = self.ring[0].seq;
        let first = self.runs[r].start.saturating_sub(front) as usize;
        let end = self
            .runs
            .get(r + 1)
            .map_or(self.ring.len() - 1, |n| (n.start - front) as usize);
        (first, end.min(self.ring.len() - 1))
    }

    /// Segments of run `r` that may take the angle `angle`: [lo, hi) in the ring. Inside a run
    /// the sample angles are sorted, and a segment reaches at most `spread` beyond its ends,
    /// so only the segments whose end values come within the run's spread of `angle` qualify
    /// (an exact bound: no crossing is skipped).
    fn candidates(&self, r: usize, angle: f64) -> (usize, usize) {
        let (first, end) = self.run_segments(r);
        if first >= end {
            return (first, first);
        }
        let run = &self.runs[r];
        let sgn = if run.dir < 0 { -1.0 } else { 1.0 };
        let eps = 1e-12 * (1.0 + angle.abs());
        let key = |j: usize| sgn * self.ring[j].s.phi;
        let (lo_v, hi_v) = (
            sgn * angle - run.spread - eps,
            sgn * angle + run.spread + eps,
        );
        // The first segment i whose right end key(i + 1) ≥ lo_v ...
        let lo = first + partition(first + 1, end + 1, |j| key(j) < lo_v) - (first + 1);
        // ... up to the last segment whose left end key(i) ≤ hi_v.
        let hi = partition(first, end, |j| key(j) <= hi_v);
        (lo, hi.max(lo))
    }

    /// Minimum φ over the ring without its oldest sample.
    fn min_phi_after_front(&self) -> f64 {
        let front_seq = self.ring[0].seq;
        match self.min_phi.front() {
            Some(&(seq, _)) if seq == front_seq => {
                self.min_phi.get(1).map_or(f64::INFINITY, |m| m.1)
            }
            Some(&(_, p)) => p,
            None => f64::INFINITY,
        }
    }

    fn trim(&mut self) {
        while self.ring.len() > 2 {
            let newest = self.ring[self.ring.len() - 1].s;
            let angle_ok = !self.cfg.keep_angle
                || self.min_phi_after_front() <= newest.phi - self.cfg.pitch - self.cfg.back_reach;
            let time_ok = !self.cfg.keep_time || self.ring[1].s.t <= newest.t - self.cfg.t_delay;
            let covered = angle_ok && time_ok;
            let over_cap = self.ring.len() > self.cfg.max_samples;
            if !covered && !over_cap {
                break;
            }
            self.truncated |= !covered;
            let (a, b) = (self.ring[0].s, self.ring[1].s);
            self.fold(&a, &b);
            let gone = self.ring.pop_front().map(|e| e.seq);
            if self.min_phi.front().map(|m| m.0) == gone {
                self.min_phi.pop_front();
            }
            let front = self.ring[0].seq;
            while self.runs.len() > 1 && self.runs[1].start <= front {
                self.runs.pop_front();
            }
        }
    }

    /// Width of one cell of the long-term surface, rad.
    fn cell(&self) -> f64 {
        self.cfg.pitch / self.cfg.bins as f64
    }

    /// Fold a segment leaving the exact history into the long-term surface: every cell centre
    /// (j + ½)·cell crossed in [min φ, max φ) gets x1 interpolated linearly in φ, in the order
    /// the segment crosses them. A segment spanning more than 4 pitches (a jump) folds only its
    /// last 4 pitches, which is all the latest-surface can show.
    fn fold(&mut self, a: &Sample, b: &Sample) {
        let dphi = b.phi - a.phi;
        if dphi == 0.0 {
            return;
        }
        let w = self.cell();
        let n = self.cfg.bins as i64;
        let (lo, hi) = (a.phi.min(b.phi), a.phi.max(b.phi));
        let j_first = (lo / w - 0.5).ceil() as i64;
        let j_last = (hi / w - 0.5).ceil() as i64 - 1;
        if j_last < j_first {
            return;
        }
        let cap = 4 * n;
        let (js, je) = if dphi > 0.0 {
            (j_first.max(j_last - cap + 1), j_last)
        } else {
            (j_first, j_last.min(j_first + cap - 1))
        };
        let mut visit = |j: i64| {
            let u = (j as f64 + 0.5) * w;
            let x = a.x + (u - a.phi) / dphi * (b.x - a.x);
            let k = j.rem_euclid(n) as usize;
            self.latest_bins[k] = Some(x);
            self.deep_bins[k] = Some(self.deep_bins[k].map_or(x, |d| d.max(x)));
        };
        if dphi > 0.0 {
            (js..=je).for_each(&mut visit);
        } else {
            (js..=je).rev().for_each(&mut visit);
        }
    }

    /// Long-term surface at angle θ (any unwrapped value), linear between cell centres.
    fn surface(bins: &[Option<f64>], cell: f64, theta: f64) -> Option<f64> {
        let n = bins.len() as i64;
        let y = theta / cell - 0.5;
        let j0 = y.floor();
        let f = y - j0;
        let j0 = j0 as i64;
        let v0 = bins[j0.rem_euclid(n) as usize];
        let v1 = bins[(j0 + 1).rem_euclid(n) as usize];
        match (v0, v1) {
            (Some(a), Some(b)) => Some(a + f * (b - a)),
            (Some(a), None) | (None, Some(a)) => Some(a),
            (None, None) => None,
        }
    }

    fn segment(&self, i: usize) -> (Cubic, Cubic, u64) {
        let (a, b) = (self.ring[i], self.ring[i + 1]);
        let dt = b.s.t - a.s.t;
        (
            Cubic::hermite(a.s.phi, a.s.omega, b.s.phi, b.s.omega, dt),
            Cubic::hermite(a.s.x, a.s.v, b.s.x, b.s.v, dt),
            a.seq,
        )
    }

    /// Whether segment i's Hermite φ1 can take the value `angle`: the cubic stays within its end
    /// values widened by (4/27)(|m0| + |m1|), the bound of the slope basis functions on [0, 1].
    /// A cheap exact test that spares the cubic solve on the segments a lookup passes over.
    fn may_reach(&self, i: usize, angle: f64) -> bool {
        let (a, b) = (&self.ring[i].s, &self.ring[i + 1].s);
        let dt = b.t - a.t;
        let spread = 4.0 / 27.0 * (a.omega.abs() + b.omega.abs()) * dt;
        let (lo, hi) = (a.phi.min(b.phi) - spread, a.phi.max(b.phi) + spread);
        // A hair of slack against rounding at the ends.
        let eps = 1e-12 * (1.0 + angle.abs());
        angle >= lo - eps && angle <= hi + eps
    }

    /// x1 at the latest recorded time at which φ1 had the value `angle` ("latest" rule).
    /// Never reached: the initial surface x1(t0). Reached only in history dropped by the
    /// `max_samples` cap: the latest long-term surface at that angle.
    pub fn latest_x_at_angle(&self, angle: f64) -> f64 {
        for r in (0..self.runs.len()).rev() {
            let (lo, hi) = self.candidates(r, angle);
            for i in (lo..hi).rev() {
                if !self.may_reach(i, angle) {
                    continue;
                }
                let (phi, x, _) = self.segment(i);
                let roots = phi.solve(angle);
                if let Some(&s) = roots.as_slice().last() {
                    return x.eval(s);
                }
            }
        }
        if angle < self.phi_lo_ever || angle > self.phi_hi_ever {
            return self.initial.x;
        }
        Self::surface(&self.latest_bins, self.cell(), angle).unwrap_or(self.initial.x)
    }

    /// The deepest x1 of every earlier cutter passage at angle θ modulo 2π/z ("deepest" rule),
    /// and never above the initial surface x1(t0). The current passage is excluded: a
    /// crossing of θ itself counts only if it happened before the current monotone run of φ1
    /// (i.e. before the last reversal), so a bit that back-rotates and comes forward again
    /// meets the rock it cut on the way forward.
    ///
    /// Cost: per monotone run of the history, a bisection for each image θ − k·2π/z the run
    /// spans (one or two in forward drilling) and a cubic solve only on the segments that can
    /// hold it, so a lookup is O(runs · log n), not O(n).
    pub fn deepest_surface(&self, theta: f64) -> f64 {
        let pitch = self.cfg.pitch;
        let mut best = self.initial.x;
        let last_run = self.runs.len().saturating_sub(1);
        for r in 0..self.runs.len() {
            let (first, end) = self.run_segments(r);
            if first >= end {
                continue;
            }
            let sp = self.runs[r].spread;
            let (a, b) = (self.ring[first].s.phi, self.ring[end].s.phi);
            let (lo, hi) = (a.min(b) - sp, a.max(b) + sp);
            let k_min = ((theta - hi) / pitch).ceil() as i64;
            let k_max = ((theta - lo) / pitch).floor() as i64;
            // A run spanning more than 64 pitches holds a jump: look at its 64 nearest only.
            for k in k_min.max(k_max - 64)..=k_max {
                if k == 0 && r == last_run {
                    continue;
                }
                let angle = theta - k as f64 * pitch;
                let (i0, i1) = self.candidates(r, angle);
                for i in i0..i1 {
                    if !self.may_reach(i, angle) {
                        continue;
                    }
                    let (phi, x, _) = self.segment(i);
                    for &s in phi.solve(angle).as_slice() {
                        best = best.max(x.eval(s));
                    }
                }
            }
        }
        if let Some(d) = Self::surface(&self.deep_bins, self.cell(), theta) {
            best = best.max(d);
        }
        best
    }

    /// `deepest_surface` and `latest_x_at_angle` by a plain scan of every segment, without
    /// the run index: the tests' check that the index skips no crossing.
    #[cfg(test)]
    pub(crate) fn brute_force(&self, theta: f64) -> (f64, f64) {
        let pitch = self.cfg.pitch;
        let mut best = self.initial.x;
        let n = self.ring.len().saturating_sub(1);
        let current = self.runs.back().map_or(u64::MAX, |r| r.start);
        for i in 0..n {
            let (phi, x, seq) = self.segment(i);
            let (lo, hi) = phi.hull();
            let k_min = ((theta - hi) / pitch).ceil() as i64;
            let k_max = ((theta - lo) / pitch).floor() as i64;
            for k in k_min.max(k_max - 8)..=k_max {
                if k == 0 && seq >= current {
                    continue;
                }
                for &s in phi.solve(theta - k as f64 * pitch).as_slice() {
                    best = best.max(x.eval(s));
                }
            }
        }
        if let Some(d) = Self::surface(&self.deep_bins, self.cell(), theta) {
            best = best.max(d);
        }
        let angle = theta - pitch;
        let mut latest = None;
        for i in (0..n).rev() {
            let (phi, x, _) = self.segment(i);
            if let Some(&s) = phi.solve(angle).as_slice().last() {
                latest = Some(x.eval(s));
                break;
            }
        }
        let latest = latest.unwrap_or_else(|| {
            if angle < self.phi_lo_ever || angle > self.phi_hi_ever {
                self.initial.x
            } else {
                Self::surface(&self.latest_bins, self.cell(), angle).unwrap_or(self.initial.x)
            }
        });
        (best, latest)
    }

    /// The cubic Hermite segment (φ1, x1) from the newest sample to `current`, if time passed.
    fn present_segment(&self, current: &Sample) -> Option<(Cubic, Cubic)> {
        let last = self.last();
        let dt = current.t - last.t;
        let finite = [current.phi, current.x, current.omega, current.v]
            .iter()
            .all(|v| v.is_finite());
        (dt > 0.0 && finite).then(|| {
            (
                Cubic::hermite(last.phi, last.omega, current.phi, current.omega, dt),
                Cubic::hermite(last.x, last.v, current.x, current.v, dt),
            )
        })
    }

    /// x1 at time τ: the initial surface before t0, Hermite between the recorded samples and
    /// then between the newest sample and `current` (the not yet recorded present), `current.x`
    /// from `current.t` on. Before the oldest kept sample (only after truncation): its x1.
    pub fn x_at_time(&self, tau: f64, current: &Sample) -> f64 {
        if tau <= self.initial.t {
            return self.initial.x;
        }
        if tau >= current.t {
            return current.x;
        }
        let last = self.last();
        if tau >= last.t {
            let dt = current.t - last.t;
            let x = Cubic::hermite(last.x, last.v, current.x, current.v, dt);
            return x.eval((tau - last.t) / dt);
        }
        let front = self.ring[0].s;
        if tau < front.t {
            return front.x;
        }
        let i = self.ring.partition_point(|e| e.s.t <= tau).max(1) - 1;
        let (_, x, _) = self.segment(i);
        let (t0, t1) = (self.ring[i].s.t, self.ring[i + 1].s.t);
        x.eval((tau - t0) / (t1 - t0))
    }

    /// The x1 of the rock surface ahead of the cutter, for a delay source held in this memory.
    /// `External` has no meaning here and returns `current.x` (h = 0).
    ///
    /// The present segment, from the newest sample to `current`, is part of the history too:
    /// when more than a pitch turned since the last record (a long step, or a communication
    /// step longer than t_n in a coupled run), the crossing lies there.
    pub fn reference_x(&self, p: &Params, current: &Sample) -> f64 {
        match p.delay_source {
            DelaySource::ProfileAngle => match p.depth_rule {
                DepthRule::Latest => {
                    let angle = current.phi - self.cfg.pitch;
                    if let Some((phi, x)) = self.present_segment(current) {
                        if let Some(&s) = phi.solve(angle).as_slice().last() {
                            return x.eval(s);
                        }
                    }
                    self.latest_x_at_angle(angle)
                }
                DepthRule::Deepest => {
                    let mut best = self.deepest_surface(current.phi);
                    if let Some((phi, x)) = self.present_segment(current) {
                        // Earlier passages only (k ≥ 1): the segment is the current run.
                        let (lo, _) = phi.hull();
                        let pitch = self.cfg.pitch;
                        let k_max = ((current.phi - lo) / pitch).floor() as i64;
                        for k in 1.max(k_max - 8)..=k_max {
                            let a = current.phi - k as f64 * pitch;
                            for &s in phi.solve(a).as_slice() {
                                best = best.max(x.eval(s));
                            }
                        }
                    }
                    best
                }
            },
            DelaySource::FixedDelay => self.x_at_time(current.t - p.t_delay, current),
            DelaySource::External => current.x,
        }
    }
}

/// The first j in [lo, hi) with `pred(j)` false, given that `pred` is true then false over the
/// range (hi if it is true everywhere).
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
