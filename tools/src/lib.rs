//! Shared pieces of twinsync's command-line tools: the cyclictest reference run, latency
//! summaries, the impairment proxy, the recorder, and finding sibling binaries.
#![warn(missing_docs)]

pub mod cyclictest;
pub mod demo;
pub mod figures;
pub mod impair;
pub mod latency;
pub mod profile;
pub mod record;
pub mod steal;
pub mod teleop;

use std::path::PathBuf;

/// A binary built next to the running one (the workspace's target folder).
pub fn sibling_binary(name: &str) -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    let dir = exe.parent()?;
    [dir.join(name), dir.join("..").join(name)].into_iter().find(|p| p.is_file())
}
