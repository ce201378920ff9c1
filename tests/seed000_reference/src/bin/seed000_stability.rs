//! Stability map of the seed-000 tool + bit over (spindle speed, feed), from the characteristic
//! roots of the linearised system with the regenerative delay ([`seed000_reference::stability`]),
//! with co-simulation points that check it.
//!
//! usage: seed000_stability <scenario.toml> [--out DIR] [--set instance.variable=value]...
//!        [--points] [--n N]
//! Writes DIR/map.csv (w3 [rad/s], v3 [m/h], Re s, Im s, regime) and, with --points,
//! DIR/points.csv: co-simulations of the scenario at chosen operating points, 40 s each, with
//! the measured oscillation of the bit speed and feed over 30-40 s and the map's verdict.

use seed000_reference::stability::{measure, Linear, Regime};
use seed000_reference::{set_start, Setup};
use std::io::Write;
use std::path::PathBuf;

fn main() {
    if let Err(e) = run() {
        eprintln!("seed000_stability: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let mut args = std::env::args().skip(1);
    let mut scenario = None;
    let mut out = PathBuf::from("results/seed000_stability");
    let mut sets: Vec<(String, f64)> = Vec::new();
    let mut points = false;
    let mut n_cheb = 24;
    while let Some(a) = args.next() {
        match a.as_str() {
            "--out" => out = PathBuf::from(args.next().ok_or("--out needs a value")?),
            "--set" => {
                let kv = args.next().ok_or("--set needs instance.variable=value")?;
                let (k, v) = kv
                    .split_once('=')
                    .ok_or("--set needs instance.variable=value")?;
                sets.push((k.to_string(), v.parse().map_err(|e| format!("{kv}: {e}"))?));
            }
            "--points" => points = true,
            "--n" => {
                n_cheb = args
                    .next()
                    .ok_or("--n needs a value")?
                    .parse()
                    .map_err(|e| format!("--n: {e}"))?
            }
            s if scenario.is_none() => scenario = Some(PathBuf::from(s)),
            s => return Err(format!("unexpected argument {s}")),
        }
    }
    let scenario = scenario.ok_or(
        "usage: seed000_stability <scenario.toml> [--out DIR] [--set i.v=x]... [--points] [--n N]",
    )?;
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut plan = drillcosim::scenario::load(&scenario)?;
    for (k, v) in &sets {
        set_start(&mut plan, k, *v)?;
    }
    let setup = Setup::from_plan(&plan)?;
    let path = out.join("map.csv");
    let mut f = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    writeln!(f, "w3 [rad/s],v3 [m/h],re [1/s],im [rad/s],regime").map_err(|e| e.to_string())?;
    let speeds: Vec<f64> = (0..=60).map(|i| 2.0 + 0.5 * i as f64).collect();
    let feeds: Vec<f64> = (0..=40).map(|i| 0.5 + 0.5 * i as f64).collect();
    for &v in &feeds {
        for &w in &speeds {
            let lin = Linear::new(&setup.tool, &setup.bit, v / 3600.0, w);
            let (regime, s) = lin.regime(n_cheb);
            writeln!(f, "{w},{v},{},{},{}", s.re, s.im, regime.name())
                .map_err(|e| e.to_string())?;
        }
    }
    println!("wrote {}", path.display());
    if points {
        let path = out.join("points.csv");
        let mut f = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        writeln!(
            f,
            "w3 [rad/s],v3 [m/h],map regime,re [1/s],im [rad/s],std w1/w3,std v1/v3,min w1 [rad/s]"
        )
        .map_err(|e| e.to_string())?;
        for &(w, v) in POINTS {
            let lin = Linear::new(&setup.tool, &setup.bit, v / 3600.0, w);
            let (regime, s) = lin.regime(n_cheb);
            let m = measure(&scenario, &sets, w, v / 3600.0, 40.0, &out)?;
            writeln!(
                f,
                "{w},{v},{},{},{},{},{},{}",
                regime.name(),
                s.re,
                s.im,
                m.w_osc,
                m.v_osc,
                m.w_min
            )
            .map_err(|e| e.to_string())?;
            println!("w3 {w} rad/s, v3 {v} m/h: map {} (s = {s:.3}); co-sim std w1/w3 {:.3e}, std v1/v3 {:.3e}, min w1 {:.3}", regime.name(), m.w_osc, m.v_osc, m.w_min);
        }
        println!("wrote {}", path.display());
    }
    let _ = Regime::Stable;
    Ok(())
}

/// Operating points (w3 rad/s, v3 m/h) for the co-simulation check.
pub const POINTS: &[(f64, f64)] = &[
    (6.283185307179586, 10.0),
    (4.0, 6.0),
    (20.0, 5.0),
    (16.0, 2.0),
    (32.0, 16.0),
    (28.0, 12.0),
];
