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

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Fixed { tau: f64 },
    Angle { delta: f64, reach: f64 },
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
        self.a_max = self.a_max.max(s.a);
        self.samples.push_back(s);
        match self.kind {
            Kind::Fixed { tau } => {
                while self.samples.len() > 2 && self.samples[1].t <= s.t - tau {
                    self.samples.pop_front();
                }
            }
            Kind::Angle { delta, reach } => {
                let floor = self.a_max - delta - reach;
                while self.samples.len() > 2
                    && self.samples[0].a < floor
                    && self.samples[1].a < floor
                {
                    self.samples.pop_front();
                }
            }
        }
        if self.samples.len() > self.cap {
            self.samples.pop_front();
            self.truncated = true;
        }
    }

    /// The delayed value and its time derivative for the present state `now` (its t, and for the
    /// angle kind its a and da).
    pub fn value(&self, now: &Sample) -> (f64, f64) {
        match self.kind {
            Kind::Fixed { tau } => self.at_time(now.t - tau),
            Kind::Angle { delta, .. } => self.at_angle(now.a - delta, now.da),
        }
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
                let (y, dy) = interpolate(s0, s1, t, false);
                let (_, da) = interpolate(s0, s1, t, true);
                // d/dt y(t*(t)) with a(t*) = a(t) − Δ: dt*/dt = a'(t)/a'(t*).
                let slope = if da.abs() > 1e-12 {
                    dy * da_now / da
                } else {
                    0.0
                };
                return (y, slope);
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

/// The latest time in [s0.t, s1.t] at which the Hermite angle equals `target`, if any.
fn latest_root(s0: &Sample, s1: &Sample, target: f64) -> Option<f64> {
    let f = |t: f64| interpolate(s0, s1, t, true).0 - target;
    // The cubic has at most three roots: scan a few sub-intervals from the right.
    const PARTS: usize = 6;
    let h = s1.t - s0.t;
    let mut hi = s1.t;
    let mut f_hi = f(hi);
    if f_hi == 0.0 {
        return Some(hi);
    }
    for k in (0..PARTS).rev() {
        let lo = s0.t + h * k as f64 / PARTS as f64;
        let f_lo = f(lo);
        if f_lo == 0.0 {
            return Some(lo);
        }
        if (f_lo < 0.0) != (f_hi < 0.0) {
            // Bisection to machine precision (60 halvings of at most one step).
            let (mut a, mut b, mut fa) = (lo, hi, f_lo);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                let fm = f(m);
                if (fm < 0.0) == (fa < 0.0) {
                    a = m;
                    fa = fm;
                } else {
                    b = m;
                }
            }
            return Some(0.5 * (a + b));
        }
        hi = lo;
        f_hi = f_lo;
    }
    None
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
            },
            sample(0.0, 0.0, 0.0, 0.0, 0.0),
        )
        .with_cap(1000);
        for k in 1..=10_000 {
            b.push(sample(k as f64, 0.0, 0.0, 5.0, 0.0));
        }
        assert!(b.len() <= 1000 && b.truncated);
    }
}
