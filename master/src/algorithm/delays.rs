//! Delay couplings: each accepted point goes into the delay's buffer, and the delayed signal over
//! the coming step is looked up from it (a fixed time or an angle back).

use super::Stepper;
use crate::delay::{DelayBuffer, Sample};
use crate::slave::Unit;

impl<U: Unit> Stepper<'_, U> {
    /// The current sample of delay `d`'s source; rates the FMU lacks come from the last sample.
    fn sample(&self, d: usize, t: f64) -> Sample {
        let l = &self.w.delays[d];
        let prev = self.s.now.get(d);
        let fd = |x: f64, px: f64, pt: f64| if t > pt { (x - px) / (t - pt) } else { 0.0 };
        let y = self.value(l.y);
        let dy = match (l.dy, prev) {
            (Some(k), _) => self.value(k),
            (None, Some(p)) => fd(y, p.y, p.t),
            (None, None) => 0.0,
        };
        let (a, da) = match l.angle {
            None => (0.0, 0.0),
            Some((ka, kda)) => {
                let a = self.value(ka);
                let da = match (kda, prev) {
                    (Some(k), _) => self.value(k),
                    (None, Some(p)) => fd(a, p.a, p.t),
                    (None, None) => 0.0,
                };
                (a, da)
            }
        };
        Sample { t, y, dy, a, da }
    }

    /// Every buffer starts with the sources' values at the start (the history before it).
    pub(super) fn start_delays(&mut self) {
        let (t, h) = (self.sim.start, self.sim.step);
        for d in 0..self.w.delays.len() {
            let x = self.sample(d, t);
            self.s
                .buffers
                .push(DelayBuffer::new(self.w.delays[d].kind, x));
            self.s.now.push(x);
            self.s.windows[d] = self.s.buffers[d].window(&x, 0.0, h);
        }
    }

    /// Records the accepted point in every delay buffer and looks up the delayed signals over
    /// the next step. The angle's curvature for the window's extrapolation is the difference
    /// of its last two rates (O(h), enough for an O(h³) angle over the step).
    pub(super) fn advance_delays(&mut self, t: f64, h: f64) {
        for d in 0..self.w.delays.len() {
            let x = self.sample(d, t);
            let s = &mut self.s;
            let prev = s.now[d];
            let dda = if x.t > prev.t {
                (x.da - prev.da) / (x.t - prev.t)
            } else {
                0.0
            };
            s.buffers[d].push(x);
            s.now[d] = x;
            s.windows[d] = s.buffers[d].window(&x, dda, h);
        }
    }
}
