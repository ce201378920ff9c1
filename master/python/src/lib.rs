//! `drillcosim._drillcosim`: the native part of the `drillcosim` Python package. It calls the
//! master's library (`drillcosim`) and the analysis crate (`drillcosim_analysis`) directly, so
//! a run from Python is the CLI's run: same plan, same overrides, same algorithm, the recorded
//! rows kept in memory in place of the CSV. The Python layer (`python/drillcosim/__init__.py`)
//! turns the dictionaries returned here into result objects (numpy arrays, units, pandas).

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

mod analysis;
mod simulate;

create_exception!(
    _drillcosim,
    DrillcosimError,
    PyException,
    "Base class of the errors the drillcosim master reports."
);
create_exception!(
    _drillcosim,
    ScenarioError,
    DrillcosimError,
    "Bad input: the scenario, an FMU, a start value or an option (the CLI's exit code 2)."
);
create_exception!(
    _drillcosim,
    SimulationError,
    DrillcosimError,
    "The simulation failed (the CLI's exit code 1); `partial` holds the rows recorded so far."
);
create_exception!(
    _drillcosim,
    AnalysisError,
    DrillcosimError,
    "An analysis function refused its input (too short, bad parameter, non-finite sample)."
);

#[pymodule]
fn _drillcosim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("DrillcosimError", py.get_type::<DrillcosimError>())?;
    m.add("ScenarioError", py.get_type::<ScenarioError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add("AnalysisError", py.get_type::<AnalysisError>())?;
    simulate::register(m)?;
    analysis::register(m)?;
    Ok(())
}
