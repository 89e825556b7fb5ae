//! What the bridge device makes of an authenticated twin's feedback, past the link
//! (`bridge::device::feedback`): reports matched to the segments the device sent and turned into
//! the agent's `SegmentClosed`, and prediction chunks put back together. The link (fuzzed by
//! `device_link`) hands these on once a datagram opens under the session, so their content is
//! the twin's to choose. Nothing may panic, and what comes out must hold: a whole prediction
//! is as long as its chunks said (at most what the feedback type holds) and made of
//! chunks of that one prediction, a report maps
//! only to a segment the device started, and the predictions being put together stay bounded.
//!
//! Input: records of [kind u8][len u16 LE][body ...]. Kind 0 starts a segment (its id, first
//! slot and plan from the body); any other kind is a wire message type whose body is decoded
//! as the link decodes it (Feedback and Prediction bodies are fed on, the rest ignored).
#![no_main]
use codesign::sampling::SegmentPlan;
use bridge::device::feedback::{segment_closed, ChunkOutcome, Predictions, SentLog, MAX_ASSEMBLING};
use bridge::device::timeline::Started;
use bridge::wire::{Body, MsgType};
use libfuzzer_sys::fuzz_target;
use rt_core::link::{PolicyId, MAX_PREDICTION_SLOTS};

#[path = "../common/records.rs"]
mod records;
use records::records;

fn word<const N: usize>(b: &[u8], at: usize) -> [u8; N] {
    let mut w = [0u8; N];
    for (i, x) in w.iter_mut().enumerate() {
        *x = b.get(at + i).copied().unwrap_or(0);
    }
    w
}

fn started(b: &[u8]) -> Started {
    Started {
        id: u32::from_le_bytes(word(b, 0)),
        first_slot: u64::from_le_bytes(word(b, 4)),
        plan: SegmentPlan {
            segment_len_slots: u32::from_le_bytes(word(b, 12)),
            samples_per_segment: u32::from_le_bytes(word(b, 16)),
        },
        policy: if b.get(20).is_some_and(|p| p % 2 == 1) { PolicyId::Fixed } else { PolicyId::Default },
    }
}

fuzz_target!(|data: &[u8]| {
    let mut sent = SentLog::new(64);
    let mut started_ids = std::collections::BTreeSet::new();
    let mut predictions = Predictions::default();
    for (kind, body) in records(data) {
        if kind == 0 {
            let s = started(body);
            started_ids.insert(s.id);
            sent.insert(s);
            continue;
        }
        let Ok(kind) = MsgType::try_from(kind) else { continue };
        match Body::decode(kind, body) {
            Ok(Body::Feedback(f)) => {
                for r in &f.reports {
                    let Some(seg) = sent.get(r.segment_id) else { continue };
                    assert!(started_ids.contains(&seg.id));
                    let fb = segment_closed(&seg, r, f.as_of_slot, 1);
                    assert_eq!(fb.segment_id, u64::from(r.segment_id));
                    assert!(fb.effective_slot >= seg.first_slot);
                    let _ = fb.arrived_count();
                }
            }
            Ok(Body::Prediction(chunk)) => {
                if let ChunkOutcome::Whole(p) = predictions.on_chunk(&chunk, sent.get(chunk.segment_id), 1) {
                    assert!(p.len as usize <= MAX_PREDICTION_SLOTS);
                    // every row from chunks of this one prediction
                    assert_eq!(p.len as usize, usize::from(chunk.total).min(MAX_PREDICTION_SLOTS));
                    assert_eq!(p.start_slot, chunk.start_slot);
                }
                assert!(predictions.assembling() <= MAX_ASSEMBLING);
            }
            _ => {}
        }
    }
});
