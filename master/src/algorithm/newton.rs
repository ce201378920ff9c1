//! Newton coupling: the unknowns are the end-of-step values of every input driven by a
//! connection; each input runs linearly from its t_k value to its unknown over the step (held
//! at the unknown where the unit cannot interpolate); the residual is unknown minus what the
//! outputs at t_{k+1} give. Delayed inputs are set as in an ordinary step.

use super::inputs::ramp;
use super::{Src, Stepper};
use crate::constraint::Solver;
use crate::slave::{Slot as StateSlot, Unit, Vars};

impl<U: Unit> Stepper<'_, U> {
    /// One step with Newton coupling: at most `iterations` Newton–Broyden iterations to
    /// |rᵢ| ≤ `tolerance` · (1 + |uᵢ(t_k)|).
    pub(super) fn newton(
        &mut self,
        t: f64,
        h: f64,
        iterations: usize,
        tolerance: f64,
    ) -> Result<(), String> {
        let (w, n) = (self.w, self.units.len());
        // Ordinary inputs first (values at t_k, foh slopes): the delayed ones keep these.
        self.set_all_inputs(h)?;
        let start: Vec<Vec<f64>> = self.s.last_in.clone();
        // The unknowns: (unit, input index) of connection-driven inputs.
        let slots: Vec<(usize, usize)> = (0..n)
            .flat_map(|i| {
                w.sources[i]
                    .iter()
                    .enumerate()
                    // Discrete inputs are not unknowns: they keep their values at t_k.
                    .filter(move |(j, src)| {
                        matches!(src, Src::Output { .. }) && w.inputs[i].is_real(*j)
                    })
                    .map(move |(j, _)| (i, j))
            })
            .collect();
        if slots.is_empty() {
            return self.advance(t, h);
        }
        for u in self.units.iter_mut() {
            u.save(StateSlot::Step)?;
        }
        let mut solver = self.s.coupling_solver.take().unwrap_or_else(|| {
            let mut s = Solver::new(slots.len());
            s.max_iterations = iterations;
            s
        });
        // Guess: the inputs held at their t_k values.
        let guess: Vec<f64> = slots.iter().map(|&(i, j)| start[i][j]).collect();
        solver.set_unknowns(&guess);
        let tol: Vec<f64> = guess.iter().map(|g| tolerance * (1.0 + g.abs())).collect();
        let mut fresh = true;
        let result = {
            let mut eval = |p: &[f64]| -> Result<Vec<f64>, String> {
                if !fresh {
                    for u in self.units.iter_mut() {
                        u.restore(StateSlot::Step)?;
                    }
                }
                fresh = false;
                for (i, start) in start.iter().enumerate() {
                    let ks: Vec<(usize, f64)> = slots
                        .iter()
                        .zip(p)
                        .filter(|((ui, _), _)| *ui == i)
                        .map(|((_, j), &v)| (*j, v))
                        .collect();
                    if ks.is_empty() {
                        continue;
                    }
                    let mut vars = Vars::new();
                    for &(j, _) in &ks {
                        let (ty, vr) = w.inputs[i].get(j);
                        vars.push(ty, vr);
                    }
                    let u0: Vec<f64> = ks.iter().map(|&(j, _)| start[j]).collect();
                    let target: Vec<f64> = ks.iter().map(|&(_, v)| v).collect();
                    ramp(&mut self.units[i], &vars, &u0, &target, h)?;
                }
                self.advance(t, h)?;
                Ok(slots
                    .iter()
                    .zip(p)
                    .map(|(&(i, j), &v)| match w.sources[i][j] {
                        Src::Output {
                            unit,
                            k,
                            gain,
                            offset,
                        } => v - (gain * self.s.out[unit][k] + offset),
                        Src::Delay { .. } => 0.0,
                    })
                    .collect())
            };
            solver.solve(h, false, &tol, &mut eval)
        };
        self.s.coupling_solver = Some(solver);
        result
    }
}
