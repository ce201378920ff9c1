//! The master algorithms over [`Unit`]s: fixed-step Jacobi and Gauss–Seidel with zero- or
//! first-order hold, and iterative (strong) coupling with rollback. The exact call sequence is
//! the contract in `scenarios/README.md`, which the independent Python master reproduces.

use crate::recorder::Observer;
use crate::scenario::{Algorithm, Connection, Extrapolation, Recorded, Simulation};
use crate::slave::Unit;

/// Everything the loop needs about the coupling, precomputed once: for each unit the value
/// references it reads and where its inputs come from.
pub struct Coupling {
    /// Per unit: the output value references read after each step (sources and recorded).
    reads: Vec<Vec<u32>>,
    /// Per unit: input value references and, for each, (source unit, index in its reads, gain, offset).
    inputs: Vec<Vec<u32>>,
    sources: Vec<Vec<(usize, usize, f64, f64)>>,
    /// Recorded variables as (unit, index in its reads).
    recorded: Vec<(usize, usize)>,
    /// Connected source outputs as (unit, index in its reads): the iteration's convergence test.
    coupled: Vec<(usize, usize)>,
    order: Vec<usize>,
}

impl Coupling {
    pub fn new(
        n: usize,
        connections: &[Connection],
        recorded: &[Recorded],
        order: &[usize],
    ) -> Self {
        let mut reads: Vec<Vec<u32>> = vec![Vec::new(); n];
        let slot = |reads: &mut Vec<Vec<u32>>, unit: usize, vr: u32| -> usize {
            match reads[unit].iter().position(|&v| v == vr) {
                Some(i) => i,
                None => {
                    reads[unit].push(vr);
                    reads[unit].len() - 1
                }
            }
        };
        let mut inputs = vec![Vec::new(); n];
        let mut sources = vec![Vec::new(); n];
        for c in connections {
            let k = slot(&mut reads, c.from.0, c.from.1);
            inputs[c.to.0].push(c.to.1);
            sources[c.to.0].push((c.from.0, k, c.gain, c.offset));
        }
        let recorded = recorded
            .iter()
            .map(|r| (r.instance, slot(&mut reads, r.instance, r.vr)))
            .collect();
        let mut coupled: Vec<(usize, usize)> = sources
            .iter()
            .flatten()
            .map(|&(u, k, _, _)| (u, k))
            .collect();
        coupled.sort_unstable();
        coupled.dedup();
        Coupling {
            reads,
            inputs,
            sources,
            recorded,
            coupled,
            order: order.to_vec(),
        }
    }
}

/// What a run did.
#[derive(Debug, Default)]
pub struct Stats {
    pub steps: usize,
    pub rows: usize,
    /// Iterative coupling: steps whose sweeps hit the cap without converging.
    pub unconverged: usize,
    pub sweeps: usize,
}

struct State {
    /// Latest values of each unit's reads.
    out: Vec<Vec<f64>>,
    /// Inputs last set (for first-order hold slopes) and scratch.
    last_in: Vec<Vec<f64>>,
    have_last: bool,
    buf: Vec<f64>,
}

fn read<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    s: &mut State,
    i: usize,
    t: f64,
    names: &dyn Fn(usize, u32) -> String,
) -> Result<(), String> {
    units[i].get(&c.reads[i], &mut s.out[i])?;
    if let Some(k) = s.out[i].iter().position(|x| !x.is_finite()) {
        return Err(format!(
            "{} = {} at t = {t} s",
            names(i, c.reads[i][k]),
            s.out[i][k]
        ));
    }
    Ok(())
}

/// Input values of unit `i` from the current outputs.
fn input_values(c: &Coupling, s: &State, i: usize) -> Vec<f64> {
    c.sources[i]
        .iter()
        .map(|&(u, k, g, o)| g * s.out[u][k] + o)
        .collect()
}

/// Sets unit `i`'s inputs; with first-order hold also their slopes since the last set.
fn set_inputs<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    s: &mut State,
    i: usize,
    h: f64,
    foh: bool,
) -> Result<(), String> {
    if c.inputs[i].is_empty() {
        return Ok(());
    }
    let u = input_values(c, s, i);
    units[i].set(&c.inputs[i], &u)?;
    if foh {
        let slopes: Vec<f64> = if s.have_last {
            u.iter()
                .zip(&s.last_in[i])
                .map(|(a, b)| (a - b) / h)
                .collect()
        } else {
            vec![0.0; u.len()]
        };
        units[i].set_slopes(&c.inputs[i], &slopes)?;
    }
    s.last_in[i] = u;
    Ok(())
}

fn record(c: &Coupling, s: &mut State, t: f64, obs: &mut dyn Observer) -> Result<(), String> {
    s.buf.clear();
    s.buf.extend(c.recorded.iter().map(|&(u, k)| s.out[u][k]));
    obs.record(t, &s.buf)
}

/// Runs the initial propagation (units in initialisation mode), then `exit` initialises them;
/// then steps from `sim.start` to `sim.stop`, recording every `every` steps.
#[allow(clippy::too_many_arguments)]
pub fn run<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    sim: &Simulation,
    every: usize,
    exit_init: &mut dyn FnMut(&mut [U]) -> Result<(), String>,
    obs: &mut dyn Observer,
    progress: &mut dyn FnMut(usize),
    names: &dyn Fn(usize, u32) -> String,
) -> Result<Stats, String> {
    let n = units.len();
    let h = sim.step;
    let foh = sim.extrapolation == Extrapolation::Foh;
    let mut s = State {
        out: c.reads.iter().map(|r| vec![0.0; r.len()]).collect(),
        last_in: vec![Vec::new(); n],
        have_last: false,
        buf: Vec::new(),
    };
    // Initial propagation in Gauss–Seidel order, inside initialisation mode.
    let during_init = |e: String| format!("{e} (during initialisation, t = {} s)", sim.start);
    for &i in &c.order {
        for &(u, _, _, _) in &c.sources[i] {
            read(units, c, &mut s, u, sim.start, names).map_err(during_init)?;
        }
        if !c.inputs[i].is_empty() {
            let u = input_values(c, &s, i);
            units[i].set(&c.inputs[i], &u).map_err(during_init)?;
        }
    }
    exit_init(units).map_err(during_init)?;
    for i in 0..n {
        read(units, c, &mut s, i, sim.start, names)?;
    }
    record(c, &mut s, sim.start, obs)?;
    let mut stats = Stats::default();
    let steps = ((sim.stop - sim.start) / h).round() as usize;
    for k in 0..steps {
        let t = sim.start + k as f64 * h;
        let mut one_step = || -> Result<(), String> {
            if sim.iterations > 1 {
                iterate(units, c, &mut s, t, h, sim, &mut stats, names)?;
            } else {
                match sim.algorithm {
                    Algorithm::Jacobi => {
                        for i in 0..n {
                            set_inputs(units, c, &mut s, i, h, foh)?;
                        }
                        for u in units.iter_mut() {
                            u.do_step(t, h)?;
                        }
                        for i in 0..n {
                            read(units, c, &mut s, i, t + h, names)?;
                        }
                    }
                    Algorithm::GaussSeidel => {
                        for &i in &c.order {
                            set_inputs(units, c, &mut s, i, h, foh)?;
                            units[i].do_step(t, h)?;
                            read(units, c, &mut s, i, t + h, names)?;
                        }
                    }
                }
            }
            s.have_last = true;
            Ok(())
        };
        one_step().map_err(|e| {
            if e.contains(" at t = ") {
                e
            } else {
                format!("{e} (step from t = {t} s)")
            }
        })?;
        stats.steps = k + 1;
        if (k + 1) % every == 0 || k + 1 == steps {
            record(c, &mut s, sim.start + (k + 1) as f64 * h, obs)?;
            stats.rows += 1;
        }
        progress(k + 1);
    }
    Ok(stats)
}

/// One iteratively coupled step (Jacobi sweeps with rollback).
#[allow(clippy::too_many_arguments)]
fn iterate<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    s: &mut State,
    t: f64,
    h: f64,
    sim: &Simulation,
    stats: &mut Stats,
    names: &dyn Fn(usize, u32) -> String,
) -> Result<(), String> {
    let n = units.len();
    for u in units.iter_mut() {
        u.save()?;
    }
    let start_inputs: Vec<Vec<f64>> = (0..n).map(|i| input_values(c, s, i)).collect();
    let mut previous: Option<Vec<f64>> = None;
    for sweep in 0..sim.iterations {
        stats.sweeps += 1;
        if sweep > 0 {
            // Inputs run linearly from their t_k value to the latest sweep's t_{k+1} value.
            let target: Vec<Vec<f64>> = (0..n).map(|i| input_values(c, s, i)).collect();
            for i in 0..n {
                units[i].restore()?;
                if c.inputs[i].is_empty() {
                    continue;
                }
                if units[i].can_interpolate() {
                    units[i].set(&c.inputs[i], &start_inputs[i])?;
                    let slopes: Vec<f64> = target[i]
                        .iter()
                        .zip(&start_inputs[i])
                        .map(|(b, a)| (b - a) / h)
                        .collect();
                    units[i].set_slopes(&c.inputs[i], &slopes)?;
                } else {
                    units[i].set(&c.inputs[i], &target[i])?;
                }
            }
        } else {
            // The first sweep is an ordinary step with the scenario's extrapolation.
            let foh = sim.extrapolation == Extrapolation::Foh;
            for i in 0..n {
                set_inputs(units, c, s, i, h, foh)?;
            }
        }
        for u in units.iter_mut() {
            u.do_step(t, h)?;
        }
        for i in 0..n {
            read(units, c, s, i, t + h, names)?;
        }
        let now: Vec<f64> = c.coupled.iter().map(|&(u, k)| s.out[u][k]).collect();
        if let Some(before) = &previous {
            let converged = now
                .iter()
                .zip(before)
                .all(|(y, y0)| (y - y0).abs() <= sim.tolerance * (1.0 + y.abs()));
            if converged {
                return Ok(());
            }
        }
        previous = Some(now);
    }
    stats.unconverged += 1;
    Ok(())
}
