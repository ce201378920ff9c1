//! Chaos identification (seed 002): to be written.
