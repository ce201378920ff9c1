//! The Duffing FMU: FMI 2.0 Co-Simulation and Model Exchange in one shared library.
fmu_runtime::export_fmu!(duffing::Duffing);
