//! The FMU model: the variable table and the [`Model`] impl mapping FMI values to the physics.

use crate::{
    derivatives, energy, f_f_consistent, hydraulic_force, outputs, power, wall_force, FrictionLaw,
    Inputs, PadDrive, PadPhase, Params,
};
use fmu_runtime::{variables, Experiment, Model, ModelInfo, Values, Variable};
use serde::{Deserialize, Serialize};

const PHASE: &str = "Pad phase in N = F_steering max(0, sin(phase)): 0 = rotation, n_pads phi_b \
(default, MODELS.md); 1 = eq 13 literal, t/(2 pi f_F) with eq 17 as printed; 2 = eq 13 \
consistent, 2 pi f_F t with the two-mass f_F; 3 = eq 13 forcing at a parameter, Omega_F t";
const DRIVE: &str = "Pad normal force: 0 = static, F_steering max(0, sin(phase)) from eq 18 (the \
actuator runs beside it with F_a = A_p dp); 1 = actuator, the valve gives F_a = F_steering(dp) \
max(0, sin(phase)) on the master and N = max(0, k_w X_p + c_w V_p), the pad-wall force out of \
the actuator's states";
const FRICTION: &str = "Pad friction curve below v_s: 0 = cubic onset (zero slope at 0, a loaded \
BHA creeps); 1 = stick step s(v, -v_s, mu_s, v_s, -mu_s), slope 1.5 mu_s/v_s at 0 (a stop), as \
BitRock's friction_law";
const KINEMATICS: &str = "BHA angle for the pad phase: 0 = integrate the input omega internally \
(standalone; phi_b is ignored), 1 = take the input phi_b (coupled to TorsionChain)";

variables! {
    pub enum V {
        M_a => Variable::parameter(1000.0, "kg", "Master inertia M_a (Table 2 M_1)").range(1e-6, 1e9),
        M_p => Variable::parameter(12.5, "kg", "Slave (pad) inertia M_p (Table 2 M_2)").range(1e-6, 1e9),
        A_p => Variable::parameter(5.4275e-3, "m2", "Piston area A_p, F_a = A_p dp (= eq 18 slope, 5.4275 kN/MPa)").range(0.0, 10.0),
        c_v => Variable::parameter(1e5, "N.s/m", "Master viscous loss c_v (not in the paper; master mode 23 % critical)").range(0.0, 1e12),
        K_s => Variable::parameter(1e8, "N/m", "Equivalent fluid stiffness K_s (Table 2's 1.2e-4 is not hydraulic; README); f_F = 453 Hz").range(1e-12, 1e14),
        k_w => Variable::parameter(1e8, "N/m", "Pad-wall contact stiffness (added: keeps X_p bounded; 0 = free two-mass oscillator)").range(0.0, 1e14),
        c_w => Variable::parameter(1e4, "N.s/m", "Pad-wall contact damping (added; pad mode 10 % critical)").range(0.0, 1e12),
        steering_gain => Variable::parameter(5.4275e-3, "m2", "Eq 18 slope, N/Pa = m2 (5.4275 kN/MPa)").range(0.0, 1e3),
        steering_offset => Variable::parameter(105.7, "N", "Eq 18 intercept (0.1057 kN)").range(-1e9, 1e9),
        R => Variable::parameter(0.0841, "m", "Pad radius, lever arm of the pad friction (text of eq 13)").range(1e-6, 10.0),
        n_pads => Variable::integer(3, 1, 12, "Number of pads (Fig. 4c: 3); phase = n_pads phi_b in rotation mode"),
        phase_mode => Variable::integer(0, 0, 3, PHASE),
        kinematics => Variable::integer(0, 0, 1, KINEMATICS),
        mu_s => Variable::parameter(0.35, "", "Static pad friction coefficient (Table 2)").range(0.0, 10.0),
        mu_d => Variable::parameter(0.3, "", "Dynamic pad friction coefficient (Table 2)").range(0.0, 10.0),
        v_s => Variable::parameter(0.1, "rad/s", "Stiction transition speed of the friction curve (not given; about 1 rpm)").range(1e-9, 1e6),
        v_d => Variable::parameter(1.0, "rad/s", "Dynamic transition speed of the friction curve (> v_s; not given; about 10 rpm)").range(1e-9, 1e6),
        dp => Variable::input(5.0e6, "Pa", "Pressure drop across the actuator (eq 18 uses MPa; converted)"),
        omega => Variable::input(std::f64::consts::TAU, "rad/s", "BHA speed (default 60 rpm so the pads cycle standalone)"),
        phi_b => Variable::input(0.0, "rad", "BHA angle (used when kinematics = 1)"),
        X_a => Variable::state(0.0, "m", "Master displacement"),
        V_a => Variable::state(0.0, "m/s", "Master velocity"),
        X_p => Variable::state(0.0, "m", "Pad (slave) shift"),
        V_p => Variable::state(0.0, "m/s", "Pad (slave) velocity"),
        phi_int => Variable::state(0.0, "rad", "BHA angle integrated from omega (kinematics = 0)").hidden(),
        der_X_a => Variable::derivative(V::X_a as usize, "m/s", "Derivative of X_a"),
        der_V_a => Variable::derivative(V::V_a as usize, "m/s2", "Master acceleration"),
        der_X_p => Variable::derivative(V::X_p as usize, "m/s", "Derivative of X_p"),
        der_V_p => Variable::derivative(V::V_p as usize, "m/s2", "Pad acceleration"),
        der_phi_int => Variable::derivative(V::phi_int as usize, "rad/s", "Derivative of phi_int"),
        T_Y => Variable::output("N.m", "Pad friction torque on the BHA, -N m(|omega|) R sgn(omega) (eq 13)"),
        F_steering => Variable::output("N", "Steering force of eq 18 (clamped >= 0)"),
        N => Variable::output("N", "Normal force of the active pad, F_steering max(0, sin(phase))"),
        phase => Variable::output("rad", "Pad phase"),
        F_w => Variable::output("N", "Pad-wall contact force k_w X_p + c_w V_p"),
        f_F => Variable::output("Hz", "Two-mass frequency of eq 17 (consistent form)"),
        Omega_F => Variable::parameter(std::f64::consts::TAU, "rad/s", "Pad forcing frequency Omega_F of phase_mode 3 (eq 13 time forcing; default 1 Hz)").range(1e-6, 1e5),
        pad_drive => Variable::integer(0, 0, 1, DRIVE),
        friction_law => Variable::integer(0, 0, 1, FRICTION),
        F_a => Variable::output("N", "Hydraulic force on the master (A_p dp, or the valve-modulated eq-18 force)"),
        E_act => Variable::output("J", "Actuator energy: kinetic + fluid spring + wall spring"),
        P_hyd => Variable::output("W", "Hydraulic input power F_a V_a"),
        P_loss => Variable::output("W", "Actuator dissipation c_v V_a^2 + c_w V_p^2 (dE_act/dt = P_hyd - P_loss)"),
    }
}

/// The FMU model: parameters fixed at initialisation plus the kinematics switch.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RssActuator {
    p: Params,
    phi_from_input: bool,
}

pub fn params_from(v: &Values) -> Params {
    Params {
        m_a: v[V::M_a],
        m_p: v[V::M_p],
        a_p: v[V::A_p],
        c_v: v[V::c_v],
        k_s: v[V::K_s],
        k_w: v[V::k_w],
        c_w: v[V::c_w],
        steering_gain: v[V::steering_gain],
        steering_offset: v[V::steering_offset],
        pad_radius: v[V::R],
        n_pads: v.int(V::n_pads) as usize,
        phase: match v.int(V::phase_mode) {
            1 => PadPhase::Eq13Literal,
            2 => PadPhase::Eq13Consistent,
            3 => PadPhase::Forcing,
            _ => PadPhase::Rotation,
        },
        mu_s: v[V::mu_s],
        mu_d: v[V::mu_d],
        v_s: v[V::v_s],
        v_d: v[V::v_d],
        omega_f: v[V::Omega_F],
        drive: if v.int(V::pad_drive) == 1 {
            PadDrive::Actuator
        } else {
            PadDrive::Static
        },
        friction_law: if v.int(V::friction_law) == 1 {
            FrictionLaw::StickStep
        } else {
            FrictionLaw::CubicOnset
        },
    }
}

impl Model for RssActuator {
    const INFO: ModelInfo = ModelInfo {
        name: "RssActuator",
        description: "Push-the-bit RSS: hydraulic master/slave actuator and pad friction torque (seed 002, eqs 13-18)",
        variables: || V::TABLE,
        experiment: Experiment {
            start: 0.0,
            stop: 1.0,
            step: 1e-4,
            tolerance: 1e-8,
        },
        // The fast (pad) mode is ~640 Hz with the contact, the two-mass mode 453 Hz: a cap of
        // 1e-4 s keeps >= 15 internal steps per period even when the error estimate is quiet.
        max_step: 1e-4,
        structural: None,
    };

    fn initialize(v: &mut Values) -> Result<Self, String> {
        let p = params_from(v);
        p.validate()?;
        Ok(RssActuator {
            p,
            phi_from_input: v.int(V::kinematics) == 1,
        })
    }

    fn evaluate(&self, v: &mut Values, t: f64) -> Result<(), String> {
        let x = [v[V::X_a], v[V::V_a], v[V::X_p], v[V::V_p]];
        let u = Inputs {
            dp: v[V::dp],
            omega: v[V::omega],
            phi_b: if self.phi_from_input {
                v[V::phi_b]
            } else {
                v[V::phi_int]
            },
        };
        let mut dx = [0.0; 4];
        derivatives(&self.p, t, &x, &u, &mut dx);
        [v[V::der_X_a], v[V::der_V_a], v[V::der_X_p], v[V::der_V_p]] = dx;
        v[V::der_phi_int] = u.omega;
        let y = outputs(&self.p, t, &x, &u);
        v[V::T_Y] = y.t_y;
        v[V::F_steering] = y.f_steering;
        v[V::N] = y.normal_force;
        v[V::phase] = y.phase;
        v[V::F_w] = wall_force(&self.p, &x);
        v[V::f_F] = f_f_consistent(&self.p);
        v[V::F_a] = hydraulic_force(&self.p, t, &u);
        v[V::E_act] = energy(&self.p, &x);
        let (p_hyd, p_loss) = power(&self.p, t, &x, &u);
        v[V::P_hyd] = p_hyd;
        v[V::P_loss] = p_loss;
        Ok(())
    }
}
