//! The TorsionChain_p50 FMU (p = 50): FMI 2.0 Co-Simulation and Model Exchange in one shared
//! library; the same model as TorsionChain with the string in 50 elements.
fmu_runtime::export_fmu!(torsion_chain::TorsionChainP50);
