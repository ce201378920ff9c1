//! A short round of every fuzz target (CI). `PROPTEST_CASES=n` sets the round's size:
//! `scripts/fuzz.sh` runs long rounds. Each target must return, never panic, crash or hang.

use drillcosim_fuzz::*;
use fmi_conformance::{all_fmus, Loaded};
use fmu_runtime::abi::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

/// Cases per target: `PROPTEST_CASES`, else `default`.
fn runner(default: u32) -> TestRunner {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default);
    TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    })
}

fn run(default: u32, corpus: Vec<Vec<u8>>, edits: usize, target: impl Fn(&[u8])) {
    let mut r = runner(default);
    if let Err(e) = r.run(&mutant(corpus, edits), |bytes| {
        target(&bytes);
        Ok(())
    }) {
        panic!("{e}");
    }
}

#[test]
fn scenario_parser() {
    let dir = tempfile::tempdir().unwrap();
    // The unmutated corpus loads: the target reaches resolution, not only the TOML parser.
    for seed in scenario_corpus() {
        scenario(&seed, dir.path()).unwrap();
    }
    run(150, scenario_corpus(), 4, |b| {
        let _ = scenario(b, dir.path());
    });
}

#[test]
fn model_description_parser() {
    for seed in model_description_corpus() {
        model_description(&seed).unwrap();
    }
    run(2000, model_description_corpus(), 6, |b| {
        let _ = model_description(b);
    });
}

#[test]
fn fmu_unpacker() {
    let dir = tempfile::tempdir().unwrap();
    for seed in fmu_corpus() {
        fmu_archive(&seed, dir.path()).unwrap();
    }
    run(120, fmu_corpus(), 3, |b| {
        let _ = fmu_archive(b, dir.path());
    });
}

#[test]
fn loader_checks() {
    let dir = tempfile::tempdir().unwrap();
    for seed in shared_library_corpus() {
        shared_library(&seed, dir.path()).unwrap();
    }
    // Mutations aimed at the headers: they decide what the loader maps.
    let heads: Vec<Vec<u8>> = shared_library_corpus();
    run(300, heads, 3, |b| {
        let _ = shared_library(b, dir.path());
    });
}

/// A serialized state of `fmu` after 20 steps.
fn state_of(f: &Loaded) -> Vec<u8> {
    let i = f.instance(FMI2_CO_SIMULATION);
    assert_eq!(i.init(), FMI2_OK);
    i.run(0.0, f.step_size(), 20);
    unsafe {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!((f.api.get_fmu_state)(i.c, &mut s), FMI2_OK);
        let mut n = 0usize;
        assert_eq!((f.api.serialized_fmu_state_size)(i.c, s, &mut n), FMI2_OK);
        let mut buf = vec![0 as fmi2Byte; n];
        assert_eq!(
            (f.api.serialize_fmu_state)(i.c, s, buf.as_mut_ptr(), n),
            FMI2_OK
        );
        (f.api.free_fmu_state)(i.c, &mut s);
        buf.iter().map(|&b| b as u8).collect()
    }
}

/// Deserialises `bytes` into a running instance of `f`; if accepted, restores it and steps.
fn load_state(f: &Loaded, bytes: &[u8]) -> bool {
    let i = f.instance(FMI2_CO_SIMULATION);
    assert_eq!(i.init(), FMI2_OK);
    unsafe {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let ok = (f.api.deserialize_fmu_state)(
            i.c,
            bytes.as_ptr() as *const fmi2Byte,
            bytes.len(),
            &mut s,
        ) == FMI2_OK;
        if ok {
            assert_eq!(
                (f.api.set_fmu_state)(i.c, s),
                FMI2_OK,
                "{}: an accepted state",
                f.name
            );
            let mut t = [0.0];
            (f.api.get_real)(i.c, [0u32].as_ptr(), 1, t.as_mut_ptr());
            let _ = i.step(t[0], f.step_size());
        }
        if !s.is_null() {
            (f.api.free_fmu_state)(i.c, &mut s);
        }
        ok
    }
}

#[test]
fn fmu_state_deserialiser() {
    let fmus = all_fmus();
    for f in &fmus {
        assert!(load_state(f, &state_of(f)), "{}: its own state", f.name);
    }
    let cases: Vec<(usize, Vec<u8>)> = fmus
        .iter()
        .enumerate()
        .map(|(k, f)| (k, state_of(f)))
        .collect();
    let mut r = runner(100);
    let strategy = (0..fmus.len()).prop_flat_map(|k| {
        let seed = cases[k].1.clone();
        (Just(k), mutant(vec![seed], 4))
    });
    if let Err(e) = r.run(&strategy, |(k, bytes)| {
        let accepted = load_state(&fmus[k], &bytes);
        // Only the unmodified state may load: the checksum guards every byte.
        prop_assert!(
            !accepted || bytes == cases[k].1,
            "{}: a mutated state was accepted",
            fmus[k].name
        );
        Ok(())
    }) {
        panic!("{e}");
    }
}
