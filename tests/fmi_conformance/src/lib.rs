//! Shared harness: every packaged FMU in `dist/fmi2/`, loaded through the master's importer, and
//! a thin instance type that exposes raw statuses so tests can drive illegal sequences.

use drillcosim::fmi2::{callbacks, Api, LogSink};
use drillcosim::fmu_file::FmuFile;
use drillcosim::model_description::{ModelDescription, Type};
use fmu_runtime::abi::*;
use std::ffi::CString;
use std::path::PathBuf;

pub fn dist() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../dist/fmi2")
}

/// Every `.fmu` in `dir` (built by scripts/build_fmus.sh). Panics with the fix if none.
pub fn fmu_paths(dir: &std::path::Path) -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    paths.retain(|p| p.extension().is_some_and(|e| e == "fmu"));
    paths.sort();
    assert!(
        !paths.is_empty(),
        "no FMUs in {}: run scripts/build_fmus.sh",
        dir.display()
    );
    paths
}

/// The unpacked FMU and its Co-Simulation binary.
pub fn unpack(path: &std::path::Path) -> (FmuFile, PathBuf) {
    let file = FmuFile::open(path).unwrap();
    let id = file
        .description
        .co_simulation
        .as_ref()
        .unwrap()
        .model_identifier
        .clone();
    let binary = file.binary(&id).unwrap();
    (file, binary)
}

/// Asserts `status` is the error status and that the FMU's last logged error mentions `needle`.
pub fn assert_refused(
    fmu: &str,
    status: i32,
    error: i32,
    last_error: Option<String>,
    needle: &str,
) {
    assert_eq!(
        status, error,
        "{fmu}: expected an error status for {needle}"
    );
    let msg = last_error.unwrap_or_default();
    assert!(
        msg.contains(needle),
        "{fmu}: logged {msg:?}, expected it to mention {needle:?}"
    );
}

/// Every `.fmu` in dist/fmi2.
pub fn all_fmus() -> Vec<Loaded> {
    fmu_paths(&dist()).iter().map(|p| Loaded::open(p)).collect()
}

pub struct Loaded {
    pub name: String,
    pub file: FmuFile,
    pub api: Api,
}

impl Loaded {
    pub fn open(path: &std::path::Path) -> Loaded {
        let (file, binary) = unpack(path);
        let api = unsafe { Api::load(&binary).unwrap() };
        Loaded {
            name: file.description.model_name.clone(),
            file,
            api,
        }
    }

    pub fn md(&self) -> &ModelDescription {
        &self.file.description
    }

    pub fn instance(&self, kind: fmi2Type) -> Inst<'_> {
        self.instance_with_guid(kind, &self.md().guid.clone())
            .expect("instantiate")
    }

    pub fn instance_with_guid(&self, kind: fmi2Type, guid: &str) -> Option<Inst<'_>> {
        let log = Box::new(LogSink::default());
        let cb = Box::new(callbacks(&log));
        let name = CString::new(format!("{}-test", self.name)).unwrap();
        let guid = CString::new(guid).unwrap();
        let res = CString::new(self.file.resource_uri()).unwrap();
        let c = unsafe {
            (self.api.instantiate)(name.as_ptr(), kind, guid.as_ptr(), res.as_ptr(), &*cb, 0, 0)
        };
        if c.is_null() {
            None
        } else {
            Some(Inst {
                fmu: self,
                c,
                log,
                _callbacks: cb,
                kind,
            })
        }
    }

    /// Value references of variables with this causality/variability/type.
    pub fn vrs(&self, causality: &str, variability: Option<&str>, ty: Type) -> Vec<u32> {
        self.md()
            .model_variables
            .variables
            .iter()
            .filter(|v| {
                v.causality == causality
                    && variability.is_none_or(|x| v.variability == x)
                    && v.ty() == ty
            })
            .map(|v| v.value_reference)
            .collect()
    }

    /// The default experiment's communication step (1 ms when it has none).
    pub fn step_size(&self) -> f64 {
        self.md()
            .default_experiment
            .as_ref()
            .and_then(|e| e.step_size)
            .unwrap_or(1e-3)
    }

    pub fn outputs(&self) -> Vec<u32> {
        self.vrs("output", None, Type::Real)
    }
}

pub struct Inst<'a> {
    pub fmu: &'a Loaded,
    pub c: fmi2Component,
    pub log: Box<LogSink>,
    /// Kept alive with the instance: an FMU may keep the pointer.
    _callbacks: Box<fmu_runtime::abi::fmi2CallbackFunctions>,
    pub kind: fmi2Type,
}

// An instance is used by one thread at a time (FMI 2.0 allows any thread).
unsafe impl Send for Inst<'_> {}

impl Inst<'_> {
    pub fn api(&self) -> &Api {
        &self.fmu.api
    }

    /// setup + enter + exit initialisation with the default experiment's start time.
    pub fn init(&self) -> fmi2Status {
        unsafe {
            let a = self.api();
            let s = (a.setup_experiment)(self.c, 0, 0.0, 0.0, 0, 0.0);
            if s != FMI2_OK {
                return s;
            }
            let s = (a.enter_initialization_mode)(self.c);
            if s != FMI2_OK {
                return s;
            }
            (a.exit_initialization_mode)(self.c)
        }
    }

    pub fn get(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe { (self.api().get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn set(&self, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        unsafe { (self.api().set_real)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.api().do_step)(self.c, t, h, 1) }
    }

    /// Runs `n` steps of `h` from `t0`, returning all outputs after each step.
    pub fn run(&self, t0: f64, h: f64, n: usize) -> Vec<Vec<f64>> {
        let outs = self.fmu.outputs();
        (0..n)
            .map(|k| {
                assert_eq!(
                    self.step(t0 + k as f64 * h, h),
                    FMI2_OK,
                    "{}: doStep {k}: {:?}",
                    self.fmu.name,
                    self.messages()
                );
                self.get(&outs).1
            })
            .collect()
    }

    pub fn messages(&self) -> Vec<String> {
        self.log
            .messages
            .lock()
            .unwrap()
            .iter()
            .map(|m| format!("[{}] {}", m.category, m.message))
            .collect()
    }

    /// The last error message logged, if any.
    pub fn last_error(&self) -> Option<String> {
        self.log
            .messages
            .lock()
            .unwrap()
            .iter()
            .rev()
            .find(|m| m.status == FMI2_ERROR)
            .map(|m| m.message.clone())
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        unsafe { (self.fmu.api.free_instance)(self.c) }
    }
}

/// The FMI 3.0 side of the harness: every `.fmu` in dist/fmi3 through the master's FMI 3.0
/// function table, with raw statuses.
pub mod fmi3 {
    use drillcosim::fmi2::LogSink;
    use drillcosim::fmi3::{environment, log_message, Api};
    use drillcosim::fmu_file::FmuFile;
    use drillcosim::model_description::{ModelDescription, ScalarVariable, Type};
    use fmu_runtime::abi3::*;
    use std::ffi::CString;
    use std::path::PathBuf;

    pub fn dist() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../dist/fmi3")
    }

    /// Every `.fmu` in dist/fmi3.
    pub fn all_fmus() -> Vec<Loaded> {
        super::fmu_paths(&dist())
            .iter()
            .map(|p| Loaded::open(p))
            .collect()
    }

    pub struct Loaded {
        pub name: String,
        pub file: FmuFile,
        pub api: Api,
    }

    impl Loaded {
        pub fn open(path: &std::path::Path) -> Loaded {
            let (file, binary) = super::unpack(path);
            let api = unsafe { Api::load(&binary).unwrap() };
            Loaded {
                name: file.description.model_name.clone(),
                file,
                api,
            }
        }

        pub fn md(&self) -> &ModelDescription {
            &self.file.description
        }

        /// A Co-Simulation instance.
        pub fn instance(&self) -> Inst<'_> {
            self.instance_with_token(&self.md().guid.clone())
                .expect("instantiate")
        }

        pub fn instance_with_token(&self, token: &str) -> Option<Inst<'_>> {
            let log = Box::new(LogSink::default());
            let name = CString::new(format!("{}-test3", self.name)).unwrap();
            let token = CString::new(token).unwrap();
            let res = CString::new(self.file.resource_uri()).unwrap();
            let f = self.api.instantiate_co_simulation.expect("CS");
            let c = unsafe {
                f(
                    name.as_ptr(),
                    token.as_ptr(),
                    res.as_ptr(),
                    0,
                    0,
                    0,
                    0,
                    std::ptr::null(),
                    0,
                    environment(&log),
                    Some(log_message),
                    None,
                )
            };
            (!c.is_null()).then(|| Inst { fmu: self, c, log })
        }

        /// The FMU's value references of the variables with this causality, variability and
        /// type: an array's once (the master's description flattens it to its elements).
        pub fn vrs(&self, causality: &str, variability: Option<&str>, ty: Type) -> Vec<u32> {
            let mut vrs: Vec<u32> = self
                .md()
                .model_variables
                .variables
                .iter()
                .filter(|v| {
                    v.causality == causality
                        && variability.is_none_or(|x| v.variability == x)
                        && v.ty() == ty
                        && !v.is_input_derivative()
                })
                .map(fmu_vr)
                .collect();
            vrs.dedup();
            vrs
        }

        /// The number of values the FMU's value references `vrs` stand for (an array's: its
        /// elements), as nValues counts them.
        pub fn n_values(&self, vrs: &[u32]) -> usize {
            let all = &self.md().model_variables.variables;
            vrs.iter()
                .map(|&r| all.iter().filter(|v| fmu_vr(v) == r).count().max(1))
                .sum()
        }

        /// The FMU's array variables: (value reference, element names).
        pub fn arrays(&self) -> Vec<(u32, Vec<String>)> {
            let mut out: Vec<(u32, Vec<String>)> = Vec::new();
            for v in &self.md().model_variables.variables {
                if let Some((vr, _)) = v.element {
                    match out.last_mut() {
                        Some((r, names)) if *r == vr => names.push(v.name.clone()),
                        _ => out.push((vr, vec![v.name.clone()])),
                    }
                }
            }
            out
        }

        pub fn step_size(&self) -> f64 {
            self.md()
                .default_experiment
                .as_ref()
                .and_then(|e| e.step_size)
                .unwrap_or(1e-3)
        }

        pub fn outputs(&self) -> Vec<u32> {
            self.vrs("output", None, Type::Real)
        }
    }

    /// The FMU's value reference of a (flattened) variable: an array element's is its array's.
    pub fn fmu_vr(v: &ScalarVariable) -> u32 {
        v.element.map_or(v.value_reference, |(vr, _)| vr)
    }

    pub struct Inst<'a> {
        pub fmu: &'a Loaded,
        pub c: fmi3Instance,
        pub log: Box<LogSink>,
    }

    // An instance is used by one thread at a time (FMI 3.0 allows any thread).
    unsafe impl Send for Inst<'_> {}

    impl Inst<'_> {
        pub fn api(&self) -> &Api {
            &self.fmu.api
        }

        /// Enter + exit initialisation at t = 0 (FMI 3.0 passes the experiment on entering).
        pub fn init(&self) -> fmi3Status {
            unsafe {
                let s = (self.api().enter_initialization_mode)(self.c, 0, 0.0, 0.0, 0, 0.0);
                if s != FMI3_OK {
                    return s;
                }
                (self.api().exit_initialization_mode)(self.c)
            }
        }

        /// The values of the FMU's value references `vrs` (an array's: all its elements).
        pub fn get(&self, vrs: &[u32]) -> (fmi3Status, Vec<f64>) {
            let mut out = vec![0.0; self.fmu.n_values(vrs)];
            let s = unsafe {
                (self.api().get_float64)(
                    self.c,
                    vrs.as_ptr(),
                    vrs.len(),
                    out.as_mut_ptr(),
                    out.len(),
                )
            };
            (s, out)
        }

        pub fn set(&self, vrs: &[u32], vals: &[f64]) -> fmi3Status {
            unsafe {
                (self.api().set_float64)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len())
            }
        }

        pub fn step(&self, t: f64, h: f64) -> fmi3Status {
            let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            let f = self.api().do_step.expect("fmi3DoStep");
            unsafe { f(self.c, t, h, 1, &mut e, &mut term, &mut early, &mut last) }
        }

        /// Runs `n` steps of `h` from `t0`, returning all outputs after each step.
        pub fn run(&self, t0: f64, h: f64, n: usize) -> Vec<Vec<f64>> {
            let outs = self.fmu.outputs();
            (0..n)
                .map(|k| {
                    assert_eq!(
                        self.step(t0 + k as f64 * h, h),
                        FMI3_OK,
                        "{}: fmi3DoStep {k}: {:?}",
                        self.fmu.name,
                        self.last_error()
                    );
                    self.get(&outs).1
                })
                .collect()
        }

        pub fn last_error(&self) -> Option<String> {
            self.log
                .messages
                .lock()
                .unwrap()
                .iter()
                .rev()
                .find(|m| m.status == FMI3_ERROR)
                .map(|m| m.message.clone())
        }
    }

    impl Drop for Inst<'_> {
        fn drop(&mut self) {
            unsafe { (self.fmu.api.free_instance)(self.c) }
        }
    }
}
