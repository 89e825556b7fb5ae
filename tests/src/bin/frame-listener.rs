//! A subscriber process for the system tests: subscribes to the joint frames, reports what it
//! receives on stdout, and can stop reading (stall) while staying attached.
//!
//! Lines: `cleaned N` (dead nodes removed at start), `ready`, `seq S` (newest sequence number,
//! every 100 frames), `stalled`.

use std::io::Write;
use std::time::Duration;

fn main() -> std::process::ExitCode {
    let mut prefix = String::from("twinsync");
    let mut stop_after: Option<u64> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match (a.as_str(), args.next()) {
            ("--prefix", Some(v)) => prefix = v,
            ("--stop-reading-after", Some(v)) => match v.parse() {
                Ok(n) => stop_after = Some(n),
                Err(_) => return usage(&format!("not a count: {v}")),
            },
            (other, _) => return usage(&format!("unknown argument {other}")),
        }
    }
    let cleaned = rt_core::ipc::cleanup_dead_nodes();
    let names = rt_core::ipc::ServiceNames::new(&prefix);
    let node = match rt_core::ipc::create_node("frame-listener") {
        Ok(n) => n,
        Err(e) => return fail(&e.to_string()),
    };
    let sub = match rt_core::ipc::frame_subscriber(&node, &names, 64) {
        Ok(s) => s,
        Err(e) => return fail(&e.to_string()),
    };
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "cleaned {cleaned}");
    let _ = writeln!(out, "ready");
    let _ = out.flush();
    let mut count = 0u64;
    loop {
        while let Ok(Some(sample)) = sub.receive() {
            count += 1;
            if count.is_multiple_of(100) {
                let _ = writeln!(out, "seq {}", sample.seq);
                let _ = out.flush();
            }
            if stop_after.is_some_and(|n| count >= n) {
                let _ = writeln!(out, "stalled");
                let _ = out.flush();
                // Attached but never reading again, until killed.
                loop {
                    std::thread::park();
                }
            }
        }
        std::thread::sleep(Duration::from_micros(200));
    }
}

fn usage(msg: &str) -> std::process::ExitCode {
    eprintln!("frame-listener: {msg}\nusage: frame-listener [--prefix P] [--stop-reading-after N]");
    std::process::ExitCode::from(2)
}

fn fail(msg: &str) -> std::process::ExitCode {
    eprintln!("frame-listener: {msg}");
    std::process::ExitCode::from(1)
}
