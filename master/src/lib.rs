//! The drillcosim master: imports FMI 2.0 FMUs (safe unzip, typed modelDescription, dynamic
//! loading) and couples them. It knows FMI, not drilling.

pub mod fmi2;
pub mod fmu_file;
pub mod model_description;
