//! `chaos`: a small command-line front end to `drillcosim_analysis::chaos`, used by the nolds
//! cross-check (`tests/python/test_chaos_vs_nolds.py`) and `scripts/bench_chaos.py`; the
//! `drillcosim analyze` command will wrap the library later.
//!
//! ```text
//! chaos lle --csv FILE --column NAME [--m 10] [--tau 1] [--theiler 0] [--traj-len 20]
//!           [--fit-range LO:HI | --fit-min-len 5 --fit-tol 0.1] [--dt S] [--max-refs N]
//!           [--subsample 1]   (align neighbours between samples: a sampled flow)
//! chaos d2  --csv FILE --column NAME [--m 4] [--tau 1] [--theiler 0] [--max-refs N|all]
//!           [--radii r1,r2,...] [--tol 0.1] [--min-len 8]
//! ```
//! Prints one JSON object on stdout (timings included). The column is matched by its exact
//! header or by the header's name before a " [unit]" suffix. Exit code 2 on bad input.

use drillcosim_analysis::chaos::{
    correlation_dimension, fit_over, largest_lyapunov, D2Params, LyapFit, LyapParams,
};
use std::collections::HashMap;
use std::fmt::Write;
use std::time::Instant;

fn fail(msg: &str) -> ! {
    eprintln!("chaos: {msg}");
    std::process::exit(2)
}

fn read_column(path: &str, column: &str) -> Vec<f64> {
    let mut rdr = csv::Reader::from_path(path).unwrap_or_else(|e| fail(&format!("{path}: {e}")));
    let headers = rdr
        .headers()
        .unwrap_or_else(|e| fail(&format!("{path}: {e}")))
        .clone();
    let idx = headers
        .iter()
        .position(|h| h.trim() == column || h.split(" [").next().map(str::trim) == Some(column))
        .unwrap_or_else(|| fail(&format!("{path}: no column {column:?}")));
    rdr.records()
        .enumerate()
        .map(|(line, r)| {
            let r = r.unwrap_or_else(|e| fail(&format!("{path}: {e}")));
            r.get(idx)
                .and_then(|v| v.trim().parse::<f64>().ok())
                .unwrap_or_else(|| fail(&format!("{path}:{}: not a number", line + 2)))
        })
        .collect()
}

fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        "null".into()
    }
}

fn arr(v: impl IntoIterator<Item = String>) -> String {
    format!("[{}]", v.into_iter().collect::<Vec<_>>().join(","))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cmd = args.first().map(String::as_str).unwrap_or("");
    let mut opts: HashMap<String, String> = HashMap::new();
    let mut it = args.iter().skip(1);
    while let Some(k) = it.next() {
        let key = k
            .strip_prefix("--")
            .unwrap_or_else(|| fail(&format!("unexpected argument {k:?}")));
        let v = it
            .next()
            .unwrap_or_else(|| fail(&format!("--{key} needs a value")));
        opts.insert(key.to_string(), v.clone());
    }
    let get = |k: &str| opts.get(k).map(String::as_str);
    let parse = |k: &str, d: usize| -> usize {
        get(k).map_or(d, |v| {
            v.parse()
                .unwrap_or_else(|_| fail(&format!("--{k}: bad integer {v:?}")))
        })
    };
    let parsef = |k: &str, d: f64| -> f64 {
        get(k).map_or(d, |v| {
            v.parse()
                .unwrap_or_else(|_| fail(&format!("--{k}: bad number {v:?}")))
        })
    };
    let refs = |d: Option<usize>| match get("max-refs") {
        None => d,
        Some("all") => None,
        Some(v) => Some(
            v.parse()
                .unwrap_or_else(|_| fail(&format!("--max-refs: bad value {v:?}"))),
        ),
    };
    if !matches!(cmd, "lle" | "d2") {
        fail("usage: chaos lle|d2 --csv FILE --column NAME [options] (see the source header)");
    }
    let csv = get("csv").unwrap_or_else(|| fail("--csv FILE is required"));
    let column = get("column").unwrap_or_else(|| fail("--column NAME is required"));
    let t0 = Instant::now();
    let x = read_column(csv, column);
    let read_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let mut out = String::new();
    match cmd {
        "lle" => {
            let fit = match get("fit-range") {
                Some(r) => {
                    let (a, b) = r
                        .split_once(':')
                        .and_then(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?)))
                        .unwrap_or_else(|| fail("--fit-range LO:HI"));
                    LyapFit::Range(a, b)
                }
                None => LyapFit::Auto {
                    min_len: parse("fit-min-len", 5),
                    rel_tol: parsef("fit-tol", 0.1),
                },
            };
            let p = LyapParams {
                m: parse("m", 10),
                tau: parse("tau", 1),
                theiler: parse("theiler", 0),
                traj_len: parse("traj-len", 20),
                max_refs: refs(None),
                fit,
                subsample: get("subsample").is_some_and(|v| v != "0"),
            };
            let dt = get("dt").map(|_| parsef("dt", 1.0));
            let l = largest_lyapunov(&x, dt, &p);
            let compute_s = t1.elapsed().as_secs_f64();
            write!(
                out,
                "{{\"n\":{},\"lle_per_sample\":{},\"lle_per_second\":{},\"fit_lo\":{},\"fit_hi\":{},\
                 \"intercept\":{},\"refs\":{},\"curve\":{},\"read_s\":{read_s},\"compute_s\":{compute_s}}}",
                x.len(),
                num(l.per_sample),
                l.per_second.map_or("null".into(), num),
                l.fit.lo,
                l.fit.hi,
                num(l.fit.intercept),
                l.refs,
                arr(l.curve.iter().map(|&v| num(v))),
            )
            .unwrap();
        }
        _ => {
            let radii = get("radii").map(|s| {
                s.split(',')
                    .map(|v| {
                        v.trim()
                            .parse()
                            .unwrap_or_else(|_| fail(&format!("--radii: bad number {v:?}")))
                    })
                    .collect::<Vec<f64>>()
            });
            let p = D2Params {
                m: parse("m", 4),
                tau: parse("tau", 1),
                theiler: parse("theiler", 0),
                radii,
                max_refs: refs(D2Params::default().max_refs),
                rel_tol: parsef("tol", 0.1),
                min_len: parse("min-len", 8),
                ..D2Params::default()
            };
            let d = correlation_dimension(&x, &p);
            let all = fit_over(&d, 0, d.radii.len() - 1);
            let compute_s = t1.elapsed().as_secs_f64();
            write!(
                out,
                "{{\"n\":{},\"d2\":{},\"scaling_lo\":{},\"scaling_hi\":{},\"d2_fit_all\":{},\
                 \"refs\":{},\"total_pairs\":{},\"radii\":{},\"pairs\":{},\"c\":{},\
                 \"local_slope\":{},\"read_s\":{read_s},\"compute_s\":{compute_s}}}",
                x.len(),
                d.d2.map_or("null".into(), num),
                d.scaling.map_or("null".into(), |f| f.lo.to_string()),
                d.scaling.map_or("null".into(), |f| f.hi.to_string()),
                all.map_or("null".into(), |f| num(f.slope)),
                d.refs,
                d.total_pairs,
                arr(d.radii.iter().map(|&v| num(v))),
                arr(d.pairs.iter().map(|v| v.to_string())),
                arr(d.c.iter().map(|&v| num(v))),
                arr(d.local_slope.iter().map(|&v| num(v))),
            )
            .unwrap();
        }
    }
    println!("{out}");
}
