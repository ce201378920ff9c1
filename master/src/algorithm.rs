//! The master algorithms over [`Unit`]s: fixed-step Jacobi and Gauss–Seidel with zero- or
//! first-order hold, iterative (strong) coupling with rollback, and the two couplings ordinary
//! masters lack: delay buffers and holonomic constraints. The exact call sequence is the
//! contract in `scenarios/README.md`, which the independent Python master reproduces.

use crate::constraint::Solver;
use crate::delay::{self, DelayBuffer, Sample, Window};
use crate::model_description::Type;
use crate::recorder::Observer;
use crate::scenario::{
    Algorithm, Connection, Constraint, Delay, DelayKind, Extrapolation, Iteration, Recorded,
    Simulation,
};
use crate::slave::{Slot as StateSlot, Unit, Vars};

/// Where an input's value comes from.
#[derive(Clone, Copy, Debug)]
enum Src {
    /// gain · (a unit's read k) + offset.
    Output {
        unit: usize,
        k: usize,
        gain: f64,
        offset: f64,
    },
    /// gain · (delay buffer d's value) + offset.
    Delay { d: usize, gain: f64, offset: f64 },
}

/// A read slot: (unit, index in its reads).
type Slot = (usize, usize);

struct DelayLink {
    y: Slot,
    dy: Option<Slot>,
    /// Angle and its rate (angle kind).
    angle: Option<(Slot, Option<Slot>)>,
    kind: delay::Kind,
}

struct ConstraintLink {
    terms: Vec<(f64, Slot, Option<Slot>)>,
    constant: f64,
    multipliers: Vec<(f64, usize, u32)>,
    tolerance: f64,
}

/// Everything the loop needs about the coupling, precomputed once.
pub struct Coupling {
    /// Per unit: the variables read after each step.
    reads: Vec<Vars>,
    /// Per unit: its driven inputs and where each comes from.
    inputs: Vec<Vars>,
    sources: Vec<Vec<Src>>,
    recorded: Vec<Slot>,
    /// Connected source outputs: the iterative coupling's convergence test.
    coupled: Vec<Slot>,
    delays: Vec<DelayLink>,
    constraints: Vec<ConstraintLink>,
    /// Units receiving a constraint multiplier: stepped together by the constraint solver.
    group: Vec<usize>,
    order: Vec<usize>,
    /// Per unit: whether a delay drives one of its inputs.
    delayed_inputs: Vec<bool>,
    /// Per unit and input: the source is stepped before the unit in the Gauss–Seidel order
    /// (it holds its t_{k+1} value when the input is set).
    stepped_before: Vec<Vec<bool>>,
}

/// The coupling elements of a scenario.
pub struct Elements<'a> {
    pub connections: &'a [Connection],
    pub delays: &'a [Delay],
    pub constraints: &'a [Constraint],
    pub recorded: &'a [Recorded],
    pub order: &'a [usize],
}

impl Coupling {
    pub fn new(n: usize, e: &Elements) -> Self {
        let mut reads: Vec<Vars> = vec![Vars::new(); n];
        let mut typed_slot = |unit: usize, ty: Type, vr: u32| -> Slot {
            (unit, reads[unit].position_or_push(ty, vr))
        };
        let mut inputs = vec![Vars::new(); n];
        let mut sources = vec![Vec::new(); n];
        let mut coupled = Vec::new();
        for c in e.connections {
            let (unit, k) = typed_slot(c.from.0, c.types.0, c.from.1);
            coupled.push((unit, k));
            inputs[c.to.0].push(c.types.1, c.to.1);
            sources[c.to.0].push(Src::Output {
                unit,
                k,
                gain: c.gain,
                offset: c.offset,
            });
        }
        let mut slot = |unit: usize, vr: u32| typed_slot(unit, Type::Real, vr);
        let mut delays = Vec::new();
        for (d, x) in e.delays.iter().enumerate() {
            assert!(
                x.params.is_empty(),
                "{}: parameter fields must be evaluated first (Delay::evaluated)",
                x.label
            );
            let y = slot(x.from.0, x.from.1);
            let dy = x.from_rate.map(|vr| slot(x.from.0, vr));
            let (kind, angle) = match &x.kind {
                DelayKind::Time(tau) => (delay::Kind::Fixed { tau: *tau }, None),
                DelayKind::Angle {
                    var,
                    rate,
                    delta,
                    reach,
                    rule,
                } => {
                    let a = slot(var.0, var.1);
                    let da = rate.map(|vr| slot(var.0, vr));
                    (
                        delay::Kind::Angle {
                            delta: *delta,
                            reach: *reach,
                            rule: *rule,
                        },
                        Some((a, da)),
                    )
                }
            };
            delays.push(DelayLink { y, dy, angle, kind });
            inputs[x.to.0].push(Type::Real, x.to.1);
            sources[x.to.0].push(Src::Delay {
                d,
                gain: x.gain,
                offset: x.offset,
            });
        }
        let mut delayed_inputs = vec![false; n];
        for x in e.delays {
            delayed_inputs[x.to.0] = true;
        }
        let mut group = Vec::new();
        let mut constraints = Vec::new();
        for c in e.constraints {
            assert!(
                c.factors.iter().all(Vec::is_empty) && c.constant_terms.is_empty(),
                "{}: parameter factors must be evaluated first (Constraint::evaluated)",
                c.label
            );
            let terms = c
                .terms
                .iter()
                .map(|&(coef, u, vr, rate)| (coef, slot(u, vr), rate.map(|r| slot(u, r))))
                .collect();
            group.extend(c.multipliers.iter().map(|m| m.1));
            constraints.push(ConstraintLink {
                terms,
                constant: c.constant,
                multipliers: c.multipliers.clone(),
                tolerance: c.tolerance,
            });
        }
        // Units whose outputs the constraints read are stepped with the group, too.
        for c in &constraints {
            group.extend(c.terms.iter().map(|t| t.1 .0));
        }
        group.sort_unstable();
        group.dedup();
        let recorded = e
            .recorded
            .iter()
            .map(|r| typed_slot(r.instance, r.ty, r.vr))
            .collect();
        coupled.sort_unstable();
        coupled.dedup();
        // Gauss–Seidel position of each unit: the constraint group steps where its first
        // member stands.
        let mut pos = vec![usize::MAX; n];
        let first_grouped = e.order.iter().position(|u| group.binary_search(u).is_ok());
        for (k, &u) in e.order.iter().enumerate() {
            pos[u] = if group.binary_search(&u).is_ok() {
                first_grouped.unwrap_or(k)
            } else {
                k
            };
        }
        let stepped_before = (0..n)
            .map(|i| {
                sources[i]
                    .iter()
                    .map(|src| matches!(*src, Src::Output { unit, .. } if pos[unit] < pos[i]))
                    .collect()
            })
            .collect();
        Coupling {
            reads,
            inputs,
            sources,
            recorded,
            coupled,
            delays,
            constraints,
            group,
            order: e.order.to_vec(),
            delayed_inputs,
            stepped_before,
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
    solver: Option<Solver>,
    /// The Newton coupling's solver (its Jacobian carries over steps).
    coupling_solver: Option<Solver>,
    buf: Vec<f64>,
    scratch: Vec<f64>,
    slopes: Vec<f64>,
    start_values: Vec<f64>,
}

/// Names a unit's read for messages.
pub type Namer<'a> = dyn Fn(usize, u32) -> String + 'a;

fn read<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    s: &mut State,
    i: usize,
    t: f64,
    names: &Namer,
) -> Result<(), String> {
    c.reads[i].read(&mut units[i], &mut s.out[i])?;
    if let Some(k) = s.out[i].iter().position(|x| !x.is_finite()) {
        return Err(format!(
            "{} = {} at t = {t} s",
            names(i, c.reads[i].get(k).1),
            s.out[i][k]
        ));
    }
    Ok(())
}

fn value(s: &State, slot: Slot) -> f64 {
    s.out[slot.0][slot.1]
}

/// Input values of unit `i` from the current outputs and delayed signals, into `into`. A
/// delayed input takes its value at the step start where the unit interpolates inputs
/// (`order` ≥ 1, its derivatives follow in [`set_inputs`]), else its mean over the step.
fn input_values_into(c: &Coupling, s: &State, i: usize, order: u32, into: &mut Vec<f64>) {
    into.clear();
    into.extend(c.sources[i].iter().map(|src| match *src {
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

fn input_values(c: &Coupling, s: &State, i: usize, order: u32) -> Vec<f64> {
    let mut v = Vec::with_capacity(c.sources[i].len());
    input_values_into(c, s, i, order, &mut v);
    v
}

/// Sets unit `i`'s inputs; with first-order hold also their slopes since the last set. In a
/// Gauss–Seidel step (`gs`) with first-order hold, an input whose source is already stepped is
/// interpolated instead of extrapolated: value u(t_k) (the source's value the last set saw, or
/// its value at the start for k = 0) and slope (u(t_{k+1}) − u(t_k))/h, where the unit
/// interpolates inputs (else it holds u(t_{k+1})). Delayed inputs need no extrapolation (their signal over the step is in the buffer): a unit that
/// interpolates gets the window's quadratic (or, taking slopes only, the line with the window's
/// mean), one that does not holds the mean, whatever the extrapolation.
fn set_inputs<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    s: &mut State,
    i: usize,
    h: f64,
    foh: bool,
    gs: bool,
) -> Result<(), String> {
    if c.inputs[i].is_empty() {
        return Ok(());
    }
    let order = units[i].input_order();
    // The step loop's hot path: reuse the buffers, allocate nothing.
    let mut u = std::mem::take(&mut s.scratch);
    input_values_into(c, s, i, order, &mut u);
    let stepped = &c.stepped_before[i];
    let interpolate = gs && foh && order > 0 && stepped.iter().any(|&b| b);
    if interpolate {
        // Stepped sources start the step at their t_k value (discrete inputs cannot ramp).
        s.start_values.clear();
        s.start_values.extend((0..u.len()).map(|j| {
            if stepped[j] && c.inputs[i].is_real(j) {
                s.last_in[i][j]
            } else {
                u[j]
            }
        }));
        c.inputs[i].write(&mut units[i], &s.start_values)?;
    } else {
        c.inputs[i].write(&mut units[i], &u)?;
    }
    let delayed = order > 0 && c.delayed_inputs[i];
    if foh || delayed {
        s.slopes.clear();
        let extrapolate = foh && s.have_last;
        for (j, src) in c.sources[i].iter().enumerate() {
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
        c.inputs[i].write_slopes(&mut units[i], &s.slopes)?;
        if delayed && order >= 2 {
            s.slopes.clear();
            s.slopes.extend(c.sources[i].iter().map(|src| match *src {
                Src::Delay { d, gain, .. } => gain * s.windows[d].quadratic().1,
                Src::Output { .. } => 0.0,
            }));
            c.inputs[i].write_derivatives(&mut units[i], 2, &s.slopes)?;
        }
    }
    s.scratch = std::mem::replace(&mut s.last_in[i], u);
    Ok(())
}

fn record(c: &Coupling, s: &mut State, t: f64, obs: &mut dyn Observer) -> Result<(), String> {
    s.buf.clear();
    s.buf.extend(c.recorded.iter().map(|&(u, k)| s.out[u][k]));
    obs.record(t, &s.buf)
}

/// The current sample of delay `d`'s source; rates the FMU lacks come from the last sample.
fn sample(c: &Coupling, s: &State, d: usize, t: f64) -> Sample {
    let l = &c.delays[d];
    let prev = s.now.get(d);
    let fd = |x: f64, px: f64, pt: f64| if t > pt { (x - px) / (t - pt) } else { 0.0 };
    let y = value(s, l.y);
    let dy = match (l.dy, prev) {
        (Some(k), _) => value(s, k),
        (None, Some(p)) => fd(y, p.y, p.t),
        (None, None) => 0.0,
    };
    let (a, da) = match l.angle {
        None => (0.0, 0.0),
        Some((ka, kda)) => {
            let a = value(s, ka);
            let da = match (kda, prev) {
                (Some(k), _) => value(s, k),
                (None, Some(p)) => fd(a, p.a, p.t),
                (None, None) => 0.0,
            };
            (a, da)
        }
    };
    Sample { t, y, dy, a, da }
}

/// Records the accepted point in every delay buffer and looks up the delayed signals over the
/// next step. The angle's curvature for the window's extrapolation is the difference of its
/// last two rates (O(h), enough for an O(h³) angle over the step).
fn advance_delays(c: &Coupling, s: &mut State, t: f64, h: f64) {
    for d in 0..c.delays.len() {
        let x = sample(c, s, d, t);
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

/// Steps the constraint group from t to t + h with multipliers that meet every constraint at
/// the step's end (the units' other inputs already set).
fn solve_constraints<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    s: &mut State,
    t: f64,
    h: f64,
    names: &Namer,
) -> Result<(), String> {
    let rate_mode = c
        .constraints
        .iter()
        .all(|k| k.terms.iter().all(|t| t.2.is_some()))
        && c.group.iter().all(|&u| units[u].can_interpolate());
    let per = if rate_mode { 2 } else { 1 };
    let n = per * c.constraints.len();
    let mut solver = s.solver.take().unwrap_or_else(|| Solver::new(n));
    let mut tol = Vec::with_capacity(n);
    for k in &c.constraints {
        tol.push(k.tolerance);
        if rate_mode {
            tol.push(k.tolerance / h);
        }
    }
    for &u in &c.group {
        units[u].save(StateSlot::Constraint)?;
    }
    let mut fresh = true;
    let result = {
        let mut eval = |p: &[f64]| -> Result<Vec<f64>, String> {
            if !fresh {
                for &u in &c.group {
                    units[u].restore(StateSlot::Constraint)?;
                }
            }
            fresh = false;
            for (j, k) in c.constraints.iter().enumerate() {
                let (l0, l1) = if rate_mode {
                    (p[2 * j], p[2 * j + 1])
                } else {
                    (p[j], 0.0)
                };
                for &(g, u, vr) in &k.multipliers {
                    units[u].set(&[vr], &[g * l0])?;
                    if rate_mode {
                        units[u].set_slopes(&[vr], &[g * l1])?;
                    }
                }
            }
            for &u in &c.group {
                units[u].do_step(t, h)?;
            }
            for &u in &c.group {
                read(units, c, s, u, t + h, names)?;
            }
            let mut r = Vec::with_capacity(n);
            for k in &c.constraints {
                r.push(
                    k.constant
                        + k.terms
                            .iter()
                            .map(|&(coef, y, _)| coef * value(s, y))
                            .sum::<f64>(),
                );
                if rate_mode {
                    r.push(
                        k.terms
                            .iter()
                            .map(|&(coef, _, dy)| coef * dy.map_or(0.0, |d| value(s, d)))
                            .sum(),
                    );
                }
            }
            Ok(r)
        };
        solver.solve(h, rate_mode, &tol, &mut eval)
    };
    s.solver = Some(solver);
    result
}

/// Inputs that run linearly from `start` (at t_k) to `target` (at t_k + h): value and slope
/// where the unit interpolates inputs, else the target held over the step. Discrete (Integer,
/// Boolean) inputs cannot ramp: they take the target.
fn ramp<U: Unit>(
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

/// Steps every unit from t to t + h with its inputs as set (the constraint group through the
/// constraint solver) and reads all outputs at t + h.
fn advance<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    s: &mut State,
    t: f64,
    h: f64,
    names: &Namer,
) -> Result<(), String> {
    let grouped = |i: usize| c.group.binary_search(&i).is_ok();
    for i in (0..units.len()).filter(|&i| !grouped(i)) {
        units[i].do_step(t, h)?;
    }
    if !c.group.is_empty() {
        solve_constraints(units, c, s, t, h, names)?;
    }
    for i in (0..units.len()).filter(|&i| !grouped(i)) {
        read(units, c, s, i, t + h, names)?;
    }
    Ok(())
}

/// One step of the non-iterative algorithms.
fn step<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    s: &mut State,
    t: f64,
    h: f64,
    sim: &Simulation,
    names: &Namer,
) -> Result<(), String> {
    let n = units.len();
    let foh = sim.extrapolation == Extrapolation::Foh;
    let grouped = |i: usize| c.group.binary_search(&i).is_ok();
    match sim.algorithm {
        Algorithm::Jacobi => {
            for i in 0..n {
                set_inputs(units, c, s, i, h, foh, false)?;
            }
            advance(units, c, s, t, h, names)?;
        }
        Algorithm::GaussSeidel => {
            let mut group_done = false;
            for &i in &c.order {
                if grouped(i) {
                    if !group_done {
                        for &g in &c.group {
                            set_inputs(units, c, s, g, h, foh, true)?;
                        }
                        solve_constraints(units, c, s, t, h, names)?;
                        group_done = true;
                    }
                    continue;
                }
                set_inputs(units, c, s, i, h, foh, true)?;
                units[i].do_step(t, h)?;
                read(units, c, s, i, t + h, names)?;
            }
        }
    }
    Ok(())
}

/// Runs the initial propagation (units in initialisation mode), ends their initialisation,
/// then steps from `sim.start` to `sim.stop`, recording every `every` steps.
pub fn run<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    sim: &Simulation,
    every: usize,
    obs: &mut dyn Observer,
    progress: &mut dyn FnMut(usize),
    names: &Namer,
) -> Result<Stats, String> {
    let n = units.len();
    let h = sim.step;
    let mut s = State {
        out: c.reads.iter().map(|r| vec![0.0; r.len()]).collect(),
        last_in: vec![Vec::new(); n],
        have_last: false,
        buffers: Vec::new(),
        now: Vec::new(),
        windows: vec![Window::default(); c.delays.len()],
        solver: None,
        coupling_solver: None,
        buf: Vec::new(),
        scratch: Vec::new(),
        slopes: Vec::new(),
        start_values: Vec::new(),
    };
    // Initial propagation in Gauss–Seidel order, inside initialisation mode. A delayed input
    // starts from its source's present value (the history before the start is that value).
    let during_init = |e: String| format!("{e} (during initialisation, t = {} s)", sim.start);
    for &i in &c.order {
        for src in &c.sources[i] {
            let u = match *src {
                Src::Output { unit, .. } => unit,
                Src::Delay { d, .. } => c.delays[d].y.0,
            };
            read(units, c, &mut s, u, sim.start, names).map_err(during_init)?;
        }
        for (d, l) in c.delays.iter().enumerate() {
            s.windows[d] = Window::constant(value(&s, l.y));
        }
        if !c.inputs[i].is_empty() {
            let u = input_values(c, &s, i, units[i].input_order());
            c.inputs[i].write(&mut units[i], &u).map_err(during_init)?;
        }
    }
    for u in units.iter_mut() {
        u.exit_initialization().map_err(during_init)?;
    }
    for i in 0..n {
        read(units, c, &mut s, i, sim.start, names)?;
    }
    // The inputs' values at the start: where a Gauss–Seidel + foh step interpolates from.
    let start_in: Vec<Vec<f64>> = units
        .iter()
        .enumerate()
        .map(|(i, u)| input_values(c, &s, i, u.input_order()))
        .collect();
    s.last_in = start_in;
    for d in 0..c.delays.len() {
        let x = sample(c, &s, d, sim.start);
        s.buffers.push(DelayBuffer::new(c.delays[d].kind, x));
        s.now.push(x);
        s.windows[d] = s.buffers[d].window(&x, 0.0, h);
    }
    record(c, &mut s, sim.start, obs)?;
    let mut recorded_at = sim.start;
    let mut stats = Stats::default();
    let steps = ((sim.stop - sim.start) / h).round() as usize;
    for k in 0..steps {
        let t = sim.start + k as f64 * h;
        let result = if sim.iterations > 1 && sim.iteration == Iteration::Newton {
            newton(units, c, &mut s, t, h, sim, names)
        } else if sim.iterations > 1 {
            iterate(units, c, &mut s, t, h, sim, &mut stats, names)
        } else {
            step(units, c, &mut s, t, h, sim, names)
        };
        if result.is_err() {
            if let Some((u, at)) = units
                .iter()
                .enumerate()
                .find_map(|(u, x)| x.stopped_at().map(|at| (u, at)))
            {
                // A normal end: the last row has the stopping unit's outputs at the time it
                // reached and every other unit's as the master last read them.
                read(units, c, &mut s, u, at, names)?;
                if at > recorded_at {
                    record(c, &mut s, at, obs)?;
                    stats.rows += 1;
                }
                stats.stopped = Some((units[u].name().to_string(), at));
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
        s.have_last = true;
        let t1 = sim.start + (k + 1) as f64 * h;
        advance_delays(c, &mut s, t1, h);
        stats.steps = k + 1;
        if (k + 1) % every == 0 || k + 1 == steps {
            record(c, &mut s, t1, obs)?;
            recorded_at = t1;
            stats.rows += 1;
        }
        progress(k + 1);
        if crate::interrupt::requested() {
            // The step is complete: record it unless it just was, then stop cleanly.
            if (k + 1) % every != 0 && k + 1 != steps {
                record(c, &mut s, t1, obs)?;
                stats.rows += 1;
            }
            stats.interrupted = true;
            break;
        }
    }
    if let Some(solver) = &s.solver {
        stats.constraint_unconverged = solver.unconverged;
        stats.constraint_evaluations = solver.evaluations;
    }
    if let Some(solver) = &s.coupling_solver {
        stats.unconverged = solver.unconverged;
        stats.sweeps = solver.evaluations;
    }
    stats.delay_truncated = s.buffers.iter().filter(|b| b.truncated).count();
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
    names: &Namer,
) -> Result<(), String> {
    let n = units.len();
    for u in units.iter_mut() {
        u.save(StateSlot::Step)?;
    }
    let start_inputs: Vec<Vec<f64>> = (0..n)
        .map(|i| input_values(c, s, i, units[i].input_order()))
        .collect();
    let mut previous: Option<Vec<f64>> = None;
    for sweep in 0..sim.iterations {
        stats.sweeps += 1;
        if sweep > 0 {
            // Inputs run linearly from their t_k value to the latest sweep's t_{k+1} value.
            let target: Vec<Vec<f64>> = (0..n)
                .map(|i| input_values(c, s, i, units[i].input_order()))
                .collect();
            for i in 0..n {
                units[i].restore(StateSlot::Step)?;
                if c.inputs[i].is_empty() {
                    continue;
                }
                // Delayed inputs keep their signal over the step (not a ramp to themselves).
                let order = units[i].input_order();
                let mut target = target[i].clone();
                if order > 0 {
                    for (j, src) in c.sources[i].iter().enumerate() {
                        if let Src::Delay { d, gain, .. } = *src {
                            let w = &s.windows[d];
                            let slope = if order >= 2 {
                                w.quadratic().0
                            } else {
                                w.linear_slope()
                            };
                            target[j] = start_inputs[i][j] + gain * slope * h;
                        }
                    }
                }
                ramp(&mut units[i], &c.inputs[i], &start_inputs[i], &target, h)?;
                if order >= 2 && c.delayed_inputs[i] {
                    let second: Vec<f64> = c.sources[i]
                        .iter()
                        .map(|src| match *src {
                            Src::Delay { d, gain, .. } => gain * s.windows[d].quadratic().1,
                            Src::Output { .. } => 0.0,
                        })
                        .collect();
                    c.inputs[i].write_derivatives(&mut units[i], 2, &second)?;
                }
            }
        } else {
            // The first sweep is an ordinary step with the scenario's extrapolation.
            let foh = sim.extrapolation == Extrapolation::Foh;
            for i in 0..n {
                set_inputs(units, c, s, i, h, foh, false)?;
            }
        }
        advance(units, c, s, t, h, names)?;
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

/// One step with Newton coupling: the unknowns are the end-of-step values of every input driven
/// by a connection; each input runs linearly from its t_k value to its unknown over the step
/// (held at the unknown where the unit cannot interpolate); the residual is unknown minus what
/// the outputs at t_{k+1} give. Delayed inputs are set as in an ordinary step.
fn newton<U: Unit>(
    units: &mut [U],
    c: &Coupling,
    s: &mut State,
    t: f64,
    h: f64,
    sim: &Simulation,
    names: &Namer,
) -> Result<(), String> {
    let n = units.len();
    let foh = sim.extrapolation == Extrapolation::Foh;
    // Ordinary inputs first (values at t_k, foh slopes): the delayed ones keep these.
    for i in 0..n {
        set_inputs(units, c, s, i, h, foh, false)?;
    }
    let start: Vec<Vec<f64>> = (0..n).map(|i| s.last_in[i].clone()).collect();
    // The unknowns: (unit, input index) of connection-driven inputs.
    let slots: Vec<(usize, usize)> = (0..n)
        .flat_map(|i| {
            c.sources[i]
                .iter()
                .enumerate()
                // Discrete inputs are not unknowns: they keep their values at t_k.
                .filter(move |(j, src)| {
                    matches!(src, Src::Output { .. }) && c.inputs[i].is_real(*j)
                })
                .map(move |(j, _)| (i, j))
        })
        .collect();
    if slots.is_empty() {
        return advance(units, c, s, t, h, names);
    }
    for u in units.iter_mut() {
        u.save(StateSlot::Step)?;
    }
    let mut solver = s
        .coupling_solver
        .take()
        .unwrap_or_else(|| Solver::new(slots.len()));
    // Guess: the inputs held at their t_k values.
    let guess: Vec<f64> = slots.iter().map(|&(i, j)| start[i][j]).collect();
    solver.set_unknowns(&guess);
    let tol: Vec<f64> = guess
        .iter()
        .map(|g| sim.tolerance * (1.0 + g.abs()))
        .collect();
    let mut fresh = true;
    let result = {
        let mut eval = |p: &[f64]| -> Result<Vec<f64>, String> {
            if !fresh {
                for u in units.iter_mut() {
                    u.restore(StateSlot::Step)?;
                }
            }
            fresh = false;
            for i in 0..n {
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
                    let (ty, vr) = c.inputs[i].get(j);
                    vars.push(ty, vr);
                }
                let u0: Vec<f64> = ks.iter().map(|&(j, _)| start[i][j]).collect();
                let target: Vec<f64> = ks.iter().map(|&(_, v)| v).collect();
                ramp(&mut units[i], &vars, &u0, &target, h)?;
            }
            advance(units, c, s, t, h, names)?;
            Ok(slots
                .iter()
                .zip(p)
                .map(|(&(i, j), &v)| match c.sources[i][j] {
                    Src::Output {
                        unit,
                        k,
                        gain,
                        offset,
                    } => v - (gain * s.out[unit][k] + offset),
                    Src::Delay { .. } => 0.0,
                })
                .collect())
        };
        solver.solve(h, false, &tol, &mut eval)
    };
    s.coupling_solver = Some(solver);
    result
}
