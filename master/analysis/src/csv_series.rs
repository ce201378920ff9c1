//! Reader of results CSV files: ours (`time [s]`, `instance.variable [unit]`, one row per
//! communication point) or any other tool's CSV with a time column (fmpy's `time`, a header of
//! `name (unit)`, …). Columns come by name with their units; a non-uniform time column (variable
//! steps, event points, duplicated event times) is resampled linearly onto a uniform grid, and
//! the series says so in [`Series::resampled`].

use std::fmt;
use std::io::Read;
use std::path::Path;

/// One value column.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// The name without the unit, e.g. `tool.omega`.
    pub name: String,
    /// The unit from the header (`[rad/s]` or `(rad/s)`), if any.
    pub unit: Option<String>,
    pub values: Vec<f64>,
}

impl Column {
    /// `name [unit]`, or the name alone: an axis label.
    pub fn label(&self) -> String {
        match &self.unit {
            Some(u) => format!("{} [{u}]", self.name),
            None => self.name.clone(),
        }
    }
}

/// How a non-uniform time column was resampled.
#[derive(Debug, Clone, PartialEq)]
pub struct Resampled {
    /// Rows in the file.
    pub original_rows: usize,
    /// Smallest and largest positive step in the file, s.
    pub min_step: f64,
    pub max_step: f64,
    /// Uniform step used (the median step of the file), s.
    pub dt: f64,
    /// Rows after resampling.
    pub rows: usize,
}

impl fmt::Display for Resampled {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "time column not uniform (steps {:e}..{:e} s over {} rows): resampled linearly to {} rows at dt = {:e} s",
            self.min_step, self.max_step, self.original_rows, self.rows, self.dt
        )
    }
}

/// A table of series on a uniform time grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Name of the time column as in the file (without unit).
    pub time_name: String,
    pub time_unit: Option<String>,
    /// Uniform time, s (or the file's time unit).
    pub time: Vec<f64>,
    /// Sampling interval.
    pub dt: f64,
    pub columns: Vec<Column>,
    /// `Some` when the file's time column was not uniform and the columns were resampled.
    pub resampled: Option<Resampled>,
}

/// What went wrong reading a results file.
#[derive(Debug)]
pub enum CsvError {
    Io(std::io::Error),
    Csv(csv::Error),
    /// A header or structure problem.
    Format(String),
    /// A cell that is not a number: line (1-based, the header is line 1), column name, text.
    Value {
        line: u64,
        column: String,
        text: String,
    },
    /// No column of that name; the names there are.
    NoColumn {
        name: String,
        available: Vec<String>,
    },
}

impl fmt::Display for CsvError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CsvError::Io(e) => write!(f, "{e}"),
            CsvError::Csv(e) => write!(f, "{e}"),
            CsvError::Format(m) => write!(f, "{m}"),
            CsvError::Value { line, column, text } => {
                write!(f, "line {line}, column {column}: not a number: {text:?}")
            }
            CsvError::NoColumn { name, available } => {
                write!(f, "no column {name:?}; columns: {}", available.join(", "))
            }
        }
    }
}

impl std::error::Error for CsvError {}

impl From<std::io::Error> for CsvError {
    fn from(e: std::io::Error) -> Self {
        CsvError::Io(e)
    }
}

impl From<csv::Error> for CsvError {
    fn from(e: csv::Error) -> Self {
        CsvError::Csv(e)
    }
}

/// Split a header cell into name and unit: `omega [rad/s]`, `omega (rad/s)`, or `omega`.
pub fn split_header(cell: &str) -> (String, Option<String>) {
    let cell = cell.trim().trim_start_matches('\u{feff}').trim();
    for (open, close) in [('[', ']'), ('(', ')')] {
        if let Some(stripped) = cell.strip_suffix(close) {
            if let Some(pos) = stripped.rfind(open) {
                let name = stripped[..pos].trim();
                if !name.is_empty() {
                    let unit = stripped[pos + open.len_utf8()..].trim();
                    return (
                        name.to_string(),
                        Some(unit.to_string()).filter(|u| !u.is_empty()),
                    );
                }
            }
        }
    }
    (cell.to_string(), None)
}

fn is_time_name(name: &str) -> bool {
    matches!(
        name.to_ascii_lowercase().as_str(),
        "time" | "t" | "times" | "zeit" | "time_s"
    )
}

fn parse_cell(text: &str) -> Option<f64> {
    let s = text.trim();
    match s.to_ascii_lowercase().as_str() {
        "true" => Some(1.0),
        "false" => Some(0.0),
        "" => Some(f64::NAN),
        "nan" => Some(f64::NAN),
        "inf" | "+inf" | "infinity" => Some(f64::INFINITY),
        "-inf" | "-infinity" => Some(f64::NEG_INFINITY),
        _ => s.parse().ok(),
    }
}

impl Series {
    /// Read a results file.
    pub fn read(path: impl AsRef<Path>) -> Result<Series, CsvError> {
        let path = path.as_ref();
        // Opening a FIFO would block until a writer comes, a device would never end: only a
        // regular file (or a symbolic link to one) is read.
        let meta = std::fs::metadata(path)
            .map_err(|e| CsvError::Format(format!("{}: {e}", path.display())))?;
        if !meta.is_file() {
            return Err(CsvError::Format(format!(
                "{}: not a regular file (a results CSV is read from a file, not a FIFO, device or folder)",
                path.display()
            )));
        }
        let file = std::fs::File::open(path)
            .map_err(|e| CsvError::Format(format!("{}: {e}", path.display())))?;
        Series::from_reader(file).map_err(|e| match e {
            CsvError::Io(_) | CsvError::Csv(_) | CsvError::Format(_) | CsvError::Value { .. } => {
                CsvError::Format(format!("{}: {e}", path.display()))
            }
            other => other,
        })
    }

    /// Read CSV text. The time column is the one named `time` (or `t`), any unit; else the first.
    pub fn from_reader<R: Read>(reader: R) -> Result<Series, CsvError> {
        let mut rdr = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            // Ragged rows reach the check below, which names the line and the cell counts.
            .flexible(true)
            .from_reader(reader);
        let headers: Vec<(String, Option<String>)> =
            rdr.headers()?.iter().map(split_header).collect();
        if headers.len() < 2 {
            return Err(CsvError::Format(format!(
                "need a time column and at least one value column, header has {} column(s)",
                headers.len()
            )));
        }
        let time_index = headers
            .iter()
            .position(|(n, _)| is_time_name(n))
            .unwrap_or(0);
        let mut raw: Vec<Vec<f64>> = vec![Vec::new(); headers.len()];
        for record in rdr.records() {
            let record = record?;
            let line = record.position().map(|p| p.line()).unwrap_or(0);
            if record.len() != headers.len() {
                return Err(CsvError::Format(format!(
                    "line {line}: {} cells, the header has {}",
                    record.len(),
                    headers.len()
                )));
            }
            for (j, cell) in record.iter().enumerate() {
                let v = parse_cell(cell).ok_or_else(|| CsvError::Value {
                    line,
                    column: headers[j].0.clone(),
                    text: cell.to_string(),
                })?;
                raw[j].push(v);
            }
        }
        let time = raw[time_index].clone();
        if time.len() < 2 {
            return Err(CsvError::Format(format!(
                "{} data row(s): need at least 2",
                time.len()
            )));
        }
        if let Some(i) = time.iter().position(|t| !t.is_finite()) {
            return Err(CsvError::Format(format!(
                "time is not a finite number in data row {}",
                i + 1
            )));
        }
        if let Some(i) = (1..time.len()).find(|&i| time[i] < time[i - 1]) {
            return Err(CsvError::Format(format!(
                "time decreases at data row {}: {} after {}",
                i + 1,
                time[i],
                time[i - 1]
            )));
        }
        let columns_raw: Vec<Column> = headers
            .iter()
            .zip(raw)
            .enumerate()
            .filter(|(j, _)| *j != time_index)
            .map(|(_, ((name, unit), values))| Column {
                name: name.clone(),
                unit: unit.clone(),
                values,
            })
            .collect();
        let (time_name, time_unit) = headers[time_index].clone();
        let (grid, dt, resampled) = uniform_grid(&time)?;
        let columns = match &resampled {
            None => columns_raw,
            Some(_) => columns_raw
                .into_iter()
                .map(|c| Column {
                    values: resample(&time, &c.values, &grid),
                    ..c
                })
                .collect(),
        };
        Ok(Series {
            time_name,
            time_unit,
            time: grid,
            dt,
            columns,
            resampled,
        })
    }

    /// The column of this name: the full header (`tool.omega [rad/s]`), the name without unit
    /// (`tool.omega`), or, when only one column has it, the variable without its instance
    /// (`omega`).
    pub fn column(&self, name: &str) -> Result<&Column, CsvError> {
        let (bare, _) = split_header(name);
        if let Some(c) = self.columns.iter().find(|c| c.name == bare) {
            return Ok(c);
        }
        let suffix: Vec<&Column> = self
            .columns
            .iter()
            .filter(|c| c.name.rsplit_once('.').map(|(_, v)| v) == Some(bare.as_str()))
            .collect();
        if suffix.len() == 1 {
            return Ok(suffix[0]);
        }
        Err(CsvError::NoColumn {
            name: name.to_string(),
            available: self.names(),
        })
    }

    /// The values of a column (see [`Series::column`]).
    pub fn values(&self, name: &str) -> Result<&[f64], CsvError> {
        Ok(&self.column(name)?.values)
    }

    /// Names of the value columns, with their units: `name [unit]`.
    pub fn names(&self) -> Vec<String> {
        self.columns.iter().map(Column::label).collect()
    }

    /// Label of the time axis: `time [s]`.
    pub fn time_label(&self) -> String {
        match &self.time_unit {
            Some(u) => format!("{} [{u}]", self.time_name),
            None => self.time_name.clone(),
        }
    }
}

/// Relative deviation of a step from the nominal below which sampling counts as uniform: the
/// times of a fixed-step run, printed in shortest round-trip form, agree to ~1e-12.
const UNIFORM_TOLERANCE: f64 = 1e-6;

/// The uniform grid for `time`: itself when uniform, else a grid at the median step.
/// Resampling may make at most this many times the file's rows.
pub const MAX_RESAMPLE_FACTOR: usize = 16;

fn uniform_grid(time: &[f64]) -> Result<(Vec<f64>, f64, Option<Resampled>), CsvError> {
    let n = time.len();
    let (t0, t_end) = (time[0], time[n - 1]);
    if t_end <= t0 {
        return Err(CsvError::Format("time does not advance".into()));
    }
    let nominal = (t_end - t0) / (n - 1) as f64;
    let uniform = time
        .windows(2)
        .all(|w| ((w[1] - w[0]) - nominal).abs() <= UNIFORM_TOLERANCE * nominal);
    if uniform {
        return Ok((time.to_vec(), nominal, None));
    }
    let mut steps: Vec<f64> = time
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|h| *h > 0.0)
        .collect();
    steps.sort_by(f64::total_cmp);
    let median = steps[steps.len() / 2];
    let intervals = ((t_end - t0) / median).round().max(1.0);
    // A few tiny steps among large ones would make the median grid enormous: at most
    // MAX_RESAMPLE_FACTOR times the file's rows.
    let cap = (MAX_RESAMPLE_FACTOR * n) as f64;
    if intervals > cap {
        return Err(CsvError::Format(format!(
            "time column not uniform (steps {:e}..{:e} s over {n} rows): its median step {median:e} s would resample it to {intervals:e} rows, more than {MAX_RESAMPLE_FACTOR}× the file's",
            steps[0],
            steps[steps.len() - 1]
        )));
    }
    let intervals = intervals as usize;
    let dt = (t_end - t0) / intervals as f64;
    let grid: Vec<f64> = (0..=intervals).map(|k| t0 + k as f64 * dt).collect();
    let note = Resampled {
        original_rows: n,
        min_step: steps[0],
        max_step: steps[steps.len() - 1],
        dt,
        rows: grid.len(),
    };
    Ok((grid, dt, Some(note)))
}

/// Linear interpolation of `(time, values)` at `grid`; at a repeated time (an event) the later
/// value holds from that time on.
fn resample(time: &[f64], values: &[f64], grid: &[f64]) -> Vec<f64> {
    let n = time.len();
    grid.iter()
        .map(|&tq| {
            let j = time.partition_point(|&t| t <= tq);
            if j == 0 {
                values[0]
            } else if j == n {
                values[n - 1]
            } else {
                let (ta, tb) = (time[j - 1], time[j]);
                let f = (tq - ta) / (tb - ta);
                values[j - 1] + f * (values[j] - values[j - 1])
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const OURS: &str = "time [s],tool.omega [rad/s],tool.T_top [N.m],bit.contact [1]\n\
        0.0,0.0,1.5,false\n\
        0.1,0.5,1.25,true\n\
        0.2,1.0,1.0,true\n\
        0.30000000000000004,1.5,0.75,false\n";

    #[test]
    fn reads_our_results_with_units() {
        let s = Series::from_reader(OURS.as_bytes()).unwrap();
        assert_eq!(s.time_label(), "time [s]");
        assert_eq!(s.time.len(), 4);
        assert!((s.dt - 0.1).abs() < 1e-12);
        assert!(s.resampled.is_none());
        assert_eq!(
            s.names(),
            ["tool.omega [rad/s]", "tool.T_top [N.m]", "bit.contact [1]"]
        );
        let c = s.column("tool.omega").unwrap();
        assert_eq!(c.unit.as_deref(), Some("rad/s"));
        assert_eq!(c.values, [0.0, 0.5, 1.0, 1.5]);
        assert_eq!(s.values("tool.T_top [N.m]").unwrap()[3], 0.75);
        assert_eq!(s.values("contact").unwrap(), [0.0, 1.0, 1.0, 0.0]);
        let err = s.column("omega_b").unwrap_err().to_string();
        assert!(
            err.contains("omega_b") && err.contains("tool.omega [rad/s]"),
            "{err}"
        );
    }

    #[test]
    fn reads_another_tools_csv_and_resamples_non_uniform_time() {
        // Variable steps and an event at t = 0.5 (two rows with the same time).
        let text = "x (m),time,\"v, measured (m/s)\"\n\
            0,0,1\n1,0.25,1\n2,0.5,1\n2,0.5,-1\n1.5,1.0,-1\n";
        let s = Series::from_reader(text.as_bytes()).unwrap();
        assert_eq!(s.time_name, "time");
        assert_eq!(s.time_unit, None);
        let note = s
            .resampled
            .as_ref()
            .expect("non-uniform time must be resampled");
        assert_eq!(note.original_rows, 5);
        assert!((note.dt - 0.25).abs() < 1e-12);
        assert_eq!(s.time, [0.0, 0.25, 0.5, 0.75, 1.0]);
        assert!(note.to_string().contains("resampled"));
        assert_eq!(s.column("x").unwrap().unit.as_deref(), Some("m"));
        assert_eq!(s.values("x").unwrap(), [0.0, 1.0, 2.0, 1.75, 1.5]);
        // At the event time the later value holds.
        assert_eq!(
            s.values("v, measured").unwrap(),
            [1.0, 1.0, -1.0, -1.0, -1.0]
        );
    }

    #[test]
    fn reads_a_file_and_reports_bad_cells() {
        let path = std::env::temp_dir().join(format!("drillcosim_csv_{}.csv", std::process::id()));
        std::fs::write(&path, OURS).unwrap();
        let s = Series::read(&path).unwrap();
        assert_eq!(s.columns.len(), 3);
        std::fs::write(&path, "time [s],a [m]\n0,1\n0.1,x\n").unwrap();
        let err = Series::read(&path).unwrap_err().to_string();
        std::fs::remove_file(&path).ok();
        assert!(err.contains("line 3") && err.contains("column a"), "{err}");
        assert_eq!(
            split_header("a.b [N.m]"),
            ("a.b".into(), Some("N.m".into()))
        );
        assert_eq!(split_header("q[1] [1]"), ("q[1]".into(), Some("1".into())));
        assert_eq!(split_header("omega"), ("omega".into(), None));
    }
}
