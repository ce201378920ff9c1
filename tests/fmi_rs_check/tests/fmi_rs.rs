//! drillcosim's FMI 2.0 FMUs imported by a third-party importer: the `fmi` crate (fmi-rs).
//!
//! For every `dist/fmi2/*.fmu`, fmi-rs unpacks it, parses its modelDescription.xml with its own
//! schema (fmi-schema), loads the binary and runs it:
//!
//! * **Co-Simulation** over the default experiment (stop time or start + 1 s, step = `stepSize`),
//!   on exactly the communication grid fmpy's `simulate_fmu` uses, reading every output by value
//!   reference after every step, checking that all are finite;
//! * **Model Exchange** with a fixed-step classic RK4 written here (step = `stepSize` /
//!   `FMI_RS_CHECK_ME_SUBSTEPS`, default 1, outputs on the CS grid), the same checks; for
//!   information it also prints how far that lands from the CS run (max |ME − CS| / range).
//!
//! Each run is compared, row by row and bit for bit, with fmpy driving the same FMU file with the
//! same call sequence (`support/reference.py`, run with the project's venv Python). Same binary,
//! same f64 arguments in the same order, deterministic single-threaded code: the results must be
//! identical, so the tolerance is **zero** (0 ULP). Any difference means the two importers do not
//! make the same calls — i.e. a real finding, not round-off.
//!
//! Environment: `DRILLCOSIM_PYTHON` (default `<repo>/.venv/bin/python`), `FMI_RS_CHECK_FMUS`
//! (default `<repo>/dist/fmi2`).

use std::{
    fmt::Write as _,
    path::{Path, PathBuf},
    process::{Child, Command, Stdio},
    time::Instant,
};

use fmi::{
    fmi2::{
        import::Fmi2Import,
        instance::{CoSimulation, Common, ModelExchange},
        schema::{Causality, Fmi2ModelDescription, ScalarVariableElement},
    },
    import,
    traits::FmiImport,
    EventFlags,
};

type Rows = Vec<Vec<f64>>;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repo root")
}

fn python() -> PathBuf {
    std::env::var_os("DRILLCOSIM_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo_root().join(".venv/bin/python"))
}

fn reference_script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/support/reference.py")
}

/// The FMUs to check. Each is copied to a private temp file first, so that fmi-rs and fmpy
/// load the very same bytes even if someone rebuilds dist/ while the test runs.
fn fmus() -> Vec<(String, tempfile::TempDir, PathBuf)> {
    let dir = std::env::var_os("FMI_RS_CHECK_FMUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo_root().join("dist/fmi2"));
    let mut found: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| {
            panic!(
                "{}: {e} (build the FMUs: scripts/build_fmus.sh)",
                dir.display()
            )
        })
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    found.sort();
    assert!(
        !found.is_empty(),
        "no .fmu in {} (run scripts/build_fmus.sh)",
        dir.display()
    );
    found
        .into_iter()
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            let tmp = tempfile::tempdir().unwrap();
            let copy = tmp.path().join(p.file_name().unwrap());
            std::fs::copy(&p, &copy).unwrap();
            (name, tmp, copy)
        })
        .collect()
}

/// What both importers need to run the same experiment.
struct Setup {
    start: f64,
    stop: f64,
    tolerance: Option<f64>,
    step: f64,
    variable_step: bool,
    names: Vec<String>,
    vrs: Vec<u32>,
}

fn setup(md: &Fmi2ModelDescription) -> Setup {
    let exp = md.default_experiment.as_ref();
    let start = exp.and_then(|e| e.start_time).unwrap_or(0.0);
    let stop = exp.and_then(|e| e.stop_time).unwrap_or(start + 1.0);
    let tolerance = exp.and_then(|e| e.tolerance);
    let step = exp
        .and_then(|e| e.step_size)
        .unwrap_or((stop - start) / 1000.0);
    let variable_step = md
        .co_simulation
        .as_ref()
        .and_then(|cs| cs.can_handle_variable_communication_step_size)
        .unwrap_or(false);
    let mut names = Vec::new();
    let mut vrs = Vec::new();
    for v in md.get_model_variables() {
        if v.causality != Causality::Output {
            continue;
        }
        assert!(
            matches!(v.elem, ScalarVariableElement::Real(_)),
            "{}: output {} is not Real; this check reads Real outputs only",
            md.model_name,
            v.name
        );
        names.push(v.name.clone());
        vrs.push(v.value_reference);
    }
    assert!(!vrs.is_empty(), "{}: no outputs", md.model_name);
    Setup {
        start,
        stop,
        tolerance,
        step,
        variable_step,
        names,
        vrs,
    }
}

/// Python's `math.isclose` with its defaults (rel_tol = 1e-9, abs_tol = 0), as fmpy uses it.
fn isclose(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

fn spawn_reference(mode: &str, fmu: &Path, s: &Setup, step: f64, extra: &[String]) -> Child {
    let mut cmd = Command::new(python());
    cmd.arg(reference_script())
        .arg(mode)
        .arg(fmu)
        // `{:?}` prints the shortest decimal that round-trips, so Python parses the same f64.
        .arg(format!("{:?}", s.start))
        .arg(format!("{:?}", s.stop))
        .arg(s.tolerance.map_or("none".into(), |t| format!("{t:?}")))
        .arg(format!("{step:?}"))
        .args(extra)
        .args(&s.names)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    cmd.spawn().unwrap_or_else(|e| {
        panic!(
            "cannot run {} ({e}); set DRILLCOSIM_PYTHON or run scripts/setup_venv.sh",
            python().display()
        )
    })
}

fn collect_reference(child: Child, what: &str) -> Rows {
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "fmpy reference for {what} failed: {}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            l.split_whitespace()
                .map(|h| f64::from_bits(u64::from_str_radix(h, 16).expect("hex bits")))
                .collect()
        })
        .collect()
}

/// Largest distance in units in the last place between two f64 of the same sign (∞ if signs
/// differ or one is NaN), and the largest absolute difference.
fn ulps(a: f64, b: f64) -> u64 {
    if a.to_bits() == b.to_bits() {
        return 0;
    }
    if a.is_nan() || b.is_nan() || (a.is_sign_negative() != b.is_sign_negative() && a != b) {
        return u64::MAX;
    }
    (a.abs().to_bits() as i64 - b.abs().to_bits() as i64).unsigned_abs()
}

struct Diff {
    rows: usize,
    max_ulps: u64,
    max_abs: f64,
    worst: String,
}

fn compare(ours: &Rows, theirs: &Rows, names: &[String]) -> Result<Diff, String> {
    if ours.len() != theirs.len() {
        return Err(format!(
            "{} rows via fmi-rs, {} via fmpy",
            ours.len(),
            theirs.len()
        ));
    }
    let mut d = Diff {
        rows: ours.len(),
        max_ulps: 0,
        max_abs: 0.0,
        worst: String::new(),
    };
    for (i, (a, b)) in ours.iter().zip(theirs).enumerate() {
        if a.len() != b.len() {
            return Err(format!(
                "row {i}: {} columns via fmi-rs, {} via fmpy",
                a.len(),
                b.len()
            ));
        }
        for (j, (&x, &y)) in a.iter().zip(b).enumerate() {
            let u = ulps(x, y);
            if u > d.max_ulps {
                d.max_ulps = u;
                d.max_abs = d.max_abs.max((x - y).abs());
                let col = if j == 0 { "time" } else { &names[j - 1] };
                d.worst = format!("{col} at row {i} (t = {}): fmi-rs {x:e}, fmpy {y:e}", a[0]);
            }
        }
    }
    Ok(d)
}

/// Largest |a - b| over all rows divided by the column's range in `b`; the worst column.
fn max_rel_range_diff(a: &Rows, b: &Rows) -> (f64, usize) {
    let ncol = b[0].len();
    let mut worst = (0.0f64, 0);
    for j in 1..ncol {
        let (lo, hi) = b
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
                (lo.min(r[j]), hi.max(r[j]))
            });
        let range = hi - lo;
        if range < 1e-12 {
            continue; // constant, or round-off noise (e.g. a constraint residual held at 0)
        }
        for (ra, rb) in a.iter().zip(b) {
            let r = (ra[j] - rb[j]).abs() / range;
            if r > worst.0 {
                worst = (r, j);
            }
        }
    }
    worst
}

fn check_finite(rows: &Rows, names: &[String], model: &str, mode: &str) -> Result<(), String> {
    for row in rows {
        for (j, v) in row.iter().enumerate().skip(1) {
            if !v.is_finite() {
                return Err(format!(
                    "{model} {mode}: {} = {v} at t = {}",
                    names[j - 1],
                    row[0]
                ));
            }
        }
    }
    Ok(())
}

fn load(fmu: &Path) -> Result<Fmi2Import, String> {
    import::from_path::<Fmi2Import>(fmu)
        .map_err(|e| format!("fmi-rs cannot import {}: {e}", fmu.display()))
}

/// Co-Simulation through fmi-rs, on fmpy's `simulateCS` communication grid.
fn run_cs(imp: &Fmi2Import, s: &Setup) -> Result<Rows, String> {
    let e = |what: &'static str| move |err: fmi::fmi2::Fmi2Error| format!("{what}: {err:?}");
    let mut cs = imp
        .instantiate_cs("fmi_rs_cs", false, false)
        .map_err(|err| format!("instantiate_cs: {err}"))?;
    Common::setup_experiment(&mut cs, s.tolerance, s.start, Some(s.stop))
        .map_err(e("setup_experiment"))?;
    Common::enter_initialization_mode(&mut cs).map_err(e("enter_initialization_mode"))?;
    Common::exit_initialization_mode(&mut cs).map_err(e("exit_initialization_mode"))?;

    let mut values = vec![0.0; s.vrs.len()];
    let mut record = |cs: &mut fmi::fmi2::instance::InstanceCS, t: f64, rows: &mut Rows| {
        Common::get_real(cs, &s.vrs, &mut values).map_err(e("get_real"))?;
        let mut row = Vec::with_capacity(values.len() + 1);
        row.push(t);
        row.extend_from_slice(&values);
        rows.push(row);
        Ok::<(), String>(())
    };
    let mut rows = Rows::new();
    let mut time = s.start;
    record(&mut cs, time, &mut rows)?;
    for next in cs_grid(s) {
        cs.do_step(time, next - time, true)
            .map_err(|err| format!("do_step at t = {time}: {err:?}"))?;
        time = next;
        record(&mut cs, time, &mut rows)?;
    }
    Common::terminate(&mut cs).map_err(e("terminate"))?;
    Ok(rows)
}

/// The communication points after the start, as fmpy's `simulateCS` steps: start + n·step,
/// with a last shorter step to the stop time when the FMU takes variable steps.
fn cs_grid(s: &Setup) -> Vec<f64> {
    let mut points = Vec::new();
    let mut time = s.start;
    let mut n: u64 = 0;
    loop {
        if time > s.stop || isclose(time, s.stop) {
            break;
        }
        let next_regular = s.start + (n + 1) as f64 * s.step;
        let mut next = next_regular;
        if next > s.stop && !isclose(next, s.stop) {
            if !s.variable_step {
                break;
            }
            next = s.stop;
        }
        time = next;
        points.push(time);
        if isclose(time, next_regular) {
            n += 1;
        }
    }
    points
}

/// The structural parameter of an FMI 3.0 description (TorsionChain's p, FluidPipe's
/// n_modes): its value reference and start value.
fn structural(md: &fmi::fmi3::schema::Fmi3ModelDescription) -> Option<(u32, u64)> {
    use fmi::fmi3::schema::{AbstractVariableTrait, Causality};
    md.model_variables
        .uint64()
        .into_iter()
        .find(|v| v.causality() == Causality::StructuralParameter)
        .map(|v| {
            let start = v.start.as_ref().and_then(|s| s.0.first().copied());
            (v.value_reference(), start.unwrap_or(0))
        })
}

/// The FMI 3.0 outputs as fmi-rs's schema reads them, in description order: their value
/// references (an array's once) and the number of values (an array's elements: its
/// `<Dimension start>`, or the value of the structural parameter a `<Dimension
/// valueReference>` names: its start, or `size` when the run resizes). The elements must be
/// the FMI 2.0 outputs in the same order (`q` of size 2 is `q[1]`, `q[2]`; the FMI 3.0 builds
/// keep the scalars' value references, an array takes its first element's).
fn fmi3_outputs(
    md: &fmi::fmi3::schema::Fmi3ModelDescription,
    s: &Setup,
    size: Option<u64>,
) -> Result<(Vec<u32>, usize), String> {
    use fmi::fmi3::schema::{Causality, Dimension};
    let mut vrs = Vec::new();
    let mut names = Vec::new();
    for v in md.model_variables.iter_floating() {
        if v.causality() != Causality::Output {
            continue;
        }
        vrs.push(v.value_reference());
        let dims: Vec<u64> = v
            .dimensions()
            .iter()
            .map(|d| match d {
                Dimension::Fixed(n) => Ok(*n),
                Dimension::Variable(vr) => match structural(md) {
                    Some((p, start)) if p == *vr => Ok(size.unwrap_or(start)),
                    _ => Err(format!(
                        "{}: <Dimension valueReference=\"{vr}\"> names no structural parameter",
                        v.name()
                    )),
                },
            })
            .collect::<Result<_, _>>()?;
        match dims.as_slice() {
            [] => names.push(v.name().to_string()),
            [n] => names.extend((1..=*n).map(|k| format!("{}[{k}]", v.name()))),
            _ => return Err(format!("{}: {} dimensions", v.name(), dims.len())),
        }
    }
    if names != s.names {
        return Err(format!(
            "FMI 3.0 output elements {names:?} are not the FMI 2.0 outputs {:?}",
            s.names
        ));
    }
    Ok((vrs, names.len()))
}

/// Co-Simulation of an FMI 3.0 FMU through fmi-rs's FMI 3.0 importer on the same grid,
/// reading the same outputs ([`fmi3_outputs`]: arrays by their value reference).
fn run_cs3(fmu: &Path, s: &Setup, size: Option<u64>) -> Result<Rows, String> {
    use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
    let imp = import::from_path::<fmi::fmi3::import::Fmi3Import>(fmu)
        .map_err(|e| format!("fmi-rs cannot import {}: {e}", fmu.display()))?;
    let (vrs, n) = fmi3_outputs(imp.model_description(), s, size)?;
    let e = |what: &'static str| move |err: fmi::fmi3::Fmi3Error| format!("{what}: {err:?}");
    let mut cs = imp
        .instantiate_cs("fmi_rs_cs3", false, false, false, false, &[])
        .map_err(|err| format!("instantiate_cs: {err}"))?;
    if let Some(n) = size {
        configure(&mut cs, imp.model_description(), n)?;
    }
    cs.enter_initialization_mode(s.tolerance, s.start, Some(s.stop))
        .map_err(e("enter_initialization_mode"))?;
    cs.exit_initialization_mode()
        .map_err(e("exit_initialization_mode"))?;
    let mut values = vec![0.0; n];
    let mut rows = Rows::new();
    let mut time = s.start;
    cs.get_float64(&vrs, &mut values)
        .map_err(e("get_float64"))?;
    rows.push(
        std::iter::once(time)
            .chain(values.iter().copied())
            .collect(),
    );
    for next in cs_grid(s) {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        cs.do_step(
            time,
            next - time,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
        .map_err(|err| format!("do_step at t = {time}: {err:?}"))?;
        if terminate || early {
            return Err(format!(
                "fmi3DoStep at t = {time}: terminate {terminate}, early return {early}"
            ));
        }
        time = next;
        cs.get_float64(&vrs, &mut values)
            .map_err(e("get_float64"))?;
        rows.push(
            std::iter::once(time)
                .chain(values.iter().copied())
                .collect(),
        );
    }
    cs.terminate().map_err(e("terminate"))?;
    Ok(rows)
}

/// Fixed-step RK4 for Model Exchange: `substeps` RK4 steps per communication step of the
/// default experiment (env `FMI_RS_CHECK_ME_SUBSTEPS`, default 1), recording every
/// `substeps`-th step, over the default experiment's span.
struct MeGrid {
    h: f64,
    nsteps: usize,
    every: usize,
}

fn me_grid(s: &Setup) -> MeGrid {
    let every: usize = std::env::var("FMI_RS_CHECK_ME_SUBSTEPS")
        .ok()
        .map_or(1, |v| v.parse().expect("substeps"));
    let comm = ((s.stop - s.start) / s.step).round() as usize;
    MeGrid {
        h: s.step / every as f64,
        nsteps: comm * every,
        every,
    }
}

fn event_iteration(me: &mut fmi::fmi2::instance::InstanceME) -> Result<(), String> {
    let mut flags = EventFlags::default();
    loop {
        flags.reset();
        me.new_discrete_states(&mut flags)
            .map_err(|err| format!("new_discrete_states: {err:?}"))?;
        if flags.terminate_simulation {
            return Err("FMU requested termination in event mode".into());
        }
        if !flags.discrete_states_need_update {
            return Ok(());
        }
    }
}

/// Model Exchange through fmi-rs: fixed-step classic RK4, arithmetic identical to reference.py.
fn run_me(imp: &Fmi2Import, s: &Setup, g: &MeGrid) -> Result<Rows, String> {
    let e = |what: &'static str| move |err: fmi::fmi2::Fmi2Error| format!("{what}: {err:?}");
    let nx = imp.model_description().num_states();
    let mut me = imp
        .instantiate_me("fmi_rs_me", false, false)
        .map_err(|err| format!("instantiate_me: {err}"))?;
    Common::setup_experiment(&mut me, s.tolerance, s.start, Some(s.stop))
        .map_err(e("setup_experiment"))?;
    Common::enter_initialization_mode(&mut me).map_err(e("enter_initialization_mode"))?;
    Common::exit_initialization_mode(&mut me).map_err(e("exit_initialization_mode"))?;
    event_iteration(&mut me)?;
    me.enter_continuous_time_mode()
        .map_err(e("enter_continuous_time_mode"))?;

    let mut x = vec![0.0; nx];
    me.get_continuous_states(&mut x)
        .map_err(e("get_continuous_states"))?;

    let f = |me: &mut fmi::fmi2::instance::InstanceME,
             t: f64,
             xs: &[f64]|
     -> Result<Vec<f64>, String> {
        let mut d = vec![0.0; nx];
        me.set_time(t).map_err(e("set_time"))?;
        me.set_continuous_states(xs)
            .map_err(e("set_continuous_states"))?;
        me.get_derivatives(&mut d).map_err(e("get_derivatives"))?;
        Ok(d)
    };
    let mut values = vec![0.0; s.vrs.len()];
    let mut rows = Rows::new();
    Common::get_real(&mut me, &s.vrs, &mut values).map_err(e("get_real"))?;
    rows.push(
        std::iter::once(s.start)
            .chain(values.iter().copied())
            .collect(),
    );
    let h = g.h;
    for n in 0..g.nsteps {
        let t = s.start + n as f64 * h;
        let t1 = s.start + (n + 1) as f64 * h;
        rk4_step(&mut |t, xs| f(&mut me, t, xs), t, h, t1, &mut x)?;
        me.set_time(t1).map_err(e("set_time"))?;
        me.set_continuous_states(&x)
            .map_err(e("set_continuous_states"))?;
        let (mut enter_event, mut terminate) = (false, false);
        me.completed_integrator_step(true, &mut enter_event, &mut terminate)
            .map_err(e("completed_integrator_step"))?;
        if terminate {
            return Err(format!("FMU requested termination at t = {t1}"));
        }
        if enter_event {
            ModelExchange::enter_event_mode(&mut me).map_err(e("enter_event_mode"))?;
            event_iteration(&mut me)?;
            me.enter_continuous_time_mode()
                .map_err(e("enter_continuous_time_mode"))?;
            me.get_continuous_states(&mut x)
                .map_err(e("get_continuous_states"))?;
        }
        if (n + 1) % g.every == 0 {
            Common::get_real(&mut me, &s.vrs, &mut values).map_err(e("get_real"))?;
            rows.push(std::iter::once(t1).chain(values.iter().copied()).collect());
        }
    }
    Common::terminate(&mut me).map_err(e("terminate"))?;
    Ok(rows)
}

/// A right-hand side x' = f(t, x) evaluated through an importer.
type Rhs<'a> = dyn FnMut(f64, &[f64]) -> Result<Vec<f64>, String> + 'a;

/// One classic RK4 step of size `h` from t, its last stage at `t1` (the grid point, not t + h:
/// the same arithmetic as `support/reference.py`), written once for the FMI 2.0 and FMI 3.0 runs.
fn rk4_step(f: &mut Rhs, t: f64, h: f64, t1: f64, x: &mut [f64]) -> Result<(), String> {
    let axpy = |a: f64, k: &[f64], x: &[f64]| -> Vec<f64> {
        x.iter().zip(k).map(|(xi, ki)| xi + a * ki).collect()
    };
    let h2 = 0.5 * h;
    let h6 = h / 6.0;
    let k1 = f(t, x)?;
    let k2 = f(t + h2, &axpy(h2, &k1, x))?;
    let k3 = f(t + h2, &axpy(h2, &k2, x))?;
    let k4 = f(t1, &axpy(h, &k3, x))?;
    for i in 0..x.len() {
        x[i] += h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    Ok(())
}

/// Model Exchange of an FMI 3.0 FMU through fmi-rs's FMI 3.0 importer with the same RK4 and grid
/// as [`run_me`] (our FMUs have no events: an event or termination request is an error).
fn run_me3(fmu: &Path, s: &Setup, g: &MeGrid, size: Option<u64>) -> Result<Rows, String> {
    use fmi::fmi3::{Common as _, Fmi3Model as _, GetSet as _, ModelExchange as _};
    let imp = import::from_path::<fmi::fmi3::import::Fmi3Import>(fmu)
        .map_err(|e| format!("fmi-rs cannot import {}: {e}", fmu.display()))?;
    let (vrs, n) = fmi3_outputs(imp.model_description(), s, size)?;
    let e = |what: &'static str| move |err: fmi::fmi3::Fmi3Error| format!("{what}: {err:?}");
    let mut me = imp
        .instantiate_me("fmi_rs_me3", false, false)
        .map_err(|err| format!("instantiate_me: {err}"))?;
    if let Some(n) = size {
        configure(&mut me, imp.model_description(), n)?;
    }
    me.enter_initialization_mode(s.tolerance, s.start, Some(s.stop))
        .map_err(e("enter_initialization_mode"))?;
    me.exit_initialization_mode()
        .map_err(e("exit_initialization_mode"))?;
    let mut flags = EventFlags::default();
    me.update_discrete_states(&mut flags)
        .map_err(e("update_discrete_states"))?;
    me.enter_continuous_time_mode()
        .map_err(e("enter_continuous_time_mode"))?;
    let nx = me
        .get_number_of_continuous_states()
        .map_err(e("get_number_of_continuous_states"))?;
    let mut x = vec![0.0; nx];
    me.get_continuous_states(&mut x)
        .map_err(e("get_continuous_states"))?;
    let mut values = vec![0.0; n];
    let mut rows = Rows::new();
    me.get_float64(&vrs, &mut values)
        .map_err(e("get_float64"))?;
    rows.push(
        std::iter::once(s.start)
            .chain(values.iter().copied())
            .collect(),
    );
    for n in 0..g.nsteps {
        let t = s.start + n as f64 * g.h;
        let t1 = s.start + (n + 1) as f64 * g.h;
        let mut f = |t: f64, xs: &[f64]| -> Result<Vec<f64>, String> {
            let mut d = vec![0.0; nx];
            me.set_time(t).map_err(e("set_time"))?;
            me.set_continuous_states(xs)
                .map_err(e("set_continuous_states"))?;
            me.get_continuous_state_derivatives(&mut d)
                .map_err(e("get_continuous_state_derivatives"))?;
            Ok(d)
        };
        rk4_step(&mut f, t, g.h, t1, &mut x)?;
        me.set_time(t1).map_err(e("set_time"))?;
        me.set_continuous_states(&x)
            .map_err(e("set_continuous_states"))?;
        let (mut event, mut terminate) = (false, false);
        me.completed_integrator_step(true, &mut event, &mut terminate)
            .map_err(e("completed_integrator_step"))?;
        if event || terminate {
            return Err(format!("t = {t1}: event {event}, terminate {terminate}"));
        }
        if (n + 1) % g.every == 0 {
            me.get_float64(&vrs, &mut values)
                .map_err(e("get_float64"))?;
            rows.push(std::iter::once(t1).chain(values.iter().copied()).collect());
        }
    }
    me.terminate().map_err(e("terminate"))?;
    Ok(rows)
}

/// Sets the structural parameter to `n` in Configuration Mode (FMI 3.0 §2.3.6).
fn configure(
    inst: &mut impl fmi::fmi3::Common,
    md: &fmi::fmi3::schema::Fmi3ModelDescription,
    n: u64,
) -> Result<(), String> {
    let (vr, _) = structural(md).ok_or("the FMU has no structural parameter")?;
    let e = |what: &'static str| move |err: fmi::fmi3::Fmi3Error| format!("{what}: {err:?}");
    inst.enter_configuration_mode()
        .map_err(e("enter_configuration_mode"))?;
    inst.set_uint64(&[vr], &[n]).map_err(e("set_uint64"))?;
    inst.exit_configuration_mode()
        .map_err(e("exit_configuration_mode"))?;
    Ok(())
}

#[derive(Clone, Copy, PartialEq)]
enum Mode {
    Cs,
    Me,
}

/// Runs one interface for every FMU; collects failures so one bad FMU doesn't hide the others.
fn check_all(mode: Mode) {
    let label = if mode == Mode::Cs { "CS" } else { "ME" };
    let mut report = String::new();
    let mut failures = Vec::new();
    for (model, _keep, fmu) in fmus() {
        let t0 = Instant::now();
        let result = (|| -> Result<String, String> {
            let imp = load(&fmu)?;
            let md = imp.model_description();
            assert_eq!(md.fmi_version, "2.0");
            let s = setup(md);
            let (child, ours) = match mode {
                Mode::Cs => {
                    let child = spawn_reference("cs", &fmu, &s, s.step, &[]);
                    (child, run_cs(&imp, &s))
                }
                Mode::Me => {
                    let g = me_grid(&s);
                    let child = spawn_reference(
                        "me",
                        &fmu,
                        &s,
                        g.h,
                        &[g.nsteps.to_string(), g.every.to_string()],
                    );
                    (child, run_me(&imp, &s, &g))
                }
            };
            let theirs = collect_reference(child, &format!("{model} {label}"));
            let ours = ours?;
            check_finite(&ours, &s.names, &model, label)?;
            let d = compare(&ours, &theirs, &s.names)?;
            let last = ours.last().unwrap();
            // Information only: how far the fixed-step RK4 (ME) lands from the FMU's own
            // adaptive CS integrator, relative to each output's range over the run.
            let me_vs_cs = if mode == Mode::Me {
                let cs = run_cs(&imp, &s)?;
                if cs.len() == ours.len() {
                    let (r, j) = max_rel_range_diff(&ours, &cs);
                    format!(
                        ", ME-RK4 vs CS max |diff|/range {r:.1e} ({})",
                        s.names[j.max(1) - 1]
                    )
                } else {
                    String::new()
                }
            } else {
                String::new()
            };
            let summary = format!(
                "{model:<13} {label}: {} rows to t = {} ({} outputs), vs fmpy max {} ulp, max |diff| {:e}{}{me_vs_cs}  [{:.1} s]",
                d.rows,
                last[0],
                s.names.len(),
                d.max_ulps,
                d.max_abs,
                if d.worst.is_empty() { String::new() } else { format!(" — worst: {}", d.worst) },
                t0.elapsed().as_secs_f64()
            );
            if d.max_ulps != 0 {
                return Err(summary);
            }
            Ok(summary)
        })();
        match result {
            Ok(line) => writeln!(report, "ok   {line}").unwrap(),
            Err(msg) => {
                writeln!(report, "FAIL {msg}").unwrap();
                failures.push(msg);
            }
        }
    }
    eprintln!("fmi-rs {label} check:\n{report}");
    assert!(
        failures.is_empty(),
        "{} FMU(s) failed the fmi-rs {label} check:\n{report}",
        failures.len()
    );
}

#[test]
fn model_descriptions_parse_with_fmi_schema() {
    for (model, _keep, fmu) in fmus() {
        let imp = load(&fmu).unwrap();
        let md = imp.model_description();
        assert_eq!(md.model_name, model);
        assert_eq!(md.fmi_version, "2.0");
        let cs = md.co_simulation.as_ref().expect("CoSimulation element");
        let me = md.model_exchange.as_ref().expect("ModelExchange element");
        assert_eq!(cs.model_identifier, model);
        assert_eq!(me.model_identifier, model);
        // Every derivative listed in ModelStructure is a Real with a `derivative` attribute.
        for u in &md.model_structure.derivatives.unknowns {
            let v = &md.model_variables.variables[u.index as usize - 1];
            match &v.elem {
                ScalarVariableElement::Real(r) => assert!(
                    r.derivative.is_some(),
                    "{model}: {} has no derivative=",
                    v.name
                ),
                _ => panic!("{model}: derivative {} is not Real", v.name),
            }
        }
        let s = setup(md);
        eprintln!(
            "{model:<13} parsed: {} variables, {} states, {} outputs, experiment [{}, {}] step {} tol {:?}",
            md.num_variables(),
            md.num_states(),
            s.names.len(),
            s.start,
            s.stop,
            s.step,
            s.tolerance
        );
    }
}

#[test]
fn co_simulation_matches_fmpy_bit_for_bit() {
    check_all(Mode::Cs);
}

#[test]
fn model_exchange_rk4_matches_fmpy_bit_for_bit() {
    check_all(Mode::Me);
}

/// Every dist/fmi3 FMU through fmi-rs's FMI 3.0 importer: Co-Simulation of the default
/// experiment, and Model Exchange with the same RK4, equal bit for bit fmi-rs's runs of the
/// FMI 2.0 build of the same model (one binary, one core; only the C ABI differs).
#[test]
fn fmi3_runs_match_the_fmi2_build_bit_for_bit() {
    let dir3 = repo_root().join("dist/fmi3");
    let mut failures = Vec::new();
    let mut checked = 0;
    for (model, _keep, fmu2) in fmus() {
        let fmu3 = dir3.join(format!("{model}.fmu"));
        if !fmu3.is_file() {
            failures.push(format!(
                "{model}: {} missing (scripts/build_fmus.sh)",
                fmu3.display()
            ));
            continue;
        }
        let imp = load(&fmu2).unwrap();
        let s = setup(imp.model_description());
        let g = me_grid(&s);
        let result = [
            ("CS", run_cs(&imp, &s), run_cs3(&fmu3, &s, None)),
            ("ME", run_me(&imp, &s, &g), run_me3(&fmu3, &s, &g, None)),
        ]
        .into_iter()
        .try_for_each(|(kind, two, three)| {
            let d = compare(&three?, &two?, &s.names)?;
            println!(
                "{} {model} FMI 3.0 {kind} via fmi-rs vs FMI 2.0: {} rows, max {} ULP",
                if d.max_ulps == 0 { "ok" } else { "FAIL" },
                d.rows,
                d.max_ulps
            );
            match d.max_ulps {
                0 => Ok(()),
                _ => Err(format!("{model} {kind}: {}", d.worst)),
            }
        });
        checked += 1;
        if let Err(e) = result {
            failures.push(e);
        }
    }
    assert!(checked > 0);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// FMI 3.0 structural parameters through fmi-rs: TorsionChain with p = 50 and FluidPipe with
/// n_modes = 4, set in Configuration Mode, equal bit for bit (CS and ME) fmi-rs's FMI 2.0 runs
/// of the variant binaries built for those sizes (TorsionChain_p50, FluidPipe_N4), on the
/// variant's default experiment.
#[test]
fn fmi3_structural_parameters_give_the_variant_binaries() {
    let mut failures = Vec::new();
    for (model, size, variant) in [
        ("TorsionChain", 50, "TorsionChain_p50"),
        ("FluidPipe", 4, "FluidPipe_N4"),
    ] {
        let fmu3 = repo_root().join(format!("dist/fmi3/{model}.fmu"));
        let imp = load(&repo_root().join(format!("dist/fmi2/{variant}.fmu"))).unwrap();
        let s = setup(imp.model_description());
        let g = me_grid(&s);
        for (kind, two, three) in [
            ("CS", run_cs(&imp, &s), run_cs3(&fmu3, &s, Some(size))),
            (
                "ME",
                run_me(&imp, &s, &g),
                run_me3(&fmu3, &s, &g, Some(size)),
            ),
        ] {
            let d = three.and_then(|t| compare(&t, &two?, &s.names));
            match d {
                Ok(d) if d.max_ulps == 0 => println!(
                    "ok {model} FMI 3.0 with {size} via fmi-rs vs FMI 2.0 {variant} {kind}: {} rows, 0 ULP",
                    d.rows
                ),
                Ok(d) => failures.push(format!("{model} {kind}: {}", d.worst)),
                Err(e) => failures.push(format!("{model} {kind}: {e}")),
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn comparison_detects_a_one_ulp_difference() {
    let names = vec!["y".to_string()];
    let a: Rows = vec![vec![0.0, 1.0], vec![0.1, -2.5]];
    let mut b = a.clone();
    assert_eq!(compare(&a, &b, &names).unwrap().max_ulps, 0);
    b[1][1] = f64::from_bits(b[1][1].to_bits() + 1);
    let d = compare(&a, &b, &names).unwrap();
    assert_eq!(d.max_ulps, 1);
    assert!(d.worst.starts_with("y at row 1"));
    b.pop();
    assert!(compare(&a, &b, &names).is_err());
}
