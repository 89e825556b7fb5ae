//! The loop's health reaches other processes: `RtStats` over iceoryx2, about once a second and once
//! more at the end, with counts that match the session's summary.

use rt_core::config::{FileConfig, Settings};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

#[test]
fn rt_stats_are_published_and_agree_with_the_summary() {
    let prefix = system_tests::prefix("stats");
    let names = rt_core::ipc::ServiceNames::new(&prefix);
    let node = rt_core::ipc::create_node("rt-stats-test").expect("node");
    let sub = rt_core::ipc::rt_stats_service(&node, &names)
        .expect("service")
        .subscriber_builder()
        .buffer_size(4)
        .create()
        .expect("subscriber");
    let toml = format!("[session]\nduration = \"2500ms\"\nclock = \"real-time\"\nsource = \"hold\"\n[rt]\npriority = 0\nlock-memory = false\n[ipc]\nservice-prefix = \"{prefix}\"\n");
    let s = Settings::from_file_config(&FileConfig::parse(&toml, std::path::Path::new("t.toml")).expect("toml"))
        .expect("valid");
    let session = std::thread::spawn(move || rt_core::session::run_session(&s, Arc::new(AtomicBool::new(false))));
    // Samples live as long as their publisher: read them while the session runs.
    let mut received = Vec::new();
    while !session.is_finished() {
        while let Ok(Some(sample)) = sub.receive() {
            received.push(*sample.payload());
        }
        std::thread::sleep(std::time::Duration::from_millis(5)); // a polling interval, not a timing assumption
    }
    let summary = session.join().expect("session thread").expect("session");
    assert!(received.len() >= 2, "one publication a second: got {}", received.len());
    for st in &received {
        // Counters and samples are read while the loop runs: allow for the tick in flight and
        // for samples still in the queue, nothing more.
        assert!(st.ticks <= summary.ticks);
        assert!(st.frames_published >= st.ticks && st.frames_published <= st.ticks + 1, "every tick published: {st:?}");
        let undrained = st.ticks.saturating_sub(st.lateness_ns.count);
        assert!(st.lateness_ns.count <= st.ticks + 1 && undrained <= rt_core::stats::SAMPLE_QUEUE_LEN as u64, "{st:?}");
        assert!(
            st.lateness_ns.p50 > 0
                && st.lateness_ns.p50 <= st.lateness_ns.p99
                && st.lateness_ns.p99 <= st.lateness_ns.max
        );
    }
    assert!(received.windows(2).all(|w| w[0].seq < w[1].seq && w[0].ticks < w[1].ticks));
}
