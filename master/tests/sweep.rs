//! Parameter sweeps: parallel runs give exactly the results of single runs at the same
//! parameter values, and a bad parameter is refused before anything runs.

use drillcosim::scenario;
use std::path::PathBuf;

fn seed002() -> PathBuf {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenarios/seed002_rss_chain.toml");
    assert!(p.is_file());
    p
}

#[test]
fn parallel_sweep_points_equal_single_runs() {
    let mut plan = scenario::load(&seed002()).unwrap();
    plan.sim.stop = 0.5;
    let dir = tempfile::tempdir().unwrap();
    let values = drillcosim::sweep::linspace(3500.0, 4500.0, 4);
    let results =
        drillcosim::sweep::run(&plan, "chain.T_drive", &values, dir.path(), &|_| {}).unwrap();
    assert_eq!(results.len(), 4);
    for r in &results {
        assert!(r.error.is_none(), "{:?}", r.error);
        let single = dir.path().join(format!("single_{}.csv", r.index));
        let o = plan.override_start("chain.T_drive", r.value).unwrap();
        drillcosim::run(
            &plan,
            &drillcosim::RunOptions::overriding(&[o]),
            &single,
            &mut |_| {},
        )
        .unwrap();
        assert_eq!(
            std::fs::read(&r.file).unwrap(),
            std::fs::read(&single).unwrap(),
            "point {}",
            r.index
        );
    }
    // Different drive torques give different runs (the parameter really is applied).
    assert_ne!(
        std::fs::read(&results[0].file).unwrap(),
        std::fs::read(&results[3].file).unwrap()
    );
    let index = std::fs::read_to_string(dir.path().join("index.csv")).unwrap();
    assert!(
        index.starts_with("point,chain.T_drive,file,error\n0,3500.0,point_0000.csv,\"\""),
        "{index}"
    );
}

#[test]
fn a_bad_sweep_parameter_is_refused_up_front() {
    let plan = scenario::load(&seed002()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let e = drillcosim::sweep::run(&plan, "chain.nope", &[1.0], dir.path(), &|_| {}).unwrap_err();
    assert!(e.contains("no variable \"nope\""), "{e}");
    let e = drillcosim::sweep::run(&plan, "chain.Omega", &[1.0], dir.path(), &|_| {}).err();
    assert!(
        e.is_none(),
        "Omega is a state with an exact start value: settable"
    );
    let e = drillcosim::sweep::run(&plan, "chain.twist", &[1.0], dir.path(), &|_| {}).unwrap_err();
    assert!(e.contains("no settable start value"), "{e}");
}
