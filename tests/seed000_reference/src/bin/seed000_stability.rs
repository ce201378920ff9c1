//! Stability map of the seed-000 tool + bit over (spindle speed, feed), from the characteristic
//! roots of the linearised system with the regenerative delay ([`seed000_reference::stability`]),
//! with co-simulation points that check it.
//!
//! usage: seed000_stability <scenario.toml> [--out DIR] [--set instance.variable=value]...
//!        [--speeds lo:hi:n (rad/s)] [--feeds lo:hi:n (m/h)] [--points | --only-points] [--n N]
//!        [--point w3:v3 (rad/s:m/h)]... [--stop T (40 s)] [--window W (10 s)]
//! Writes DIR/map.csv (w3 [rad/s], v3 [m/h], Re s, Im s, regime; default grid 1-32 rad/s x
//! 0.5-30 m/h) and, with --points, DIR/points.csv: co-simulations of the scenario at the
//! operating points, to T each, with the oscillation of the bit speed and feed over the last W
//! seconds, the regime that shows, and the map's verdict. scripts/seed000_stability.sh runs it
//! for the physical and the paper set and plots the maps.

use seed000_reference::stability::{measure, Linear};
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
    let mut speeds = (1.0, 32.0, 63);
    let mut feeds = (0.5, 30.0, 60);
    let mut only_points = false;
    let mut chosen: Vec<(f64, f64)> = Vec::new();
    let mut stop = 40.0;
    let mut window = 10.0;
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
            "--only-points" => {
                points = true;
                only_points = true
            }
            "--point" => {
                let a = args.next().ok_or("--point needs w3:v3 (rad/s:m/h)")?;
                let (w, v) = a.split_once(':').ok_or("--point needs w3:v3 (rad/s:m/h)")?;
                let num = |x: &str| x.parse::<f64>().map_err(|e| format!("--point {a}: {e}"));
                chosen.push((num(w)?, num(v)?));
                points = true;
            }
            "--stop" => {
                stop = args
                    .next()
                    .ok_or("--stop needs a value")?
                    .parse()
                    .map_err(|e| format!("--stop: {e}"))?
            }
            "--window" => {
                window = args
                    .next()
                    .ok_or("--window needs a value")?
                    .parse()
                    .map_err(|e| format!("--window: {e}"))?
            }
            "--speeds" => speeds = range(&args.next().ok_or("--speeds needs lo:hi:n")?)?,
            "--feeds" => feeds = range(&args.next().ok_or("--feeds needs lo:hi:n")?)?,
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
    if !only_points {
        let path = out.join("map.csv");
        let mut f = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        writeln!(f, "w3 [rad/s],v3 [m/h],re [1/s],im [rad/s],regime").map_err(|e| e.to_string())?;
        let grid = |(lo, hi, n): (f64, f64, usize)| -> Vec<f64> {
            (0..n)
                .map(|i| lo + (hi - lo) * i as f64 / (n.max(2) - 1) as f64)
                .collect()
        };
        let mut count = [0usize; 3];
        for &v in &grid(feeds) {
            for &w in &grid(speeds) {
                let lin = Linear::new(&setup.tool, &setup.bit, v / 3600.0, w);
                let (regime, s) = lin.regime(n_cheb);
                count[regime as usize] += 1;
                writeln!(f, "{w},{v},{},{},{}", s.re, s.im, regime.name())
                    .map_err(|e| e.to_string())?;
            }
        }
        println!(
            "map: {} stable cutting, {} torsional, {} axial chatter; wrote {}",
            count[0],
            count[1],
            count[2],
            path.display()
        );
    }
    if points {
        let path = out.join("points.csv");
        let mut f = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        writeln!(
            f,
            "w3 [rad/s],v3 [m/h],map regime,re [1/s],im [rad/s],std w1/w3,std v1/v3,min w1 [rad/s],co-simulation regime,w1 line [Hz],torsional share map,torsional share co-sim"
        )
        .map_err(|e| e.to_string())?;
        let mut agree = 0;
        let list: &[(f64, f64)] = if chosen.is_empty() { POINTS } else { &chosen };
        for &(w, v) in list {
            let lin = Linear::new(&setup.tool, &setup.bit, v / 3600.0, w);
            let (regime, s) = lin.regime(n_cheb);
            let m = measure(&scenario, &sets, (w, v / 3600.0), (stop, window), &out)?;
            let got = m.regime();
            agree += usize::from(got == regime);
            writeln!(
                f,
                "{w},{v},{},{},{},{},{},{},{},{},{},{}",
                regime.name(),
                s.re,
                s.im,
                m.w_osc,
                m.v_osc,
                m.w_min,
                got.name(),
                m.w_freq,
                lin.torsional_share(s),
                m.torsional_share
            )
            .map_err(|e| e.to_string())?;
            println!(
                "w3 {w:.3} rad/s, v3 {v} m/h: map {} (s = {:.3} {:+.3}i, {:.2} Hz); co-sim {} (std w1/w3 {:.2e}, std v1/v3 {:.2e}, min w1 {:.3} rad/s, line {:.2} Hz, torsional share {:.2} (map {:.2}))",
                regime.name(),
                s.re,
                s.im,
                s.im / std::f64::consts::TAU,
                got.name(),
                m.w_osc,
                m.v_osc,
                m.w_min,
                m.w_freq,
                m.torsional_share,
                lin.torsional_share(s)
            );
        }
        println!(
            "{agree} of {} points agree; wrote {}",
            list.len(),
            path.display()
        );
    }
    Ok(())
}

/// `lo:hi:n`.
fn range(s: &str) -> Result<(f64, f64, usize), String> {
    let p: Vec<&str> = s.split(':').collect();
    if p.len() != 3 {
        return Err(format!("{s}: expected lo:hi:n"));
    }
    let num = |x: &str| x.parse::<f64>().map_err(|e| format!("{s}: {e}"));
    let n: usize = p[2].parse().map_err(|e| format!("{s}: {e}"))?;
    if n < 2 {
        return Err(format!("{s}: n must be at least 2"));
    }
    Ok((num(p[0])?, num(p[1])?, n))
}

/// Default operating points (w3 rad/s, v3 m/h) for the co-simulation check (`--point`
/// replaces them): two of stable cutting and two torsional in the physical set's map.
pub const POINTS: &[(f64, f64)] = &[
    (20.0, 5.0),
    (32.0, 1.0),
    (std::f64::consts::TAU, 10.0),
    (8.0, 20.0),
];
