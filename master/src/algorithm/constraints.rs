//! Holonomic constraints: the constraint group (the units receiving a multiplier and those the
//! constraints read) is stepped together, with multipliers that meet every constraint at the
//! step's end (Newton–Broyden over rollbacks).

use super::Stepper;
use crate::constraint::Solver;
use crate::slave::{Slot as StateSlot, Unit};

impl<U: Unit> Stepper<'_, U> {
    /// Steps every unit from t to t + h with its inputs as set (the constraint group through
    /// the constraint solver) and reads all outputs at t + h.
    pub(super) fn advance(&mut self, t: f64, h: f64) -> Result<(), String> {
        for i in 0..self.units.len() {
            if !self.grouped(i) {
                self.units[i].do_step(t, h)?;
            }
        }
        if !self.w.group.is_empty() {
            self.solve_constraints(t, h)?;
        }
        for i in 0..self.units.len() {
            if !self.grouped(i) {
                self.read(i, t + h)?;
            }
        }
        Ok(())
    }

    /// Steps the constraint group from t to t + h with multipliers that meet every constraint
    /// at the step's end (the units' other inputs already set).
    pub(super) fn solve_constraints(&mut self, t: f64, h: f64) -> Result<(), String> {
        let w = self.w;
        let rate_mode = w
            .constraints
            .iter()
            .all(|k| k.terms.iter().all(|t| t.2.is_some()))
            && w.group.iter().all(|&u| self.units[u].can_interpolate());
        let per = if rate_mode { 2 } else { 1 };
        let n = per * w.constraints.len();
        let mut solver = self.s.solver.take().unwrap_or_else(|| Solver::new(n));
        let mut tol = Vec::with_capacity(n);
        for k in &w.constraints {
            tol.push(k.tolerance);
            if rate_mode {
                tol.push(k.tolerance / h);
            }
        }
        for &u in &w.group {
            self.units[u].save(StateSlot::Constraint)?;
        }
        let mut fresh = true;
        let result = {
            let mut eval = |p: &[f64]| -> Result<Vec<f64>, String> {
                if !fresh {
                    for &u in &w.group {
                        self.units[u].restore(StateSlot::Constraint)?;
                    }
                }
                fresh = false;
                for (j, k) in w.constraints.iter().enumerate() {
                    let (l0, l1) = if rate_mode {
                        (p[2 * j], p[2 * j + 1])
                    } else {
                        (p[j], 0.0)
                    };
                    for &(g, u, vr) in &k.multipliers {
                        self.units[u].set(&[vr], &[g * l0])?;
                        if rate_mode {
                            self.units[u].set_slopes(&[vr], &[g * l1])?;
                        }
                    }
                }
                for &u in &w.group {
                    self.units[u].do_step(t, h)?;
                }
                for &u in &w.group {
                    self.read(u, t + h)?;
                }
                let mut r = Vec::with_capacity(n);
                for k in &w.constraints {
                    r.push(
                        k.constant
                            + k.terms
                                .iter()
                                .map(|&(coef, y, _)| coef * self.value(y))
                                .sum::<f64>(),
                    );
                    if rate_mode {
                        r.push(
                            k.terms
                                .iter()
                                .map(|&(coef, _, dy)| coef * dy.map_or(0.0, |d| self.value(d)))
                                .sum(),
                        );
                    }
                }
                Ok(r)
            };
            solver.solve(h, rate_mode, &tol, &mut eval)
        };
        self.s.solver = Some(solver);
        result
    }
}
