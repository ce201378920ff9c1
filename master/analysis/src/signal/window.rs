//! Spectral windows (periodic, "DFT-even" form) and their coherent gain and scalloping loss.

use std::f64::consts::PI;

/// A spectral window. All are generalised cosine sums `Σ (−1)^k a_k cos(2πkn/N)`, periodic form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Window {
    /// No window: best resolution, worst leakage and scalloping (up to 36 %).
    Rectangular,
    /// Hann (raised cosine): the default; scalloping up to 15 %.
    #[default]
    Hann,
    /// Hamming: lower first sidelobe than Hann, slower sidelobe decay.
    Hamming,
    /// Blackman (0.42, 0.5, 0.08): low leakage, wider main lobe.
    Blackman,
    /// Flat top (five terms): amplitude accurate to ≈0.1 % wherever the tone falls between bins,
    /// at the price of a main lobe about 10 bins wide.
    FlatTop,
}

impl Window {
    /// The cosine-sum coefficients `a_k`.
    pub fn coefficients(self) -> &'static [f64] {
        match self {
            Window::Rectangular => &[1.0],
            Window::Hann => &[0.5, 0.5],
            Window::Hamming => &[0.54, 0.46],
            Window::Blackman => &[0.42, 0.5, 0.08],
            Window::FlatTop => &[
                0.215_578_95,
                0.416_631_58,
                0.277_263_158,
                0.083_578_947,
                0.006_947_368,
            ],
        }
    }

    /// The window's value at sample `n` of `len`.
    pub fn value(self, n: usize, len: usize) -> f64 {
        let phase = 2.0 * PI * n as f64 / len as f64;
        self.coefficients()
            .iter()
            .enumerate()
            .map(|(k, a)| {
                let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
                sign * a * (k as f64 * phase).cos()
            })
            .sum()
    }

    /// The `len` samples of the window.
    pub fn samples(self, len: usize) -> Vec<f64> {
        (0..len).map(|n| self.value(n, len)).collect()
    }

    /// Coherent gain: mean of the window (1 for rectangular, 0.5 for Hann).
    pub fn coherent_gain(self, len: usize) -> f64 {
        self.samples(len).iter().sum::<f64>() / len as f64
    }

    /// The amplitude response at `offset` bins from a tone, relative to the response at the tone
    /// (1 at offset 0): `|Σ w[n] e^{−2πi·offset·n/N}| / Σ w[n]`, computed from the samples.
    pub fn relative_response(self, len: usize, offset: f64) -> f64 {
        let w = self.samples(len);
        let sum: f64 = w.iter().sum();
        let (mut re, mut im) = (0.0, 0.0);
        for (n, wn) in w.iter().enumerate() {
            let ph = -2.0 * PI * offset * n as f64 / len as f64;
            re += wn * ph.cos();
            im += wn * ph.sin();
        }
        (re * re + im * im).sqrt() / sum
    }

    /// Worst-case scalloping loss as an amplitude fraction: 1 − response at half a bin
    /// (0.36 rectangular, 0.15 Hann, 0.18 Hamming, 0.12 Blackman, < 0.001 flat top).
    pub fn scalloping_loss(self, len: usize) -> f64 {
        1.0 - self.relative_response(len, 0.5)
    }

    /// Half-width of the main lobe in bins (first zero of the response): `coefficients().len()`.
    pub fn main_lobe_half_width(self) -> usize {
        self.coefficients().len()
    }

    /// Parse a name as used on a command line: `rect`, `hann`, `hamming`, `blackman`, `flattop`.
    pub fn from_name(name: &str) -> Option<Window> {
        match name.to_ascii_lowercase().as_str() {
            "rect" | "rectangular" | "none" | "boxcar" => Some(Window::Rectangular),
            "hann" | "hanning" => Some(Window::Hann),
            "hamming" => Some(Window::Hamming),
            "blackman" => Some(Window::Blackman),
            "flattop" | "flat-top" | "flat_top" => Some(Window::FlatTop),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gains_and_scalloping_match_the_textbook_values() {
        let n = 1024;
        assert!((Window::Rectangular.coherent_gain(n) - 1.0).abs() < 1e-12);
        assert!((Window::Hann.coherent_gain(n) - 0.5).abs() < 1e-12);
        assert!((Window::Hann.scalloping_loss(n) - 0.151).abs() < 0.002);
        assert!((Window::Rectangular.scalloping_loss(n) - 0.363).abs() < 0.002);
        assert!(Window::FlatTop.scalloping_loss(n).abs() < 0.002);
        assert!((Window::Hann.relative_response(n, 2.0)).abs() < 1e-9);
    }
}
