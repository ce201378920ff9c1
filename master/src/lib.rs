//! The drillcosim master: imports FMI 2.0 FMUs (safe unzip, typed modelDescription, dynamic
//! loading) and couples them by the algorithms of `scenarios/README.md`. It knows FMI, not
//! drilling.

pub mod algorithm;
pub mod analyze;
pub mod binary_check;
pub mod constraint;
pub mod delay;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_file;
pub mod interrupt;
pub mod model_description;
pub mod model_description3;
pub mod recorder;
pub mod scenario;
pub mod slave;
pub mod slave3;
pub mod sweep;
pub mod toml_lines;

use recorder::{CsvRecorder, Observer};
use scenario::Plan;
use slave::{AnySlave, Timed};
use std::path::Path;

/// Runs a resolved plan, streaming results to `out`. `progress(k)` after each step k.
pub fn run(
    plan: &Plan,
    out: &Path,
    progress: &mut dyn FnMut(usize),
) -> Result<algorithm::Stats, String> {
    run_with(plan, &[], out, progress)
}

/// As [`run`], with start values overriding the scenario's (a sweep's parameter point).
pub fn run_with(
    plan: &Plan,
    overrides: &[scenario::Override],
    out: &Path,
    progress: &mut dyn FnMut(usize),
) -> Result<algorithm::Stats, String> {
    run_with_end_state(plan, overrides, out, progress).map(|(stats, _)| stats)
}

/// As [`run_with`], and returns the end values of every instance's continuous states (the
/// variables its `derivative` attributes name, i.e. the ModelStructure's states) as
/// `("instance.variable", value)`: what a continuation sweep starts the next point from. Only
/// the continuous states are carried: an FMU's other internal memory starts afresh.
pub fn run_with_end_state(
    plan: &Plan,
    overrides: &[scenario::Override],
    out: &Path,
    progress: &mut dyn FnMut(usize),
) -> Result<(algorithm::Stats, Vec<(String, f64)>), String> {
    run_timed(plan, &plan.sim, overrides, out, progress)
}

/// As [`run_with_end_state`] with the simulation settings `sim` in place of the scenario's
/// (a sweep point with its own step and stop time).
pub fn run_timed(
    plan: &Plan,
    sim: &scenario::Simulation,
    overrides: &[scenario::Override],
    out: &Path,
    progress: &mut dyn FnMut(usize),
) -> Result<(algorithm::Stats, Vec<(String, f64)>), String> {
    use slave::Unit;
    let mut units = instantiate(plan, overrides)?;
    let stats = run_units(plan, sim, &mut units, out, progress)?;
    let mut end = Vec::new();
    for (inst, u) in plan.instances.iter().zip(units.iter_mut()) {
        let vars = inst.fmu.md().state_variables();
        let vrs: Vec<u32> = vars.iter().map(|v| v.value_reference).collect();
        let mut x = vec![0.0; vrs.len()];
        u.get(&vrs, &mut x)?;
        for (v, x) in vars.iter().zip(x) {
            end.push((format!("{}.{}", inst.name, v.name), x));
        }
    }
    for u in &mut units {
        u.terminate()?;
    }
    Ok((stats, end))
}

/// Instantiates, sets up and initialises every FMU of the plan, then frees them: what
/// `validate` checks beyond the scenario file (GUIDs, start values the FMUs accept, their own
/// parameter checks at the end of initialisation).
pub fn initialise_only(plan: &Plan) -> Result<(), String> {
    let mut units = instantiate(plan, &[])?;
    for u in &mut units {
        slave::Unit::exit_initialization(u)?;
    }
    Ok(())
}

/// What [`run_profiled`] measured.
#[derive(Clone, Copy, Debug)]
pub struct Profile {
    /// Time inside FMU calls.
    pub busy: std::time::Duration,
    /// FMU calls timed (each cost one clock pair: [`slave::clock_pair_cost`]).
    pub calls: u64,
}

/// As [`run`], also measuring the time spent inside FMU calls (the rest is the master's own
/// overhead): for benchmarks.
pub fn run_profiled(
    plan: &Plan,
    overrides: &[scenario::Override],
    out: &Path,
    progress: &mut dyn FnMut(usize),
) -> Result<(algorithm::Stats, Profile), String> {
    let mut units: Vec<Timed<AnySlave>> = instantiate(plan, overrides)?
        .into_iter()
        .map(Timed::new)
        .collect();
    let stats = run_units(plan, &plan.sim, &mut units, out, progress)?;
    let busy = units.iter().map(|u| u.busy).sum();
    let calls = units.iter().map(|u| u.calls).sum();
    for u in &mut units {
        u.inner.terminate()?;
    }
    Ok((stats, Profile { busy, calls }))
}

/// Instantiates every FMU of the plan, sets its start values and enters initialisation.
fn instantiate(plan: &Plan, overrides: &[scenario::Override]) -> Result<Vec<AnySlave>, String> {
    let mut units = Vec::with_capacity(plan.instances.len());
    for (i, inst) in plan.instances.iter().enumerate() {
        let mut s = AnySlave::instantiate(&inst.fmu, &inst.name)?;
        s.setup(plan.sim.start)?;
        for (v, x) in &inst.starts {
            s.set_start(v, *x)?;
        }
        for o in overrides.iter().filter(|o| o.instance == i) {
            s.set_start(&o.variable, o.value)?;
        }
        s.enter_initialization()?;
        units.push(s);
    }
    Ok(units)
}

fn run_units<U: slave::Unit>(
    plan: &Plan,
    sim: &scenario::Simulation,
    units: &mut [U],
    out: &Path,
    progress: &mut dyn FnMut(usize),
) -> Result<algorithm::Stats, String> {
    let headers: Vec<String> = plan.recorded.iter().map(|r| r.header.clone()).collect();
    let integer = plan
        .recorded
        .iter()
        .map(|r| r.ty != model_description::Type::Real)
        .collect();
    let mut csv = CsvRecorder::create(out, &headers)?.integer_columns(integer);
    let result = observe_units(plan, sim, units, &mut csv, progress);
    // Keep what was written, whatever happened.
    let flushed = csv.finish();
    let stats = result.map_err(|e| format!("{e} (results so far kept in {})", out.display()))?;
    flushed?;
    Ok(stats)
}

/// The run proper: coupling elements evaluated from the FMUs, then the algorithm, the recorded
/// rows going to `obs`.
fn observe_units<U: slave::Unit>(
    plan: &Plan,
    sim: &scenario::Simulation,
    units: &mut [U],
    obs: &mut dyn Observer,
    progress: &mut dyn FnMut(usize),
) -> Result<algorithm::Stats, String> {
    // Parameters in constraint coefficients take their values from the FMUs, now that the
    // start values and --set are applied (still in initialisation mode).
    let constraints = plan
        .constraints
        .iter()
        .map(|k| {
            k.evaluated(&mut |u, vr| {
                let mut x = [0.0];
                units[u].get(&[vr], &mut x)?;
                Ok(x[0])
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    // Delay times and angles given by parameters likewise.
    let delays = plan
        .delays
        .iter()
        .map(|d| {
            d.evaluated(&mut |u, vr, ty| {
                if ty == model_description::Type::Real {
                    let mut x = [0.0];
                    units[u].get(&[vr], &mut x)?;
                    Ok(x[0])
                } else {
                    units[u].get_discrete(ty, vr)
                }
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut elements = plan.elements();
    elements.constraints = &constraints;
    elements.delays = &delays;
    let coupling = algorithm::Coupling::new(units.len(), &elements);
    let names = |i: usize, vr: u32| plan.variable_name(i, vr);
    algorithm::run(units, &coupling, sim, plan.every, obs, progress, &names)
}

/// As [`run_timed`], the recorded rows going to `obs` (time and the values of
/// `plan.recorded`, as the CSV has them) in place of a file: the Python package's in-memory
/// results. Once the FMUs are instantiated, `obs.finish()` is called whatever happens.
pub fn run_observed(
    plan: &Plan,
    sim: &scenario::Simulation,
    overrides: &[scenario::Override],
    obs: &mut dyn Observer,
    progress: &mut dyn FnMut(usize),
) -> Result<(algorithm::Stats, Vec<(String, f64)>), String> {
    use slave::Unit;
    let mut units = instantiate(plan, overrides)?;
    let result = observe_units(plan, sim, &mut units, obs, progress);
    let finished = obs.finish();
    let stats = result?;
    finished?;
    let mut end = Vec::new();
    for (inst, u) in plan.instances.iter().zip(units.iter_mut()) {
        let vars = inst.fmu.md().state_variables();
        let vrs: Vec<u32> = vars.iter().map(|v| v.value_reference).collect();
        let mut x = vec![0.0; vrs.len()];
        u.get(&vrs, &mut x)?;
        for (v, x) in vars.iter().zip(x) {
            end.push((format!("{}.{}", inst.name, v.name), x));
        }
    }
    for u in &mut units {
        u.terminate()?;
    }
    Ok((stats, end))
}
