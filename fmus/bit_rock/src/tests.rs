//! Cross-module tests: the regenerative depth of cut through the profile memory.

use super::*;
use std::f64::consts::PI;

/// A prescribed bit motion: angle, angular speed, position, axial speed at time t.
type Motion = dyn Fn(f64) -> (f64, f64, f64, f64);

fn sample_of(m: &Motion, t: f64) -> Sample {
    let (phi, omega, x, v) = m(t);
    Sample {
        t,
        phi,
        x,
        omega,
        v,
    }
}

fn inputs_of(m: &Motion, t: f64) -> Inputs {
    let (phi1, omega, x1, v1) = m(t);
    Inputs {
        x1,
        v1,
        phi1,
        omega,
        ..Inputs::default()
    }
}

/// Record `m` from 0 to `t_end` at step `dt`.
fn record(p: &Params, m: &Motion, dt: f64, t_end: f64) -> ProfileMemory {
    let mut mem = ProfileMemory::new(p, sample_of(m, 0.0));
    let n = (t_end / dt).round() as usize;
    for i in 1..=n {
        mem.record(sample_of(m, i as f64 * dt));
    }
    mem
}

fn with_rule(rule: DepthRule) -> Params {
    Params {
        depth_rule: rule,
        ..Params::default()
    }
}

/// Constant feed v and speed ω: h = v·2π/(zω) once one pitch has turned, x1 − x1(0) before.
#[test]
fn regenerative_depth_for_constant_feed_and_speed() {
    let (v, w) = (1e-3, 10.0);
    let m = move |t: f64| (w * t, w, v * t, v);
    let h_exact = v * 2.0 * PI / (4.0 * w);
    for rule in [DepthRule::Latest, DepthRule::Deepest] {
        let p = with_rule(rule);
        let mem = record(&p, &m, 1e-3, 1.0);
        // Evaluate between grid points (t = 1.0 + 0.4 ms is not recorded yet).
        let t = 1.0004;
        let h = depth_of_cut(&p, t, &inputs_of(&m, t), &mem);
        // Hermite is exact on a straight line; rounding of x ~ 1e-3 m at t ~ 1: 1e-15 m.
        assert!((h - h_exact).abs() < 1e-15, "{rule:?}: {h} vs {h_exact}");
        // Before the first passage: the initial flat bottom.
        let early = record(&p, &m, 1e-3, 0.1);
        let h0 = depth_of_cut(&p, 0.1, &inputs_of(&m, 0.1), &early);
        assert!((h0 - v * 0.1).abs() < 1e-16, "{rule:?}: {h0}");
        // And the loads follow eqs 1–4 with that h.
        let o = outputs(&p, t, &[], &inputs_of(&m, t), &mem);
        assert!((o.p_cut - 4.0 * 0.05 * 0.6 * 50e6 * h_exact).abs() < 1e-9);
    }
    assert!((h_exact - 1.5708e-4).abs() < 1e-8);

    // The fixed-delay special case: h = v·t_delay, and x1 − x1(0) before t_delay.
    let p = Params {
        delay_source: DelaySource::FixedDelay,
        ..Params::default()
    };
    let mem = record(&p, &m, 1e-3, 1.0);
    let h = depth_of_cut(&p, 1.0004, &inputs_of(&m, 1.0004), &mem);
    assert!((h - v * p.t_delay).abs() < 1e-15, "{h}");
    let h0 = depth_of_cut(&p, 0.1, &inputs_of(&m, 0.1), &record(&p, &m, 1e-3, 0.1));
    assert!((h0 - v * 0.1).abs() < 1e-16);

    // External: h = x1 − x_delayed.
    let p = Params {
        delay_source: DelaySource::External,
        ..Params::default()
    };
    let u = Inputs {
        x1: 2e-3,
        x_delayed: 1.5e-3,
        ..Inputs::default()
    };
    let h = depth_of_cut(&p, 0.0, &u, &mem);
    assert!((h - 0.5e-3).abs() < 1e-18);
}

/// Non-uniform motion: the state-dependent lookup converges at 4th order (cubic Hermite
/// with stored velocities), and both rules agree while nothing back-rotates or bounces.
#[test]
fn hermite_lookup_is_fourth_order_and_rules_agree_forward() {
    let (w, a, beta) = (10.0, 0.5, 7.0); // φ = ωt + a sin βt, φ̇ = 10 + 3.5 cos βt > 0
    let (v, b, gamma) = (1e-3, 2e-4, 23.0); // x = vt + b sin γt, ẋ ≥ 1e-3 − 4.6e-3: not monotone
    let m = move |t: f64| {
        (
            w * t + a * (beta * t).sin(),
            w + a * beta * (beta * t).cos(),
            v * t + b * (gamma * t).sin(),
            v + b * gamma * (gamma * t).cos(),
        )
    };
    let t = 2.0;
    let pitch = PI / 2.0;
    // Exact τ with φ(τ) = φ(t) − pitch by bisection on the analytic, increasing φ.
    let target = m(t).0 - pitch;
    let (mut lo, mut hi) = (0.0, t);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if m(mid).0 < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let x_exact = m(0.5 * (lo + hi)).2;
    let p = Params::default();
    let err = |dt: f64| {
        let mem = record(&p, &m, dt, t);
        (mem.latest_x_at_angle(target) - x_exact).abs()
    };
    let (e1, e2) = (err(4e-2), err(2e-2));
    eprintln!("hermite lookup errors: dt = 0.04: {e1:e} m, dt = 0.02: {e2:e} m");
    // Halving dt divides a 4th-order error by 16; accept > 10 (the mixed φ/x error terms).
    // Linear interpolation would give only 4.
    assert!(e1 / e2 > 10.0, "errors {e1:e} {e2:e} ratio {}", e1 / e2);
    assert!(e2 < 1e-7, "{e2:e}");

    // x1 is not monotone here, so "deepest" may legitimately differ; with a monotone feed
    // (b small enough that ẋ > 0) the two rules must agree to rounding.
    let mono = move |t: f64| {
        let (phi, om, _, _) = m(t);
        (
            phi,
            om,
            v * t + 2e-5 * (gamma * t).sin(),
            v + 2e-5 * gamma * (gamma * t).cos(),
        )
    };
    let latest = with_rule(DepthRule::Latest);
    let deepest = with_rule(DepthRule::Deepest);
    let mem = record(&latest, &mono, 1e-3, t);
    let u = inputs_of(&mono, t);
    let hl = depth_of_cut(&latest, t, &u, &mem);
    let hd = depth_of_cut(&deepest, t, &u, &mem);
    assert!(hl > 0.0);
    assert!((hl - hd).abs() < 1e-15, "{hl} vs {hd}");
}

/// Forward at ω to t1, backward at −ω for tb, forward again; constant feed v throughout.
#[test]
fn back_rotation_latest_versus_deepest() {
    let (w, v, t1, tb) = (10.0, 1e-3, 1.0, 0.05);
    let m = move |t: f64| {
        let phi = if t <= t1 {
            w * t
        } else if t <= t1 + tb {
            w * t1 - w * (t - t1)
        } else {
            w * t1 - w * tb + w * (t - t1 - tb)
        };
        let om = if t > t1 && t <= t1 + tb { -w } else { w };
        (phi, om, v * t, v)
    };
    let dt = 1e-3; // the reversals at t1 and t1 + tb fall on samples
    let pitch = PI / 2.0;
    let latest = with_rule(DepthRule::Latest);
    let deepest = with_rule(DepthRule::Deepest);

    // (a) During the back-rotation, t = t1 + 0.03: θ = 10 − 0.3 = 9.7 rad.
    let t = t1 + 0.0304;
    let mem = record(&latest, &m, dt, t1 + 0.030);
    let u = inputs_of(&m, t);
    let theta = u.phi1;
    // Latest: θ − pitch was last crossed in the first forward run at τ = (θ − pitch)/ω.
    let h_latest = v * t - v * (theta - pitch) / w;
    // Deepest: the cutter's own forward pass at θ (τ = θ/ω) is deeper than θ − pitch.
    let h_deep = v * t - v * theta / w;
    let hl = depth_of_cut(&latest, t, &u, &mem);
    let hd = depth_of_cut(&deepest, t, &u, &mem);
    // Query segments are ≥ 4 samples away from the reversal, so Hermite is exact: 1e-15.
    assert!((hl - h_latest).abs() < 1e-15, "{hl} vs {h_latest}");
    assert!((hd - h_deep).abs() < 1e-15, "{hd} vs {h_deep}");
    // Going back over its own cut the cutter is only v·(t − τ) = 2v(t − t1) deeper, a thin
    // layer: 6.1e-5 m against 2.2e-4 m by the latest rule.
    assert!(hd < 0.3 * hl);

    // (b) Forward again, t = t1 + tb + 0.02: θ = 10 − 0.5 + 0.2 = 9.7 rad again.
    let t = t1 + tb + 0.0204;
    let mem = record(&latest, &m, dt, t1 + tb + 0.020);
    let u = inputs_of(&m, t);
    let theta = u.phi1;
    let hl = depth_of_cut(&latest, t, &u, &mem);
    let hd = depth_of_cut(&deepest, t, &u, &mem);
    assert!((hl - (v * t - v * (theta - pitch) / w)).abs() < 1e-15);
    // Deepest: the latest earlier pass at θ is the backward pass, τ_b = t1 + (w t1 − θ)/ω.
    let tau_b = t1 + (w * t1 - theta) / w;
    assert!(
        (hd - v * (t - tau_b)).abs() < 1e-15,
        "{hd} vs {}",
        v * (t - tau_b)
    );
    // Latest over-estimates the cut by about the whole back-rotation's worth of feed.
    assert!(hl > 5.0 * hd);
}

/// Bit bounce: the bit lifts and comes back within one pitch. Latest compares with the lifted
/// pass; deepest with the deepest rock ever cut at that angle, so the bit does not cut until
/// it is back below it.
#[test]
fn bounce_deepest_does_not_cut_air() {
    let w = 10.0;
    let pitch = PI / 2.0;
    let tp = pitch / w; // time for one pitch
                        // Drill 2 mm over the first pitch, lift fast to 0.2 mm in a quarter pitch, hover, then come
                        // back down at 1 mm per pitch from t = 2tp.
    let x = move |t: f64| {
        if t <= tp {
            2e-3 * t / tp
        } else if t <= 1.25 * tp {
            2e-3 - 1.8e-3 * (t - tp) / (0.25 * tp)
        } else if t <= 2.0 * tp {
            0.2e-3
        } else {
            0.2e-3 + 1e-3 * (t - 2.0 * tp) / tp
        }
    };
    let xv = move |t: f64| {
        if t <= tp {
            2e-3 / tp
        } else if t <= 1.25 * tp {
            -1.8e-3 / (0.25 * tp)
        } else if t <= 2.0 * tp {
            0.0
        } else {
            1e-3 / tp
        }
    };
    let m = move |t: f64| (w * t, w, x(t), xv(t));
    let dt = tp / 100.0; // kinks on samples
    let t = 2.0 * tp + 0.5 * tp + 0.3 * dt;
    let latest = with_rule(DepthRule::Latest);
    let deepest = with_rule(DepthRule::Deepest);
    let mem = record(&latest, &m, dt, 2.5 * tp);
    let u = inputs_of(&m, t);
    let x_now = x(t);
    // One pitch back (t − tp) the bit hovered at 0.2 mm: latest sees that lifted pass
    // (h = 0.7 − 0.2 = 0.5 mm). Kinks fall on samples and the crossings are ≥ 25 samples away
    // from them, so Hermite is exact up to rounding: 1e-12 m.
    let hl = depth_of_cut(&latest, t, &u, &mem);
    assert!((hl - (x_now - x(t - tp))).abs() < 1e-12, "{hl}");
    assert!(hl > 0.0);
    // Two pitches back the cut reached 1 mm: deepest finds the bit 0.3 mm above that rock.
    let hd = depth_of_cut(&deepest, t, &u, &mem);
    let surface = x(t - tp).max(x(t - 2.0 * tp));
    assert!((hd - (x_now - surface)).abs() < 1e-12, "{hd}");
    assert!(hd < 0.0);
    let o = outputs(&deepest, t, &[], &u, &mem);
    assert_eq!((o.wob, o.tob, o.h), (0.0, 0.0, 0.0));
}

#[test]
fn memory_stays_bounded() {
    // Forward drilling, 1e6 samples: kept angle ≥ pitch + back_reach = π, at ω dt = 0.01 rad
    // per sample that is ⌈π/0.01⌉ + 2 ≤ 317 samples.
    let p = Params::default();
    let (w, v, dt) = (10.0, 1e-3, 1e-3);
    let m = move |t: f64| (w * t, w, v * t, v);
    let mut mem = ProfileMemory::new(&p, sample_of(&m, 0.0));
    let mut peak = 0;
    for i in 1..=1_000_000 {
        mem.record(sample_of(&m, i as f64 * dt));
        peak = peak.max(mem.len());
    }
    assert!(peak <= 317, "peak {peak}");
    assert!(!mem.truncated());
    // Still exact after 1e6 samples (x ~ 1 m: rounding 1e-15·1 m per operation, 1e-12).
    let t = 1e3 + 4e-4;
    let h = depth_of_cut(&p, t, &inputs_of(&m, t), &mem);
    assert!((h - v * PI / 2.0 / w).abs() < 1e-12, "{h}");

    // A stuck bit (ω = 0) never covers a pitch: the cap bounds the memory, and the rock
    // ahead of the cutter (cut before sticking) is still found in the long-term surface.
    let p = Params {
        max_samples: 1000,
        ..Params::default()
    };
    let stick = move |t: f64| {
        if t < 1.0 {
            (w * t, w, v * t, v)
        } else {
            (w, 0.0, v, 0.0)
        }
    };
    let mut mem = ProfileMemory::new(&p, sample_of(&stick, 0.0));
    for i in 1..=1_000_000 {
        mem.record(sample_of(&stick, i as f64 * dt));
        assert!(mem.len() <= 1000);
    }
    assert!(mem.truncated());
    // The cutter sits at φ = 10 rad. Two cells ahead of it the rock was left one pitch ago,
    // at τ = (10 + 2c − π/2)/ω. The long-term surface is linear in φ between cell centres
    // (c = (π/2)/512), exact for this linear profile up to rounding: 1e-12 m.
    let c = PI / 2.0 / 512.0;
    let x_ref = mem.latest_x_at_angle(w + 2.0 * c - PI / 2.0);
    assert!(
        (x_ref - v * (w + 2.0 * c - PI / 2.0) / w).abs() < 1e-12,
        "{x_ref}"
    );
    // Right at the cutter the surface steps from this cutter's cut (x = v·1 s) to the previous
    // one's; the long-term surface smears the step over one cell: in between.
    let x_at = mem.latest_x_at_angle(w - PI / 2.0);
    assert!(
        x_at >= v * (w - PI / 2.0) / w - 1e-12 && x_at <= v + 1e-12,
        "{x_at}"
    );
}

#[test]
fn memory_round_trips_and_restores() {
    let p = Params {
        depth_rule: DepthRule::Deepest,
        ..Params::default()
    };
    let m = |t: f64| {
        let phi = 10.0 * t + 0.8 * (3.0 * t).sin();
        (phi, 10.0 + 2.4 * (3.0 * t).cos(), 1e-3 * t, 1e-3)
    };
    let dt = 1e-3;
    let mut mem = ProfileMemory::new(&p, sample_of(&m, 0.0));
    for i in 1..=700 {
        mem.record(sample_of(&m, i as f64 * dt));
    }
    let saved = mem.clone();
    assert_eq!(saved, mem);
    // Continue the original, then restore the saved copy and replay: identical results.
    for i in 701..=900 {
        mem.record(sample_of(&m, i as f64 * dt));
    }
    let t = 0.9004;
    let u = inputs_of(&m, t);
    let first = outputs(&p, t, &[], &u, &mem);
    let mut restored = saved.clone();
    for i in 701..=900 {
        restored.record(sample_of(&m, i as f64 * dt));
    }
    assert_eq!(restored, mem);
    assert_eq!(outputs(&p, t, &[], &u, &restored), first);
    // A rollback by recording an earlier time discards the newer samples; within the kept
    // history (here 10 ms back, the history spans ≥ π rad ≈ 0.3 s) it equals recording
    // straight to that time.
    let mut rolled = mem.clone();
    rolled.record(sample_of(&m, 0.89));
    let mut direct = ProfileMemory::new(&p, sample_of(&m, 0.0));
    for i in 1..=890 {
        direct.record(sample_of(&m, i as f64 * dt));
    }
    let t = 0.8904;
    let u = inputs_of(&m, t);
    assert_eq!(
        depth_of_cut(&p, t, &u, &rolled),
        depth_of_cut(&p, t, &u, &direct)
    );
}

#[test]
fn spanos_outputs_ignore_the_memory_and_model_has_no_states() {
    let p = Params::spanos();
    let mem = ProfileMemory::new(&p, Inputs::default().sample(0.0));
    let o = outputs(&p, 0.0, &[], &Inputs::default(), &mem);
    assert_eq!(o, spanos_loads(&p, &Inputs::default()));
    assert_eq!(n_states(&p), 0);
    assert!(initial_state(&p).is_empty());
}

/// Noisy inputs (NaN, infinities) never produce NaN outputs and never enter the history.
#[test]
fn no_nan_from_bad_inputs() {
    let p = Params::default();
    let mut mem = ProfileMemory::new(&p, Inputs::default().sample(0.0));
    mem.record(Sample {
        t: 1e-3,
        phi: f64::NAN,
        x: 0.0,
        omega: 0.0,
        v: 0.0,
    });
    assert_eq!(mem.len(), 1);
    let u = Inputs {
        x1: f64::NAN,
        ..Inputs::default()
    };
    let o = outputs(&p, 1e-3, &[], &u, &mem);
    assert!(o.wob.is_finite() && o.torque_bit.is_finite());
}

/// More than a pitch turned since the last record (a long step): the crossing lies in the
/// present segment, newest sample → current, and is found there (before that segment was
/// searched, the latest rule fell back on the initial flat bottom, h = x1 − x1(0) = 5e-4 m,
/// and the deepest rule on a passage three pitches back, h = 4.7e-4 m).
#[test]
fn crossing_in_the_unrecorded_present_segment() {
    let (v, w) = (1e-3, 10.0);
    let m = move |t: f64| (w * t, w, v * t, v);
    let h_exact = v * 2.0 * PI / (4.0 * w);
    for rule in [DepthRule::Latest, DepthRule::Deepest] {
        let p = with_rule(rule);
        let mem = record(&p, &m, 1e-3, 0.1);
        // t_n = 0.157 s: the target angle φ1(0.5) − π/2 was passed at t = 0.343 s > 0.1 s.
        let h = depth_of_cut(&p, 0.5, &inputs_of(&m, 0.5), &mem);
        // Hermite is exact on the straight line; rounding only.
        assert!((h - h_exact).abs() < 1e-15, "{rule:?}: {h} vs {h_exact}");
        // The recorded history alone answers differently (the fallbacks above).
        let old = match rule {
            DepthRule::Latest => mem.latest_x_at_angle(5.0 - PI / 2.0),
            DepthRule::Deepest => mem.deepest_surface(5.0),
        };
        let h_old = v * 0.5 - old;
        assert!((h_old - h_exact).abs() > 3e-4, "{rule:?}: {h_old}");
    }
}

/// The run index of the profile memory skips no crossing: on a stick-slip motion with
/// back-rotation, bounce and long stops, the indexed lookups equal a plain scan of every
/// segment bit for bit (the same cubic solves on the segments that hold the angle).
#[test]
fn indexed_lookup_equals_a_full_scan() {
    let p = Params::default();
    // φ1: mean 6 rad/s with a 1.5 Hz oscillation of amplitude 9 rad/s (reversals) and a
    // 0.37 Hz beat; x1: feed with a bounce of 0.3 mm at 19 Hz.
    let m = |t: f64| {
        let (a, b) = (std::f64::consts::TAU * 1.5, std::f64::consts::TAU * 0.37);
        let phi = 6.0 * t + 9.0 / a * (a * t).sin() + 2.0 / b * (b * t).sin();
        let om = 6.0 + 9.0 * (a * t).cos() + 2.0 * (b * t).cos();
        let c = std::f64::consts::TAU * 19.0;
        let x = 1e-3 * t + 3e-4 * (c * t).sin();
        let v = 1e-3 + 3e-4 * c * (c * t).cos();
        (phi, om, x, v)
    };
    let dt = 7e-4;
    let mut mem = ProfileMemory::new(&p, sample_of(&m, 0.0));
    let mut checked = 0;
    for i in 1..=6000 {
        let t = i as f64 * dt;
        mem.record(sample_of(&m, t));
        if i % 7 == 0 {
            let theta = m(t + 0.3 * dt).0;
            for probe in [theta, theta - 0.4, theta + 0.9, theta - 2.0] {
                let (deep, latest) = mem.brute_force(probe);
                assert_eq!(mem.deepest_surface(probe), deep, "t = {t}, θ = {probe}");
                assert_eq!(
                    mem.latest_x_at_angle(probe - std::f64::consts::FRAC_PI_2),
                    latest,
                    "t = {t}, θ = {probe}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 3000);
}
