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

/// Bottom-hole profile memory. `Clone` + serde so FMU state get/set round-trips it exactly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProfileMemory {
    cfg: MemoryConfig,
    ring: VecDeque<Entry>,
    /// Monotone queue (increasing φ) of (seq, φ): the minimum φ of the ring in O(1).
    min_phi: VecDeque<(u64, f64)>,
    next_seq: u64,
    /// Direction of the current monotone run of φ (−1, 0, +1) and the sample it started at.
    run_dir: i8,
    run_start_seq: u64,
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
            run_dir: 0,
            run_start_seq: 0,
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

    fn push(&mut self, s: Sample) {
        if let Some(back) = self.ring.back() {
            let dir = (s.phi - back.s.phi)
                .partial_cmp(&0.0)
                .map_or(0, |o| o as i8);
            if dir != 0 {
                if self.run_dir != 0 && dir != self.run_dir {
                    self.run_start_seq = back.seq;
                }
                self.run_dir = dir;
            }
        } else {
            self.run_dir = 0;
            self.run_start_seq = self.next_seq;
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

    /// Recompute the min-queue and the run start after a rollback (rare, O(n)).
    fn rebuild_indices(&mut self) {
        self.min_phi.clear();
        for e in &self.ring {
            while self.min_phi.back().is_some_and(|&(_, p)| p >= e.s.phi) {
                self.min_phi.pop_back();
            }
            self.min_phi.push_back((e.seq, e.s.phi));
        }
        self.run_dir = 0;
        self.run_start_seq = self.ring.front().map_or(self.next_seq, |e| e.seq);
        let mut prev: Option<&Entry> = None;
        for e in &self.ring {
            if let Some(p) = prev {
                let dir = (e.s.phi - p.s.phi).partial_cmp(&0.0).map_or(0, |o| o as i8);
                if dir != 0 {
                    if self.run_dir != 0 && dir != self.run_dir {
                        self.run_start_seq = p.seq;
                    }
                    self.run_dir = dir;
                }
            }
            prev = Some(e);
        }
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
        for i in (0..self.ring.len().saturating_sub(1)).rev() {
            if !self.may_reach(i, angle) {
                continue;
            }
            let (phi, x, _) = self.segment(i);
            let roots = phi.solve(angle);
            if let Some(&s) = roots.as_slice().last() {
                return x.eval(s);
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
    pub fn deepest_surface(&self, theta: f64) -> f64 {
        let pitch = self.cfg.pitch;
        let mut best = self.initial.x;
        for i in 0..self.ring.len().saturating_sub(1) {
            let (phi, x, seq) = self.segment(i);
            let (lo, hi) = phi.hull();
            let k_min = ((theta - hi) / pitch).ceil() as i64;
            let k_max = ((theta - lo) / pitch).floor() as i64;
            // A segment spanning more than 8 pitches is a jump: look at its 8 nearest only.
            for k in k_min.max(k_max - 8)..=k_max {
                if k == 0 && seq >= self.run_start_seq {
                    continue;
                }
                let a = theta - k as f64 * pitch;
                for &s in phi.solve(a).as_slice() {
                    best = best.max(x.eval(s));
                }
            }
        }
        if let Some(d) = Self::surface(&self.deep_bins, self.cell(), theta) {
            best = best.max(d);
        }
        best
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
