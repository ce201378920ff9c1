//! The runtime's defences on a toy model linked directly (no .so): crafted FMU states whose
//! frame and checksum are right but whose fields this FMU could never have produced are
//! refused, and a panic inside model code reaches the importer only through its logger.

use drillcosim::fmi2::{callbacks, LogSink};
use fmu_runtime::abi::*;
use fmu_runtime::instance::{Instance, Mode, Snapshot};
use fmu_runtime::{ffi, variables, Experiment, Model, ModelInfo, Values, Variable};
use serde::{Deserialize, Serialize};
use std::ffi::CString;

variables! {
    pub enum V {
        a => Variable::parameter(1.0, "rad/s", "Decay rate").range(0.0, 100.0),
        u => Variable::input(0.0, "m/s", "Input; 13 makes the model panic"),
        x => Variable::state(1.0, "m", "State"),
        der_x => Variable::derivative(V::x as usize, "m/s", "Derivative of x"),
    }
}

#[derive(Clone, Serialize, Deserialize)]
struct Decay {
    a: f64,
}

impl Model for Decay {
    const INFO: ModelInfo = ModelInfo {
        name: "Decay",
        description: "x' = -a x + u",
        variables: || V::TABLE,
        experiment: Experiment {
            start: 0.0,
            stop: 1.0,
            step: 0.1,
            tolerance: 1e-8,
        },
        max_step: 0.05,
        structural: None,
    };
    fn initialize(v: &mut Values) -> Result<Self, String> {
        Ok(Decay { a: v[V::a] })
    }
    fn evaluate(&self, v: &mut Values, _t: f64) -> Result<(), String> {
        if v[V::u] == 13.0 {
            panic!("unlucky input reached the model");
        }
        v[V::der_x] = -self.a * v[V::x] + v[V::u];
        Ok(())
    }
}

fn running(sink: &LogSink) -> Instance<Decay> {
    let mut i = Instance::<Decay>::new("toy", FMI2_CO_SIMULATION, callbacks(sink), false);
    i.setup_experiment(None, 0.0, None).map_err(|_| ()).unwrap();
    i.enter_initialization_mode().map_err(|_| ()).unwrap();
    i.exit_initialization_mode().map_err(|_| ()).unwrap();
    i.do_step(0.0, 0.1).map_err(|_| ()).unwrap();
    i
}

/// Serialises `s` with a correct frame and checksum, then asks the runtime to read it back.
fn reload(s: &Snapshot<Decay>) -> Result<(), String> {
    let bytes = Instance::<Decay>::serialize(s).map_err(|_| "serialize".to_string())?;
    Instance::<Decay>::deserialize(&bytes)
        .map(|_| ())
        .map_err(|e| match e {
            fmu_runtime::instance::Fail::Refused(m) | fmu_runtime::instance::Fail::Failed(m) => m,
        })
}

#[test]
fn crafted_states_with_a_valid_checksum_are_refused_field_by_field() {
    let sink = LogSink::default();
    let i = running(&sink);
    let good = i.snapshot();
    reload(&good).expect("the FMU's own state loads");

    type Craft = fn(&mut Snapshot<Decay>);
    let cases: [(&str, Craft, &str); 10] = [
        (
            "model name",
            |s| s.model_name = "Other".into(),
            "belongs to model",
        ),
        (
            "value count",
            |s| s.values.0.pop().map(|_| ()).unwrap_or(()),
            "values",
        ),
        ("time", |s| s.time = f64::NAN, "time"),
        ("state NaN", |s| s.values.0[V::x as usize] = f64::NAN, "x"),
        (
            "parameter out of range",
            |s| s.values.0[V::a as usize] = 1e6,
            "a = 1000000",
        ),
        // The step fields that made the next doStep spin for seconds.
        ("max_step", |s| s.integrator.max_step = 1e-300, "integrator"),
        ("rtol", |s| s.integrator.rtol = 1e-300, "integrator"),
        ("h_next", |s| s.integrator.h_next = Some(-1.0), "integrator"),
        (
            "input derivative of a state",
            |s| s.input_derivatives[V::x as usize] = 1.0,
            "input derivative",
        ),
        ("mode without model", |s| s.model = None, "mode"),
    ];
    for (what, craft, needle) in cases {
        let mut s = good.clone();
        craft(&mut s);
        let err = reload(&s).expect_err(what);
        assert!(err.contains(needle), "{what}: {err:?} lacks {needle:?}");
    }
    // A state from before initialisation carries no model: that is consistent, and loads.
    let mut early = good.clone();
    early.mode = Mode::InitializationMode;
    early.model = None;
    reload(&early).expect("an initialisation-mode state");
}

const CHILD: &str = "DRILLCOSIM_PANIC_CHILD";

/// Runs the panicking step in a child process and reads its stderr: the panic text must reach
/// the logger (which the child prints with a marker) and nowhere else.
#[test]
fn a_panic_in_model_code_reaches_only_the_logger() {
    if std::env::var_os(CHILD).is_some() {
        return panic_child();
    }
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "a_panic_in_model_code_reaches_only_the_logger",
            "--nocapture",
        ])
        .env(CHILD, "1")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "child failed: {stdout}\n{stderr}");
    assert!(
        stdout.contains("LOGGED fmi2DoStep: internal error: unlucky input reached the model"),
        "the logger did not get the panic text: {stdout}"
    );
    assert!(stdout.contains("toy_model.rs:"), "no location in {stdout}");
    assert!(
        !stderr.contains("unlucky"),
        "panic text leaked to stderr: {stderr}"
    );
}

fn panic_child() {
    let sink = Box::new(LogSink::default());
    let cb = callbacks(&sink);
    let name = CString::new("toy").unwrap();
    let guid = CString::new(fmu_runtime::description::guid(&Decay::INFO)).unwrap();
    unsafe {
        let c = ffi::instantiate::<Decay>(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(
            ffi::setup_experiment::<Decay>(c, 0, 0.0, 0.0, 0, 0.0),
            FMI2_OK
        );
        assert_eq!(ffi::enter_initialization_mode::<Decay>(c), FMI2_OK);
        assert_eq!(ffi::exit_initialization_mode::<Decay>(c), FMI2_OK);
        let (vr, v) = ([V::u as u32], [13.0]);
        assert_eq!(
            ffi::set_real::<Decay>(c, vr.as_ptr(), 1, v.as_ptr()),
            FMI2_OK
        );
        assert_eq!(ffi::do_step::<Decay>(c, 0.0, 0.1, 1), FMI2_ERROR);
        ffi::free_instance::<Decay>(c);
    }
    for m in sink.messages.lock().unwrap().iter() {
        println!("LOGGED {}", m.message);
    }
}
