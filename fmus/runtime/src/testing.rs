//! Driving an [`Instance`] directly from Rust (no C ABI): for the model crates' physics tests.

use crate::abi::{fmi2CallbackFunctions, FMI2_CO_SIMULATION};
use crate::instance::{Fail, Instance};
use crate::{Model, VarId, VarType};

fn describe(f: Fail) -> String {
    match f {
        Fail::Refused(m) | Fail::Failed(m) => m,
    }
}

/// A co-simulation instance with `set` applied in initialisation mode, initialised at t = 0.
pub fn cosim<M: Model, I: VarId>(tolerance: f64, set: &[(I, f64)]) -> Result<Instance<M>, String> {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let mut i = Instance::<M>::new("test", FMI2_CO_SIMULATION, callbacks, false);
    i.setup_experiment(Some(tolerance), 0.0, None)
        .map_err(describe)?;
    i.enter_initialization_mode().map_err(describe)?;
    for &(id, x) in set {
        let ty = M::INFO.vars()[id.vr()].ty;
        i.set("set", &[id.vr() as u32], ty, &[x])
            .map_err(describe)?;
    }
    i.exit_initialization_mode().map_err(describe)?;
    Ok(i)
}

impl<M: Model> Instance<M> {
    /// Current value of a variable (evaluated outputs included).
    pub fn value(&mut self, id: impl VarId) -> f64 {
        let mut out = [0.0];
        let ty = M::INFO.vars()[id.vr()].ty;
        let _ = self.get("value", &[id.vr() as u32], ty, &mut out);
        out[0]
    }

    /// One communication step from the current time.
    pub fn step(&mut self, h: f64) -> Result<(), String> {
        let t = self.s.time;
        self.do_step(t, h).map_err(describe)
    }

    pub fn set_real(&mut self, id: impl VarId, x: f64) -> Result<(), String> {
        self.set("set_real", &[id.vr() as u32], VarType::Real, &[x])
            .map_err(describe)
    }
}
