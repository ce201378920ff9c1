//! Monolithic reference of the seed-000 system: TwoMassTool + BitRock (cutting + friction law,
//! regenerative depth of cut) as one ODE, with no communication step and no FMI.
//!
//! The physics crates are linked directly: `two_mass_tool::physics` gives the forces, the
//! closed-form Morse-cone multiplier (with the same Baumgarte drift control as the FMU's
//! internal mode) and the accelerations; `bit_rock::outputs` gives the bit loads, evaluated at
//! every stage of an adaptive Dormand–Prince integrator (`fmu_runtime::integrator::Dopri5`),
//! and the regenerative depth of cut comes from a `bit_rock::ProfileMemory` recorded at every
//! accepted step (the scenario's rule, deepest by default; state-dependent delay φ1(t) − φ1(t − t_n) = 2π/z).
//!
//! The parameters are read from a scenario's `[fmus.*.start]` values through the master's own
//! scenario loader, on top of each FMU's variable-table start values, so the reference and the
//! co-simulation cannot disagree on a parameter. The internal and the external seed-000
//! scenarios describe the same continuous problem (the Morse cone as a constraint, x1(t − t_n)
//! by angle), so both are compared with the same reference.

pub mod stability;

use bit_rock::{DelaySource, Inputs, ProfileMemory, Sample};
use drillcosim::scenario::Plan;
use fmu_runtime::integrator::{Dopri5, OdeSystem};
use fmu_runtime::Values;
use std::io::Write;
use std::path::Path;
use two_mass_tool::physics::{self, BitLoads, Spindle, State};

/// The recorded columns, `instance.variable [unit]`, as the master writes them for the
/// seed-000 scenarios (time first, not listed).
pub const COLUMNS: [&str; 14] = [
    "tool.x1 [m]",
    "tool.v1 [m/s]",
    "tool.phi1 [rad]",
    "tool.w1 [rad/s]",
    "tool.x2 [m]",
    "tool.phi2 [rad]",
    "tool.lambda [N]",
    "tool.g [m]",
    "tool.g_dot [m/s]",
    "tool.F_top [N]",
    "tool.T_top [N.m]",
    "bit.WOB [N]",
    "bit.TOB [N.m]",
    "bit.h [m]",
];

/// The bit kinematics: the columns whose co-simulation error the convergence study measures.
pub const KINEMATICS: [&str; 4] = [
    "tool.x1 [m]",
    "tool.v1 [m/s]",
    "tool.phi1 [rad]",
    "tool.w1 [rad/s]",
];

/// The continuous problem of a seed-000 scenario.
#[derive(Clone, Debug)]
pub struct Setup {
    pub tool: physics::Params,
    pub bit: bit_rock::Params,
    /// Initial state, projected onto the Morse cone (as the internal-mode FMU does).
    pub initial: State,
    /// Spindle position and speeds at the start (spindle_mode = 0: constant speeds).
    pub x3_0: f64,
    pub v3: f64,
    pub phi3_0: f64,
    pub w3: f64,
    pub start: f64,
    pub stop: f64,
}

fn instance_values(
    plan: &Plan,
    model: &str,
    table: &[fmu_runtime::Variable],
) -> Result<Values, String> {
    let inst = plan
        .instances
        .iter()
        .find(|i| i.fmu.md().model_name == model)
        .ok_or_else(|| format!("{}: no {model} instance", plan.source.display()))?;
    let mut v = Values::from_start(table);
    for (var, x) in &inst.starts {
        let vr = var.value_reference as usize;
        if vr >= v.0.len() {
            return Err(format!(
                "{model}: {} has value reference {vr} beyond the table",
                var.name
            ));
        }
        v.0[vr] = *x;
    }
    Ok(v)
}

impl Setup {
    /// The problem a loaded seed-000 scenario describes (TwoMassTool + BitRock, law 0).
    pub fn from_plan(plan: &Plan) -> Result<Self, String> {
        use two_mass_tool::V as T;
        let tv = instance_values(plan, "TwoMassTool", T::TABLE)?;
        let bv = instance_values(plan, "BitRock", bit_rock::V::TABLE)?;
        if tv.int(T::spindle_mode) != 0 {
            return Err("the reference needs spindle_mode = 0 (constant spindle speeds)".into());
        }
        let tool = two_mass_tool::params_from(&tv);
        let mut bit = bit_rock::params_from(&bv)?;
        if bit.law != bit_rock::Law::CuttingFriction || bv.int(bit_rock::V::kinematics) != 0 {
            return Err("the reference needs BitRock law = 0 and kinematics = 0".into());
        }
        // External (the master's delay buffer by angle, latest rule) and ProfileAngle describe
        // the same delay; the reference holds the history itself.
        if bit.delay_source == DelaySource::External {
            bit.delay_source = DelaySource::ProfileAngle;
            // The master's rule decides which past pass is the surface.
            for d in &plan.delays {
                if let drillcosim::coupling::DelayKind::Angle { rule, .. } = d.kind {
                    bit.depth_rule = match rule {
                        drillcosim::delay::Rule::Latest => bit_rock::DepthRule::Latest,
                        drillcosim::delay::Rule::Extremum { max: true, .. } => {
                            bit_rock::DepthRule::Deepest
                        }
                        drillcosim::delay::Rule::Extremum { max: false, .. } => {
                            return Err("the reference knows no minimum rule".into())
                        }
                    };
                }
            }
        }
        let mut initial = State {
            q: [tv[T::x1], tv[T::x2], tv[T::phi1], tv[T::phi2]],
            v: [tv[T::v1], tv[T::v2], tv[T::w1], tv[T::w2]],
        };
        tool.project(&mut initial);
        Ok(Setup {
            tool,
            bit,
            initial,
            x3_0: tv[T::xs],
            v3: tv[T::v3],
            phi3_0: tv[T::phis],
            w3: tv[T::w3],
            start: plan.sim.start,
            stop: plan.sim.stop,
        })
    }

    fn spindle(&self, t: f64) -> Spindle {
        let dt = t - self.start;
        Spindle {
            x3: self.x3_0 + self.v3 * dt,
            v3: self.v3,
            phi3: self.phi3_0 + self.w3 * dt,
            w3: self.w3,
        }
    }
}

/// Integrator settings of the reference.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    pub rtol: f64,
    pub atol: f64,
    pub max_step: f64,
    /// Output interval, s.
    pub dt_out: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            rtol: 1e-10,
            atol: 1e-13,
            max_step: 1e-4,
            dt_out: 1e-3,
        }
    }
}

/// A table of results: times and one row of [`COLUMNS`]-like values per time.
#[derive(Clone, Debug, Default)]
pub struct Table {
    pub headers: Vec<String>,
    pub times: Vec<f64>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    pub fn column(&self, header: &str) -> Option<Vec<f64>> {
        let j = self.headers.iter().position(|h| h == header)?;
        Some(self.rows.iter().map(|r| r[j]).collect())
    }

    pub fn write_csv(&self, path: &Path) -> Result<(), String> {
        let err = |e: std::io::Error| format!("{}: {e}", path.display());
        let mut f = std::io::BufWriter::new(std::fs::File::create(path).map_err(err)?);
        write!(f, "time [s]").map_err(err)?;
        for h in &self.headers {
            write!(f, ",{h}").map_err(err)?;
        }
        writeln!(f).map_err(err)?;
        for (t, r) in self.times.iter().zip(&self.rows) {
            write!(f, "{t:?}").map_err(err)?;
            for x in r {
                write!(f, ",{x:?}").map_err(err)?;
            }
            writeln!(f).map_err(err)?;
        }
        f.flush().map_err(err)
    }

    /// Reads a CSV as the master writes it (`time [s]` first).
    pub fn read_csv(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut lines = text.lines();
        let head = lines
            .next()
            .ok_or_else(|| format!("{}: empty", path.display()))?;
        let headers: Vec<String> = head.split(',').skip(1).map(str::to_string).collect();
        let mut t = Table {
            headers,
            ..Table::default()
        };
        for (n, line) in lines.enumerate() {
            let vals: Result<Vec<f64>, _> = line.split(',').map(str::parse::<f64>).collect();
            let vals = vals.map_err(|e| format!("{}:{}: {e}", path.display(), n + 2))?;
            t.times.push(vals[0]);
            t.rows.push(vals[1..].to_vec());
        }
        Ok(t)
    }
}

/// The coupled ODE: y = [x1, x2, φ1, φ2, ẋ1, ẋ2, φ̇1, φ̇2].
struct System<'a> {
    s: &'a Setup,
    mem: ProfileMemory,
}

fn state(y: &[f64]) -> State {
    State {
        q: [y[0], y[1], y[2], y[3]],
        v: [y[4], y[5], y[6], y[7]],
    }
}

fn bit_inputs(st: &State) -> Inputs {
    Inputs {
        x1: st.q[0],
        v1: st.v[0],
        phi1: st.q[2],
        omega: st.v[2],
        ..Inputs::default()
    }
}

impl System<'_> {
    /// Loads, multiplier and accelerations at (t, y).
    fn evaluate(&self, t: f64, st: &State) -> (bit_rock::Outputs, [f64; 4], f64, [f64; 4]) {
        let out = bit_rock::outputs(&self.s.bit, t, &[], &bit_inputs(st), &self.mem);
        let load = BitLoads {
            force: out.force_bit,
            torque: out.torque_bit,
        };
        let p = &self.s.tool;
        let f = p.forces(st, &self.s.spindle(t), &load);
        let lambda = p.lambda(st, &f);
        let a = p.accelerations(&f, lambda);
        (out, f, lambda, a)
    }

    fn row(&self, t: f64, y: &[f64]) -> Vec<f64> {
        let st = state(y);
        let (out, _, lambda, _) = self.evaluate(t, &st);
        let p = &self.s.tool;
        let top = self.s.spindle(t);
        let (g, g_dot) = p.residual(&st);
        vec![
            st.q[0],
            st.v[0],
            st.q[2],
            st.v[2],
            st.q[1],
            st.q[3],
            lambda,
            g,
            g_dot,
            p.k2 * (st.q[1] - top.x3),
            p.top_torque(&st, &top),
            out.wob,
            out.tob,
            out.h,
        ]
    }
}

impl OdeSystem for System<'_> {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        let st = state(y);
        let (_, _, _, a) = self.evaluate(t, &st);
        dy[..4].copy_from_slice(&st.v);
        dy[4..].copy_from_slice(&a);
        Ok(())
    }

    fn accepted(&mut self, t: f64, y: &[f64]) {
        let st = state(y);
        self.mem.record(bit_inputs(&st).sample(t));
    }
}

/// Integrates the monolithic system from the start to `stop`, one row every `dt_out`.
pub fn solve(setup: &Setup, opts: &Options, stop: f64) -> Result<Table, String> {
    let st = setup.initial;
    let mut y: Vec<f64> = st.q.iter().chain(st.v.iter()).copied().collect();
    let t0 = setup.start;
    let initial: Sample = bit_inputs(&st).sample(t0);
    let mut sys = System {
        s: setup,
        mem: ProfileMemory::new(&setup.bit, initial),
    };
    let mut ig = Dopri5::new(opts.rtol, opts.atol, opts.max_step);
    let n = ((stop - t0) / opts.dt_out).round() as usize;
    let mut table = Table {
        headers: COLUMNS.iter().map(|s| s.to_string()).collect(),
        ..Table::default()
    };
    table.times.push(t0);
    table.rows.push(sys.row(t0, &y));
    for k in 0..n {
        let (a, b) = (
            t0 + k as f64 * opts.dt_out,
            t0 + (k + 1) as f64 * opts.dt_out,
        );
        ig.integrate(&mut sys, a, b, &mut y)
            .map_err(|e| format!("reference: {e}"))?;
        table.times.push(b);
        table.rows.push(sys.row(b, &y));
    }
    Ok(table)
}

/// Largest error of `test` against `reference` over the common times (matched to 1e-9 s), per
/// column, each scaled by the reference's range of that column; the maximum over `columns`.
pub fn error(test: &Table, reference: &Table, columns: &[&str]) -> Result<f64, String> {
    let mut worst = 0.0f64;
    for c in columns {
        let a = test
            .column(c)
            .ok_or_else(|| format!("no column {c} in the test table"))?;
        let b = reference
            .column(c)
            .ok_or_else(|| format!("no column {c} in the reference"))?;
        let (lo, hi) = b
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
                (l.min(*x), h.max(*x))
            });
        let scale = (hi - lo).max(f64::MIN_POSITIVE);
        let mut j = 0;
        let mut matched = 0;
        for (i, t) in test.times.iter().enumerate() {
            while j < reference.times.len() && reference.times[j] < t - 1e-9 {
                j += 1;
            }
            if j < reference.times.len() && (reference.times[j] - t).abs() <= 1e-9 {
                worst = worst.max((a[i] - b[j]).abs() / scale);
                matched += 1;
            }
        }
        if matched < 2 {
            return Err(format!("{c}: fewer than 2 common times"));
        }
    }
    Ok(worst)
}

/// Runs a loaded scenario through the master with communication step `step` up to `stop`,
/// recording every `dt_out` (a multiple of `step`), into `out`; returns its table.
pub fn cosimulate(
    plan: &mut Plan,
    step: f64,
    stop: f64,
    dt_out: f64,
    out: &Path,
) -> Result<Table, String> {
    plan.sim.step = step;
    plan.sim.stop = stop;
    let every = (dt_out / step).round();
    if every < 1.0 || (every * step - dt_out).abs() > 1e-9 * dt_out {
        return Err(format!(
            "output interval {dt_out} is not a multiple of the step {step}"
        ));
    }
    plan.every = every as usize;
    drillcosim::run(plan, &Default::default(), out, &mut |_| {})?;
    Table::read_csv(out)
}

/// Sets (or overrides) the start value of `instance.variable` in a loaded plan.
pub fn set_start(plan: &mut Plan, name: &str, value: f64) -> Result<(), String> {
    let (inst, var) = name
        .split_once('.')
        .ok_or_else(|| format!("{name}: expected instance.variable"))?;
    let inst = plan
        .instances
        .iter_mut()
        .find(|i| i.name == inst)
        .ok_or_else(|| format!("{name}: no instance {inst}"))?;
    let sv = inst
        .fmu
        .md()
        .variable(var)
        .ok_or_else(|| format!("{name}: no variable {var}"))?
        .clone();
    inst.starts.retain(|(v, _)| v.name != sv.name);
    inst.starts.push((sv, value));
    Ok(())
}

/// One row of a convergence study: communication step, error, and the order against the
/// previous (larger) step.
#[derive(Clone, Copy, Debug)]
pub struct Point {
    pub step: f64,
    pub error: f64,
    pub order: Option<f64>,
}

/// Co-simulates `plan` at each step (largest first) and measures the error against `reference`
/// on [`KINEMATICS`]; the CSVs go to `dir`.
pub fn convergence(
    plan: &mut Plan,
    reference: &Table,
    steps: &[f64],
    stop: f64,
    dt_out: f64,
    dir: &Path,
    tag: &str,
) -> Result<Vec<Point>, String> {
    let mut points: Vec<Point> = Vec::new();
    for &h in steps {
        let out = dir.join(format!("{tag}_h{h:e}.csv"));
        let table = cosimulate(plan, h, stop, dt_out, &out)?;
        let e = error(&table, reference, &KINEMATICS)?;
        let order = points
            .last()
            .map(|p| (p.error / e).ln() / (p.step / h).ln());
        points.push(Point {
            step: h,
            error: e,
            order,
        });
    }
    Ok(points)
}
