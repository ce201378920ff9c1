//! The FluidPipe FMU: variable table and the [`Model`] mapping FMU values <-> physics.
//!
//! Everything is dimensionless (seed 001 eq 4): every variable has unit "" and the FMI time is
//! the dimensionless τ (the FMI independent variable still says "s", because the runtime
//! declares it so for every model).
//!
//! The number of Galerkin modes N is structural: FMI 2.0 fixes the number of continuous states
//! in the modelDescription, so N is a constant of the binary ([`N`]); in FMI 3.0 it is a
//! structural parameter (1..=[`MAX_MODES`], Configuration Mode) and the model reads N from the
//! values. The table is the named variables of [`V`] (value references independent of N)
//! followed by the N-dependent modal block built once per N at run time ([`Modal`],
//! [`table_for`]).
//!
//! N is a type parameter ([`Modes`]): [`FluidPipe`] is the N = 2 binary of the seed,
//! [`FluidPipeN4`] the `FluidPipe_N4` binary (crate `fmu_n4/`). [`N`], [`NAME`] and the
//! [`VarId`] of [`Modal`] are those of the N = 2 binary; [`Modal::vr_in`] gives the value
//! references of any N.

use crate::dynamics::{dot, shapes, Compiled};
use crate::energy::energy_at;
use crate::params::MAX_MODES;
use crate::{dissipation, flow, FlowMode, Inputs, Params};
use fmu_runtime::{
    variables, Experiment, Model, ModelInfo, Structural, Tables, Values, VarId, Variable,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::marker::PhantomData;

/// Galerkin modes of this binary (MODELS.md: N is fixed per binary; N = 2 as the seed).
pub const N: usize = 2;

/// modelName / modelIdentifier of this binary.
pub const NAME: &str = "FluidPipe";

/// Largest internal CS step for `n` modes: a quarter of the period-scale 1/λ_N² of the fastest
/// mode (N = 2: λ_2² = 39.5, so 6.3e-3 τ, ~25 steps per period of mode 2; N = 4: 1.6e-3 τ).
const fn max_step(n: usize) -> f64 {
    0.25 / ((n as f64 * PI) * (n as f64 * PI))
}

/// Default communication step: 0.02 for the seed's N = 2; for more modes small enough that an
/// importer's fixed-step explicit ME integrator (RK4: stable for h·ω < 2.8) resolves the
/// highest mode, ω_N ≈ (Nπ)² (N = 4: 158, h = 0.005 gives h·ω = 0.79).
const fn default_step(n: usize) -> f64 {
    if n <= 2 {
        0.02
    } else {
        0.005
    }
}

/// The structural constant of one binary: its N (FMI 2.0's, FMI 3.0's default), its
/// modelIdentifier and its table.
pub trait Modes: Clone + Send + Sync + std::fmt::Debug + 'static {
    const N: usize;
    const NAME: &'static str;
    /// `table_for(Self::N)`.
    fn table() -> &'static [Variable] {
        table_for(Self::N)
    }
}

/// The variable table for `n` modes, built once per n ([`build_table`]).
pub fn table_for(n: usize) -> &'static [Variable] {
    static TABLES: Tables = Tables::new();
    TABLES.get(n, build_table)
}

/// N = 2, the seed's truncation: the `FluidPipe` binary.
#[derive(Clone, Debug)]
pub struct N2;

impl Modes for N2 {
    const N: usize = N;
    const NAME: &'static str = NAME;
}

/// N = 4: the `FluidPipe_N4` binary (the truncation check of the seed's diagrams).
#[derive(Clone, Debug)]
pub struct N4;

impl Modes for N4 {
    const N: usize = 4;
    const NAME: &'static str = "FluidPipe_N4";
}

const N_MODES: &str = "Number of Galerkin modes N (structural: fixed per binary, it sets the 2N \
states; build a variant FMU for another N). Seed 001 uses N = 2";
const FLOW_MODE: &str = "Flow source: 0 = pulsating, u = u0 (1 + mu sin(omega tau)) from the \
inputs u0, mu, omega (seed 001 eq 6); 1 = direct, u and du/dtau from the inputs u_in, u_dot_in";

variables! {
    pub enum V {
        n_modes => Variable::integer(N as i32, N as i32, N as i32, N_MODES),
        beta => Variable::parameter(0.06, "", "Mass ratio beta = m_f/(m_f + m_d) (eq 4). Default 0.06: seed Table 1 densities with d_in = 76.8 mm, d_out = 127 mm (the table prints d1 > d2)").range(0.0, 1.0),
        alpha => Variable::parameter(0.005, "", "Dimensionless Kelvin-Voigt damping alpha (eq 4). Default 0.005: chosen, the seed gives no value").range(0.0, 1.0),
        kappa => Variable::parameter(5000.0, "", "Mid-plane stretching nonlinearity kappa = A l^2/(2 I) (eq 4). Default 5000: chosen (Table 1 section, span l = 3.7 m)").range(0.0, 1e8),
        xi_a => Variable::parameter(0.3, "", "Position xi_a = x_a/l of cubic constraint a (eqs 2-3). Default 0.3: chosen, the seed gives none").range(0.0, 1.0),
        xi_b => Variable::parameter(0.7, "", "Position xi_b = x_b/l of cubic constraint b (eqs 2-3). Default 0.7: chosen, the seed gives none").range(0.0, 1.0),
        k_a => Variable::parameter(0.0, "", "Cubic stiffness k_a = K_a l^5/(EI) of constraint a (eq 4). Default 0 as seed Figs 3, 4a, 10b").range(0.0, 1e9),
        k_b => Variable::parameter(0.0, "", "Cubic stiffness k_b = K_b l^5/(EI) of constraint b (eq 4). Default 0 as seed Figs 3, 4a, 10b").range(0.0, 1e9),
        flow_mode => Variable::integer(0, 0, 1, FLOW_MODE),
        u0 => Variable::input(4.0, "", "Mean dimensionless flow speed u0 (eq 6; flow_mode = 0). Default 4, above the divergence speed pi (seed Fig. 10 range 1.5-4.5)"),
        mu => Variable::input(0.4, "", "Pulsation amplitude mu (eq 6; flow_mode = 0). Default 0.4 (seed Fig. 6 range 0.2-0.6)"),
        omega => Variable::input(8.0, "", "Pulsation frequency omega per unit tau (eq 6; flow_mode = 0; the phase is omega*tau with the current omega). Default 8: chaotic, seed Fig. 5a"),
        u_in => Variable::input(0.0, "", "Flow speed u (flow_mode = 1)"),
        u_dot_in => Variable::input(0.0, "", "Flow rate du/dtau (flow_mode = 1; enters through the (1 - xi) du/dtau term of eq 5)"),
        eta_025 => Variable::output("", "Displacement eta = y/l at xi = 0.25"),
        eta_050 => Variable::output("", "Midspan displacement eta at xi = 0.5 (the seed's bifurcation diagrams)"),
        eta_075 => Variable::output("", "Displacement eta at xi = 0.75"),
        eta_dot_050 => Variable::output("", "Midspan velocity d(eta)/dtau at xi = 0.5 (the seed's phase diagrams)"),
        eta_a => Variable::output("", "Displacement eta at constraint a (xi = xi_a)"),
        eta_b => Variable::output("", "Displacement eta at constraint b (xi = xi_b)"),
        u => Variable::output("", "Flow speed u in use (from u0, mu, omega or from u_in)"),
        u_dot => Variable::output("", "Flow rate du/dtau in use"),
        E => Variable::output("", "Mechanical energy: kinetic + bending + stretching + constraints - u^2 S/2 with the current u (conserved for steady flow and alpha = 0)"),
        P_diss => Variable::output("", "Power dissipated by Kelvin-Voigt damping (dE/dtau = -P_diss for steady flow)"),
    }
}

/// The N-dependent variables, 1-based mode number r as in the paper. They follow the named
/// variables of [`V`] in the table: q[1..N], q_dot[1..N], der(q[1..N]), der(q_dot[1..N]), so the
/// state vector is [q, q_dot] as in the physics crate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Modal {
    /// q_r, modal coordinate (state, output).
    Q(usize),
    /// dq_r/dτ, modal velocity (state, output).
    QDot(usize),
    /// der(q[r]).
    DerQ(usize),
    /// der(q_dot[r]).
    DerQDot(usize),
}

impl Modal {
    /// The value reference in the table of an `n`-mode binary.
    #[inline]
    pub fn vr_in(self, n: usize) -> usize {
        let (block, r) = match self {
            Modal::Q(r) => (0, r),
            Modal::QDot(r) => (1, r),
            Modal::DerQ(r) => (2, r),
            Modal::DerQDot(r) => (3, r),
        };
        assert!((1..=n).contains(&r), "mode number {r} not in 1..={n}");
        V::TABLE.len() + block * n + (r - 1)
    }
}

/// Value references of the N = 2 binary ([`FluidPipe`]).
impl VarId for Modal {
    fn vr(self) -> usize {
        self.vr_in(N)
    }
}

/// Any variable of the table by value reference: lets one list mix [`V`] and [`Modal`]
/// (e.g. the start values given to `fmu_runtime::testing::cosim`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Id(pub usize);

impl VarId for Id {
    fn vr(self) -> usize {
        self.0
    }
}

impl From<V> for Id {
    fn from(v: V) -> Self {
        Id(v.vr())
    }
}

impl From<Modal> for Id {
    fn from(m: Modal) -> Self {
        Id(m.vr())
    }
}

fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

/// The full table for `n` modes: named variables (with `n_modes` fixed to `n`), then the
/// modal block. Its names are leaked: build it through [`table_for`], once per n.
pub fn build_table(n: usize) -> Vec<Variable> {
    {
        let mut t = V::TABLE.to_vec();
        let nf = n as f64;
        t[V::n_modes as usize] = Variable {
            start: nf,
            min: nf,
            max: nf,
            ..t[V::n_modes as usize]
        };
        let start = Params::default().q1_init;
        for r in 1..=n {
            let q0 = if r == 1 { start } else { 0.0 };
            t.push(Variable {
                ident: leak(format!("q[{r}]")),
                ..Variable::state(
                    q0,
                    "",
                    leak(format!(
                        "Modal coordinate q_{r} of mode phi_{r} = sqrt(2) sin({r} pi xi) (eq 7)"
                    )),
                )
                .element_of("q", "Modal coordinates q_1 ... q_N of the modes phi_r = sqrt(2) sin(r pi xi) (eq 7)")
            });
        }
        for r in 1..=n {
            t.push(Variable {
                ident: leak(format!("q_dot[{r}]")),
                ..Variable::state(0.0, "", leak(format!("Modal velocity dq_{r}/dtau")))
                    .element_of("q_dot", "Modal velocities dq_r/dtau")
            });
        }
        for r in 1..=n {
            t.push(Variable {
                ident: leak(format!("der_q[{r}]")),
                ..Variable::derivative(Modal::Q(r).vr_in(n), "", leak(format!("dq_{r}/dtau")))
                    .element_of("der_q", "dq_r/dtau")
            });
        }
        for r in 1..=n {
            t.push(Variable {
                ident: leak(format!("der_q_dot[{r}]")),
                ..Variable::derivative(
                    Modal::QDot(r).vr_in(n),
                    "",
                    leak(format!("Modal acceleration d2q_{r}/dtau2 (eq 8)")),
                )
                .element_of("der_q_dot", "Modal accelerations d2q_r/dtau2 (eq 8)")
            });
        }
        t
    }
}

/// The physics parameters held by the values of the N = 2 binary.
pub fn params_from(v: &Values) -> Params {
    params_of(v, N)
}

/// The physics parameters held by the values of an `n`-mode binary.
pub fn params_of(v: &Values, n: usize) -> Params {
    Params {
        n_modes: n,
        beta: v[V::beta],
        alpha: v[V::alpha],
        kappa: v[V::kappa],
        xi_a: v[V::xi_a],
        xi_b: v[V::xi_b],
        k_a: v[V::k_a],
        k_b: v[V::k_b],
        flow_mode: if v.int(V::flow_mode) == 1 {
            FlowMode::Direct
        } else {
            FlowMode::Pulsating
        },
        // The FMU's initial state is the start values of the states themselves.
        q1_init: v[Id(Modal::Q(1).vr_in(n))],
    }
}

#[inline]
fn inputs_from(v: &Values) -> Inputs {
    Inputs {
        u0: v[V::u0],
        mu: v[V::mu],
        omega: v[V::omega],
        u: v[V::u_in],
        u_dot: v[V::u_dot_in],
    }
}

/// The FMU model for `S::N` modes: the parameters, fixed at initialisation, and what follows
/// from them alone (the compiled right-hand side, the mode shapes at the output points), so
/// an integrator stage costs one sin/cos of the forcing phase. Serialised as the parameters
/// only (an FMU state); the rest is rebuilt on restore.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(bound = "", from = "Saved", into = "Saved")]
pub struct Pipe<S: Modes> {
    p: Params,
    rhs: Compiled,
    /// φ_r at ξ = 0.25, 0.5, 0.75, ξ_a, ξ_b.
    at: [Vec<f64>; 5],
    size: PhantomData<S>,
}

/// What an FMU state holds of a [`Pipe`].
#[derive(Serialize, Deserialize)]
struct Saved {
    p: Params,
}

impl<S: Modes> From<Saved> for Pipe<S> {
    fn from(s: Saved) -> Self {
        Pipe::new(s.p)
    }
}

impl<S: Modes> From<Pipe<S>> for Saved {
    fn from(m: Pipe<S>) -> Self {
        Saved { p: m.p }
    }
}

impl<S: Modes> Pipe<S> {
    fn new(p: Params) -> Self {
        let n = p.n_modes;
        Pipe {
            rhs: Compiled::new(&p),
            at: [
                shapes(n, 0.25),
                shapes(n, 0.5),
                shapes(n, 0.75),
                shapes(n, p.xi_a),
                shapes(n, p.xi_b),
            ],
            p,
            size: PhantomData,
        }
    }
}

/// The N = 2 FMU (`FluidPipe`).
pub type FluidPipe = Pipe<N2>;

/// The N = 4 FMU (`FluidPipe_N4`).
pub type FluidPipeN4 = Pipe<N4>;

impl<S: Modes> Model for Pipe<S> {
    const INFO: ModelInfo = ModelInfo {
        name: S::NAME,
        description: "Simply supported pipe conveying pulsating fluid, N-mode Galerkin model \
(seed 001, eqs 5-13). Dimensionless: time is tau = t sqrt(EI/(m_f + m_d))/l^2",
        variables: S::table,
        experiment: Experiment {
            start: 0.0,
            stop: 20.0,
            step: default_step(S::N),
            tolerance: 1e-8,
        },
        max_step: max_step(S::N),
        structural: Some(Structural {
            vr: V::n_modes as usize,
            min: 1,
            max: MAX_MODES,
            table: table_for,
            max_step,
            description: "Number of Galerkin modes N (seed 001 uses N = 2): a structural parameter, set in Configuration Mode; it sizes the modal arrays (2N states)",
        }),
    };

    fn initialize(v: &mut Values) -> Result<Self, String> {
        // The table's N: the binary's, or the one FMI 3.0's Configuration Mode set.
        let p = params_of(v, v.int(V::n_modes) as usize);
        p.validate()?;
        Ok(Pipe::new(p))
    }

    fn evaluate(&self, v: &mut Values, t: f64) -> Result<(), String> {
        let p = &self.p;
        let inp = inputs_from(v);
        let n = p.n_modes;
        // The table holds q[1..N], q_dot[1..N], der(q), der(q_dot) contiguously from
        // Modal::Q(1) (build_table): the state and its derivative are slices of the values.
        let base = Modal::Q(1).vr_in(n);
        let (x, dx) = v.0[base..base + 4 * n].split_at_mut(2 * n);
        let x = &*x;
        let fl = flow(p, t, &inp);
        self.rhs.derivatives(fl, x, dx);
        let (q, qd) = x.split_at(n);
        let [s25, s50, s75, sa, sb] = &self.at;
        let (eta_a, eta_b) = (dot(sa, q), dot(sb, q));
        let out = [
            (V::eta_025, dot(s25, q)),
            (V::eta_050, dot(s50, q)),
            (V::eta_075, dot(s75, q)),
            (V::eta_dot_050, dot(s50, qd)),
            (V::eta_a, eta_a),
            (V::eta_b, eta_b),
            (V::u, fl.u),
            (V::u_dot, fl.u_dot),
            (V::E, energy_at(p, x, fl.u, eta_a, eta_b).total),
            (V::P_diss, dissipation(p, x)),
        ];
        for (var, value) in out {
            v[var] = value;
        }
        Ok(())
    }
}
