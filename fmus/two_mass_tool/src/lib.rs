//! TwoMassTool: seed 000's bit/pipe drilling tool with the Morse-cone connection, as an FMU
//! model. The physics is in [`physics`]; this file declares the FMU's variables and maps them.

pub mod physics;

use fmu_runtime::{variables, Experiment, Model, ModelInfo, Values, Variable};
use physics::{BitLoads, Params, Spindle, State};
use serde::{Deserialize, Serialize};

const MODES: &str = "Morse-cone constraint: 0 = internal (λ solved in the FMU, closed form with \
Baumgarte drift control), 1 = external (λ is the input lambda_in; the master enforces g = 0)";
const SPINDLE: &str =
    "Spindle motion: 0 = integrate the speed inputs v3, w3 (standalone, constant \
speeds by default), 1 = take the positions from the inputs x3, phi3 (coupled to a drill string), \
2 = angle from the input phi3, axial position integrated from v3 (a drill string that drives \
the rotation while the feed is a constant rate of penetration), 3 = angle from the input phi3, \
axial: constant hook load (the spindle pushes the pipe top with the set force W_set: \
x3 = x2 + W_set/k2, so k2 transmits W_set at any pipe position)";

variables! {
    pub enum V {
        m1 => Variable::parameter(15.0, "kg", "Bit mass m1 (seed 000 eq 8; small PDC bit, chosen)").range(1e-3, 1e5),
        m2 => Variable::parameter(500.0, "kg", "Pipe mass m2 (seed 000 eq 8; chosen)").range(1e-3, 1e7),
        J1 => Variable::parameter(0.05, "kg.m2", "Bit moment of inertia J1 (eq 8; chosen)").range(1e-6, 1e4),
        J2 => Variable::parameter(2.0, "kg.m2", "Pipe moment of inertia J2 (eq 8; chosen)").range(1e-6, 1e6),
        k1 => Variable::parameter(1.0e9, "N/m", "Axial stiffness of the bit-pipe thread k1 (eq 9; EA/L of a threaded pin, README)").range(0.0, 1e12),
        k2 => Variable::parameter(5.0e6, "N/m", "Axial stiffness pipe-spindle k2 (eq 9; WOB settles in ms, README)").range(0.0, 1e12),
        c1 => Variable::parameter(200.0, "N.m/rad", "Torsional stiffness pipe-spindle c1 (eq 9, acting on phi2 - phi3)").range(0.0, 1e10),
        c_d => Variable::parameter(2.0, "N.m.s/rad", "Structural torsional damping c_d (dphi2/dt - w3) in parallel with c1 (not in seed 000: 0 = eq 10; 2: 5 % of critical for the 1.57 Hz mode, README)").range(0.0, 1e8),
        alpha1 => Variable::parameter(5.0e6, "N.s/m", "Relative axial damping bit-pipe alpha1 (eq 10; damping ratio 0.35 of the joint mode, README)").range(0.0, 1e10),
        alpha2 => Variable::parameter(2.0e5, "N.s/m", "Absolute axial damping of the pipe alpha2 (eq 10; mud and wall, README)").range(0.0, 1e10),
        d => Variable::parameter(1.0e-3, "m/rad", "Morse-cone parameter d: x2 - x1 = d (phi2 - phi1) (eq 5)").range(1e-8, 1.0),
        baumgarte => Variable::parameter(50.0, "rad/s", "Natural frequency of the critically damped Baumgarte drift control (internal constraint)").range(0.0, 1e5),
        constraint => Variable::integer(0, 0, 1, MODES),
        spindle_mode => Variable::integer(0, 0, 3, SPINDLE),
        F_bit => Variable::input(0.0, "N", "Axial force on the bit along +x (= -P of eq 13: a resisting WOB is negative)"),
        T_bit => Variable::input(0.0, "N.m", "Torque on the bit along +phi (= -M of eq 13: a resisting torque is negative)"),
        v3 => Variable::input(10.0 / 3600.0, "m/s", "Spindle axial speed (default 10 m/h rate of penetration)"),
        w3 => Variable::input(std::f64::consts::TAU, "rad/s", "Spindle angular speed (default 60 rpm)"),
        x3 => Variable::input(0.0, "m", "Spindle axial position (used when spindle_mode = 1)"),
        phi3 => Variable::input(0.0, "rad", "Spindle angle (used when spindle_mode = 1 or 2)"),
        lambda_in => Variable::input(0.0, "N", "Morse-cone multiplier lambda (used when constraint = 1)"),
        x1 => Variable::state(0.0, "m", "Bit axial position (positive down)"),
        v1 => Variable::state(0.0, "m/s", "Bit axial velocity"),
        x2 => Variable::state(0.0, "m", "Pipe axial position"),
        v2 => Variable::state(0.0, "m/s", "Pipe axial velocity"),
        phi1 => Variable::state(0.0, "rad", "Bit angle"),
        w1 => Variable::state(0.0, "rad/s", "Bit angular velocity"),
        phi2 => Variable::state(0.0, "rad", "Pipe angle"),
        w2 => Variable::state(0.0, "rad/s", "Pipe angular velocity"),
        xs => Variable::state(0.0, "m", "Spindle axial position integrated from v3 (spindle_mode = 0 or 2)").hidden(),
        phis => Variable::state(0.0, "rad", "Spindle angle integrated from w3 (spindle_mode = 0)").hidden(),
        der_x1 => Variable::derivative(V::x1 as usize, "m/s", "Derivative of x1"),
        der_v1 => Variable::derivative(V::v1 as usize, "m/s2", "Bit axial acceleration"),
        der_x2 => Variable::derivative(V::x2 as usize, "m/s", "Derivative of x2"),
        der_v2 => Variable::derivative(V::v2 as usize, "m/s2", "Pipe axial acceleration"),
        der_phi1 => Variable::derivative(V::phi1 as usize, "rad/s", "Derivative of phi1"),
        der_w1 => Variable::derivative(V::w1 as usize, "rad/s2", "Bit angular acceleration"),
        der_phi2 => Variable::derivative(V::phi2 as usize, "rad/s", "Derivative of phi2"),
        der_w2 => Variable::derivative(V::w2 as usize, "rad/s2", "Pipe angular acceleration"),
        der_xs => Variable::derivative(V::xs as usize, "m/s", "Derivative of xs"),
        der_phis => Variable::derivative(V::phis as usize, "rad/s", "Derivative of phis"),
        lambda => Variable::output("N", "Morse-cone multiplier lambda actually applied (eqs 7, 11)"),
        g => Variable::output("m", "Constraint residual g = x1 - x2 + d (phi2 - phi1) (eq 11)"),
        g_dot => Variable::output("m/s", "Rate of the constraint residual"),
        g_ddot => Variable::output("m/s2", "Second derivative of the constraint residual"),
        F_top => Variable::output("N", "Axial force of the tool on the spindle, k2 (x2 - x3) (positive: tension pulling the spindle down)"),
        T_top => Variable::output("N.m", "Torque of the tool on the spindle, c1 (phi2 - phi3) + c_d (dphi2/dt - w3)"),
        E_kin => Variable::output("J", "Kinetic energy (eq 8)"),
        E_pot => Variable::output("J", "Potential energy (eq 9)"),
        P_diss => Variable::output("W", "Power dissipated by alpha1, alpha2 and c_d"),
        // Last, so that the value references of the earlier variables stay as they were.
        W_set => Variable::parameter(5.0e3, "N", "Set force on the pipe top along +x, spindle_mode = 3 (constant hook load: the weight on bit the driller sets; 5 kN drills the seed-000 bit at 8.5 m/h, 60 rpm, README)").range(0.0, 1e8),
    }
}

/// The FMU model: parameters fixed at initialisation plus the two mode switches.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TwoMassTool {
    p: Params,
    external: bool,
    /// 0 integrate v3 and w3; 1 positions from inputs; 2 angle from input, feed from v3;
    /// 3 angle from input, constant hook load `w_set`.
    spindle_mode: i64,
    /// Set force on the pipe top, N (spindle_mode 3).
    w_set: f64,
}

impl TwoMassTool {
    fn state(v: &Values) -> State {
        State {
            q: [v[V::x1], v[V::x2], v[V::phi1], v[V::phi2]],
            v: [v[V::v1], v[V::v2], v[V::w1], v[V::w2]],
        }
    }

    fn spindle(&self, v: &Values) -> Spindle {
        let (x3, v3, phi3) = match self.spindle_mode {
            1 => (v[V::x3], v[V::v3], v[V::phi3]),
            2 => (v[V::xs], v[V::v3], v[V::phi3]),
            // Constant hook load: the spindle end of k2 stays W_set/k2 deeper (+x) than the pipe
            // top, so the compressed spring pushes the pipe with k2 (x3 - x2) = W_set whatever
            // its position; the spindle moves with the pipe (v3 = v2) and the spring's energy
            // W_set^2/(2 k2) is constant: the spindle's power into the tool is W_set v2.
            3 => (v[V::x2] + self.w_set / self.p.k2, v[V::v2], v[V::phi3]),
            _ => (v[V::xs], v[V::v3], v[V::phis]),
        };
        Spindle {
            x3,
            v3,
            phi3,
            w3: v[V::w3],
        }
    }
}

pub fn params_from(v: &Values) -> Params {
    Params {
        m1: v[V::m1],
        m2: v[V::m2],
        j1: v[V::J1],
        j2: v[V::J2],
        k1: v[V::k1],
        k2: v[V::k2],
        c1: v[V::c1],
        c_d: v[V::c_d],
        alpha1: v[V::alpha1],
        alpha2: v[V::alpha2],
        d: v[V::d],
        baumgarte: v[V::baumgarte],
    }
}

impl Model for TwoMassTool {
    const INFO: ModelInfo = ModelInfo {
        name: "TwoMassTool",
        description:
            "Bit/pipe two-mass drilling tool with the Morse-cone connection (seed 000, eqs 5-13)",
        variables: || V::TABLE,
        experiment: Experiment {
            start: 0.0,
            stop: 10.0,
            step: 1e-3,
            tolerance: 1e-8,
        },
        max_step: 1e-3,
        structural: None,
    };

    fn initialize(v: &mut Values) -> Result<Self, String> {
        let m = TwoMassTool {
            p: params_from(v),
            external: v.int(V::constraint) == 1,
            spindle_mode: v.int(V::spindle_mode),
            w_set: v[V::W_set],
        };
        if m.spindle_mode == 3 && m.p.k2 <= 0.0 {
            return Err(format!(
                "spindle_mode = 3 (constant hook load) needs a feed spring k2 > 0, got {}",
                m.p.k2
            ));
        }
        if !m.external {
            // Start on the constraint manifold: project inconsistent initial states.
            let mut s = Self::state(v);
            m.p.project(&mut s);
            [v[V::x1], v[V::x2], v[V::phi1], v[V::phi2]] = s.q;
            [v[V::v1], v[V::v2], v[V::w1], v[V::w2]] = s.v;
        }
        Ok(m)
    }

    fn evaluate(&self, v: &mut Values, _t: f64) -> Result<(), String> {
        let p = &self.p;
        let s = Self::state(v);
        let top = self.spindle(v);
        let load = BitLoads {
            force: v[V::F_bit],
            torque: v[V::T_bit],
        };
        let f = p.forces(&s, &top, &load);
        let lambda = if self.external {
            v[V::lambda_in]
        } else {
            p.lambda(&s, &f)
        };
        let a = p.accelerations(&f, lambda);
        let (r, rdot) = p.residual(&s);
        let (kin, pot) = p.energy(&s, &top);
        [v[V::der_x1], v[V::der_x2], v[V::der_phi1], v[V::der_phi2]] = s.v;
        [v[V::der_v1], v[V::der_v2], v[V::der_w1], v[V::der_w2]] = a;
        v[V::der_xs] = top.v3;
        v[V::der_phis] = v[V::w3];
        v[V::lambda] = lambda;
        v[V::g] = r;
        v[V::g_dot] = rdot;
        v[V::g_ddot] = (0..4).map(|i| p.gradient()[i] * a[i]).sum();
        v[V::F_top] = p.k2 * (s.q[1] - top.x3);
        v[V::T_top] = p.top_torque(&s, &top);
        v[V::E_kin] = kin;
        v[V::E_pot] = pot;
        v[V::P_diss] = p.dissipation(&s, &top);
        Ok(())
    }
}
