//! One-sided amplitude spectra, spectrograms (short-time Fourier transform) and band energies.
//!
//! Amplitudes are in the signal's own unit: a sine of amplitude `A` exactly on a bin reads `A`
//! (each interior bin is scaled by `2 / Σ w[n]`, the DC and Nyquist bins by `1 / Σ w[n]`). Off a
//! bin the peak reads low by at most the window's scalloping loss ([`Window::scalloping_loss`]);
//! [`Spectrum::peaks`] interpolates the frequency and corrects the amplitude for it.

use super::{check_finite, check_positive, SignalError, Window};
use realfft::num_complex::Complex;
use realfft::{RealFftPlanner, RealToComplex};
use std::sync::Arc;

/// Trend removed before windowing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Detrend {
    /// Keep the signal as it is (the DC bin then reads its mean).
    None,
    /// Subtract the mean: the default, so a large mean does not leak into the low bins.
    #[default]
    Mean,
    /// Subtract the least-squares straight line.
    Linear,
}

/// Options of [`spectrum`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpectrumOptions {
    pub window: Window,
    pub detrend: Detrend,
    /// Zero-pad to this many points (at least the signal's length); `None`: no padding. Padding
    /// interpolates the spectrum more finely; it does not improve the resolution `1/(N·dt)`.
    pub nfft: Option<usize>,
}

/// A one-sided amplitude spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Bin frequencies in Hz, `k / (nfft·dt)` for `k = 0..=nfft/2`.
    pub frequency: Vec<f64>,
    /// Amplitude per bin, in the unit of the signal.
    pub amplitude: Vec<f64>,
    pub window: Window,
    /// Samples analysed (before padding).
    pub n_samples: usize,
    /// FFT length (after padding).
    pub nfft: usize,
    /// Sampling interval in s.
    pub dt: f64,
}

/// A spectral peak.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Bin of the local maximum.
    pub bin: usize,
    /// Frequency in Hz, refined by a parabola through the log amplitudes of the three bins.
    pub frequency: f64,
    /// Amplitude of the maximum bin as read.
    pub amplitude: f64,
    /// Amplitude corrected for the window's response at the refined frequency offset.
    pub amplitude_corrected: f64,
}

impl Spectrum {
    /// Bin spacing in Hz.
    pub fn bin_width(&self) -> f64 {
        1.0 / (self.nfft as f64 * self.dt)
    }

    /// Resolution in Hz: `1/(N·dt)` for the `N` samples analysed (before padding).
    pub fn resolution(&self) -> f64 {
        1.0 / (self.n_samples as f64 * self.dt)
    }

    /// Power per bin in (unit)²: `A²/2` for interior bins (the mean square of a sine of amplitude
    /// `A`), `A²` for the DC and Nyquist bins.
    pub fn power(&self) -> Vec<f64> {
        let last = self.amplitude.len() - 1;
        let even = self.nfft.is_multiple_of(2);
        self.amplitude
            .iter()
            .enumerate()
            .map(|(k, a)| {
                if k == 0 || (even && k == last) {
                    a * a
                } else {
                    a * a / 2.0
                }
            })
            .collect()
    }

    /// Local maxima above DC whose amplitude is at least `min_fraction` of the largest, largest
    /// first, at most `max_count`. Maxima closer than the main lobe are merged (the larger wins).
    pub fn peaks(&self, min_fraction: f64, max_count: usize) -> Vec<Peak> {
        let a = &self.amplitude;
        if a.len() < 3 {
            return Vec::new();
        }
        let top = a.iter().skip(1).cloned().fold(0.0, f64::max);
        if top <= 0.0 {
            return Vec::new();
        }
        let mut maxima: Vec<usize> = (1..a.len() - 1)
            .filter(|&k| a[k] > a[k - 1] && a[k] >= a[k + 1] && a[k] >= min_fraction * top)
            .collect();
        maxima.sort_by(|&i, &j| a[j].total_cmp(&a[i]));
        let pad = self.nfft as f64 / self.n_samples as f64;
        let min_sep = (self.window.main_lobe_half_width() as f64 * pad).ceil() as usize;
        let mut kept: Vec<usize> = Vec::new();
        for k in maxima {
            if kept.iter().all(|&j| j.abs_diff(k) >= min_sep.max(1)) {
                kept.push(k);
            }
            if kept.len() == max_count {
                break;
            }
        }
        kept.into_iter().map(|k| self.refine(k)).collect()
    }

    fn refine(&self, k: usize) -> Peak {
        let a = &self.amplitude;
        let ln = |v: f64| v.max(f64::MIN_POSITIVE).ln();
        let (l, c, r) = (ln(a[k - 1]), ln(a[k]), ln(a[k + 1]));
        let denom = l - 2.0 * c + r;
        let delta = if denom < 0.0 {
            (0.5 * (l - r) / denom).clamp(-0.5, 0.5)
        } else {
            0.0
        };
        // Offset in bins of the unpadded transform, where the window's response is defined.
        let offset = delta * self.n_samples as f64 / self.nfft as f64;
        let response = self.window.relative_response(self.n_samples, offset);
        Peak {
            bin: k,
            frequency: (k as f64 + delta) * self.bin_width(),
            amplitude: a[k],
            amplitude_corrected: a[k] / response,
        }
    }
}

/// Remove the trend from `x` in place.
pub fn detrend(x: &mut [f64], how: Detrend) {
    let n = x.len();
    if n == 0 {
        return;
    }
    match how {
        Detrend::None => {}
        Detrend::Mean => {
            let mean = x.iter().sum::<f64>() / n as f64;
            x.iter_mut().for_each(|v| *v -= mean);
        }
        Detrend::Linear => {
            let nf = n as f64;
            let mean_i = (nf - 1.0) / 2.0;
            let mean_x = x.iter().sum::<f64>() / nf;
            let (mut sxy, mut sxx) = (0.0, 0.0);
            for (i, v) in x.iter().enumerate() {
                let di = i as f64 - mean_i;
                sxy += di * (v - mean_x);
                sxx += di * di;
            }
            let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
            for (i, v) in x.iter_mut().enumerate() {
                *v -= mean_x + slope * (i as f64 - mean_i);
            }
        }
    }
}

/// A reusable windowed real FFT of fixed length, giving one-sided amplitudes.
struct Engine {
    window: Vec<f64>,
    scale: f64,
    detrend: Detrend,
    fft: Arc<dyn RealToComplex<f64>>,
    input: Vec<f64>,
    output: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl Engine {
    fn new(n: usize, nfft: usize, window: Window, detrend: Detrend) -> Engine {
        let w = window.samples(n);
        let scale = 1.0 / w.iter().sum::<f64>();
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(nfft);
        let input = fft.make_input_vec();
        let output = fft.make_output_vec();
        let scratch = fft.make_scratch_vec();
        Engine {
            window: w,
            scale,
            detrend,
            fft,
            input,
            output,
            scratch,
        }
    }

    fn amplitudes(&mut self, x: &[f64], out: &mut Vec<f64>) {
        let n = self.window.len();
        self.input[..n].copy_from_slice(&x[..n]);
        detrend(&mut self.input[..n], self.detrend);
        for (v, w) in self.input[..n].iter_mut().zip(&self.window) {
            *v *= w;
        }
        self.input[n..].iter_mut().for_each(|v| *v = 0.0);
        self.fft
            .process_with_scratch(&mut self.input, &mut self.output, &mut self.scratch)
            .expect("buffer lengths come from the plan");
        let nfft = self.input.len();
        let last = self.output.len() - 1;
        out.clear();
        out.extend(self.output.iter().enumerate().map(|(k, c)| {
            let one_sided = if k == 0 || (nfft.is_multiple_of(2) && k == last) {
                1.0
            } else {
                2.0
            };
            c.norm() * self.scale * one_sided
        }));
    }
}

/// The one-sided amplitude spectrum of `x`, sampled every `dt` seconds.
pub fn spectrum(x: &[f64], dt: f64, opts: &SpectrumOptions) -> Result<Spectrum, SignalError> {
    check_positive("dt", dt)?;
    check_finite(x)?;
    let n = x.len();
    if n < 4 {
        return Err(SignalError::TooShort { needed: 4, got: n });
    }
    let nfft = opts.nfft.unwrap_or(n);
    if nfft < n {
        return Err(SignalError::BadParameter(format!(
            "nfft = {nfft} is shorter than the signal ({n} samples)"
        )));
    }
    let mut engine = Engine::new(n, nfft, opts.window, opts.detrend);
    let mut amplitude = Vec::new();
    engine.amplitudes(x, &mut amplitude);
    let df = 1.0 / (nfft as f64 * dt);
    Ok(Spectrum {
        frequency: (0..amplitude.len()).map(|k| k as f64 * df).collect(),
        amplitude,
        window: opts.window,
        n_samples: n,
        nfft,
        dt,
    })
}

/// Options of [`spectrogram`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrogramOptions {
    /// Samples per segment.
    pub segment: usize,
    /// Samples shared by consecutive segments (`< segment`).
    pub overlap: usize,
    pub window: Window,
    pub detrend: Detrend,
}

impl SpectrogramOptions {
    /// Segments of `seconds` (rounded to samples at `dt`) overlapping by `overlap_fraction`
    /// (e.g. 0.5), Hann window, mean removed per segment.
    pub fn seconds(seconds: f64, overlap_fraction: f64, dt: f64) -> SpectrogramOptions {
        let segment = ((seconds / dt).round() as usize).max(4);
        let overlap = ((segment as f64 * overlap_fraction.clamp(0.0, 0.95)).round() as usize)
            .min(segment - 1);
        SpectrogramOptions {
            segment,
            overlap,
            window: Window::Hann,
            detrend: Detrend::Mean,
        }
    }
}

/// A spectrogram: one amplitude spectrum per segment.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrogram {
    /// Centre time of each segment in s.
    pub time: Vec<f64>,
    /// Bin frequencies in Hz.
    pub frequency: Vec<f64>,
    /// `amplitude[segment][bin]`, in the unit of the signal.
    pub amplitude: Vec<Vec<f64>>,
    pub segment: usize,
    pub hop: usize,
    pub window: Window,
    pub dt: f64,
}

/// Short-time Fourier transform of `x` (first sample at time `t0`, interval `dt`).
pub fn spectrogram(
    x: &[f64],
    t0: f64,
    dt: f64,
    opts: &SpectrogramOptions,
) -> Result<Spectrogram, SignalError> {
    check_positive("dt", dt)?;
    check_finite(x)?;
    let seg = opts.segment;
    if seg < 4 || opts.overlap >= seg {
        return Err(SignalError::BadParameter(format!(
            "segment = {seg}, overlap = {}: need segment ≥ 4 and overlap < segment",
            opts.overlap
        )));
    }
    if x.len() < seg {
        return Err(SignalError::TooShort {
            needed: seg,
            got: x.len(),
        });
    }
    let hop = seg - opts.overlap;
    let mut engine = Engine::new(seg, seg, opts.window, opts.detrend);
    let mut time = Vec::new();
    let mut amplitude = Vec::new();
    let mut start = 0;
    while start + seg <= x.len() {
        let mut column = Vec::new();
        engine.amplitudes(&x[start..start + seg], &mut column);
        amplitude.push(column);
        time.push(t0 + (start as f64 + (seg as f64 - 1.0) / 2.0) * dt);
        start += hop;
    }
    let df = 1.0 / (seg as f64 * dt);
    Ok(Spectrogram {
        time,
        frequency: (0..=seg / 2).map(|k| k as f64 * df).collect(),
        amplitude,
        segment: seg,
        hop,
        window: opts.window,
        dt,
    })
}

/// A frequency band `[low, high)` in Hz, with a name for reports and plots.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    pub name: String,
    pub low: f64,
    pub high: f64,
}

impl Band {
    pub fn new(name: &str, low: f64, high: f64) -> Band {
        Band {
            name: name.to_string(),
            low,
            high,
        }
    }

    /// Seed 000's bands: stick-slip below 1 Hz, bit loading 1–5 Hz, axial vibration 1–10 Hz
    /// (they overlap, so their fractions need not add up to one).
    pub fn seed000() -> Vec<Band> {
        vec![
            Band::new("stick-slip (<1 Hz)", 0.0, 1.0),
            Band::new("loading (1-5 Hz)", 1.0, 5.0),
            Band::new("axial (1-10 Hz)", 1.0, 10.0),
        ]
    }

    pub fn contains(&self, f: f64) -> bool {
        f >= self.low && f < self.high
    }
}

/// Energy of a spectrum within one band.
#[derive(Debug, Clone, PartialEq)]
pub struct BandEnergy {
    pub band: Band,
    /// Sum of [`Spectrum::power`] over the band's bins, in (unit)².
    pub power: f64,
    /// `power` over the total power of all bins (0 when the spectrum is all zero).
    pub fraction: f64,
}

/// The fraction of the spectrum's energy (power per bin, all bins) that falls in each band. By
/// Parseval this is the fraction of the windowed signal's mean square; with the mean removed
/// (the default [`Detrend::Mean`]) the DC bin holds only the window's leakage.
pub fn band_energy(spec: &Spectrum, bands: &[Band]) -> Vec<BandEnergy> {
    let power = spec.power();
    let total: f64 = power.iter().sum();
    bands
        .iter()
        .map(|band| {
            let p: f64 = spec
                .frequency
                .iter()
                .zip(&power)
                .filter(|(f, _)| band.contains(**f))
                .map(|(_, p)| p)
                .sum();
            BandEnergy {
                band: band.clone(),
                power: p,
                fraction: if total > 0.0 { p / total } else { 0.0 },
            }
        })
        .collect()
}
