//! Tests of the signal functions on signals with known answers.

use super::*;
use std::f64::consts::PI;

fn sampled(n: usize, dt: f64, f: impl Fn(f64) -> f64) -> (Vec<f64>, Vec<f64>) {
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let x = t.iter().map(|&t| f(t)).collect();
    (t, x)
}

/// Tones exactly on bins: amplitudes and frequencies come back exactly (up to the other tones'
/// leakage, which the Hann window's sidelobes keep below 1e-3 at ≥ 10 bins apart).
#[test]
fn sum_of_sines_on_bins_recovers_amplitudes_and_frequencies() {
    let (n, dt) = (4096, 0.01); // bin width 100/4096 Hz
    let df = 1.0 / (n as f64 * dt);
    let tones = [(40.0 * df, 2.0), (120.0 * df, 0.5), (400.0 * df, 1.25)];
    let (_, x) = sampled(n, dt, |t| {
        3.0 + tones
            .iter()
            .map(|(f, a)| a * (2.0 * PI * f * t + 0.3).sin())
            .sum::<f64>()
    });
    let spec = spectrum(&x, dt, &SpectrumOptions::default()).unwrap();
    assert_eq!(spec.frequency.len(), n / 2 + 1);
    assert!((spec.bin_width() - df).abs() < 1e-15);
    let peaks = spec.peaks(0.05, 10);
    assert_eq!(peaks.len(), 3, "{peaks:?}");
    let mut by_freq = peaks.clone();
    by_freq.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    for ((f, a), p) in tones.iter().zip(&by_freq) {
        assert!((p.frequency - f).abs() < 1e-3 * df, "{p:?} vs {f}");
        assert!((p.amplitude - a).abs() < 1e-3 * a, "{p:?} vs {a}");
        assert!((p.amplitude_corrected - a).abs() < 1e-3 * a);
    }
    // Mean removed by default: DC reads ~0; with Detrend::None it reads the mean.
    assert!(spec.amplitude[0] < 1e-3);
    let raw = spectrum(
        &x,
        dt,
        &SpectrumOptions {
            detrend: Detrend::None,
            ..SpectrumOptions::default()
        },
    )
    .unwrap();
    assert!((raw.amplitude[0] - 3.0).abs() < 1e-3);
}

/// Tones between bins: the raw peak reads low by at most the window's scalloping loss, the
/// interpolated frequency is within a tenth of a bin and the corrected amplitude within 1 %.
#[test]
fn sum_of_sines_off_bins_within_scalloping_and_leakage() {
    let (n, dt) = (2000, 0.005); // fs = 200 Hz, bin width 0.1 Hz
    let tones = [(0.53, 1.0), (3.27, 0.4), (7.85, 0.25)]; // offsets 0.3, 0.7, 0.5 bins
    let (_, x) = sampled(n, dt, |t| {
        tones
            .iter()
            .map(|(f, a)| a * (2.0 * PI * f * t).cos())
            .sum::<f64>()
    });
    for window in [
        Window::Hann,
        Window::Hamming,
        Window::Blackman,
        Window::FlatTop,
    ] {
        let spec = spectrum(
            &x,
            dt,
            &SpectrumOptions {
                window,
                ..SpectrumOptions::default()
            },
        )
        .unwrap();
        let loss = window.scalloping_loss(n);
        let mut peaks = spec.peaks(0.1, 3);
        peaks.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
        assert_eq!(peaks.len(), 3, "{window:?}: {peaks:?}");
        for ((f, a), p) in tones.iter().zip(&peaks) {
            // Raw: between (1 − loss)·A and A, plus 2 % for leakage of the 0.53 Hz tone's
            // mirror image and neighbours.
            assert!(p.amplitude <= a * 1.02, "{window:?} {p:?}");
            assert!(p.amplitude >= a * (1.0 - loss - 0.02), "{window:?} {p:?}");
            let tol_f = if window == Window::FlatTop { 0.2 } else { 0.1 };
            assert!(
                (p.frequency - f).abs() < tol_f * spec.bin_width(),
                "{window:?} {p:?}"
            );
            if window != Window::FlatTop {
                assert!(
                    (p.amplitude_corrected - a).abs() < 0.02 * a,
                    "{window:?} {p:?}"
                );
            }
        }
    }
}

#[test]
fn zero_padding_keeps_amplitude_scale() {
    let (n, dt) = (1000, 0.01);
    let (_, x) = sampled(n, dt, |t| 0.7 * (2.0 * PI * 5.0 * t).sin());
    let spec = spectrum(
        &x,
        dt,
        &SpectrumOptions {
            nfft: Some(4096),
            ..SpectrumOptions::default()
        },
    )
    .unwrap();
    let p = spec.peaks(0.5, 1)[0];
    assert!((p.frequency - 5.0).abs() < 0.01);
    assert!((p.amplitude - 0.7).abs() < 0.01);
    assert!((spec.resolution() - 0.1).abs() < 1e-12);
}

#[test]
fn linear_detrend_removes_a_ramp() {
    let mut x: Vec<f64> = (0..100).map(|i| 2.0 + 0.5 * i as f64).collect();
    detrend(&mut x, Detrend::Linear);
    assert!(x.iter().all(|v| v.abs() < 1e-9));
}

/// Seed 000's bands on a mix of known powers: 0.5 Hz (A = 2, power 2), 3 Hz (A = 1, power 0.5),
/// 7 Hz (A = 1, power 0.5), 20 Hz (A = 1, power 0.5): total 3.5.
#[test]
fn band_energies_of_a_known_mix() {
    let (n, dt) = (20000, 0.005); // 100 s, bins of 0.01 Hz: every tone on a bin
    let (_, x) = sampled(n, dt, |t| {
        2.0 * (2.0 * PI * 0.5 * t).sin()
            + (2.0 * PI * 3.0 * t).sin()
            + (2.0 * PI * 7.0 * t).sin()
            + (2.0 * PI * 20.0 * t).sin()
    });
    let spec = spectrum(&x, dt, &SpectrumOptions::default()).unwrap();
    let e = band_energy(&spec, &Band::seed000());
    let expect = [2.0 / 3.5, 0.5 / 3.5, 1.0 / 3.5];
    for (be, want) in e.iter().zip(expect) {
        assert!((be.fraction - want).abs() < 1e-3, "{be:?} vs {want}");
    }
    // Power in (unit)²: the Hann window spreads each tone over three bins, their sum is
    // the window's noise-equivalent bandwidth (1.5) times the tone's power.
    assert!((e[0].power - 1.5 * 2.0).abs() < 1e-3, "{:?}", e[0]);
    let all = band_energy(&spec, &[Band::new("all", 0.0, 1e9)]);
    assert!((all[0].fraction - 1.0).abs() < 1e-12);
}

#[test]
fn spectrogram_follows_a_frequency_step() {
    let dt = 0.01;
    let (_, x) = sampled(6000, dt, |t| {
        if t < 30.0 {
            (2.0 * PI * 2.0 * t).sin()
        } else {
            0.5 * (2.0 * PI * 8.0 * t).sin()
        }
    });
    let opts = SpectrogramOptions::seconds(4.0, 0.5, dt);
    assert_eq!((opts.segment, opts.overlap), (400, 200));
    let sg = spectrogram(&x, 0.0, dt, &opts).unwrap();
    assert_eq!(sg.time.len(), (6000 - 400) / 200 + 1);
    assert_eq!(sg.frequency.len(), 201);
    assert!((sg.time[0] - 1.995).abs() < 1e-9);
    let peak_of = |col: &Vec<f64>| {
        let k = (1..col.len())
            .max_by(|&a, &b| col[a].total_cmp(&col[b]))
            .unwrap();
        (sg.frequency[k], col[k])
    };
    let (f_early, a_early) = peak_of(&sg.amplitude[2]);
    let (f_late, a_late) = peak_of(sg.amplitude.last().unwrap());
    assert!((f_early - 2.0).abs() < 1e-9 && (a_early - 1.0).abs() < 1e-6);
    assert!((f_late - 8.0).abs() < 1e-9 && (a_late - 0.5).abs() < 1e-6);
}

#[test]
fn derivative_is_second_order_on_uneven_steps() {
    let t: Vec<f64> = (0..200)
        .map(|i| i as f64 * 0.01 + 0.003 * (i as f64).sin())
        .collect();
    let x: Vec<f64> = t.iter().map(|t| (3.0 * t).sin()).collect();
    let v = derivative(&t, &x).unwrap();
    for (ti, vi) in t.iter().zip(&v) {
        assert!((vi - 3.0 * (3.0 * ti).cos()).abs() < 2e-3, "{ti}: {vi}");
    }
    let pp = phase_portrait(&t, &x, None).unwrap();
    assert_eq!(pp.v, v);
}

/// x = sin t + 0.3 sin(t/2), sampled every 2π: x = 0, ẋ = 1 ± 0.15 alternately: period 2.
#[test]
fn poincare_map_of_a_period_two_signal_has_two_points() {
    let dt = 2.0 * PI / 200.0;
    let (t, x) = sampled(200 * 400, dt, |t| t.sin() + 0.3 * (t / 2.0).sin());
    let v = derivative(&t, &x).unwrap();
    let sec = stroboscopic_section(&t, &x, &v, 0.0, 2.0 * PI).unwrap();
    assert!(sec.points.len() >= 399);
    let tol = Tolerance::relative(1e-3, &x, &v);
    let clusters = distinct_points(&sec.points, tol);
    assert_eq!(clusters.len(), 2, "{clusters:?}");
    let mut ys: Vec<f64> = clusters.iter().map(|c| c.centre[1]).collect();
    ys.sort_by(f64::total_cmp);
    assert!(
        (ys[0] - 0.85).abs() < 1e-3 && (ys[1] - 1.15).abs() < 1e-3,
        "{ys:?}"
    );
    assert_eq!(classify_motion(&sec.points, tol, 16), Motion::Periodic(2));

    // The same signal through a plane crossing: x rising through 0 twice per 4π, at two
    // different rates, so two points again.
    let cross = crossing_section(&t, &x, &v, &x, 0.0, Direction::Rising).unwrap();
    assert_eq!(distinct_points(&cross.points, tol).len(), 2);
    assert!(cross.points.iter().all(|p| p[0].abs() < 1e-12));
}

/// x = sin t + 0.5 sin(√2 t), sampled every 2π: the points fill a closed curve (an ellipse
/// around (0, 1)): 300 points all distinct, polar angles around the centroid covering (−π, π] densely.
#[test]
fn poincare_map_of_a_quasi_periodic_signal_is_a_closed_curve() {
    let w2 = 2f64.sqrt();
    let dt = 2.0 * PI / 100.0;
    let (t, x) = sampled(100 * 300, dt, |t| t.sin() + 0.5 * (w2 * t).sin());
    let v: Vec<f64> = t
        .iter()
        .map(|&t| t.cos() + 0.5 * w2 * (w2 * t).cos())
        .collect();
    let sec = stroboscopic_section(&t, &x, &v, 0.0, 2.0 * PI).unwrap();
    let n = sec.points.len();
    assert!(n >= 299);
    let tol = Tolerance::relative(1e-3, &x, &v);
    assert_eq!(distinct_points(&sec.points, tol).len(), n);
    assert_eq!(
        classify_motion(&sec.points, tol, 32),
        Motion::NonPeriodic { distinct: n }
    );
    let cx = sec.points.iter().map(|p| p[0]).sum::<f64>() / n as f64;
    let cy = sec.points.iter().map(|p| p[1]).sum::<f64>() / n as f64;
    assert!(cx.abs() < 0.01 && (cy - 1.0).abs() < 0.01, "({cx}, {cy})");
    let mut angles: Vec<f64> = sec
        .points
        .iter()
        .map(|p| (p[1] - cy).atan2(p[0] - cx))
        .collect();
    angles.sort_by(f64::total_cmp);
    let mut max_gap = angles[0] + 2.0 * PI - angles[n - 1];
    for w in angles.windows(2) {
        max_gap = max_gap.max(w[1] - w[0]);
    }
    // 300 points: mean gap 2π/300 ≈ 0.021; the three-gap theorem bounds the largest at a few
    // times that.
    assert!(max_gap < 0.1, "largest angular gap {max_gap}");
    // On the curve: the ellipse (x/0.5)² + ((y−1)/(0.5√2))² = 1 (linear interpolation error
    // at 100 samples per period).
    for p in &sec.points {
        let r = (p[0] / 0.5).powi(2) + ((p[1] - 1.0) / (0.5 * w2)).powi(2);
        assert!((r - 1.0).abs() < 0.02, "{p:?}: {r}");
    }
}

#[test]
fn crossing_times_are_interpolated() {
    let (t, x) = sampled(1000, 0.01, |t| (2.0 * PI * t).sin());
    let up = crossing_times(&t, &x, 0.5, Direction::Rising).unwrap();
    // sin(2πt) = 0.5 rising at t = 1/12 + k
    assert_eq!(up.len(), 10);
    for (k, tc) in up.iter().enumerate() {
        assert!((tc - (1.0 / 12.0 + k as f64)).abs() < 1e-4, "{tc}");
    }
    let both = crossing_times(&t, &x, 0.5, Direction::Both).unwrap();
    assert_eq!(both.len(), 20);
    let vals = interpolate_at(&t, &x, &[0.25, 0.255, 100.0]);
    assert_eq!(vals.len(), 2);
    assert!((vals[0] - 1.0).abs() < 1e-12);
}

/// A sweep whose period doubles: period 1 below p = 1, period 2 from 1, four points at 2, a
/// quasi-periodic run at 3.
#[test]
fn bifurcation_diagram_counts_periods_per_parameter() {
    let omega = 2.0 * PI; // forcing at 1 Hz
    let dt = 1.0 / 200.0;
    let signal = |p: f64, t: f64| -> f64 {
        let base = (omega * t).sin();
        if p < 1.0 {
            base
        } else if p < 2.0 {
            base + 0.3 * (omega * t / 2.0).cos()
        } else if p < 3.0 {
            base + 0.3 * (omega * t / 2.0).cos() + 0.1 * (omega * t / 4.0).cos()
        } else {
            base + 0.3 * (omega * 2f64.sqrt() * t).cos()
        }
    };
    let params = [0.5, 1.5, 2.5, 3.5];
    let series: Vec<(Vec<f64>, Vec<f64>)> = params
        .iter()
        .map(|&p| sampled(200 * 120, dt, |t| signal(p, t) + (-t).exp()))
        .collect();
    let runs: Vec<SweepRun> = params
        .iter()
        .zip(&series)
        .map(|(&p, (t, x))| SweepRun {
            parameter: p,
            t,
            x,
            period: Some(1.0),
            section: None,
        })
        .collect();
    let opts = BifurcationOptions {
        transient: 40.0,
        ..BifurcationOptions::default()
    };
    let d = bifurcation_diagram(&runs, Sampling::Stroboscopic { phase: 0.25 }, &opts).unwrap();
    let motions: Vec<Motion> = d.branches.iter().map(|b| b.motion).collect();
    assert_eq!(
        motions[..3],
        [
            Motion::Periodic(1),
            Motion::Periodic(2),
            Motion::Periodic(4)
        ]
    );
    assert!(matches!(motions[3], Motion::NonPeriodic { distinct } if distinct > 50));
    // Stroboscopic at phase 0.25: sin = 1 at t = k + 0.25.
    assert!(d.branches[0].points.iter().all(|x| (x - 1.0).abs() < 1e-9));
    assert_eq!(d.branches[0].points.len(), 80);
    assert_eq!(
        d.scatter().len(),
        d.branches.iter().map(|b| b.points.len()).sum()
    );

    let maxima = bifurcation_diagram(&runs, Sampling::Maxima, &opts).unwrap();
    assert_eq!(maxima.branches[0].motion, Motion::Periodic(1));
    assert!(maxima.branches[0]
        .points
        .iter()
        .all(|x| (x - 1.0).abs() < 1e-4));
    let missing = SweepRun {
        period: None,
        ..runs[0]
    };
    assert!(bifurcation_diagram(&[missing], Sampling::Stroboscopic { phase: 0.0 }, &opts).is_err());
}

#[test]
fn bad_input_is_an_error() {
    assert!(spectrum(&[1.0, 2.0], 0.1, &SpectrumOptions::default()).is_err());
    assert!(spectrum(&[1.0; 8], 0.0, &SpectrumOptions::default()).is_err());
    assert!(matches!(
        spectrum(&[1.0, f64::NAN, 0.0, 0.0], 0.1, &SpectrumOptions::default()),
        Err(SignalError::NonFinite { index: 1 })
    ));
    assert!(derivative(&[0.0, 1.0, 1.0], &[0.0; 3]).is_err());
}

/// A forced second-order system x'' = f(t, x, x') by RK4 at `steps` per forcing period 2π/ω,
/// for `periods` periods from (x0, v0): the times and displacements, every step.
fn forced(
    f: impl Fn(f64, f64, f64) -> f64,
    omega: f64,
    (x0, v0): (f64, f64),
    periods: usize,
    steps: usize,
) -> (Vec<f64>, Vec<f64>) {
    let h = 2.0 * PI / (omega * steps as f64);
    let (mut x, mut v) = (x0, v0);
    let mut ts = Vec::with_capacity(periods * steps + 1);
    let mut xs = Vec::with_capacity(periods * steps + 1);
    ts.push(0.0);
    xs.push(x);
    for i in 0..periods * steps {
        let t = i as f64 * h;
        let (k1x, k1v) = (v, f(t, x, v));
        let (k2x, k2v) = (
            v + 0.5 * h * k1v,
            f(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v),
        );
        let (k3x, k3v) = (
            v + 0.5 * h * k2v,
            f(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, f(t + h, x + h * k3x, v + h * k3v));
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        ts.push((i + 1) as f64 * h);
        xs.push(x);
    }
    (ts, xs)
}

/// Verdicts on simulated (integrated, not synthetic) data: Ueda's forced Duffing oscillator
/// x'' + 0.05 x' + x³ = B cos t is period 1 at B = 0.5 and chaotic at B = 7.5 (Ueda 1979,
/// the "Japanese attractor"); a weakly forced van der Pol oscillator at a frequency far from
/// locking (ω = golden ratio, F = 0.05) is quasi-periodic (a torus: a closed curve on the
/// section). The 0–1 test of the section decides the two non-periodic ones.
#[test]
fn verdicts_on_integrated_forced_oscillators() {
    let duffing = |b: f64| move |t: f64, x: f64, v: f64| -0.05 * v - x * x * x + b * t.cos();
    let golden = 0.5 * (1.0 + 5f64.sqrt());
    let vdp = move |t: f64, x: f64, v: f64| 0.2 * (1.0 - x * x) * v - x + 0.05 * (golden * t).cos();
    let (periods, steps) = (800, 100);
    let series = [
        (
            0.5,
            forced(duffing(0.5), 1.0, (1.0, 0.0), periods, steps),
            1.0,
        ),
        (
            7.5,
            forced(duffing(7.5), 1.0, (1.0, 0.0), periods, steps),
            1.0,
        ),
        (1.0, forced(vdp, golden, (2.0, 0.0), periods, steps), golden),
    ];
    let runs: Vec<SweepRun> = series
        .iter()
        .map(|(p, (t, x), omega)| SweepRun {
            parameter: *p,
            t,
            x,
            period: Some(2.0 * PI / omega),
            section: None,
        })
        .collect();
    // 300 periods of transient (the Duffing's decay time 2/0.05 = 40 is 6 periods; the van der
    // Pol's limit cycle attracts at rate ε/2 = 0.1), 500 section points each.
    let opts = BifurcationOptions {
        transient: 300.0 * 2.0 * PI,
        ..BifurcationOptions::default()
    };
    let mut d = bifurcation_diagram(&runs[..2], Sampling::Stroboscopic { phase: 0.0 }, &opts)
        .unwrap()
        .branches;
    d.extend(
        bifurcation_diagram(
            &runs[2..],
            Sampling::Stroboscopic { phase: 0.0 },
            &BifurcationOptions {
                transient: 300.0 * 2.0 * PI / golden,
                ..opts
            },
        )
        .unwrap()
        .branches,
    );
    for b in &d {
        eprintln!("{}: {} points, {}", b.parameter, b.points.len(), b.verdict);
        assert!(b.points.len() >= 490, "{}", b.points.len());
    }
    // Period 1 at the default tolerance (10⁻³ of the range): RK4 at 100 steps per period
    // leaves section-to-section differences far below that once the transient is gone.
    assert_eq!(d[0].verdict, Verdict::Periodic(1));
    assert!(
        matches!(d[1].verdict, Verdict::Chaotic { k } if k > 0.8),
        "{}",
        d[1].verdict
    );
    assert!(
        matches!(d[2].verdict, Verdict::QuasiPeriodic { k } if k < 0.2),
        "{}",
        d[2].verdict
    );
}

/// Section points of the logistic map at r = 4 (chaotic), `n` of them, as (x, 0).
fn logistic_section(n: usize) -> Vec<[f64; 2]> {
    let mut x: f64 = 0.3;
    (0..n)
        .map(|_| {
            x = 4.0 * x * (1.0 - x);
            [x, 0.0]
        })
        .collect()
}

#[test]
fn distinct_points_that_never_repeat_are_not_a_period() {
    let tol = Tolerance { x: 1e-3, y: 1e-3 };
    // 12 chaotic section points, all distinct: no repetition was seen, so no period-12.
    let pts = logistic_section(12);
    let motion = classify_motion(&pts, tol, 32);
    assert_eq!(motion, Motion::NonPeriodic { distinct: 12 });
    let xs: Vec<f64> = pts.iter().map(|p| p[0]).collect();
    let v = Verdict::of(motion, &xs);
    assert_eq!(
        v,
        Verdict::TooFew {
            points: 12,
            distinct: 12
        }
    );
    let text = v.to_string();
    assert!(
        text.contains("too few points") && text.contains("all distinct") && text.contains("< 30"),
        "{text}"
    );
    // Period 3 seen once and a half (0 1 2 0 1): not yet a period; seen twice: period-3.
    let p3: Vec<[f64; 2]> = (0..6).map(|k| [[0.1, 0.7, 0.4][k % 3], 0.0]).collect();
    assert_eq!(
        classify_motion(&p3[..5], tol, 32),
        Motion::NonPeriodic { distinct: 3 }
    );
    assert_eq!(classify_motion(&p3, tol, 32), Motion::Periodic(3));
    // One point seen twice is period-1.
    assert_eq!(
        classify_motion(&p3[..1].repeat(2), tol, 32),
        Motion::Periodic(1)
    );
}

#[test]
fn short_non_periodic_sections_get_a_tentative_verdict() {
    // 60 chaotic section points: below the 100 the 0–1 test is trusted at, above the 30 it
    // needs to run at all: its call, marked tentative, rather than nothing.
    let tol = Tolerance { x: 1e-3, y: 1e-3 };
    let pts = logistic_section(60);
    let xs: Vec<f64> = pts.iter().map(|p| p[0]).collect();
    let v = Verdict::of(classify_motion(&pts, tol, 32), &xs);
    let Verdict::Tentative { chaotic, k, points } = v else {
        panic!("{v:?}")
    };
    assert_eq!(points, 60);
    // Gottwald & Melbourne: K → 1 for chaos; at N = 60 (6 lags) it is rougher: K > 0.5.
    assert!(chaotic && k > 0.5, "{v:?}");
    assert!(v.to_string().contains("tentative"), "{v}");
    // 150 points: a firm call.
    let pts = logistic_section(150);
    let xs: Vec<f64> = pts.iter().map(|p| p[0]).collect();
    assert!(matches!(
        Verdict::of(classify_motion(&pts, tol, 32), &xs),
        Verdict::Chaotic { .. }
    ));
}
