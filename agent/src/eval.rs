//! The paper's Table II on any trajectory: normalised load and average error of each policy at a
//! constraint given as a fraction of the no-prediction Baseline's error, plus the tail of the
//! per-segment error.

use crate::baselines::{self, Outcome};
use crate::env::EnvConfig;
use crate::policy::calibrate::CalibrationConfig;
use crate::policy::deadband::DeadbandGuard;
use crate::policy::event_trigger::EventSpace;
use crate::policy::onnx_actor::OnnxActor;
use crate::rl::kctd3::Variant;
use crate::trajectory::Trajectory;
use codesign::channel::{ChannelConfig, DelayModel, LossModel};
use codesign::choice::PredictorChoice;
use codesign::outage::min_samples;
pub use codesign::predict::PredictorKind;
use codesign::predict::{Hold, KalmanCa, LinearExtrapolation, Predictor};
use codesign::twin::TwinConfig;

/// Settings of an evaluation.
#[derive(Debug, Clone, serde::Serialize)]
pub struct EvalConfig {
    /// One-way delay each way, ms (D_max is the same: the paper's W >= D_max >= delay).
    pub delay_ms: f64,
    /// Loss probability (Bernoulli, or the long-run rate of bursty loss with `burst`).
    pub loss: f64,
    /// Mean length of a loss burst, packets: Gilbert's two-state chain (every packet of the bad
    /// state lost, none of the good) with the long-run rate `loss`. `None`: Bernoulli.
    #[serde(default)]
    pub burst: Option<f64>,
    /// Outage target for N_min.
    pub outage: f64,
    /// Constraints, as fractions of the Baseline's average error.
    pub constraint_ratios: Vec<f64>,
    /// Segment lengths searched, slots.
    pub w_range: (u32, u32),
    /// Step of the W grid, slots.
    pub w_step: u32,
    /// The twin's predictor (with its model for `mlp`).
    pub predictor: PredictorChoice,
    /// Seed of the channel and of training.
    pub seed: u64,
    /// KC-TD3 training episodes per constraint (0: no learned rows).
    pub episodes: usize,
    /// Learners to train, with their row names.
    pub learners: Vec<(Variant, &'static str)>,
    /// Also train the learned event-triggered sender (rows [`EVENT_TRIGGERED`]; `episodes` of
    /// KC-TD3's machinery per bound).
    #[serde(default)]
    pub event_triggered: bool,
    /// The KC-TD3 variant the event-triggered sender learns with (the paper's by default).
    pub event_variant: Variant,
    /// Where learners keep their training logs, checkpoints and outcomes (and where finished
    /// runs are read back from instead of trained again).
    pub out_dir: Option<std::path::PathBuf>,
    /// The self-calibrating sender's parameters: its rows ([`CALIBRATED`]) and the oracle
    /// beside every held-out row when set.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub calibration: Option<CalibrationConfig>,
}

impl EvalConfig {
    /// The environment settings.
    pub fn env(&self) -> EnvConfig {
        let d_max = self.delay_ms.ceil().max(1.0) as u32;
        let loss = match self.burst {
            _ if self.loss <= 0.0 => LossModel::None,
            Some(b) if b > 1.0 => LossModel::gilbert(self.loss, b),
            _ => LossModel::Bernoulli { p: self.loss },
        };
        let channel = ChannelConfig {
            forward: DelayModel::Constant { ms: self.delay_ms },
            feedback: DelayModel::Constant { ms: self.delay_ms },
            d_max_slots: d_max,
            loss,
            feedback_loss: LossModel::None,
        };
        EnvConfig::new(channel, TwinConfig::default(), self.seed)
    }

    /// The guarded deadband sender's heartbeat and redundancy: a reading at least every W_max
    /// slots (the co-design's longest segment), and copies from the long-run loss rate so that
    /// all of a trigger's copies are lost with probability at most 1e-3 if losses were independent.
    pub fn deadband_guard(&self) -> DeadbandGuard {
        DeadbandGuard::for_loss(self.loss, 1e-3, u64::from(self.w_range.1))
    }

    /// The resynchronising deadband sender's guard: the same heartbeat, one reading per trigger,
    /// the mirror rebuilt without each reading the twin reports lost.
    pub fn deadband_resync(&self) -> DeadbandGuard {
        DeadbandGuard::resynced(u64::from(self.w_range.1))
    }

    /// The guard of a guarded deadband row (`None`: not one).
    fn guard_named(&self, policy: &str) -> Option<DeadbandGuard> {
        match policy {
            GUARDED => Some(self.deadband_guard()),
            RESYNCED => Some(self.deadband_resync()),
            _ => None,
        }
    }

    /// The smallest n allowed: N_min from the outage target (2 without loss).
    pub fn n_min(&self) -> u32 {
        if self.loss > 0.0 {
            min_samples(self.loss, self.outage, self.w_range.0).unwrap_or(self.w_range.0)
        } else {
            2
        }
    }
}

/// One row of the table.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Row {
    /// Trajectory.
    pub session: String,
    /// Policy.
    pub policy: String,
    /// Constraint as a fraction of the Baseline's error.
    pub constraint_ratio: f64,
    /// Load: packets sent per slot of the session (time-weighted), the same for every policy.
    pub load: f64,
    /// Bytes a second on the wire, both directions, with headers, feedback and heartbeat.
    pub wire_bytes_per_s: f64,
    /// Average per-segment error, deg^2: what the bound applies to.
    pub avg_error_deg2: f64,
    /// Time-weighted error (the mean over slots), deg^2, beside it.
    pub time_avg_error_deg2: f64,
    /// 99th percentile of the per-segment error, deg^2.
    pub p99_error_deg2: f64,
    /// 99.9th percentile, deg^2.
    pub p999_error_deg2: f64,
    /// Whether the average error is at most the bound.
    pub constraint_met: bool,
    /// (W, n) of a static policy.
    pub plan: Option<(u32, u32)>,
    /// Deadband threshold, deg.
    pub threshold_deg: Option<f64>,
    /// The Baseline's average error on this session, deg^2 (the bound is ratio times this).
    pub baseline_error_deg2: f64,
    /// `train`: tuned or trained on this session; `held-out`: tuned on `tuned_on`, scored here.
    pub split: &'static str,
    /// The session the policy was tuned or trained on (held-out rows).
    pub tuned_on: Option<String>,
    /// Per-segment errors, deg^2 (not written with the row).
    #[serde(skip)]
    pub segment_errors_deg2: Vec<f64>,
    /// Errors over 100 ms windows, the pooled tails' unit (empty when not known).
    #[serde(skip)]
    pub tail_windows_deg2: Vec<f64>,
    /// The motion scored on: `training` (the session's own) or a held-out class such as
    /// `star` or `star at 2x speed`.
    pub motion: String,
    /// Held-out rows: the least load of a static choice tuned on this very session that meets
    /// its bound (exhaustive search's plan or the deadband's threshold), the best a policy tuned
    /// elsewhere could have done without changing its choice during the session.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub oracle_load: Option<f64>,
}

fn row(session: &str, policy: &str, ratio: f64, bound: f64, o: &Outcome) -> Row {
    Row {
        session: session.to_string(),
        policy: policy.to_string(),
        constraint_ratio: ratio,
        load: o.load,
        wire_bytes_per_s: o.wire_bytes_per_s,
        avg_error_deg2: o.avg_error_deg2,
        time_avg_error_deg2: o.time_avg_error_deg2,
        p99_error_deg2: o.error_quantile(0.99),
        p999_error_deg2: o.error_quantile(0.999),
        constraint_met: o.avg_error_deg2 <= bound,
        plan: o.plan,
        threshold_deg: o.threshold_deg,
        baseline_error_deg2: bound / ratio,
        split: "train",
        tuned_on: None,
        segment_errors_deg2: o.segment_errors_deg2.clone(),
        tail_windows_deg2: o.tail_windows_deg2.clone(),
        motion: "training".to_string(),
        oracle_load: None,
    }
}

fn with_predictor<R>(cfg: &EvalConfig, f: &mut dyn FnMut(&dyn PredictorFactory) -> R) -> R {
    // the concrete type of each choice, so the sweeps run it unboxed
    match &cfg.predictor {
        PredictorChoice::Mlp(m) => f(m.as_ref()),
        PredictorChoice::Hold => f(&Hold),
        PredictorChoice::Linear => f(&LinearExtrapolation::default()),
        PredictorChoice::KalmanCa => f(&KalmanCa::default()),
        PredictorChoice::KalmanEverySlot => f(&KalmanCa::every_slot()),
    }
}

/// Runs the policies that need a concrete predictor type.
trait PredictorFactory {
    fn sweep(&self, t: &Trajectory, cfg: &EvalConfig) -> Vec<Outcome>;
    fn deadband(&self, t: &Trajectory, cfg: &EvalConfig, bound: f64, window: usize) -> Option<Outcome>;
    fn deadband_at(&self, t: &Trajectory, cfg: &EvalConfig, threshold_deg: f64, window: usize) -> Outcome;
    fn guarded(
        &self,
        t: &Trajectory,
        cfg: &EvalConfig,
        guard: DeadbandGuard,
        bound: f64,
        window: usize,
    ) -> Option<Outcome>;
    fn guarded_at(
        &self,
        t: &Trajectory,
        cfg: &EvalConfig,
        guard: DeadbandGuard,
        threshold_deg: f64,
        window: usize,
    ) -> Outcome;
    fn kctd3(
        &self,
        t: &Trajectory,
        cfg: &EvalConfig,
        base: f64,
        ratio: f64,
        variant: Variant,
    ) -> Result<Outcome, RowError>;
    fn fixed_plan(&self, t: &Trajectory, cfg: &EvalConfig, plan: codesign::sampling::SegmentPlan) -> Outcome;
    fn actor(&self, t: &Trajectory, cfg: &EvalConfig, actor: &mut OnnxActor, bound: f64) -> Outcome;
    /// `Ok(None)`: no row without an out-dir (the actor is scored from the file training wrote).
    fn event(&self, t: &Trajectory, cfg: &EvalConfig, base: f64, ratio: f64) -> Result<Option<Outcome>, RowError>;
    fn event_actor(
        &self,
        t: &Trajectory,
        cfg: &EvalConfig,
        path: &std::path::Path,
        bound: f64,
    ) -> Result<Outcome, RowError>;
    fn calibrated(&self, t: &Trajectory, cfg: &EvalConfig, calibration: CalibrationConfig, bound: f64) -> Outcome;
}

impl<P: Predictor + Clone + Sync> PredictorFactory for P {
    fn fixed_plan(&self, t: &Trajectory, cfg: &EvalConfig, plan: codesign::sampling::SegmentPlan) -> Outcome {
        baselines::fixed(&t.q, &cfg.env(), self.clone(), plan)
    }
    fn actor(&self, t: &Trajectory, cfg: &EvalConfig, actor: &mut OnnxActor, bound: f64) -> Outcome {
        // the state as in training: the device's delayed e(k) over this session's own bound
        baselines::run_segments(&t.q, &cfg.env(), self.clone(), |e| {
            actor.plan_for_state(&[crate::policy::action::normalise_state(e, bound)])
        })
    }
    fn event(&self, t: &Trajectory, cfg: &EvalConfig, base: f64, ratio: f64) -> Result<Option<Outcome>, RowError> {
        use crate::event_env::EventTask;
        use crate::rl::event_learning::{event_stem, train_event_recorded, EventRunFiles};
        let Some(dir) = cfg.out_dir.as_ref() else { return Ok(None) };
        let files = EventRunFiles::in_dir(dir, &event_stem(&t.name, ratio, cfg.seed, cfg.event_variant));
        let variant = cfg.event_variant;
        let kc =
            crate::rl::kctd3::KcTd3Config { episodes: cfg.episodes, seed: cfg.seed, variant, ..Default::default() };
        let label = format!("{} event-triggered bound {ratio}", t.name);
        let window = cfg.w_range.0 as usize;
        let space = EventSpace { heartbeat_slots: u64::from(cfg.w_range.1), ..EventSpace::default() };
        let task = EventTask { space, bound_deg2: ratio * base, window };
        let run = train_event_recorded(&t.q, &cfg.env(), self, (&t.name, ratio), task, &kc, &files, |e| {
            if e.episode % 50 == 49 {
                eprintln!(
                    "agent: {label} episode {:>4}: {:.2} readings a period, error {:.3e}, lambda {:.3}",
                    e.episode + 1,
                    e.load,
                    e.avg_error_deg2,
                    e.lambda
                );
            }
        });
        run.map_err(|e| RowError::Training(format!("{e:#}")))?;
        // the row is the exported actor's, run by tract (as on held-out sessions)
        self.event_actor(t, cfg, &files.actor, ratio * base).map(Some)
    }
    fn event_actor(
        &self,
        t: &Trajectory,
        cfg: &EvalConfig,
        path: &std::path::Path,
        bound: f64,
    ) -> Result<Outcome, RowError> {
        crate::rl::event_learning::score_actor(path, &t.q, &cfg.env(), self, bound, cfg.w_range.0 as usize)
            .map_err(|e| RowError::EventActor(e.to_string()))
    }
    fn calibrated(&self, t: &Trajectory, cfg: &EvalConfig, calibration: CalibrationConfig, bound: f64) -> Outcome {
        let window = cfg.w_range.0 as usize;
        let env = cfg.env();
        let bound = crate::policy::calibrate_bound::BoundSpec::Deg2(bound);
        baselines::calibrated(&t.q, &env, self, bound, calibration, baselines::calibrated_guard(&env), window)
    }
    fn sweep(&self, t: &Trajectory, cfg: &EvalConfig) -> Vec<Outcome> {
        let plans = baselines::grid(cfg.w_range, cfg.w_step, cfg.n_min());
        baselines::sweep(&t.q, &cfg.env(), self, &plans)
    }
    fn deadband(&self, t: &Trajectory, cfg: &EvalConfig, bound: f64, window: usize) -> Option<Outcome> {
        baselines::tune_deadband(&t.q, &cfg.env(), self, bound, window)
    }
    fn deadband_at(&self, t: &Trajectory, cfg: &EvalConfig, threshold_deg: f64, window: usize) -> Outcome {
        baselines::deadband(&t.q, &cfg.env(), self, threshold_deg, window)
    }
    fn guarded(
        &self,
        t: &Trajectory,
        cfg: &EvalConfig,
        guard: DeadbandGuard,
        bound: f64,
        window: usize,
    ) -> Option<Outcome> {
        baselines::tune_deadband_guarded(&t.q, &cfg.env(), self, bound, guard, window)
    }
    fn guarded_at(
        &self,
        t: &Trajectory,
        cfg: &EvalConfig,
        guard: DeadbandGuard,
        threshold_deg: f64,
        window: usize,
    ) -> Outcome {
        baselines::deadband_guarded(&t.q, &cfg.env(), self, threshold_deg, guard, window, &[])
    }
    fn kctd3(
        &self,
        t: &Trajectory,
        cfg: &EvalConfig,
        base: f64,
        ratio: f64,
        variant: Variant,
    ) -> Result<Outcome, RowError> {
        use crate::rl::kctd3::{ActionSpace, KcTd3Config};
        use crate::runs::{stem, train_recorded, RunFiles, RunSpec};
        let space = ActionSpace {
            w_min: cfg.w_range.0,
            w_max: cfg.w_range.1,
            n_min: cfg.n_min(),
            interdependent: variant != Variant::NoActionNorm,
        };
        let kc = KcTd3Config { episodes: cfg.episodes, seed: cfg.seed, variant, ..KcTd3Config::default() };
        let files = match &cfg.out_dir {
            Some(dir) => RunFiles::in_dir(dir, &stem(&t.name, variant, ratio, cfg.seed)),
            None => RunFiles::default(),
        };
        let spec = RunSpec { session: &t.name, constraint_ratio: ratio, baseline_error_deg2: base, space };
        let label = format!("{} {variant:?} bound {ratio}", t.name);
        let run = train_recorded(&t.q, &cfg.env(), self, spec, &kc, &files, |e| {
            if e.episode % 50 == 49 {
                eprintln!(
                    "agent: {label} episode {:>4}: load {:.3} error {:.3e} lambda {:.3}",
                    e.episode + 1,
                    e.load,
                    e.avg_error_deg2,
                    e.lambda
                );
            }
        });
        let record = run.map_err(|e| RowError::Training(format!("{e:#}")))?;
        // the row is the deployed actor's: the ONNX file training wrote, run by tract over the
        // session (as on held-out sessions, so both splits are scored by one path); without an
        // out-dir there is none, and the training run's own record stands. An actor that was
        // written and does not load is a failure, not a row scored another way.
        let onnx = files.checkpoint.as_ref().map(|c| c.with_extension("onnx"));
        match onnx.as_deref().map(OnnxActor::load) {
            Some(Ok(mut actor)) => Ok(self.actor(t, cfg, &mut actor, ratio * base)),
            Some(Err(e)) => Err(RowError::ActorDoesNotLoad(e)),
            None => Ok(record.outcome()),
        }
    }
}

/// Why a learner's row could not be made.
#[derive(Debug, thiserror::Error)]
pub enum RowError {
    /// Its training failed.
    #[error("training failed: {0}")]
    Training(String),
    /// The actor training wrote does not load.
    #[error("the trained actor does not load: {0}")]
    ActorDoesNotLoad(codesign::onnx::OnnxError),
    /// The event-triggered actor cannot be run.
    #[error("cannot run the event-triggered actor: {0}")]
    EventActor(String),
}

/// A row the evaluation could not make (a learner whose training failed, an actor that does not
/// load or run, a table file that cannot be written): which, and why. The evaluation goes on with
/// the other rows, writes these beside them, and ends in an error.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RowFailure {
    /// The session.
    pub session: String,
    /// The row's policy (or the file that was not written).
    pub policy: String,
    /// The bound's ratio (0 for a file).
    pub constraint_ratio: f64,
    /// Why.
    pub why: String,
}

impl std::fmt::Display for RowFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {} at bound {}: {}", self.session, self.policy, self.constraint_ratio, self.why)
    }
}

fn failure(session: &str, policy: &str, ratio: f64, why: String) -> RowFailure {
    RowFailure { session: session.to_string(), policy: policy.to_string(), constraint_ratio: ratio, why }
}

/// The table for one trajectory: Baseline, then per constraint the best static plan found by
/// exhaustive search, the learners and the tuned deadband sender. With `cfg.out_dir`, it also
/// writes `<session>.table.json` there: every static plan's load and error (the fixed-policy map),
/// each row's per-segment errors (for tails), and the deadband sender's load and error over a
/// range of thresholds (its trade-off curve). A row that cannot be made goes to `failures`.
pub fn table(t: &Trajectory, cfg: &EvalConfig, failures: &mut Vec<RowFailure>) -> (f64, Vec<Row>) {
    let env = cfg.env();
    let base = baselines::baseline(&t.q, &env, cfg.w_range.0);
    let mut rows = Vec::new();
    let mut tails = Vec::new();
    let mut push = |policy: &str, ratio: f64, bound: f64, o: &Outcome| {
        rows.push(row(&t.name, policy, ratio, bound, o));
        tails.push(serde_json::json!({ "policy": policy, "constraint_ratio": ratio, "segment_errors_deg2": o.segment_errors_deg2 }));
    };
    push("baseline", 1.0, base.avg_error_deg2, &base);
    let outcomes = with_predictor(cfg, &mut |p| p.sweep(t, cfg));
    for &ratio in &cfg.constraint_ratios {
        let bound = ratio * base.avg_error_deg2;
        // when no static plan meets the bound, the row shows the most accurate one (not met)
        let most_accurate = outcomes.iter().min_by(|a, b| a.avg_error_deg2.total_cmp(&b.avg_error_deg2));
        if let Some(o) = baselines::best_static(&outcomes, bound).or(most_accurate) {
            push("exhaustive-search", ratio, bound, o);
        }
        if cfg.episodes > 0 {
            for &(variant, name) in &cfg.learners {
                match with_predictor(cfg, &mut |p| p.kctd3(t, cfg, base.avg_error_deg2, ratio, variant)) {
                    Ok(o) => push(name, ratio, bound, &o),
                    Err(why) => failures.push(failure(&t.name, name, ratio, why.to_string())),
                }
            }
        }
        if cfg.episodes > 0 && cfg.event_triggered {
            let name = event_triggered_name(cfg.event_variant);
            match with_predictor(cfg, &mut |p| p.event(t, cfg, base.avg_error_deg2, ratio)) {
                Ok(Some(o)) => push(&name, ratio, bound, &o),
                Ok(None) => {}
                Err(why) => failures.push(failure(&t.name, &name, ratio, why.to_string())),
            }
        }
        deadband_rows(t, cfg, ratio, bound, &mut push);
        if let Some(c) = cfg.calibration {
            push(CALIBRATED, ratio, bound, &with_predictor(cfg, &mut |p| p.calibrated(t, cfg, c, bound)));
        }
    }
    if let Some(dir) = &cfg.out_dir {
        let deadband: Vec<_> = DEADBAND_CURVE_DEG
            .iter()
            .map(|&th| {
                let o = with_predictor(cfg, &mut |p| p.deadband_at(t, cfg, th, cfg.w_range.0 as usize));
                serde_json::json!({ "threshold_deg": th, "load": o.load, "avg_error_deg2": o.avg_error_deg2 })
            })
            .collect();
        let map: Vec<_> = outcomes
            .iter()
            .filter_map(|o| o.plan.map(|(w, n)| serde_json::json!([w, n, o.load, o.avg_error_deg2])))
            .collect();
        let doc = serde_json::json!({
            "session": t.name,
            "seed": cfg.seed,
            "delay_ms": cfg.delay_ms,
            "loss": cfg.loss,
            "predictor": cfg.predictor,
            "baseline_error_deg2": base.avg_error_deg2,
            "rows": rows,
            "segment_errors": tails,
            "static_plans_w_n_load_error": map,
            "deadband_curve": deadband,
        });
        let path = dir.join(format!("{}.table.json", crate::runs::slug(&t.name)));
        if let Err(e) =
            serde_json::to_string(&doc).map_err(std::io::Error::other).and_then(|j| std::fs::write(&path, j))
        {
            failures.push(failure(&t.name, &path.display().to_string(), 0.0, format!("cannot write it: {e}")));
        }
    }
    (base.avg_error_deg2, rows)
}

/// The deadband senders' rows at one bound: the plain one, then with a heartbeat and loss-aware
/// redundancy, and with a heartbeat and a mirror resynchronised from the receive reports, each
/// tuned to the bound (when even the finest threshold misses it, the finest is shown, not met).
fn deadband_rows(
    t: &Trajectory,
    cfg: &EvalConfig,
    ratio: f64,
    bound: f64,
    push: &mut impl FnMut(&str, f64, f64, &Outcome),
) {
    match with_predictor(cfg, &mut |p| p.deadband(t, cfg, bound, cfg.w_range.0 as usize)) {
        Some(o) => push("deadband", ratio, bound, &o),
        // even the finest threshold misses the bound: show the finest (not met)
        None => {
            let o = with_predictor(cfg, &mut |p| p.deadband_at(t, cfg, 1e-4, cfg.w_range.0 as usize));
            push("deadband", ratio, bound, &o);
        }
    }
    // the same sender with a heartbeat and loss-aware redundancy, and with a heartbeat and a
    // mirror resynchronised from the receive reports, each tuned the same way
    let window = cfg.w_range.0 as usize;
    for name in [GUARDED, RESYNCED] {
        let Some(guard) = cfg.guard_named(name) else { continue };
        match with_predictor(cfg, &mut |p| p.guarded(t, cfg, guard, bound, window)) {
            Some(o) => push(name, ratio, bound, &o),
            None => {
                let o = with_predictor(cfg, &mut |p| p.guarded_at(t, cfg, guard, 1e-4, window));
                push(name, ratio, bound, &o);
            }
        }
    }
}

/// The policies tuned or trained on `trained` (its rows from [`table`]) scored on `held`, a
/// session none of them saw: the search's plan, the deadband's threshold and each learner's
/// final actor (read from `cfg.out_dir`, where training wrote it) run unchanged, against the
/// bound at the same ratio of `held`'s own Baseline. Rows carry `split: "held-out"`. A row that
/// cannot be scored goes to `failures`.
pub fn score_held_out(
    trained: &[Row],
    trained_cfg: &EvalConfig,
    held: &Trajectory,
    motion: &str,
    held_cfg: &EvalConfig,
    failures: &mut Vec<RowFailure>,
) -> Vec<Row> {
    let base = baselines::baseline(&held.q, &held_cfg.env(), held_cfg.w_range.0);
    let mut rows = Vec::new();
    let mut push = |r: &Row, o: &Outcome| {
        let bound = r.constraint_ratio * base.avg_error_deg2;
        let mut row = row(&held.name, &r.policy, r.constraint_ratio, bound, o);
        row.split = "held-out";
        row.tuned_on = Some(r.session.clone());
        row.motion = motion.to_string();
        rows.push(row);
    };
    // the self-calibrating sender is tuned on nothing: its held-out rows are made once per
    // session ([`untuned_held_out`]), not once per training session
    for r in trained.iter().filter(|r| r.split == "train" && r.policy != "baseline" && r.policy != CALIBRATED) {
        if r.policy == "exhaustive-search" {
            if let Some(plan) = r.plan.and_then(|(w, n)| codesign::sampling::SegmentPlan::new(w, n).ok()) {
                let o = with_predictor(held_cfg, &mut |p| p.fixed_plan(held, held_cfg, plan));
                push(r, &o);
            }
        } else if r.policy == "deadband" || held_cfg.guard_named(&r.policy).is_some() {
            if let Some(th) = r.threshold_deg {
                let window = held_cfg.w_range.0 as usize;
                let o = if let Some(guard) = held_cfg.guard_named(&r.policy) {
                    with_predictor(held_cfg, &mut |p| p.guarded_at(held, held_cfg, guard, th, window))
                } else {
                    with_predictor(held_cfg, &mut |p| p.deadband_at(held, held_cfg, th, window))
                };
                push(r, &o);
            }
        } else if r.policy == event_triggered_name(trained_cfg.event_variant) {
            let Some(dir) = &trained_cfg.out_dir else { continue };
            let stem = crate::rl::event_learning::event_stem(
                &r.session,
                r.constraint_ratio,
                trained_cfg.seed,
                trained_cfg.event_variant,
            );
            let path = dir.join(format!("{stem}.actor.onnx"));
            let bound = r.constraint_ratio * base.avg_error_deg2;
            match with_predictor(held_cfg, &mut |p| p.event_actor(held, held_cfg, &path, bound)) {
                Ok(o) => push(r, &o),
                Err(why) => failures.push(failure(&held.name, &r.policy, r.constraint_ratio, why.to_string())),
            }
        } else if let Some(&(variant, _)) = trained_cfg.learners.iter().find(|(_, name)| *name == r.policy) {
            if variant == Variant::FullState {
                continue; // its state is not the scalar error: not scored off its session
            }
            let Some(dir) = &trained_cfg.out_dir else { continue };
            let stem = crate::runs::stem(&r.session, variant, r.constraint_ratio, trained_cfg.seed);
            let path = dir.join(format!("{stem}.actor.onnx"));
            match OnnxActor::load(&path) {
                Ok(mut actor) => {
                    let bound = r.constraint_ratio * base.avg_error_deg2;
                    let o = with_predictor(held_cfg, &mut |p| p.actor(held, held_cfg, &mut actor, bound));
                    push(r, &o);
                }
                Err(e) => failures.push(failure(
                    &held.name,
                    &r.policy,
                    r.constraint_ratio,
                    format!("its actor (tuned on {}) does not load: {e}", r.session),
                )),
            }
        }
    }
    rows
}

/// The rows of `held` for the policies tuned on nothing (the self-calibrating sender, at each
/// bound of `cfg`), and the oracle's load at each bound: the least load of exhaustive search
/// and of the deadband tuned on `held` itself that meets the bound (`None` where neither does).
pub fn untuned_held_out(held: &Trajectory, motion: &str, cfg: &EvalConfig) -> (Vec<Row>, Vec<(f64, Option<f64>)>) {
    let base = baselines::baseline(&held.q, &cfg.env(), cfg.w_range.0).avg_error_deg2;
    let outcomes = with_predictor(cfg, &mut |p| p.sweep(held, cfg));
    let window = cfg.w_range.0 as usize;
    let (mut rows, mut oracle) = (Vec::new(), Vec::new());
    for &ratio in &cfg.constraint_ratios {
        let bound = ratio * base;
        let search = baselines::best_static(&outcomes, bound).map(|o| o.load);
        let deadband = with_predictor(cfg, &mut |p| p.deadband(held, cfg, bound, window)).map(|o| o.load);
        let least = [search, deadband].into_iter().flatten().min_by(f64::total_cmp);
        oracle.push((ratio, least));
        if let Some(c) = cfg.calibration {
            let o = with_predictor(cfg, &mut |p| p.calibrated(held, cfg, c, bound));
            let mut r = row(&held.name, CALIBRATED, ratio, bound, &o);
            r.split = "held-out";
            r.motion = motion.to_string();
            r.oracle_load = least;
            rows.push(r);
        }
    }
    (rows, oracle)
}

/// The row name of the self-calibrating sender ([`crate::policy::calibrate`]).
pub const CALIBRATED: &str = "calibrated";

/// The row name of the learned event-triggered sender (trained with the paper's KC-TD3).
pub const EVENT_TRIGGERED: &str = "event-triggered";

/// The row name of the learned event-triggered sender trained with `variant`: [`EVENT_TRIGGERED`]
/// for the paper's KC-TD3, else with the variant's name after it ("event-triggered,
/// best-feasible"), so that two variants' rows never share a name.
pub fn event_triggered_name(variant: Variant) -> String {
    match variant {
        Variant::KcTd3 => EVENT_TRIGGERED.to_string(),
        v => format!("{EVENT_TRIGGERED}, {}", v.name()),
    }
}

/// The row name of the deadband sender with a heartbeat and loss-aware redundancy.
pub const GUARDED: &str = "deadband-guarded";

/// The row name of the deadband sender with a heartbeat and a mirror resynchronised from the
/// twin's receive reports ([`crate::policy::deadband::DeadbandGuard::resynced`]).
pub const RESYNCED: &str = "deadband-resynced";

/// Thresholds of the deadband sender's trade-off curve, deg.
pub const DEADBAND_CURVE_DEG: [f64; 12] = [0.03, 0.05, 0.1, 0.15, 0.2, 0.3, 0.45, 0.6, 0.8, 1.0, 1.5, 2.0];

#[cfg(test)]
mod naming_tests {
    use super::*;

    #[test]
    fn each_event_variant_has_its_own_row_name() {
        assert_eq!(event_triggered_name(Variant::KcTd3), EVENT_TRIGGERED, "the paper's keeps the name rows had");
        assert_eq!(event_triggered_name(Variant::BestFeasible), "event-triggered, best-feasible");
        assert_eq!(event_triggered_name(Variant::RolloutLambda), "event-triggered, rollout-lambda");
    }
}
