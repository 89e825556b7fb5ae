//! The demo's parts as child processes: each in a process group of its own (a Ctrl-C reaches the
//! demo, which ends them in order), every line of theirs collected, the last few kept so that a
//! part that fails fails the demo with its own words.

use anyhow::{bail, Context};
use std::collections::VecDeque;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, Sender};
use std::time::{Duration, Instant};

/// Lines of a part kept for its error message.
const TAIL: usize = 12;

/// A line of a part.
pub type Line = (&'static str, String);

/// One running part.
#[derive(Debug)]
pub struct Part {
    /// Its name in the demo's log.
    pub name: &'static str,
    /// The process.
    pub child: Child,
    /// Its stdin, when the demo writes to it (the recorder's log lines).
    pub stdin: Option<ChildStdin>,
    tail: VecDeque<String>,
}

impl Drop for Part {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            let _ = self.child.kill();
        }
        let _ = self.child.wait();
    }
}

impl Part {
    /// Starts `bin` with `args`; its stdout and stderr lines go to `lines` under `name`.
    pub fn spawn(
        name: &'static str,
        bin: &Path,
        args: &[String],
        lines: &Sender<Line>,
        with_stdin: bool,
    ) -> anyhow::Result<Part> {
        use std::os::unix::process::CommandExt;
        let mut child = Command::new(bin)
            .args(args)
            .process_group(0)
            .stdin(if with_stdin { Stdio::piped() } else { Stdio::null() })
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .with_context(|| format!("cannot start {}", bin.display()))?;
        for pipe in [
            child.stdout.take().map(|o| Box::new(o) as Box<dyn std::io::Read + Send>),
            child.stderr.take().map(|e| Box::new(e) as Box<dyn std::io::Read + Send>),
        ]
        .into_iter()
        .flatten()
        {
            let tx = lines.clone();
            std::thread::spawn(move || {
                for l in BufReader::new(pipe).lines().map_while(Result::ok) {
                    if tx.send((name, l)).is_err() {
                        break;
                    }
                }
            });
        }
        let stdin = child.stdin.take();
        Ok(Part { name, child, stdin, tail: VecDeque::new() })
    }

    /// Keeps `line` among the part's last.
    pub fn keep(&mut self, line: &str) {
        if self.tail.len() == TAIL {
            self.tail.pop_front();
        }
        self.tail.push_back(line.to_string());
    }

    /// The part's last lines, indented, for an error message.
    pub fn last_words(&self) -> String {
        if self.tail.is_empty() {
            return " (it printed nothing)".into();
        }
        let mut s = String::from(":");
        for l in &self.tail {
            s.push_str("\n    ");
            s.push_str(l);
        }
        s
    }

    /// SIGINT (the part's clean stop).
    pub fn interrupt(&self) {
        // SAFETY: kill(2) on our own child's pid.
        unsafe { libc::kill(self.child.id() as libc::pid_t, libc::SIGINT) };
    }

    /// Waits up to `limit` for the part to exit; whether it did.
    pub fn wait_exit(&mut self, limit: Duration) -> bool {
        let end = Instant::now() + limit;
        while Instant::now() < end {
            if let Ok(Some(_)) = self.child.try_wait() {
                return true;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        false
    }

    /// SIGINT, then SIGKILL past `limit`.
    pub fn stop(&mut self, limit: Duration) {
        if let Ok(None) = self.child.try_wait() {
            self.interrupt();
            if !self.wait_exit(limit) {
                let _ = self.child.kill();
                let _ = self.child.wait();
            }
        }
    }
}

/// Where each line of a part goes: (the parts, the part's name, the line).
pub type Sink = Box<dyn FnMut(&mut [Part], &str, &str)>;

/// The demo's parts and where their lines go.
pub struct Parts {
    /// Running parts, in start order.
    pub parts: Vec<Part>,
    /// Every line of every part.
    pub rx: Receiver<Line>,
    /// Where each line goes (the session's log, the recorder, the status line).
    pub sink: Sink,
}

impl core::fmt::Debug for Parts {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Parts").field("parts", &self.parts).finish_non_exhaustive()
    }
}

impl Parts {
    /// Hands on every line waiting; the number handed on.
    pub fn pump(&mut self, wait: Duration) -> usize {
        let mut n = 0;
        let first = if wait.is_zero() { self.rx.try_recv().ok() } else { self.rx.recv_timeout(wait).ok() };
        let mut next = first;
        while let Some((name, l)) = next {
            if let Some(p) = self.parts.iter_mut().find(|p| p.name == name) {
                p.keep(&l);
            }
            (self.sink)(&mut self.parts, name, &l);
            n += 1;
            next = self.rx.try_recv().ok();
        }
        n
    }

    /// Fails with the part's own last words when one has exited (but those in `may_end`).
    pub fn check_alive(&mut self, may_end: &[&str]) -> anyhow::Result<()> {
        for i in 0..self.parts.len() {
            if may_end.contains(&self.parts[i].name) {
                continue;
            }
            if let Ok(Some(status)) = self.parts[i].child.try_wait() {
                // its last lines may still be in the pipe
                std::thread::sleep(Duration::from_millis(100));
                self.pump(Duration::ZERO);
                let p = &self.parts[i];
                // the agent and the device end on their own once the arm's frames stop (rt-core
                // may still be writing its own recording): that is the session's end, not a fault
                if status.success() && p.tail.iter().any(|l| l.contains("frames stopped")) {
                    continue;
                }
                bail!("{} exited early ({status}){}", p.name, p.last_words());
            }
        }
        Ok(())
    }

    /// Waits for a line of `who` containing `what`; fails when a part exits or after 30 s.
    pub fn wait_line(&mut self, who: &str, what: &str) -> anyhow::Result<String> {
        let end = Instant::now() + Duration::from_secs(30);
        while Instant::now() < end {
            if let Ok((name, l)) = self.rx.recv_timeout(Duration::from_millis(50)) {
                if let Some(p) = self.parts.iter_mut().find(|p| p.name == name) {
                    p.keep(&l);
                }
                (self.sink)(&mut self.parts, name, &l);
                if name == who && l.contains(what) {
                    return Ok(l);
                }
            }
            self.check_alive(&[])?;
        }
        let last = self.parts.iter().find(|p| p.name == who).map(|p| p.last_words()).unwrap_or_default();
        bail!("{who} did not say `{what}` within 30 s{last}")
    }

    /// The part called `name`.
    pub fn get(&mut self, name: &str) -> Option<&mut Part> {
        self.parts.iter_mut().find(|p| p.name == name)
    }
}
