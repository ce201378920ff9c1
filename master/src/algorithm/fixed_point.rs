//! Fixed-point (strong) coupling: Jacobi sweeps over one step with rollback, until the coupled
//! outputs stop changing.

use super::inputs::ramp;
use super::{Src, Stepper};
use crate::slave::{Slot as StateSlot, Unit};

impl<U: Unit> Stepper<'_, U> {
    /// One iteratively coupled step: at most `iterations` sweeps, converged when every coupled
    /// output moved by ≤ `tolerance` · (1 + |y|) since the last sweep.
    pub(super) fn fixed_point(
        &mut self,
        t: f64,
        h: f64,
        iterations: usize,
        tolerance: f64,
    ) -> Result<(), String> {
        let (w, n) = (self.w, self.units.len());
        for u in self.units.iter_mut() {
            u.save(StateSlot::Step)?;
        }
        let start_inputs: Vec<Vec<f64>> = (0..n)
            .map(|i| self.input_values(i, self.units[i].input_order()))
            .collect();
        let mut previous: Option<Vec<f64>> = None;
        for sweep in 0..iterations {
            self.stats.sweeps += 1;
            if sweep > 0 {
                self.resweep(&start_inputs, h)?;
            } else {
                // The first sweep is an ordinary step with the scenario's extrapolation.
                self.set_all_inputs(h)?;
            }
            self.advance(t, h)?;
            let now: Vec<f64> = w.coupled.iter().map(|&slot| self.value(slot)).collect();
            if let Some(before) = &previous {
                let converged = now
                    .iter()
                    .zip(before)
                    .all(|(y, y0)| (y - y0).abs() <= tolerance * (1.0 + y.abs()));
                if converged {
                    return Ok(());
                }
            }
            previous = Some(now);
        }
        self.stats.unconverged += 1;
        Ok(())
    }

    /// Rolls every unit back to t_k and sets its inputs to run linearly from their t_k value
    /// to the latest sweep's t_{k+1} value.
    fn resweep(&mut self, start_inputs: &[Vec<f64>], h: f64) -> Result<(), String> {
        let w = self.w;
        let target: Vec<Vec<f64>> = (0..self.units.len())
            .map(|i| self.input_values(i, self.units[i].input_order()))
            .collect();
        for (i, mut target) in target.into_iter().enumerate() {
            self.units[i].restore(StateSlot::Step)?;
            if w.inputs[i].is_empty() {
                continue;
            }
            // Delayed inputs keep their signal over the step (not a ramp to themselves).
            let order = self.units[i].input_order();
            if order > 0 {
                for (j, src) in w.sources[i].iter().enumerate() {
                    if let Src::Delay { d, gain, .. } = *src {
                        let win = &self.s.windows[d];
                        let slope = if order >= 2 {
                            win.quadratic().0
                        } else {
                            win.linear_slope()
                        };
                        target[j] = start_inputs[i][j] + gain * slope * h;
                    }
                }
            }
            ramp(
                &mut self.units[i],
                &w.inputs[i],
                &start_inputs[i],
                &target,
                h,
            )?;
            if order >= 2 && w.delayed_inputs[i] {
                let second: Vec<f64> = w.sources[i]
                    .iter()
                    .map(|src| match *src {
                        Src::Delay { d, gain, .. } => gain * self.s.windows[d].quadratic().1,
                        Src::Output { .. } => 0.0,
                    })
                    .collect();
                w.inputs[i].write_derivatives(&mut self.units[i], 2, &second)?;
            }
        }
        Ok(())
    }
}
