//! Memory: 1,000 instantiate/initialise/step/free cycles of every FMU do not grow the process.
//! Its own test binary (process), so no concurrently running test moves the RSS it measures.

use fmi_conformance::{all_fmus, Loaded};
use fmu_runtime::abi::*;

fn rss_bytes() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: usize = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4096
}

/// One full life cycle: instantiate, initialise, step, save and free a state, free.
fn cycle(f: &Loaded, free: bool) {
    let i = f.instance(FMI2_CO_SIMULATION);
    assert_eq!(i.init(), FMI2_OK);
    assert_eq!(i.step(0.0, f.step_size()), FMI2_OK);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        (f.api.get_fmu_state)(i.c, &mut s);
        (f.api.free_fmu_state)(i.c, &mut s);
    }
    if !free {
        std::mem::forget(i);
    }
}

#[test]
fn a_thousand_instantiate_free_cycles_do_not_grow_memory() {
    for f in all_fmus() {
        for _ in 0..200 {
            cycle(&f, true); // warm the allocator's pools
        }
        let before = rss_bytes();
        for _ in 0..1000 {
            cycle(&f, true);
        }
        let growth = rss_bytes().saturating_sub(before);
        // Calibration: the same cycles without fmi2FreeInstance, to show what a leak looks like.
        let before_leak = rss_bytes();
        for _ in 0..1000 {
            cycle(&f, false);
        }
        let leak = rss_bytes().saturating_sub(before_leak);
        eprintln!(
            "{}: RSS growth over 1000 cycles {growth} B; leaking instances instead: {leak} B",
            f.name
        );
        // RSS moves in pages and the allocator keeps some slack: allow 256 KiB, which is far
        // below what leaking the instances costs (asserted too, so the test can fail).
        assert!(
            leak > 4 * 256 * 1024,
            "{}: the leak calibration grew only {leak} B",
            f.name
        );
        assert!(
            growth < 256 * 1024,
            "{}: RSS grew {growth} B over 1000 cycles",
            f.name
        );
    }
}
