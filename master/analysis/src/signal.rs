//! Signal analysis of sampled series: spectra, spectrograms and band energies (seed 000 reads
//! stick-slip below 1 Hz, bit loading at 1–5 Hz and axial vibration at 1–10 Hz off them), phase
//! portraits and Poincaré sections with period detection (seed 001, seed 002), and the data of
//! bifurcation diagrams over a parameter sweep (seed 001).
//!
//! Everything works on plain `&[f64]` slices: a time column `t` (s) and value columns of the same
//! length. The spectral functions want uniform sampling (interval `dt`); the results reader
//! ([`crate::csv_series`]) resamples a non-uniform time column and says so.

pub mod bifurcation;
pub mod poincare;
pub mod spectrum;
pub mod window;

pub use bifurcation::{
    bifurcation_diagram, local_maxima, BifurcationBranch, BifurcationDiagram, BifurcationOptions,
    Sampling, SweepRun, Verdict, MIN_TENTATIVE_POINTS, MIN_ZERO_ONE_POINTS,
};
pub use poincare::{
    classify_motion, crossing_section, crossing_times, derivative, distinct_points, interpolate_at,
    phase_portrait, stroboscopic_section, Cluster, Direction, Motion, PhasePortrait, Section,
    Tolerance,
};
pub use spectrum::{
    band_energy, detrend, spectrogram, spectrum, Band, BandEnergy, Detrend, Peak, Spectrogram,
    SpectrogramOptions, Spectrum, SpectrumOptions,
};
pub use window::Window;

use std::fmt;

/// What went wrong with the input of an analysis function.
#[derive(Debug, Clone, PartialEq)]
pub enum SignalError {
    /// Fewer samples than the operation needs.
    TooShort { needed: usize, got: usize },
    /// Two series that must have the same length do not.
    LengthMismatch { expected: usize, got: usize },
    /// A sampling interval, period or window length that is not positive and finite.
    BadParameter(String),
    /// A NaN or infinite sample, at this index.
    NonFinite { index: usize },
}

impl fmt::Display for SignalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SignalError::TooShort { needed, got } => {
                write!(
                    f,
                    "series too short: {got} samples, at least {needed} needed"
                )
            }
            SignalError::LengthMismatch { expected, got } => {
                write!(f, "series lengths differ: {expected} and {got}")
            }
            SignalError::BadParameter(msg) => write!(f, "bad parameter: {msg}"),
            SignalError::NonFinite { index } => write!(f, "non-finite sample at index {index}"),
        }
    }
}

impl std::error::Error for SignalError {}

pub(crate) fn check_same_len(a: usize, b: usize) -> Result<(), SignalError> {
    if a == b {
        Ok(())
    } else {
        Err(SignalError::LengthMismatch {
            expected: a,
            got: b,
        })
    }
}

pub(crate) fn check_positive(name: &str, v: f64) -> Result<(), SignalError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(SignalError::BadParameter(format!(
            "{name} must be positive and finite, got {v}"
        )))
    }
}

pub(crate) fn check_finite(x: &[f64]) -> Result<(), SignalError> {
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(SignalError::NonFinite { index }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests;
