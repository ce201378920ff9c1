//! The FluidPipe_N4 FMU: the FluidPipe model with N = 4 Galerkin modes (8 states), FMI 2.0
//! Co-Simulation and Model Exchange in one shared library.
fmu_runtime::export_fmu!(fluid_pipe::FluidPipeN4);
