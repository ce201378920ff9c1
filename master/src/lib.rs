//! The drillcosim master: imports FMI 2.0 and FMI 3.0 FMUs (safe unzip, typed modelDescription, dynamic
//! loading) and couples them by the algorithms of `scenarios/README.md`. It knows FMI, not
//! drilling.

pub mod algorithm;
pub mod analyze;
pub mod binary_check;
pub mod constraint;
pub mod coupling;
pub mod delay;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_file;
pub mod interrupt;
pub mod model_description;
pub mod recorder;
pub mod scenario;
pub mod slave;
pub mod ssp;
pub mod sweep;
pub mod toml_lines;

use recorder::{CsvRecorder, Observer};
use scenario::{Override, Plan};
use slave::{AnySlave, Timed, Unit};
use std::path::Path;

/// How to run a plan; the default runs the scenario as written.
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// Start values on top of the scenario's (`--set`, a sweep's parameter point).
    pub overrides: Vec<Override>,
    /// Time grid and method in place of the scenario's (`--stop`/`--step`, a sweep point).
    pub sim: Option<coupling::Simulation>,
    /// Measure the time spent inside FMU calls (the rest is the master's own overhead).
    pub profile: bool,
}

impl RunOptions {
    /// The scenario as written with these start values on top.
    pub fn overriding(overrides: &[Override]) -> Self {
        RunOptions {
            overrides: overrides.to_vec(),
            ..Default::default()
        }
    }
}

/// What a run did and ended with.
#[derive(Debug)]
pub struct Outcome {
    pub stats: algorithm::Stats,
    /// The end values of every instance's continuous states (the variables its `derivative`
    /// attributes name, i.e. the ModelStructure's states) as `("instance.variable", value)`:
    /// what a continuation starts the next run from. Only the continuous states are carried:
    /// an FMU's other internal memory starts afresh.
    pub end_state: Vec<(String, f64)>,
    /// With [`RunOptions::profile`].
    pub profile: Option<Profile>,
}

/// What a profiled run measured.
#[derive(Clone, Copy, Debug)]
pub struct Profile {
    /// Time inside FMU calls.
    pub busy: std::time::Duration,
    /// FMU calls timed (each cost one clock pair: [`slave::clock_pair_cost`]).
    pub calls: u64,
}

/// Runs a resolved plan, streaming results to the CSV file `out` (what was written is kept
/// whatever happens). `progress(k)` after each step k.
pub fn run(
    plan: &Plan,
    options: &RunOptions,
    out: &Path,
    progress: &mut dyn FnMut(usize),
) -> Result<Outcome, String> {
    let headers: Vec<String> = plan.recorded.iter().map(|r| r.header.clone()).collect();
    let integer = plan
        .recorded
        .iter()
        .map(|r| r.ty != model_description::Type::Real)
        .collect();
    let text = plan
        .recorded
        .iter()
        .map(|r| r.ty == model_description::Type::String)
        .collect();
    let mut csv = CsvRecorder::create(out, &headers)?
        .integer_columns(integer)
        .text_columns(text);
    // What was written is kept (flushed), whatever happened.
    run_observed(plan, options, &mut csv, progress)
        .map_err(|e| format!("{e} (results so far kept in {})", out.display()))
}

/// As [`run`], handing each recorded row (time and the values of the plan's `recorded`
/// columns, as the CSV has them) to `obs`: the Python package's in-memory results.
/// `obs.finish()` is called whatever happens.
pub fn run_observed(
    plan: &Plan,
    options: &RunOptions,
    obs: &mut dyn Observer,
    progress: &mut dyn FnMut(usize),
) -> Result<Outcome, String> {
    let result = run_unfinished(plan, options, obs, progress);
    let finished = obs.finish();
    let outcome = result?;
    finished?;
    Ok(outcome)
}

fn run_unfinished(
    plan: &Plan,
    options: &RunOptions,
    obs: &mut dyn Observer,
    progress: &mut dyn FnMut(usize),
) -> Result<Outcome, String> {
    let sim = options.sim.as_ref().unwrap_or(&plan.sim);
    let mut units = instantiate(plan, &options.overrides)?;
    // Profiling wraps every unit in a timer; otherwise the units run bare (no timing cost).
    let (stats, end_state, profile) = if options.profile {
        let mut timed: Vec<Timed<AnySlave>> = units.into_iter().map(Timed::new).collect();
        let (stats, end) = run_units(plan, sim, &mut timed, obs, progress)?;
        let profile = Profile {
            busy: timed.iter().map(|u| u.busy).sum(),
            calls: timed.iter().map(|u| u.calls).sum(),
        };
        units = timed.into_iter().map(|u| u.inner).collect();
        (stats, end, Some(profile))
    } else {
        let (stats, end) = run_units(plan, sim, &mut units, obs, progress)?;
        (stats, end, None)
    };
    for u in &mut units {
        u.terminate()?;
    }
    Ok(Outcome {
        stats,
        end_state,
        profile,
    })
}

/// Instantiates, sets up and initialises every FMU of the plan, then frees them: what
/// `validate` checks beyond the scenario file (GUIDs, start values the FMUs accept, their own
/// parameter checks at the end of initialisation).
pub fn initialise_only(plan: &Plan) -> Result<(), String> {
    let mut units = instantiate(plan, &[])?;
    for u in &mut units {
        u.exit_initialization()?;
    }
    Ok(())
}

/// Instantiates every FMU of the plan, sets its start values and enters initialisation.
fn instantiate(plan: &Plan, overrides: &[Override]) -> Result<Vec<AnySlave>, String> {
    let mut units = Vec::with_capacity(plan.instances.len());
    for (i, inst) in plan.instances.iter().enumerate() {
        let mut s = AnySlave::instantiate(&inst.fmu, &inst.name)?;
        s.setup(plan.sim.start)?;
        for (v, x) in &inst.starts {
            s.set_start(v, *x)?;
        }
        for (v, text) in &inst.text_starts {
            s.set_string(v.value_reference, text)
                .map_err(|e| format!("setting {} = {text:?}: {e}", v.name))?;
        }
        for o in overrides.iter().filter(|o| o.instance == i) {
            match &o.text {
                Some(text) => s
                    .set_string(o.variable.value_reference, text)
                    .map_err(|e| format!("setting {} = {text:?}: {e}", o.variable.name))?,
                None => s.set_start(&o.variable, o.value)?,
            }
        }
        s.enter_initialization()?;
        units.push(s);
    }
    Ok(units)
}

/// Couples the initialising units through the plan's elements, runs them and reads their end
/// states.
fn run_units<U: Unit>(
    plan: &Plan,
    sim: &coupling::Simulation,
    units: &mut [U],
    obs: &mut dyn Observer,
    progress: &mut dyn FnMut(usize),
) -> Result<(algorithm::Stats, Vec<(String, f64)>), String> {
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
    // The delayed signal over a whole step must already be in the buffer (τ ≥ h): a shorter
    // delay would need the source's future within the step, i.e. extrapolation.
    for d in &delays {
        if let coupling::DelayKind::Time(tau) = d.kind {
            if tau < sim.step {
                return Err(format!(
                    "{}: the delay time {tau} s is shorter than the communication step {} s; \
                     take a step ≤ {tau} s (the delayed signal over a step must be known)",
                    d.label, sim.step
                ));
            }
        }
    }
    let mut elements = plan.elements();
    elements.constraints = &constraints;
    elements.delays = &delays;
    let wiring = algorithm::Wiring::new(units.len(), &elements);
    let names = |i: usize, vr: u32| plan.variable_name(i, vr);
    let stats = algorithm::run(units, &wiring, sim, plan.every, obs, progress, &names)?;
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
    Ok((stats, end))
}
