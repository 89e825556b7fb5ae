//! The session's counts, kept as segments and windows become final, so that the agent's memory
//! does not grow with the session: running sums for the load and the average error, the first
//! [`ROWS_KEPT`] rows for the summary, and every row streamed to a CSV file if one is asked for.

use super::SegmentRow;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Segment rows (and window errors) the summary keeps; later ones are counted, and written to
/// the CSV file if there is one.
pub const ROWS_KEPT: usize = 2_000;

/// Running counts of the segments (and the deadband's windows) counted in the session.
#[derive(Debug)]
pub struct Tally {
    rows: Vec<SegmentRow>,
    rows_omitted: u64,
    windows: Vec<f64>,
    windows_omitted: u64,
    csv: Option<(PathBuf, std::io::BufWriter<std::fs::File>)>,
    csv_error: Option<String>,
    /// Segments counted.
    pub segments: usize,
    /// Their readings (sum of n).
    pub sent: u64,
    /// Their slots (sum of W).
    pub slots: u64,
    /// Segments whose error is known, and the sum of those errors, deg^2.
    pub segment_errors: (usize, f64),
    /// Segments the machine disturbed (a stall of rt-core or a reflex in or before them).
    pub segments_disturbed: usize,
    /// Segments not disturbed whose error is known, and the sum of those errors, deg^2.
    pub undisturbed_segment_errors: (usize, f64),
    /// Windows counted.
    pub windows_counted: usize,
    /// Windows whose error is known, and the sum of those errors, deg^2.
    pub window_errors: (usize, f64),
    /// Windows the machine disturbed.
    pub windows_disturbed: usize,
    /// Windows not disturbed whose error is known, and the sum of those errors, deg^2.
    pub undisturbed_window_errors: (usize, f64),
}

/// Why the segments file could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write the segments file {path}: {source}")]
pub struct CsvError {
    /// File.
    pub path: PathBuf,
    /// Cause.
    pub source: std::io::Error,
}

impl Tally {
    /// An empty tally; every segment row also goes to `csv` if given (created, with a header).
    pub fn new(csv: Option<&Path>) -> Result<Self, CsvError> {
        let csv = match csv {
            Some(p) => {
                let err = |source| CsvError { path: p.to_path_buf(), source };
                let mut w = std::io::BufWriter::new(std::fs::File::create(p).map_err(err)?);
                writeln!(w, "first_slot,w,n,policy,error_deg2,state_deg2,disturbed").map_err(err)?;
                Some((p.to_path_buf(), w))
            }
            None => None,
        };
        Ok(Self {
            rows: Vec::new(),
            rows_omitted: 0,
            windows: Vec::new(),
            windows_omitted: 0,
            csv,
            csv_error: None,
            segments: 0,
            sent: 0,
            slots: 0,
            segment_errors: (0, 0.0),
            segments_disturbed: 0,
            undisturbed_segment_errors: (0, 0.0),
            windows_counted: 0,
            window_errors: (0, 0.0),
            windows_disturbed: 0,
            undisturbed_window_errors: (0, 0.0),
        })
    }

    /// A counted segment, final.
    pub fn segment(&mut self, row: SegmentRow) {
        self.segments += 1;
        self.sent += u64::from(row.n);
        self.slots += u64::from(row.w);
        if let Some(e) = row.error_deg2.filter(|e| e.is_finite()) {
            self.segment_errors.0 += 1;
            self.segment_errors.1 += e;
            if !row.disturbed {
                self.undisturbed_segment_errors.0 += 1;
                self.undisturbed_segment_errors.1 += e;
            }
        }
        self.segments_disturbed += usize::from(row.disturbed);
        if let Some((path, w)) = self.csv.as_mut() {
            let opt = |v: Option<f64>| v.filter(|e| e.is_finite()).map_or(String::new(), |e| format!("{e:e}"));
            let line = writeln!(
                w,
                "{},{},{},{},{},{},{}",
                row.first_slot,
                row.w,
                row.n,
                row.policy,
                opt(row.error_deg2),
                opt(row.state_deg2),
                u8::from(row.disturbed)
            );
            if let Err(e) = line {
                // the counts go on; the summary says the file is incomplete
                self.csv_error = Some(format!("{}: {e}", path.display()));
                self.csv = None;
            }
        }
        if self.rows.len() < ROWS_KEPT {
            self.rows.push(row);
        } else {
            self.rows_omitted += 1;
        }
    }

    /// A finished window's error, deg^2 (NaN: unknowable), and whether the machine disturbed it.
    pub fn window(&mut self, e: f64, disturbed: bool) {
        self.windows_counted += 1;
        if e.is_finite() {
            self.window_errors.0 += 1;
            self.window_errors.1 += e;
            if !disturbed {
                self.undisturbed_window_errors.0 += 1;
                self.undisturbed_window_errors.1 += e;
            }
        }
        self.windows_disturbed += usize::from(disturbed);
        if self.windows.len() < ROWS_KEPT {
            self.windows.push(e);
        } else {
            self.windows_omitted += 1;
        }
    }

    /// Flushes the CSV file; returns the rows and windows kept, how many of each were left out
    /// of them, and why the CSV file is incomplete, if it is.
    pub fn finish(mut self) -> (Vec<SegmentRow>, u64, Vec<f64>, u64, Option<String>) {
        if let Some((path, mut w)) = self.csv.take() {
            if let Err(e) = w.flush() {
                self.csv_error = Some(format!("{}: {e}", path.display()));
            }
        }
        (self.rows, self.rows_omitted, self.windows, self.windows_omitted, self.csv_error)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(i: u64, e: Option<f64>) -> SegmentRow {
        // every 13th disturbed by the machine
        let disturbed = i % 13 == 5;
        SegmentRow { first_slot: 70 * i, w: 70, n: 2, policy: "kc-td3", error_deg2: e, state_deg2: None, disturbed }
    }

    #[test]
    fn the_summary_keeps_the_first_rows_and_counts_every_one_and_the_csv_has_them_all() {
        let dir = std::env::temp_dir().join(format!("twinsync-tally-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("segments.csv");
        let mut t = Tally::new(Some(&path)).expect("creates the file");
        let total = ROWS_KEPT as u64 + 25;
        for i in 0..total {
            // every tenth error unknown, one NaN (unknowable)
            let e = if i % 10 == 0 {
                None
            } else if i == 7 {
                Some(f64::NAN)
            } else {
                Some(1e-3)
            };
            t.segment(row(i, e));
        }
        for (e, d) in [(1e-2, false), (f64::NAN, false), (3e-2, true)] {
            t.window(e, d);
        }
        assert_eq!(t.segments as u64, total);
        assert_eq!((t.sent, t.slots), (2 * total, 70 * total));
        let known = (0..total).filter(|i| i % 10 != 0 && *i != 7).count();
        assert_eq!(t.segment_errors.0, known);
        assert!((t.segment_errors.1 - known as f64 * 1e-3).abs() < 1e-9);
        let disturbed = (0..total).filter(|i| i % 13 == 5).count();
        let known_clean = (0..total).filter(|i| i % 10 != 0 && *i != 7 && i % 13 != 5).count();
        assert_eq!(t.segments_disturbed, disturbed);
        assert_eq!(t.undisturbed_segment_errors.0, known_clean, "the disturbed are left out of the clean mean");
        assert!((t.undisturbed_segment_errors.1 - known_clean as f64 * 1e-3).abs() < 1e-9);
        assert_eq!((t.windows_counted, t.window_errors.0), (3, 2));
        assert_eq!((t.windows_disturbed, t.undisturbed_window_errors), (1, (1, 1e-2)));
        let (rows, omitted, windows, w_omitted, err) = t.finish();
        assert_eq!((rows.len(), omitted), (ROWS_KEPT, 25));
        assert_eq!(rows[3].first_slot, 210, "the first rows, in order");
        assert_eq!((windows.len(), w_omitted, err), (3, 0, None));
        let text = std::fs::read_to_string(&path).expect("written");
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len() as u64, total + 1, "a header and every row");
        assert_eq!(lines[0], "first_slot,w,n,policy,error_deg2,state_deg2,disturbed");
        assert_eq!(lines[1], "0,70,2,kc-td3,,,0", "an unknown error is an empty field");
        assert_eq!(lines[2], "70,70,2,kc-td3,1e-3,,0");
        assert_eq!(lines[6], "350,70,2,kc-td3,1e-3,,1", "a segment the machine disturbed");
        assert_eq!(lines[8], "490,70,2,kc-td3,,,0", "NaN is unknown too");
        std::fs::remove_dir_all(&dir).expect("removed");
    }

    #[test]
    fn a_segments_file_that_cannot_be_created_is_a_clear_error() {
        let e = Tally::new(Some(Path::new("/nonexistent-dir/segments.csv"))).expect_err("no such folder");
        assert!(e.to_string().starts_with("cannot write the segments file /nonexistent-dir/segments.csv"), "{e}");
    }
}
