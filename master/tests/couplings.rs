//! The master's delay-buffer and constraint couplings against analytic and monolithic
//! references, on small exact test units (the algorithms are generic over `Unit`, so these
//! isolate the coupling from any FMU's integrator).

mod common;

use drillcosim::algorithm::{run, Wiring};
use drillcosim::coupling::{
    Constraint, Delay, DelayKind, Elements, Extrapolation, Method, Recorded, Simulation,
};
use drillcosim::recorder::Observer;
use drillcosim::slave::{Slot, Unit};

/// A saved (state, inputs, input slopes, time).
type Saved = (Vec<f64>, Vec<f64>, Vec<f64>, f64);

/// A unit with a polynomial state update that is exact for inputs linear over the step.
/// Variables by value reference: the closure `outputs` maps (state, inputs) to reads.
#[derive(Clone)]
struct Exact {
    name: &'static str,
    /// State vector and its update x ← step(x, u, du, t, h).
    x: Vec<f64>,
    u: Vec<f64>,
    du: Vec<f64>,
    update: fn(&mut [f64], &[f64], &[f64], f64, f64),
    output: fn(&[f64], &[f64], f64, u32) -> f64,
    /// Value reference of input j is `inputs_from + j`.
    inputs_from: u32,
    t: f64,
    saved: [Option<Saved>; 2],
}

impl Unit for Exact {
    fn name(&self) -> &str {
        self.name
    }
    fn exit_initialization(&mut self) -> Result<(), String> {
        Ok(())
    }
    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = (self.output)(&self.x, &self.u, self.t, vr);
        }
        Ok(())
    }
    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        for (&vr, &v) in vrs.iter().zip(values) {
            let j = (vr - self.inputs_from) as usize;
            self.u[j] = v;
            self.du[j] = 0.0;
        }
        Ok(())
    }
    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String> {
        for (&vr, &v) in vrs.iter().zip(slopes) {
            self.du[(vr - self.inputs_from) as usize] = v;
        }
        Ok(())
    }
    fn can_interpolate(&self) -> bool {
        true
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        (self.update)(&mut self.x, &self.u, &self.du, t, h);
        for (u, du) in self.u.iter_mut().zip(self.du.iter_mut()) {
            *u += *du * h;
            *du = 0.0;
        }
        self.t = t + h;
        Ok(())
    }
    fn save(&mut self, slot: Slot) -> Result<(), String> {
        self.saved[slot as usize] = Some((self.x.clone(), self.u.clone(), self.du.clone(), self.t));
        Ok(())
    }
    fn restore(&mut self, slot: Slot) -> Result<(), String> {
        let (x, u, du, t) = self.saved[slot as usize].clone().ok_or("nothing saved")?;
        (self.x, self.u, self.du, self.t) = (x, u, du, t);
        Ok(())
    }
}

struct Rows(Vec<(f64, Vec<f64>)>);
impl Observer for Rows {
    fn record(&mut self, t: f64, v: &[f64]) -> Result<(), String> {
        self.0.push((t, v.to_vec()));
        Ok(())
    }
}

fn sim(stop: f64, step: f64, extrapolation: Extrapolation) -> Simulation {
    Simulation {
        start: 0.0,
        stop,
        step,
        extrapolation,
        method: Method::GaussSeidel,
    }
}

fn go(units: &mut [Exact], e: &Elements, s: &Simulation) -> Vec<(f64, Vec<f64>)> {
    let c = Wiring::new(units.len(), e);
    let mut rows = Rows(Vec::new());
    run(units, &c, s, 1, &mut rows, &mut |_| {}, &|i, vr| {
        format!("{i}.{vr}")
    })
    .unwrap();
    rows.0
}

fn rec(instance: usize, vr: u32) -> Recorded {
    Recorded {
        instance,
        vr,
        ty: drillcosim::model_description::Type::Real,
        header: String::new(),
    }
}

/// ẋ = u as a unit: vr 0 = x, 1 = ẋ (the input's present value), 2 = u (input).
fn integrator(x0: f64) -> Exact {
    Exact {
        name: "int",
        x: vec![x0],
        u: vec![0.0],
        du: vec![0.0],
        update: |x, u, du, _t, h| x[0] += u[0] * h + 0.5 * du[0] * h * h,
        output: |x, u, _t, vr| if vr == 0 { x[0] } else { u[0] },
        inputs_from: 2,
        t: 0.0,
        saved: [None, None],
    }
}

fn fixed_delay_error(h: f64, extrapolation: Extrapolation) -> f64 {
    fixed_delay_error_iterated(h, extrapolation, 1)
}

fn fixed_delay_error_iterated(h: f64, extrapolation: Extrapolation, iterations: usize) -> f64 {
    let mut units = [integrator(1.0)];
    let delays = [Delay {
        from: (0, 0),
        from_rate: Some(1),
        to: (0, 2),
        kind: DelayKind::Time(1.0),
        gain: -1.0,
        offset: 0.0,
        label: "x(t-1) -> u".into(),
        params: Vec::new(),
    }];
    let e = Elements {
        connections: &[],
        delays: &delays,
        constraints: &[],
        recorded: &[rec(0, 0)],
        order: &[0],
    };
    let mut s = sim(5.0, h, extrapolation);
    if iterations > 1 {
        s.method = Method::FixedPoint {
            iterations,
            tolerance: 1e-8,
        };
    }
    let rows = go(&mut units, &e, &s);
    rows.iter()
        .map(|(t, v)| (v[0] - common::method_of_steps(*t)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn fixed_delay_matches_the_method_of_steps() {
    // Sanity of the reference: continuity at the knots and the known x(2) = −1/2 ... x(1) = 0.
    assert!(
        (common::method_of_steps(1.0) - 0.0).abs() < 1e-15
            && (common::method_of_steps(2.0) + 0.5).abs() < 1e-15
    );
    let zoh: Vec<f64> = [0.02, 0.01, 0.005]
        .iter()
        .map(|&h| fixed_delay_error(h, Extrapolation::Zoh))
        .collect();
    let foh: Vec<f64> = [0.02, 0.01, 0.005]
        .iter()
        .map(|&h| fixed_delay_error(h, Extrapolation::Foh))
        .collect();
    let order = |e: &[f64]| ((e[0] / e[1]).log2() + (e[1] / e[2]).log2()) / 2.0;
    eprintln!(
        "ẋ = −x(t−1) over 5 s: zoh errors {zoh:?} (order {:.2}), foh {foh:?} (order {:.2})",
        order(&zoh),
        order(&foh)
    );
    // A delayed input is not extrapolated (its signal over the step is in the buffer), so zoh
    // and foh are the same: the line from the delayed value at t_k with the buffer's mean over
    // the step (Simpson, exact on the Hermite segment the aligned window spans). The unit
    // integrates it exactly, so x advances by the segment's Hermite integral, h(x_j + x_j+1)/2
    // + h²(m_j − m_j+1)/12: trapezoid plus its end correction, O(h⁵) per step with slopes m
    // accurate to O(h²) (the unit's ẋ output is the line's end value) — order 4, ±0.3.
    assert_eq!(zoh, foh);
    assert!((order(&zoh) - 4.0).abs() < 0.3, "order {}", order(&zoh));
    assert!(zoh[2] < 1e-10, "error at h = 5 ms: {}", zoh[2]);
}

/// ω(t) = 1 + ½ sin t, a(t) = t + ½(1 − cos t): a unit with vr 0 = a, 1 = ω, 2 = x, 3 = ẋ
/// and input vr 4 = u (ẋ = u).
fn rotor() -> Exact {
    Exact {
        name: "rotor",
        x: vec![1.0],
        u: vec![0.0],
        du: vec![0.0],
        update: |x, u, du, _t, h| x[0] += u[0] * h + 0.5 * du[0] * h * h,
        output: |x, u, t, vr| match vr {
            0 => t + 0.5 * (1.0 - t.cos()),
            1 => 1.0 + 0.5 * t.sin(),
            2 => x[0],
            _ => u[0],
        },
        inputs_from: 4,
        t: 0.0,
        saved: [None, None],
    }
}

/// Fine monolithic solution of ẋ = −x(t*), a(t*) = a(t) − Δ (x = 1 before the start), Heun
/// at 1e-5 with linear interpolation of the stored history.
fn fine_state_dependent(delta: f64, stop: f64) -> impl Fn(f64) -> f64 {
    let a = |t: f64| t + 0.5 * (1.0 - t.cos());
    let back = |t: f64| -> f64 {
        // a is increasing (ω ≥ ½): Newton from t − Δ.
        let target = a(t) - delta;
        let mut s = t - delta;
        for _ in 0..50 {
            s -= (a(s) - target) / (1.0 + 0.5 * s.sin());
        }
        s
    };
    let h = 1e-5;
    let n = (stop / h).round() as usize;
    let mut xs = vec![1.0f64; n + 1];
    let hist = |xs: &[f64], s: f64, upto: usize| -> f64 {
        if s <= 0.0 {
            return 1.0;
        }
        let i = ((s / h).floor() as usize).min(upto.saturating_sub(1));
        let f = s / h - i as f64;
        xs[i] * (1.0 - f) + xs[(i + 1).min(upto)] * f
    };
    for k in 0..n {
        let t = k as f64 * h;
        let f0 = -hist(&xs, back(t), k);
        let pred = xs[k] + h * f0;
        xs[k + 1] = pred;
        let f1 = -hist(&xs, back(t + h), k + 1);
        xs[k + 1] = xs[k] + 0.5 * h * (f0 + f1);
    }
    move |t: f64| {
        let i = ((t / h).round() as usize).min(n);
        xs[i]
    }
}

fn state_dependent_error(h: f64, reference: &dyn Fn(f64) -> f64) -> f64 {
    let mut units = [rotor()];
    let delays = [Delay {
        from: (0, 2),
        from_rate: Some(3),
        to: (0, 4),
        kind: DelayKind::Angle {
            var: (0, 0),
            rate: Some(1),
            delta: 1.5,
            reach: 1.5,
            rule: drillcosim::delay::Rule::Latest,
        },
        gain: -1.0,
        offset: 0.0,
        label: "x(t*) -> u".into(),
        params: Vec::new(),
    }];
    let e = Elements {
        connections: &[],
        delays: &delays,
        constraints: &[],
        recorded: &[rec(0, 2)],
        order: &[0],
    };
    let rows = go(&mut units, &e, &sim(6.0, h, Extrapolation::Foh));
    rows.iter()
        .map(|(t, v)| (v[0] - reference(*t)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn state_dependent_delay_matches_a_fine_monolithic_solution() {
    let reference = fine_state_dependent(1.5, 6.0);
    let errs: Vec<f64> = [0.02, 0.01, 0.005]
        .iter()
        .map(|&h| state_dependent_error(h, &reference))
        .collect();
    let order = ((errs[0] / errs[1]).log2() + (errs[1] / errs[2]).log2()) / 2.0;
    eprintln!("ẋ = −x(t*), a(t*) = a(t) − 1.5 over 6 s, foh: errors {errs:?}, order {order:.2}");
    // The angle is extrapolated over each step by its rate and the difference of its last two
    // rates (O(h³)); the delayed signal's integral over the step is then off by O(h⁴), the run
    // by O(h³): order 3, ±0.3. The slope break where the lookup leaves the held start value
    // (a(t) = Δ) is located, else it alone would leave O(h²). The reference's own error (Heun at
    // 1e-5, linear history) is ~1e-10: below these.
    assert!((order - 3.0).abs() < 0.3, "order {order}");
    assert!(errs[2] < 2e-8, "error at 5 ms: {}", errs[2]);
}

/// m ẍ = F + λ, exact for F and λ linear over the step: vr 0 = x, 1 = v, inputs 2 = F, 3 = λ.
fn mass(m: f64) -> Exact {
    fn update(x: &mut [f64], u: &[f64], du: &[f64], _t: f64, h: f64) {
        let m = x[2];
        let (a, j) = ((u[0] + u[1]) / m, (du[0] + du[1]) / m);
        x[0] += x[1] * h + a * h * h / 2.0 + j * h * h * h / 6.0;
        x[1] += a * h + j * h * h / 2.0;
    }
    Exact {
        name: "mass",
        x: vec![0.0, 0.0, m],
        u: vec![0.0, 0.0],
        du: vec![0.0, 0.0],
        update,
        output: |x, _u, _t, vr| x[vr as usize],
        inputs_from: 2,
        t: 0.0,
        saved: [None, None],
    }
}

#[test]
fn a_constraint_between_two_units_moves_them_as_one_body() {
    // x_A − x_B = 0 through λ on A and −λ on B; F = 3 N pushes A only.
    let (ma, mb, f) = (2.0, 4.0, 3.0);
    let mut a = mass(ma);
    a.u[0] = f;
    let mut units = [a, mass(mb)];
    let constraints = [Constraint {
        terms: vec![(1.0, 0, 0, Some(1)), (-1.0, 1, 0, Some(1))],
        constant: 0.0,
        factors: vec![Vec::new(); 2],
        constant_terms: Vec::new(),
        multipliers: vec![(1.0, 0, 3), (-1.0, 1, 3)],
        tolerance: 1e-12,
        label: "xA - xB = 0".into(),
    }];
    let e = Elements {
        connections: &[],
        delays: &[],
        constraints: &constraints,
        recorded: &[rec(0, 0), rec(1, 0), rec(0, 1)],
        order: &[0, 1],
    };
    let rows = go(&mut units, &e, &sim(2.0, 0.01, Extrapolation::Zoh));
    let mut worst: f64 = 0.0;
    for (t, v) in &rows {
        let exact = f * t * t / (2.0 * (ma + mb));
        worst = worst.max((v[0] - exact).abs()).max((v[1] - exact).abs());
    }
    eprintln!("two-body constraint: worst |x − F t²/(2(mA+mB))| = {worst:e} m over 2 s");
    // The step map is affine in (λ₀, λ̇) and the units integrate exactly, so the constrained
    // motion is exact up to the solver's tolerance (1e-12 m) and rounding.
    assert!(worst < 1e-11, "{worst}");
}

/// A source whose output is sin t (vr 0), stepped exactly (no inputs).
fn sine() -> Exact {
    Exact {
        name: "sine",
        x: vec![],
        u: vec![],
        du: vec![],
        update: |_x, _u, _du, _t, _h| {},
        output: |_x, _u, t, _vr| t.sin(),
        inputs_from: 100,
        t: 0.0,
        saved: [None, None],
    }
}

/// Max |x − (1 − cos t)| over 5 s for ẋ = sin t with sin t from a source stepped first
/// (Gauss–Seidel, foh).
fn gauss_seidel_foh_error(h: f64) -> f64 {
    let mut units = [sine(), integrator(0.0)];
    let connections = [drillcosim::coupling::Connection {
        from: (0, 0),
        to: (1, 2),
        types: (
            drillcosim::model_description::Type::Real,
            drillcosim::model_description::Type::Real,
        ),
        gain: 1.0,
        offset: 0.0,
        label: "sine.y -> int.u".into(),
    }];
    let e = Elements {
        connections: &connections,
        delays: &[],
        constraints: &[],
        recorded: &[rec(1, 0)],
        order: &[0, 1],
    };
    let rows = go(&mut units, &e, &sim(5.0, h, Extrapolation::Foh));
    rows.iter()
        .map(|(t, v)| (v[0] - (1.0 - t.cos())).abs())
        .fold(0.0, f64::max)
}

#[test]
fn gauss_seidel_foh_interpolates_sources_already_stepped() {
    // The source is stepped first, so the integrator's input is set with sin(t_{k+1}) in hand:
    // it must run from sin t_k to sin t_{k+1} over the step (the trapezoid rule: error ≤
    // h²/12 · ∫|sin| over 5 s ≈ 0.3 h², second order), not from sin t_{k+1} on with the
    // backward slope (a lead of one step: O(h), first order).
    let errs: Vec<f64> = [0.02, 0.01, 0.005]
        .iter()
        .map(|&h| gauss_seidel_foh_error(h))
        .collect();
    let order = ((errs[0] / errs[1]).log2() + (errs[1] / errs[2]).log2()) / 2.0;
    eprintln!(
        "Gauss–Seidel + foh, ẋ = sin t from a stepped source: errors {errs:?}, order {order:.2}"
    );
    assert!((order - 2.0).abs() < 0.3, "order {order}");
    for (e, h) in errs.iter().zip([0.02, 0.01, 0.005]) {
        assert!(*e <= 0.3 * h * h, "h = {h}: error {e:e} > 0.3 h²");
    }
}

#[test]
fn fixed_point_sweeps_keep_the_delayed_signal() {
    // With no connection the second sweep converges at once; it redoes the step with the
    // inputs restored. A delayed input must keep its signal over the step there (the line with
    // the window's mean), not ramp from its t_k value to itself (slope 0: first order, 1e-3).
    for h in [0.02, 0.01] {
        let one = fixed_delay_error(h, Extrapolation::Foh);
        let two = fixed_delay_error_iterated(h, Extrapolation::Foh, 2);
        eprintln!("h = {h}: one sweep {one:e}, two sweeps {two:e}");
        // The same step up to the rounding of slope·h/h (1e-16 relative on the ramp).
        assert!(
            (two - one).abs() <= 1e-3 * one + 1e-14,
            "{one:e} vs {two:e}"
        );
    }
}
