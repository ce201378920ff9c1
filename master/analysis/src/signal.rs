//! Spectra, spectrograms, Poincaré sections, bifurcation diagrams: to be written.
