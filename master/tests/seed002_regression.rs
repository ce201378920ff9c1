//! Seed 002 regression (issue #7): the largest Lyapunov exponent of the BHA speed of the
//! laboratory-scale chain + RSS pads + Spanos bit (`scenarios/seed002_lab.toml`) on a short
//! record, at the chaotic point dp = 20 MPa and at a periodic (sliding) point dp = 10 MPa.
//!
//! Reference (scripts/reproduce_seed002.sh, τ = 181, m = 8, the embedding our toolkit picks by
//! mutual information and Cao on this series): λ = 0.00883 /sample (0.883 /s) on 1000 s at
//! 100 Hz; on the 300-s windows 100–400, 400–700, 700–1000 s of the same record 0.00918,
//! 0.00807, 0.00716 /sample. The estimate on one 300-s window therefore scatters by about
//! ±12 % around the attractor's value: the tolerance below (0.0060 … 0.0120, i.e. the 1000-s
//! value ±32 %) allows for that scatter and no more; a change of the model or of the estimator
//! that moves λ beyond it changes the seed-002 result. The periodic point (sliding, pads
//! forcing at 3 per revolution) gives −0.0079 /sample on this window (0.0008 on 200–400 s): it
//! must stay below a third of the chaotic value. Needs dist/fmi2.

use drillcosim::scenario;
use drillcosim_analysis::chaos as c;
use std::path::PathBuf;

const STOP: f64 = 400.0;
const FROM: f64 = 100.0;
const TAU: usize = 181;
const M: usize = 8;

/// BHA speed samples (100 Hz) from FROM to STOP of seed002_lab.toml at pressure `dp`.
fn omega_series(dir: &std::path::Path, dp: f64) -> (Vec<f64>, f64) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let dist = root.join("dist/fmi2");
    assert!(
        dist.join("TorsionChain.fmu").is_file(),
        "{} missing: run scripts/build_fmus.sh",
        dist.display()
    );
    let text = std::fs::read_to_string(root.join("scenarios/seed002_lab.toml")).unwrap();
    let mut seen = [false; 4];
    let mut out = String::new();
    let mut skipping = false;
    for line in text.lines() {
        if skipping {
            skipping = !line.trim_end().ends_with(']');
            continue;
        }
        let key = line.split('=').next().unwrap().trim();
        let value = line
            .split_once('=')
            .map(|(_, v)| v.split('#').next().unwrap().trim().to_string());
        match key {
            "stop" => out.push_str(&format!("stop = {STOP}")),
            "dp" => {
                seen[0] = true;
                out.push_str(&format!("dp = {dp}"))
            }
            "every" => {
                seen[1] = value.as_deref() == Some("10");
                out.push_str(line)
            }
            "step" => {
                seen[2] = value.as_deref() == Some("1e-3");
                out.push_str(line)
            }
            "file" => out.push_str("file = \"seed002_short.csv\""),
            "variables" => {
                seen[3] = true;
                skipping = !line.trim_end().ends_with(']');
                out.push_str("variables = [\"chain.omega\"]");
            }
            _ => out.push_str(&line.replace("../dist/fmi2", &dist.display().to_string())),
        }
        out.push('\n');
    }
    assert!(
        seen.iter().all(|&s| s),
        "scenarios/seed002_lab.toml no longer has dp, every = 10, step = 1e-3 and variables: update this test"
    );
    let p = dir.join(format!("seed002_short_{dp}.toml"));
    std::fs::write(&p, out).unwrap();
    let plan = scenario::load(&p).unwrap();
    let csv = dir.join("seed002_short.csv");
    drillcosim::run(&plan, &csv, &mut |_| {}).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<(f64, f64)> = text
        .lines()
        .skip(1)
        .map(|l| {
            let mut it = l.split(',').map(|x| x.parse::<f64>().unwrap());
            (it.next().unwrap(), it.next().unwrap())
        })
        .collect();
    let dt = rows[1].0 - rows[0].0;
    assert!(
        (dt - 0.01).abs() < 1e-12,
        "expected 100 Hz output, got dt = {dt}"
    );
    let x: Vec<f64> = rows
        .iter()
        .filter(|(t, _)| *t >= FROM - 1e-9)
        .map(|r| r.1)
        .collect();
    (x, dt)
}

fn lle(x: &[f64], dt: f64) -> c::Lyapunov {
    // The CLI's choices (`drillcosim analyze chaos --tau 181 --m 8`): Theiler window τ·m,
    // divergence horizon 10 τ, automatic linear-region fit.
    c::largest_lyapunov(
        x,
        Some(dt),
        &c::LyapParams {
            m: M,
            tau: TAU,
            theiler: TAU * M,
            traj_len: 10 * TAU,
            ..Default::default()
        },
    )
}

#[test]
fn seed002_lab_lyapunov_exponent() {
    let dir = tempfile::tempdir().unwrap();
    let (x, dt) = omega_series(dir.path(), 20.0e6);
    assert_eq!(x.len(), 30_001);
    let chaotic = lle(&x, dt);
    println!(
        "dp = 20 MPa: λ = {:.6} /sample, {:.4} /s (fit over steps {}–{})",
        chaotic.per_sample,
        chaotic.per_second.unwrap(),
        chaotic.fit.lo,
        chaotic.fit.hi
    );
    assert!(
        (0.0060..=0.0120).contains(&chaotic.per_sample),
        "seed-002 LLE at dp = 20 MPa moved: {} /sample (reference 0.00918 on this window, 0.00883 on 1000 s)",
        chaotic.per_sample
    );

    let (x, dt) = omega_series(dir.path(), 10.0e6);
    let periodic = lle(&x, dt);
    println!("dp = 10 MPa: λ = {:.6} /sample", periodic.per_sample);
    assert!(
        periodic.per_sample < chaotic.per_sample / 3.0,
        "sliding point dp = 10 MPa no longer far below the chaotic one: {} vs {}",
        periodic.per_sample,
        chaotic.per_sample
    );
}
