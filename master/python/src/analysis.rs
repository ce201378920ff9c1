//! The analysis toolkit (`drillcosim_analysis`) on numpy arrays: spectra, spectrograms, band
//! energies, Poincaré sections and motion classification, chaos metrics. Each function is the
//! Rust function `drillcosim analyze` calls, its result returned as a dict of arrays and
//! numbers (the Python layer wraps them in small result classes).

use crate::AnalysisError;
use drillcosim_analysis::chaos as c;
use drillcosim_analysis::signal::{self as s, Detrend, SignalError, Window};
use numpy::{IntoPyArray, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(spectrum, m)?)?;
    m.add_function(wrap_pyfunction!(spectrum_peaks, m)?)?;
    m.add_function(wrap_pyfunction!(band_energy, m)?)?;
    m.add_function(wrap_pyfunction!(spectrogram, m)?)?;
    m.add_function(wrap_pyfunction!(derivative, m)?)?;
    m.add_function(wrap_pyfunction!(stroboscopic_section, m)?)?;
    m.add_function(wrap_pyfunction!(crossing_section, m)?)?;
    m.add_function(wrap_pyfunction!(crossing_times, m)?)?;
    m.add_function(wrap_pyfunction!(relative_tolerance, m)?)?;
    m.add_function(wrap_pyfunction!(classify_motion, m)?)?;
    m.add_function(wrap_pyfunction!(verdict, m)?)?;
    m.add_function(wrap_pyfunction!(bifurcation_branch, m)?)?;
    m.add_function(wrap_pyfunction!(chaos_report, m)?)?;
    m.add_function(wrap_pyfunction!(largest_lyapunov, m)?)?;
    m.add_function(wrap_pyfunction!(lle_auto, m)?)?;
    m.add_function(wrap_pyfunction!(correlation_dimension, m)?)?;
    m.add_function(wrap_pyfunction!(zero_one_test, m)?)?;
    m.add_function(wrap_pyfunction!(mutual_information, m)?)?;
    m.add_function(wrap_pyfunction!(find_delay, m)?)?;
    m.add_function(wrap_pyfunction!(mean_period, m)?)?;
    m.add_function(wrap_pyfunction!(cao, m)?)?;
    m.add_function(wrap_pyfunction!(kaplan_glass_test, m)?)?;
    m.add_function(wrap_pyfunction!(severity, m)?)?;
    m.add("MAX_EMBEDDING", c::MAX_EMBEDDING)?;
    Ok(())
}

fn signal_err(e: SignalError) -> PyErr {
    AnalysisError::new_err(e.to_string())
}

fn window_of(name: &str) -> PyResult<Window> {
    Window::from_name(name).ok_or_else(|| {
        AnalysisError::new_err(format!(
            "window {name:?}: hann, hamming, blackman, flattop or rectangular"
        ))
    })
}

fn detrend_of(name: &str) -> PyResult<Detrend> {
    match name {
        "none" => Ok(Detrend::None),
        "mean" => Ok(Detrend::Mean),
        "linear" => Ok(Detrend::Linear),
        d => Err(AnalysisError::new_err(format!(
            "detrend {d:?}: none, mean or linear"
        ))),
    }
}

fn direction_of(name: &str) -> PyResult<s::Direction> {
    match name {
        "rising" => Ok(s::Direction::Rising),
        "falling" => Ok(s::Direction::Falling),
        "both" => Ok(s::Direction::Both),
        d => Err(AnalysisError::new_err(format!(
            "direction {d:?}: rising, falling or both"
        ))),
    }
}

/// A finite series of at least `needed` samples (the estimators' own minimum), or an error.
fn series(x: &[f64], needed: usize, what: &str) -> PyResult<()> {
    if x.len() < needed {
        return Err(AnalysisError::new_err(format!(
            "{what}: {} samples, at least {needed} needed",
            x.len()
        )));
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(AnalysisError::new_err(format!(
            "{what}: non-finite sample at index {i}"
        )));
    }
    Ok(())
}

fn spectrum_dict<'py>(py: Python<'py>, sp: s::Spectrum) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("resolution", sp.resolution())?;
    d.set_item("bin_width", sp.bin_width())?;
    d.set_item("window", format!("{:?}", sp.window).to_lowercase())?;
    d.set_item("n_samples", sp.n_samples)?;
    d.set_item("nfft", sp.nfft)?;
    d.set_item("dt", sp.dt)?;
    d.set_item("frequency", sp.frequency.into_pyarray(py))?;
    d.set_item("amplitude", sp.amplitude.into_pyarray(py))?;
    Ok(d)
}

/// One-sided amplitude spectrum of `x` sampled every `dt` s (`signal::spectrum`).
#[pyfunction]
#[pyo3(signature = (x, dt, window="hann", detrend="mean", nfft=None))]
fn spectrum<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    dt: f64,
    window: &str,
    detrend: &str,
    nfft: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let opts = s::SpectrumOptions {
        window: window_of(window)?,
        detrend: detrend_of(detrend)?,
        nfft,
    };
    let x = x.as_slice()?;
    let sp = py
        .detach(|| s::spectrum(x, dt, &opts))
        .map_err(signal_err)?;
    spectrum_dict(py, sp)
}

/// The spectrum rebuilt from its fields (as `spectrum` returned them).
fn spectrum_back(
    frequency: &[f64],
    amplitude: &[f64],
    window: &str,
    n_samples: usize,
    nfft: usize,
    dt: f64,
) -> PyResult<s::Spectrum> {
    if frequency.len() != amplitude.len() {
        return Err(AnalysisError::new_err(
            "frequency and amplitude differ in length",
        ));
    }
    Ok(s::Spectrum {
        frequency: frequency.to_vec(),
        amplitude: amplitude.to_vec(),
        window: window_of(window)?,
        n_samples,
        nfft,
        dt,
    })
}

/// `Spectrum::peaks`: local maxima above `min_fraction` of the largest, at most `max_count`,
/// frequency refined and amplitude corrected for the window.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn spectrum_peaks<'py>(
    py: Python<'py>,
    frequency: PyReadonlyArray1<'py, f64>,
    amplitude: PyReadonlyArray1<'py, f64>,
    window: &str,
    n_samples: usize,
    nfft: usize,
    dt: f64,
    min_fraction: f64,
    max_count: usize,
) -> PyResult<Bound<'py, PyList>> {
    let sp = spectrum_back(
        frequency.as_slice()?,
        amplitude.as_slice()?,
        window,
        n_samples,
        nfft,
        dt,
    )?;
    let out = PyList::empty(py);
    for p in sp.peaks(min_fraction, max_count) {
        out.append((p.bin, p.frequency, p.amplitude, p.amplitude_corrected))?;
    }
    Ok(out)
}

/// `signal::band_energy`: the fraction of the spectrum's energy in each band `(name, low, high)`
/// (Hz); no bands: seed 000's (stick-slip, bit loading, axial).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn band_energy<'py>(
    py: Python<'py>,
    frequency: PyReadonlyArray1<'py, f64>,
    amplitude: PyReadonlyArray1<'py, f64>,
    window: &str,
    n_samples: usize,
    nfft: usize,
    dt: f64,
    bands: Option<Vec<(String, f64, f64)>>,
) -> PyResult<Bound<'py, PyList>> {
    let sp = spectrum_back(
        frequency.as_slice()?,
        amplitude.as_slice()?,
        window,
        n_samples,
        nfft,
        dt,
    )?;
    let bands = match bands {
        None => s::Band::seed000(),
        Some(b) => b
            .iter()
            .map(|(n, lo, hi)| {
                if lo.is_finite() && hi.is_finite() && 0.0 <= *lo && lo < hi {
                    Ok(s::Band::new(n, *lo, *hi))
                } else {
                    Err(AnalysisError::new_err(format!(
                        "band {n}: need finite 0 ≤ low < high, Hz (got {lo}, {hi})"
                    )))
                }
            })
            .collect::<PyResult<_>>()?,
    };
    let out = PyList::empty(py);
    for e in s::band_energy(&sp, &bands) {
        out.append((e.band.name, e.band.low, e.band.high, e.power, e.fraction))?;
    }
    Ok(out)
}

/// Short-time Fourier transform (`signal::spectrogram`) with segments of `segment` s overlapping
/// by the fraction `overlap`, the first sample at `t0`.
#[pyfunction]
#[pyo3(signature = (x, dt, segment, overlap=0.5, t0=0.0, window="hann", detrend="mean"))]
#[allow(clippy::too_many_arguments)]
fn spectrogram<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    dt: f64,
    segment: f64,
    overlap: f64,
    t0: f64,
    window: &str,
    detrend: &str,
) -> PyResult<Bound<'py, PyDict>> {
    if !(segment.is_finite() && segment > 0.0) {
        return Err(AnalysisError::new_err(format!(
            "segment {segment}: must be a finite number > 0"
        )));
    }
    if !(0.0..=0.95).contains(&overlap) {
        return Err(AnalysisError::new_err(format!(
            "overlap {overlap}: a fraction from 0 to 0.95"
        )));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(AnalysisError::new_err(format!(
            "dt {dt}: must be a finite number > 0"
        )));
    }
    let mut opts = s::SpectrogramOptions::seconds(segment, overlap, dt);
    opts.window = window_of(window)?;
    opts.detrend = detrend_of(detrend)?;
    let x = x.as_slice()?;
    let sg = py
        .detach(|| s::spectrogram(x, t0, dt, &opts))
        .map_err(signal_err)?;
    let d = PyDict::new(py);
    d.set_item("segment", sg.segment)?;
    d.set_item("hop", sg.hop)?;
    d.set_item("dt", sg.dt)?;
    d.set_item("window", format!("{:?}", sg.window).to_lowercase())?;
    d.set_item("time", sg.time.into_pyarray(py))?;
    d.set_item("frequency", sg.frequency.into_pyarray(py))?;
    d.set_item(
        "amplitude",
        PyArray2::from_vec2(py, &sg.amplitude)
            .map_err(|e| AnalysisError::new_err(e.to_string()))?,
    )?;
    Ok(d)
}

/// Time derivative by central differences (one-sided at the ends), `signal::derivative`.
#[pyfunction]
fn derivative<'py>(
    py: Python<'py>,
    t: PyReadonlyArray1<'py, f64>,
    x: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
    let v = s::derivative(t.as_slice()?, x.as_slice()?).map_err(signal_err)?;
    Ok(v.into_pyarray(py))
}

fn section_dict<'py>(py: Python<'py>, sec: s::Section) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let flat: Vec<f64> = sec.points.iter().flat_map(|p| [p[0], p[1]]).collect();
    let n = sec.points.len();
    d.set_item("time", sec.time.into_pyarray(py))?;
    d.set_item("points", flat.into_pyarray(py).reshape([n, 2])?)?;
    Ok(d)
}

/// Stroboscopic Poincaré section: `(x, y)` interpolated at `t0 + k·period` within the series.
#[pyfunction]
fn stroboscopic_section<'py>(
    py: Python<'py>,
    t: PyReadonlyArray1<'py, f64>,
    x: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, f64>,
    t0: f64,
    period: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let t = t.as_slice()?;
    if let (Some(a), Some(b)) = (t.first(), t.last()) {
        // More points than samples only interpolate: a period below the sample interval.
        let span = b - a;
        if period.is_finite() && period > 0.0 && span / period > 1e8 {
            return Err(AnalysisError::new_err(format!(
                "period {period}: over 10⁸ section points in {span} s"
            )));
        }
    }
    let sec =
        s::stroboscopic_section(t, x.as_slice()?, y.as_slice()?, t0, period).map_err(signal_err)?;
    section_dict(py, sec)
}

/// Plane-crossing Poincaré section: `(x, y)` where `s` crosses `level` in `direction`.
#[pyfunction]
#[pyo3(signature = (t, x, y, s, level, direction="rising"))]
#[allow(clippy::too_many_arguments)]
fn crossing_section<'py>(
    py: Python<'py>,
    t: PyReadonlyArray1<'py, f64>,
    x: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, f64>,
    s: PyReadonlyArray1<'py, f64>,
    level: f64,
    direction: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let sec = s::crossing_section(
        t.as_slice()?,
        x.as_slice()?,
        y.as_slice()?,
        s.as_slice()?,
        level,
        direction_of(direction)?,
    )
    .map_err(signal_err)?;
    section_dict(py, sec)
}

/// Interpolated times at which `s` crosses `level` in `direction`.
#[pyfunction]
#[pyo3(signature = (t, s, level, direction="rising"))]
fn crossing_times<'py>(
    py: Python<'py>,
    t: PyReadonlyArray1<'py, f64>,
    s: PyReadonlyArray1<'py, f64>,
    level: f64,
    direction: &str,
) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
    let v = s::crossing_times(
        t.as_slice()?,
        s.as_slice()?,
        level,
        direction_of(direction)?,
    )
    .map_err(signal_err)?;
    Ok(v.into_pyarray(py))
}

/// `Tolerance::relative`: `fraction` of the extent of `x` and of `y`.
#[pyfunction]
fn relative_tolerance(
    fraction: f64,
    x: PyReadonlyArray1<'_, f64>,
    y: PyReadonlyArray1<'_, f64>,
) -> PyResult<(f64, f64)> {
    let t = s::Tolerance::relative(fraction, x.as_slice()?, y.as_slice()?);
    Ok((t.x, t.y))
}

fn points_of(points: &PyReadonlyArray2<'_, f64>) -> PyResult<Vec<[f64; 2]>> {
    let a = points.as_array();
    if a.ncols() != 2 {
        return Err(AnalysisError::new_err(format!(
            "points: an (n, 2) array, got {} columns",
            a.ncols()
        )));
    }
    Ok(a.rows().into_iter().map(|r| [r[0], r[1]]).collect())
}

/// `classify_motion`: `(period, distinct)`, period `None` for non-periodic motion.
#[pyfunction]
#[pyo3(signature = (points, tol_x, tol_y, max_period=64))]
fn classify_motion(
    points: PyReadonlyArray2<'_, f64>,
    tol_x: f64,
    tol_y: f64,
    max_period: usize,
) -> PyResult<(Option<usize>, usize)> {
    let pts = points_of(&points)?;
    let tol = s::Tolerance { x: tol_x, y: tol_y };
    Ok(match s::classify_motion(&pts, tol, max_period) {
        s::Motion::Periodic(n) => (Some(n), n),
        s::Motion::NonPeriodic { distinct } => (None, distinct),
    })
}

/// `Verdict::of` (the 0–1 test on the first coordinate when non-periodic), as
/// `(kind, text, k)`: kind `periodic`, `quasi-periodic`, `chaotic`, `tentative` or `too-few`.
#[pyfunction]
#[pyo3(signature = (points, tol_x, tol_y, max_period=64))]
fn verdict(
    points: PyReadonlyArray2<'_, f64>,
    tol_x: f64,
    tol_y: f64,
    max_period: usize,
) -> PyResult<(String, String, Option<f64>, Option<usize>)> {
    let pts = points_of(&points)?;
    let motion = s::classify_motion(&pts, s::Tolerance { x: tol_x, y: tol_y }, max_period);
    let first: Vec<f64> = pts.iter().map(|p| p[0]).collect();
    let v = s::Verdict::of(motion, &first);
    let (kind, k, period) = match v {
        s::Verdict::Periodic(n) => ("periodic", None, Some(n)),
        s::Verdict::QuasiPeriodic { k } => ("quasi-periodic", Some(k), None),
        s::Verdict::Chaotic { k } => ("chaotic", Some(k), None),
        s::Verdict::Tentative { k, .. } => ("tentative", Some(k), None),
        s::Verdict::TooFew { .. } => ("too-few", None, None),
    };
    let text = match v {
        s::Verdict::Periodic(n) => format!("period-{n} motion"),
        v => format!("{v} ({motion:?})"),
    };
    Ok((kind.to_string(), text, k, period))
}

/// One run's branch of a bifurcation diagram (`signal::bifurcation_diagram`): the values of `x`
/// after `transient` s at the stroboscopic points `k·period` (from t = 0) or, without a period,
/// at its local maxima; the motion and the verdict `analyze bifurcation` prints.
/// Returns `(points, period or None, distinct, verdict text)`.
#[pyfunction]
#[pyo3(signature = (t, x, parameter, period=None, transient=0.0, tolerance=1e-3, max_period=32))]
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
fn bifurcation_branch<'py>(
    py: Python<'py>,
    t: PyReadonlyArray1<'py, f64>,
    x: PyReadonlyArray1<'py, f64>,
    parameter: f64,
    period: Option<f64>,
    transient: f64,
    tolerance: f64,
    max_period: usize,
) -> PyResult<(
    Bound<'py, numpy::PyArray1<f64>>,
    Option<usize>,
    usize,
    String,
)> {
    if !(tolerance > 0.0 && tolerance < 1.0) {
        return Err(AnalysisError::new_err(format!(
            "tolerance {tolerance}: a fraction in (0, 1)"
        )));
    }
    if !(transient.is_finite() && transient >= 0.0) {
        return Err(AnalysisError::new_err(format!(
            "transient {transient}: a finite time ≥ 0"
        )));
    }
    let (t, x) = (t.as_slice()?, x.as_slice()?);
    if let (Some(p), Some(a), Some(b)) = (period, t.first(), t.last()) {
        // The CLI's bounds: at least one sample interval, at most the record's duration.
        let dt = if t.len() > 1 { t[1] - t[0] } else { 0.0 };
        if !(p.is_finite() && p >= dt * (1.0 - 1e-9) && p <= (b - a) * (1.0 + 1e-9)) {
            return Err(AnalysisError::new_err(format!(
                "period {p:?}: the section period must lie between the sample interval {dt:?} s and the record's duration {:?} s",
                b - a
            )));
        }
    }
    let run = s::SweepRun {
        parameter,
        t,
        x,
        period,
        section: None,
    };
    let sampling = match period {
        Some(_) => s::Sampling::Stroboscopic { phase: 0.0 },
        None => s::Sampling::Maxima,
    };
    let opts = s::BifurcationOptions {
        transient,
        tolerance,
        max_period,
    };
    let d =
        s::bifurcation_diagram(std::slice::from_ref(&run), sampling, &opts).map_err(signal_err)?;
    let b = d
        .branches
        .into_iter()
        .next()
        .ok_or_else(|| AnalysisError::new_err("no branch"))?;
    let (per, distinct) = match b.motion {
        s::Motion::Periodic(n) => (Some(n), n),
        s::Motion::NonPeriodic { distinct } => (None, distinct),
    };
    Ok((
        b.points.into_pyarray(py),
        per,
        distinct,
        b.verdict.to_string(),
    ))
}

fn fit_dict<'py>(py: Python<'py>, f: &c::LineFit) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("slope", f.slope)?;
    d.set_item("intercept", f.intercept)?;
    d.set_item("rms_residual", f.rms_residual)?;
    d.set_item("lo", f.lo)?;
    d.set_item("hi", f.hi)?;
    Ok(d)
}

fn lyapunov_dict<'py>(py: Python<'py>, l: c::Lyapunov) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("per_sample", l.per_sample)?;
    d.set_item("per_second", l.per_second)?;
    d.set_item("refs", l.refs)?;
    d.set_item("fit", fit_dict(py, &l.fit)?)?;
    d.set_item("window", l.window.map(|w| w.describe()))?;
    d.set_item("curve", l.curve.into_pyarray(py))?;
    Ok(d)
}

fn d2_dict<'py>(py: Python<'py>, cd: c::CorrelationDimension) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("d2", cd.d2)?;
    d.set_item(
        "scaling",
        cd.scaling.as_ref().map(|f| fit_dict(py, f)).transpose()?,
    )?;
    d.set_item("total_pairs", cd.total_pairs)?;
    d.set_item("refs", cd.refs)?;
    d.set_item("radii", cd.radii.into_pyarray(py))?;
    d.set_item("pairs", cd.pairs.into_pyarray(py))?;
    d.set_item("c", cd.c.into_pyarray(py))?;
    d.set_item("local_slope", cd.local_slope.into_pyarray(py))?;
    Ok(d)
}

/// `chaos::analyze`: what `drillcosim analyze chaos` computes (delay, Cao's m, Theiler window,
/// Rosenstein LLE, D2 at m and m + 2, cross-prediction stationarity), anything not given chosen
/// from the data; and the Kaplan–Glass test the CLI prints (m ≤ 4, 8 boxes, seed 1).
#[pyfunction]
#[pyo3(signature = (x, dt=None, tau=None, m=None, theiler=None))]
fn chaos_report<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    dt: Option<f64>,
    tau: Option<usize>,
    m: Option<usize>,
    theiler: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let x = x.as_slice()?;
    series(x, 500, "chaos metrics")?;
    let opts = c::AutoOptions {
        tau,
        m,
        theiler,
        dt,
    };
    let (r, kg) = py
        .detach(|| {
            c::analyze(x, &opts).map(|r| {
                let kg = c::kaplan_glass_test(x, r.m.min(4), r.tau, 8, 1);
                (r, kg)
            })
        })
        .map_err(AnalysisError::new_err)?;
    let d = PyDict::new(py);
    d.set_item("n", x.len())?;
    d.set_item("tau", r.tau)?;
    d.set_item("mi_minimum", r.delay.as_ref().and_then(|d| d.mi_minimum))?;
    d.set_item("acf_lag", r.delay.as_ref().and_then(|d| d.acf_lag))?;
    d.set_item("m", r.m)?;
    d.set_item("cao_settled", r.cao_settled)?;
    d.set_item("theiler", r.theiler)?;
    d.set_item("mean_period", r.mean_period)?;
    d.set_item("low_dimensional", r.low_dimensional)?;
    d.set_item("lyapunov", lyapunov_dict(py, r.lyapunov)?)?;
    d.set_item("d2", d2_dict(py, r.d2)?)?;
    d.set_item("d2_check", d2_dict(py, r.d2_check)?)?;
    let st = PyDict::new(py);
    let cp = r.stationarity;
    st.set_item("segments", cp.segments)?;
    st.set_item("mean", cp.mean)?;
    st.set_item("min", cp.min)?;
    st.set_item("max", cp.max)?;
    st.set_item("seed_criterion", cp.seed_criterion)?;
    st.set_item("interaction", cp.interaction)?;
    st.set_item("stationary", cp.stationary)?;
    st.set_item("errors", cp.errors.into_pyarray(py))?;
    d.set_item("stationarity", st)?;
    let k = PyDict::new(py);
    k.set_item("kappa", kg.data.kappa)?;
    k.set_item("surrogate_kappa", kg.surrogate.kappa)?;
    k.set_item("excess", kg.excess)?;
    d.set_item("kaplan_glass", k)?;
    Ok(d)
}

/// `chaos::largest_lyapunov` (Rosenstein) with explicit parameters. `fit`: `(lo, hi)` fits over
/// those steps of the curve; `None` finds the linear region (`LyapFit::Auto` with `min_len`,
/// `rel_tol`).
#[pyfunction]
#[pyo3(signature = (x, dt=None, m=10, tau=1, theiler=0, traj_len=20, max_refs=None, fit=None, min_len=5, rel_tol=0.1, subsample=false))]
#[allow(clippy::too_many_arguments)]
fn largest_lyapunov<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    dt: Option<f64>,
    m: usize,
    tau: usize,
    theiler: usize,
    traj_len: usize,
    max_refs: Option<usize>,
    fit: Option<(usize, usize)>,
    min_len: usize,
    rel_tol: f64,
    subsample: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let x = x.as_slice()?;
    series(x, 3, "largest_lyapunov")?;
    if !(1..=c::MAX_EMBEDDING).contains(&m) || tau == 0 || traj_len < 2 {
        return Err(AnalysisError::new_err(format!(
            "m = {m}, tau = {tau}, traj_len = {traj_len}: need 1 ≤ m ≤ {}, tau ≥ 1, traj_len ≥ 2",
            c::MAX_EMBEDDING
        )));
    }
    if let Some((lo, hi)) = fit {
        if lo >= hi || hi >= traj_len {
            return Err(AnalysisError::new_err(format!(
                "fit ({lo}, {hi}): need lo < hi < traj_len = {traj_len}"
            )));
        }
    }
    if let Some(dt) = dt.filter(|dt| !(dt.is_finite() && *dt > 0.0)) {
        return Err(AnalysisError::new_err(format!(
            "dt {dt}: must be finite and > 0"
        )));
    }
    // The vectors whose divergence over traj_len steps is followed, as largest_lyapunov counts
    // them; it needs more than 2·theiler + 1 of them.
    let vectors = x.len().saturating_sub((m - 1) * tau);
    let ntraj = vectors.saturating_sub(traj_len - 1);
    if ntraj <= 2 * theiler + 1 {
        return Err(AnalysisError::new_err(format!(
            "{} samples give {ntraj} trajectories of {traj_len} steps at m = {m}, tau = {tau}; a Theiler window of {theiler} needs more than {}",
            x.len(),
            2 * theiler + 1
        )));
    }
    let p = c::LyapParams {
        m,
        tau,
        theiler,
        traj_len,
        max_refs,
        fit: match fit {
            Some((lo, hi)) => c::LyapFit::Range(lo, hi),
            None => c::LyapFit::Auto { min_len, rel_tol },
        },
        subsample,
    };
    let l = py.detach(|| c::largest_lyapunov(x, dt, &p));
    lyapunov_dict(py, l)
}

/// `chaos::analyze_lle`: the LLE with every choice made from the data (what `analyze
/// bifurcation --lle` prints per run). Returns the Lyapunov dict with `tau` and `m` added.
#[pyfunction]
#[pyo3(signature = (x, dt=None))]
fn lle_auto<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    dt: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let x = x.as_slice()?;
    series(x, 500, "lle")?;
    let (l, tau, m) = py
        .detach(|| c::analyze_lle(x, dt))
        .map_err(AnalysisError::new_err)?;
    let d = lyapunov_dict(py, l)?;
    d.set_item("tau", tau)?;
    d.set_item("m", m)?;
    Ok(d)
}

/// `chaos::correlation_dimension` (Grassberger–Procaccia) with the defaults of `D2Params`.
#[pyfunction]
#[pyo3(signature = (x, m=4, tau=1, theiler=0, radii=None, max_refs=Some(2000), rel_tol=0.1, min_len=8, min_pairs=1000, max_c=0.2))]
#[allow(clippy::too_many_arguments)]
fn correlation_dimension<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    m: usize,
    tau: usize,
    theiler: usize,
    radii: Option<Vec<f64>>,
    max_refs: Option<usize>,
    rel_tol: f64,
    min_len: usize,
    min_pairs: u64,
    max_c: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let x = x.as_slice()?;
    series(x, 10, "correlation_dimension")?;
    if !(1..=c::MAX_EMBEDDING).contains(&m) || tau == 0 {
        return Err(AnalysisError::new_err(format!(
            "m = {m}, tau = {tau}: need 1 ≤ m ≤ {} and tau ≥ 1",
            c::MAX_EMBEDDING
        )));
    }
    let vectors = x.len().saturating_sub((m - 1) * tau);
    if vectors <= 2 * theiler + 2 {
        return Err(AnalysisError::new_err(format!(
            "{} samples give {vectors} delay vectors at m = {m}, tau = {tau}: too few for a Theiler window of {theiler}",
            x.len()
        )));
    }
    if let Some(r) = &radii {
        if r.len() < 2
            || r.windows(2)
                .any(|w| !(w[0] > 0.0 && w[0] < w[1] && w[1].is_finite()))
        {
            return Err(AnalysisError::new_err(
                "radii: at least two, positive, finite and ascending",
            ));
        }
    }
    let p = c::D2Params {
        m,
        tau,
        theiler,
        radii,
        max_refs,
        rel_tol,
        min_len,
        min_pairs,
        max_c,
    };
    let cd = py.detach(|| c::correlation_dimension(x, &p));
    d2_dict(py, cd)
}

/// The 0–1 test for chaos (`chaos::zero_one_test`): `(K, K_c per frequency)`.
#[pyfunction]
#[pyo3(signature = (x, n_c=32, seed=1))]
fn zero_one_test<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    n_c: usize,
    seed: u64,
) -> PyResult<(f64, Bound<'py, numpy::PyArray1<f64>>)> {
    let x = x.as_slice()?;
    series(x, 30, "zero_one_test")?;
    let z = py.detach(|| c::zero_one_test(x, n_c, seed));
    Ok((z.k, z.per_c.into_pyarray(py)))
}

/// Mutual information (bits) between `x` and `x` lagged by 0 … `max_lag` samples.
#[pyfunction]
#[pyo3(signature = (x, max_lag=100, bins=16))]
fn mutual_information<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    max_lag: usize,
    bins: usize,
) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
    let x = x.as_slice()?;
    series(x, max_lag + 2, "mutual_information")?;
    if bins < 2 {
        return Err(AnalysisError::new_err("bins: at least 2"));
    }
    Ok(c::mutual_information(x, max_lag, bins).into_pyarray(py))
}

/// `chaos::find_delay`: `(tau, first mutual-information minimum, 1/e autocorrelation lag)`.
#[pyfunction]
fn find_delay(x: PyReadonlyArray1<'_, f64>) -> PyResult<(usize, Option<usize>, Option<usize>)> {
    let x = x.as_slice()?;
    series(x, 100, "find_delay")?;
    let d = c::find_delay(x).map_err(AnalysisError::new_err)?;
    Ok((d.tau, d.mi_minimum, d.acf_lag))
}

/// Mean period in samples (`chaos::mean_period`).
#[pyfunction]
fn mean_period(x: PyReadonlyArray1<'_, f64>) -> PyResult<f64> {
    let x = x.as_slice()?;
    series(x, 4, "mean_period")?;
    Ok(c::mean_period(x))
}

/// Cao's method (`chaos::cao`): `(d, E1, E2, m)`, m `None` when E1 does not settle.
#[pyfunction]
#[pyo3(signature = (x, tau=1, d_max=10, theiler=0, tol=0.05))]
#[allow(clippy::type_complexity)]
fn cao<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    tau: usize,
    d_max: usize,
    theiler: usize,
    tol: f64,
) -> PyResult<(
    Vec<usize>,
    Bound<'py, numpy::PyArray1<f64>>,
    Bound<'py, numpy::PyArray1<f64>>,
    Option<usize>,
)> {
    let x = x.as_slice()?;
    series(x, 100, "cao")?;
    if tau == 0 || d_max == 0 || d_max > c::MAX_EMBEDDING {
        return Err(AnalysisError::new_err(format!(
            "tau = {tau}, d_max = {d_max}: need tau ≥ 1 and 1 ≤ d_max ≤ {}",
            c::MAX_EMBEDDING
        )));
    }
    if x.len() <= (d_max + 1) * tau + 2 * theiler + 10 {
        return Err(AnalysisError::new_err(format!(
            "{} samples: too few for d_max = {d_max}, tau = {tau}, Theiler window {theiler}",
            x.len()
        )));
    }
    let r = py.detach(|| c::cao(x, tau, d_max, theiler, tol));
    Ok((r.d, r.e1.into_pyarray(py), r.e2.into_pyarray(py), r.m))
}

/// Kaplan–Glass determinism against a shuffled surrogate: `(κ, κ surrogate, excess)`.
#[pyfunction]
#[pyo3(signature = (x, m=3, tau=1, boxes_per_dim=8, seed=1))]
fn kaplan_glass_test(
    py: Python<'_>,
    x: PyReadonlyArray1<'_, f64>,
    m: usize,
    tau: usize,
    boxes_per_dim: usize,
    seed: u64,
) -> PyResult<(f64, f64, f64)> {
    let x = x.as_slice()?;
    series(x, 100, "kaplan_glass_test")?;
    if !(1..=c::MAX_EMBEDDING).contains(&m) || tau == 0 || boxes_per_dim < 2 {
        return Err(AnalysisError::new_err(
            "need 1 ≤ m ≤ 30, tau ≥ 1 and boxes_per_dim ≥ 2",
        ));
    }
    let t = py.detach(|| c::kaplan_glass_test(x, m, tau, boxes_per_dim, seed));
    Ok((t.data.kappa, t.surrogate.kappa, t.excess))
}

/// Vibration severity I_c = a_rms^1.5 · t_d^0.5 (seed 002): `(a_rms, t_d, I_c)`.
#[pyfunction]
fn severity(a: PyReadonlyArray1<'_, f64>, dt: f64) -> PyResult<(f64, f64, f64)> {
    let a = a.as_slice()?;
    series(a, 1, "severity")?;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(AnalysisError::new_err(format!(
            "dt {dt}: must be finite and > 0"
        )));
    }
    let s = c::severity(a, dt);
    Ok((s.a_rms, s.t_d, s.i_c))
}
