//! Inputs from connections and delays: values, holds (zero- and first-order) and ramps.

use super::{Src, Stepper};
use crate::slave::{Unit, Vars};

impl<U: Unit> Stepper<'_, U> {
    /// Input values of unit `i` from the current outputs and delayed signals, into `into`. A
    /// delayed input takes its value at the step start where the unit interpolates inputs
    /// (`order` ≥ 1, its derivatives follow in [`Self::set_inputs`]), else its mean over the
    /// step.
    pub(super) fn input_values_into(&self, i: usize, order: u32, into: &mut Vec<f64>) {
        let s = &self.s;
        into.clear();
        into.extend(self.w.sources[i].iter().map(|src| match *src {
            Src::Output {
                unit,
                k,
                gain,
                offset,
            } => gain * s.out[unit][k] + offset,
            Src::Delay { d, gain, offset } => {
                let w = &s.windows[d];
                gain * if order == 0 { w.mean } else { w.v0 } + offset
            }
        }));
    }

    pub(super) fn input_values(&self, i: usize, order: u32) -> Vec<f64> {
        let mut v = Vec::with_capacity(self.w.sources[i].len());
        self.input_values_into(i, order, &mut v);
        v
    }

    /// Sets unit `i`'s inputs; with first-order hold also their slopes since the last set. In
    /// a Gauss–Seidel step (`gs`) with first-order hold, an input whose source is already
    /// stepped is interpolated instead of extrapolated: value u(t_k) (the source's value the
    /// last set saw, or its value at the start for k = 0) and slope (u(t_{k+1}) − u(t_k))/h,
    /// where the unit interpolates inputs (else it holds u(t_{k+1})). Delayed inputs need no
    /// extrapolation (their signal over the step is in the buffer): a unit that interpolates
    /// gets the window's quadratic (or, taking slopes only, the line with the window's mean),
    /// one that does not holds the mean, whatever the extrapolation.
    pub(super) fn set_inputs(
        &mut self,
        i: usize,
        h: f64,
        foh: bool,
        gs: bool,
    ) -> Result<(), String> {
        let w = self.w;
        if !w.texts_in[i].is_empty() {
            self.copy_texts(i)?;
        }
        if w.inputs[i].is_empty() {
            return Ok(());
        }
        let order = self.units[i].input_order();
        // The step loop's hot path: reuse the buffers, allocate nothing.
        let mut u = std::mem::take(&mut self.s.scratch);
        self.input_values_into(i, order, &mut u);
        let (s, unit) = (&mut self.s, &mut self.units[i]);
        let stepped = &w.stepped_before[i];
        let interpolate = gs && foh && order > 0 && stepped.iter().any(|&b| b);
        if interpolate {
            // Stepped sources start the step at their t_k value (discrete inputs cannot ramp).
            s.start_values.clear();
            s.start_values.extend((0..u.len()).map(|j| {
                if stepped[j] && w.inputs[i].is_real(j) {
                    s.last_in[i][j]
                } else {
                    u[j]
                }
            }));
            w.inputs[i].write(unit, &s.start_values)?;
        } else {
            w.inputs[i].write(unit, &u)?;
        }
        let delayed = order > 0 && w.delayed_inputs[i];
        if foh || delayed {
            s.slopes.clear();
            let extrapolate = foh && s.have_last;
            for (j, src) in w.sources[i].iter().enumerate() {
                s.slopes.push(match *src {
                    Src::Output { .. } if interpolate && stepped[j] => (u[j] - s.last_in[i][j]) / h,
                    Src::Output { .. } if extrapolate => (u[j] - s.last_in[i][j]) / h,
                    Src::Output { .. } => 0.0,
                    Src::Delay { d, gain, .. } if order >= 2 => gain * s.windows[d].quadratic().0,
                    Src::Delay { d, gain, .. } if delayed => gain * s.windows[d].linear_slope(),
                    // A unit that cannot interpolate holds the mean (its slopes are ignored).
                    Src::Delay { .. } => 0.0,
                });
            }
            w.inputs[i].write_slopes(unit, &s.slopes)?;
            if delayed && order >= 2 {
                s.slopes.clear();
                s.slopes.extend(w.sources[i].iter().map(|src| match *src {
                    Src::Delay { d, gain, .. } => gain * s.windows[d].quadratic().1,
                    Src::Output { .. } => 0.0,
                }));
                w.inputs[i].write_derivatives(unit, 2, &s.slopes)?;
            }
        }
        s.scratch = std::mem::replace(&mut s.last_in[i], u);
        Ok(())
    }

    /// Every unit's inputs set for a Jacobi step (all from the outputs at t_k).
    pub(super) fn set_all_inputs(&mut self, h: f64) -> Result<(), String> {
        let foh = self.foh();
        for i in 0..self.units.len() {
            self.set_inputs(i, h, foh, false)?;
        }
        Ok(())
    }

    pub(super) fn foh(&self) -> bool {
        self.sim.extrapolation == crate::coupling::Extrapolation::Foh
    }
}

/// Inputs that run linearly from `start` (at t_k) to `target` (at t_k + h): value and slope
/// where the unit interpolates inputs, else the target held over the step. Discrete (Integer,
/// Boolean) inputs cannot ramp: they take the target.
pub(super) fn ramp<U: Unit>(
    unit: &mut U,
    vars: &Vars,
    start: &[f64],
    target: &[f64],
    h: f64,
) -> Result<(), String> {
    if unit.can_interpolate() {
        let from: Vec<f64> = (0..vars.len())
            .map(|k| if vars.is_real(k) { start[k] } else { target[k] })
            .collect();
        vars.write(unit, &from)?;
        let slopes: Vec<f64> = target.iter().zip(&from).map(|(b, a)| (b - a) / h).collect();
        vars.write_slopes(unit, &slopes)
    } else {
        vars.write(unit, target)
    }
}
