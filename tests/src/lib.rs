//! Helpers of twinsync's multi-process system tests: child processes whose stdout lines are
//! awaited as events (with a generous deadline, never a sleep).

pub mod campaign;
pub mod conformance;
#[cfg(feature = "franka")]
pub mod fci;
pub mod live;
#[cfg(feature = "franka")]
pub mod replayed_losses;
pub mod witness;

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

/// A judgement this machine's stalls kept a test from making (the independent witness,
/// [`witness`], saw them over the failure's window): a test that calls this did not pass. It is
/// said on stderr and appended to `target/not-judged.log` as one line, `binary<TAB>test<TAB>what`
/// (the binary as nextest names it, the test's full name), and the test returns; `.ci/run` runs
/// every test so named again after the rest of the suite, spaced from the first try, with
/// [`RERUN`] set, where this panics: a test the host keeps from judging twice fails CI, named with
/// the witness's evidence.
pub fn not_judged(what: &str) {
    use std::io::Write;
    let (binary, test) = test_identity();
    if std::env::var_os(RERUN).is_some() {
        panic!("NOT JUDGED on the rerun ({binary} {test}): {what}");
    }
    eprintln!("NOT JUDGED: {what}");
    // a line that cannot be written would let the test pass unjudged: that fails it instead
    let path = live::root().join("target").join("not-judged.log");
    std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
        .and_then(|mut f| writeln!(f, "{binary}\t{test}\t{}", what.replace(['\t', '\n'], " ")))
        .unwrap_or_else(|e| panic!("NOT JUDGED, and {} cannot say so ({e}): {what}", path.display()));
}

/// Set (to anything) on `.ci/run`'s rerun of a test that was not judged: [`not_judged`] then fails
/// the test instead of letting it pass.
pub const RERUN: &str = "TWINSYNC_RERUN";

/// The running test's binary (nextest's binary id, `crate::name`) and full name: nextest's
/// `NEXTEST_BINARY_ID` and `NEXTEST_TEST_NAME` where it sets them; else the executable's name
/// without cargo's hash and the name the test harness gave the test's thread.
pub fn test_identity() -> (String, String) {
    let binary = std::env::var("NEXTEST_BINARY_ID").unwrap_or_else(|_| {
        // a name for the log only: without the executable's path it is "unknown"
        let exe = std::env::current_exe().unwrap_or_default();
        let stem = exe.file_stem().and_then(|s| s.to_str()).unwrap_or("unknown").to_string();
        let name = stem
            .rsplit_once('-')
            .filter(|(_, h)| h.chars().all(|c| c.is_ascii_hexdigit()))
            .map_or(stem.as_str(), |(n, _)| n);
        format!("{}::{name}", env!("CARGO_PKG_NAME"))
    });
    let test = std::env::var("NEXTEST_TEST_NAME")
        .ok()
        .or_else(|| std::thread::current().name().filter(|n| *n != "main").map(str::to_string))
        .unwrap_or_else(|| "unknown".into());
    (binary, test)
}

/// Runs on the real-time paths (the FCI client, a live session's rt-core) are real time: a
/// stall of this VM loses states and commands. A run the host's stalls left unjudgeable (too few
/// frames outside the catch-up after losses, the robot's communication reflex, a path strayed
/// with the host accounting for the losses) is made again, at most this many times, each said;
/// the bounds are the same for every run.
pub const RUNS: usize = 3;

/// What run `attempt` of [`RUNS`] could not be judged for (`said`): it fails the test unless the
/// witnesses put it on the host (`host`); then true while another run may be made (said), false
/// after the last (said not judged).
pub fn run_again(said: &str, host: bool, attempt: usize) -> bool {
    assert!(host, "{said}, and not the machine's doing");
    if attempt < RUNS {
        eprintln!("{said}: running again");
        return true;
    }
    not_judged(&format!("{said}, the last of {RUNS} runs"));
    false
}

/// How long to wait for a line before calling the child stuck.
pub const DEADLINE: Duration = Duration::from_secs(60);

/// A child process and its stdout, line by line.
#[derive(Debug)]
pub struct ChildLines {
    /// The process.
    pub child: Child,
    lines: Receiver<String>,
}

impl ChildLines {
    /// Starts `program` with `args`.
    pub fn spawn(program: &str, args: &[&str]) -> Self {
        let mut child = Command::new(program)
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {program}: {e}"));
        let stdout = child.stdout.take().unwrap_or_else(|| panic!("{program} has no stdout"));
        let (tx, lines) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        Self { child, lines }
    }

    /// The first line (from now on) that satisfies `pred`.
    pub fn wait_for(&self, what: &str, mut pred: impl FnMut(&str) -> bool) -> String {
        let end = Instant::now() + DEADLINE;
        loop {
            let left = end.saturating_duration_since(Instant::now());
            match self.lines.recv_timeout(left) {
                Ok(l) if pred(&l) => return l,
                Ok(_) => {}
                Err(RecvTimeoutError::Timeout) => panic!("no `{what}` within {DEADLINE:?}"),
                Err(RecvTimeoutError::Disconnected) => panic!("the child exited before `{what}`"),
            }
        }
    }

    /// Waits for a `seq S` line with S above `above`; returns S.
    pub fn wait_for_seq_above(&self, above: u64) -> u64 {
        let line = self.wait_for(&format!("seq > {above}"), |l| {
            l.strip_prefix("seq ").and_then(|s| s.parse::<u64>().ok()).is_some_and(|s| s > above)
        });
        line.trim_start_matches("seq ").parse().unwrap_or_default()
    }

    /// Keeps a copy of every line from now on in `store` (printed to stderr under `name`, so a
    /// failing test shows what each part said); `wait_for` still sees every line.
    pub fn keep_lines(&mut self, name: &'static str, store: std::sync::Arc<std::sync::Mutex<Vec<String>>>) {
        let (tx, rx) = channel();
        let old = std::mem::replace(&mut self.lines, rx);
        std::thread::spawn(move || {
            for l in old.iter() {
                eprintln!("{name}| {l}");
                store.lock().unwrap_or_else(std::sync::PoisonError::into_inner).push(l.clone());
                let _ = tx.send(l);
            }
        });
    }

    /// SIGKILL and reap.
    pub fn kill(mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Drop for ChildLines {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A service prefix unique to this process and test.
pub fn prefix(test: &str) -> String {
    format!("systest-{}-{test}", std::process::id())
}
