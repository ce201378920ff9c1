//! The TorsionChain FMU (p = 4): FMI 2.0 Co-Simulation and Model Exchange in one shared library.
fmu_runtime::export_fmu!(torsion_chain::TorsionChain);
