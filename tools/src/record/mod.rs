//! `twinsync record`: the recorder process. It subscribes to every stream of a session over
//! iceoryx2 (frames, plans, feedback, link statistics, the loop's health), listens to the twin's
//! pose stream as a viewer, takes the parts' log lines on stdin (`name: message`), and writes all
//! of it to one MCAP file with zstd chunks. Compression runs here, never on the real-time core.
//!
//! Crash safety: the open chunk is closed twice a second, so a recorder killed with
//! SIGKILL loses at most the last second (`twinsync recover` turns such a file into an indexed
//! one); a normal stop (SIGINT/SIGTERM, or stdin closing with `--until-stdin-closes`) writes the
//! summary and the index.
//!
//! Faults it states in words and counts: joining a session late (the frames before its first
//! are not in the file), frames that stop coming (rt-core ended or died) and come back, and a
//! recording that cannot be written (a full disk): then it stops writing, keeps what the file
//! holds up to its last closed chunk (`twinsync recover` indexes it), and counts every frame it
//! could not record until the end. It never overwrites an earlier recording unless told to.
//!
//! A long session can be split into parts (`--split-every`, `--split-mib`): each part is a whole
//! indexed MCAP file of its own (the robot description first), closed at a chunk boundary, so the
//! recorder's memory (the MCAP writer keeps every chunk's index entry for the file's summary) is
//! bounded by one part's, and a crash costs at most the open part's last second.

pub mod live;
mod recorder;
pub mod recover;
pub mod tf;
pub mod topics;

use anyhow::Context;
use recorder::Recorder;
use rt_core::frames::RtStats;
use rt_core::ipc::{self, ServiceNames};
use rt_core::link::{LinkFeedback, LinkStats, SamplingPlan};
use std::collections::{BTreeMap, HashMap};
use std::io::{BufRead, BufWriter};
use std::net::UdpSocket;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::mpsc;
use std::time::{Duration, Instant};
use topics::Topic;

/// The robot description written into every recording (our own URDF: the Panda's joint origins
/// from Franka's DH parameters, links drawn as primitives; MIT OR Apache-2.0 like the rest).
pub use bridge::web::assets::PANDA_URDF;

/// The arm's transforms go in every this many slots (100 Hz): enough for a 3D view.
pub const ARM_TF_EVERY_SLOTS: u64 = 10;

/// How often the open chunk is closed at the latest: twice a second, so that even a recorder
/// stalled for half a second loses at most the last second to a SIGKILL.
pub const CHUNK_PERIOD: Duration = Duration::from_millis(500);

/// What the recorder is asked to do.
#[derive(Debug, Clone)]
pub struct RecordSettings {
    /// The session's iceoryx2 prefix.
    pub service_prefix: String,
    /// The MCAP file to write.
    pub out: PathBuf,
    /// Listen for the twin's pose stream here (a viewer address of `[twin]`).
    pub viewer: Option<String>,
    /// Read `name: message` log lines from stdin.
    pub log_stdin: bool,
    /// Print a `status {json}` line this often (the demo's status line).
    pub status_every: Option<Duration>,
    /// zstd level.
    pub zstd_level: u32,
    /// Also serve every message to Foxglove live on this host:port.
    pub foxglove: Option<String>,
    /// Serve Foxglove live on an address that is not loopback (it is not authenticated).
    pub foxglove_remote: bool,
    /// Replace `out` if it exists (by default an existing recording is never overwritten).
    pub overwrite: bool,
    /// Split the recording into parts.
    pub split: Split,
}

/// When a recording is split into parts (off by default: one file). With either limit set, the
/// parts are `STEM-000.EXT`, `STEM-001.EXT`, … beside `out` (`STEM.EXT`).
#[derive(Debug, Clone, Copy, Default)]
pub struct Split {
    /// A part is closed once it has been open this long.
    pub every: Option<Duration>,
    /// A part is closed once its file has grown to this many bytes (at the next chunk boundary:
    /// a part overshoots by at most half a second of the session).
    pub bytes: Option<u64>,
}

impl Split {
    /// Whether the recording is split at all.
    pub fn is_on(&self) -> bool {
        self.every.is_some() || self.bytes.is_some()
    }

    /// The file of part `i` of a recording asked for at `out` (`out` itself when not split).
    pub fn part_path(&self, out: &Path, i: usize) -> PathBuf {
        if !self.is_on() {
            return out.to_path_buf();
        }
        let (stem, ext) = stem_and_ext(out);
        out.with_file_name(format!("{stem}-{i:03}.{ext}"))
    }

    /// The parts of an earlier recording of that name in `out`'s folder, in part order.
    fn existing_parts(&self, out: &Path) -> Vec<PathBuf> {
        let dir = out.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let (stem, ext) = stem_and_ext(out);
        let (head, tail) = (format!("{stem}-"), format!(".{ext}"));
        let Ok(entries) = std::fs::read_dir(dir) else { return Vec::new() };
        let mut found: Vec<(u64, PathBuf)> = entries
            .filter_map(Result::ok)
            .filter_map(|e| {
                let n = e.file_name().to_string_lossy().into_owned();
                let digits = n.strip_prefix(head.as_str())?.strip_suffix(tail.as_str())?;
                let index = (digits.len() >= 3 && digits.bytes().all(|b| b.is_ascii_digit()))
                    .then(|| digits.parse().ok())
                    .flatten()?;
                Some((index, out.with_file_name(e.file_name())))
            })
            .collect();
        // by number: part 1000 comes after part 999
        found.sort();
        found.into_iter().map(|(_, p)| p).collect()
    }

    /// Whether the part open since `opened`, at `path`, is due to close.
    fn due(&self, opened: Instant, path: &Path) -> bool {
        self.every.is_some_and(|d| opened.elapsed() >= d)
            || self.bytes.is_some_and(|b| std::fs::metadata(path).is_ok_and(|m| m.len() >= b))
    }
}

/// A recording's name without its extension, and the extension (`mcap` when it has none).
fn stem_and_ext(out: &Path) -> (String, String) {
    let stem = out.file_stem().map_or("recording".into(), |s| s.to_string_lossy().into_owned());
    let ext = out.extension().map_or("mcap".into(), |e| e.to_string_lossy().into_owned());
    (stem, ext)
}

/// Frames stopped coming when none came for this long after the last one.
pub const FRAMES_STOPPED_AFTER: Duration = Duration::from_secs(1);

/// What a recording holds (`--json`).
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct RecordSummary {
    /// The file.
    pub path: PathBuf,
    /// Messages per topic.
    pub messages: BTreeMap<String, u64>,
    /// Every message.
    pub total_messages: u64,
    /// Frames the recorder did not see (gaps in the frames' sequence numbers: its buffer overflowed).
    pub frames_missed: u64,
    /// Frames with a value that is not finite (recorded with 0 in its place, and counted here).
    pub frames_not_finite: u64,
    /// Pose datagrams that were not poses.
    pub poses_malformed: u64,
    /// Chunks closed by the once-a-second rule (besides those closed for size).
    pub chunks_flushed: u64,
    /// Bytes of the finished file.
    pub bytes: u64,
    /// Whether the summary and index were written.
    pub finished: bool,
    /// The sequence number of the first frame recorded (frames before it were published before
    /// the recorder joined, and are not in this file).
    pub first_frame_seq: Option<u64>,
    /// The last frame recorded.
    pub last_frame_seq: Option<u64>,
    /// Times the frames stopped coming for [`FRAMES_STOPPED_AFTER`] or more.
    pub frame_silences: u64,
    /// Why the file could not be written, if it could not (e.g. the disk is full).
    pub write_error: Option<String>,
    /// Frames not in the recording after the file could not be written: those received after,
    /// and those the writer had taken whose chunk never reached the disk (counted, not recorded).
    pub frames_unrecorded: u64,
    /// Of those, the frames the writer had taken before the failure and lost with it.
    pub frames_lost_unwritten: u64,
    /// Other messages received after that.
    pub messages_unrecorded: u64,
    /// The files of the recording in order (one unless it was split), each with its frames.
    pub parts: Vec<RecordPart>,
    /// Receives from the iceoryx2 ports that failed (that port's drain stops until the next poll).
    pub receive_errors: u64,
}

/// One file of a recording.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct RecordPart {
    /// The file.
    pub path: PathBuf,
    /// The first frame in it (`None` if no frame went into it).
    pub first_frame_seq: Option<u64>,
    /// The last frame in it.
    pub last_frame_seq: Option<u64>,
    /// Messages in it.
    pub messages: u64,
    /// Its size.
    pub bytes: u64,
    /// Whether its summary and index were written.
    pub finished: bool,
}

impl RecordPart {
    fn new(path: &Path) -> Self {
        Self { path: path.to_path_buf(), ..Default::default() }
    }
}

/// The recorder's live view, printed as a `status` line (the demo's status line).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct LiveStatus {
    /// Frames recorded.
    pub frames: u64,
    /// Mean n/W of the plans so far (an event-triggered sender: readings asked for per frame).
    pub load: Option<f64>,
    /// Mean of the errors the agent's plans were chosen on, deg^2 (the e(k) known to the device).
    pub error_deg2: Option<f64>,
    /// The loop's p99 wake-up lateness, µs.
    pub lateness_p99_us: Option<f64>,
    /// Samples the device sent.
    pub sent: u64,
    /// Samples sent that the twin's reports say did not arrive (not those still in flight).
    pub lost: u64,
    /// Datagrams the endpoints dropped (every reason).
    pub dropped: u64,
    /// The device is on its default plan.
    pub default_plan: bool,
}

impl LiveStatus {
    /// Takes the link's newest counters in.
    pub fn take_link_stats(&mut self, st: &LinkStats) {
        self.sent = st.samples_sent;
        // only what the twin's reports say did not arrive: a sample whose report is still on
        // its way is in flight, not lost
        self.lost = st.samples_reported.saturating_sub(st.samples_arrived);
        self.dropped = st.drops.iter().sum();
        self.default_plan = st.on_default_plan != 0;
    }
}

type McapWriter = mcap::Writer<BufWriter<std::fs::File>>;

struct Recording {
    w: McapWriter,
    channels: HashMap<Topic, u16>,
    seq: HashMap<Topic, u32>,
    sum: RecordSummary,
    live: Option<live::FoxgloveLive>,
    /// The part being written, since when, and whether it is still open (not yet in the summary).
    part: RecordPart,
    part_opened: Instant,
    part_open: bool,
}

impl Recording {
    fn create(path: &Path, level: u32) -> anyhow::Result<Self> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        }
        let (w, channels) = open_part(path, level)?;
        Ok(Self {
            w,
            channels,
            seq: HashMap::new(),
            sum: RecordSummary { path: path.to_path_buf(), ..Default::default() },
            live: None,
            part: RecordPart::new(path),
            part_opened: Instant::now(),
            part_open: true,
        })
    }

    /// A frame went into the recording.
    fn took_frame(&mut self, seq: u64) {
        self.sum.first_frame_seq.get_or_insert(seq);
        self.sum.last_frame_seq = Some(seq);
        self.part.first_frame_seq.get_or_insert(seq);
        self.part.last_frame_seq = Some(seq);
    }

    /// Ends the part being written: its summary and index (unless the recording already failed),
    /// and its entry in the summary.
    fn close_part(&mut self) {
        if !std::mem::replace(&mut self.part_open, false) {
            return;
        }
        if self.sum.write_error.is_none() {
            match self.w.finish().context("cannot write the recording's summary and index") {
                Ok(_) => self.part.finished = true,
                Err(e) => self.failed(&e),
            }
        }
        self.part.bytes = std::fs::metadata(&self.part.path).map_or(0, |m| m.len());
        self.sum.parts.push(self.part.clone());
    }

    /// Closes the part being written and goes on in `next`, which starts with the robot
    /// description as the first part did.
    fn next_part(&mut self, next: &Path, level: u32, description: &[u8], t: u64) {
        self.close_part();
        if self.sum.write_error.is_some() {
            return;
        }
        self.part = RecordPart::new(next);
        self.part_opened = Instant::now();
        self.part_open = true;
        match open_part(next, level) {
            Ok((w, channels)) => {
                // the finished writer is dropped here (its drop writes nothing more)
                self.w = w;
                self.channels = channels;
                let closed = &self.sum.parts[self.sum.parts.len() - 1];
                println!(
                    "recorder: part {} closed after frame {} ({} messages, {:.1} MiB); recording on in {}",
                    closed.path.display(),
                    closed.last_frame_seq.map_or("none".to_string(), |s| s.to_string()),
                    closed.messages,
                    closed.bytes as f64 / 1048576.0,
                    next.display()
                );
                // a write error here is the recording's (said and counted by `put`)
                self.put(Topic::RobotDescription, t, t, description);
            }
            Err(e) => self.failed(&e),
        }
    }
}

/// Creates a part's file and starts it as an MCAP file with every topic's schema and channel.
fn open_part(path: &Path, level: u32) -> anyhow::Result<(McapWriter, HashMap<Topic, u16>)> {
    let file = std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut w = mcap::WriteOptions::new()
        .compression(Some(mcap::Compression::Zstd))
        .compression_level(level)
        .profile("")
        .library(concat!("twinsync-record ", env!("CARGO_PKG_VERSION")))
        .create(BufWriter::with_capacity(1 << 20, file))
        .context("cannot start the MCAP file")?;
    let mut channels = HashMap::new();
    let mut schemas: HashMap<&str, u16> = HashMap::new();
    for t in Topic::ALL {
        let sid = match schemas.get(t.schema_name()) {
            Some(id) => *id,
            None => {
                let id = w.add_schema(t.schema_name(), "jsonschema", t.schema().to_string().as_bytes())?;
                schemas.insert(t.schema_name(), id);
                id
            }
        };
        channels.insert(t, w.add_channel(sid, t.name(), "json", &BTreeMap::new())?);
    }
    Ok((w, channels))
}

impl Recording {
    /// Writes one message; after the file failed, counts it instead. The first failure is said.
    fn put(&mut self, topic: Topic, log_ns: u64, publish_ns: u64, data: &[u8]) {
        if self.sum.write_error.is_some() {
            self.sum.messages_unrecorded += 1;
            return;
        }
        if let Err(e) = self.write(topic, log_ns, publish_ns, data) {
            self.failed(&e);
        }
    }

    fn failed(&mut self, e: &anyhow::Error) {
        let why = format!("{e:#}");
        let (path, after) =
            (self.part.path.display(), self.sum.last_frame_seq.map_or("none".to_string(), |s| s.to_string()));
        if self.part.path.exists() {
            println!(
                "recorder: cannot write {path} ({why}): recording stopped after frame {after}; the file keeps what \
                 was written up to its last closed chunk (`twinsync recover {path}` indexes it); frames from here on \
                 are counted, not recorded"
            );
        } else {
            // the next part could not even be created: the parts before it are whole
            println!(
                "recorder: cannot create {path} ({why}): recording stopped after frame {after}; the {} parts before \
                 it are whole; frames from here on are counted, not recorded",
                self.sum.parts.len()
            );
        }
        self.sum.write_error = Some(why);
        self.sum.messages_unrecorded += 1;
    }

    fn write(&mut self, topic: Topic, log_ns: u64, publish_ns: u64, data: &[u8]) -> anyhow::Result<()> {
        let seq = self.seq.entry(topic).or_insert(0);
        *seq += 1;
        let header = mcap::records::MessageHeader {
            channel_id: self.channels[&topic],
            sequence: *seq,
            log_time: log_ns,
            publish_time: publish_ns,
        };
        self.w.write_to_known_channel(&header, data).context("cannot write to the recording")?;
        if let Some(l) = &self.live {
            l.log(topic, log_ns, data);
        }
        *self.sum.messages.entry(topic.name().to_string()).or_insert(0) += 1;
        self.sum.total_messages += 1;
        self.part.messages += 1;
        Ok(())
    }
}

fn clock(id: libc::clockid_t) -> u64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes into the timespec we own; both clocks always exist.
    unsafe { libc::clock_gettime(id, &mut ts) };
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

/// Monotonic time to wall time: recordings carry wall-clock times (what Foxglove shows), the
/// streams carry `CLOCK_MONOTONIC` (the robot's clock).
#[derive(Debug, Clone, Copy)]
struct WallClock {
    offset_ns: u64,
}

impl WallClock {
    fn now() -> Self {
        let (m, r) = (clock(libc::CLOCK_MONOTONIC), clock(libc::CLOCK_REALTIME));
        Self { offset_ns: r.saturating_sub(m) }
    }
    fn wall(&self, mono_ns: u64) -> u64 {
        mono_ns + self.offset_ns
    }

    /// The wall time of a slot's robot time (`slot` ms on the monotonic clock), if it has one: a
    /// slot past any clock (from a twin gone wrong) has none.
    fn wall_of_slot(&self, slot: u64) -> Option<u64> {
        slot.checked_mul(1_000_000).and_then(|ns| ns.checked_add(self.offset_ns))
    }
}

/// Whether `host` (of host:port) names this host's loopback.
fn is_loopback_host(host: &str) -> bool {
    host == "localhost"
        || matches!(host.trim_start_matches('[').trim_end_matches(']').parse::<std::net::IpAddr>(), Ok(ip) if ip.is_loopback())
}

/// Runs the recorder until `stop` (or stdin closing, when log lines come on stdin and
/// `stop_on_eof`).
pub fn run(s: &RecordSettings, stop: &AtomicBool) -> anyhow::Result<RecordSummary> {
    let names = ServiceNames::new(&s.service_prefix);
    let node = ipc::create_node("twinsync-recorder")?;
    let frames = ipc::frame_subscriber(&node, &names, ipc::FRAME_BUFFER_MAX)?;
    let plan_service = ipc::sampling_plan_service(&node, &names)?;
    let plans = ipc::subscriber::<SamplingPlan>(&plan_service, &names.sampling_plans(), 256)?;
    let fb_service = ipc::link_feedback_service(&node, &names)?;
    let feedback = ipc::subscriber::<LinkFeedback>(&fb_service, &names.link_feedback(), 4096)?;
    let ls_service = ipc::link_stats_service(&node, &names)?;
    let link_stats = ipc::subscriber::<LinkStats>(&ls_service, &names.link_stats(), 16)?;
    let rt_service = ipc::rt_stats_service(&node, &names)?;
    let rt_stats = ipc::subscriber::<RtStats>(&rt_service, &names.rt_stats(), 4)?;
    let arr_service = ipc::sample_arrival_service(&node, &names)?;
    let arrivals = ipc::subscriber::<rt_core::link::SampleArrival>(&arr_service, &names.sample_arrivals(), 4096)?;
    let viewer = match &s.viewer {
        Some(a) => {
            let sock = UdpSocket::bind(a).with_context(|| format!("cannot listen for the twin's poses on {a}"))?;
            sock.set_nonblocking(true)?;
            Some(sock)
        }
        None => None,
    };
    let log_rx = log_lines(s.log_stdin);
    refuse_to_overwrite(s)?;
    let clock = WallClock::now();
    let now_mono = franka_facts::clock::monotonic_ns;
    let start = now_mono();
    let description = topics::robot_description(PANDA_URDF);
    let rec = open_recording(s, &clock, start, &description)?;

    let mut r = Recorder::new(rec, clock, description, now_mono());
    let mut buf = [0u8; 2048];
    loop {
        let stopping = stop.load(Relaxed);
        let mut got = 0usize;
        for d in [
            ipc::drain(&frames, usize::MAX, |f| r.on_frame(*f, now_mono())),
            ipc::drain(&plans, usize::MAX, |p| r.on_plan(p, now_mono())),
            ipc::drain(&feedback, usize::MAX, |fb| r.on_feedback(fb, now_mono())),
            ipc::drain(&link_stats, usize::MAX, |st| r.on_link_stats(st, now_mono())),
            ipc::drain(&rt_stats, usize::MAX, |st| r.on_rt_stats(st, now_mono())),
            ipc::drain(&arrivals, usize::MAX, |a| r.on_arrival(a)),
        ] {
            got += counted(&mut r, d);
        }
        if let Some(sock) = &viewer {
            while let Ok((n, _)) = sock.recv_from(&mut buf) {
                got += 1;
                r.on_pose(&buf[..n], now_mono());
            }
        }
        while let Ok(l) = log_rx.try_recv() {
            got += 1;
            r.on_log(&l, now_mono());
        }
        r.on_tick(s, now_mono());
        for line in r.take_lines() {
            println!("{line}");
        }
        if stopping {
            // one last pass drained what was queued when the stop came
            break;
        }
        if got == 0 {
            std::thread::sleep(Duration::from_micros(250));
        }
    }
    Ok(r.finish())
}

/// The log lines of stdin, read on a thread of their own (none when `log_stdin` is off).
fn log_lines(log_stdin: bool) -> mpsc::Receiver<String> {
    let (log_tx, log_rx) = mpsc::channel::<String>();
    if log_stdin {
        std::thread::spawn(move || {
            for l in std::io::stdin().lock().lines().map_while(Result::ok) {
                if log_tx.send(l).is_err() {
                    break;
                }
            }
        });
    }
    log_rx
}

/// An earlier recording of this name is never overwritten without `--overwrite` (which removes
/// every part of a split one).
fn refuse_to_overwrite(s: &RecordSettings) -> anyhow::Result<()> {
    if s.split.is_on() {
        let earlier = s.split.existing_parts(&s.out);
        if let Some(first) = earlier.first() {
            anyhow::ensure!(
                s.overwrite,
                "{} exists: an earlier recording split into {} parts of this name is never overwritten (if its \
                 recorder was killed, `twinsync recover` indexes its last part); give another --out, or --overwrite \
                 (which removes those parts)",
                first.display(),
                earlier.len()
            );
            for p in &earlier {
                std::fs::remove_file(p).with_context(|| format!("cannot remove {} to overwrite it", p.display()))?;
            }
            println!(
                "recorder: removed the {} parts of an earlier recording named {} (--overwrite)",
                earlier.len(),
                first.display()
            );
        }
    } else if !s.overwrite && std::fs::metadata(&s.out).is_ok_and(|m| m.len() > 0) {
        anyhow::bail!(
            "{} exists: an earlier recording is never overwritten (if its recorder was killed, `twinsync recover {}` \
             indexes it); give another --out, or --overwrite",
            s.out.display(),
            s.out.display()
        );
    }
    Ok(())
}

/// The recording's first part, with Foxglove live beside it if asked for (loopback unless
/// `--foxglove-remote`) and the arm's description as its first message; says where it records.
fn open_recording(s: &RecordSettings, clock: &WallClock, start: u64, description: &[u8]) -> anyhow::Result<Recording> {
    let mut rec = Recording::create(&s.split.part_path(&s.out, 0), s.zstd_level)?;
    if let Some(addr) = &s.foxglove {
        let host = addr.rsplit_once(':').map_or(addr.as_str(), |(h, _)| h);
        anyhow::ensure!(
            is_loopback_host(host) || s.foxglove_remote,
            "--foxglove {addr} is not a loopback address: Foxglove live is not authenticated, and anyone who can \
             reach it would read the whole session; add --foxglove-remote to serve it there anyway"
        );
        let l = live::FoxgloveLive::start(addr, description)?;
        println!("foxglove live: ws://{host}:{} (open it in the Foxglove app: Open connection)", l.port());
        if !is_loopback_host(host) {
            println!(
                "warning: Foxglove live is served on {addr}, not loopback: anyone who can reach it sees the session"
            );
        }
        rec.live = Some(l);
    }
    rec.put(Topic::RobotDescription, clock.wall(start), clock.wall(start), description);
    match (s.split.every, s.split.bytes) {
        (None, None) => println!("recording to {} (ipc {})", s.out.display(), s.service_prefix),
        (every, bytes) => println!(
            "recording to {} (ipc {}), a new part every {}",
            rec.part.path.display(),
            s.service_prefix,
            [
                every.map(|d| format!("{} s", d.as_secs_f64())),
                bytes.map(|b| format!("{:.1} MiB", b as f64 / 1048576.0))
            ]
            .into_iter()
            .flatten()
            .collect::<Vec<_>>()
            .join(" or ")
        ),
    }
    Ok(rec)
}

/// How many a drain took; a failed receive (which ended it) counted in the recorder's summary.
fn counted(r: &mut Recorder, d: ipc::Drained) -> usize {
    if d.failed {
        r.receive_failed();
    }
    d.received
}

/// After a write failed, the frames the writer took are not all in the file: those of the chunk
/// it was building, and any it had not yet handed to the disk, are gone. The part that failed is
/// read back as `twinsync recover` reads it; the frames it holds are the ones reported written
/// (`last_frame_seq`), the rest are counted with those after the failure (`frames_unrecorded`),
/// and how many the writer had taken and lost is said (`frames_lost_unwritten`).
fn count_what_reached_the_disk(sum: &mut RecordSummary) {
    let Some(part) = sum.parts.last_mut() else { return };
    let Some(handed) = part.last_frame_seq else { return };
    let kept = match recover::frames_kept(&part.path) {
        Ok((_, kept)) => kept,
        Err(e) => {
            println!("recorder: cannot read back {} to count what reached the disk: {e:#}", part.path.display());
            return;
        }
    };
    // frames of this part before its first are in the parts before it, which were finished
    let lost = kept.map_or(handed + 1 - part.first_frame_seq.unwrap_or(0), |k| handed.saturating_sub(k));
    part.last_frame_seq = kept;
    if part.first_frame_seq.is_some() && kept.is_none() {
        part.first_frame_seq = None;
    }
    sum.last_frame_seq = kept.or_else(|| sum.parts.iter().rev().skip(1).find_map(|p| p.last_frame_seq));
    sum.frames_unrecorded += lost;
    sum.frames_lost_unwritten = lost;
    println!(
        "recorder: of the frames handed to the writer up to {handed}, the file holds up to {}; {lost} never reached \
         the disk and are counted as not recorded",
        sum.last_frame_seq.map_or("none".to_string(), |s| s.to_string())
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sample_whose_report_has_not_come_is_not_lost() {
        let mut live = LiveStatus::default();
        // 12 sent, 10 of them in segments the twin reported on, 9 of those arrived
        let st = LinkStats { samples_sent: 12, samples_reported: 10, samples_arrived: 9, ..LinkStats::default() };
        live.take_link_stats(&st);
        assert_eq!((live.sent, live.lost), (12, 1));
        // everything reported, everything arrived: nothing lost, however much is in flight
        live.take_link_stats(&LinkStats { samples_sent: 40, samples_reported: 31, samples_arrived: 31, ..st });
        assert_eq!((live.sent, live.lost), (40, 0));
    }

    #[test]
    fn a_split_recording_names_its_parts_and_finds_an_earlier_ones() {
        let one = Split::default();
        assert_eq!(one.part_path(Path::new("d/run.mcap"), 0), Path::new("d/run.mcap"), "not split: the file asked for");
        let split = Split { every: Some(Duration::from_secs(60)), bytes: None };
        assert_eq!(split.part_path(Path::new("d/run.mcap"), 0), Path::new("d/run-000.mcap"));
        assert_eq!(split.part_path(Path::new("d/run.mcap"), 1234), Path::new("d/run-1234.mcap"));
        assert_eq!(split.part_path(Path::new("d/run"), 7), Path::new("d/run-007.mcap"), "no extension: .mcap");
        let dir = std::env::temp_dir().join(format!("twinsync-split-parts-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("scratch dir");
        for n in [
            "run-000.mcap",
            "run-1000.mcap",
            "run-999.mcap",
            "run-12.mcap",
            "run-001.mcap.partial",
            "runx-000.mcap",
            "run.mcap",
        ] {
            std::fs::write(dir.join(n), b"x").expect("file");
        }
        let found = split.existing_parts(&dir.join("run.mcap"));
        let names: Vec<_> = found.iter().filter_map(|p| p.file_name()?.to_str()).collect();
        assert_eq!(
            names,
            ["run-000.mcap", "run-999.mcap", "run-1000.mcap"],
            "only STEM-NNN.EXT are parts of it, by number"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn the_robot_description_names_the_links_the_transforms_name() {
        let links: std::collections::BTreeSet<&str> =
            PANDA_URDF.split("<link name=\"").skip(1).filter_map(|r| r.split('"').next()).collect();
        let tree: std::collections::BTreeSet<&str> = tf::links(&[0.0; 7]).iter().map(|l| l.child).collect();
        assert_eq!(links, tree);
        // the URDF's joint 4 origin is the DH row (a = 0.0825, alpha = pi/2)
        assert!(PANDA_URDF.contains(r#"<origin xyz="0.082500 0.000000 0.000000" rpy="1.570796 0.000000 0.000000"/>"#));
    }

    /// Security review (2026-12-23): the pose listener multiplied the twin's slot number by a
    /// million unchecked (a slot near u64::MAX overflowed: a panic in a debug build, a wrapped
    /// time in a release one).
    #[test]
    fn regression_a_pose_slot_past_any_clock_has_no_time_not_an_overflow() {
        let clock = WallClock { offset_ns: 1_700_000_000_000_000_000 };
        assert_eq!(clock.wall_of_slot(5), Some(1_700_000_000_005_000_000));
        assert_eq!(clock.wall_of_slot(u64::MAX / 1000), None);
        assert_eq!(clock.wall_of_slot(u64::MAX), None);
    }

    #[test]
    fn the_foxglove_layout_reads_topics_a_recording_has() {
        let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/foxglove-layout.json");
        let layout: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&p).expect("layout")).expect("json");
        let names: Vec<&str> = Topic::ALL.iter().map(|t| t.name()).collect();
        let mut seen = 0;
        for (id, panel) in layout["configById"].as_object().expect("panels") {
            for path in panel["paths"].as_array().into_iter().flatten() {
                let topic = path["value"].as_str().and_then(|v| v.split('.').next()).unwrap_or_default();
                assert!(names.contains(&topic), "{id} plots {topic}, which no recording has");
                seen += 1;
            }
            for layer in panel["layers"].as_object().into_iter().flat_map(|l| l.values()) {
                if let Some(topic) = layer["topic"].as_str() {
                    assert!(names.contains(&topic), "{id} draws {topic}, which no recording has");
                    seen += 1;
                }
            }
        }
        assert!(seen >= 5, "the layout reads {seen} topics");
    }
}
