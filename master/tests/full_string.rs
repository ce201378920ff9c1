//! The full string (`scenarios/full_string.toml`: TorsionChain + RssActuator + TwoMassTool +
//! BitRock, delay buffer + Morse cone) over a short horizon: the chain's angular momentum and
//! the whole string's energy balance against the torques and powers that cross its ports, the
//! master's constraint residual, and the tool's spindle following the chain's BHA. Needs
//! dist/fmi2.

use drillcosim::scenario;
use std::collections::HashMap;
use std::path::PathBuf;

const STEP: f64 = 2e-4;
const STOP: f64 = 2.0;
// Chain parameters of the scenario (read back from its text below, checked here).
const T_DRIVE: f64 = 634.0;
const C_BHA: f64 = 40.0;
const J_S: f64 = 30.0;
const J: f64 = 1.6771;
const J_B: f64 = 2.9842;

const RECORD: &[&str] = &[
    "chain.Omega",
    "chain.omega",
    "chain.omega_1",
    "chain.omega_2",
    "chain.omega_3",
    "chain.omega_4",
    "chain.phi_b",
    "chain.T_bit",
    "chain.T_Y",
    "chain.E_kin",
    "chain.E_pot",
    "chain.P_diss",
    "chain.P_in",
    "tool.phi3",
    "tool.v1",
    "tool.w1",
    "tool.F_top",
    "tool.v3",
    "tool.T_top",
    "tool.E_kin",
    "tool.E_pot",
    "tool.P_diss",
    "tool.g",
    "bit.F_bit",
    "bit.T_bit",
    "rss.T_Y",
];

/// The scenario file with a short horizon, every step recorded, absolute FMU paths.
fn short_scenario(dir: &std::path::Path) -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let dist = root.join("dist/fmi2");
    assert!(
        dist.join("TwoMassTool.fmu").is_file(),
        "{} missing: run scripts/build_fmus.sh",
        dist.display()
    );
    let text = std::fs::read_to_string(root.join("scenarios/full_string.toml")).unwrap();
    for (key, value) in [
        ("T_drive", T_DRIVE),
        ("c_bha", C_BHA),
        ("J_s", J_S),
        ("J", J),
        ("J_b", J_B),
        ("step", STEP),
    ] {
        assert!(
            text.lines().any(|l| {
                let l = l.split('#').next().unwrap();
                l.split_once('=').is_some_and(|(k, v)| {
                    k.trim() == key && v.trim().parse::<f64>().ok() == Some(value)
                })
            }),
            "scenarios/full_string.toml no longer has {key} = {value}: update this test"
        );
    }
    let mut out = String::new();
    let mut skipping = false;
    for line in text.lines() {
        if skipping {
            skipping = !line.trim_end().ends_with(']');
            continue;
        }
        let key = line.split('=').next().unwrap().trim();
        match key {
            "stop" => out.push_str(&format!("stop = {STOP}\n")),
            "every" => out.push_str("every = 1\n"),
            "file" => out.push_str("file = \"full_string_short.csv\"\n"),
            "variables" => {
                skipping = !line.trim_end().ends_with(']');
                let list: Vec<String> = RECORD.iter().map(|v| format!("\"{v}\"")).collect();
                out.push_str(&format!("variables = [{}]\n", list.join(", ")));
            }
            _ => out.push_str(&line.replace("../dist/fmi2", &dist.display().to_string())),
        }
        out.push('\n');
    }
    let p = dir.join("full_string_short.toml");
    std::fs::write(&p, out).unwrap();
    p
}

/// Trapezoidal integral of f(row) over the rows.
fn integral(t: &[f64], f: impl Fn(usize) -> f64) -> f64 {
    (1..t.len())
        .map(|i| 0.5 * (t[i] - t[i - 1]) * (f(i) + f(i - 1)))
        .sum()
}

#[test]
fn full_string_balances_and_couplings() {
    let dir = tempfile::tempdir().unwrap();
    let path = short_scenario(dir.path());
    let plan = scenario::load(&path).unwrap();
    let csv = dir.path().join("full_string_short.csv");
    let stats = drillcosim::run(&plan, &Default::default(), &csv, &mut |_| {})
        .unwrap()
        .stats;
    assert_eq!(stats.constraint_unconverged, 0, "{stats:?}");
    assert_eq!(stats.delay_truncated, 0, "{stats:?}");

    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.split(' ').next().unwrap().to_string())
        .collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let col: HashMap<&str, Vec<f64>> = header
        .iter()
        .enumerate()
        .map(|(k, h)| (h.as_str(), rows.iter().map(|r| r[k]).collect()))
        .collect();
    let c = |name: &str| &col[name];
    let t = c("time");
    let n = t.len();
    assert_eq!(n, (STOP / STEP).round() as usize + 1);

    // 1. The Morse cone: the master holds g to its tolerance (1e-10 m) at every step.
    let g_max = c("tool.g").iter().fold(0.0f64, |m, g| m.max(g.abs()));
    assert!(g_max <= 1e-10, "max |g| = {g_max:e} m");

    // 2. The spindle angle: the tool's phi3 input is the chain's BHA angle. Gauss–Seidel runs the
    //    tool first, so over [t_k, t_k+1] it gets phi_b(t_k) with the foh slope (zero at k = 0):
    //    at t_{k+1} it holds 2 phi_b(t_k) − phi_b(t_{k−1}) exactly, which is phi_b(t_{k+1}) to
    //    O(h² φ̈_b): measured 1.7e-6 rad after the first step (which lags by ω h = 1.3e-3 rad).
    let (phi3, phi_b, omega) = (c("tool.phi3"), c("chain.phi_b"), c("chain.omega"));
    for i in 1..n {
        let expected = if i == 1 {
            phi_b[0]
        } else {
            2.0 * phi_b[i - 1] - phi_b[i - 2]
        };
        assert!(
            (phi3[i] - expected).abs() <= 1e-12 * (1.0 + expected.abs()),
            "t = {}: tool.phi3 = {} but the chain's extrapolated phi_b = {expected}",
            t[i],
            phi3[i]
        );
    }
    let lag = (2..n).fold(0.0f64, |m, i| m.max((phi3[i] - phi_b[i]).abs()));
    eprintln!("spindle: max |tool.phi3 − chain.phi_b| = {lag:e} rad after the first step");
    assert!(lag <= 1e-4, "spindle angle off by {lag} rad");

    // 3. The chain's angular momentum (links are internal): ΔL = ∫ (T_drive − c_bha ω + T_Y +
    //    T_bit) dt (c_top = 0). With the torques the chain received (its inputs) this is the
    //    chain's own integration: measured 1.4e-7 relative. With the torques the RSS and the tool
    //    output (the coupling's other side) it differs by the coupling lag, first order in h
    //    (at 66 rpm: 2.3e-4 of ΔL at h = 2e-4 s, 1.1e-4 at 1e-4 s).
    let l = |i: usize| {
        J_S * c("chain.Omega")[i]
            + J * (1..=4)
                .map(|j| c(&format!("chain.omega_{j}"))[i])
                .sum::<f64>()
            + J_B * omega[i]
    };
    let dl = l(n - 1) - l(0);
    let received = integral(t, |i| {
        T_DRIVE - C_BHA * omega[i] + c("chain.T_Y")[i] + c("chain.T_bit")[i]
    });
    let sent = integral(t, |i| {
        T_DRIVE - C_BHA * omega[i] + c("rss.T_Y")[i] + c("tool.T_top")[i]
    });
    eprintln!(
        "angular momentum: ΔL = {dl} N m s, torque impulses {received} (inputs), {sent} (outputs)"
    );
    assert!(
        (dl - received).abs() <= 1e-5 * dl.abs(),
        "{dl} vs {received}"
    );
    // The lag error is h times the change of the exchanged torques, not a share of ΔL (the
    // string starts near its steady speed, so ΔL is small): bounded by 1e-4 of the drive's
    // impulse T_drive T (measured 1.6e-5 at h = 2e-4 s, 115 rpm).
    let impulse = T_DRIVE * (t[n - 1] - t[0]);
    assert!(
        (dl - sent).abs() <= 1e-4 * impulse,
        "{dl} vs {sent} (drive impulse {impulse})"
    );
    // The steady mean BHA speed: the drive torque balances the resisting torques (ground drag,
    // pads, tool) plus the spin-up, T_drive = mean(c_bha ω − T_Y − T_bit) + ΔL/T; near the
    // 12 rad/s the drive was set for (scenario header).
    let mean = |v: &[f64]| integral(t, |i| v[i]) / (t[n - 1] - t[0]);
    let resist = C_BHA * mean(omega) - mean(c("chain.T_Y")) - mean(c("chain.T_bit"));
    let spin_up = dl / (t[n - 1] - t[0]);
    assert!(
        (T_DRIVE - resist - spin_up).abs() <= 1e-5 * T_DRIVE,
        "T_drive {T_DRIVE} vs resisting {resist} + spin-up {spin_up}"
    );
    let w_mean = mean(omega);
    assert!(
        (11.0..13.0).contains(&w_mean),
        "mean BHA speed {w_mean} rad/s"
    );

    // 4. Energy of the whole string: d(E_chain + E_tool)/dt = T_drive Ω + T_Y ω (pads)
    //    + F_bit v1 + T_bit w1 (bit) − F_top v3 (the feed) − P_diss (chain + tool); the
    //    chain–tool torque T_top ω cancels between them (tool.w3 = chain.omega) and λ does no work
    //    on g = 0. The residual is the coupling's: first order in h, measured 1.46e-5 of the
    //    energy throughput at h = 2e-4 s (7.3e-6 at 1e-4 s). Bound 1e-4.
    let e = |i: usize| {
        c("chain.E_kin")[i] + c("chain.E_pot")[i] + c("tool.E_kin")[i] + c("tool.E_pot")[i]
    };
    let bit = |i: usize| c("bit.F_bit")[i] * c("tool.v1")[i] + c("bit.T_bit")[i] * c("tool.w1")[i];
    let net = |i: usize| {
        c("chain.P_in")[i] - c("chain.T_bit")[i] * omega[i] - c("chain.P_diss")[i] + bit(i)
            - c("tool.F_top")[i] * c("tool.v3")[i]
            - c("tool.P_diss")[i]
    };
    let throughput = integral(t, |i| {
        c("chain.P_in")[i].abs() + c("chain.P_diss")[i] + c("tool.P_diss")[i] + bit(i).abs()
    });
    let de = e(n - 1) - e(0);
    let worked = integral(t, net);
    let bit_work = integral(t, bit);
    eprintln!(
        "energy: ΔE = {de} J, ∫ net power = {worked} J, bit work {bit_work} J, throughput {throughput} J, residual {:e}",
        (de - worked) / throughput
    );
    assert!(bit_work < 0.0, "the rock takes energy: {bit_work}");
    assert!(
        (de - worked).abs() <= 1e-4 * throughput,
        "ΔE {de} vs {worked} (throughput {throughput})"
    );
}
