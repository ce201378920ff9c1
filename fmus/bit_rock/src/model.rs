//! BitRock as an FMU model: the variable table and the mapping Values <-> physics. The physics
//! (both laws and the profile memory) is in the other modules; this file adds only the FMU's
//! own concerns: mode switches, the prescribed kinematics of a standalone run, and recording
//! the profile memory at accepted steps.

use crate::{outputs, DelaySource, DepthRule, FrictionLaw, Inputs, Law, Params, ProfileMemory};
use fmu_runtime::{variables, Experiment, Model, ModelInfo, Values, Variable};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, TAU};

const LAW: &str = "Bit-rock law: 0 = cutting + wear-flat friction with the regenerative depth of \
cut (seed 000 eqs 1-4, 6), 1 = Spanos torque from weight on bit (seed 002 eqs 19-25)";
const DELAY: &str = "Source of x1(t - t_n) in eq 6 (law 0): 0 = the FMU's own bottom-hole \
profile memory, state-dependent delay phi1(t) - phi1(t - t_n) = 2 pi/z; 1 = the FMU's history \
at the fixed delay t_delay; 2 = the input x_delayed (the master's delay buffer)";
const RULE: &str = "Surface ahead of the cutter (delay_source 0): 0 = latest, x1 at the latest \
time phi1 had the value phi1 - 2 pi/z (the paper's eq 6 literally; the master's rule latest); \
1 = deepest (default), the deepest x1 of every earlier passage at this angle modulo 2 pi/z, so \
bounce and back-rotation cut no air (the master's rule extremum, max)";
const FRICTION: &str =
    "Spanos friction curve below v_s (law 1): 0 = cubic onset s(|v|, 0, 0, v_s, \
mu_s), zero slope at 0 (a loaded bit creeps); 1 = stick step s(v, -v_s, mu_s, v_s, -mu_s) through \
the points of eq 24, slope 1.5 mu_s/v_s at 0 (a stop: static friction up to mu_s)";
const KINEMATICS: &str = "Bit kinematics: 0 = from the inputs x1, v1, phi1, omega (coupled to \
TwoMassTool); 1 = prescribed, for standalone use: x1 = x1(t0) + integral of v1 + x_amp \
sin(2 pi x_freq t), phi1 = phi1(t0) + integral of omega (x1, phi1 inputs give only the start)";

variables! {
    pub enum V {
        law => Variable::integer(0, 0, 1, LAW),
        delay_source => Variable::integer(0, 0, 2, DELAY),
        depth_rule => Variable::integer(1, 0, 1, RULE),
        kinematics => Variable::integer(1, 0, 1, KINEMATICS),
        z => Variable::integer(4, 1, 1000, "Number of cutters (blades) z (seed 000 eqs 1-4, 6; 4: a small PDC bit, chosen)"),
        r => Variable::parameter(0.05, "m", "Bit radius r (seed 000; 0.05 m: the ~3 7/8-in small-sized bit, chosen)").range(1e-3, 10.0),
        zeta => Variable::parameter(0.6, "", "Cutter orientation factor zeta, normal/tangential cutting force (eq 1; PDC range 0.5-0.8)").range(0.0, 10.0),
        epsilon => Variable::parameter(50e6, "Pa", "Intrinsic specific energy of the rock epsilon (eqs 1-2; medium sandstone)").range(0.0, 1e10),
        l => Variable::parameter(0.5e-3, "m", "Wear-flat length of a cutter l (eqs 3-4; chosen)").range(0.0, 0.1),
        sigma => Variable::parameter(50e6, "Pa", "Contact stress under the wear flat sigma (eqs 3-4; of the order of epsilon)").range(0.0, 1e10),
        mu => Variable::parameter(0.6, "", "Wear-flat friction coefficient mu (eq 4)").range(0.0, 10.0),
        xi => Variable::parameter(1.0, "", "Cutter arrangement factor xi (eq 4)").range(0.0, 10.0),
        v_eps_axial => Variable::parameter(1e-4, "m/s", "Half-width of the smooth sign(dx1/dt) of eqs 3-4 (0.36 m/h, a tenth of the default feed)").range(1e-9, 1.0),
        omega_eps => Variable::parameter(0.1, "rad/s", "Half-width of the smooth sign(omega) that makes the torque resist rotation (~1 rpm)").range(1e-6, 100.0),
        h_contact => Variable::parameter(1e-5, "m", "Friction contact ramp: friction rises from 0 at h = 0 to full at h = h_contact").range(1e-9, 1e-2),
        t_delay => Variable::parameter(2.0 * std::f64::consts::PI / 40.0, "s", "Fixed delay t_n for delay_source = 1 (= 2 pi/(z omega) at z = 4, omega = 10 rad/s)").range(1e-6, 1e3),
        profile_bins => Variable::integer(512, 2, 1_000_000, "Angle cells per cutter pitch of the long-term bottom-hole surface"),
        back_reach => Variable::parameter(FRAC_PI_2, "rad", "Angle kept exactly in the history beyond one pitch, for back-rotation").range(0.0, 100.0),
        max_samples => Variable::integer(200_000, 16, 10_000_000, "Hard cap on the samples of the profile memory (bounded memory when the bit sticks)"),
        r_h => Variable::parameter(0.1555, "m", "Bit radius r_h (seed 002 Table 2 '0.1555 mm' read as m: a 12 1/4-in bit)").range(1e-3, 10.0),
        zeta_spanos => Variable::parameter(0.01, "", "Rock cutting factor zeta of eq 19 (seed 002 Table 2)").range(0.0, 10.0),
        e1 => Variable::parameter(1.57e-5, "", "Coefficient e1 of eq 21, in (m/h)/(N (rad/s)^0.5) (seed 002 Table 2)").range(-1.0, 1.0),
        e2 => Variable::parameter(-0.658, "m/h", "Coefficient e2 of eq 21 (seed 002 Table 2)").range(-1e3, 1e3),
        mu_s => Variable::parameter(0.35, "", "Static friction coefficient mu_s (seed 002 Table 2)").range(0.0, 10.0),
        mu_d => Variable::parameter(0.3, "", "Dynamic friction coefficient mu_d (seed 002 Table 2)").range(0.0, 10.0),
        v_s => Variable::parameter(0.1, "rad/s", "Stiction speed v_s of mu(omega), eqs 22-25 (not in seed 002; ~1 rpm)").range(1e-6, 100.0),
        v_d => Variable::parameter(1.0, "rad/s", "End of the Stribeck fall v_d of mu(omega), > v_s (not in seed 002; ~10 rpm)").range(1e-6, 1e3),
        omega_min => Variable::parameter(1e-3, "rad/s", "Below this top speed the cut depth delta_c of eq 20 is 0 (guard of Omega -> 0)").range(1e-9, 10.0),
        x_amp => Variable::parameter(0.15e-3, "m", "Amplitude of the axial vibration added to the prescribed x1 (kinematics = 1; 0 gives steady cutting)").range(0.0, 1.0),
        x_freq => Variable::parameter(2.0, "Hz", "Frequency of the axial vibration added to the prescribed x1 (kinematics = 1)").range(0.0, 1e3),
        x1 => Variable::input(0.0, "m", "Bit axial position, positive into the rock (kinematics = 1: only its start value is used)"),
        v1 => Variable::input(1e-3, "m/s", "Bit axial speed dx1/dt (default 3.6 m/h)"),
        phi1 => Variable::input(0.0, "rad", "Bit angle, unwrapped, positive in the drilling rotation (kinematics = 1: only its start value is used)"),
        omega => Variable::input(10.0, "rad/s", "Bit angular speed dphi1/dt (both laws; default 10 rad/s = 95 rpm)"),
        omega_top => Variable::input(10.0, "rad/s", "Top-drive speed Omega (Spanos eqs 20-21)"),
        F_w => Variable::input(1e5, "N", "Weight on bit F_w (Spanos law)"),
        x_delayed => Variable::input(0.0, "m", "x1(t - t_n) from the master's delay buffer (delay_source = 2)"),
        x_pres => Variable::state(0.0, "m", "Prescribed bit position without the vibration, integral of v1 (kinematics = 1)").hidden(),
        phi_pres => Variable::state(0.0, "rad", "Prescribed bit angle, integral of omega (kinematics = 1)").hidden(),
        der_x_pres => Variable::derivative(V::x_pres as usize, "m/s", "v1 (kinematics = 1), 0 otherwise"),
        der_phi_pres => Variable::derivative(V::phi_pres as usize, "rad/s", "omega (kinematics = 1), 0 otherwise"),
        F_bit => Variable::output("N", "Axial force of the rock on the bit along +x (= -P: negative while drilling); TwoMassTool's F_bit"),
        T_bit => Variable::output("N.m", "Torque of the rock on the bit along +phi (= -M: negative while drilling forward); TwoMassTool's T_bit"),
        WOB => Variable::output("N", "Weight on bit P >= 0 (seed 000 P = P_c + P_fr; Spanos: F_w)"),
        TOB => Variable::output("N.m", "Torque-on-bit magnitude |M|"),
        P_cut => Variable::output("N", "Cutting force P_c = z r zeta epsilon h (eq 1)"),
        P_fric => Variable::output("N", "Wear-flat friction force P_fr times the contact factor (eq 3)"),
        M_cut => Variable::output("N.m", "Cutting torque magnitude (eq 2; Spanos: the cutting term of eq 19)"),
        M_fric => Variable::output("N.m", "Friction torque magnitude (eq 4 times contact; Spanos: the friction term of eq 19)"),
        h => Variable::output("m", "Depth of cut per cutter max(0, x1(t) - x1(t - t_n)) (eq 6; 0 for the Spanos law)"),
        h_raw => Variable::output("m", "x1(t) - x1(t - t_n) before clamping (negative: off bottom)"),
        x_ref => Variable::output("m", "x1(t - t_n): the rock surface ahead of the cutter (= x_bit - h_raw)"),
        contact => Variable::output("", "Friction contact factor 0..1 (Spanos: 1 if F_w > 0)"),
        delta_c => Variable::output("m", "Spanos cut depth per revolution delta_c = 2 pi r_p/Omega (eq 20)"),
        ROP => Variable::output("m/s", "Spanos rate of penetration r_p (eq 21, converted from m/h)"),
        x_bit => Variable::output("m", "Bit axial position used (the input x1, or the prescribed one)"),
        v_bit => Variable::output("m/s", "Bit axial speed used (the input v1, or the prescribed one)"),
        phi_bit => Variable::output("rad", "Bit angle used (the input phi1, or the prescribed one)"),
        friction_law => Variable::integer(0, 0, 1, FRICTION),
    }
}

/// Where the bit's motion comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Kinematics {
    /// x1, v1, φ1, ω are inputs (coupled to TwoMassTool).
    Inputs,
    /// The FMU integrates x1 and φ1 from the speed inputs itself (standalone runs).
    Prescribed,
}

/// The FMU model. The profile memory is part of it, so an FMU state (get/set/serialize) carries
/// the bottom-hole history.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct BitRock {
    p: Params,
    kinematics: Kinematics,
    x_amp: f64,
    x_freq: f64,
    /// Created at the first accepted point (the end of initialisation, when t0 is known).
    memory: Option<ProfileMemory>,
}

fn choice<T: Copy>(v: &Values, id: V, options: &[T]) -> Result<T, String> {
    let k = v.int(id);
    usize::try_from(k)
        .ok()
        .and_then(|i| options.get(i).copied())
        .ok_or_else(|| format!("{id:?} = {k} is not one of 0..{}", options.len() - 1))
}

/// The physics parameters from the FMU values (mode switches checked).
pub fn params_from(v: &Values) -> Result<Params, String> {
    Ok(Params {
        law: choice(v, V::law, &[Law::CuttingFriction, Law::Spanos])?,
        z: v.int(V::z).max(1) as usize,
        r: v[V::r],
        zeta: v[V::zeta],
        epsilon: v[V::epsilon],
        l: v[V::l],
        sigma: v[V::sigma],
        mu: v[V::mu],
        xi: v[V::xi],
        v_eps_axial: v[V::v_eps_axial],
        omega_eps: v[V::omega_eps],
        h_contact: v[V::h_contact],
        delay_source: choice(
            v,
            V::delay_source,
            &[
                DelaySource::ProfileAngle,
                DelaySource::FixedDelay,
                DelaySource::External,
            ],
        )?,
        depth_rule: choice(v, V::depth_rule, &[DepthRule::Latest, DepthRule::Deepest])?,
        t_delay: v[V::t_delay],
        profile_bins: v.int(V::profile_bins).max(2) as usize,
        back_reach: v[V::back_reach],
        max_samples: v.int(V::max_samples).max(16) as usize,
        r_h: v[V::r_h],
        zeta_spanos: v[V::zeta_spanos],
        e1: v[V::e1],
        e2: v[V::e2],
        mu_s: v[V::mu_s],
        mu_d: v[V::mu_d],
        v_s: v[V::v_s],
        v_d: v[V::v_d],
        omega_min: v[V::omega_min],
        friction_law: choice(
            v,
            V::friction_law,
            &[FrictionLaw::CubicOnset, FrictionLaw::StickStep],
        )?,
    })
}

impl BitRock {
    /// The bit state the laws see at time `t`.
    fn bit(&self, v: &Values, t: f64) -> Inputs {
        let (x1, v1, phi1) = match self.kinematics {
            Kinematics::Inputs => (v[V::x1], v[V::v1], v[V::phi1]),
            Kinematics::Prescribed => {
                let w = TAU * self.x_freq;
                let (s, c) = (w * t).sin_cos();
                (
                    v[V::x_pres] + self.x_amp * s,
                    v[V::v1] + self.x_amp * w * c,
                    v[V::phi_pres],
                )
            }
        };
        Inputs {
            x1,
            v1,
            phi1,
            omega: v[V::omega],
            omega_top: v[V::omega_top],
            f_w: v[V::F_w],
            x_delayed: v[V::x_delayed],
        }
    }

    /// Whether the loads read the FMU's own history.
    fn uses_memory(&self) -> bool {
        self.p.law == Law::CuttingFriction && self.p.delay_source != DelaySource::External
    }

    /// Inside a co-simulation step the inputs are held (unless the master sets input
    /// derivatives): with kinematics from the inputs, an unchanged position with a non-zero
    /// speed, later than the newest sample, is that sample's point held, not a new point of the
    /// motion. It is neither recorded nor looked up at its own time: a Hermite segment from a
    /// point to itself with a moving slope would wiggle through angles the bit never had.
    fn held(&self, mem: &ProfileMemory, s: &crate::Sample) -> bool {
        let last = mem.last();
        self.kinematics == Kinematics::Inputs
            && s.x == last.x
            && s.phi == last.phi
            && (s.v != 0.0 || s.omega != 0.0)
            && s.t > last.t
    }

    /// The profile memory (None before the first accepted point).
    pub fn memory(&self) -> Option<&ProfileMemory> {
        self.memory.as_ref()
    }
}

impl Model for BitRock {
    const INFO: ModelInfo = ModelInfo {
        name: "BitRock",
        description: "Bit-rock interaction: cutting + wear-flat friction with the regenerative \
depth of cut (seed 000 eqs 1-4, 6) or the Spanos torque law (seed 002 eqs 19-25)",
        variables: || V::TABLE,
        experiment: Experiment {
            start: 0.0,
            stop: 2.0,
            step: 1e-3,
            tolerance: 1e-8,
        },
        // A fine sampling of the history in prescribed mode: 0.05 rad at 10 rad/s, 32 samples
        // per cutter pitch (the cubic Hermite lookup is exact for constant speeds anyway).
        max_step: 5e-3,
        structural: None,
    };

    fn initialize(v: &mut Values) -> Result<Self, String> {
        let p = params_from(v)?;
        p.validate()?;
        let kinematics = choice(
            v,
            V::kinematics,
            &[Kinematics::Inputs, Kinematics::Prescribed],
        )?;
        if kinematics == Kinematics::Prescribed {
            // The prescribed motion starts where the inputs' start values put the bit.
            v[V::x_pres] = v[V::x1];
            v[V::phi_pres] = v[V::phi1];
        }
        Ok(BitRock {
            p,
            kinematics,
            x_amp: v[V::x_amp],
            x_freq: v[V::x_freq],
            memory: None,
        })
    }

    fn evaluate(&self, v: &mut Values, t: f64) -> Result<(), String> {
        let u = self.bit(v, t);
        let o = match &self.memory {
            // Held inputs are the newest sample itself (see `held`), not a later point.
            Some(mem) if self.held(mem, &u.sample(t)) => {
                outputs(&self.p, mem.last().t, &[], &u, mem)
            }
            Some(mem) => outputs(&self.p, t, &[], &u, mem),
            // Before the first accepted point: the bottom is flat at the present x1 (h = 0).
            None => outputs(
                &self.p,
                t,
                &[],
                &u,
                &ProfileMemory::new(&self.p, u.sample(t)),
            ),
        };
        let (dx, dphi) = match self.kinematics {
            Kinematics::Prescribed => (v[V::v1], v[V::omega]),
            Kinematics::Inputs => (0.0, 0.0),
        };
        v[V::der_x_pres] = dx;
        v[V::der_phi_pres] = dphi;
        v[V::F_bit] = o.force_bit;
        v[V::T_bit] = o.torque_bit;
        v[V::WOB] = o.wob;
        v[V::TOB] = o.tob;
        v[V::P_cut] = o.p_cut;
        v[V::P_fric] = o.p_fric;
        v[V::M_cut] = o.m_cut;
        v[V::M_fric] = o.m_fric;
        v[V::h] = o.h;
        v[V::h_raw] = o.h_raw;
        v[V::x_ref] = u.x1 - o.h_raw;
        v[V::contact] = o.contact;
        v[V::delta_c] = o.delta_c;
        v[V::ROP] = o.rop;
        v[V::x_bit] = u.x1;
        v[V::v_bit] = u.v1;
        v[V::phi_bit] = u.phi1;
        Ok(())
    }

    fn step_accepted(&mut self, v: &Values, t: f64) {
        let s = self.bit(v, t).sample(t);
        let skip = match &self.memory {
            None => {
                self.memory = Some(ProfileMemory::new(&self.p, s));
                return;
            }
            Some(mem) => !self.uses_memory() || self.held(mem, &s),
        };
        if let (false, Some(mem)) = (skip, self.memory.as_mut()) {
            mem.record(s);
        }
    }
}
