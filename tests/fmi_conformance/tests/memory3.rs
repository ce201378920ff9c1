//! Memory of the FMI 3.0 entry points: 1,000 instantiate/configure/initialise/step/free cycles
//! do not grow the process. Its own test binary, so no concurrently running test moves the RSS it measures.

use fmi_conformance::fmi3::all_fmus;
use fmu_runtime::abi3::*;

#[test]
fn a_thousand_instantiate_free_cycles_do_not_grow_memory() {
    fn rss() -> usize {
        let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
        statm
            .split_whitespace()
            .nth(1)
            .unwrap()
            .parse::<usize>()
            .unwrap()
            * 4096
    }
    // One FMU is enough for the FMI 3.0 entry points (the core is memory.rs's): TorsionChain_p50,
    // the one with the most variables (a leak shows soonest) and a structural parameter, p
    // (value reference 1). Each cycle resizes it to one of 20 sizes, whose tables are built once
    // in the warm-up and then reused.
    let fmus = all_fmus();
    let f = fmus.iter().find(|f| f.name == "TorsionChain_p50").unwrap();
    let sizes = std::cell::Cell::new(0u64);
    let cycle = |free: bool| {
        let i = f.instance();
        let n = 40 + sizes.get() % 20;
        sizes.set(sizes.get() + 1);
        unsafe {
            assert_eq!((f.api.enter_configuration_mode.unwrap())(i.c), FMI3_OK);
            assert_eq!((f.api.set_uint64.unwrap())(i.c, &1, 1, &n, 1), FMI3_OK);
            assert_eq!((f.api.exit_configuration_mode.unwrap())(i.c), FMI3_OK);
        }
        assert_eq!(i.init(), FMI3_OK);
        assert_eq!(i.step(0.0, f.step_size()), FMI3_OK);
        let mut s: fmi3FMUState = std::ptr::null_mut();
        unsafe {
            (f.api.get_fmu_state.unwrap())(i.c, &mut s);
            (f.api.free_fmu_state.unwrap())(i.c, &mut s);
        }
        if !free {
            std::mem::forget(i);
        }
    };
    (0..200).for_each(|_| cycle(true));
    let before = rss();
    (0..1000).for_each(|_| cycle(true));
    let growth = rss().saturating_sub(before);
    let before_leak = rss();
    (0..1000).for_each(|_| cycle(false));
    let leak = rss().saturating_sub(before_leak);
    eprintln!(
        "{}: FMI 3.0 RSS growth {growth} B; leaking instances: {leak} B",
        f.name
    );
    // As memory.rs: 256 KiB of allocator slack, far below what leaking costs (asserted).
    assert!(leak > 4 * 256 * 1024, "leak calibration grew only {leak} B");
    assert!(growth < 256 * 1024, "RSS grew {growth} B over 1000 cycles");
}
