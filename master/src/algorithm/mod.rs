//! The master algorithms over [`Unit`]s: fixed-step Jacobi and Gauss–Seidel with zero- or
//! first-order hold, iterative (strong) coupling with rollback, and the two couplings ordinary
//! masters lack: delay buffers and holonomic constraints. The exact call sequence is the
//! contract in `scenarios/README.md`, which the independent Python master reproduces.
//!
//! [`run`] is the whole loop; a [`Stepper`] carries the units, their wiring and the loop's
//! state, and each coupling method is one module of steps on it: [`explicit`] (Jacobi,
//! Gauss–Seidel), [`fixed_point`], [`newton`]; the coupling elements are [`inputs`]
//! (connections and holds), [`delays`] and [`constraints`].

mod constraints;
mod delays;
mod explicit;
mod fixed_point;
mod inputs;
mod newton;
mod wiring;

pub use wiring::Wiring;

use crate::constraint::Solver;
use crate::coupling::{Method, Simulation};
use crate::delay::{DelayBuffer, Sample, Window};
use crate::recorder::Observer;
use crate::slave::Unit;
use wiring::{Slot, Src};

/// What a run did.
#[derive(Debug, Default)]
pub struct Stats {
    pub steps: usize,
    pub rows: usize,
    /// Iterative coupling: steps whose sweeps hit the cap without converging.
    pub unconverged: usize,
    pub sweeps: usize,
    /// Constraint coupling: steps that ended above the tolerance, and step evaluations.
    pub constraint_unconverged: usize,
    pub constraint_evaluations: usize,
    /// Delay buffers that dropped history a lookup might have needed (hard cap).
    pub delay_truncated: usize,
    /// The run stopped early at the user's request (Ctrl-C), after a complete step.
    pub interrupted: bool,
    /// An FMU ended the simulation (fmi2Discard with fmi2Terminated): which instance, and the
    /// time it reached, where the last row is recorded.
    pub stopped: Option<(String, f64)>,
}

/// Names a unit's read for messages.
pub type Namer<'a> = dyn Fn(usize, u32) -> String + 'a;

/// The loop's memory between steps.
#[derive(Default)]
struct State {
    /// Latest values of each unit's reads.
    out: Vec<Vec<f64>>,
    /// Inputs last set (for first-order hold slopes).
    last_in: Vec<Vec<f64>>,
    have_last: bool,
    buffers: Vec<DelayBuffer>,
    /// Latest sample of each delay's source (the "now" of its lookup) and the delayed signal
    /// over the coming step.
    now: Vec<Sample>,
    windows: Vec<Window>,
    /// The constraint solver (its Jacobian carries over steps).
    solver: Option<Solver>,
    /// The Newton coupling's solver (likewise).
    coupling_solver: Option<Solver>,
    /// Scratch buffers of the hot path (it allocates nothing).
    buf: Vec<f64>,
    scratch: Vec<f64>,
    slopes: Vec<f64>,
    start_values: Vec<f64>,
}

/// The units, their wiring, the simulation settings and the loop's state: what every step of
/// every method works on.
pub struct Stepper<'a, U: Unit> {
    units: &'a mut [U],
    w: &'a Wiring,
    sim: &'a Simulation,
    names: &'a Namer<'a>,
    s: State,
    stats: Stats,
}

impl<'a, U: Unit> Stepper<'a, U> {
    fn new(units: &'a mut [U], w: &'a Wiring, sim: &'a Simulation, names: &'a Namer<'a>) -> Self {
        let s = State {
            out: w.reads.iter().map(|r| vec![0.0; r.len()]).collect(),
            last_in: vec![Vec::new(); units.len()],
            windows: vec![Window::default(); w.delays.len()],
            ..State::default()
        };
        Stepper {
            units,
            w,
            sim,
            names,
            s,
            stats: Stats::default(),
        }
    }

    /// Reads unit `i`'s variables at time `t`, refusing non-finite values.
    fn read(&mut self, i: usize, t: f64) -> Result<(), String> {
        let (w, s) = (self.w, &mut self.s);
        w.reads[i].read(&mut self.units[i], &mut s.out[i])?;
        if let Some(k) = s.out[i].iter().position(|x| !x.is_finite()) {
            return Err(format!(
                "{} = {} at t = {t} s",
                (self.names)(i, w.reads[i].get(k).1),
                s.out[i][k]
            ));
        }
        Ok(())
    }

    fn value(&self, slot: Slot) -> f64 {
        self.s.out[slot.0][slot.1]
    }

    fn grouped(&self, i: usize) -> bool {
        self.w.group.binary_search(&i).is_ok()
    }

    /// One communication step from t to t + h by the scenario's method.
    fn step(&mut self, t: f64, h: f64) -> Result<(), String> {
        match self.sim.method {
            Method::Jacobi => self.jacobi(t, h),
            Method::GaussSeidel => self.gauss_seidel(t, h),
            Method::FixedPoint {
                iterations,
                tolerance,
            } => self.fixed_point(t, h, iterations, tolerance),
            Method::Newton {
                iterations,
                tolerance,
            } => self.newton(t, h, iterations, tolerance),
        }
    }

    fn record(&mut self, t: f64, obs: &mut dyn Observer) -> Result<(), String> {
        if !self.w.text_columns.is_empty() {
            let texts = self
                .w
                .text_columns
                .iter()
                .map(|&(_, u, vr)| self.units[u].get_string(vr))
                .collect::<Result<Vec<_>, _>>()?;
            obs.record_texts(&texts)?;
        }
        let s = &mut self.s;
        s.buf.clear();
        // A String column's slot is out of range: its number is NaN (the text goes above).
        s.buf.extend(
            self.w
                .recorded
                .iter()
                .map(|&(u, k)| s.out[u].get(k).copied().unwrap_or(f64::NAN)),
        );
        obs.record(t, &s.buf)
    }

    /// Copies the String inputs of unit `i` from their sources, as they are now.
    pub(super) fn copy_texts(&mut self, i: usize) -> Result<(), String> {
        for &(from, from_vr, vr) in &self.w.texts_in[i] {
            let text = self.units[from].get_string(from_vr)?;
            self.units[i].set_string(vr, &text)?;
        }
        Ok(())
    }

    /// The unit that ended the simulation (fmi2Discard with fmi2Terminated), if one did.
    fn stopped(&self) -> Option<(usize, f64)> {
        self.units
            .iter()
            .enumerate()
            .find_map(|(u, x)| x.stopped_at().map(|at| (u, at)))
    }

    /// The solvers' and buffers' counts, into the run's statistics.
    fn finish(mut self) -> Stats {
        if let Some(solver) = &self.s.solver {
            self.stats.constraint_unconverged = solver.unconverged;
            self.stats.constraint_evaluations = solver.evaluations;
        }
        if let Some(solver) = &self.s.coupling_solver {
            self.stats.unconverged = solver.unconverged;
            self.stats.sweeps = solver.evaluations;
        }
        self.stats.delay_truncated = self.s.buffers.iter().filter(|b| b.truncated).count();
        self.stats
    }
}

/// Runs the initial propagation (units in initialisation mode), ends their initialisation,
/// then steps from `sim.start` to `sim.stop`, recording every `every` steps.
pub fn run<U: Unit>(
    units: &mut [U],
    w: &Wiring,
    sim: &Simulation,
    every: usize,
    obs: &mut dyn Observer,
    progress: &mut dyn FnMut(usize),
    names: &Namer,
) -> Result<Stats, String> {
    let h = sim.step;
    let mut x = Stepper::new(units, w, sim, names);
    x.initialise()?;
    x.record(sim.start, obs)?;
    let mut recorded_at = sim.start;
    let steps = sim.steps();
    for k in 0..steps {
        let t = sim.start + k as f64 * h;
        let result = x.step(t, h);
        if result.is_err() {
            if let Some((u, at)) = x.stopped() {
                // A normal end: the last row has the stopping unit's outputs at the time it
                // reached and every other unit's as the master last read them.
                x.read(u, at)?;
                if at > recorded_at {
                    x.record(at, obs)?;
                    x.stats.rows += 1;
                }
                x.stats.stopped = Some((x.units[u].name().to_string(), at));
                break;
            }
        }
        result.map_err(|e| {
            if e.contains(" at t = ") {
                e
            } else {
                format!("{e} (step from t = {t} s)")
            }
        })?;
        x.s.have_last = true;
        let t1 = sim.start + (k + 1) as f64 * h;
        x.advance_delays(t1, h);
        x.stats.steps = k + 1;
        let due = (k + 1) % every == 0 || k + 1 == steps;
        if due {
            x.record(t1, obs)?;
            recorded_at = t1;
            x.stats.rows += 1;
        }
        progress(k + 1);
        if crate::interrupt::requested() {
            // The step is complete: record it unless it just was, then stop cleanly.
            if !due {
                x.record(t1, obs)?;
                x.stats.rows += 1;
            }
            x.stats.interrupted = true;
            break;
        }
    }
    Ok(x.finish())
}

impl<U: Unit> Stepper<'_, U> {
    /// The initial propagation in Gauss–Seidel order, inside initialisation mode; then the end
    /// of initialisation, the outputs at the start, and the delay buffers' first samples. A
    /// delayed input starts from its source's present value (the history before the start is
    /// that value).
    fn initialise(&mut self) -> Result<(), String> {
        let (w, start) = (self.w, self.sim.start);
        let during_init = |e: String| format!("{e} (during initialisation, t = {start} s)");
        for &i in &w.order {
            for src in &w.sources[i] {
                let u = match *src {
                    Src::Output { unit, .. } => unit,
                    Src::Delay { d, .. } => w.delays[d].y.0,
                };
                self.read(u, start).map_err(during_init)?;
            }
            for (d, l) in w.delays.iter().enumerate() {
                self.s.windows[d] = Window::constant(self.value(l.y));
            }
            // Texts are read from their sources directly: no numeric read needed for them.
            self.copy_texts(i).map_err(during_init)?;
            if !w.inputs[i].is_empty() {
                let u = self.input_values(i, self.units[i].input_order());
                w.inputs[i]
                    .write(&mut self.units[i], &u)
                    .map_err(during_init)?;
            }
        }
        for u in self.units.iter_mut() {
            u.exit_initialization().map_err(during_init)?;
        }
        for i in 0..self.units.len() {
            self.read(i, start)?;
        }
        // The inputs' values at the start: where a Gauss–Seidel + foh step interpolates from.
        self.s.last_in = (0..self.units.len())
            .map(|i| self.input_values(i, self.units[i].input_order()))
            .collect();
        self.start_delays();
        Ok(())
    }
}
