//! `twinsync recover`: a recording whose recorder was killed (no summary, no index, perhaps a
//! chunk cut in half) becomes a valid indexed MCAP file with every message of its whole chunks.
//! The recorder closes a chunk at least once a second, so what is lost is at most the last
//! second before the kill.

use anyhow::Context;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// What a recovery kept.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Recovered {
    /// The file read.
    pub input: PathBuf,
    /// The file written.
    pub output: PathBuf,
    /// Messages kept, per topic.
    pub messages: BTreeMap<String, u64>,
    /// Every message kept.
    pub total_messages: u64,
    /// Log time of the first and the last message kept, ns.
    pub log_time_ns: Option<(u64, u64)>,
    /// Whether the input was already a finished file (its end magic was there).
    pub input_was_finished: bool,
    /// Why reading stopped before the end (a cut chunk or record), if it did.
    pub stopped_at: Option<String>,
}

/// Reads `input` as far as its records are whole and writes them to `output`, indexed.
pub fn recover(input: &Path, output: &Path) -> anyhow::Result<Recovered> {
    if input.canonicalize().ok().zip(output.canonicalize().ok()).is_some_and(|(a, b)| a == b) {
        anyhow::bail!("recover writes a new file: give an output other than the input");
    }
    let data = std::fs::read(input).with_context(|| format!("cannot read {}", input.display()))?;
    if data.len() < mcap::MAGIC.len() || &data[..mcap::MAGIC.len()] != mcap::MAGIC {
        anyhow::bail!("{} is not an MCAP file (no magic at its start)", input.display());
    }
    let finished = data.ends_with(mcap::MAGIC) && data.len() >= 2 * mcap::MAGIC.len();
    let mut out = Recovered {
        input: input.to_path_buf(),
        output: output.to_path_buf(),
        input_was_finished: finished,
        ..Default::default()
    };
    let file = std::fs::File::create(output).with_context(|| format!("cannot create {}", output.display()))?;
    let mut w = mcap::WriteOptions::new()
        .compression(Some(mcap::Compression::Zstd))
        .profile("")
        .library(concat!("twinsync-recover ", env!("CARGO_PKG_VERSION")))
        .create(std::io::BufWriter::new(file))?;
    rt_core::recording_source::check_chunk_sizes(&data, input)?;
    let stream = mcap::MessageStream::new_with_options(&data, mcap::read::Options::IgnoreEndMagic.into())
        .context("cannot start reading")?;
    for m in stream {
        match m {
            Ok(m) => {
                let (lo, hi) = out.log_time_ns.unwrap_or((m.log_time, m.log_time));
                out.log_time_ns = Some((lo.min(m.log_time), hi.max(m.log_time)));
                *out.messages.entry(m.channel.topic.clone()).or_insert(0) += 1;
                out.total_messages += 1;
                w.write(&m).context("cannot write the recovered file")?;
            }
            Err(e) => {
                out.stopped_at = Some(e.to_string());
                break;
            }
        }
    }
    w.finish().context("cannot write the recovered file's summary and index")?;
    Ok(out)
}

/// The frames a recording cut short still holds, as `twinsync recover` would keep them: how many
/// `/arm/frame_timing` messages its whole chunks hold, and the newest frame's sequence number.
/// The recorder asks this of a part it could not finish, so that the frames it reports written
/// are the frames a reader gets back, not those it handed to a writer whose last chunk never
/// reached the disk.
pub fn frames_kept(path: &Path) -> anyhow::Result<(u64, Option<u64>)> {
    let data = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    if data.len() < mcap::MAGIC.len() || &data[..mcap::MAGIC.len()] != mcap::MAGIC {
        return Ok((0, None));
    }
    rt_core::recording_source::check_chunk_sizes(&data, path)?;
    let stream = mcap::MessageStream::new_with_options(&data, mcap::read::Options::IgnoreEndMagic.into())
        .context("cannot start reading")?;
    let topic = super::topics::Topic::FrameTiming.name();
    let (mut n, mut last) = (0u64, None);
    for m in stream.map_while(Result::ok) {
        if m.channel.topic == topic {
            n += 1;
            let seq = serde_json::from_slice::<serde_json::Value>(&m.data).ok().and_then(|v| v["seq"].as_u64());
            last = seq.or(last);
        }
    }
    Ok((n, last))
}
