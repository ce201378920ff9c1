//! `run`, `sweep` and `read_csv`: the CLI's `drillcosim run` and `drillcosim sweep` from Python.

use crate::{ScenarioError, SimulationError};
use drillcosim::recorder::Observer;
use drillcosim::scenario::{self, Override, Plan};
use drillcosim::sweep;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_runs, m)?)?;
    m.add_function(wrap_pyfunction!(read_csv, m)?)?;
    m.add_function(wrap_pyfunction!(scenario_columns, m)?)?;
    m.add_function(wrap_pyfunction!(linspace, m)?)?;
    m.add("MAX_STEPS", scenario::MAX_STEPS)?;
    Ok(())
}

/// The recorded rows, column by column, in memory; String columns' texts beside (their numbers
/// are NaN).
struct Memory<'a> {
    time: Vec<f64>,
    columns: Vec<Vec<f64>>,
    /// Per String column (in column order): its index and its texts.
    texts: Vec<(usize, Vec<String>)>,
    /// Set when Python has a pending signal (Ctrl-C): the next row ends the run.
    stop: &'a AtomicBool,
}

impl Observer for Memory<'_> {
    fn record_texts(&mut self, texts: &[String]) -> Result<(), String> {
        for ((_, column), text) in self.texts.iter_mut().zip(texts) {
            column.push(text.clone());
        }
        Ok(())
    }

    fn record(&mut self, t: f64, values: &[f64]) -> Result<(), String> {
        if self.stop.load(Ordering::Relaxed) {
            return Err("interrupted".into());
        }
        self.time.push(t);
        for (c, &x) in self.columns.iter_mut().zip(values) {
            c.push(x);
        }
        Ok(())
    }
}

/// Column metadata of a plan: `(name, header, unit, description, type)` per recorded variable,
/// the header exactly the CSV's (`instance.variable [unit]`, unit `1` when the FMU gives none).
fn columns_of(plan: &Plan) -> Vec<(String, String, String, String, String)> {
    plan.recorded
        .iter()
        .map(|r| {
            let var = plan.variable_of(r.instance, r.vr, r.ty);
            let (name, unit) = match r.header.rsplit_once(" [") {
                Some((n, u)) => (n.to_string(), u.trim_end_matches(']').to_string()),
                None => (r.header.clone(), String::new()),
            };
            (
                name,
                r.header.clone(),
                unit,
                var.map(|v| v.description.clone()).unwrap_or_default(),
                format!("{:?}", r.ty),
            )
        })
        .collect()
}

fn put_columns<'py>(
    py: Python<'py>,
    d: &Bound<'py, PyDict>,
    cols: &[(String, String, String, String, String)],
) -> PyResult<()> {
    d.set_item("names", cols.iter().map(|c| &c.0).collect::<Vec<_>>())?;
    d.set_item("headers", cols.iter().map(|c| &c.1).collect::<Vec<_>>())?;
    d.set_item("units", cols.iter().map(|c| &c.2).collect::<Vec<_>>())?;
    d.set_item(
        "descriptions",
        cols.iter().map(|c| &c.3).collect::<Vec<_>>(),
    )?;
    d.set_item("types", cols.iter().map(|c| &c.4).collect::<Vec<_>>())?;
    let _ = py;
    Ok(())
}

/// `time` and `values` (one numpy array per column; a String column a list of its texts).
fn put_values<'py>(
    py: Python<'py>,
    d: &Bound<'py, PyDict>,
    time: Vec<f64>,
    columns: Vec<Vec<f64>>,
    mut texts: Vec<(usize, Vec<String>)>,
) -> PyResult<()> {
    d.set_item("time", time.into_pyarray(py))?;
    let arrays = PyList::empty(py);
    for (k, c) in columns.into_iter().enumerate() {
        match texts.iter().position(|(j, _)| *j == k) {
            Some(p) => arrays.append(std::mem::take(&mut texts[p].1))?,
            None => arrays.append(c.into_pyarray(py))?,
        }
    }
    d.set_item("values", arrays)?;
    Ok(())
}

/// Loads a scenario with the GIL released (opening FMUs unzips them).
fn load(py: Python<'_>, path: &Path) -> PyResult<Plan> {
    load_sized(py, path, &[])
}

/// As [`load`], with the numbers of `set` that are for FMI 3.0 structural parameters applied
/// (a scenario valid only at the sizes they give resolves).
fn load_sized(py: Python<'_>, path: &Path, set: &[(String, SetValue)]) -> PyResult<Plan> {
    let path = path.to_path_buf();
    let sizes: Vec<scenario::SizeArg> = set
        .iter()
        .filter_map(|(k, v)| match v {
            SetValue::Number(x) => Some(scenario::SizeArg {
                name: k.trim().to_string(),
                value: *x,
                label: format!("set {}", k.trim()),
            }),
            SetValue::Text(_) => None,
        })
        .collect();
    py.detach(move || scenario::load_sized(&path, &sizes))
        .map_err(ScenarioError::new_err)
}

/// A value of `set`: a number, or text for a String variable.
#[derive(FromPyObject)]
enum SetValue {
    Number(f64),
    Text(String),
}

/// The plan resized by the FMI 3.0 structural parameters in `set` (taken first: they size the
/// arrays the other values may name), and the other values as overrides resolved against it.
fn sets_of(plan: Plan, set: &[(String, SetValue)]) -> PyResult<(Plan, Vec<Override>)> {
    let mut sizes = Vec::new();
    let mut rest = Vec::new();
    for (k, v) in set {
        match v {
            SetValue::Number(x) if plan.is_structural(k.trim()) => sizes.extend(
                plan.structural_set(k.trim(), *x)
                    .map_err(ScenarioError::new_err)?
                    .filter(|s| !plan.sizes.contains(s)),
            ),
            _ => rest.push((k.clone(), v)),
        }
    }
    let plan = if sizes.is_empty() {
        plan
    } else {
        plan.resized(&sizes).map_err(ScenarioError::new_err)?
    };
    let overrides = rest
        .iter()
        .map(|(k, v)| match v {
            SetValue::Number(x) => plan.override_start(k.trim(), *x),
            SetValue::Text(t) => plan.override_text(k.trim(), t),
        })
        .collect::<Result<Vec<_>, String>>()
        .map_err(ScenarioError::new_err)?;
    Ok((plan, overrides))
}

/// Runs a scenario as `drillcosim run` does, the results in memory. `set`: start values
/// overriding the scenario's, in order (`--set`); `stop`, `step`: in place of the scenario's.
/// Returns a dict: column metadata, `time`, `values` (one array per column), `stats`,
/// `end_state` (the continuous states at the end, as `--save-state` writes them).
#[pyfunction]
#[pyo3(signature = (scenario, set=Vec::new(), stop=None, step=None))]
fn run<'py>(
    py: Python<'py>,
    scenario: PathBuf,
    set: Vec<(String, SetValue)>,
    stop: Option<f64>,
    step: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut plan = load_sized(py, &scenario, &set)?;
    if let Some(x) = stop {
        plan.sim.stop = x;
    }
    if let Some(x) = step {
        plan.sim.step = x;
    }
    plan.sim.check_grid("").map_err(ScenarioError::new_err)?;
    let (plan, overrides) = sets_of(plan, &set)?;
    let cols = columns_of(&plan);
    let stop_flag = AtomicBool::new(false);
    let signal: Mutex<Option<PyErr>> = Mutex::new(None);
    let mut mem = Memory {
        time: Vec::with_capacity(plan.steps() / plan.every.max(1) + 2),
        columns: vec![Vec::new(); cols.len()],
        texts: plan
            .recorded
            .iter()
            .enumerate()
            .filter(|(_, r)| r.ty == drillcosim::model_description::Type::String)
            .map(|(k, _)| (k, Vec::new()))
            .collect(),
        stop: &stop_flag,
    };
    let result = py.detach(|| {
        let mut last = Instant::now();
        // A pending Ctrl-C is looked for about every 0.1 s (it needs the GIL for a moment).
        let mut progress = |k: usize| {
            if k.is_multiple_of(256) && last.elapsed() > Duration::from_millis(100) {
                last = Instant::now();
                if let Err(e) = Python::attach(|py| py.check_signals()) {
                    *signal.lock().unwrap_or_else(|p| p.into_inner()) = Some(e);
                    stop_flag.store(true, Ordering::Relaxed);
                }
            }
        };
        let options = drillcosim::RunOptions::overriding(&overrides);
        drillcosim::run_observed(&plan, &options, &mut mem, &mut progress)
            .map(|o| (o.stats, o.end_state))
    });
    if let Some(e) = signal.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    let d = PyDict::new(py);
    put_columns(py, &d, &cols)?;
    d.set_item("scenario", scenario.display().to_string())?;
    d.set_item("start", plan.sim.start)?;
    d.set_item("stop", plan.sim.stop)?;
    d.set_item("step", plan.sim.step)?;
    d.set_item("iterations", plan.sim.method.iterations())?;
    put_values(py, &d, mem.time, mem.columns, mem.texts)?;
    match result {
        Ok((stats, end)) => {
            let s = PyDict::new(py);
            s.set_item("steps", stats.steps)?;
            s.set_item("rows", stats.rows + 1)?;
            s.set_item("unconverged", stats.unconverged)?;
            s.set_item("sweeps", stats.sweeps)?;
            s.set_item("constraint_unconverged", stats.constraint_unconverged)?;
            s.set_item("constraint_evaluations", stats.constraint_evaluations)?;
            s.set_item("delay_truncated", stats.delay_truncated)?;
            s.set_item("stopped", stats.stopped)?;
            d.set_item("stats", s)?;
            d.set_item("end_state", end)?;
            Ok(d)
        }
        Err(e) => {
            let err = SimulationError::new_err(e);
            err.value(py).setattr("partial", d)?;
            Err(err)
        }
    }
}

/// Column metadata of a scenario's recorded variables (names, headers, units, descriptions).
#[pyfunction]
fn scenario_columns<'py>(py: Python<'py>, scenario: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let plan = load(py, &scenario)?;
    let d = PyDict::new(py);
    put_columns(py, &d, &columns_of(&plan))?;
    Ok(d)
}

/// The CLI's sweep values: `count` points from `from` to `to` (`sweep::linspace`).
#[pyfunction]
fn linspace(from: f64, to: f64, count: usize) -> Vec<f64> {
    sweep::linspace(from, to, count)
}

/// `drillcosim sweep`: the scenario run once per value of `parameter`, in parallel, one CSV
/// per run and `index.csv` in `out` (the layout of the CLI's sweep). `values` are the points
/// (the CLI's are `linspace(from, to, count)`); `perturb` are `(instance.variable, lo, hi)`.
/// Returns the column metadata and one dict per run (index, value, branch, member, file, error).
#[pyfunction]
#[pyo3(signature = (scenario, parameter, values, out, jobs=None, continuation="none", ensemble=1, perturb=Vec::new(), seed=1, periods=None, steps_per_period=50))]
#[allow(clippy::too_many_arguments)]
fn sweep_runs<'py>(
    py: Python<'py>,
    scenario: PathBuf,
    parameter: String,
    values: Vec<f64>,
    out: PathBuf,
    jobs: Option<usize>,
    continuation: &str,
    ensemble: usize,
    perturb: Vec<(String, f64, f64)>,
    seed: u64,
    periods: Option<usize>,
    steps_per_period: usize,
) -> PyResult<Bound<'py, PyDict>> {
    sweep::check_sizes(
        values.len(),
        jobs,
        ensemble,
        periods,
        steps_per_period,
        sweep::Spelling::Python,
    )
    .map_err(ScenarioError::new_err)?;
    let continuation: sweep::Continuation = continuation.parse().map_err(ScenarioError::new_err)?;
    let timing = periods.map(|periods| sweep::PeriodTiming {
        periods,
        steps_per_period,
    });
    let plan = load(py, &scenario)?;
    // Through the CLI's parser, so the same ranges are accepted with the same messages.
    let ranges = perturb
        .iter()
        .map(|(name, lo, hi)| sweep::parse_range(&format!("{name}={lo:?}:{hi:?}")))
        .collect::<Result<Vec<_>, _>>()
        .map_err(ScenarioError::new_err)?;
    let ensemble = sweep::Ensemble {
        members: ensemble.max(1),
        ranges,
        seed,
    };
    if ensemble.members > 1 && ensemble.ranges.is_empty() {
        return Err(ScenarioError::new_err(
            "ensemble > 1 needs at least one perturb range",
        ));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(|e| ScenarioError::new_err(format!("jobs: {e}")))?;
    let results = py
        .detach(|| {
            pool.install(|| {
                sweep::run_sweep(
                    &plan,
                    &parameter,
                    &values,
                    continuation,
                    &ensemble,
                    timing,
                    &out,
                    &|_| {},
                )
            })
        })
        .map_err(ScenarioError::new_err)?;
    let d = PyDict::new(py);
    put_columns(py, &d, &columns_of(&plan))?;
    let runs = PyList::empty(py);
    for r in results {
        let p = PyDict::new(py);
        p.set_item("index", r.index)?;
        p.set_item("value", r.value)?;
        p.set_item("branch", r.branch.name())?;
        p.set_item("member", r.member)?;
        p.set_item("file", r.file.display().to_string())?;
        p.set_item("error", r.error)?;
        runs.append(p)?;
    }
    d.set_item("runs", runs)?;
    d.set_item("start", plan.sim.start)?;
    Ok(d)
}

/// Reads a results CSV as written by the master: the header (through the csv crate, names may
/// be quoted) and every value parsed as f64 (the master writes the shortest text that reads
/// back as the same f64, so this is exact). Returns `(headers, time, columns)`.
#[pyfunction]
fn read_csv<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let parsed = py.detach(|| -> Result<(Vec<String>, Vec<Vec<f64>>), String> {
        let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        let text = std::fs::read_to_string(&path).map_err(|e| err(&e))?;
        let (head, body) = text.split_once('\n').unwrap_or((&text, ""));
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(head.as_bytes());
        let headers: Vec<String> = match reader.records().next() {
            Some(r) => r.map_err(|e| err(&e))?.iter().map(str::to_string).collect(),
            None => return Err(err(&"empty file")),
        };
        let mut cols = vec![Vec::new(); headers.len()];
        for (i, line) in body.lines().enumerate() {
            let mut n = 0;
            for (c, field) in cols.iter_mut().zip(line.split(',')) {
                let x: f64 = field
                    .trim()
                    .parse()
                    .map_err(|_| err(&format!("line {}: {field:?} is not a number", i + 2)))?;
                c.push(x);
                n += 1;
            }
            if n != headers.len() || line.split(',').count() != headers.len() {
                return Err(err(&format!(
                    "line {}: {} fields, the header has {}",
                    i + 2,
                    line.split(',').count(),
                    headers.len()
                )));
            }
        }
        Ok((headers, cols))
    });
    let (headers, mut cols) = parsed.map_err(ScenarioError::new_err)?;
    let d = PyDict::new(py);
    d.set_item("headers", headers)?;
    let rest = cols.split_off(1.min(cols.len()));
    put_values(py, &d, cols.pop().unwrap_or_default(), rest, Vec::new())?;
    Ok(d)
}
