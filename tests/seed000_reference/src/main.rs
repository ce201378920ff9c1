//! `seed000_reference <scenario.toml> [--stop T] [--dt-out DT] [--rtol R] [--out FILE]
//! [--compare CSV]...`: the monolithic reference of a seed-000 scenario as a CSV with the
//! master's columns; each `--compare` CSV (a co-simulation result) gets its error printed.

use seed000_reference::{convergence, error, set_start, solve, Options, Setup, Table, KINEMATICS};
use std::path::PathBuf;

fn main() {
    if let Err(e) = run() {
        eprintln!("seed000_reference: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let mut args = std::env::args().skip(1);
    let mut scenario = None;
    let mut stop = None;
    let mut out = None;
    let mut compare = Vec::new();
    let mut sets = Vec::new();
    let mut steps: Vec<f64> = Vec::new();
    let mut opts = Options::default();
    while let Some(a) = args.next() {
        let mut value = |name: &str| args.next().ok_or(format!("{name} needs a value"));
        let num = |s: String| s.parse::<f64>().map_err(|e| format!("{s}: {e}"));
        match a.as_str() {
            "--stop" => stop = Some(num(value("--stop")?)?),
            "--dt-out" => opts.dt_out = num(value("--dt-out")?)?,
            "--rtol" => opts.rtol = num(value("--rtol")?)?,
            "--out" => out = Some(PathBuf::from(value("--out")?)),
            "--compare" => compare.push(PathBuf::from(value("--compare")?)),
            "--set" => {
                let v = value("--set")?;
                let (k, x) = v
                    .split_once('=')
                    .ok_or(format!("--set {v}: expected name=value"))?;
                sets.push((k.to_string(), num(x.to_string())?));
            }
            "--cosim" => {
                for s in value("--cosim")?.split(',') {
                    steps.push(num(s.to_string())?);
                }
            }
            _ if scenario.is_none() && !a.starts_with("--") => scenario = Some(PathBuf::from(a)),
            _ => return Err(format!("unexpected argument {a}")),
        }
    }
    let scenario = scenario.ok_or("usage: seed000_reference <scenario.toml> [--stop T] [--dt-out DT] [--rtol R] [--out FILE] [--compare CSV]...")?;
    let mut plan = drillcosim::scenario::load(&scenario)?;
    for (k, x) in &sets {
        set_start(&mut plan, k, *x)?;
    }
    let setup = Setup::from_plan(&plan)?;
    let stop = stop.unwrap_or(setup.stop);
    let t = std::time::Instant::now();
    let table = solve(&setup, &opts, stop)?;
    let out = out.unwrap_or_else(|| PathBuf::from("results/seed000_reference.csv"));
    table.write_csv(&out)?;
    println!(
        "{}: reference to {stop} s, {} rows in {:.2} s -> {}",
        scenario.display(),
        table.times.len(),
        t.elapsed().as_secs_f64(),
        out.display()
    );
    for c in &compare {
        let test = Table::read_csv(c)?;
        println!(
            "{}: error {:.3e}",
            c.display(),
            error(&test, &table, &KINEMATICS)?
        );
    }
    if !steps.is_empty() {
        let dir = out.parent().unwrap_or(std::path::Path::new("."));
        let tag = scenario
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("cosim");
        println!("{:>10} {:>12} {:>7}   (error: max over t of |y - y_ref| / range(y_ref), y = x1, v1, phi1, w1)", "h [s]", "error", "order");
        let t = std::time::Instant::now();
        for p in convergence(&mut plan, &table, &steps, stop, opts.dt_out, dir, tag)? {
            let o = p
                .order
                .map(|o| format!("{o:7.3}"))
                .unwrap_or_else(|| "      -".into());
            println!("{:>10.3e} {:>12.4e} {o}", p.step, p.error);
        }
        println!("co-simulations in {:.2} s", t.elapsed().as_secs_f64());
    }
    Ok(())
}
