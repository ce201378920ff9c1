//! Parameter sweeps: one scenario run per parameter point, in parallel on all cores (rayon),
//! each run's results streamed to its own CSV, with an index of the points. The analysis
//! (bifurcation diagrams, Poincaré maps) reads them afterwards.

use crate::scenario::Plan;
use rayon::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// One point's outcome.
#[derive(Clone, Debug)]
pub struct PointResult {
    pub index: usize,
    pub value: f64,
    pub file: PathBuf,
    pub error: Option<String>,
}

/// The values `from`, …, `to` in `count` equal steps.
pub fn linspace(from: f64, to: f64, count: usize) -> Vec<f64> {
    match count {
        0 => Vec::new(),
        1 => vec![from],
        n => (0..n)
            .map(|k| from + (to - from) * k as f64 / (n - 1) as f64)
            .collect(),
    }
}

/// Runs the plan once per value of `parameter` (`instance.variable`), writing
/// `dir/point_<k>.csv` and `dir/index.csv` (k, value, file, error). A failing point is
/// recorded with its error; the others go on. `progress(done)` after each point.
pub fn run(
    plan: &Plan,
    parameter: &str,
    values: &[f64],
    dir: &Path,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<PointResult>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    // Check the parameter once, before any run.
    plan.override_start(parameter, values.first().copied().unwrap_or(0.0))?;
    let done = AtomicUsize::new(0);
    let results: Vec<PointResult> = values
        .par_iter()
        .enumerate()
        .map(|(index, &value)| {
            let file = dir.join(format!("point_{index:04}.csv"));
            let error = plan
                .override_start(parameter, value)
                .and_then(|o| crate::run_with(plan, &[o], &file, &mut |_| {}))
                .err();
            progress(done.fetch_add(1, Ordering::Relaxed) + 1);
            PointResult {
                index,
                value,
                file,
                error,
            }
        })
        .collect();
    let index_path = dir.join("index.csv");
    let mut f =
        std::fs::File::create(&index_path).map_err(|e| format!("{}: {e}", index_path.display()))?;
    let line = |f: &mut std::fs::File, s: String| {
        f.write_all(s.as_bytes())
            .map_err(|e| format!("{}: {e}", index_path.display()))
    };
    line(&mut f, format!("point,{parameter},file,error\n"))?;
    for r in &results {
        let err = r.error.as_deref().unwrap_or("").replace(['"', '\n'], "'");
        let name = r
            .file
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        line(
            &mut f,
            format!("{},{:?},{name},\"{err}\"\n", r.index, r.value),
        )?;
    }
    Ok(results)
}
