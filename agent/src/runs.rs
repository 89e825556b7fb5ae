//! One recorded training run: KC-TD3 (or an ablation) trained on a session, its training log as CSV
//! (flushed every episode), checkpoints during training, and the outcome — the trained policy run
//! once over the session, with its per-segment trace and the training throughput — as JSON. A run
//! whose outcome file already exists is read back instead of trained again, so a long evaluation
//! that was stopped picks up where it was.

use crate::baselines::Outcome;
use crate::env::EnvConfig;
use crate::rl::checkpoint::Checkpoint;
use crate::rl::kctd3::{run_policy, train, ActionSpace, EpisodeLog, KcTd3Config, Variant};
use anyhow::Context;
use codesign::predict::Predictor;
use codesign::JOINTS;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The outcome of a run, as written to its result file.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunRecord {
    /// Session name.
    pub session: String,
    /// Learner.
    pub variant: String,
    /// Seed of networks, exploration and replay.
    pub seed: u64,
    /// Bound over the Baseline's error.
    pub constraint_ratio: f64,
    /// The Baseline's average error, deg^2.
    pub baseline_error_deg2: f64,
    /// The bound, deg^2.
    pub bound_deg2: f64,
    /// Training episodes.
    pub episodes: usize,
    /// Wall time of training, s.
    pub train_seconds: f64,
    /// Environment steps (segments) taken in training.
    pub env_steps: usize,
    /// Learning updates (critic updates; the actor every second one).
    pub updates: usize,
    /// Load of the trained policy: packets per slot (sum of n over sum of W).
    pub load: f64,
    /// Its average segment error, deg^2.
    pub avg_error_deg2: f64,
    /// (W, n, error deg^2) per segment.
    pub trace: Vec<(u32, u32, f64)>,
}

impl RunRecord {
    /// As an [`Outcome`] (for tables and tails).
    pub fn outcome(&self) -> Outcome {
        // from the trace, so a record written before the load was time-weighted reads back by
        // today's definitions
        Outcome::of_segments(&self.trace, self.trace.first().map(|(w, n, _)| (*w, *n)))
    }

    /// Whether the average error is within the bound.
    pub fn constraint_met(&self) -> bool {
        self.avg_error_deg2 <= self.bound_deg2
    }
}

/// Where a run keeps its files (any may be absent).
#[derive(Debug, Clone, Default)]
pub struct RunFiles {
    /// Training log, one CSV row per episode.
    pub log: Option<PathBuf>,
    /// Actor checkpoint (JSON), rewritten every `checkpoint_every` episodes and at the end, when
    /// the same actor is also written as ONNX beside it (extension `.onnx`).
    pub checkpoint: Option<PathBuf>,
    /// Episodes between checkpoints (0: only at the end).
    pub checkpoint_every: usize,
    /// The outcome (JSON); when it exists and reads back, the run is not trained again.
    pub result: Option<PathBuf>,
}

impl RunFiles {
    /// The files of a run in `dir`, named by `stem`.
    pub fn in_dir(dir: &Path, stem: &str) -> Self {
        Self {
            log: Some(dir.join(format!("{stem}.log.csv"))),
            checkpoint: Some(dir.join(format!("{stem}.actor.json"))),
            checkpoint_every: 50,
            result: Some(dir.join(format!("{stem}.result.json"))),
        }
    }
}

/// A session name as a file name: lower-case letters, digits and single dashes.
pub fn slug(session: &str) -> String {
    let mut s: String =
        session.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '-' }).collect();
    while s.contains("--") {
        s = s.replace("--", "-");
    }
    s.trim_matches('-').to_string()
}

/// A file-name stem for a run: the session's [`slug`], the learner, the bound ratio and the seed.
pub fn stem(session: &str, variant: Variant, ratio: f64, seed: u64) -> String {
    format!("{}_{}_c{ratio}_s{seed}", slug(session), variant.name())
}

/// What the run is: the session and the learner's settings.
#[derive(Debug, Clone, Copy)]
pub struct RunSpec<'a> {
    /// Session name (for the record).
    pub session: &'a str,
    /// Bound over the Baseline's error.
    pub constraint_ratio: f64,
    /// The Baseline's average error, deg^2.
    pub baseline_error_deg2: f64,
    /// Action space.
    pub space: ActionSpace,
}

/// Trains (or reads back) one run and writes its files.
pub fn train_recorded<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    env: &EnvConfig,
    predictor: &P,
    spec: RunSpec<'_>,
    cfg: &KcTd3Config,
    files: &RunFiles,
    mut progress: impl FnMut(&EpisodeLog),
) -> anyhow::Result<RunRecord> {
    if let Some(done) = files.result.as_deref().and_then(|p| std::fs::read_to_string(p).ok()) {
        if let Ok(r) = serde_json::from_str::<RunRecord>(&done) {
            if r.episodes == cfg.episodes && r.seed == cfg.seed {
                return Ok(r);
            }
        }
    }
    let bound = spec.constraint_ratio * spec.baseline_error_deg2;
    let mut log = match &files.log {
        Some(p) => {
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(p).with_context(|| format!("cannot create {}", p.display()))?,
            );
            writeln!(f, "episode,load,avg_error_deg2,lambda,segments")?;
            Some(f)
        }
        None => None,
    };
    let mut failure: Option<anyhow::Error> = None;
    let start = std::time::Instant::now();
    let (learner, episodes) = train(traj, env, predictor, spec.space, bound, cfg.clone(), |e, learner| {
        if let Some(f) = log.as_mut() {
            // flushed every episode so an interrupted run keeps what it had
            if let Err(err) = writeln!(f, "{},{},{},{},{}", e.episode, e.load, e.avg_error_deg2, e.lambda, e.segments)
                .and_then(|_| f.flush())
            {
                failure.get_or_insert(anyhow::anyhow!("cannot write the training log: {err}"));
            }
        }
        let every = files.checkpoint_every;
        if let Some(p) = files.checkpoint.as_ref().filter(|_| every > 0 && (e.episode + 1) % every == 0) {
            let saved = Checkpoint::of(learner, cfg, spec.space, bound)
                .map_err(anyhow::Error::from)
                .and_then(|c| Ok(c.save(p)?));
            if let Err(err) = saved {
                failure.get_or_insert(err.context("cannot write a checkpoint"));
            }
        }
        progress(e);
    })?;
    if let Some(e) = failure {
        return Err(e);
    }
    let secs = start.elapsed().as_secs_f64();
    if let Some(p) = &files.checkpoint {
        let ck = Checkpoint::of(&learner, cfg, spec.space, bound)?;
        ck.save(p)?;
        // the same actor as ONNX for the live agent, beside the JSON
        crate::rl::actor_export::export(&ck, &p.with_extension("onnx"))?;
    }
    let run = run_policy(&learner, traj, env, predictor.clone(), spec.space, bound)?;
    let record = RunRecord {
        session: spec.session.to_string(),
        variant: cfg.variant.name(),
        seed: cfg.seed,
        constraint_ratio: spec.constraint_ratio,
        baseline_error_deg2: spec.baseline_error_deg2,
        bound_deg2: bound,
        episodes: cfg.episodes,
        train_seconds: secs,
        env_steps: episodes.iter().map(|e| e.segments).sum(),
        updates: learner.updates(),
        load: run.load,
        avg_error_deg2: run.avg_error_deg2,
        trace: run.trace,
    };
    if let Some(p) = &files.result {
        crate::atomic_file::write(p, serde_json::to_string(&record)?)?;
    }
    Ok(record)
}

#[cfg(test)]
mod tests {
    use super::*;

    use codesign::channel::ChannelConfig;
    use codesign::predict::LinearExtrapolation;
    use codesign::twin::TwinConfig;

    #[test]
    fn a_finished_run_is_read_back_and_a_different_one_trains() {
        let traj: Arc<[[f64; JOINTS]]> =
            (0..2000).map(|i| core::array::from_fn(|j| 0.2 * (i as f64 * 1e-3 * (1.0 + j as f64)).sin())).collect();
        let env = EnvConfig::new(ChannelConfig::table2(), TwinConfig::default(), 1);
        let space = ActionSpace { w_min: 50, w_max: 100, n_min: 2, interdependent: true };
        let spec = RunSpec { session: "sine", constraint_ratio: 0.5, baseline_error_deg2: 0.02, space };
        let dir = std::env::temp_dir().join(format!("agent-runs-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let files = RunFiles::in_dir(&dir, "sine");
        let cfg = KcTd3Config { episodes: 3, warmup_steps: 20, batch: 8, hidden: 8, ..KcTd3Config::default() };
        let first =
            train_recorded(&traj, &env, &LinearExtrapolation::default(), spec, &cfg, &files, |_| {}).expect("trains");
        let log = std::fs::read_to_string(files.log.as_ref().expect("log")).expect("log written");
        assert_eq!(log.lines().count(), 4, "header and one row per episode");
        let logged: usize =
            log.lines().skip(1).map(|l| l.rsplit(',').next().and_then(|v| v.parse::<usize>().ok()).unwrap_or(0)).sum();
        assert_eq!(first.env_steps, logged, "steps are the segments of the three logged episodes");
        assert!(first.trace.len() >= 2000 / 100 && first.trace.len() <= 2000 / 50 + 1);
        let ckpt = files.checkpoint.as_ref().expect("ckpt");
        let ck = Checkpoint::load(ckpt).expect("checkpoint");
        let mut onnx = crate::policy::onnx_actor::OnnxActor::load(&ckpt.with_extension("onnx")).expect("ONNX actor");
        assert_eq!(onnx.plan(0.01), ck.plan(0.01));
        // mark the stored outcome: reading it back returns the mark, so nothing was retrained
        let result = files.result.as_ref().expect("result");
        let mut stored = first.clone();
        stored.load = 0.123_456;
        std::fs::write(result, serde_json::to_string(&stored).expect("json")).expect("write");
        let again = train_recorded(&traj, &env, &LinearExtrapolation::default(), spec, &cfg, &files, |_| {})
            .expect("reads back");
        assert_eq!(again.load, 0.123_456);
        // another episode count is another run
        let longer = KcTd3Config { episodes: 4, ..cfg };
        let other = train_recorded(&traj, &env, &LinearExtrapolation::default(), spec, &longer, &files, |_| {})
            .expect("trains");
        assert_eq!(other.episodes, 4);
        assert_ne!(other.load, 0.123_456);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn stems_are_file_names() {
        assert_eq!(stem("star (seed 3, 20 s)", Variant::DdpgLag, 0.125, 3), "star-seed-3-20-s_ddpg-lag_c0.125_s3");
    }
}
