//! Test helpers: the runtime's fixed-step RK4.
#![allow(unused_imports)]

pub use fmu_runtime::integrator::{rk4, rk4_step};
