//! The learned event-triggered sender trained with KC-TD3's machinery ([`train_on`]): the
//! environment is [`EventEnv`] (a period a decision, the threshold and copies as the action), the
//! reward minus the readings sent per slot, the cost the twin's error over the period against
//! the bound. A recorded run keeps its training log, the actor as ONNX (what the evaluation and
//! the live agent run) and its outcome, and is read back instead of trained again.

use crate::baselines::Outcome;
use crate::env::EnvConfig;
use crate::event_env::{run_event_policy, EventEnv, EventTask};
use crate::policy::event_trigger::EVENT_STATE_DIM;
use crate::rl::kctd3::{train_on, EpisodeLog, KcTd3, KcTd3Config, LearnStep, LearningEnv, Variant};
use anyhow::Context;
use codesign::predict::Predictor;
use codesign::JOINTS;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The reward in training is minus the readings sent in the period (not per slot): of the
/// order of 1, as the cost over the bound is, so that neither drowns the other in the critics.
impl<P: Predictor> LearningEnv for EventEnv<P> {
    fn done(&self) -> bool {
        EventEnv::done(self)
    }
    fn step(&mut self, action: [f32; 2]) -> LearnStep {
        let period = f64::from(self.space().period_slots.max(1));
        let s = EventEnv::step(self, action);
        LearnStep { state: s.state.to_vec(), reward: s.reward * period, cost_deg2: s.cost_deg2, done: s.done }
    }
}

/// The deterministic policy of `agent` as a function of the state.
fn act(agent: &KcTd3) -> impl FnMut(&[f32; EVENT_STATE_DIM]) -> [f32; 2] + '_ {
    // a failed forward pass gives the safe end (NaN decodes to the finest threshold)
    |s| agent.act(s).unwrap_or([f32::NAN, f32::NAN])
}

/// Trains the sender on `traj` for `task`.
pub fn train_event<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    env_cfg: &EnvConfig,
    predictor: &P,
    task: EventTask,
    cfg: KcTd3Config,
    progress: impl FnMut(&EpisodeLog, &KcTd3),
) -> candle_core::Result<(KcTd3, Vec<EpisodeLog>)> {
    let EventTask { space, bound_deg2, .. } = task;
    train_on(
        cfg,
        EVENT_STATE_DIM,
        bound_deg2,
        || EventEnv::new(traj.clone(), env_cfg, predictor, space, bound_deg2),
        |agent| {
            let (o, _) = run_event_policy(traj, env_cfg, predictor, task, &[], act(agent));
            Ok((o.load, o.avg_error_deg2))
        },
        progress,
    )
}

/// What a recorded run wrote.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EventRunRecord {
    /// Session name.
    pub session: String,
    /// Seed of networks, exploration and replay.
    pub seed: u64,
    /// Bound over the Baseline's error.
    pub constraint_ratio: f64,
    /// The bound, deg^2.
    pub bound_deg2: f64,
    /// Training episodes.
    pub episodes: usize,
    /// Wall time of training, s.
    pub train_seconds: f64,
    /// Learning updates.
    pub updates: usize,
    /// The trained policy over its session: readings per slot.
    pub load: f64,
    /// Its average window error, deg^2.
    pub avg_error_deg2: f64,
}

/// Where a run keeps its files: `<stem>.log.csv`, `<stem>.actor.onnx`, `<stem>.result.json`.
#[derive(Debug, Clone)]
pub struct EventRunFiles {
    /// Training log, a row per episode.
    pub log: PathBuf,
    /// The trained actor.
    pub actor: PathBuf,
    /// The outcome; when it exists for the same episodes and seed, the run is read back.
    pub result: PathBuf,
}

impl EventRunFiles {
    /// The files of a run in `dir`, named by `stem`.
    pub fn in_dir(dir: &Path, stem: &str) -> Self {
        Self {
            log: dir.join(format!("{stem}.log.csv")),
            actor: dir.join(format!("{stem}.actor.onnx")),
            result: dir.join(format!("{stem}.result.json")),
        }
    }
}

/// The stem of an event-triggered run: session, bound ratio, seed and (when not the paper's
/// KC-TD3) the learner's variant.
pub fn event_stem(session: &str, ratio: f64, seed: u64, variant: Variant) -> String {
    let v = match variant {
        Variant::KcTd3 => String::new(),
        v => format!("-{}", v.name()),
    };
    format!("{}_event-triggered{v}_c{ratio}_s{seed}", crate::runs::slug(session))
}

/// Trains (or reads back) one run on the session `session` at `ratio` times its Baseline's
/// error; returns its record. The actor is at `files.actor`.
#[allow(clippy::too_many_arguments)]
pub fn train_event_recorded<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    env_cfg: &EnvConfig,
    predictor: &P,
    (session, ratio): (&str, f64),
    task: EventTask,
    cfg: &KcTd3Config,
    files: &EventRunFiles,
    mut progress: impl FnMut(&EpisodeLog),
) -> anyhow::Result<EventRunRecord> {
    if let Ok(done) = std::fs::read_to_string(&files.result) {
        if let Ok(r) = serde_json::from_str::<EventRunRecord>(&done) {
            if r.episodes == cfg.episodes && r.seed == cfg.seed && files.actor.exists() {
                return Ok(r);
            }
        }
    }
    let create = std::fs::File::create(&files.log).with_context(|| format!("cannot create {}", files.log.display()));
    let mut log = std::io::BufWriter::new(create?);
    writeln!(log, "episode,readings_per_period,avg_error_deg2,lambda,periods")?;
    let mut failure = None;
    let start = std::time::Instant::now();
    let (agent, _) = train_event(traj, env_cfg, predictor, task, cfg.clone(), |e, _| {
        if let Err(err) = writeln!(log, "{},{},{},{},{}", e.episode, e.load, e.avg_error_deg2, e.lambda, e.segments)
            .and_then(|_| log.flush())
        {
            failure.get_or_insert(err);
        }
        progress(e);
    })?;
    if let Some(e) = failure {
        return Err(anyhow::anyhow!("cannot write the training log {}: {e}", files.log.display()));
    }
    let secs = start.elapsed().as_secs_f64();
    crate::policy::event_actor::export(&agent.actor_layers()?, &task.space, task.bound_deg2, &files.actor)?;
    let (o, _) = run_event_policy(traj, env_cfg, predictor, task, &[], act(&agent));
    let record = EventRunRecord {
        session: session.to_string(),
        seed: cfg.seed,
        constraint_ratio: ratio,
        bound_deg2: task.bound_deg2,
        episodes: cfg.episodes,
        train_seconds: secs,
        updates: agent.updates(),
        load: o.load,
        avg_error_deg2: o.avg_error_deg2,
    };
    crate::atomic_file::write(&files.result, serde_json::to_string(&record)?)?;
    Ok(record)
}

/// Runs the exported actor at `path` over a session (both splits are scored through this, by
/// tract, as the live agent runs it); the state is normalised by `bound_deg2`.
pub fn score_actor<P: Predictor + Clone>(
    path: &Path,
    traj: &Arc<[[f64; JOINTS]]>,
    env_cfg: &EnvConfig,
    predictor: &P,
    bound_deg2: f64,
    window: usize,
) -> Result<Outcome, codesign::onnx::OnnxError> {
    let mut actor = crate::policy::event_actor::EventActor::load(path)?;
    let task = EventTask { space: actor.space(), bound_deg2, window };
    let (o, _) = run_event_policy(traj, env_cfg, predictor, task, &[], |s| actor.output(s));
    Ok(o)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::policy::event_trigger::EventSpace;
    use codesign::channel::ChannelConfig;
    use codesign::predict::LinearExtrapolation;
    use codesign::twin::TwinConfig;

    #[test]
    fn a_recorded_run_trains_deterministically_and_its_actor_scores_as_trained() {
        let traj: Arc<[[f64; JOINTS]]> = (0..3000)
            .map(|i| core::array::from_fn(|j| 0.3 * ((i as f64) * 1e-3 * (1.0 + 0.2 * j as f64)).sin()))
            .collect();
        let env = EnvConfig::new(ChannelConfig::table2(), TwinConfig::default(), 1);
        let p = LinearExtrapolation::default();
        let space = EventSpace::default();
        let cfg = KcTd3Config { episodes: 5, warmup_steps: 40, batch: 16, hidden: 16, seed: 2, ..Default::default() };
        let dir = std::env::temp_dir().join(format!("event-run-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let files = |name: &str| EventRunFiles::in_dir(&dir, name);
        let run = |name: &str| {
            let task = EventTask { space, bound_deg2: 1e-3, window: 50 };
            train_event_recorded(&traj, &env, &p, ("sine", 0.5), task, &cfg, &files(name), |_| {}).expect("trains")
        };
        let (a, b) = (run("a"), run("b"));
        assert_eq!((a.load, a.avg_error_deg2), (b.load, b.avg_error_deg2), "same seed, same policy");
        assert_eq!(std::fs::read(files("a").actor).ok(), std::fs::read(files("b").actor).ok(), "same actor bytes");
        let log = std::fs::read_to_string(files("a").log).expect("log");
        assert_eq!(log.lines().count(), 6, "header and a row per episode");
        assert!(log.lines().nth(1).is_some_and(|l| l.ends_with(",30")), "30 periods of 100 slots: {log}");
        // the actor through tract scores what training recorded
        let o = score_actor(&files("a").actor, &traj, &env, &p, 1e-3, 50).expect("scores");
        assert!(
            (o.load - a.load).abs() < 1e-9
                && (o.avg_error_deg2 - a.avg_error_deg2).abs() < 1e-6 * a.avg_error_deg2.max(1e-9)
        );
        // a finished run is read back, not trained again
        let mut marked = a.clone();
        marked.load = 0.123;
        std::fs::write(&files("a").result, serde_json::to_string(&marked).expect("json")).expect("write");
        assert_eq!(run("a").load, 0.123);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
