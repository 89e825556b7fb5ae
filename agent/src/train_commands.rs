//! `agent`'s training and evaluation commands (feature `train`): `train`, `train-predictor`,
//! `export-actor` and `eval`.

use agent::eval::{table, EvalConfig, PredictorKind};
use std::path::PathBuf;

/// Arguments of `agent eval`.
#[derive(Debug, clap::Args)]
pub struct EvalArgs {
    /// A trajectory CSV (joints `t_s,q1..q7`, or an end-effector path `t_s,x,y,z`).
    #[arg(long)]
    pub trajectory: Option<PathBuf>,
    /// Recording to use from a file of several.
    #[arg(long)]
    pub group: Option<i64>,
    /// Time scale of an end-effector path file.
    #[arg(long, default_value_t = 1.0)]
    pub time_scale: f64,
    /// Length of the star session, s.
    #[arg(long, default_value_t = 20.0)]
    pub duration_s: f64,
    /// How many seeds (the star session, the channel and training), from --first-seed on.
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
    /// The first seed.
    #[arg(long, default_value_t = 1)]
    pub first_seed: u64,
    /// Constraint as a fraction of the Baseline's error (repeat for several).
    #[arg(long = "constraint-ratio", default_values_t = [0.0625, 0.125, 0.4375])]
    pub constraint_ratios: Vec<f64>,
    /// One-way delay, ms (D_max equals it).
    #[arg(long, default_value_t = 50.0)]
    pub delay_ms: f64,
    /// Packet loss probability.
    #[arg(long, default_value_t = 0.0)]
    pub loss: f64,
    /// Make the loss bursty: the mean length of a burst of lost packets (Gilbert's two-state
    /// chain with the long-run rate of --loss); without it the loss is Bernoulli.
    #[arg(long)]
    pub burst: Option<f64>,
    /// Twin predictor: hold, linear, kalman (fed the readings only), kalman-every-slot (the default
    /// before 2026-12-21), mlp (the ONNX model of --model).
    #[arg(long, default_value = "kalman")]
    pub predictor: PredictorKind,
    /// The ONNX predictor for --predictor mlp.
    #[arg(long, default_value = "models/mlp-predictor.onnx")]
    pub model: PathBuf,
    /// Largest segment, slots (the smallest is D_max).
    #[arg(long, default_value_t = 100)]
    pub w_max: u32,
    /// Step of the W grid of the exhaustive search.
    #[arg(long, default_value_t = 5)]
    pub w_step: u32,
    /// KC-TD3 training episodes per constraint (0 skips KC-TD3; the paper: 800).
    #[arg(long, default_value_t = 0)]
    pub episodes: usize,
    /// Also train these (repeatable): ddpg-lag, no-double-q, no-action-norm, full-state, the
    /// isolating variants mean-cost-target, no-cost-smoothing, rollout-lambda, forget-warmup, and
    /// best-feasible (the paper's training, the best actor on the training session kept).
    #[arg(long = "also")]
    pub also: Vec<agent::rl::kctd3::Variant>,
    /// Train only the learners of --also, not KC-TD3 itself (to split learners over processes).
    #[arg(long)]
    pub no_kc_td3: bool,
    /// Also train the learned event-triggered sender (KC-TD3's machinery setting the deadband
    /// sender's threshold and redundancy once a period; --episodes per bound; needs --out-dir,
    /// where its actor is written as ONNX).
    #[arg(long)]
    pub event_triggered: bool,
    /// The KC-TD3 variant the event-triggered sender learns with (kc-td3, rollout-lambda, ...).
    #[arg(long, default_value = "kc-td3")]
    pub event_variant: agent::rl::kctd3::Variant,
    /// Also run the self-calibrating sender (rows `calibrated`, tuned on nothing: its threshold
    /// set every window from the errors the device has learnt), and give every held-out row the
    /// oracle's load (the least static choice tuned on that session that meets its bound).
    #[arg(long)]
    pub calibrated: bool,
    /// The self-calibrating sender's margin: its mean is aimed at (1 - margin) x bound.
    #[arg(long, requires = "calibrated")]
    pub calibration_margin: Option<f64>,
    /// The quantile of the recent windows' error over threshold squared it takes as its model.
    #[arg(long, requires = "calibrated")]
    pub calibration_quantile: Option<f64>,
    /// Windows over which it pays back a debt of its ledger (or spends a slack).
    #[arg(long, requires = "calibrated")]
    pub calibration_horizon: Option<f64>,
    /// Write `{"rows": [...]}` here.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Keep each learner's training log, checkpoints and outcome here; runs already finished
    /// there are read back instead of trained again (a stopped evaluation resumes).
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Seeds evaluated at once (each learner trains on one thread).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Also score every tuned or trained policy on this many star sessions none of them saw
    /// (seeds from --held-out-first-seed on); rows with `"split": "held-out"`.
    #[arg(long, default_value_t = 0)]
    pub held_out_seeds: u64,
    /// The first held-out star seed.
    #[arg(long, default_value_t = 1001)]
    pub held_out_first_seed: u64,
    /// Speeds of the held-out star operator (1: the training motion; 2: strokes and pauses
    /// twice as fast); repeat or comma-separate for several.
    #[arg(long, value_delimiter = ',', default_values_t = [1.0])]
    pub held_out_speed: Vec<f64>,
    /// Also score every tuned or trained policy on this recording (a trajectory CSV, as
    /// --trajectory reads it; `PATH@SCALE` plays it SCALE times slower), its noise and channel
    /// seeded by --held-out-first-seed; rows with `"split": "held-out"` and `"motion":
    /// "recording NAME"`. Repeat for several.
    #[arg(long)]
    pub held_out_trajectory: Vec<String>,
    /// Track one joint (1-7) as the paper did (it tracked joint 1): every average over joints
    /// is then that joint's, so ratios set beside the paper's Table II directly.
    #[arg(long)]
    pub joint: Option<usize>,
}

/// Arguments of `agent train-predictor`.
#[derive(Debug, clap::Args)]
pub struct TrainPredictorArgs {
    /// Where to write the model.
    #[arg(long, default_value = "models/mlp-predictor.onnx")]
    pub out: PathBuf,
    /// Training sessions (star, seeds 101..).
    #[arg(long, default_value_t = 8)]
    pub sessions: u64,
    /// Adam steps.
    #[arg(long, default_value_t = 3000)]
    pub steps: usize,
    /// Seed of the networks and sampling.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Training operators: `default` uses the evaluation's operator for all sessions (the
    /// committed model); `varied` draws each session's star size, stroke speed and tremor (seeded).
    #[arg(long, default_value = "default")]
    pub operators: String,
    /// Write the held-out comparison as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Spacing of the samples training histories are rebuilt from, ms: MIN,MAX (uniform).
    #[arg(long, value_delimiter = ',', default_values_t = [5, 50])]
    pub spacing_ms: Vec<usize>,
    /// Train the correction to the Kalman filter's extrapolation instead of the future itself
    /// (the model is then run beside the filter; metadata `twinsync.residual_over = kalman-ca`).
    #[arg(long)]
    pub residual: bool,
}

pub fn train_predictor_cmd(a: TrainPredictorArgs) -> anyhow::Result<()> {
    use agent::predictor_training::{train_mlp, MlpTrainConfig};
    use codesign::onnx_predictor::{OnnxPredictor, DEFAULT_SCALE};
    anyhow::ensure!(
        a.spacing_ms.len() == 2 && a.spacing_ms[0] >= 1 && a.spacing_ms[0] <= a.spacing_ms[1],
        "--spacing-ms is MIN,MAX in milliseconds, 1 <= MIN <= MAX"
    );
    let cfg = MlpTrainConfig {
        steps: a.steps,
        seed: a.seed,
        residual: a.residual,
        spacing: (a.spacing_ms[0], a.spacing_ms[1]),
        ..MlpTrainConfig::default()
    };
    eprintln!("agent: simulating {} star sessions for training ...", a.sessions);
    anyhow::ensure!(matches!(a.operators.as_str(), "varied" | "default"), "--operators is `varied` or `default`");
    let trajs: Vec<_> = (0..a.sessions)
        .map(|k| agent::trajectory::star_with(101 + k, &training_operator(&a.operators, k)).map(|t| t.q))
        .collect::<Result<_, _>>()?;
    let start = std::time::Instant::now();
    let (layers, loss) = train_mlp(&trajs, &cfg)?;
    eprintln!("agent: {} Adam steps in {:.1} s, final loss {loss:.3e}", cfg.steps, start.elapsed().as_secs_f64());
    if let Some(dir) = a.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let mut meta = vec![
        ("twinsync.scale", DEFAULT_SCALE.to_string()),
        ("twinsync.convention", "input [batch, L_in]: last L_in rebuilt angles of one joint minus the newest, times scale; output [batch, H]: next H angles minus the newest, times scale".to_string()),
        ("twinsync.trained_on", format!("star sessions ({} operators), seeds 101..={}, histories rebuilt from samples {}..={} ms apart", a.operators, 100 + a.sessions, cfg.spacing.0, cfg.spacing.1)),
    ];
    if a.residual {
        meta.push(("twinsync.residual_over", "kalman-ca".to_string()));
    }
    codesign::onnx::write_dense(&a.out, &layers, "history", "prediction", &meta)?;
    let mlp = OnnxPredictor::load(&a.out)?;
    let report = predictors_on_held_out(&mlp, cfg.input_len, cfg.horizon)?;
    anyhow::ensure!(mlp.failures() == 0, "the ONNX model failed to run {} times", mlp.failures());
    if let Some(p) = a.json {
        std::fs::write(p, serde_json::to_string_pretty(&serde_json::json!({ "rows": report }))?)?;
    }
    println!("wrote {}", a.out.display());
    Ok(())
}

/// The k-th training session's operator: the evaluation's (`default`), or slower and smaller
/// strokes than it, down to a slow guiding hand (`varied`, seeded by k).
fn training_operator(operators: &str, k: u64) -> motion::operator::StarConfig {
    use rand::{Rng, SeedableRng};
    let base = motion::operator::StarConfig { duration_s: 20.0, ..Default::default() };
    if operators == "default" {
        return base;
    }
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(7_000 + k);
    motion::operator::StarConfig {
        radius_m: r.gen_range(0.05..0.16),
        stroke_s: r.gen_range(0.8..3.0),
        tremor_m: r.gen_range(0.0..2.0 * base.tremor_m),
        ..base
    }
}

/// Every predictor's MSE by horizon on sessions the model never saw (a star seed and a UNIMORE
/// recording, samples 10 and 35 ms apart), printed and returned as rows.
fn predictors_on_held_out(
    mlp: &codesign::onnx_predictor::OnnxPredictor,
    input_len: usize,
    horizon: usize,
) -> anyhow::Result<Vec<serde_json::Value>> {
    use agent::predictor_training::{held_out_cases, horizon_errors};
    use codesign::predict::{Hold, KalmanCa, LinearExtrapolation, Predictor};
    let held_out = vec![
        ("star seed 99 (held out)".to_string(), agent::trajectory::star(99, 20.0)?.q),
        (
            "UNIMORE rec 0".to_string(),
            agent::trajectory::ee_path_csv(
                std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../testdata/unimore-symbol17-rec0-6s.csv")),
                None,
                1.43,
                1,
            )?
            .q,
        ),
    ];
    let horizons = [10, 25, 50, 100, 150, 200, 250];
    let mut report = Vec::new();
    for (name, traj) in &held_out {
        for spacing in [10, 35] {
            let cases = held_out_cases(traj, 400, spacing, input_len, horizon, 7);
            println!("{name}, samples {spacing} ms apart: prediction MSE (deg^2) at horizon (ms)");
            println!("  {:<12} {}", "predictor", horizons.iter().map(|h| format!("{h:>10}")).collect::<String>());
            let mut preds: Vec<Box<dyn Predictor>> = vec![
                Box::new(Hold),
                Box::new(LinearExtrapolation::default()),
                // these cases carry no mask of which slots are readings, so the filter is the one
                // fed every slot (the committed horizon figures were made with it)
                Box::new(KalmanCa::every_slot()),
                Box::new(mlp.clone()),
            ];
            for p in preds.iter_mut() {
                let e = horizon_errors(p.as_mut(), &cases, &horizons);
                println!(
                    "  {:<12} {}",
                    e.predictor,
                    e.by_horizon.iter().map(|(_, v)| format!("{v:>10.3e}")).collect::<String>()
                );
                report.push(serde_json::json!({ "session": name, "spacing_ms": spacing, "predictor": e.predictor, "mse_deg2_by_horizon_ms": e.by_horizon }));
            }
        }
    }
    Ok(report)
}

/// Arguments of `agent train`.
#[derive(Debug, clap::Args)]
pub struct TrainArgs {
    /// A trajectory CSV (the star session when absent).
    #[arg(long)]
    pub trajectory: Option<PathBuf>,
    /// Time scale of an end-effector path file.
    #[arg(long, default_value_t = 1.0)]
    pub time_scale: f64,
    /// Length of the star session, s.
    #[arg(long, default_value_t = 20.0)]
    pub duration_s: f64,
    /// Constraint as a fraction of the Baseline's error.
    #[arg(long, default_value_t = 0.125)]
    pub constraint_ratio: f64,
    /// One-way delay, ms (D_max equals it).
    #[arg(long, default_value_t = 50.0)]
    pub delay_ms: f64,
    /// Packet loss probability.
    #[arg(long, default_value_t = 0.0)]
    pub loss: f64,
    /// Training episodes (the paper: 800).
    #[arg(long, default_value_t = 800)]
    pub episodes: usize,
    /// Seed of the session, channel, networks and exploration.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// kc-td3, no-double-q, no-action-norm or ddpg-lag.
    #[arg(long, default_value = "kc-td3")]
    pub variant: agent::rl::kctd3::Variant,
    /// Training log, one CSV row per episode.
    #[arg(long)]
    pub log: Option<PathBuf>,
    /// Where to write the trained actor (JSON); rewritten during training too.
    #[arg(long)]
    pub checkpoint: Option<PathBuf>,
    /// Rewrite the checkpoint every this many episodes (0: only at the end).
    #[arg(long, default_value_t = 50)]
    pub checkpoint_every: usize,
    /// Write the run's outcome (the trained policy run once over the session, with its
    /// per-segment trace, and the training throughput) as JSON here; if the file holds a finished
    /// run of the same seed and episodes, it is reported instead of training again.
    #[arg(long)]
    pub result: Option<PathBuf>,
}

pub fn train_cmd(a: TrainArgs) -> anyhow::Result<()> {
    use agent::rl::kctd3::{ActionSpace, KcTd3Config, Variant};
    use agent::runs::{train_recorded, RunFiles, RunSpec};
    anyhow::ensure!((0.0..1.0).contains(&a.loss), "--loss must be within [0, 1)");
    anyhow::ensure!(a.constraint_ratio > 0.0, "--constraint-ratio must be positive");
    let t = match &a.trajectory {
        Some(p) => agent::trajectory::from_csv(p, None, a.time_scale, a.seed)?,
        None => agent::trajectory::star(a.seed, a.duration_s)?,
    };
    let w_min = (a.delay_ms.ceil() as u32).max(1);
    let cfg = EvalConfig {
        delay_ms: a.delay_ms,
        loss: a.loss,
        burst: None,
        outage: 1e-5,
        constraint_ratios: vec![a.constraint_ratio],
        w_range: (w_min, 100.max(w_min)),
        w_step: 5,
        predictor: codesign::choice::PredictorChoice::KalmanCa,
        seed: a.seed,
        episodes: a.episodes,
        learners: Vec::new(),
        event_triggered: false,
        event_variant: agent::rl::kctd3::Variant::KcTd3,
        out_dir: None,
        calibration: None,
    };
    let env = cfg.env();
    let base = agent::baselines::baseline(&t.q, &env, w_min).avg_error_deg2;
    let bound = a.constraint_ratio * base;
    let space = ActionSpace {
        w_min,
        w_max: cfg.w_range.1,
        n_min: cfg.n_min(),
        interdependent: a.variant != Variant::NoActionNorm,
    };
    let kc = KcTd3Config { episodes: a.episodes, seed: a.seed, variant: a.variant, ..KcTd3Config::default() };
    eprintln!(
        "agent: training {:?} on {} for {} episodes; bound {bound:.3e} deg^2 ({} x baseline {base:.3e})",
        a.variant, t.name, a.episodes, a.constraint_ratio
    );
    let files =
        RunFiles { log: a.log, checkpoint: a.checkpoint, checkpoint_every: a.checkpoint_every, result: a.result };
    let spec = RunSpec { session: &t.name, constraint_ratio: a.constraint_ratio, baseline_error_deg2: base, space };
    let predictor = codesign::predict::KalmanCa::default();
    let r = train_recorded(&t.q, &env, &predictor, spec, &kc, &files, |e| {
        if e.episode % 10 == 9 {
            eprintln!(
                "agent: episode {:>4}/{}: load {:.3} error {:.3e} lambda {:.3}",
                e.episode + 1,
                a.episodes,
                e.load,
                e.avg_error_deg2,
                e.lambda
            );
        }
    })?;
    println!(
        "{:?} after {} episodes ({:.0} s, {:.0} steps/s, {:.0} updates/s): load {:.2} %, average error {:.3e} deg^2 (bound {bound:.3e}: {})",
        a.variant,
        a.episodes,
        r.train_seconds,
        r.env_steps as f64 / r.train_seconds,
        r.updates as f64 / r.train_seconds,
        100.0 * r.load,
        r.avg_error_deg2,
        if r.constraint_met() { "met" } else { "NOT met" }
    );
    Ok(())
}

/// `agent export-actor`: the checkpoint as ONNX, checked to plan as the checkpoint does.
pub fn export_actor_cmd(checkpoint: &std::path::Path, out: &std::path::Path) -> anyhow::Result<()> {
    let ck = agent::rl::checkpoint::Checkpoint::load(checkpoint)?;
    agent::rl::actor_export::export(&ck, out)?;
    let mut back = agent::policy::onnx_actor::OnnxActor::load(out)?;
    // the file must plan as the checkpoint does before it is handed on
    for e in [0.0, 0.5 * ck.bound_deg2, ck.bound_deg2, 2.0 * ck.bound_deg2] {
        anyhow::ensure!(back.plan(e) == ck.plan(e), "the ONNX actor disagrees with the checkpoint at {e}");
    }
    println!("wrote {}", out.display());
    Ok(())
}

pub fn eval_cmd(a: EvalArgs) -> anyhow::Result<()> {
    anyhow::ensure!(a.joint.is_none_or(|j| (1..=7).contains(&j)), "--joint must be within 1..=7");
    anyhow::ensure!(
        a.burst.is_none_or(|b| b.is_finite() && b > 1.0),
        "--burst is a mean burst length in packets, above 1 (without it the loss is Bernoulli)"
    );
    anyhow::ensure!(a.held_out_speed.iter().all(|s| *s > 0.0 && s.is_finite()), "--held-out-speed must be positive");
    let held_out = held_out_sessions(&a)?;
    let onnx_model = match a.predictor {
        PredictorKind::Mlp => Some(codesign::onnx_predictor::OnnxPredictor::load(&a.model)?),
        _ => None,
    };
    let choice = codesign::choice::PredictorChoice::new(a.predictor, onnx_model)?;
    let learners = learners(a.no_kc_td3, &a.also);
    anyhow::ensure!(a.delay_ms >= 0.0 && a.delay_ms.is_finite(), "--delay-ms must be a non-negative number");
    anyhow::ensure!((0.0..1.0).contains(&a.loss), "--loss must be within [0, 1)");
    anyhow::ensure!(a.constraint_ratios.iter().all(|r| *r > 0.0), "--constraint-ratio must be positive");
    let w_min = (a.delay_ms.ceil() as u32).max(1);
    anyhow::ensure!(a.w_max >= w_min, "--w-max {} is below D_max = {w_min} ms", a.w_max);
    if let Some(d) = &a.out_dir {
        std::fs::create_dir_all(d)?;
    }
    anyhow::ensure!(a.jobs >= 1, "--jobs must be at least 1");
    anyhow::ensure!(
        !a.event_triggered || (a.out_dir.is_some() && a.episodes > 0),
        "--event-triggered needs --out-dir (its actor is written there) and --episodes"
    );
    let setup = EvalSetup { a: &a, w_min, choice, learners, held_out };
    let results = evaluate_seeds(&setup);
    let untuned = if a.calibrated { untuned_held_out(&setup) } else { (Vec::new(), Vec::new()) };
    report(&a, w_min, results, untuned)
}

impl EvalArgs {
    /// `--calibrated` and its parameters (the defaults where a flag is absent).
    fn calibration(&self) -> Option<agent::policy::calibrate::CalibrationConfig> {
        let d = agent::policy::calibrate::CalibrationConfig::default();
        self.calibrated.then(|| agent::policy::calibrate::CalibrationConfig {
            margin: self.calibration_margin.unwrap_or(d.margin),
            quantile: self.calibration_quantile.unwrap_or(d.quantile),
            horizon_windows: self.calibration_horizon.unwrap_or(d.horizon_windows),
            ..d
        })
    }
}

/// `--joint`: the trajectory of that joint alone (the others held), or the whole arm.
fn only(joint: Option<usize>, t: agent::trajectory::Trajectory) -> agent::trajectory::Trajectory {
    match joint {
        Some(j) => t.joint_only(j - 1),
        None => t,
    }
}

/// The sessions a tuned or trained policy is also scored on (seed, trajectory, motion family):
/// the star at each `--held-out-speed` for each held-out seed, then each `--held-out-trajectory`.
fn held_out_sessions(a: &EvalArgs) -> anyhow::Result<Vec<(u64, agent::trajectory::Trajectory, String)>> {
    let mut held_out = Vec::new();
    for seed in a.held_out_first_seed..a.held_out_first_seed + a.held_out_seeds {
        for &speed in &a.held_out_speed {
            let (t, motion) = agent::trajectory::star_at_speed(seed, a.duration_s, speed)?;
            let mut t = only(a.joint, t);
            t.name = agent::trajectory::at_speed(&t.name, speed);
            held_out.push((seed, t, motion));
        }
    }
    for spec in &a.held_out_trajectory {
        let t = only(
            a.joint,
            agent::trajectory::from_spec(spec, a.held_out_first_seed)
                .map_err(|e| anyhow::anyhow!("--held-out-trajectory {e}"))?,
        );
        let path = std::path::Path::new(spec.rsplit_once('@').map_or(spec.as_str(), |(p, _)| p));
        let stem = path.file_stem().map_or_else(|| spec.clone(), |s| s.to_string_lossy().into_owned());
        held_out.push((a.held_out_first_seed, t, format!("recording {stem}")));
    }
    Ok(held_out)
}

/// The learners trained and scored, each with the name its rows carry.
fn learners(no_kc_td3: bool, also: &[agent::rl::kctd3::Variant]) -> Vec<(agent::rl::kctd3::Variant, &'static str)> {
    use agent::rl::kctd3::Variant;
    let mut learners = if no_kc_td3 { Vec::new() } else { vec![(Variant::KcTd3, "kc-td3")] };
    for &v in also {
        learners.push((
            v,
            match v {
                Variant::KcTd3 => "kc-td3",
                Variant::NoDoubleQ => "kc-td3 without double Q",
                Variant::NoActionNorm => "kc-td3 without action normalisation",
                Variant::DdpgLag => "ddpg-lag",
                Variant::FullState => "kc-td3 without state reduction",
                Variant::MeanCostTarget => "kc-td3 with a mean cost target",
                Variant::NoCostSmoothing => "kc-td3 without cost target smoothing",
                Variant::RolloutLambda => "kc-td3 with lambda from rollouts",
                Variant::ForgetWarmup => "kc-td3 forgetting the warm-up",
                Variant::BestFeasible => "kc-td3 keeping its best feasible actor",
            },
        ));
    }
    learners
}

/// What every seed of one evaluation shares.
struct EvalSetup<'a> {
    a: &'a EvalArgs,
    w_min: u32,
    choice: codesign::choice::PredictorChoice,
    learners: Vec<(agent::rl::kctd3::Variant, &'static str)>,
    held_out: Vec<(u64, agent::trajectory::Trajectory, String)>,
}

/// One seed's session name, Baseline error, rows (its own and the held-out ones) and the rows
/// that could not be made.
type Evaluated = (String, f64, Vec<agent::eval::Row>, Vec<agent::eval::RowFailure>);

/// The evaluation's settings for the session of `seed`.
fn eval_config(s: &EvalSetup<'_>, seed: u64) -> EvalConfig {
    let a = s.a;
    EvalConfig {
        delay_ms: a.delay_ms,
        loss: a.loss,
        burst: a.burst,
        outage: 1e-5,
        constraint_ratios: a.constraint_ratios.clone(),
        w_range: (s.w_min, a.w_max),
        w_step: a.w_step,
        predictor: s.choice.clone(),
        seed,
        episodes: a.episodes,
        learners: s.learners.clone(),
        event_triggered: a.event_triggered,
        event_variant: a.event_variant,
        out_dir: a.out_dir.clone(),
        calibration: a.calibration(),
    }
}

/// The held-out rows of the policies tuned on nothing, and the oracle's load of each (held-out
/// session, bound).
type Untuned = (Vec<agent::eval::Row>, Vec<(String, f64, Option<f64>)>);

/// The held-out sessions' rows of the policies tuned on nothing and their oracle loads
/// (session, ratio, load), `--jobs` workers taking the sessions in turn; in session order.
fn untuned_held_out(s: &EvalSetup<'_>) -> Untuned {
    let done = in_turns(&s.held_out, s.a.jobs, |(seed, held, motion)| {
        let cfg = EvalConfig { out_dir: None, ..eval_config(s, *seed) };
        (held.name.clone(), agent::eval::untuned_held_out(held, motion, &cfg))
    });
    let (mut rows, mut oracle) = (Vec::new(), Vec::new());
    for (name, (r, o)) in done {
        rows.extend(r);
        oracle.extend(o.into_iter().map(|(ratio, load)| (name.clone(), ratio, load)));
    }
    (rows, oracle)
}

/// One seed: its session, Table II on it, and the tuned and trained policies scored held out.
fn evaluate_seed(s: &EvalSetup<'_>, seed: u64) -> anyhow::Result<Evaluated> {
    let a = s.a;
    let t = only(
        a.joint,
        match &a.trajectory {
            Some(p) => agent::trajectory::from_csv(p, a.group, a.time_scale, seed)?,
            None => agent::trajectory::star(seed, a.duration_s)?,
        },
    );
    if let Some(n) = &t.note {
        eprintln!("agent: {}: {n}", t.name);
    }
    let cfg = eval_config(s, seed);
    let mut failures = Vec::new();
    let (base, mut rows) = table(&t, &cfg, &mut failures);
    for (held_seed, held, motion) in &s.held_out {
        let held_cfg = EvalConfig { seed: *held_seed, out_dir: None, ..cfg.clone() };
        let scored = agent::eval::score_held_out(&rows, &cfg, held, motion, &held_cfg, &mut failures);
        rows.extend(scored);
    }
    Ok((t.name, base, rows, failures))
}

/// Every seed, `--jobs` workers taking them in turn (seeds are independent); in seed order.
fn evaluate_seeds(s: &EvalSetup<'_>) -> Vec<anyhow::Result<Evaluated>> {
    let seed_list: Vec<u64> = (s.a.first_seed..s.a.first_seed + s.a.seeds).collect();
    in_turns(&seed_list, s.a.jobs, |&seed| evaluate_seed(s, seed))
}

/// `f` of every item, `jobs` workers taking the items in turn (they are independent); in the
/// items' order.
fn in_turns<T: Sync, R: Send>(items: &[T], jobs: usize, f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let done = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..jobs.min(items.len()) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(item) = items.get(i) else { break };
                let r = f(item);
                done.lock().unwrap_or_else(std::sync::PoisonError::into_inner).push((i, r));
            });
        }
    });
    let mut done = done.into_inner().unwrap_or_else(std::sync::PoisonError::into_inner);
    done.sort_by_key(|(i, _)| *i);
    done.into_iter().map(|(_, r)| r).collect()
}

/// Prints each seed's rows (and the means and pooled tails over seeds), writes `--json`, and
/// fails, after every row that could be made is out, if any could not.
/// `untuned` holds the held-out rows of the policies tuned on nothing and the oracle's load of
/// each (held-out session, bound), which every held-out row is given.
fn report(a: &EvalArgs, w_min: u32, results: Vec<anyhow::Result<Evaluated>>, untuned: Untuned) -> anyhow::Result<()> {
    let (mut all, mut failed) = (Vec::new(), Vec::new());
    let (untuned_rows, oracle) = untuned;
    let with_oracle = |mut rows: Vec<agent::eval::Row>| {
        for r in rows.iter_mut().filter(|r| r.split == "held-out") {
            let o = oracle.iter().find(|(s, ratio, _)| *s == r.session && *ratio == r.constraint_ratio);
            r.oracle_load = o.and_then(|o| o.2);
        }
        rows
    };
    for r in results {
        let (name, base, rows, failures) = r?;
        failed.extend(failures);
        println!(
            "{name} — delay {} ms, loss {}, W {w_min}..{}, predictor {:?}, baseline error {base:.3e} deg^2",
            a.delay_ms, a.loss, a.w_max, a.predictor
        );
        let rows = with_oracle(rows);
        print_rows(&rows);
        all.extend(rows);
    }
    if !untuned_rows.is_empty() {
        println!("held-out sessions, policies tuned on nothing");
        print_rows(&untuned_rows);
        all.extend(untuned_rows);
    }
    if a.seeds > 1 {
        println!("over {} seeds (mean; met = seeds meeting their own bound)", a.seeds);
        print_summary(&all);
    }
    let pooled = pooled_tails(&all);
    if a.seeds > 1 {
        print_pooled(&pooled);
    }
    if let Some(path) = &a.json {
        let mut doc = serde_json::json!({ "rows": all, "pooled_tails": pooled });
        if !failed.is_empty() {
            doc["failures"] = serde_json::to_value(&failed)?;
        }
        std::fs::write(path, serde_json::to_string_pretty(&doc)?)?;
    }
    // every row that could be made is printed and written; those that could not end it in error
    for f in &failed {
        eprintln!("agent: no row: {f}");
    }
    anyhow::ensure!(failed.is_empty(), "{} row(s) of the evaluation could not be made (said above)", failed.len());
    Ok(())
}

/// Per-segment errors of each (policy, bound, split) pooled over sessions, with bootstrap
/// intervals (`agent::stats::pooled_tail`; sessions are resampled whole).
fn pooled_tails(rows: &[agent::eval::Row]) -> Vec<serde_json::Value> {
    let mut keys: Vec<(String, f64, &'static str, String)> = Vec::new();
    for r in rows {
        let k = (r.policy.clone(), r.constraint_ratio, r.split, r.motion.clone());
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys.into_iter()
        .map(|(policy, ratio, split, motion)| {
            let group: Vec<&agent::eval::Row> = rows
                .iter()
                .filter(|r| r.policy == policy && r.constraint_ratio == ratio && r.split == split && r.motion == motion)
                .collect();
            // a row without windows (a learner's record read back without its actor) is named
            let missing: Vec<&str> =
                group.iter().filter(|r| r.tail_windows_deg2.is_empty()).map(|r| r.session.as_str()).collect();
            // one group per session scored: a held-out session scored by the policies of several
            // training sessions is still one session, and sessions are the independent units
            let mut sessions: Vec<(&str, Vec<f64>)> = Vec::new();
            for r in &group {
                match sessions.iter_mut().find(|(s, _)| *s == r.session) {
                    Some((_, w)) => w.extend_from_slice(&r.tail_windows_deg2),
                    None => sessions.push((&r.session, r.tail_windows_deg2.clone())),
                }
            }
            let groups: Vec<Vec<f64>> = sessions.into_iter().map(|(_, w)| w).collect();
            let tail = agent::stats::pooled_tail(&groups, 1);
            let ccdf = agent::stats::pooled_ccdf(&groups, 1);
            serde_json::json!({ "policy": policy, "constraint_ratio": ratio, "split": split, "motion": motion,
                "unit": "error over 100 ms windows", "tail_deg2": tail, "ccdf_deg2": ccdf,
                "sessions_without_windows": missing })
        })
        .collect()
}

fn print_pooled(pooled: &[serde_json::Value]) {
    println!("pooled error over 100 ms windows, deg^2 (95 % bootstrap intervals, sessions resampled)");
    for p in pooled {
        let t = &p["tail_deg2"];
        let est = |e: &serde_json::Value| {
            if e.is_null() {
                "—".to_string()
            } else {
                format!(
                    "{:.3e} [{:.3e}, {:.3e}]",
                    e["value"].as_f64().unwrap_or(f64::NAN),
                    e["lo"].as_f64().unwrap_or(f64::NAN),
                    e["hi"].as_f64().unwrap_or(f64::NAN)
                )
            }
        };
        println!(
            "  {:<22} {:>6} {:<8} {:<18} n={:<5} p99 {}  p99.9 {}  max {:.3e}",
            p["policy"].as_str().unwrap_or_default(),
            p["constraint_ratio"],
            p["split"].as_str().unwrap_or_default(),
            p["motion"].as_str().unwrap_or_default(),
            t["count"],
            est(&t["p99"]),
            est(&t["p999"]),
            t["max"].as_f64().unwrap_or(f64::NAN)
        );
    }
}

fn print_rows(rows: &[agent::eval::Row]) {
    println!(
        "  {:<36} {:<8} {:>6} {:>7} {:>11} {:>11} {:>11} {:>5}  plan",
        "policy", "split", "bound", "load", "avg deg^2", "p99", "max", "met"
    );
    for r in rows {
        let plan = match (r.plan, r.threshold_deg) {
            (Some((w, n)), _) => format!("W={w} n={n}"),
            (_, Some(th)) => format!("threshold {th:.3} deg"),
            _ => String::new(),
        };
        println!(
            "  {:<36} {:<8} {:>6.4} {:>6.1}% {:>11.3e} {:>11.3e} {:>11.3e} {:>5}  {plan}{}",
            r.policy,
            r.split,
            r.constraint_ratio,
            100.0 * r.load,
            r.avg_error_deg2,
            r.p99_error_deg2,
            r.segment_errors_deg2.iter().copied().fold(f64::NAN, f64::max),
            if r.constraint_met { "yes" } else { "NO" },
            match (&r.tuned_on, r.split) {
                (Some(s), _) => format!(" (tuned on {s}, scored on {})", r.session),
                (None, "held-out") => format!(" (tuned on nothing, scored on {})", r.session),
                _ => String::new(),
            }
        );
    }
}

fn print_summary(rows: &[agent::eval::Row]) {
    let mut keys: Vec<(String, f64, &str, &str)> = Vec::new();
    for r in rows {
        let k = (r.policy.clone(), r.constraint_ratio, r.split, r.motion.as_str());
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    println!(
        "  {:<36} {:<8} {:<18} {:>6} {:>7} {:>11} {:>8}",
        "policy", "split", "motion", "bound", "load", "avg/bound", "met"
    );
    for (policy, ratio, split, motion) in keys {
        let group: Vec<_> = rows
            .iter()
            .filter(|r| r.policy == policy && r.constraint_ratio == ratio && r.split == split && r.motion == motion)
            .collect();
        let n = group.len() as f64;
        let mean = |f: &dyn Fn(&agent::eval::Row) -> f64| group.iter().map(|r| f(r)).sum::<f64>() / n;
        let met = group.iter().filter(|r| r.constraint_met).count();
        println!(
            "  {:<36} {:<8} {:<18} {:>6.4} {:>6.2}% {:>11.3} {:>5}/{}",
            policy,
            split,
            motion,
            ratio,
            100.0 * mean(&|r| r.load),
            mean(&|r| r.avg_error_deg2 / (r.constraint_ratio * r.baseline_error_deg2)),
            met,
            group.len()
        );
    }
}
