//! FluidPipe physics (seed 001): a simply supported, dimensionless pipe conveying pulsating
//! fluid u = u0(1 + μ sin ωτ), with Kelvin–Voigt damping α, mid-plane stretching κ and two
//! cubic spring constraints, discretised with N pinned–pinned sine modes (Galerkin).
//! The FMU's variable table and `Model` impl are in `fmu.rs` ([`FluidPipe`]).
//! See README.md for the equations, the derivation of the Galerkin integrals and the defaults.

mod dynamics;
mod energy;
mod flow;
mod fmu;
pub mod galerkin;
mod outputs;
mod params;

pub use dynamics::{derivatives, initial_state, linear_matrices, n_states, shapes, Compiled};
pub use energy::{dissipation, energy, Energy};
pub use flow::{flow, Flow, Inputs};
pub use fmu::{
    build_table, params_from, params_of, table_for, FluidPipe, FluidPipeN4, Id, Modal, Modes, Pipe,
    N, N2, N4, NAME, V,
};
pub use outputs::{displacement, outputs, velocity, Outputs};
pub use params::{FlowMode, Params, MAX_MODES};

#[cfg(test)]
mod tests;
