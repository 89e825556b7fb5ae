//! The bodies of the messages (what is sealed), field by field. Decoding checks every field an
//! authenticated peer could still get wrong; a body that fails is `Malformed`.

use super::bytes::{Reader, Short, Writer};
use super::MsgType;
use rt_core::link::{MAX_SAMPLES_PER_SEGMENT, MAX_SEGMENT_LEN_SLOTS};

/// Joints on the wire.
pub const JOINTS: usize = 7;

/// Most segment reports in one feedback datagram.
pub const MAX_REPORTS: usize = 64;

/// Predicted slots in one prediction chunk: 40 x 7 x 4 bytes fit a datagram with its headers.
pub const PREDICTION_CHUNK_SLOTS: usize = 40;

/// Longest prediction sent back, slots.
pub const MAX_PREDICTION_SLOTS: usize = 4096;

/// A body that does not decode or has a field out of range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Malformed(pub &'static str);

impl From<Short> for Malformed {
    fn from(_: Short) -> Self {
        Malformed("body too short")
    }
}

/// What the twin sends back.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FeedbackMode {
    /// Receive reports: which samples arrived and when (the device re-runs the twin).
    Report = 0,
    /// The twin's predicted trajectory after each close, chunked (as the paper sends it).
    Predictions = 1,
}

/// Device to twin: opens a session. The first is answered with a [`Challenge`] and nothing is
/// kept; the second carries the challenge's cookie back, and only then is a session allocated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Hello {
    /// Fresh random bytes of the device (half of the session keys' salt).
    pub device_nonce: [u8; 32],
    /// The device's clock, ns.
    pub device_time_ns: u64,
    /// The feedback the device asks for.
    pub feedback: FeedbackMode,
    /// Reports repeated per feedback datagram.
    pub redundancy: u8,
    /// The twin's cookie from its [`Challenge`] (all zero in the first Hello).
    pub cookie: crate::cookie::Cookie,
    /// The longest the twin may hold a close's report to coalesce it with others, ms; it also
    /// sends feedback at least this often while the session lives (the device's proof that the
    /// twin is alive). 0: a feedback datagram per close and none between (the Hello of before,
    /// 82 bytes, without the field, means 0).
    pub feedback_interval_ms: u16,
}

/// Twin to device: the stateless challenge (`crate::cookie`). No larger than the Hello it
/// answers; nothing is kept for it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Challenge {
    /// The Hello's `device_time_ns`, echoed (which Hello this answers).
    pub device_time_ns: u64,
    /// The cookie, bound to the device's address, session id and nonce.
    pub cookie: crate::cookie::Cookie,
}

/// Twin to device: accepts a session.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HelloAck {
    /// The device's nonce, echoed.
    pub device_nonce: [u8; 32],
    /// Fresh random bytes of the twin (the other half of the salt).
    pub twin_nonce: [u8; 32],
    /// The twin's clock, ns.
    pub twin_time_ns: u64,
}

/// Device to twin: one joint reading, sent the moment its frame arrives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Slot of the reading (the frame's seq).
    pub slot: u64,
    /// Robot time of the reading, device clock, ns.
    pub stamp_ns: u64,
    /// The segment's id (from 0 per session).
    pub segment_id: u32,
    /// W, slots.
    pub w: u16,
    /// n.
    pub n: u16,
    /// Which of the n samples this is, from 0 (its slot is first slot + floor(W/n) index).
    pub index: u16,
    /// D_max the device uses, µs (the twin drops older samples and closes segments by it).
    pub d_max_us: u32,
    /// Joint angles, rad, as f32 (error of at most 2.4e-7 rad, 1.4e-5 deg, per joint).
    pub q: [f32; JOINTS],
}

/// One closed segment, as the twin reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Report {
    /// The segment's id.
    pub segment_id: u32,
    /// Its effective slot minus its first slot (the first slot the twin showed the close in).
    pub effective_delta: u32,
    /// n as the twin knew it (0: it never heard of the segment: nothing arrived).
    pub n: u16,
    /// Bit i: sample i arrived in time.
    pub arrived: [u64; 16],
    /// Mean one-way delay of the arrived samples, units of 10 µs (saturating).
    pub mean_delay_10us: u16,
    /// Largest one-way delay of the arrived samples, units of 10 µs (saturating).
    pub max_delay_10us: u16,
}

impl Report {
    /// Bytes it takes on the wire.
    pub fn encoded_len(&self) -> usize {
        4 + 4 + 2 + usize::from(self.n).div_ceil(8) + 4
    }
}

/// Twin to device: receive reports, newest last (the last few repeated: a lost datagram is
/// covered by the next).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Feedback {
    /// Every close effective before this slot has been reported, in this datagram or before
    /// it (0: no news, as in every datagram but the last of several sent at once).
    pub as_of_slot: u64,
    /// Reports, in segment order.
    pub reports: Vec<Report>,
}

/// Twin to device: a chunk of the prediction made at a segment's close.
#[derive(Debug, Clone, PartialEq)]
pub struct PredictionChunk {
    /// The segment whose close made the prediction.
    pub segment_id: u32,
    /// Its effective slot minus its first slot.
    pub effective_delta: u32,
    /// The first predicted slot.
    pub start_slot: u64,
    /// Slots in the whole prediction.
    pub total: u16,
    /// Index of this chunk's first slot in the prediction.
    pub first: u16,
    /// Predicted joint angles, rad.
    pub q: Vec<[f32; JOINTS]>,
}

/// Device to twin: a probe of the path (at session start), then the heartbeat.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Probe {
    /// The probe's number.
    pub probe_id: u32,
    /// Device clock at sending, ns (t1).
    pub t1_ns: u64,
    /// The device's estimate of twin clock minus device clock, ns.
    pub offset_ns: i64,
    /// A slot and its robot time (device clock, ns), so the twin knows the device's slot now.
    pub slot_ref: u64,
    /// The robot time of `slot_ref`, ns.
    pub stamp_ref_ns: u64,
    /// D_max the device uses, µs (0 while probing).
    pub d_max_us: u32,
}

/// Twin to device: the probe's answer, with the twin's times and counters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ProbeReply {
    /// The probe answered.
    pub probe_id: u32,
    /// Its t1, echoed.
    pub t1_ns: u64,
    /// Twin clock when the probe arrived (t2).
    pub t2_ns: u64,
    /// Twin clock when this answer was sent (t3).
    pub t3_ns: u64,
    /// The twin's "as of" slot.
    pub as_of_slot: u64,
    /// Samples the twin accepted in this session.
    pub accepted: u64,
    /// Samples it dropped as stale.
    pub stale: u32,
    /// Samples it dropped as duplicates or late for their segment.
    pub duplicates: u32,
    /// One past the id of the newest segment it closed (0: none yet): `as_of_slot` holds once the
    /// device has every report before it.
    pub next_report_id: u64,
}

/// Device to twin: send reports again.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReportRequest {
    /// The first segment wanted.
    pub from_segment_id: u32,
    /// How many.
    pub count: u16,
}

/// Either way: the session ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Close {
    /// 0: normal end; 1: shutting down; 2: replaced by a new session; 3: the arm's frames
    /// stopped (rt-core ended or died): see [`Close::FRAMES_STOPPED`].
    pub reason: u8,
}

impl Close {
    /// The device is shutting down.
    pub const SHUTTING_DOWN: u8 = 1;
    /// The device ends the session because the arm's frames stopped coming.
    pub const FRAMES_STOPPED: u8 = 3;

    /// The reason in words, for the twin's log.
    pub fn why(reason: u8) -> &'static str {
        match reason {
            0 => "the device ended it",
            Self::SHUTTING_DOWN => "the device is shutting down",
            2 => "the device replaced it with a new session",
            Self::FRAMES_STOPPED => {
                "the arm's frames stopped at the device (rt-core ended or died): the arm is not moving"
            }
            _ => "the device closed it",
        }
    }
}

/// The latest slot a sample may name: 2^62 ms of robot time (146 million years of a monotonic
/// clock in milliseconds), so that every slot a segment plans, plus D_max, stays far from
/// overflowing.
pub const MAX_SLOT: u64 = 1 << 62;

/// A message body.
#[derive(Debug, Clone, PartialEq)]
pub enum Body {
    /// [`Hello`].
    Hello(Hello),
    /// [`HelloAck`].
    HelloAck(HelloAck),
    /// [`Challenge`].
    Challenge(Challenge),
    /// [`Sample`].
    Sample(Sample),
    /// [`Feedback`].
    Feedback(Feedback),
    /// [`PredictionChunk`].
    Prediction(PredictionChunk),
    /// [`Probe`].
    Probe(Probe),
    /// [`ProbeReply`].
    ProbeReply(ProbeReply),
    /// [`ReportRequest`].
    ReportRequest(ReportRequest),
    /// [`Close`].
    Close(Close),
}

impl Body {
    /// Its type.
    pub fn kind(&self) -> MsgType {
        match self {
            Body::Hello(_) => MsgType::Hello,
            Body::HelloAck(_) => MsgType::HelloAck,
            Body::Challenge(_) => MsgType::Challenge,
            Body::Sample(_) => MsgType::Sample,
            Body::Feedback(_) => MsgType::Feedback,
            Body::Prediction(_) => MsgType::Prediction,
            Body::Probe(_) => MsgType::Probe,
            Body::ProbeReply(_) => MsgType::ProbeReply,
            Body::ReportRequest(_) => MsgType::ReportRequest,
            Body::Close(_) => MsgType::Close,
        }
    }

    /// The plaintext bytes.
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(128);
        match self {
            Body::Hello(h) => {
                w.bytes(&h.device_nonce)
                    .u64(h.device_time_ns)
                    .u8(h.feedback as u8)
                    .u8(h.redundancy)
                    .bytes(&h.cookie)
                    .u16(h.feedback_interval_ms);
            }
            Body::Challenge(c) => {
                w.u64(c.device_time_ns).bytes(&c.cookie);
            }
            Body::HelloAck(a) => {
                w.bytes(&a.device_nonce).bytes(&a.twin_nonce).u64(a.twin_time_ns);
            }
            Body::Sample(s) => {
                w.u64(s.slot).u64(s.stamp_ns).u32(s.segment_id).u16(s.w).u16(s.n).u16(s.index).u32(s.d_max_us);
                for q in s.q {
                    w.f32(q);
                }
            }
            Body::Feedback(f) => {
                w.u64(f.as_of_slot).u8(f.reports.len().min(MAX_REPORTS) as u8);
                for r in f.reports.iter().take(MAX_REPORTS) {
                    w.u32(r.segment_id).u32(r.effective_delta).u16(r.n);
                    let mask_bytes = usize::from(r.n).div_ceil(8);
                    for i in 0..mask_bytes {
                        w.u8((r.arrived[i / 8] >> ((i % 8) * 8)) as u8);
                    }
                    w.u16(r.mean_delay_10us).u16(r.max_delay_10us);
                }
            }
            Body::Prediction(p) => {
                w.u32(p.segment_id).u32(p.effective_delta).u64(p.start_slot).u16(p.total).u16(p.first);
                w.u16(p.q.len() as u16);
                for q in &p.q {
                    for v in q {
                        w.f32(*v);
                    }
                }
            }
            Body::Probe(p) => {
                w.u32(p.probe_id).u64(p.t1_ns).i64(p.offset_ns).u64(p.slot_ref).u64(p.stamp_ref_ns).u32(p.d_max_us);
            }
            Body::ProbeReply(p) => {
                w.u32(p.probe_id).u64(p.t1_ns).u64(p.t2_ns).u64(p.t3_ns).u64(p.as_of_slot);
                w.u64(p.accepted).u32(p.stale).u32(p.duplicates).u64(p.next_report_id);
            }
            Body::ReportRequest(r) => {
                w.u32(r.from_segment_id).u16(r.count);
            }
            Body::Close(c) => {
                w.u8(c.reason);
            }
        }
        w.buf
    }

    /// Decodes a plaintext body of type `kind`; every field is checked.
    pub fn decode(kind: MsgType, plain: &[u8]) -> Result<Body, Malformed> {
        let mut r = Reader::new(plain);
        let body = match kind {
            MsgType::Hello => Body::Hello(Hello {
                device_nonce: r.bytes()?,
                device_time_ns: r.u64()?,
                feedback: match r.u8()? {
                    0 => FeedbackMode::Report,
                    1 => FeedbackMode::Predictions,
                    _ => return Err(Malformed("unknown feedback mode")),
                },
                redundancy: r.u8()?,
                cookie: r.bytes()?,
                feedback_interval_ms: if r.remaining() >= 2 { r.u16()? } else { 0 },
            }),
            MsgType::Challenge => Body::Challenge(Challenge { device_time_ns: r.u64()?, cookie: r.bytes()? }),
            MsgType::HelloAck => {
                Body::HelloAck(HelloAck { device_nonce: r.bytes()?, twin_nonce: r.bytes()?, twin_time_ns: r.u64()? })
            }
            MsgType::Sample => Body::Sample(sample(&mut r)?),
            MsgType::Feedback => Body::Feedback(feedback(&mut r)?),
            MsgType::Prediction => Body::Prediction(prediction(&mut r)?),
            MsgType::Probe => Body::Probe(Probe {
                probe_id: r.u32()?,
                t1_ns: r.u64()?,
                offset_ns: r.i64()?,
                slot_ref: r.u64()?,
                stamp_ref_ns: r.u64()?,
                d_max_us: r.u32()?,
            }),
            MsgType::ProbeReply => Body::ProbeReply(ProbeReply {
                probe_id: r.u32()?,
                t1_ns: r.u64()?,
                t2_ns: r.u64()?,
                t3_ns: r.u64()?,
                as_of_slot: r.u64()?,
                accepted: r.u64()?,
                stale: r.u32()?,
                duplicates: r.u32()?,
                next_report_id: r.u64()?,
            }),
            MsgType::ReportRequest => Body::ReportRequest(ReportRequest { from_segment_id: r.u32()?, count: r.u16()? }),
            MsgType::Close => Body::Close(Close { reason: r.u8()? }),
        };
        if r.remaining() != 0 {
            return Err(Malformed("trailing bytes"));
        }
        Ok(body)
    }
}

/// A sample: its plan, index, D_max and angles checked, and its slot on a robot's clock.
fn sample(r: &mut Reader<'_>) -> Result<Sample, Malformed> {
    let s = Sample {
        slot: r.u64()?,
        stamp_ns: r.u64()?,
        segment_id: r.u32()?,
        w: r.u16()?,
        n: r.u16()?,
        index: r.u16()?,
        d_max_us: r.u32()?,
        q: [r.f32()?, r.f32()?, r.f32()?, r.f32()?, r.f32()?, r.f32()?, r.f32()?],
    };
    check_plan(s.w, s.n)?;
    if s.index >= s.n {
        return Err(Malformed("sample index not below n"));
    }
    if s.d_max_us == 0 {
        return Err(Malformed("D_max of 0"));
    }
    if !s.q.iter().all(|v| v.is_finite()) {
        return Err(Malformed("joint angle not finite"));
    }
    let offset = u64::from(s.w / s.n) * u64::from(s.index);
    if offset > s.slot {
        return Err(Malformed("sample before slot 0"));
    }
    if s.slot > MAX_SLOT {
        return Err(Malformed("slot beyond any robot clock"));
    }
    Ok(s)
}

/// The twin's receive reports, consecutive segments, at most MAX_REPORTS.
fn feedback(r: &mut Reader<'_>) -> Result<Feedback, Malformed> {
    let as_of_slot = r.u64()?;
    let count = usize::from(r.u8()?);
    if count > MAX_REPORTS {
        return Err(Malformed("too many reports"));
    }
    let mut reports = Vec::with_capacity(count);
    for _ in 0..count {
        reports.push(report(r)?);
    }
    if reports.windows(2).any(|w| w[1].segment_id != w[0].segment_id.wrapping_add(1)) {
        return Err(Malformed("reports not consecutive"));
    }
    Ok(Feedback { as_of_slot, reports })
}

/// One segment's receive report: its arrival bits within n.
fn report(r: &mut Reader<'_>) -> Result<Report, Malformed> {
    let (segment_id, effective_delta, n) = (r.u32()?, r.u32()?, r.u16()?);
    if u32::from(n) > MAX_SAMPLES_PER_SEGMENT {
        return Err(Malformed("report of more than 1024 samples"));
    }
    let mut arrived = [0u64; 16];
    for i in 0..usize::from(n).div_ceil(8) {
        arrived[i / 8] |= u64::from(r.u8()?) << ((i % 8) * 8);
    }
    // bits past n (in the last byte) must be clear
    let bits = usize::from(n).div_ceil(8) * 8;
    if (usize::from(n)..bits).any(|i| (arrived[i / 64] >> (i % 64)) & 1 != 0) {
        return Err(Malformed("arrival bits beyond n"));
    }
    Ok(Report { segment_id, effective_delta, n, arrived, mean_delay_10us: r.u16()?, max_delay_10us: r.u16()? })
}

/// A chunk of the twin's prediction, within its total, every angle finite.
fn prediction(r: &mut Reader<'_>) -> Result<PredictionChunk, Malformed> {
    let (segment_id, effective_delta, start_slot) = (r.u32()?, r.u32()?, r.u64()?);
    let (total, first, count) = (r.u16()?, r.u16()?, r.u16()?);
    let count = usize::from(count);
    if count > PREDICTION_CHUNK_SLOTS || usize::from(total) > MAX_PREDICTION_SLOTS {
        return Err(Malformed("prediction chunk too long"));
    }
    if usize::from(first) + count > usize::from(total) {
        return Err(Malformed("prediction chunk beyond its total"));
    }
    let mut q = Vec::with_capacity(count);
    for _ in 0..count {
        let row = [r.f32()?, r.f32()?, r.f32()?, r.f32()?, r.f32()?, r.f32()?, r.f32()?];
        if !row.iter().all(|v| v.is_finite()) {
            return Err(Malformed("predicted angle not finite"));
        }
        q.push(row);
    }
    Ok(PredictionChunk { segment_id, effective_delta, start_slot, total, first, q })
}

fn check_plan(w: u16, n: u16) -> Result<(), Malformed> {
    if w == 0 || n == 0 || n > w {
        return Err(Malformed("plan with n outside 1..=W"));
    }
    if u32::from(w) > MAX_SEGMENT_LEN_SLOTS || u32::from(n) > MAX_SAMPLES_PER_SEGMENT {
        return Err(Malformed("plan beyond the link's limits"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Sample {
        Sample {
            slot: 1234,
            stamp_ns: 5_000_000_000,
            segment_id: 17,
            w: 70,
            n: 2,
            index: 1,
            d_max_us: 53_000,
            q: [0.1, -0.2, 0.3, -1.5, 0.0, 1.6, 0.7],
        }
    }

    /// One real body of every type.
    pub(crate) fn examples() -> Vec<Body> {
        let mut arrived = [0u64; 16];
        arrived[0] = 0b101;
        vec![
            Body::Hello(Hello {
                device_nonce: [7; 32],
                device_time_ns: 9,
                feedback: FeedbackMode::Predictions,
                redundancy: 4,
                cookie: [5; crate::cookie::COOKIE_LEN],
                feedback_interval_ms: 100,
            }),
            Body::Challenge(Challenge { device_time_ns: 9, cookie: [5; crate::cookie::COOKIE_LEN] }),
            Body::HelloAck(HelloAck { device_nonce: [7; 32], twin_nonce: [8; 32], twin_time_ns: 10 }),
            Body::Sample(sample()),
            Body::Feedback(Feedback {
                as_of_slot: 99,
                reports: vec![
                    Report {
                        segment_id: 4,
                        effective_delta: 60,
                        n: 3,
                        arrived,
                        mean_delay_10us: 5000,
                        max_delay_10us: 5010,
                    },
                    Report {
                        segment_id: 5,
                        effective_delta: 0,
                        n: 0,
                        arrived: [0; 16],
                        mean_delay_10us: 0,
                        max_delay_10us: 0,
                    },
                ],
            }),
            Body::Prediction(PredictionChunk {
                segment_id: 3,
                effective_delta: 4,
                start_slot: 5,
                total: 250,
                first: 40,
                q: vec![[0.5; JOINTS]; 40],
            }),
            Body::Probe(Probe { probe_id: 1, t1_ns: 2, offset_ns: -3, slot_ref: 4, stamp_ref_ns: 5, d_max_us: 6 }),
            Body::ProbeReply(ProbeReply {
                probe_id: 1,
                t1_ns: 2,
                t2_ns: 3,
                t3_ns: 4,
                as_of_slot: 5,
                accepted: 6,
                stale: 7,
                duplicates: 8,
                next_report_id: 9,
            }),
            Body::ReportRequest(ReportRequest { from_segment_id: 3, count: 9 }),
            Body::Close(Close { reason: 1 }),
        ]
    }

    #[test]
    fn every_body_round_trips() {
        for b in examples() {
            let bytes = b.encode();
            assert_eq!(Body::decode(b.kind(), &bytes), Ok(b.clone()), "{:?}", b.kind());
            // every truncation is refused, never a panic, except the Hello without its last
            // field (the feedback interval): the Hello of before, whose interval is 0
            for cut in 0..bytes.len() {
                match (&b, Body::decode(b.kind(), &bytes[..cut])) {
                    (Body::Hello(h), Ok(Body::Hello(old))) if cut == bytes.len() - 2 => {
                        assert_eq!(old, Hello { feedback_interval_ms: 0, ..*h });
                    }
                    (_, r) => assert!(r.is_err(), "{:?} cut at {cut}", b.kind()),
                }
            }
            let mut longer = bytes.clone();
            longer.push(0);
            assert_eq!(Body::decode(b.kind(), &longer), Err(Malformed("trailing bytes")));
        }
    }

    #[test]
    fn a_sample_is_58_bytes_and_checked() {
        assert_eq!(Body::Sample(sample()).encode().len(), 58);
        for (f, why) in [
            (Sample { n: 0, ..sample() }, "plan"),
            (Sample { n: 71, ..sample() }, "plan"),
            (Sample { index: 2, ..sample() }, "index"),
            (Sample { d_max_us: 0, ..sample() }, "D_max"),
            (Sample { q: [f32::NAN; JOINTS], ..sample() }, "finite"),
            (Sample { slot: 10, ..sample() }, "before slot 0"),
            // the fuzzer's: a slot near u64::MAX overflowed the segment's deadline at the twin
            (Sample { slot: u64::MAX - 3, ..sample() }, "beyond any robot clock"),
        ] {
            let e = Body::decode(MsgType::Sample, &Body::Sample(f).encode()).expect_err(why);
            assert!(e.0.contains(why), "{why}: {e:?}");
        }
    }

    #[test]
    fn a_full_feedback_datagram_fits() {
        let r = Report {
            segment_id: 0,
            effective_delta: 0,
            n: 1024,
            arrived: [u64::MAX; 16],
            mean_delay_10us: 0,
            max_delay_10us: 0,
        };
        // the twin packs reports up to the datagram limit; one report of 1024 samples always fits
        assert!(super::super::HEADER_LEN + 9 + r.encoded_len() + super::super::TAG_LEN <= super::super::MAX_DATAGRAM);
        let f = Body::Feedback(Feedback { as_of_slot: 0, reports: vec![r] });
        assert_eq!(Body::decode(MsgType::Feedback, &f.encode()), Ok(f));
    }

    /// The fuzzers' seeds of the wire (`fuzz/seeds/`): one real body of every type, as the
    /// `wire_datagram` target reads them (type byte, then the body), and a session of samples
    /// as the `twin_endpoint` target reads them, and a twin's as `device_link` and
    /// `device_feedback` read them.
    /// `TWINSYNC_WRITE_FUZZ_SEEDS=1` writes them; without
    /// it, the committed seeds must still be these messages.
    #[test]
    fn the_fuzz_seeds_are_real_messages() {
        let mut seeds: Vec<(String, Vec<u8>)> = examples()
            .iter()
            .map(|b| {
                let mut d = vec![b.kind() as u8];
                d.extend(b.encode());
                (format!("wire_datagram/{:?}", b.kind()).to_lowercase(), d)
            })
            .collect();
        // a segment of W = 70, n = 2 at slots 1234 and 1269, then a report request and a close
        let mut records = Vec::new();
        for (index, dt) in [(0u16, 0u8), (1, 35)] {
            let s = Body::Sample(Sample { index, slot: 1234 + u64::from(index) * 35, ..sample() }).encode();
            records.extend([MsgType::Sample as u8, dt, s.len() as u8]);
            records.extend(s);
        }
        for b in
            [Body::ReportRequest(ReportRequest { from_segment_id: 17, count: 1 }), Body::Close(Close { reason: 1 })]
        {
            let e = b.encode();
            records.extend([b.kind() as u8, 60, e.len() as u8]);
            records.extend(e);
        }
        seeds.push(("twin_endpoint/segment".into(), records));
        // what a twin sends a device, as the `device_link` target reads it (a u16 length: a
        // prediction chunk is longer than 255 bytes): a probe answer, reports, a prediction
        // chunk and a close
        let mut records = Vec::new();
        for b in examples().into_iter().filter(|b| {
            matches!(b.kind(), MsgType::ProbeReply | MsgType::Feedback | MsgType::Prediction | MsgType::Close)
        }) {
            let e = b.encode();
            records.push(b.kind() as u8);
            records.extend((e.len() as u16).to_le_bytes());
            records.extend(e);
        }
        seeds.push(("device_link/twin-session".into(), records.clone()));
        // the same as the device's feedback handling reads it (`device_feedback`): the segments
        // the reports and the chunk are of, started first (kind 0: id, first slot, W, n, policy)
        let mut started = Vec::new();
        for id in [3u32, 4, 5] {
            let mut b = id.to_le_bytes().to_vec();
            b.extend((1000 + u64::from(id) * 100).to_le_bytes());
            b.extend(100u32.to_le_bytes());
            b.extend(3u32.to_le_bytes());
            b.push(1);
            started.push(0u8);
            started.extend((b.len() as u16).to_le_bytes());
            started.extend(b);
        }
        started.extend(records);
        seeds.push(("device_feedback/twin-feedback".into(), started));
        for (name, bytes) in seeds {
            crate::fuzz_seeds::check(&name, &bytes);
        }
    }
}
