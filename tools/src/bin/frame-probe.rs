//! `frame-probe`: a busy-polling subscriber process that measures the one-way iceoryx2 latency of
//! joint frames (receive time minus the frame's `sent_ns`, both `CLOCK_MONOTONIC`) and prints a
//! JSON summary when the frames stop.

use clap::Parser;
use std::time::{Duration, Instant};
use tools::latency::{histogram, summarise_ns, Summary};

/// Measures one-way latency of twinsync joint frames.
#[derive(Debug, Parser)]
struct Args {
    /// Service prefix.
    #[arg(long, default_value = "twinsync")]
    prefix: String,
    /// Give up after this many seconds.
    #[arg(long, default_value_t = 600)]
    max_seconds: u64,
    /// End once frames have stopped for this long, ms.
    #[arg(long, default_value_t = 1500)]
    idle_ms: u64,
}

#[derive(Debug, serde::Serialize)]
struct Report {
    latency_us: Summary,
    frames: u64,
    missed: u64,
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    let names = rt_core::ipc::ServiceNames::new(&args.prefix);
    let node = rt_core::ipc::create_node("frame-probe")?;
    let sub = rt_core::ipc::frame_subscriber(&node, &names, 256)?;
    println!("ready");
    let mut h = histogram();
    let (mut frames, mut missed, mut last_seq) = (0u64, 0u64, None::<u64>);
    let start = Instant::now();
    let mut last_frame = Instant::now();
    loop {
        match sub.receive() {
            Ok(Some(s)) => {
                let now = franka_facts::clock::monotonic_ns();
                h.saturating_record(now.saturating_sub(s.sent_ns).max(1));
                if let Some(prev) = last_seq {
                    missed += s.seq.saturating_sub(prev + 1);
                }
                last_seq = Some(s.seq);
                frames += 1;
                last_frame = Instant::now();
            }
            Ok(None) => {
                if (frames > 0 && last_frame.elapsed() > Duration::from_millis(args.idle_ms))
                    || start.elapsed().as_secs() > args.max_seconds
                {
                    break;
                }
                core::hint::spin_loop();
            }
            Err(e) => anyhow::bail!("receive failed: {e:?}"),
        }
    }
    println!("{}", serde_json::to_string(&Report { latency_us: summarise_ns(&h), frames, missed })?);
    Ok(())
}
