//! The Morse cone enforced by the master (TwoMassTool in external mode + a scenario constraint)
//! against the FMU's own internal constraint, and the master's rollback: a step rejected and
//! redone leaves exactly the result of one never rejected. Needs dist/fmi2.

mod common;

use common::dist_fmu;
use drillcosim::algorithm::{run, Wiring};
use drillcosim::recorder::Observer;
use drillcosim::scenario;
use drillcosim::slave::{AnySlave, Slot, Unit};
use std::path::{Path, PathBuf};

struct Rows(Vec<Vec<f64>>);
impl Observer for Rows {
    fn record(&mut self, t: f64, v: &[f64]) -> Result<(), String> {
        let mut row = vec![t];
        row.extend_from_slice(v);
        self.0.push(row);
        Ok(())
    }
}

/// The tool alone under constant bit loads, constraint internal or external, step h.
/// The tool alone under constant loads, the Morse cone internal or through the master. The
/// paper's stiffness set (TwoMassTool `Params::paper`): the coupling's order is measured where
/// h = 0.5…2 ms resolves the free bit's axial mode (√(k1/m1) = 1155 rad/s); with the default
/// k1 = 1e9 (8165 rad/s) these steps are outside the asymptotic range (measured order 3.0).
fn tool_scenario(dir: &Path, external: bool, h: f64) -> PathBuf {
    let constraint = if external {
        "constraints = [\"tool.x1 - tool.x2 - 1e-3 * tool.phi1 + 1e-3 * tool.phi2 = 0 by tool.lambda_in\"]\n"
    } else {
        ""
    };
    let text = format!(
        "{constraint}[simulation]\nstop = 2.0\nstep = {h}\nextrapolation = \"foh\"\n\
         [fmus.tool]\npath = \"{}\"\n[fmus.tool.start]\nconstraint = {}\nF_bit = -5000.0\nT_bit = -20.0\n\
         k1 = 2e7\nk2 = 5e5\nalpha1 = 5e3\nalpha2 = 2e3\nc_d = 0.0\n\
         [output]\nvariables = [\"tool.x1\", \"tool.w1\", \"tool.phi2\", \"tool.g\", \"tool.g_dot\"]\n",
        dist_fmu("TwoMassTool.fmu").display(),
        external as i32
    );
    let p = dir.join(format!("tool_{external}_{h}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

/// Runs a plan's units through `run`, each unit wrapped by `wrap`, collecting rows.
fn run_plan<U: Unit>(plan: &scenario::Plan, wrap: impl Fn(AnySlave) -> U) -> Vec<Vec<f64>> {
    let mut units: Vec<U> = plan
        .instances
        .iter()
        .map(|inst| {
            let mut s = AnySlave::instantiate(&inst.fmu, &inst.name).unwrap();
            s.setup(plan.sim.start).unwrap();
            for (v, x) in &inst.starts {
                s.set_start(v, *x).unwrap();
            }
            s.enter_initialization().unwrap();
            wrap(s)
        })
        .collect();
    let c = Wiring::new(units.len(), &plan.elements());
    let mut rows = Rows(Vec::new());
    run(
        &mut units,
        &c,
        &plan.sim,
        plan.every,
        &mut rows,
        &mut |_| {},
        &|i, vr| format!("{i}.{vr}"),
    )
    .unwrap();
    rows.0
}

fn rows_of(path: &Path) -> Vec<Vec<f64>> {
    let plan = scenario::load(path).unwrap();
    let out = path.with_extension("csv");
    drillcosim::run(&plan, &Default::default(), &out, &mut |_| {}).unwrap();
    let text = std::fs::read_to_string(&out).unwrap();
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

#[test]
fn external_constraint_converges_to_the_internal_one_at_fourth_order() {
    let dir = tempfile::tempdir().unwrap();
    let steps = [2e-3, 1e-3, 5e-4];
    let mut errors = Vec::new();
    let mut residual: f64 = 0.0;
    for &h in &steps {
        let ext = rows_of(&tool_scenario(dir.path(), true, h));
        let int = rows_of(&tool_scenario(dir.path(), false, h));
        // Compare on the coarsest grid (every 2 ms), positions (x1, phi2) and the bit speed.
        let stride = (2e-3 / h).round() as usize;
        let mut worst = [0.0f64; 3];
        for (a, b) in ext.iter().zip(&int).step_by(stride) {
            for (k, col) in [1usize, 3, 2].iter().enumerate() {
                worst[k] = worst[k].max((a[*col] - b[*col]).abs());
            }
            residual = residual.max(a[4].abs());
        }
        errors.push(worst);
    }
    let order = |k: usize| (errors[1][k] / errors[2][k]).log2();
    eprintln!(
        "external vs internal Morse cone over 2 s, h = 2, 1, 0.5 ms: |Δx1| {:?} m (order {:.2}), |Δφ2| {:?} rad (order {:.2}), |Δω1| {:?} rad/s (order {:.2}); max |g| external {residual:e} m",
        errors.iter().map(|e| e[0]).collect::<Vec<_>>(),
        order(0),
        errors.iter().map(|e| e[1]).collect::<Vec<_>>(),
        order(1),
        errors.iter().map(|e| e[2]).collect::<Vec<_>>(),
        order(2),
    );
    // λ linear over each step meeting g = ġ = 0 at its end: measured orders 4.0–4.3 (positions)
    // and 4.0 (speed) between 1 and 0.5 ms. Asserted loosely at ≥ 3.5: a constant-λ or
    // position-only scheme gives 1–2.
    for k in 0..3 {
        assert!(
            order(k) > 3.5,
            "order {} for column {k}: {errors:?}",
            order(k)
        );
    }
    assert!(
        errors[2][0] < 1e-8,
        "x1 differs by {} m at h = 0.5 ms",
        errors[2][0]
    );
    // The master holds the constraint to its tolerance (1e-10 m).
    assert!(residual <= 1e-10, "max |g| = {residual}");
}

/// Rejects every step once: steps with another step size, restores, then does the real step.
struct Flaky(AnySlave);
impl Unit for Flaky {
    fn name(&self) -> &str {
        self.0.name()
    }
    fn exit_initialization(&mut self) -> Result<(), String> {
        self.0.exit_initialization()
    }
    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        self.0.get(vrs, out)
    }
    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        self.0.set(vrs, values)
    }
    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String> {
        self.0.set_slopes(vrs, slopes)
    }
    fn can_interpolate(&self) -> bool {
        self.0.can_interpolate()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.0.save(Slot::Step)?;
        self.0.do_step(t, h * 0.5)?;
        self.0.restore(Slot::Step)?;
        self.0.do_step(t, h)
    }
    // The rejection above uses the step slot: the master's own iterations must not run here.
    fn save(&mut self, _: Slot) -> Result<(), String> {
        Err("Flaky is not used with iterative couplings".into())
    }
    fn restore(&mut self, _: Slot) -> Result<(), String> {
        Err("Flaky is not used with iterative couplings".into())
    }
}

#[test]
fn a_rejected_and_redone_step_equals_one_never_rejected() {
    // The seed-000 tool + bit with the bit's own profile memory and the internal Morse cone:
    // FMU states (the memory included) must make a rollback exact. (The master's constraint
    // solver itself rolls back every evaluation: the external path is covered by the
    // convergence test above.)
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenarios/seed000_internal.toml");
    let mut plan = scenario::load(&path).unwrap();
    plan.sim.stop = 0.3;
    let plain = run_plan(&plan, |s| s);
    let flaky = run_plan(&plan, Flaky);
    assert_eq!(plain.len(), flaky.len());
    assert!(plain.len() > 10);
    assert_eq!(
        plain, flaky,
        "a rejected and redone step changed the result"
    );
}

/// The constraint line names the FMU's own parameter (`tool.d`), so `--set tool.d=…` keeps the
/// master's constraint and the FMU's model consistent; a hard-coded d does not.
#[test]
fn a_parameter_in_the_constraint_follows_set() {
    let dir = tempfile::tempdir().unwrap();
    let max_g = |constraint: &str| {
        let text = format!(
            "constraints = [\"{constraint} = 0 by tool.lambda_in\"]\n[simulation]\nstop = 0.5\nstep = 1e-3\nextrapolation = \"foh\"\n\
             [fmus.tool]\npath = \"{}\"\n[fmus.tool.start]\nconstraint = 1\nF_bit = -5000.0\nT_bit = -20.0\n\
             [output]\nvariables = [\"tool.g\", \"tool.phi1\", \"tool.phi2\"]\n",
            dist_fmu("TwoMassTool.fmu").display(),
        );
        let p = dir.path().join("d.toml");
        std::fs::write(&p, text).unwrap();
        let plan = scenario::load(&p).unwrap();
        let set = plan.override_start("tool.d", 0.01).unwrap();
        let out = dir.path().join("d.csv");
        drillcosim::run(
            &plan,
            &drillcosim::RunOptions::overriding(&[set]),
            &out,
            &mut |_| {},
        )
        .unwrap();
        let text = std::fs::read_to_string(&out).unwrap();
        let rows: Vec<Vec<f64>> = text
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        let twist = rows.iter().map(|r| (r[3] - r[2]).abs()).fold(0.0, f64::max);
        (rows.iter().map(|r| r[1].abs()).fold(0.0, f64::max), twist)
    };
    let (g_param, twist) = max_g("tool.x1 - tool.x2 - tool.d * tool.phi1 + tool.d * tool.phi2");
    let (g_fixed, twist_fixed) = max_g("tool.x1 - tool.x2 - 1e-3 * tool.phi1 + 1e-3 * tool.phi2");
    eprintln!(
        "d = 0.01 by --set: max |g| {g_param:e} m with tool.d (twist {twist:e} rad), \
         {g_fixed:e} m with 1e-3 (twist {twist_fixed:e} rad)"
    );
    // The FMU's residual g = x1 − x2 + d (φ2 − φ1) with its own d: of the order of the
    // constraint tolerance (1e-10) with tool.d; with the hard-coded 1e-3 the master enforces
    // another cone and g = (0.01 − 1e-3)(φ2 − φ1), so max |g| = 9e-3 × max twist.
    assert!(g_param < 1e-9, "{g_param:e}");
    assert!(
        (g_fixed - 9e-3 * twist_fixed).abs() < 1e-6 * g_fixed,
        "{g_fixed:e} vs 9e-3 × {twist_fixed:e}"
    );
}
