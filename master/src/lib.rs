//! The drillcosim master: imports FMI 2.0 FMUs (safe unzip, typed modelDescription, dynamic
//! loading) and couples them by the algorithms of `scenarios/README.md`. It knows FMI, not
//! drilling.

pub mod algorithm;
pub mod constraint;
pub mod delay;
pub mod fmi2;
pub mod fmu_file;
pub mod model_description;
pub mod recorder;
pub mod scenario;
pub mod slave;

use recorder::{CsvRecorder, Observer};
use scenario::Plan;
use slave::Slave;
use std::path::Path;

/// Runs a resolved plan, streaming results to `out`. `progress(k)` after each step k.
pub fn run(
    plan: &Plan,
    out: &Path,
    progress: &mut dyn FnMut(usize),
) -> Result<algorithm::Stats, String> {
    let mut units = Vec::with_capacity(plan.instances.len());
    for inst in &plan.instances {
        let mut s = Slave::instantiate(&inst.fmu, &inst.name)?;
        s.setup(plan.sim.start)?;
        for (v, x) in &inst.starts {
            s.set_start(v, *x)?;
        }
        s.enter_initialization()?;
        units.push(s);
    }
    let headers: Vec<String> = plan.recorded.iter().map(|r| r.header.clone()).collect();
    let mut csv = CsvRecorder::create(out, &headers)?;
    let elements = algorithm::Elements {
        connections: &plan.connections,
        delays: &plan.delays,
        constraints: &plan.constraints,
        recorded: &plan.recorded,
        order: &plan.order,
    };
    let coupling = algorithm::Coupling::new(units.len(), &elements);
    let names = |i: usize, vr: u32| {
        let inst = &plan.instances[i];
        let var = inst
            .fmu
            .md()
            .model_variables
            .variables
            .iter()
            .find(|v| v.value_reference == vr && v.ty() == model_description::Type::Real);
        format!(
            "{}.{}",
            inst.name,
            var.map(|v| v.name.as_str()).unwrap_or("?")
        )
    };
    let result = algorithm::run(
        &mut units, &coupling, &plan.sim, plan.every, &mut csv, progress, &names,
    );
    // Keep what was written, whatever happened.
    let flushed = csv.finish();
    let stats = result.map_err(|e| format!("{e} (results so far kept in {})", out.display()))?;
    flushed?;
    for u in &mut units {
        u.terminate()?;
    }
    Ok(stats)
}
