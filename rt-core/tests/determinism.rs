//! The simulated world is deterministic: the same seed gives byte-identical frame streams, and a
//! recorded run, replayed, gives the same stream again (copper-rs: record A == record B ==
//! resimulate(A)).

mod common;
use common::*;
use motion::operator::{star_session, StarConfig};
use motion::replay::{load_joint_replay, JointReplayOptions, ReplayedColumns};
use rt_core::ports::StreamTargets;
use rt_core::tick::TickConfig;
use sim_backend::faults::FaultPlan;

const TICKS: u64 = 4000;

fn star_run(seed: u64) -> Run {
    let stream = star_session(seed, &StarConfig { duration_s: 4.0, ..StarConfig::default() }).expect("reachable star");
    run_virtual(
        seed,
        stream.start_q_rad,
        TICKS,
        StreamTargets::new(stream.cursor()),
        FaultPlan::none(),
        TickConfig::default(),
    )
}

#[test]
fn the_same_seed_gives_byte_identical_frame_streams() {
    let (a, b) = (star_run(11), star_run(11));
    assert!(a.result.is_ok() && b.result.is_ok());
    assert_eq!(a.frames.len() as u64, TICKS);
    assert!(bytes(&a.frames) == bytes(&b.frames), "two runs of seed 11 differ");
    let c = star_run(12);
    assert!(bytes(&a.frames) != bytes(&c.frames), "seed 12 should differ from seed 11");
    // the arm really moved (not a trivially identical still stream)
    let moved = (a.frames[TICKS as usize - 1].q_rad[0] - a.frames[0].q_rad[0]).abs()
        + (a.frames[2000].q_rad[1] - a.frames[0].q_rad[1]).abs();
    assert!(moved > 0.01, "moved {moved} rad");
}

#[test]
fn a_recorded_run_replays_to_the_same_stream() {
    let original = star_run(21);
    let tmp = temp_dir("replay");
    let dir = tmp.path();
    let path = dir.join("star.csv");
    rt_core::record::write_frames_file(&path, &original.frames).expect("write recording");

    let replay = load_joint_replay(&path, &JointReplayOptions::default()).expect("recording loads");
    assert_eq!(replay.columns, ReplayedColumns::Commanded);
    assert!(!replay.report.irregular, "{}", replay.report);
    let again = run_virtual(
        21,
        replay.stream.start_q_rad,
        TICKS,
        StreamTargets::new(replay.stream.cursor()),
        FaultPlan::none(),
        TickConfig::default(),
    );
    assert!(again.result.is_ok());
    assert_eq!(again.frames.len(), original.frames.len());
    for (k, (a, b)) in original.frames.iter().zip(again.frames.iter()).enumerate() {
        assert!(a.to_bytes() == b.to_bytes(), "frame {k} differs:\n{a:?}\n{b:?}");
    }
}
