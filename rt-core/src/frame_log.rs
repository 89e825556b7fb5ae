//! `--record` on the real-time clock: the frames CSV written while the session runs.
//!
//! The tick hands each frame to a bounded lock-free queue ([`QueueSink`]: one `ArrayQueue` push,
//! no allocation, no lock, no wait); a non-real-time thread drains it every few milliseconds and
//! writes the rows to `PATH.partial`, renamed to `PATH` when the session ends. rt-core's memory
//! for the recording is the queue's ([`FRAME_QUEUE_LEN`] frames, 4 MiB) whatever the session's
//! length (a whole-session buffer was 256 B a frame, 0.92 GB an hour), and a killed rt-core
//! leaves every row written so far in `PATH.partial`.
//!
//! On the real-time clock a frame the queue has no room for (the writer more than 16 s behind) is
//! counted, not reported to the tick as a publish failure: it still went to the agent and the
//! bridge. On the virtual clock, which runs as fast as it can and waits for no one's deadline,
//! the tick waits for room instead ([`WhenFull::Wait`]): nothing is dropped, and the file is the
//! same bytes for the same seed.

use crate::frames::{FramesDigest, JointFrame};
use crate::ports::{FrameSink, PublishError};
use crate::record;
use crossbeam::queue::ArrayQueue;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Duration;

/// Frames the queue holds: about 16 s at 1 kHz, so the disk may stall for a while.
pub const FRAME_QUEUE_LEN: usize = 16_384;

/// How long the writer sleeps when the queue is empty.
const DRAIN_PERIOD: Duration = Duration::from_millis(10);

/// What the tick does with a frame when the queue is full.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WhenFull {
    /// Count it and go on (the real-time clock: the tick never waits).
    Count,
    /// Wait for the writer to make room (the virtual clock), unless the writer has stopped.
    Wait,
}

/// The tick's end of the log: RT-safe with [`WhenFull::Count`].
#[derive(Debug, Clone)]
pub struct QueueSink {
    queue: Arc<ArrayQueue<JointFrame>>,
    dropped: Arc<AtomicU64>,
    when_full: WhenFull,
    writer_gone: Arc<AtomicBool>,
}

impl QueueSink {
    /// A sink into a queue of `capacity` frames, and the queue (for its reader).
    pub fn new(capacity: usize, when_full: WhenFull) -> (Self, Arc<ArrayQueue<JointFrame>>) {
        let queue = Arc::new(ArrayQueue::new(capacity.max(1)));
        let sink = Self {
            queue: queue.clone(),
            dropped: Arc::new(AtomicU64::new(0)),
            when_full,
            writer_gone: Arc::new(AtomicBool::new(false)),
        };
        (sink, queue)
    }

    /// Frames the queue had no room for.
    pub fn dropped(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }
}

impl FrameSink for QueueSink {
    fn publish(&mut self, frame: &JointFrame) -> Result<(), PublishError> {
        let mut f = *frame;
        while let Err(back) = self.queue.push(f) {
            if self.when_full == WhenFull::Count || self.writer_gone.load(Ordering::Acquire) {
                self.dropped.fetch_add(1, Ordering::Relaxed);
                break;
            }
            f = back;
            // a sleep, not a yield: a SCHED_FIFO tick that yields never lets a normal-priority
            // writer on its CPU run
            std::thread::sleep(Duration::from_micros(50));
        }
        Ok(())
    }
}

/// What the log wrote.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LogOutcome {
    /// Rows written.
    pub written: u64,
    /// FNV-1a 64 of the written frames' bytes in order (as [`crate::session::frames_digest`]).
    pub digest: u64,
    /// Frames the queue had no room for.
    pub dropped: u64,
}

/// Why the log failed; the rows before the failure stay in `partial`.
#[derive(Debug, thiserror::Error)]
#[error("cannot write recording {} after {written} frames: {source} (those frames are in {})", path.display(), partial.display())]
pub struct LogError {
    /// The recording's name.
    pub path: PathBuf,
    /// Where the rows written so far are.
    pub partial: PathBuf,
    /// Rows written before the failure.
    pub written: u64,
    /// Cause.
    pub source: std::io::Error,
}

/// The writer's end: a thread and the file it writes.
#[derive(Debug)]
pub struct FrameLog {
    path: PathBuf,
    partial: PathBuf,
    sink: QueueSink,
    done: Arc<AtomicBool>,
    thread: std::thread::JoinHandle<Result<(u64, u64), (u64, std::io::Error)>>,
}

/// Where the rows go while the session runs.
pub fn partial_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".partial");
    PathBuf::from(name)
}

impl FrameLog {
    /// Creates `PATH.partial` with the header and starts the writer; the sink goes to the tick.
    /// Fails at once when the file cannot be created, before the session starts.
    pub fn start(path: &Path, capacity: usize, when_full: WhenFull) -> Result<(Self, QueueSink), LogError> {
        let partial = partial_path(path);
        let fail = |source| LogError { path: path.to_path_buf(), partial: partial.clone(), written: 0, source };
        let file = std::fs::File::create(&partial).map_err(fail)?;
        let mut out = std::io::BufWriter::with_capacity(1 << 16, file);
        writeln!(out, "{}", record::header()).map_err(fail)?;
        let (sink, queue) = QueueSink::new(capacity, when_full);
        let done = Arc::new(AtomicBool::new(false));
        let (stop, gone) = (done.clone(), sink.writer_gone.clone());
        let thread = std::thread::Builder::new()
            .name("twinsync-frame-log".into())
            .spawn(move || {
                // said even if the writer panics, so a waiting tick does not wait for ever
                struct Gone(Arc<AtomicBool>);
                impl Drop for Gone {
                    fn drop(&mut self) {
                        self.0.store(true, Ordering::Release);
                    }
                }
                let _gone = Gone(gone);
                drain(&queue, &stop, out)
            })
            .map_err(fail)?;
        Ok((Self { path: path.to_path_buf(), partial, sink: sink.clone(), done, thread }, sink))
    }

    /// Writes what is left in the queue, closes the file and renames it to its name.
    pub fn finish(self) -> Result<LogOutcome, LogError> {
        self.done.store(true, Ordering::Release);
        let joined = self
            .thread
            .join()
            .unwrap_or_else(|_| Err((0, std::io::Error::other("the recording's writer thread panicked"))));
        let fail =
            |written, source| LogError { path: self.path.clone(), partial: self.partial.clone(), written, source };
        let (written, digest) = joined.map_err(|(written, e)| fail(written, e))?;
        std::fs::rename(&self.partial, &self.path).map_err(|e| fail(written, e))?;
        Ok(LogOutcome { written, digest, dropped: self.sink.dropped() })
    }
}

/// The writer thread: rows as they come; on a write error it stops writing but keeps the queue
/// drained (so the tick's pushes stay cheap) and reports the error at the end.
fn drain(
    queue: &ArrayQueue<JointFrame>,
    done: &AtomicBool,
    mut out: impl Write,
) -> Result<(u64, u64), (u64, std::io::Error)> {
    let (mut written, mut digest, mut t0, mut failed) = (0u64, FramesDigest::new(), None, None);
    loop {
        // read `done` before draining: a frame pushed before it was set is drained below
        let last = done.load(Ordering::Acquire);
        let mut any = false;
        while let Some(f) = queue.pop() {
            any = true;
            if failed.is_some() {
                continue;
            }
            let start = *t0.get_or_insert(f.stamp_ns);
            match record::write_row(&mut out, start, &f) {
                Ok(()) => {
                    written += 1;
                    digest.add(&f);
                }
                Err(e) => failed = Some(e),
            }
        }
        if last {
            break;
        }
        if !any {
            // an idle moment: hand the rows to the kernel, so a killed rt-core leaves them
            if let Err(e) = out.flush() {
                failed.get_or_insert(e);
            }
            std::thread::sleep(DRAIN_PERIOD);
        }
    }
    if failed.is_none() {
        if let Err(e) = out.flush() {
            failed = Some(e);
        }
    }
    match failed {
        Some(e) => Err((written, e)),
        None => Ok((written, digest.value())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::frames_digest;

    fn frames(n: u64) -> Vec<JointFrame> {
        (0..n)
            .map(|i| {
                let mut f = JointFrame::ZERO;
                f.seq = i;
                f.stamp_ns = 5_000_000_000 + i * 1_000_000;
                f.q_rad[0] = 0.1 + i as f64 * 1e-3;
                f.q_cmd_rad[6] = -(i as f64) / 3.0;
                f
            })
            .collect()
    }

    /// A folder for one test (removed when dropped) and the log's path in it.
    fn scratch() -> (tempfile::TempDir, PathBuf) {
        let dir = tempfile::Builder::new().prefix("twinsync-frame-log-").tempdir().expect("scratch dir");
        let path = dir.path().join("frames.csv");
        (dir, path)
    }

    #[test]
    fn the_streamed_file_is_the_one_written_at_exit_byte_for_byte() {
        let (_dir, path) = scratch();
        let fs = frames(3000);
        let (log, mut sink) = FrameLog::start(&path, 64, WhenFull::Count).expect("start");
        assert!(partial_path(&path).exists(), "rows go to the partial file while the session runs");
        for f in &fs {
            // a queue of 64 and 3,000 frames: wait for room here (the one producer), so the
            // count-when-full sink drops nothing however the machine schedules the writer
            while sink.queue.is_full() {
                std::thread::yield_now();
            }
            sink.publish(f).expect("never refuses");
        }
        let out = log.finish().expect("finish");
        assert_eq!(out, LogOutcome { written: 3000, digest: frames_digest(&fs), dropped: 0 });
        let mut at_exit = Vec::new();
        record::write_frames(&mut at_exit, &fs).expect("to memory");
        assert_eq!(std::fs::read(&path).expect("read"), at_exit);
        assert!(!partial_path(&path).exists());
    }

    #[test]
    fn a_full_queue_counts_the_frame_and_never_refuses_or_blocks() {
        let (mut sink, queue) = QueueSink::new(2, WhenFull::Count);
        for f in &frames(5) {
            assert_eq!(sink.publish(f), Ok(()));
        }
        assert_eq!(sink.dropped(), 3);
        assert_eq!(queue.pop().map(|f| f.seq), Some(0));
    }

    #[test]
    fn on_the_virtual_clock_the_tick_waits_for_room_and_nothing_is_dropped() {
        let (_dir, path) = scratch();
        let fs = frames(5000);
        let (log, mut sink) = FrameLog::start(&path, 256, WhenFull::Wait).expect("start");
        for f in &fs {
            sink.publish(f).expect("never refuses");
        }
        let out = log.finish().expect("finish");
        assert_eq!(out, LogOutcome { written: 5000, digest: frames_digest(&fs), dropped: 0 });
    }

    #[test]
    fn a_waiting_tick_stops_waiting_when_the_writer_has_gone() {
        let (mut sink, queue) = QueueSink::new(1, WhenFull::Wait);
        sink.publish(&JointFrame::ZERO).expect("room");
        sink.writer_gone.store(true, Ordering::Release);
        sink.publish(&JointFrame::ZERO).expect("never refuses");
        assert_eq!((sink.dropped(), queue.len()), (1, 1));
    }

    #[test]
    fn a_recording_that_cannot_be_created_fails_before_the_session() {
        let e = FrameLog::start(Path::new("/nonexistent-dir/frames.csv"), 4, WhenFull::Wait)
            .expect_err("no such directory");
        assert_eq!(e.written, 0);
        assert!(e.to_string().contains("/nonexistent-dir/frames.csv"), "{e}");
    }

    #[test]
    fn a_write_error_keeps_the_rows_before_it_and_says_how_many() {
        // a writer that takes 2 rows' worth and then reports a full disk
        struct Small(Vec<u8>, usize);
        impl Write for Small {
            fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
                if self.0.len() + b.len() > self.1 {
                    return Err(std::io::Error::new(std::io::ErrorKind::StorageFull, "disk full"));
                }
                self.0.extend_from_slice(b);
                Ok(b.len())
            }
            fn flush(&mut self) -> std::io::Result<()> {
                Ok(())
            }
        }
        let fs = frames(10);
        let mut two = Vec::new();
        for f in &fs[..2] {
            record::write_row(&mut two, fs[0].stamp_ns, f).expect("row");
        }
        let queue = ArrayQueue::new(16);
        for f in &fs {
            queue.push(*f).expect("room");
        }
        let done = AtomicBool::new(true);
        let (written, e) = drain(&queue, &done, Small(Vec::new(), two.len() + 10)).expect_err("disk full");
        assert_eq!(written, 2);
        assert_eq!(e.kind(), std::io::ErrorKind::StorageFull);
        assert!(queue.is_empty(), "the queue is drained even after the failure");
    }
}
