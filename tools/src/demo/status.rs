//! The demo's one live status line: elapsed, load, the tracking error against its bound, the
//! loop's p99 lateness, samples sent, lost and dropped. On a terminal it is an indicatif line
//! redrawn in place, with the parts' notable lines (errors, fallbacks, the default plan) printed
//! above it; elsewhere (CI, a pipe) the same line is printed every few seconds.

use crate::record::LiveStatus;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// How often the line is printed when stdout is not a terminal.
const PLAIN_EVERY: Duration = Duration::from_secs(5);

/// The status line.
#[derive(Debug)]
pub struct StatusLine {
    bar: Option<ProgressBar>,
    started: Option<Instant>,
    last_plain: Instant,
    /// The bound the agent runs under, deg^2.
    pub bound_deg2: Option<f64>,
    /// The recorder's newest view.
    pub live: LiveStatus,
    /// The newest alarm (a refused operator stream) and when it was raised; shown on the line
    /// for [`ALARM_SHOWN`] after the last time it was raised.
    pub alarm: Option<(String, Instant)>,
}

/// How long an alarm stays on the status line after it was last raised.
pub const ALARM_SHOWN: Duration = Duration::from_secs(3);

impl StatusLine {
    /// A line on stdout (redrawn in place when stdout is a terminal).
    pub fn new() -> Self {
        let bar = std::io::stdout().is_terminal().then(|| {
            let b = ProgressBar::with_draw_target(None, ProgressDrawTarget::stdout_with_hz(4));
            b.set_style(ProgressStyle::with_template("{msg}").unwrap_or_else(|_| ProgressStyle::default_spinner()));
            b
        });
        Self {
            bar,
            started: None,
            last_plain: Instant::now(),
            bound_deg2: None,
            live: LiveStatus::default(),
            alarm: None,
        }
    }

    /// The arm's session started now.
    pub fn start(&mut self) {
        self.started = Some(Instant::now());
    }

    /// The line as it reads now.
    pub fn text(&self) -> String {
        let l = &self.live;
        let elapsed = self.started.map_or(0.0, |s| s.elapsed().as_secs_f64());
        let error = match (l.error_deg2, self.bound_deg2) {
            (Some(e), Some(b)) => format!("{e:.3e} / {b:.3e} deg^2 {}", if e <= b { "ok" } else { "ABOVE" }),
            (Some(e), None) => format!("{e:.3e} deg^2"),
            (None, _) => "-".into(),
        };
        format!(
            "[{elapsed:5.1} s] load {} | error {error} | p99 lateness {} | sent {} lost {} dropped {}{}",
            l.load.map_or("-".into(), |v| format!("{:.1} %", 100.0 * v)),
            l.lateness_p99_us.map_or("-".into(), |v| format!("{v:.0} us")),
            l.sent,
            l.lost,
            l.dropped,
            if l.default_plan { " | DEFAULT PLAN" } else { "" }
        ) + &self
            .alarm
            .as_ref()
            .filter(|(_, at)| at.elapsed() < ALARM_SHOWN)
            .map_or(String::new(), |(a, _)| format!(" | {a}"))
    }

    /// Raises `alarm` on the line.
    pub fn raise(&mut self, alarm: &str) {
        self.alarm = Some((alarm.to_string(), Instant::now()));
    }

    /// Shows the newest view.
    pub fn update(&mut self, live: LiveStatus) {
        self.live = live;
        match &self.bar {
            Some(b) => b.set_message(self.text()),
            None => {
                if self.started.is_some() && self.last_plain.elapsed() >= PLAIN_EVERY {
                    println!("{}", self.text());
                    self.last_plain = Instant::now();
                }
            }
        }
    }

    /// Prints `line` above the status line.
    pub fn println(&self, line: &str) {
        match &self.bar {
            Some(b) => b.println(line),
            None => println!("{line}"),
        }
    }

    /// Ends the line, leaving its last state on screen.
    pub fn finish(&self) {
        match &self.bar {
            Some(b) => b.finish_with_message(self.text()),
            None => println!("{}", self.text()),
        }
    }
}

impl Default for StatusLine {
    fn default() -> Self {
        Self::new()
    }
}

/// Whether a part's line is worth showing above the status line (the rest go to the log).
pub fn notable(line: &str) -> bool {
    let l = line.to_ascii_lowercase();
    [
        "error:",
        "warning:",
        "alarm:",
        "fell back",
        "falls back",
        "default plan",
        "panicked",
        "agent again",
        "is back",
        "the arm holds",
        "the arm follows",
        "listening for the operator",
        "the twin's page:",
        "foxglove live:",
    ]
    .iter()
    .any(|w| l.contains(w))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_what_an_operator_must_see_goes_above_the_line() {
        assert!(notable("rt-core: error: no backend"));
        assert!(notable("no plan from the agent for 200 ms: sending on the default plan"));
        assert!(notable("slot 9: the twin's feedback is back: kc-td3 resumes"));
        assert!(!notable("slot 1: the recent errors average 6.9e-2 deg^2 against the bound 6.8e-2"));
        assert!(!notable("  ticks 5974 (5974 frames published, 0 failed, 26 states lost)"));
    }

    #[test]
    fn the_line_reads_the_recorders_view() {
        let mut s = StatusLine { bar: None, ..StatusLine::new() };
        s.bound_deg2 = Some(0.0686);
        s.live = LiveStatus {
            frames: 10,
            load: Some(0.031),
            error_deg2: Some(0.07),
            lateness_p99_us: Some(250.0),
            sent: 12,
            lost: 1,
            dropped: 2,
            default_plan: true,
        };
        let t = s.text();
        for want in [
            "load 3.1 %",
            "7.000e-2 / 6.860e-2 deg^2 ABOVE",
            "p99 lateness 250 us",
            "sent 12 lost 1 dropped 2",
            "DEFAULT PLAN",
        ] {
            assert!(t.contains(want), "{want:?} missing from {t:?}");
        }
        s.raise("ALARM: operator stream 1 refused");
        assert!(s.text().ends_with("| ALARM: operator stream 1 refused"), "{}", s.text());
        assert!(notable("ALARM: operator stream 1 refused: stream 2 owns the arm"));
    }
}
