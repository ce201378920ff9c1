//! Results streamed to CSV: one row per recorded communication point, written as it comes, so
//! memory stays constant however long the run and a failed run keeps what it produced.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Receives the recorded values at each recorded communication point.
pub trait Observer {
    fn record(&mut self, t: f64, values: &[f64]) -> Result<(), String>;
    /// The String columns' values of the row [`Observer::record`] receives next, in column
    /// order (their numbers in `values` are NaN). Called only when String columns are recorded.
    fn record_texts(&mut self, _texts: &[String]) -> Result<(), String> {
        Ok(())
    }
    /// Called once at the end, successful or not.
    fn finish(&mut self) -> Result<(), String> {
        Ok(())
    }
}

pub struct CsvRecorder {
    path: PathBuf,
    out: BufWriter<File>,
    number: ryu::Buffer,
    /// Columns of Integer, Enumeration and Boolean variables, written as integers.
    integer: Vec<bool>,
    /// Columns of String variables, and the texts of the next row.
    text: Vec<bool>,
    texts: Vec<String>,
    pub rows: usize,
}

impl CsvRecorder {
    pub fn create(path: &Path, headers: &[String]) -> Result<Self, String> {
        let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        // A results file is a .csv: a typo must not overwrite a scenario or an FMU.
        if !path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("csv"))
        {
            return Err(err(
                &"a results file must end in .csv (refusing to overwrite anything else)",
            ));
        }
        if let Ok(meta) = std::fs::metadata(path) {
            if !meta.is_file() {
                return Err(err(&"exists and is not a regular file"));
            }
        }
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let file = File::create(path).map_err(|e| err(&e))?;
        let mut out = BufWriter::with_capacity(1 << 16, file);
        // The header through the csv crate (names may need quoting); rows are plain numbers.
        let mut head = csv::Writer::from_writer(Vec::new());
        head.write_field("time [s]").map_err(|e| err(&e))?;
        head.write_record(headers).map_err(|e| err(&e))?;
        let bytes = head.into_inner().map_err(|e| err(&e.to_string()))?;
        out.write_all(&bytes).map_err(|e| err(&e))?;
        Ok(CsvRecorder {
            path: path.to_path_buf(),
            out,
            number: ryu::Buffer::new(),
            integer: Vec::new(),
            text: Vec::new(),
            texts: Vec::new(),
            rows: 0,
        })
    }

    /// Marks the value columns (after time) that hold integers: `3`, not `3.0`.
    pub fn integer_columns(mut self, integer: Vec<bool>) -> Self {
        self.integer = integer;
        self
    }

    /// Marks the value columns that hold String variables' texts (quoted as CSV needs).
    pub fn text_columns(mut self, text: Vec<bool>) -> Self {
        self.text = text;
        self
    }
}

impl Observer for CsvRecorder {
    fn record_texts(&mut self, texts: &[String]) -> Result<(), String> {
        self.texts.clear();
        self.texts.extend(texts.iter().map(|t| csv_field(t)));
        Ok(())
    }

    fn record(&mut self, t: f64, values: &[f64]) -> Result<(), String> {
        let mut w = |bytes: &[u8]| self.out.write_all(bytes);
        // Ryū: the shortest text that reads back as the same f64, without allocating.
        let mut result = Ok(());
        let mut int_text = String::new();
        let mut texts = self.texts.iter();
        for (i, &x) in std::iter::once(&t).chain(values).enumerate() {
            let text = if i > 0 && self.text.get(i - 1) == Some(&true) {
                texts.next().map_or("", String::as_str)
            } else if i > 0 && self.integer.get(i - 1) == Some(&true) {
                // FMI Integers and Booleans are exact in f64.
                int_text.clear();
                std::fmt::Write::write_fmt(&mut int_text, format_args!("{}", x as i64))
                    .expect("writing to a String");
                int_text.as_str()
            } else if x.is_finite() {
                self.number.format_finite(x)
            } else if x.is_nan() {
                "NaN"
            } else if x > 0.0 {
                "inf"
            } else {
                "-inf"
            };
            result = result
                .and(if i > 0 { w(b",") } else { Ok(()) })
                .and(w(text.as_bytes()));
        }
        result
            .and(w(b"\n"))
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

/// A text as one CSV field: quoted (quotes doubled) where it holds a comma, quote or line break.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}
