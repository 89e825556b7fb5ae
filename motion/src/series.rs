//! Reading time series from CSV and putting them on the 1 ms grid.
//!
//! Recorded data is messy: timestamps are irregular, rows repeat, the logger pauses. Reading
//! keeps the rows whose time moves forward, drops and counts repeated or backward timestamps,
//! and [`resample`] interpolates linearly onto the grid, counting the gaps it had to bridge. The
//! [`ResampleReport`] says all of it, so a replay never silently changes the data.

use std::path::{Path, PathBuf};

/// Why a trajectory file could not be used.
#[derive(Debug, thiserror::Error)]
pub enum TrajectoryError {
    /// The file could not be opened or read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// The CSV structure is broken (unequal rows, bad UTF-8).
    #[error("{path}: line {line}: malformed CSV: {message}")]
    Malformed {
        /// File.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// What the CSV reader said.
        message: String,
    },
    /// A column the replay needs is not in the header.
    #[error("{path}: no column `{column}` in the header (columns: {available})")]
    MissingColumn {
        /// File.
        path: PathBuf,
        /// Missing column.
        column: String,
        /// The header, comma-separated.
        available: String,
    },
    /// A cell is not a finite number.
    #[error("{path}: line {line}, column `{column}`: `{text}` is not a finite number")]
    BadNumber {
        /// File.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// Column name.
        column: String,
        /// Cell text.
        text: String,
    },
    /// A row's time is further from the first row's than a replay may span.
    #[error(
        "{path}: line {line}: {seconds:.3e} s after the first row; a replay is held in memory at 1 kHz and may span at most {} h",
        MAX_SPAN_S / 3600.0
    )]
    TooLong {
        /// File.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// Its time after the first row's, s.
        seconds: f64,
    },
    /// Too few usable rows.
    #[error("{path}: {rows} usable row(s){group}; at least 2 are needed")]
    TooShort {
        /// File.
        path: PathBuf,
        /// Usable rows.
        rows: usize,
        /// Which group was selected, if any.
        group: String,
    },
    /// A setting of the loader is out of range.
    #[error("invalid replay option: {0}")]
    InvalidOption(String),
}

/// What reading and resampling did to the data.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ResampleReport {
    /// Data rows in the file (of the selected group).
    pub rows_read: usize,
    /// Rows used.
    pub rows_used: usize,
    /// Rows dropped because their timestamp repeated the previous one.
    pub repeated_timestamps: usize,
    /// Rows dropped because their timestamp went backwards.
    pub backward_timestamps: usize,
    /// Intervals longer than the gap threshold that interpolation bridged.
    pub gaps: usize,
    /// Longest interval between used rows, ms.
    pub longest_interval_ms: f64,
    /// Median interval between used rows, ms.
    pub median_interval_ms: f64,
    /// Whether the used rows were not already exactly on the grid.
    pub irregular: bool,
    /// Points on the output grid.
    pub grid_points: usize,
    /// Grid period, ns.
    pub period_ns: u64,
}

impl core::fmt::Display for ResampleReport {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{} of {} rows used (median interval {:.3} ms), put on the {} ms grid by linear interpolation: {} points",
            self.rows_used,
            self.rows_read,
            self.median_interval_ms,
            self.period_ns as f64 / 1e6,
            self.grid_points
        )?;
        if !self.irregular {
            write!(f, " (already on the grid, values unchanged)")?;
        }
        if self.repeated_timestamps > 0 {
            write!(f, "; {} repeated timestamps dropped", self.repeated_timestamps)?;
        }
        if self.backward_timestamps > 0 {
            write!(f, "; {} backward timestamps dropped", self.backward_timestamps)?;
        }
        if self.gaps > 0 {
            write!(f, "; {} gaps bridged (longest {:.1} ms)", self.gaps, self.longest_interval_ms)?;
        }
        Ok(())
    }
}

/// Which rows and columns to read.
#[derive(Debug, Clone)]
pub struct CsvSelection<'a> {
    /// Candidate names of the time column, seconds; the first present is used.
    pub time_columns: &'a [&'a str],
    /// Multiply timestamps by this (a recording whose true rate differs from its nominal one).
    pub time_scale: f64,
    /// Columns to read; `None` entries in the result where a column is absent.
    pub columns: &'a [&'a str],
    /// Column naming the recording (`run`, `rec`) and the value to keep; `None` keeps the first.
    pub group_columns: &'a [&'a str],
    /// The group to keep.
    pub group: Option<i64>,
}

/// Rows read from a CSV file.
#[derive(Debug, Clone)]
pub struct CsvSeries {
    /// Timestamps, ns since the first used row, strictly increasing.
    pub t_ns: Vec<u64>,
    /// One row of values per timestamp; `NaN` where a column was absent (see `present`).
    pub rows: Vec<Vec<f64>>,
    /// Whether each requested column was in the header.
    pub present: Vec<bool>,
    /// The group that was kept, if the file has a group column.
    pub group: Option<i64>,
    /// Counts for the report.
    pub report: ResampleReport,
}

fn parse_cell(path: &Path, line: u64, column: &str, text: &str) -> Result<f64, TrajectoryError> {
    let v: f64 = text.trim().parse().map_err(|_| TrajectoryError::BadNumber {
        path: path.to_path_buf(),
        line,
        column: column.to_string(),
        text: text.to_string(),
    })?;
    if !v.is_finite() {
        return Err(TrajectoryError::BadNumber {
            path: path.to_path_buf(),
            line,
            column: column.to_string(),
            text: text.to_string(),
        });
    }
    Ok(v)
}

/// The longest a series may span, s: every consumer resamples it to 1 kHz in memory (about
/// 150 bytes a slot, so 1 h is some 540 MB; the 12 h allowed before 2026-12-23 let a file of
/// two rows ask for 6 GiB); beyond it a time is refused, not saturated. A longer motion is
/// replayed in parts.
pub const MAX_SPAN_S: f64 = 3600.0;

/// Reads the selected columns of `path`. Rows whose timestamp does not move forward are dropped
/// and counted; any unparsable cell is an error naming its line and column.
pub fn read_csv(path: &Path, sel: &CsvSelection<'_>) -> Result<CsvSeries, TrajectoryError> {
    let file = std::fs::File::open(path).map_err(|source| TrajectoryError::Io { path: path.to_path_buf(), source })?;
    read_csv_from(std::io::BufReader::new(file), path, sel)
}

/// [`read_csv`] of bytes from `input`; `path` only names them in errors.
pub fn read_csv_from(
    input: impl std::io::Read,
    path: &Path,
    sel: &CsvSelection<'_>,
) -> Result<CsvSeries, TrajectoryError> {
    if !(sel.time_scale.is_finite() && sel.time_scale > 0.0) {
        return Err(TrajectoryError::InvalidOption(format!("time scale must be positive, got {}", sel.time_scale)));
    }
    let mut reader = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(input);
    let malformed = |e: csv::Error| TrajectoryError::Malformed {
        path: path.to_path_buf(),
        line: e.position().map_or(0, |p| p.line()),
        message: e.to_string(),
    };
    let header = reader.headers().map_err(malformed)?.clone();
    let find = |name: &str| header.iter().position(|h| h == name);
    let available = || header.iter().collect::<Vec<_>>().join(",");
    let Some((time_idx, time_name)) = sel.time_columns.iter().find_map(|n| find(n).map(|i| (i, *n))) else {
        return Err(TrajectoryError::MissingColumn {
            path: path.to_path_buf(),
            column: sel.time_columns.join("` or `"),
            available: available(),
        });
    };
    let col_idx: Vec<Option<usize>> = sel.columns.iter().map(|c| find(c)).collect();
    let group_idx = sel.group_columns.iter().find_map(|n| find(n).map(|i| (i, *n)));

    let mut out = CsvSeries {
        t_ns: Vec::new(),
        rows: Vec::new(),
        present: col_idx.iter().map(Option::is_some).collect(),
        group: sel.group,
        report: ResampleReport::default(),
    };
    let mut t0: Option<f64> = None;
    let mut record = csv::StringRecord::new();
    loop {
        match reader.read_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {}
            Err(e) => return Err(malformed(e)),
        }
        let line = record.position().map_or(0, |p| p.line());
        if let Some((gi, gname)) = group_idx {
            let g = parse_cell(path, line, gname, record.get(gi).unwrap_or(""))?;
            let g = g as i64;
            match out.group {
                None => out.group = Some(g),
                Some(keep) if keep != g => continue,
                Some(_) => {}
            }
        }
        out.report.rows_read += 1;
        let t_s = parse_cell(path, line, time_name, record.get(time_idx).unwrap_or(""))? * sel.time_scale;
        let start = *t0.get_or_insert(t_s);
        let Some(t_ns) = out.time_of_row(t_s - start, path, line)? else { continue };
        let mut row = Vec::with_capacity(col_idx.len());
        for (k, idx) in col_idx.iter().enumerate() {
            row.push(match idx {
                Some(i) => parse_cell(path, line, sel.columns[k], record.get(*i).unwrap_or(""))?,
                None => f64::NAN,
            });
        }
        out.t_ns.push(t_ns);
        out.rows.push(row);
    }
    out.report.rows_used = out.t_ns.len();
    if out.t_ns.len() < 2 {
        let group = out.group.map(|g| format!(" in group {g}")).unwrap_or_default();
        return Err(TrajectoryError::TooShort { path: path.to_path_buf(), rows: out.t_ns.len(), group });
    }
    Ok(out)
}

impl CsvSeries {
    /// A row's time since the first, ns, if the row is kept: one that does not move forward is
    /// dropped and counted (a repeated or a backward timestamp); one past [`MAX_SPAN_S`] is an
    /// error.
    fn time_of_row(&mut self, rel_s: f64, path: &Path, line: u64) -> Result<Option<u64>, TrajectoryError> {
        if rel_s < 0.0 {
            self.report.backward_timestamps += 1;
            return Ok(None);
        }
        if rel_s > MAX_SPAN_S {
            return Err(TrajectoryError::TooLong { path: path.to_path_buf(), line, seconds: rel_s });
        }
        let t_ns = (rel_s * 1e9).round() as u64;
        match self.t_ns.last() {
            Some(&last) if t_ns == last => {
                self.report.repeated_timestamps += 1;
                Ok(None)
            }
            Some(&last) if t_ns < last => {
                self.report.backward_timestamps += 1;
                Ok(None)
            }
            _ => Ok(Some(t_ns)),
        }
    }
}

/// Interpolates `series` linearly onto a grid of `period_ns` from its first timestamp to its
/// last. Intervals longer than `gap_ns` are bridged and counted as gaps.
pub fn resample(series: &CsvSeries, period_ns: u64, gap_ns: u64) -> (Vec<Vec<f64>>, ResampleReport) {
    let mut report = series.report.clone();
    report.period_ns = period_ns;
    let t = &series.t_ns;
    let mut intervals: Vec<u64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    report.gaps = intervals.iter().filter(|d| **d > gap_ns).count();
    report.irregular = intervals.iter().any(|d| *d != period_ns);
    intervals.sort_unstable();
    report.longest_interval_ms = intervals.last().copied().unwrap_or(0) as f64 / 1e6;
    report.median_interval_ms = intervals.get(intervals.len() / 2).copied().unwrap_or(0) as f64 / 1e6;

    let end = *t.last().unwrap_or(&0);
    let points = (end / period_ns) as usize + 1;
    let mut out = Vec::with_capacity(points);
    let mut i = 0usize;
    for k in 0..points {
        let tk = k as u64 * period_ns;
        while i + 1 < t.len() && t[i + 1] <= tk {
            i += 1;
        }
        if t[i] == tk || i + 1 >= t.len() {
            out.push(series.rows[i].clone());
            continue;
        }
        let w = (tk - t[i]) as f64 / (t[i + 1] - t[i]) as f64;
        let (a, b) = (&series.rows[i], &series.rows[i + 1]);
        out.push(a.iter().zip(b.iter()).map(|(x, y)| x + (y - x) * w).collect());
    }
    report.grid_points = out.len();
    (out, report)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    /// A file holding `text`, removed when the returned path is dropped.
    fn write(name: &str, text: &str) -> tempfile::TempPath {
        let mut f = tempfile::Builder::new().prefix(name).suffix(".csv").tempfile().expect("temp file");
        f.write_all(text.as_bytes()).expect("write");
        f.into_temp_path()
    }

    const SEL: CsvSelection<'static> = CsvSelection {
        time_columns: &["t_s"],
        time_scale: 1.0,
        columns: &["a", "b"],
        group_columns: &["run"],
        group: None,
    };

    #[test]
    fn irregular_rows_repeats_and_gaps_are_handled_and_reported() {
        let p = write("irregular.csv", "t_s,a\n0,0\n0.0015,1.5\n0.0015,9\n0.001,7\n0.003,3\n0.020,20\n");
        let s = read_csv(&p, &SEL).expect("readable");
        assert_eq!(s.present, vec![true, false]);
        assert_eq!(s.report.repeated_timestamps, 1);
        assert_eq!(s.report.backward_timestamps, 1);
        let (rows, report) = resample(&s, 1_000_000, 10_000_000);
        assert_eq!(report.grid_points, 21);
        assert_eq!(report.gaps, 1);
        assert!(report.irregular);
        assert!((rows[1][0] - 1.0).abs() < 1e-12);
        assert!((rows[2][0] - 2.0).abs() < 1e-12);
        assert!((rows[10][0] - 10.0).abs() < 1e-12);
        assert!(rows[5][1].is_nan(), "absent column stays NaN");
        let text = report.to_string();
        assert!(text.contains("1 repeated") && text.contains("1 gaps bridged"), "{text}");
    }

    #[test]
    fn rows_on_the_grid_pass_unchanged() {
        let p = write("grid.csv", "t_s,a,b\n0,0.1,0.2\n0.001,0.30000000000000004,0.4\n0.002,0.5,0.6\n");
        let s = read_csv(&p, &SEL).expect("readable");
        let (rows, report) = resample(&s, 1_000_000, 10_000_000);
        assert!(!report.irregular);
        assert_eq!(rows[1], vec![0.30000000000000004, 0.4]);
    }

    #[test]
    fn the_first_group_is_kept_unless_one_is_chosen() {
        let p = write("groups.csv", "run,t_s,a\n1,0,1\n1,0.001,1\n2,0,2\n2,0.001,2\n2,0.002,2\n");
        let s = read_csv(&p, &SEL).expect("readable");
        assert_eq!((s.group, s.rows.len()), (Some(1), 2));
        let s = read_csv(&p, &CsvSelection { group: Some(2), ..SEL }).expect("readable");
        assert_eq!((s.group, s.rows.len()), (Some(2), 3));
    }

    #[test]
    fn broken_files_are_clear_errors() {
        let p = write("nan.csv", "t_s,a\n0,1\n0.001,nan\n");
        let e = read_csv(&p, &SEL).expect_err("NaN cell");
        assert!(e.to_string().contains("line 3") && e.to_string().contains("`a`"), "{e}");
        let p = write("word.csv", "t_s,a\n0,1\nsoon,2\n");
        assert!(matches!(read_csv(&p, &SEL), Err(TrajectoryError::BadNumber { .. })));
        let p = write("notime.csv", "time,a\n0,1\n");
        let e = read_csv(&p, &SEL).expect_err("no time column");
        assert!(e.to_string().contains("t_s") && e.to_string().contains("time,a"), "{e}");
        let p = write("ragged.csv", "t_s,a\n0,1\n0.001,2,3\n");
        assert!(matches!(read_csv(&p, &SEL), Err(TrajectoryError::Malformed { .. })));
        let p = write("short.csv", "t_s,a\n0,1\n");
        assert!(matches!(read_csv(&p, &SEL), Err(TrajectoryError::TooShort { rows: 1, .. })));
        assert!(matches!(read_csv(Path::new("/nonexistent/x.csv"), &SEL), Err(TrajectoryError::Io { .. })));
    }
}
