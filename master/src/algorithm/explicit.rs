//! The explicit methods: one pass per step, no rollback.

use super::Stepper;
use crate::slave::Unit;

impl<U: Unit> Stepper<'_, U> {
    /// Jacobi: every unit's inputs from the outputs at t_k, then every unit steps.
    pub(super) fn jacobi(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.set_all_inputs(h)?;
        self.advance(t, h)
    }

    /// Gauss–Seidel: units step in topological order, each from its sources' newest values; the
    /// constraint group steps as one node of the order, all its members' inputs set first.
    pub(super) fn gauss_seidel(&mut self, t: f64, h: f64) -> Result<(), String> {
        let (w, foh) = (self.w, self.foh());
        let mut group_done = false;
        for &i in &w.order {
            if self.grouped(i) {
                if !group_done {
                    for &g in &w.group {
                        self.set_inputs(g, h, foh, true)?;
                    }
                    self.solve_constraints(t, h)?;
                    group_done = true;
                }
                continue;
            }
            self.set_inputs(i, h, foh, true)?;
            self.units[i].do_step(t, h)?;
            self.read(i, t + h)?;
        }
        Ok(())
    }
}
