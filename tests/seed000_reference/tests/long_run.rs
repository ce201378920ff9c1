//! Long seed-000 runs that stay physical (issue #10): `scenarios/seed000_internal.toml` and
//! `seed000_external.toml` as shipped (physical defaults, deepest-cut rule, h = 2e-4 s) over 60 s,
//! and the steady state of a stable-cutting configuration against its closed forms.
//!
//! Checked on every recorded point (every communication step is 2e-4 s, recorded each 1 ms):
//! - the bit is never above the rock surface while it reports loads: WOB > 0 only with
//!   h_raw = x1 − x_ref > 0, and the surface x_ref is never above (shallower than) the deepest
//!   cut the recorded trajectory made at that angle on an earlier pass (rebuilt here from
//!   (φ1, x1) alone, independently of both delay implementations);
//! - WOB ≥ 0 and TOB ≥ 0;
//! - the bit advances at the rate the cutters remove rock: (x1(T) − x1(T0))/(T − T0) equals the
//!   mean of z h ω1/2π;
//! - the twist of the Morse cone φ2 − φ1 stays small;
//! - the energy balance of the tool closes, and its residual falls with the step (first order,
//!   the explicit coupling's order);
//! - internal and external coupling agree (means and extremes of the bit's motion and loads).
//!
//! Needs dist/fmi2 (scripts/build_fmus.sh). Runtime in release: ~15 s for the two 60-s runs.

use seed000_reference::Table;
use std::f64::consts::TAU;
use std::path::{Path, PathBuf};

const Z: f64 = 4.0;
const PITCH: f64 = TAU / Z;
const V3: f64 = 10.0 / 3600.0;
const W3: f64 = TAU;

const VARIABLES: &str = r#"variables = ["tool.x1", "tool.v1", "tool.phi1", "tool.w1", "tool.x2", "tool.phi2",
  "tool.lambda", "tool.g_dot", "tool.der(w1)", "tool.F_bit", "tool.T_bit", "tool.F_top",
  "tool.T_top", "tool.E_kin", "tool.E_pot", "tool.P_diss", "bit.WOB", "bit.TOB", "bit.h",
  "bit.h_raw", "bit.x_ref", "bit.contact"]"#;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The shipped scenario `name` with `stop`, `step`, output every `every` steps to `dir`, the
/// variables above, and extra start values appended to `[fmus.<inst>.start]` tables.
fn run(
    name: &str,
    stop: f64,
    step: f64,
    every: usize,
    extra: &[(&str, &str)],
    dir: &Path,
) -> Table {
    run_with(name, stop, step, every, extra, dir, VARIABLES)
}

/// Explicit Gauss–Seidel with first-order hold, the coupling of the seed-000 runs.
const GAUSS_SEIDEL_FOH: &str = "algorithm = \"gauss-seidel\"\nextrapolation = \"foh\"\n";

/// As [`run`] with the recorded `variables = [...]` line given.
fn run_with(
    name: &str,
    stop: f64,
    step: f64,
    every: usize,
    extra: &[(&str, &str)],
    dir: &Path,
    variables: &str,
) -> Table {
    run_method(
        name,
        stop,
        step,
        every,
        extra,
        dir,
        variables,
        GAUSS_SEIDEL_FOH,
    )
}

/// As [`run_with`] with the `[simulation]` coupling lines (`method`) given.
#[allow(clippy::too_many_arguments)]
fn run_method(
    name: &str,
    stop: f64,
    step: f64,
    every: usize,
    extra: &[(&str, &str)],
    dir: &Path,
    variables: &str,
    method: &str,
) -> Table {
    let src = root().join("scenarios").join(name);
    let mut text = std::fs::read_to_string(&src).unwrap();
    let dist = root().join("dist/fmi2");
    assert!(
        dist.join("TwoMassTool.fmu").is_file(),
        "dist/fmi2 missing: run scripts/build_fmus.sh"
    );
    text = text.replace("\"../dist/fmi2/", &format!("\"{}/", dist.display()));
    let head = text.find("[simulation]").unwrap();
    let sim_end = text[head..].find("\n[").unwrap() + head;
    let sim = format!("[simulation]\nstop = {stop}\nstep = {step}\n{method}");
    text.replace_range(head..sim_end, &sim);
    let out = text.find("[output]").unwrap();
    let tag = if method == GAUSS_SEIDEL_FOH { "" } else { "_m" };
    let csv = dir.join(format!(
        "{}_{step}{tag}.csv",
        name.trim_end_matches(".toml")
    ));
    text.truncate(out);
    text.push_str(&format!(
        "[output]\nfile = \"{}\"\nevery = {every}\n{variables}\n",
        csv.display()
    ));
    for (table, line) in extra {
        let key = format!("[fmus.{table}.start]\n");
        let at = text.find(&key).unwrap() + key.len();
        text.insert_str(at, &format!("{line}\n"));
    }
    let scen = dir.join(format!(
        "{}_{step}{tag}.toml",
        name.trim_end_matches(".toml")
    ));
    std::fs::write(&scen, text).unwrap();
    let plan = drillcosim::scenario::load(&scen).unwrap();
    drillcosim::run(&plan, &Default::default(), &csv, &mut |_| {}).unwrap();
    Table::read_csv(&csv).unwrap()
}

struct Cols<'a>(&'a Table);
impl Cols<'_> {
    fn c(&self, name: &str) -> Vec<f64> {
        let h = self
            .0
            .headers
            .iter()
            .find(|h| h.split(' ').next() == Some(name))
            .unwrap_or_else(|| panic!("no column {name}"));
        self.0.column(h).unwrap()
    }
}

fn mean_over(t: &[f64], y: &[f64], from: f64) -> f64 {
    let (mut s, mut w) = (0.0, 0.0);
    for i in 1..t.len() {
        if t[i - 1] >= from - 1e-12 {
            let dt = t[i] - t[i - 1];
            s += 0.5 * (y[i] + y[i - 1]) * dt;
            w += dt;
        }
    }
    s / w
}

/// Energy residual of the tool over the whole table, relative to the energy throughput:
/// E(T) − E(0) − ∫ (F_bit v1 + T_bit ω1 − F_top v3 − T_top ω3 − P_diss + λ ġ) dt (trapezoid).
fn energy_residual(tb: &Table) -> (f64, f64) {
    let c = Cols(tb);
    let t = &tb.times;
    let (v1, w1) = (c.c("tool.v1"), c.c("tool.w1"));
    let (fb, tbit) = (c.c("tool.F_bit"), c.c("tool.T_bit"));
    let (ft, tt) = (c.c("tool.F_top"), c.c("tool.T_top"));
    let (pd, lam, gd) = (c.c("tool.P_diss"), c.c("tool.lambda"), c.c("tool.g_dot"));
    let e: Vec<f64> = c
        .c("tool.E_kin")
        .iter()
        .zip(c.c("tool.E_pot"))
        .map(|(a, b)| a + b)
        .collect();
    let power = |i: usize| {
        fb[i] * v1[i] + tbit[i] * w1[i] - ft[i] * V3 - tt[i] * W3 - pd[i] + lam[i] * gd[i]
    };
    let throughput = |i: usize| {
        (fb[i] * v1[i]).abs()
            + (tbit[i] * w1[i]).abs()
            + (ft[i] * V3).abs()
            + (tt[i] * W3).abs()
            + pd[i]
    };
    let (mut work, mut flow) = (0.0, 0.0);
    for i in 1..t.len() {
        let dt = t[i] - t[i - 1];
        work += 0.5 * (power(i) + power(i - 1)) * dt;
        flow += 0.5 * (throughput(i) + throughput(i - 1)) * dt;
    }
    let n = t.len() - 1;
    ((e[n] - e[0] - work).abs() / flow, flow)
}

/// The external coupling's energy residual split (see `energy_balance_closes_at_the_coupling_order`):
/// the residual with the λ·ġ trapezoid left out, that trapezoid, and its a-priori bound
/// max|λ|·(tol/h)·T (constraint tolerance 1e-10 m), all over the throughput.
fn energy_residual_without_multiplier_work(tb: &Table, h: f64) -> (f64, f64, f64) {
    let c = Cols(tb);
    let t = &tb.times;
    let (v1, w1) = (c.c("tool.v1"), c.c("tool.w1"));
    let (fb, tbit) = (c.c("tool.F_bit"), c.c("tool.T_bit"));
    let (ft, tt) = (c.c("tool.F_top"), c.c("tool.T_top"));
    let (pd, lam, gd) = (c.c("tool.P_diss"), c.c("tool.lambda"), c.c("tool.g_dot"));
    let (_, flow) = energy_residual(tb);
    let power = |i: usize| fb[i] * v1[i] + tbit[i] * w1[i] - ft[i] * V3 - tt[i] * W3 - pd[i];
    let trapezoid = |f: &dyn Fn(usize) -> f64| {
        (1..t.len())
            .map(|i| 0.5 * (f(i) + f(i - 1)) * (t[i] - t[i - 1]))
            .sum::<f64>()
    };
    let work = trapezoid(&power);
    let lam_work = trapezoid(&|i| lam[i] * gd[i]);
    let n = t.len() - 1;
    let de =
        c.c("tool.E_kin")[n] + c.c("tool.E_pot")[n] - c.c("tool.E_kin")[0] - c.c("tool.E_pot")[0];
    let lam_max = lam.iter().fold(0.0f64, |m, l| m.max(l.abs()));
    (
        (de - work).abs() / flow,
        lam_work / flow,
        lam_max * (1e-10 / h) * (t[n] - t[0]) / flow,
    )
}

/// The deepest cut of the recorded trajectory at angle θ modulo the pitch over the passes that
/// ended at least `lag` rad of rotation before φ_now: rebuilt from (φ1, x1) alone, cells of
/// `cells` per pitch, then checked against the reported surface x_ref.
fn worst_surface_violation(tb: &Table, from: f64) -> (f64, usize) {
    let c = Cols(tb);
    let (t, phi, x, xref, wob) = (
        &tb.times,
        c.c("tool.phi1"),
        c.c("tool.x1"),
        c.c("bit.x_ref"),
        c.c("bit.WOB"),
    );
    const CELLS: usize = 256;
    const LAG: f64 = 0.1; // rad: a pass enters the surface once the bit has turned 0.1 rad on
    let cell = |a: f64| ((a.rem_euclid(PITCH)) / PITCH * CELLS as f64) as usize % CELLS;
    let mut deep = vec![f64::NEG_INFINITY; CELLS];
    let mut pending = 0usize;
    let (mut worst, mut checked) = (0.0f64, 0usize);
    for i in 0..t.len() {
        // The forward runs of these scenarios never turn back (ω1 > 0.7 rad/s), so "earlier
        // pass" = a point at least LAG behind in angle.
        while pending < i && phi[pending] <= phi[i] - LAG {
            let k = cell(phi[pending]);
            deep[k] = deep[k].max(x[pending]);
            pending += 1;
        }
        if t[i] < from {
            continue;
        }
        let k = cell(phi[i]);
        if deep[k].is_finite() && wob[i] > 0.0 {
            // Within a cell the trajectory's depth varies by at most x1' Δt over a cell's
            // rotation: the bound below allows 2 cells at the slowest speed.
            worst = worst.max(deep[k] - xref[i]);
            checked += 1;
        }
    }
    (worst, checked)
}

#[test]
fn sixty_seconds_stay_physical_and_both_couplings_agree() {
    let tmp = tempfile_dir("long");
    let dir = tmp.path();
    let mut stats = Vec::new();
    for name in ["seed000_internal.toml", "seed000_external.toml"] {
        let tb = run(name, 60.0, 2e-4, 5, &[], dir);
        let c = Cols(&tb);
        let t = &tb.times;
        let (wob, tob, h, h_raw) = (
            c.c("bit.WOB"),
            c.c("bit.TOB"),
            c.c("bit.h"),
            c.c("bit.h_raw"),
        );
        let (x1, w1, phi1, phi2) = (
            c.c("tool.x1"),
            c.c("tool.w1"),
            c.c("tool.phi1"),
            c.c("tool.phi2"),
        );
        // Loads only in contact, never negative, never with the bit above the surface.
        for i in 0..t.len() {
            assert!(
                wob[i] >= 0.0 && tob[i] >= 0.0,
                "{name} t = {}: WOB {} TOB {}",
                t[i],
                wob[i],
                tob[i]
            );
            if wob[i] > 0.0 {
                assert!(
                    h_raw[i] > 0.0,
                    "{name} t = {}: WOB {} with h_raw {}",
                    t[i],
                    wob[i],
                    h_raw[i]
                );
            }
        }
        let (viol, checked) = worst_surface_violation(&tb, 1.0);
        // x1 changes by at most 1e-2 m/s × (cell of π/512 rad at the slowest 0.7 rad/s)
        // ≈ 9e-5 m inside one cell: 1e-4 m is two orders below the 0.7-mm depth of cut, while
        // a surface taken from a pass in the air (the latest rule's defect) is off by mm.
        eprintln!("{name}: surface ≥ the deepest earlier cut, worst shortfall {viol:e} m over {checked} points");
        assert!(
            checked > 40_000 && viol < 1e-4,
            "{name}: surface above an earlier cut by {viol} m"
        );
        // Advance rate against the cutters' removal rate z h ω/2π, over 10-60 s.
        let i0 = t.iter().position(|&s| s >= 10.0).unwrap();
        let n = t.len() - 1;
        let advance = (x1[n] - x1[i0]) / (t[n] - t[i0]);
        let removal: Vec<f64> = (0..t.len()).map(|i| Z * h[i] * w1[i] / TAU).collect();
        let removal = mean_over(t, &removal, 10.0);
        eprintln!("{name}: advance {advance:e} m/s, mean z h ω/2π {removal:e} m/s, feed {V3:e}");
        // Both are the mean feed; they differ by the change of the layer h over the window and
        // by the cubic Hermite/trapezoid error: measured below 0.2 %; bound 1 %.
        assert!(
            (advance / removal - 1.0).abs() < 0.01,
            "{name}: {advance} vs {removal}"
        );
        assert!(
            (advance / V3 - 1.0).abs() < 0.01,
            "{name}: advance {advance} vs feed {V3}"
        );
        // Twist: the steady (P + M/d)/(k1 d) ≈ 0.2 rad; it must stay below 0.5 rad (the paper
        // set wound up ~10 rad before letting go).
        let twist = (0..t.len())
            .map(|i| (phi2[i] - phi1[i]).abs())
            .fold(0.0, f64::max);
        eprintln!("{name}: max twist {twist} rad");
        assert!(twist < 0.5, "{name}: twist {twist} rad");
        let (res, flow) = energy_residual(&tb);
        eprintln!("{name}: energy residual {res:e} of the throughput {flow} J");
        // The tool's loads are held/extrapolated over a step while the balance integrates the
        // 1-ms samples by the trapezoid rule: measured 1.1e-5 (internal) and 1.9e-5 (external)
        // of the throughput; bound 1e-4. `energy_balance_closes_at_the_coupling_order` shows
        // that the residual falls with the step.
        assert!(res < 1e-4, "{name}: energy residual {res}");
        let w_lo = w1[i0..].iter().copied().fold(f64::INFINITY, f64::min);
        let w_hi = w1[i0..].iter().copied().fold(f64::NEG_INFINITY, f64::max);
        stats.push([
            mean_over(t, &h, 10.0),
            mean_over(t, &wob, 10.0),
            mean_over(t, &tob, 10.0),
            mean_over(t, &w1, 10.0),
            w_lo,
            w_hi,
        ]);
    }
    let names = [
        "mean h", "mean WOB", "mean TOB", "mean ω1", "min ω1", "max ω1",
    ];
    for (k, name) in names.iter().enumerate() {
        let (a, b) = (stats[0][k], stats[1][k]);
        let rel = (a - b).abs() / a.abs();
        eprintln!("internal vs external, 10-60 s: {name} {a:.6e} vs {b:.6e} (rel {rel:.2e})");
        // The two couplings are two first-order discretisations of one problem (convergence
        // test: 5e-3 and 3e-3 of the ranges at 2e-4 s); the statistics of the 60-s runs
        // agree to a measured ≤ 1 %; bound 2 %.
        assert!(rel < 0.02, "{name}: internal {a} vs external {b}");
    }
}

/// The energy residual over 5 s at h = 4e-4, 2e-4, 1e-4 s, every communication point recorded.
/// Internal coupling: measured 8.9e-8, 2.2e-8, 5.5e-9 of the throughput, second order (the
/// trapezoid over the points; the Gauss–Seidel + foh loads are exact at them); asserted: each
/// halving cuts it by 2^1.5 at least. External: the residual is dominated by the trapezoid of
/// λ·ġ, the work of the multiplier on the constraint's rate residual, which the master's solver
/// leaves anywhere within its tolerance |ġ| ≤ tol/h (tol = 1e-10 m): a term of chaotic sign
/// (measured 1.1e-6, 1.6e-6, 6.2e-7 of the throughput with issue #14's delay windows and
/// Gauss–Seidel interpolation; −5.0e-6 at 2e-4 s with the windows alone; 1.2e-6, 1.1e-6,
/// 5.7e-7 before both), bounded a priori by max|λ|·(tol/h)·T/throughput (2.6e-5, 5.2e-5,
/// 1.0e-4) and asserted against that bound. The rest of the balance closes like the internal
/// one: measured 1.2e-7, 6.5e-8, 1.7e-8; asserted below 3e-7 everywhere and falling overall.
#[test]
fn energy_balance_closes_at_the_coupling_order() {
    let tmp = tempfile_dir("energy");
    let dir = tmp.path();
    for name in ["seed000_internal.toml", "seed000_external.toml"] {
        let steps = [4e-4, 2e-4, 1e-4];
        let tables: Vec<Table> = steps
            .iter()
            .map(|&h| run(name, 5.0, h, 1, &[], dir))
            .collect();
        let res: Vec<f64> = tables.iter().map(|tb| energy_residual(tb).0).collect();
        let orders: Vec<f64> = res.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        eprintln!("{name}: energy residual at h = 4e-4, 2e-4, 1e-4 s: {res:?}, orders {orders:?}");
        if name.contains("internal") {
            for o in orders {
                assert!(o > 1.5, "{name}: residuals {res:?}");
            }
        } else {
            let mut rest = Vec::new();
            for (tb, &h) in tables.iter().zip(&steps) {
                let (without, work, bound) = energy_residual_without_multiplier_work(tb, h);
                eprintln!("{name}: h = {h}: residual without λ·ġ {without:e}, λ·ġ work {work:e} (a-priori bound {bound:e})");
                assert!(work.abs() <= bound, "{name}: λ·ġ work {work} above {bound}");
                rest.push(without);
            }
            assert!(
                rest.iter().all(|&r| r < 3e-7) && rest[2] < rest[0],
                "{name}: residuals without λ·ġ {rest:?}"
            );
        }
    }
}

/// Stable cutting (the stability map's verdict for a soft formation, ε = 0.5 MPa, at 10 m/h and
/// 60 rpm: all roots in the left half-plane): over 30-40 s the means of h, WOB, TOB and λ meet
/// the closed forms h = 2π v3/(z ω3), WOB = z r ζ ε h + z r l σ, TOB = ½ z r² ε h + ½ z r² ξ μ l σ
/// and λ = −M/d, in both couplings; and λ = −(M + J1 φ̈1)/d holds at every point (eq 13 row 3).
#[test]
fn steady_state_of_stable_cutting_meets_the_closed_forms() {
    let tmp = tempfile_dir("steady");
    let dir = tmp.path();
    // BitRock's defaults (bit_rock::Params) and the scenarios' values.
    let (r, zeta, l, sigma, mu, xi) = (0.05, 0.6, 1e-4, 50e6, 0.6, 1.0);
    let eps = 0.5e6;
    let h = TAU * V3 / (Z * W3);
    let wob = Z * r * zeta * eps * h + Z * r * l * sigma;
    let tob = 0.5 * Z * r * r * eps * h + 0.5 * Z * r * r * xi * mu * l * sigma;
    let lambda = -tob / 1e-3;
    // The configuration is taken from the stability map: every root in the left half-plane.
    {
        use seed000_reference::stability::{Linear, Regime};
        let mut plan =
            drillcosim::scenario::load(&root().join("scenarios/seed000_external.toml")).unwrap();
        seed000_reference::set_start(&mut plan, "bit.epsilon", eps).unwrap();
        let setup = seed000_reference::Setup::from_plan(&plan).unwrap();
        let (regime, s) = Linear::new(&setup.tool, &setup.bit, V3, W3).regime(24);
        eprintln!(
            "stability map at ε = {eps:e} Pa, 10 m/h, 60 rpm: {} (s = {s})",
            regime.name()
        );
        assert_eq!(regime, Regime::Stable, "rightmost root {s}");
    }
    for name in ["seed000_internal.toml", "seed000_external.toml"] {
        let tb = run(name, 40.0, 2e-4, 5, &[("bit", "epsilon = 0.5e6")], dir);
        let c = Cols(&tb);
        let t = &tb.times;
        let got = [
            ("h", mean_over(t, &c.c("bit.h"), 30.0), h),
            ("WOB", mean_over(t, &c.c("bit.WOB"), 30.0), wob),
            ("TOB", mean_over(t, &c.c("bit.TOB"), 30.0), tob),
            ("lambda", mean_over(t, &c.c("tool.lambda"), 30.0), lambda),
        ];
        for (what, mean, exact) in got {
            let ratio = mean / exact;
            eprintln!("{name}: mean {what} {mean:.6e}, closed form {exact:.6e}, ratio {ratio:.6}");
            // The sign functions of eqs 3-4 are smooth: at ẋ1 = v3 = v_eps_axial and
            // ω1 = 2π ≫ ω_eps they are 1 to 1e-16; what is left is the decaying torsional
            // oscillation (±0.04 rad/s at 30 s) and the step. Measured: internal 1.000000 for
            // all four; external h 1.00080, WOB 1.00003, TOB and λ 1.00008 — the master looks
            // x1(t − t_n) up at t_k, one step behind: v3 h_step / h = 8e-4. Bound 1 %.
            assert!(
                (ratio - 1.0).abs() < 0.01,
                "{name}: {what} {mean} vs {exact}"
            );
        }
        // Eq 13 row 3 at every recorded point: J1 φ̈1 = T_bit − d λ with T_bit = −M, the input
        // the tool applied. Rounding of a few terms of size |λ| d ~ 20 N m: 1e-9 relative.
        let (lam, acc, tbit) = (c.c("tool.lambda"), c.c("tool.der(w1)"), c.c("tool.T_bit"));
        let worst = (0..t.len())
            .map(|i| (lam[i] - (tbit[i] - 0.05 * acc[i]) / 1e-3).abs() / lam[i].abs().max(1.0))
            .fold(0.0, f64::max);
        eprintln!("{name}: λ = −(M + J1 φ̈1)/d, worst relative residual {worst:e}");
        assert!(worst < 1e-9, "{name}: λ identity off by {worst}");
    }
}

/// A scratch directory, removed when the test ends.
fn tempfile_dir(tag: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("seed000_{tag}_"))
        .tempdir()
        .unwrap()
}

/// The full string (`scenarios/full_string.toml` as shipped: chain + RSS + tool + bit, delay
/// buffer with the deepest-cut rule, Morse cone in the master, 115 rpm, 10 m/h) over 60 s at
/// its step 2e-4 s: loads only in contact, never negative, never with the bit above the
/// deepest earlier cut; the bit advances at the feed and at the cutters' removal rate
/// z h ω/2π; its speed is the rate of its angle; the cone's twist small; and the regime the
/// README names: stable cutting (the bit's torsional start transient decays, as the stability
/// map says at 12 rad/s and 10 m/h), the BHA speed modulated by the RSS pads at 3× rotation.
#[test]
fn full_string_sixty_seconds_stay_physical() {
    let tmp = tempfile_dir("full_string");
    let dir = tmp.path();
    let vars = r#"variables = ["chain.omega", "chain.phi_b", "tool.x1", "tool.v1", "tool.phi1",
  "tool.w1", "tool.phi2", "tool.lambda", "bit.WOB", "bit.TOB", "bit.h", "bit.h_raw", "bit.x_ref"]"#;
    let tb = run_with("full_string.toml", 60.0, 2e-4, 5, &[], dir, vars);
    let c = Cols(&tb);
    let t = &tb.times;
    let (wob, tob, h, h_raw) = (
        c.c("bit.WOB"),
        c.c("bit.TOB"),
        c.c("bit.h"),
        c.c("bit.h_raw"),
    );
    let (x1, w1, phi1, phi2, bha) = (
        c.c("tool.x1"),
        c.c("tool.w1"),
        c.c("tool.phi1"),
        c.c("tool.phi2"),
        c.c("chain.omega"),
    );
    for i in 0..t.len() {
        assert!(
            wob[i] >= 0.0 && tob[i] >= 0.0,
            "t = {}: WOB {} TOB {}",
            t[i],
            wob[i],
            tob[i]
        );
        assert!(
            wob[i] == 0.0 || h_raw[i] > 0.0,
            "t = {}: WOB {} with h_raw {}",
            t[i],
            wob[i],
            h_raw[i]
        );
        // worst_surface_violation assumes forward rotation.
        assert!(
            w1[i] >= 0.0,
            "t = {}: the bit turns back, w1 = {}",
            t[i],
            w1[i]
        );
    }
    let (viol, checked) = worst_surface_violation(&tb, 1.0);
    eprintln!("full string: surface >= the deepest earlier cut, worst shortfall {viol:e} m over {checked} points");
    // As for the seed-000 runs (x1 moves < 1e-5 m inside a cell at >= 11 rad/s): 1e-5 m, 3 %
    // of the 0.36-mm depth of cut.
    assert!(
        checked > 40_000 && viol < 1e-5,
        "surface above an earlier cut by {viol} m"
    );
    // Advance over 10-60 s against the feed and against z h ω/2π (measured 0.01 % and 0.16 %
    // apart; bound 1 %, as for the seed-000 runs).
    let i0 = t.iter().position(|&s| s >= 10.0).unwrap();
    let n = t.len() - 1;
    let advance = (x1[n] - x1[i0]) / (t[n] - t[i0]);
    let removal: Vec<f64> = (0..t.len()).map(|i| Z * h[i] * w1[i] / TAU).collect();
    let removal = mean_over(t, &removal, 10.0);
    eprintln!(
        "full string: advance {advance:e} m/s, mean z h ω/2π {removal:e} m/s, feed {V3:e} m/s"
    );
    assert!((advance / V3 - 1.0).abs() < 0.01, "advance {advance}");
    assert!(
        (advance / removal - 1.0).abs() < 0.01,
        "advance {advance} vs {removal}"
    );
    // The recorded speed is the rate of the recorded angle (the coupling resolves the bit):
    // trapezoid over 1-ms rows, |ẅ1| ≲ 1e3 rad/s³ after the start, error ≲ 60 s × 1e3 × 1e-6/12
    // = 5e-3 rad; measured 2e-5 rad.
    let drift = rate_drift(t, &w1, &phi1);
    eprintln!("full string: |∫w1 dt − Δφ1| ≤ {drift:e} rad");
    assert!(drift < 5e-3, "w1 is not the rate of phi1: {drift} rad");
    // Twist: steady (P + M/d)/(k1 d) = (3.2 kN + 105 N m/1e-3 m)/1e6 N/rad = 0.11 rad;
    // measured max 0.118 rad (start transient); bound 0.2 rad.
    let twist = (0..t.len())
        .map(|i| (phi2[i] - phi1[i]).abs())
        .fold(0.0, f64::max);
    eprintln!("full string: max twist {twist} rad");
    assert!(twist < 0.2, "twist {twist} rad");
    // Regime: stable cutting, the bit speed steady to < 1 % of its mean over 10-60 s (measured
    // 0.3 %), and the BHA speed's largest line at three times the rotation (three RSS pads;
    // plain periodogram on 0.02-Hz bins, bound one bin + the speed's spread).
    let sel: Vec<usize> = (i0..t.len()).collect();
    let stats = |y: &[f64]| {
        let m = sel.iter().map(|&i| y[i]).sum::<f64>() / sel.len() as f64;
        let v = sel.iter().map(|&i| (y[i] - m).powi(2)).sum::<f64>() / sel.len() as f64;
        (m, v.sqrt())
    };
    let (w_mean, w_std) = stats(&w1);
    let (b_mean, _) = stats(&bha);
    let (mut best, mut f_best) = (0.0, 0.0);
    for k in 1..=500 {
        let f = 0.02 * k as f64;
        let (mut re, mut im) = (0.0, 0.0);
        for &i in &sel {
            let (s, co) = (TAU * f * t[i]).sin_cos();
            re += (bha[i] - b_mean) * co;
            im += (bha[i] - b_mean) * s;
        }
        let p = re * re + im * im;
        if p > best {
            best = p;
            f_best = f;
        }
    }
    let pads = 3.0 * b_mean / TAU;
    eprintln!(
        "full string: bit speed {w_mean:.4} ± {w_std:.4} rad/s, BHA mean {b_mean:.4} rad/s, BHA line {f_best:.2} Hz (3 × rotation {pads:.3} Hz)"
    );
    assert!(
        w_std / w_mean < 0.01,
        "bit speed {w_mean} ± {w_std}: not steady"
    );
    assert!(
        (f_best - pads).abs() < 0.05,
        "BHA line {f_best} Hz vs pads {pads} Hz"
    );
}

/// The 66-rpm variant `scenarios/full_string_stick_slip.toml` (issue: its 66-rpm run was not
/// step-converged). The string stalls, and the fixed feed presses the bit in until its full
/// torque M_cut + M_fric is 0.4-1.3 kN m while it creeps inside BitRock's friction band
/// |w1| < omega_eps = 1 rad/s, where the torque -(M_cut + M_fric) sgn_s(w1) is a damper of
/// rate c = 1.5 (M_cut + M_fric)/omega_eps on the bit's J1 + m1 d^2 = 0.05 kg m2. BitRock is algebraic in the tool's outputs, so an
/// explicit coupling samples that damper: the bit speed's step map has the loop gain a = h c/J,
/// unstable at a > 1 with foh (a > 2 with zoh, and for fixed-point sweeps), which starts a
/// period-2 (Nyquist) oscillation of w1 (`scripts/stickslip_study.py` measures the onset at
/// a = 1.0-1.1 for h = 2e-4 ... 2.5e-5 s). The scenario now couples with Newton (an implicit
/// step: the torque over the step meets the bit law at the step's end), which resolves it at
/// any a. Checked here over the first 5 s at the shipped h = 2e-4 s, where a reaches > 2
/// (neither explicit nor fixed-point coupling could run it): no step-to-step oscillation, w1
/// the rate of phi1, and the same trajectory as explicit Gauss–Seidel at h/8 = 2.5e-5 s, where
/// that coupling is still stable (a < 1 up to 5 s, asserted) — an independent reference.
#[test]
fn full_string_stick_slip_has_no_step_to_step_oscillation() {
    let tmp = tempfile_dir("full_string_kin");
    let dir = tmp.path();
    let vars = r#"variables = ["chain.omega", "tool.phi1", "tool.w1", "bit.M_cut", "bit.M_fric"]"#;
    let text =
        std::fs::read_to_string(root().join("scenarios/full_string_stick_slip.toml")).unwrap();
    let shipped = shipped_coupling(&text);
    assert!(shipped.contains("newton"), "{shipped}");
    let (stop, h) = (5.0, 2e-4);
    let tb = run_method(
        "full_string_stick_slip.toml",
        stop,
        h,
        1,
        &[],
        dir,
        vars,
        &shipped,
    );
    let reference = run_method(
        "full_string_stick_slip.toml",
        stop,
        h / 8.0,
        8,
        &[],
        dir,
        vars,
        GAUSS_SEIDEL_FOH,
    );
    // The loop gain of the bit's friction band, per row (TwoMassTool's J1 = 0.05 kg m2,
    // m1 = 15 kg, d = 1e-3 m/rad; the scenario's omega_eps = 1 rad/s).
    let gain = |tb: &Table, h: f64| -> f64 {
        let c = Cols(tb);
        let (w1, mc, mf) = (c.c("tool.w1"), c.c("bit.M_cut"), c.c("bit.M_fric"));
        let j = 0.05 + 15.0 * 1e-6;
        (0..w1.len())
            .map(|i| {
                let y = (w1[i] / 1.0).clamp(-1.0, 1.0);
                h * 1.5 * (mc[i] + mf[i]) * (1.0 - y * y) / j
            })
            .fold(0.0, f64::max)
    };
    let (a, a_ref) = (gain(&tb, h), gain(&reference, h / 8.0));
    eprintln!("stick-slip string: loop gain a up to {a:.2} at h = {h}, {a_ref:.2} at h/8");
    // The defect's regime is reached (measured a = 5.7): explicit and fixed-point coupling
    // are unstable there.
    assert!(a > 2.0, "the run never reaches the stiff band: a = {a}");
    // The reference is explicit and valid only while a < 1 (measured 0.71).
    assert!(a_ref < 1.0, "explicit reference unstable: a = {a_ref}");
    let c = Cols(&tb);
    let (t, w1, phi1) = (&tb.times, c.c("tool.w1"), c.c("tool.phi1"));
    // Second difference over consecutive steps, ẅ1 h²: the tool's fastest mode (the thread,
    // 141 rad/s) at an amplitude of 1 rad/s gives 2e4 rad/s³ × 4e-8 s² = 8e-4 rad/s; a
    // period-2 oscillation of amplitude A gives 4A (explicit at 1e-4 s: 0.6 rad/s by 3.3 s).
    // Measured 2.4e-3 (the start transient); bound 0.03 rad/s, an oscillation of 7.5 mrad/s.
    let worst = w1
        .windows(3)
        .map(|w| (w[2] - 2.0 * w[1] + w[0]).abs())
        .fold(0.0, f64::max);
    eprintln!("stick-slip string: max |Δ²w1| = {worst:e} rad/s");
    assert!(worst < 0.03, "second difference of w1 up to {worst} rad/s");
    // w1 is the rate of phi1 (trapezoid over every step: error ≲ T |ẅ1| h²/12 = 5 s × 2e4
    // × 4e-8/12 = 3e-4 rad); measured 2e-7 rad; bound 1e-3 rad.
    let drift = rate_drift(t, &w1, &phi1);
    eprintln!("stick-slip string: |∫w1 dt − Δφ1| ≤ {drift:e} rad");
    assert!(drift < 1e-3, "w1 is not the rate of phi1: {drift} rad");
    // Against the explicit reference at h/8, at the same instants (every step of h): both are
    // second-order couplings; the seed-000 tool + bit is within 5e-4 of its
    // signals' ranges of the monolithic reference at 2e-4 s (seed000_reference), so the two
    // may differ by 1e-3 of the range (measured: w1 1.3e-4, BHA speed 2e-6 of their ranges).
    let r = Cols(&reference);
    assert_eq!(reference.times.len(), t.len());
    for (name, y) in [("tool.w1", &w1), ("chain.omega", &c.c("chain.omega"))] {
        let yr = r.c(name);
        let range =
            yr.iter().fold(f64::MIN, |m, &v| m.max(v)) - yr.iter().fold(f64::MAX, |m, &v| m.min(v));
        let diff = (0..t.len())
            .map(|i| (y[i] - yr[i]).abs())
            .fold(0.0, f64::max);
        eprintln!("stick-slip string: {name} Newton h vs explicit h/8: max difference {diff:e} of range {range}");
        assert!(diff < 1e-3 * range, "{name}: {diff} of range {range}");
    }
}

/// The 66-rpm string under a constant hook load (`scenarios/full_string_stick_slip_wob.toml`,
/// TwoMassTool spindle_mode = 3), at its shipped Newton coupling and step, over 8 s: the spindle
/// pushes the pipe with W_set through k2 at every step (F_top = −W_set), and the tool's axial
/// momentum obeys (m1 v1 + m2 v2)' = W_set − α2 v2 + F_bit (the thread force and the cone's
/// multiplier are internal), so the weight on bit self-limits instead of growing with the stall
/// as under the fixed feed.
#[test]
fn full_string_hook_load_balances_the_tool_axially() {
    let name = "full_string_stick_slip_wob.toml";
    let tmp = tempfile_dir("full_string_wob");
    let text = std::fs::read_to_string(root().join("scenarios").join(name)).unwrap();
    let w_set: f64 = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("W_set = "))
        .and_then(|r| r.split_whitespace().next())
        .unwrap()
        .parse()
        .unwrap();
    let shipped = shipped_coupling(&text);
    assert!(shipped.contains("newton"), "{shipped}");
    let vars = r#"variables = ["tool.v1", "tool.v2", "tool.F_bit", "tool.F_top", "bit.WOB"]"#;
    let (stop, h) = (8.0, 2e-4);
    let tb = run_method(name, stop, h, 1, &[], tmp.path(), vars, &shipped);
    let c = Cols(&tb);
    let (t, v1, v2, f_bit, f_top) = (
        &tb.times,
        c.c("tool.v1"),
        c.c("tool.v2"),
        c.c("tool.F_bit"),
        c.c("tool.F_top"),
    );
    // k2 (x2 − x3) with x3 = x2 + W_set/k2: −W_set up to the rounding of x2 + 1e-3 m.
    let worst_top = f_top.iter().map(|f| (f + w_set).abs()).fold(0.0, f64::max);
    assert!(
        worst_top < 1e-9 * w_set,
        "F_top off −W_set by {worst_top} N"
    );
    // Momentum balance over 1-8 s (after the first contact), trapezoid over every step, with
    // TwoMassTool's m1 = 15, m2 = 500 kg, α2 = 2e5 N s/m. The inputs are linear over a step
    // and the tool's fastest mode (141 rad/s) swings v by < 1e-4 m/s, so the quadrature error
    // is ~ T |f''| h²/12 < 1e-3 N s against an impulse W_set T = 3.5e4 N s (measured residual
    // 2.8e-6 N s); bound 0.1 N s, while a feed force off by 1 % leaves 350 N s and a missing
    // α2 v2 (1.5 mm/s) 2e3 N s.
    let (m1, m2, alpha2) = (15.0, 500.0, 2.0e5);
    let i0 = t.iter().position(|&x| x >= 1.0).unwrap();
    let force = |i: usize| w_set - alpha2 * v2[i] + f_bit[i];
    let impulse: f64 = (i0 + 1..t.len())
        .map(|i| 0.5 * (force(i) + force(i - 1)) * (t[i] - t[i - 1]))
        .sum();
    let n = t.len() - 1;
    let dp = m1 * (v1[n] - v1[i0]) + m2 * (v2[n] - v2[i0]);
    eprintln!(
        "hook-load string: momentum change {dp:e} N s, impulse {impulse:e} N s, F_top within \
         {worst_top:e} N of -W_set"
    );
    assert!(
        (dp - impulse).abs() < 0.1,
        "axial momentum {dp} N s vs impulse {impulse} N s"
    );
    // Self-limiting: after the first contact the weight on bit stays near W_set − α2 v2 (its
    // axial swings measured 4296-4918 N over 5-20 s at W_set = 5 kN), where the fixed feed's
    // stalled bit gains 7.1 kN/s; the bound W_set + 20 % fails on such a growth within 1 s.
    let wob = c.c("bit.WOB");
    let wob_max = wob[i0..].iter().fold(0.0f64, |m, &w| m.max(w));
    assert!(wob_max < 1.2 * w_set, "WOB up to {wob_max} N");
}

/// Largest |∫w dt − (φ − φ(0))| along the rows (trapezoid): how far the recorded speed is from
/// being the rate of the recorded angle.
fn rate_drift(t: &[f64], w: &[f64], phi: &[f64]) -> f64 {
    let mut integral = 0.0;
    let mut drift = 0.0f64;
    for i in 1..t.len() {
        integral += 0.5 * (w[i] + w[i - 1]) * (t[i] - t[i - 1]);
        drift = drift.max((integral - (phi[i] - phi[0])).abs());
    }
    drift
}

/// A scenario's `[simulation]` coupling lines as shipped (all but stop and step), for
/// [`run_method`].
fn shipped_coupling(scenario: &str) -> String {
    let head = scenario.find("[simulation]").unwrap();
    let end = scenario[head..].find("\n[").unwrap() + head;
    scenario[head..end]
        .lines()
        .skip(1)
        .filter(|l| !l.starts_with("stop") && !l.starts_with("step"))
        .map(|l| format!("{l}\n"))
        .collect()
}
