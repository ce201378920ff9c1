//! Results streamed to CSV: one row per recorded communication point, written as it comes, so
//! memory stays constant however long the run and a failed run keeps what it produced.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

/// Receives the recorded values at each recorded communication point.
pub trait Observer {
    fn record(&mut self, t: f64, values: &[f64]) -> Result<(), String>;
    /// Called once at the end, successful or not.
    fn finish(&mut self) -> Result<(), String> {
        Ok(())
    }
}

pub struct CsvRecorder {
    path: PathBuf,
    out: csv::Writer<BufWriter<File>>,
    row: Vec<String>,
    pub rows: usize,
}

impl CsvRecorder {
    pub fn create(path: &Path, headers: &[String]) -> Result<Self, String> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut out = csv::Writer::from_writer(BufWriter::new(file));
        let mut head = vec!["time [s]".to_string()];
        head.extend(headers.iter().cloned());
        out.write_record(&head)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(CsvRecorder {
            path: path.to_path_buf(),
            out,
            row: Vec::new(),
            rows: 0,
        })
    }
}

impl Observer for CsvRecorder {
    fn record(&mut self, t: f64, values: &[f64]) -> Result<(), String> {
        self.row.clear();
        // `{:?}` is the shortest text that reads back as the same f64.
        self.row.push(format!("{t:?}"));
        self.row.extend(values.iter().map(|x| format!("{x:?}")));
        self.out
            .write_record(&self.row)
            .map_err(|e| format!("{}: {e}", self.path.display()))?;
        self.rows += 1;
        Ok(())
    }

    fn finish(&mut self) -> Result<(), String> {
        self.out
            .flush()
            .map_err(|e| format!("{}: {e}", self.path.display()))
    }
}
