//! FMI 2.0 conformance of every FMU in dist/fmi2, through its C ABI as any importer sees it:
//! illegal call sequences and bad arguments are refused with fmi2Error and a logged message,
//! FMU state round-trips exactly, instances are independent across threads, nothing leaks.

use drillcosim::model_description::Type;
use fmi_conformance::{all_fmus, Inst};
use fmu_runtime::abi::*;

/// Asserts `status` is fmi2Error and that the FMU logged an error mentioning `needle`.
fn refused(inst: &Inst, status: i32, needle: &str) {
    fmi_conformance::assert_refused(
        &inst.fmu.name,
        status,
        FMI2_ERROR,
        inst.last_error(),
        needle,
    );
}

#[test]
fn illegal_call_sequences_are_refused() {
    for f in all_fmus() {
        let outs = f.outputs();
        let i = f.instance(FMI2_CO_SIMULATION);
        refused(&i, i.step(0.0, 0.01), "fmi2DoStep");
        refused(&i, i.get(&outs[..1]).0, "fmi2GetReal");
        unsafe {
            refused(
                &i,
                (f.api.exit_initialization_mode)(i.c),
                "fmi2ExitInitializationMode",
            );
        }
        assert_eq!(i.init(), FMI2_OK, "{}: {:?}", f.name, i.messages());
        unsafe {
            refused(
                &i,
                (f.api.enter_initialization_mode)(i.c),
                "fmi2EnterInitializationMode",
            );
            refused(
                &i,
                (f.api.exit_initialization_mode)(i.c),
                "fmi2ExitInitializationMode",
            );
            refused(
                &i,
                (f.api.setup_experiment)(i.c, 0, 0.0, 0.0, 0, 0.0),
                "fmi2SetupExperiment",
            );
            let x = [0.0];
            refused(
                &i,
                (f.api.set_continuous_states.expect("ME function"))(i.c, x.as_ptr(), 1),
                "fmi2SetContinuousStates",
            );
        }
        // A fixed parameter cannot change once initialised.
        let fixed = f.vrs("parameter", Some("fixed"), Type::Real);
        if let Some(&p) = fixed.first() {
            let (_, v) = i.get(&[p]);
            refused(&i, i.set(&[p], &v), "cannot be set");
        }
        // Outputs are never settable.
        refused(&i, i.set(&outs[..1], &[0.0]), "cannot be set");
        // Still usable after refused calls: a legal step works.
        assert_eq!(
            i.step(0.0, f.step_size()),
            FMI2_OK,
            "{}: {:?}",
            f.name,
            i.messages()
        );
        // The communication point must be the instance's time.
        refused(&i, i.step(5.0, 0.01), "currentCommunicationPoint");
        refused(&i, i.step(f.step_size(), -1.0), "step size");
        unsafe {
            assert_eq!((f.api.terminate)(i.c), FMI2_OK);
        }
        refused(&i, i.step(f.step_size(), 0.01), "fmi2DoStep");
    }
}

#[test]
fn model_exchange_calls_are_checked_too() {
    for f in all_fmus() {
        let i = f.instance(FMI2_MODEL_EXCHANGE);
        assert_eq!(i.init(), FMI2_OK, "{}: {:?}", f.name, i.messages());
        // ME has no doStep; continuous-time calls need continuous-time mode.
        refused(&i, i.step(0.0, 0.01), "fmi2DoStep");
        let n = f.md().n_states();
        let mut x = vec![0.0; n];
        unsafe {
            if n > 0 {
                refused(
                    &i,
                    (f.api.set_continuous_states.expect("ME function"))(i.c, x.as_ptr(), n),
                    "fmi2SetContinuousStates",
                );
            }
            let mut info = fmi2EventInfo::default();
            assert_eq!(
                (f.api.new_discrete_states.expect("ME function"))(i.c, &mut info),
                FMI2_OK
            );
            assert_eq!(
                (f.api.enter_continuous_time_mode.expect("ME function"))(i.c),
                FMI2_OK
            );
            assert_eq!(
                (f.api.get_continuous_states.expect("ME function"))(i.c, x.as_mut_ptr(), n),
                FMI2_OK
            );
            let mut dx = vec![f64::NAN; n];
            assert_eq!(
                (f.api.get_derivatives.expect("ME function"))(i.c, dx.as_mut_ptr(), n),
                FMI2_OK
            );
            assert!(
                dx.iter().all(|d| d.is_finite()),
                "{}: derivatives {dx:?}",
                f.name
            );
            // Wrong state count is an error, not a buffer overrun.
            let mut big = vec![0.0; n + 3];
            refused(
                &i,
                (f.api.get_derivatives.expect("ME function"))(i.c, big.as_mut_ptr(), n + 3),
                "states",
            );
            assert_eq!((f.api.set_time.expect("ME function"))(i.c, 1e-3), FMI2_OK);
            let bad = vec![f64::NAN; n];
            if n > 0 {
                refused(
                    &i,
                    (f.api.set_continuous_states.expect("ME function"))(i.c, bad.as_ptr(), n),
                    "not finite",
                );
            }
            assert_eq!(
                (f.api.set_continuous_states.expect("ME function"))(i.c, x.as_ptr(), n),
                FMI2_OK
            );
            let (mut ev, mut term) = (1, 1);
            assert_eq!(
                (f.api.completed_integrator_step.expect("ME function"))(i.c, 1, &mut ev, &mut term),
                FMI2_OK
            );
            assert_eq!((ev, term), (0, 0));
        }
    }
}

#[test]
fn bad_arguments_are_errors_not_crashes() {
    for f in all_fmus() {
        assert!(
            f.instance_with_guid(FMI2_CO_SIMULATION, "{not-the-guid}")
                .is_none(),
            "{}: wrong GUID accepted",
            f.name
        );
        let i = f.instance(FMI2_CO_SIMULATION);
        let n_vars = f.md().model_variables.variables.len() as u32;
        unsafe {
            assert_eq!((f.api.enter_initialization_mode)(i.c), FMI2_OK);
            let mut out = [0.0; 2];
            refused(
                &i,
                (f.api.get_real)(i.c, std::ptr::null(), 2, out.as_mut_ptr()),
                "null pointer",
            );
            refused(
                &i,
                (f.api.get_real)(i.c, [n_vars + 7].as_ptr(), 1, out.as_mut_ptr()),
                "unknown value reference",
            );
            // Time (vr 0) is a Real: asking for it as an Integer is a type error.
            let mut iv = [0i32];
            refused(
                &i,
                (f.api.get_integer)(i.c, [0u32].as_ptr(), 1, iv.as_mut_ptr()),
                "not a Integer",
            );
            assert_eq!(
                (f.api.get_real)(i.c, std::ptr::null(), 0, std::ptr::null_mut()),
                FMI2_OK,
                "n = 0 with null pointers is legal"
            );
        }
        let params = f.vrs("parameter", None, Type::Real);
        refused(&i, i.set(&params[..1], &[f64::NAN]), "not a finite number");
        // A parameter with a finite minimum, set below it: refused, naming the variable.
        let bounded = f
            .md()
            .model_variables
            .variables
            .iter()
            .find(|v| {
                v.causality == "parameter"
                    && v.real
                        .as_ref()
                        .is_some_and(|r| r.min.is_some_and(f64::is_finite))
            })
            .expect("every model has a bounded parameter");
        let min = bounded.real.as_ref().unwrap().min.unwrap();
        refused(
            &i,
            i.set(&[bounded.value_reference], &[min - 1.0 - min.abs()]),
            &bounded.name,
        );
        // Nothing was changed by the refused calls: initialisation still succeeds.
        unsafe {
            assert_eq!(
                (f.api.exit_initialization_mode)(i.c),
                FMI2_OK,
                "{}: {:?}",
                f.name,
                i.messages()
            );
        }
    }
}

/// Runs to t1, saves the state, runs on to t2 (reference), restores and reruns: bitwise equal.
#[test]
fn fmu_state_round_trips_exactly() {
    for f in all_fmus() {
        let h = f.step_size();
        let i = f.instance(FMI2_CO_SIMULATION);
        assert_eq!(i.init(), FMI2_OK);
        i.run(0.0, h, 50);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        unsafe { assert_eq!((f.api.get_fmu_state)(i.c, &mut state), FMI2_OK) };
        let reference = i.run(50.0 * h, h, 50);
        unsafe { assert_eq!((f.api.set_fmu_state)(i.c, state), FMI2_OK) };
        assert_eq!(
            i.run(50.0 * h, h, 50),
            reference,
            "{}: rollback differs",
            f.name
        );

        // Serialize, free, deserialize into a fresh state: the same again.
        let mut size = 0usize;
        unsafe {
            assert_eq!(
                (f.api.serialized_fmu_state_size)(i.c, state, &mut size),
                FMI2_OK
            );
            let mut buf = vec![0 as fmi2Byte; size];
            assert_eq!(
                (f.api.serialize_fmu_state)(i.c, state, buf.as_mut_ptr(), size),
                FMI2_OK
            );
            let small = size.saturating_sub(1);
            refused(
                &i,
                (f.api.serialize_fmu_state)(i.c, state, buf.as_mut_ptr(), small),
                "buffer",
            );
            assert_eq!((f.api.free_fmu_state)(i.c, &mut state), FMI2_OK);
            assert!(state.is_null());
            let mut back: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(
                (f.api.deserialize_fmu_state)(i.c, buf.as_ptr(), size, &mut back),
                FMI2_OK
            );
            // A fresh instance restored from the bytes continues identically.
            let j = f.instance(FMI2_CO_SIMULATION);
            assert_eq!(j.init(), FMI2_OK);
            assert_eq!((f.api.set_fmu_state)(j.c, back), FMI2_OK);
            assert_eq!(
                j.run(50.0 * h, h, 50),
                reference,
                "{}: deserialized state differs",
                f.name
            );
            let garbage = [0x7f as fmi2Byte; 16];
            let mut junk: fmi2FMUstate = std::ptr::null_mut();
            refused(
                &j,
                (f.api.deserialize_fmu_state)(j.c, garbage.as_ptr(), garbage.len(), &mut junk),
                "state",
            );
            assert_eq!((f.api.free_fmu_state)(j.c, &mut back), FMI2_OK);
        }
    }
}

#[test]
fn instances_in_two_threads_match_one_alone() {
    for f in all_fmus() {
        let h = f.step_size();
        let alone = {
            let i = f.instance(FMI2_CO_SIMULATION);
            assert_eq!(i.init(), FMI2_OK);
            i.run(0.0, h, 300)
        };
        let results: Vec<Vec<Vec<f64>>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..2)
                .map(|_| {
                    s.spawn(|| {
                        let i = f.instance(FMI2_CO_SIMULATION);
                        assert_eq!(i.init(), FMI2_OK);
                        i.run(0.0, h, 300)
                    })
                })
                .collect();
            handles.into_iter().map(|t| t.join().unwrap()).collect()
        });
        for r in results {
            assert_eq!(
                r, alone,
                "{}: a threaded instance differs from one alone",
                f.name
            );
        }
    }
}

#[test]
fn the_stop_time_is_enforced_and_higher_input_derivatives_are_accepted() {
    for f in all_fmus() {
        let i = f.instance(FMI2_CO_SIMULATION);
        unsafe {
            assert_eq!((f.api.setup_experiment)(i.c, 0, 0.0, 0.0, 1, 0.05), FMI2_OK);
            assert_eq!((f.api.enter_initialization_mode)(i.c), FMI2_OK);
            assert_eq!(
                (f.api.exit_initialization_mode)(i.c),
                FMI2_OK,
                "{}: {:?}",
                f.name,
                i.messages()
            );
        }
        assert_eq!(i.step(0.0, 0.05), FMI2_OK, "{}: {:?}", f.name, i.messages());
        refused(&i, i.step(0.05, 0.01), "stop time");
        // Order 2 alongside order 1 is not an error (it is ignored with a warning).
        let inputs = f.vrs("input", None, Type::Real);
        if let Some(&u) = inputs.first() {
            let j = f.instance(FMI2_CO_SIMULATION);
            assert_eq!(j.init(), FMI2_OK);
            let (vr, order, val) = ([u, u], [1i32, 2], [0.0, 0.0]);
            let s = unsafe {
                (f.api.set_real_input_derivatives)(
                    j.c,
                    vr.as_ptr(),
                    2,
                    order.as_ptr(),
                    val.as_ptr(),
                )
            };
            assert_eq!(s, FMI2_OK, "{}: {:?}", f.name, j.messages());
            let order0 = [0i32];
            let s = unsafe {
                (f.api.set_real_input_derivatives)(
                    j.c,
                    vr.as_ptr(),
                    1,
                    order0.as_ptr(),
                    val.as_ptr(),
                )
            };
            refused(&j, s, "order 0");
        }
    }
}

/// A communication point that is not a finite time is refused and leaves the instance where it
/// was (it used to accept t = inf, then t = 0, silently rewinding).
#[test]
fn non_finite_communication_points_are_refused() {
    for f in all_fmus() {
        let h = f.step_size();
        let i = f.instance(FMI2_CO_SIMULATION);
        assert_eq!(i.init(), FMI2_OK);
        i.run(0.0, h, 3);
        for t in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
            refused(&i, i.step(t, h), "not a finite time");
        }
        // Still at t = 3h: the next step from there works, one from 0 is refused.
        refused(&i, i.step(0.0, h), "differs from the instance time");
        i.run(3.0 * h, h, 1);
    }
}

/// Serialized states are framed (version, length, checksum, GUID): every flipped byte, a
/// truncation and appended bytes are refused with a message, never accepted or crashing.
#[test]
fn corrupted_serialized_states_are_refused() {
    for f in all_fmus() {
        let h = f.step_size();
        let i = f.instance(FMI2_CO_SIMULATION);
        assert_eq!(i.init(), FMI2_OK);
        i.run(0.0, h, 20);
        unsafe {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!((f.api.get_fmu_state)(i.c, &mut state), FMI2_OK);
            let mut size = 0usize;
            assert_eq!(
                (f.api.serialized_fmu_state_size)(i.c, state, &mut size),
                FMI2_OK
            );
            let mut good = vec![0 as fmi2Byte; size];
            assert_eq!(
                (f.api.serialize_fmu_state)(i.c, state, good.as_mut_ptr(), size),
                FMI2_OK
            );
            let try_load = |bytes: &[fmi2Byte]| {
                let mut s: fmi2FMUstate = std::ptr::null_mut();
                let st = (f.api.deserialize_fmu_state)(i.c, bytes.as_ptr(), bytes.len(), &mut s);
                if !s.is_null() {
                    (f.api.free_fmu_state)(i.c, &mut s);
                }
                st
            };
            assert_eq!(try_load(&good), FMI2_OK);
            // Every byte position, one bit each (the low bit, then the high bit on odd bytes).
            for k in 0..size {
                let mut bad = good.clone();
                bad[k] ^= if k % 2 == 0 { 0x01 } else { -0x80 };
                refused(&i, try_load(&bad), "fmi2DeSerializeFMUstate");
            }
            let mut longer = good.clone();
            longer.extend_from_slice(&[0; 5]);
            refused(&i, try_load(&longer), "payload bytes");
            refused(&i, try_load(&good[..size - 1]), "payload bytes");
            refused(&i, try_load(&good[..8]), "header");
            assert_eq!((f.api.free_fmu_state)(i.c, &mut state), FMI2_OK);
            // The instance itself was never touched by the refused buffers.
            i.run(20.0 * h, h, 1);
        }
    }
}

#[test]
fn foreign_freed_and_forged_handles_are_refused() {
    let fmus = all_fmus();
    for (k, f) in fmus.iter().enumerate() {
        let other = &fmus[(k + 1) % fmus.len()];
        let i = f.instance(FMI2_CO_SIMULATION);
        let j = other.instance(FMI2_CO_SIMULATION);
        assert_eq!(i.init(), FMI2_OK);
        assert_eq!(j.init(), FMI2_OK);
        unsafe {
            // A state made by another FMU (another library, another model type).
            let mut theirs: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!((other.api.get_fmu_state)(j.c, &mut theirs), FMI2_OK);
            refused(
                &i,
                (f.api.set_fmu_state)(i.c, theirs),
                "was not made by this FMU",
            );
            let mut size = 0usize;
            refused(
                &i,
                (f.api.serialized_fmu_state_size)(i.c, theirs, &mut size),
                "was not made by this FMU",
            );
            // Overwriting someone else's state through fmi2GetFMUstate is refused too.
            let mut into_theirs = theirs;
            refused(
                &i,
                (f.api.get_fmu_state)(i.c, &mut into_theirs),
                "was not made by this FMU",
            );
            let mut free_theirs = theirs;
            refused(
                &i,
                (f.api.free_fmu_state)(i.c, &mut free_theirs),
                "was not made by this FMU",
            );
            assert_eq!(
                free_theirs, theirs,
                "a refused free leaves the pointer alone"
            );
            assert_eq!((other.api.free_fmu_state)(j.c, &mut theirs), FMI2_OK);

            // A forged pointer (never handed out) and a freed one.
            let mut junk = [0u64; 64];
            let forged = junk.as_mut_ptr() as fmi2FMUstate;
            refused(
                &i,
                (f.api.set_fmu_state)(i.c, forged),
                "was not made by this FMU",
            );
            let mut ours: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!((f.api.get_fmu_state)(i.c, &mut ours), FMI2_OK);
            let stale = ours;
            assert_eq!((f.api.free_fmu_state)(i.c, &mut ours), FMI2_OK);
            assert!(ours.is_null());
            refused(&i, (f.api.set_fmu_state)(i.c, stale), "has been freed");

            // Another FMU's component, or a forged one, is an error, not a dereference.
            assert_eq!((f.api.do_step)(j.c, 0.0, f.step_size(), 1), FMI2_ERROR);
            assert_eq!(
                (f.api.do_step)(forged as fmi2Component, 0.0, 1e-3, 1),
                FMI2_ERROR
            );
            // The instance is unharmed by all of it.
            i.run(0.0, f.step_size(), 2);
        }
    }
}
