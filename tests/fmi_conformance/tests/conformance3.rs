//! FMI 3.0 conformance of every FMU in dist/fmi3, through its C ABI as any importer sees it, as
//! `conformance.rs` does for FMI 2.0: illegal call sequences and bad arguments are refused with
//! fmi3Error and a logged message naming the FMI 3.0 function, FMU state round-trips exactly
//! (also serialised; an FMI 2.0 state is refused), instances are independent across threads,
//! forged handles are refused. Memory: `memory3.rs`.

use drillcosim::model_description::Type;
use fmi_conformance::fmi3::{all_fmus, Inst, Loaded};
use fmu_runtime::abi3::*;

fn refused(inst: &Inst, status: i32, needle: &str) {
    fmi_conformance::assert_refused(
        &inst.fmu.name,
        status,
        FMI3_ERROR,
        inst.last_error(),
        needle,
    );
}

#[test]
fn illegal_call_sequences_are_refused() {
    for f in all_fmus() {
        let outs = f.outputs();
        let i = f.instance();
        let a = &f.api;
        refused(&i, i.step(0.0, 0.01), "fmi3DoStep");
        unsafe {
            refused(
                &i,
                (a.exit_initialization_mode)(i.c),
                "fmi3ExitInitializationMode",
            );
        }
        assert_eq!(i.init(), FMI3_OK, "{}: {:?}", f.name, i.last_error());
        unsafe {
            refused(
                &i,
                (a.enter_initialization_mode)(i.c, 0, 0.0, 0.0, 0, 0.0),
                "fmi3EnterInitializationMode",
            );
            refused(
                &i,
                (a.exit_initialization_mode)(i.c),
                "fmi3ExitInitializationMode",
            );
            let x = [0.0];
            refused(
                &i,
                (a.set_continuous_states.expect("ME function"))(i.c, x.as_ptr(), 1),
                "fmi3SetContinuousStates",
            );
        }
        let fixed = f.vrs("parameter", Some("fixed"), Type::Real);
        if let Some(&p) = fixed.first() {
            let (_, v) = i.get(&[p]);
            refused(&i, i.set(&[p], &v), "cannot be set");
        }
        refused(&i, i.set(&outs[..1], &[0.0]), "cannot be set");
        // nValues must match (the first output is a scalar in every model).
        let mut two = [0.0; 2];
        unsafe {
            refused(
                &i,
                (a.get_float64)(i.c, outs.as_ptr(), 1, two.as_mut_ptr(), 2),
                "nValues",
            );
        }
        assert_eq!(i.step(0.0, f.step_size()), FMI3_OK, "{}", f.name);
        refused(&i, i.step(5.0, 0.01), "currentCommunicationPoint");
        refused(&i, i.step(f.step_size(), -1.0), "step size");
        unsafe { assert_eq!((a.terminate)(i.c), FMI3_OK) };
        refused(&i, i.step(f.step_size(), 0.01), "fmi3DoStep");
    }
}

#[test]
fn a_wrong_token_is_refused_at_instantiation() {
    for f in all_fmus() {
        assert!(
            f.instance_with_token("{not-the-token}").is_none(),
            "{}",
            f.name
        );
        // The FMI 2.0 GUID is not the FMI 3.0 token: the two descriptions differ.
        let fmi2 = fmi_conformance::dist().join(format!("{}.fmu", f.name));
        let guid = fmi_conformance::Loaded::open(&fmi2).md().guid.clone();
        assert_ne!(guid, f.md().guid);
        assert!(f.instance_with_token(&guid).is_none(), "{}", f.name);
    }
}

/// Runs 50 steps, saves, runs 50 more (the reference), restores and repeats them.
fn state_round_trip(f: &Loaded) {
    let h = f.step_size();
    let a = &f.api;
    let i = f.instance();
    assert_eq!(i.init(), FMI3_OK);
    i.run(0.0, h, 50);
    let mut state: fmi3FMUState = std::ptr::null_mut();
    unsafe {
        assert_eq!((a.get_fmu_state.unwrap())(i.c, &mut state), FMI3_OK);
        let reference = i.run(50.0 * h, h, 50);
        assert_eq!((a.set_fmu_state.unwrap())(i.c, state), FMI3_OK);
        assert_eq!(i.run(50.0 * h, h, 50), reference, "{}: rollback", f.name);
        let mut size = 0usize;
        assert_eq!(
            (a.serialized_fmu_state_size.unwrap())(i.c, state, &mut size),
            FMI3_OK
        );
        let mut buf = vec![0u8; size];
        assert_eq!(
            (a.serialize_fmu_state.unwrap())(i.c, state, buf.as_mut_ptr(), size),
            FMI3_OK
        );
        refused(
            &i,
            (a.serialize_fmu_state.unwrap())(i.c, state, buf.as_mut_ptr(), size - 1),
            "buffer",
        );
        assert_eq!((a.free_fmu_state.unwrap())(i.c, &mut state), FMI3_OK);
        assert!(state.is_null());
        let j = f.instance();
        assert_eq!(j.init(), FMI3_OK);
        let mut back: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            (a.deserialize_fmu_state.unwrap())(j.c, buf.as_ptr(), size, &mut back),
            FMI3_OK
        );
        assert_eq!((a.set_fmu_state.unwrap())(j.c, back), FMI3_OK);
        assert_eq!(
            j.run(50.0 * h, h, 50),
            reference,
            "{}: deserialized",
            f.name
        );
        // Restoring a freed state is refused, not a use after free.
        let freed = back;
        assert_eq!((a.free_fmu_state.unwrap())(j.c, &mut back), FMI3_OK);
        refused(&j, (a.set_fmu_state.unwrap())(j.c, freed), "freed");
    }
}

#[test]
fn fmu_state_round_trips_exactly() {
    for f in all_fmus() {
        state_round_trip(&f);
    }
}

#[test]
fn an_fmi2_serialized_state_is_refused_by_fmi3() {
    for f in all_fmus() {
        let fmi2 =
            fmi_conformance::Loaded::open(&fmi_conformance::dist().join(format!("{}.fmu", f.name)));
        let i2 = fmi2.instance(fmu_runtime::abi::FMI2_CO_SIMULATION);
        assert_eq!(i2.init(), fmu_runtime::abi::FMI2_OK);
        let bytes = unsafe {
            let a = &fmi2.api;
            let mut s: fmu_runtime::abi::fmi2FMUstate = std::ptr::null_mut();
            (a.get_fmu_state)(i2.c, &mut s);
            let mut n = 0;
            (a.serialized_fmu_state_size)(i2.c, s, &mut n);
            let mut buf = vec![0u8; n];
            (a.serialize_fmu_state)(i2.c, s, buf.as_mut_ptr() as *mut _, n);
            (a.free_fmu_state)(i2.c, &mut s);
            buf
        };
        let i = f.instance();
        assert_eq!(i.init(), FMI3_OK);
        let mut s: fmi3FMUState = std::ptr::null_mut();
        let status = unsafe {
            (f.api.deserialize_fmu_state.unwrap())(i.c, bytes.as_ptr(), bytes.len(), &mut s)
        };
        refused(&i, status, "fmi3DeserializeFMUState");
        assert!(s.is_null());
    }
}

#[test]
fn instances_in_two_threads_match_one_alone() {
    for f in all_fmus() {
        let h = f.step_size();
        let alone = {
            let i = f.instance();
            assert_eq!(i.init(), FMI3_OK);
            i.run(0.0, h, 300)
        };
        let results: Vec<Vec<Vec<f64>>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..2)
                .map(|_| {
                    s.spawn(|| {
                        let i = f.instance();
                        assert_eq!(i.init(), FMI3_OK);
                        i.run(0.0, h, 300)
                    })
                })
                .collect();
            handles.into_iter().map(|t| t.join().unwrap()).collect()
        });
        for r in results {
            assert_eq!(r, alone, "{}: a threaded instance differs", f.name);
        }
    }
}

#[test]
fn forged_and_freed_instances_are_refused() {
    for f in all_fmus() {
        let a = &f.api;
        let mut forged = [0u64; 64];
        let p = forged.as_mut_ptr() as fmi3Instance;
        unsafe {
            assert_eq!((a.exit_initialization_mode)(p), FMI3_ERROR, "{}", f.name);
            let (mut e, mut t, mut r, mut l) = (0, 0, 0, 0.0);
            assert_eq!(
                (a.do_step.unwrap())(p, 0.0, 0.1, 0, &mut e, &mut t, &mut r, &mut l),
                FMI3_ERROR
            );
            (a.free_instance)(p); // ignored, not freed
        }
        assert!(
            forged.iter().all(|&x| x == 0),
            "{}: the forged block was written",
            f.name
        );
    }
}

/// The FMI 2.0 name of a flattened FMI 3.0 element: the same (`q[2]`), or TorsionChain's
/// `phi_elem[2]` → `phi_2`; a derivative array's `der(q)[2]` → `der(q[2])`.
fn fmi2_name(md2: &drillcosim::model_description::ModelDescription, name: &str) -> String {
    let (array, k) = name.trim_end_matches(']').rsplit_once('[').unwrap();
    if let Some(state) = array.strip_prefix("der(").and_then(|a| a.strip_suffix(')')) {
        return format!("der({})", fmi2_name(md2, &format!("{state}[{k}]")));
    }
    if md2.variable(name).is_some() {
        return name.to_string();
    }
    format!("{}_{k}", array.trim_end_matches("_elem"))
}

/// FMI 3.0 arrays (TorsionChain's element states, FluidPipe's modes): an array's value
/// reference stands for its elements in order, for set (the initial states) and get, bit for
/// bit the FMI 2.0 scalars of the same binary after the same steps; nValues must count the
/// elements; the value reference of an element after the first (an FMI 2.0 scalar's) is no
/// FMI 3.0 variable and is refused.
#[test]
fn arrays_expand_to_their_elements() {
    let mut checked = 0;
    for f in all_fmus() {
        let arrays = f.arrays();
        if arrays.is_empty() {
            continue;
        }
        let two =
            fmi_conformance::Loaded::open(&fmi_conformance::dist().join(format!("{}.fmu", f.name)));
        let md2 = two.md();
        let (i, j) = (
            f.instance(),
            two.instance(fmu_runtime::abi::FMI2_CO_SIMULATION),
        );
        let vrs2_of = |names: &[String]| -> Vec<u32> {
            names
                .iter()
                .map(|n| md2.variable(&fmi2_name(md2, n)).unwrap().value_reference)
                .collect()
        };
        // Before initialisation: the state arrays (initial = exact) set through their array
        // reference, the FMI 2.0 scalars to the same values (TorsionChain: init_mode = 1 keeps
        // the states' start values).
        if let Some(m) = md2.variable("init_mode") {
            let one = 1;
            let vr3 = f.md().variable("init_mode").unwrap().value_reference;
            unsafe {
                assert_eq!((f.api.set_int32)(i.c, &vr3, 1, &one, 1), FMI3_OK);
                let s2 = (j.api().set_integer)(j.c, &m.value_reference, 1, &one);
                assert_eq!(s2, fmu_runtime::abi::FMI2_OK);
            }
        }
        for (vr, names) in &arrays {
            let first = f.md().variable(&names[0]).unwrap();
            if first.initial.as_deref() != Some("exact") {
                continue;
            }
            let vals: Vec<f64> = (0..names.len()).map(|k| 0.01 * (k + 1) as f64).collect();
            assert_eq!(
                i.set(&[*vr], &vals),
                FMI3_OK,
                "{}: {:?}",
                f.name,
                i.last_error()
            );
            assert_eq!(j.set(&vrs2_of(names), &vals), fmu_runtime::abi::FMI2_OK);
            unsafe {
                refused(
                    &i,
                    (f.api.set_float64)(i.c, vr, 1, vals.as_ptr(), names.len() - 1),
                    "nValues",
                );
            }
        }
        assert_eq!(i.init(), FMI3_OK, "{}", f.name);
        assert_eq!(j.init(), fmu_runtime::abi::FMI2_OK, "{}", f.name);
        let h = f.step_size();
        i.run(0.0, h, 20);
        for k in 0..20 {
            assert_eq!(j.step(k as f64 * h, h), fmu_runtime::abi::FMI2_OK);
        }
        for (vr, names) in &arrays {
            let (s, v3) = i.get(&[*vr]);
            assert_eq!(s, FMI3_OK, "{}: {names:?}: {:?}", f.name, i.last_error());
            let (_, v2) = j.get(&vrs2_of(names));
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&v3), bits(&v2), "{}: {names:?}", f.name);
            let mut buf = vec![0.0; names.len() + 1];
            for n in [names.len() - 1, names.len() + 1] {
                unsafe {
                    refused(
                        &i,
                        (f.api.get_float64)(i.c, vr, 1, buf.as_mut_ptr(), n),
                        "nValues",
                    );
                }
            }
        }
        let known: Vec<u32> = f
            .md()
            .model_variables
            .variables
            .iter()
            .map(fmi_conformance::fmi3::fmu_vr)
            .collect();
        // In the arrays' block of value references (the binary's table indices of their
        // elements), the first that names no FMI 3.0 variable: an element after an array's first.
        let hole = (arrays[0].0..).find(|r| !known.contains(r)).unwrap();
        assert!(hole < *known.iter().max().unwrap(), "{}", f.name);
        refused(&i, i.get(&[hole]).0, "is no FMI 3.0 variable");
        checked += 1;
    }
    // TorsionChain, TorsionChain_p50, FluidPipe, FluidPipe_N4.
    assert_eq!(checked, 4);
}

/// The structural parameter of an FMU (name, value reference, start, min, max) from its
/// committed FMI 3.0 description (the packager keeps it equal to the shipped one).
fn structural(f: &Loaded) -> Option<(String, u32, u64, u64, u64)> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../../modelDescriptions/fmi3/{}.xml", f.name));
    let xml = std::fs::read_to_string(path).unwrap();
    let line = xml
        .lines()
        .find(|l| l.contains(r#"causality="structuralParameter""#))?;
    let attr = |a: &str| -> String {
        let at = line.find(&format!(" {a}=\"")).unwrap() + a.len() + 3;
        line[at..].split('"').next().unwrap().to_string()
    };
    let num = |a: &str| attr(a).parse::<u64>().unwrap();
    Some((
        attr("name"),
        num("valueReference") as u32,
        num("start"),
        num("min"),
        num("max"),
    ))
}

/// Configuration Mode through the C ABI: only from Instantiated, only the structural
/// parameter, only in its range; the resized instance runs, reads its arrays at the new size,
/// round-trips its FMU state, and its serialized state is refused by an instance of another
/// size. Models without a structural parameter refuse Configuration Mode.
#[test]
fn structural_parameters_resize_in_configuration_mode() {
    let mut resized = 0;
    for f in all_fmus() {
        let a = &f.api;
        let (enter, exit) = (
            a.enter_configuration_mode.unwrap(),
            a.exit_configuration_mode.unwrap(),
        );
        let (get_u, set_u) = (a.get_uint64.unwrap(), a.set_uint64.unwrap());
        let i = f.instance();
        let Some((name, vr, start, min, max)) = structural(&f) else {
            unsafe { refused(&i, enter(i.c), "no structural parameters") };
            continue;
        };
        unsafe {
            refused(&i, exit(i.c), "fmi3ExitConfigurationMode");
            refused(
                &i,
                set_u(i.c, &vr, 1, &(start + 1), 1),
                "only in Configuration Mode",
            );
            assert_eq!(enter(i.c), FMI3_OK, "{}", f.name);
            refused(&i, enter(i.c), "fmi3EnterConfigurationMode");
            for bad in [min - 1, max + 1] {
                refused(&i, set_u(i.c, &vr, 1, &bad, 1), "outside its range");
            }
            let other = f.vrs("parameter", Some("fixed"), Type::Real)[0];
            refused(&i, i.set(&[other], &[1.0]), "not a structural parameter");
            refused(&i, i.init(), "fmi3EnterInitializationMode");
            let mut s: fmi3FMUState = std::ptr::null_mut();
            refused(
                &i,
                (a.get_fmu_state.unwrap())(i.c, &mut s),
                "ConfigurationMode",
            );
            let n = start + 3;
            assert_eq!(set_u(i.c, &vr, 1, &n, 1), FMI3_OK, "{}", f.name);
            assert_eq!(exit(i.c), FMI3_OK, "{}: {:?}", f.name, i.last_error());
        }
        assert_eq!(i.init(), FMI3_OK, "{}: {:?}", f.name, i.last_error());
        let mut got = 0u64;
        unsafe {
            assert_eq!(get_u(i.c, &vr, 1, &mut got, 1), FMI3_OK);
            let mut k = 0i32;
            refused(&i, (a.get_int32)(i.c, &vr, 1, &mut k, 1), "UInt64");
        }
        assert_eq!(got, start + 3, "{name}");
        let (array, names) = &f.arrays()[0];
        let n = names.len() + 3;
        let read = |i: &Inst, count: usize| -> (i32, Vec<f64>) {
            let mut v = vec![0.0; count];
            let s = unsafe { (a.get_float64)(i.c, array, 1, v.as_mut_ptr(), count) };
            (s, v)
        };
        let (s, v) = read(&i, n);
        assert_eq!(s, FMI3_OK, "{}: {:?}", f.name, i.last_error());
        assert!(v.iter().all(|x| x.is_finite()));
        refused(&i, read(&i, names.len()).0, "nValues");
        // FMU state of the resized instance: rollback repeats the steps bit for bit.
        let h = f.step_size();
        i.run(0.0, h, 10);
        let mut state: fmi3FMUState = std::ptr::null_mut();
        unsafe {
            assert_eq!((a.get_fmu_state.unwrap())(i.c, &mut state), FMI3_OK);
            i.run(10.0 * h, h, 10);
            let reference = read(&i, n).1;
            assert_eq!((a.set_fmu_state.unwrap())(i.c, state), FMI3_OK);
            i.run(10.0 * h, h, 10);
            assert_eq!(read(&i, n).1, reference, "{}: rollback", f.name);
            // Serialized, it is refused by an instance of the default size.
            let mut size = 0usize;
            (a.serialized_fmu_state_size.unwrap())(i.c, state, &mut size);
            let mut buf = vec![0u8; size];
            (a.serialize_fmu_state.unwrap())(i.c, state, buf.as_mut_ptr(), size);
            (a.free_fmu_state.unwrap())(i.c, &mut state);
            let j = f.instance();
            assert_eq!(j.init(), FMI3_OK);
            let mut back: fmi3FMUState = std::ptr::null_mut();
            let status = (a.deserialize_fmu_state.unwrap())(j.c, buf.as_ptr(), size, &mut back);
            refused(&j, status, &format!("taken with {name} = {}", start + 3));
            // fmi3Reset returns to the binary's size.
            assert_eq!((a.reset)(i.c), FMI3_OK);
            assert_eq!(i.init(), FMI3_OK);
            assert_eq!(read(&i, names.len()).0, FMI3_OK, "{}: after reset", f.name);
        }
        resized += 1;
    }
    // TorsionChain, TorsionChain_p50, FluidPipe, FluidPipe_N4.
    assert_eq!(resized, 4);
}
