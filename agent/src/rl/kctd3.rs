//! KC-TD3 (Meng et al., JSAC 2023): primal–dual TD3 with the paper's four pieces of expert knowledge
//! — twin reward critics with a min target and twin cost critics with a max target; the scalar
//! error as the state; the (W, n/W) action with a sigmoid on the share; the accelerated dual update
//! (APDO) from replay samples every `lambda_every` iterations — plus TD3's delayed actor updates,
//! target policy smoothing and Polyak-averaged targets.
//!
//! Costs are the segment error divided by the bound, so the constraint reads "average cost <= 1",
//! and since Q_C estimates a discounted sum, the dual update compares (1 - gamma) Q_C with 1.

use crate::env::{CodesignEnv, EnvConfig};
pub use crate::policy::action::{normalise_state, ActionSpace};
use crate::rl::nets::{init_rng, Ensemble, Mlp};
use crate::rl::optim::{Adam, AdamParams};
use crate::rl::replay::{ReplayBuffer, Transition};
use candle_core::{Device, Result, Tensor};
use candle_nn::Module;
use codesign::predict::Predictor;
use codesign::JOINTS;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::sync::Arc;

/// The learner and its ablations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Variant {
    /// All four techniques.
    KcTd3,
    /// Without the double-Q extension: one reward and one cost critic.
    NoDoubleQ,
    /// Without interdependent action normalisation: the second output picks n on its own range
    /// [N_min, W_max], clipped to W.
    NoActionNorm,
    /// Plain primal–dual DDPG: one critic each, no target smoothing, no delayed actor, and the dual
    /// variable updated once an episode from the episode's average cost.
    DdpgLag,
    /// Without state-space reduction: the state is the last two segments' true and shown joint
    /// angles ([`FULL_STATE_DIM`] numbers) instead of the scalar error.
    FullState,
    /// KC-TD3 with the cost critics' target the mean of the two instead of their maximum (an
    /// isolating experiment: is the max target what makes it over-cautious?).
    MeanCostTarget,
    /// KC-TD3 with no target policy smoothing on the cost critics' target (the reward critics keep
    /// it): Q_C then estimates the deterministic policy's cost, not a noisier policy's.
    NoCostSmoothing,
    /// KC-TD3 whose dual variable reads the deterministic policy's own average cost, measured by
    /// running it over the session after every episode, instead of (1 - gamma) Q_C on replay
    /// states; the same step size and schedule as APDO.
    RolloutLambda,
    /// KC-TD3 whose replay buffer forgets the random warm-up once the policy's own transitions
    /// are as many.
    ForgetWarmup,
    /// The paper's KC-TD3, trained the same (the same updates, seed for seed), but the actor it
    /// reports is not the last one: every [`SELECT_EVERY`] episodes after the warm-up (and at the
    /// end) the deterministic actor is run over the training session, and the one kept is the
    /// least load among those that met the bound there, or the least error if none did.
    BestFeasible,
}

impl Variant {
    /// Its name as written in files and on the command line ("forget-warmup"): its serde name.
    pub fn name(self) -> String {
        serde_json::to_value(self).ok().and_then(|v| v.as_str().map(str::to_string)).unwrap_or_default()
    }
}

/// Episodes between the rollouts of [`Variant::BestFeasible`].
pub const SELECT_EVERY: usize = 10;

/// Points per segment in the full state (each segment resampled to this many slots).
pub const FULL_STATE_POINTS: usize = 10;
/// Size of the full state: 2 segments x (true, shown) x points x 7 joints.
pub const FULL_STATE_DIM: usize = 2 * 2 * FULL_STATE_POINTS * JOINTS;

impl std::str::FromStr for Variant {
    type Err = String;
    fn from_str(s: &str) -> core::result::Result<Self, String> {
        match s {
            "kc-td3" => Ok(Self::KcTd3),
            "no-double-q" => Ok(Self::NoDoubleQ),
            "no-action-norm" => Ok(Self::NoActionNorm),
            "ddpg-lag" => Ok(Self::DdpgLag),
            "full-state" => Ok(Self::FullState),
            "mean-cost-target" => Ok(Self::MeanCostTarget),
            "no-cost-smoothing" => Ok(Self::NoCostSmoothing),
            "rollout-lambda" => Ok(Self::RolloutLambda),
            "forget-warmup" => Ok(Self::ForgetWarmup),
            "best-feasible" => Ok(Self::BestFeasible),
            other => Err(format!(
                "unknown variant `{other}` (kc-td3, no-double-q, no-action-norm, full-state, ddpg-lag, \
                 mean-cost-target, no-cost-smoothing, rollout-lambda, forget-warmup, best-feasible)"
            )),
        }
    }
}

/// Hyper-parameters and ablation switches.
#[derive(Debug, Clone, serde::Serialize)]
pub struct KcTd3Config {
    /// Training episodes (passes over the trajectory).
    pub episodes: usize,
    /// Discount.
    pub gamma: f64,
    /// Polyak factor of the targets.
    pub tau: f64,
    /// Actor learning rate.
    pub lr_actor: f64,
    /// Critic learning rate.
    pub lr_critic: f64,
    /// Mini-batch size.
    pub batch: usize,
    /// Replay capacity.
    pub buffer: usize,
    /// Random actions before learning starts.
    pub warmup_steps: usize,
    /// Actor (and target) update every this many critic updates.
    pub policy_delay: usize,
    /// Target policy smoothing noise (std) and its clip.
    pub target_noise: (f64, f64),
    /// Exploration noise (std) on the normalised actions.
    pub explore_noise: f64,
    /// Dual step size beta.
    pub lambda_lr: f64,
    /// Dual update every this many iterations (d_lambda).
    pub lambda_every: usize,
    /// Hidden layer width.
    pub hidden: usize,
    /// Seed of the networks, exploration and replay.
    pub seed: u64,
    /// Which learner.
    pub variant: Variant,
}

impl KcTd3Config {
    fn double_q(&self) -> bool {
        !matches!(self.variant, Variant::NoDoubleQ | Variant::DdpgLag)
    }
    /// Inputs of the actor.
    pub fn state_dim(&self) -> usize {
        if self.variant == Variant::FullState {
            FULL_STATE_DIM
        } else {
            1
        }
    }
    fn td3_tricks(&self) -> bool {
        self.variant != Variant::DdpgLag
    }
}

impl Default for KcTd3Config {
    fn default() -> Self {
        Self {
            episodes: 100,
            gamma: 0.95,
            tau: 0.005,
            lr_actor: 3e-4,
            lr_critic: 1e-3,
            batch: 128,
            buffer: 200_000,
            warmup_steps: 1000,
            policy_delay: 2,
            target_noise: (0.1, 0.25),
            explore_noise: 0.15,
            lambda_lr: 0.02,
            lambda_every: 10,
            hidden: 64,
            seed: 1,
            variant: Variant::KcTd3,
        }
    }
}

/// The learner.
pub struct KcTd3 {
    cfg: KcTd3Config,
    device: Device,
    actor: Mlp,
    actor_target: Mlp,
    /// Reward critics first, then as many cost critics (one ensemble: members `0..k` reward,
    /// `k..2k` cost, k = 2 with the double-Q extension).
    critics: Ensemble,
    critic_targets: Ensemble,
    opt_actor: Adam,
    opt_critics: Adam,
    /// The dual variable.
    pub lambda: f64,
    rng: ChaCha8Rng,
    replay: ReplayBuffer,
    iterations: usize,
    /// The deterministic policy's average cost over its last rollout (bound 1), for
    /// [`Variant::RolloutLambda`].
    rollout_cost: Option<f64>,
    /// Inputs of the actor.
    dim: usize,
}

impl core::fmt::Debug for KcTd3 {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("KcTd3").field("lambda", &self.lambda).field("iterations", &self.iterations).finish()
    }
}

fn adam(vars: Vec<candle_core::Var>, lr: f64) -> Adam {
    // plain Adam, no weight decay
    Adam::new(vars, AdamParams::with_lr(lr))
}

impl KcTd3 {
    /// Fresh networks from `cfg.seed`, for the segment policy's state.
    pub fn new(cfg: KcTd3Config) -> Result<Self> {
        let dim = cfg.state_dim();
        Self::with_state_dim(cfg, dim)
    }

    /// Fresh networks from `cfg.seed` for a state of `dim` numbers (another environment's).
    pub fn with_state_dim(cfg: KcTd3Config, dim: usize) -> Result<Self> {
        let device = Device::Cpu;
        let mut init = init_rng(cfg.seed);
        let h = cfg.hidden;
        let actor = Mlp::new(&[dim, h, h, 2], &mut init, &device)?;
        let per_kind = if cfg.double_q() { 2 } else { 1 };
        let critics = Ensemble::new(2 * per_kind, &[dim + 2, h, h, 1], &mut init, &device)?;
        Ok(Self {
            opt_actor: adam(actor.vars(), cfg.lr_actor),
            // one optimiser over all critics: Adam is per parameter, and the members share no
            // parameters, so this is the same as one optimiser per critic with the same rate
            opt_critics: adam(critics.vars(), cfg.lr_critic),
            actor_target: actor.duplicate()?,
            critic_targets: critics.duplicate()?,
            actor,
            critics,
            lambda: 0.0,
            rng: rand::SeedableRng::seed_from_u64(cfg.seed),
            replay: ReplayBuffer::new(cfg.buffer),
            iterations: 0,
            rollout_cost: None,
            dim,
            device,
            cfg,
        })
    }

    /// The actor: raw outputs squashed, tanh for W, sigmoid for the share.
    fn policy(actor: &Mlp, states: &Tensor) -> Result<Tensor> {
        let raw = actor.forward(states)?;
        let w = raw.narrow(1, 0, 1)?.tanh()?;
        let share = candle_nn::ops::sigmoid(&raw.narrow(1, 1, 1)?)?;
        Tensor::cat(&[&w, &share], 1)
    }

    /// The deterministic action for `state`.
    pub fn act(&self, state: &[f32]) -> Result<[f32; 2]> {
        let s = Tensor::from_vec(state.to_vec(), (1, state.len()), &self.device)?;
        let a = Self::policy(&self.actor, &s)?.to_vec2::<f32>()?;
        Ok([a[0][0], a[0][1]])
    }

    fn explore(&mut self, state: &[f32]) -> Result<[f32; 2]> {
        let a = self.act(state)?;
        let sd = self.cfg.explore_noise as f32;
        let n0: f32 = gaussian(&mut self.rng) * sd;
        let n1: f32 = gaussian(&mut self.rng) * sd;
        Ok([(a[0] + n0).clamp(-1.0, 1.0), (a[1] + n1).clamp(0.0, 1.0)])
    }

    /// Every critic at (s, a): `[2k, batch, 1]`, reward critics first.
    fn q_all(critics: &Ensemble, s: &Tensor, a: &Tensor) -> Result<Tensor> {
        critics.forward(&Tensor::cat(&[s, a], 1)?)
    }

    /// One update of all critics (and, every `policy_delay`, actor and targets; every
    /// `lambda_every`, the dual variable).
    fn update(&mut self) -> Result<()> {
        let batch = self.replay.sample(self.cfg.batch, &mut self.rng);
        let n = batch.len();
        let col = |f: &dyn Fn(&Transition) -> f32| {
            Tensor::from_vec(batch.iter().map(|t| f(t)).collect::<Vec<f32>>(), (n, 1), &self.device)
        };
        let dim = self.dim;
        let states = |f: &dyn Fn(&Transition) -> &Vec<f32>| {
            Tensor::from_vec(
                batch.iter().flat_map(|t| f(t).iter().copied()).collect::<Vec<f32>>(),
                (n, dim),
                &self.device,
            )
        };
        let s = states(&|t| &t.state)?;
        let s2 = states(&|t| &t.next_state)?;
        let r = col(&|t| t.reward)?;
        let c = col(&|t| t.cost)?;
        let not_done = col(&|t| if t.done { 0.0 } else { 1.0 })?;
        let a = Tensor::from_vec(batch.iter().flat_map(|t| t.action).collect::<Vec<f32>>(), (n, 2), &self.device)?;

        // target actions with clipped smoothing noise
        let (sd, clip) = if self.cfg.td3_tricks() { self.cfg.target_noise } else { (0.0, 0.0) };
        let noise: Vec<f32> =
            (0..2 * n).map(|_| (gaussian(&mut self.rng) * sd as f32).clamp(-clip as f32, clip as f32)).collect();
        let mu2 = Self::policy(&self.actor_target, &s2)?;
        let a2 = (&mu2 + Tensor::from_vec(noise, (n, 2), &self.device)?)?;
        let a2 = Tensor::cat(&[&a2.narrow(1, 0, 1)?.clamp(-1f32, 1f32)?, &a2.narrow(1, 1, 1)?.clamp(0f32, 1f32)?], 1)?;
        let gamma = self.cfg.gamma;
        let k = self.critics.members() / 2;
        // min over the reward targets, max over the cost targets (pessimistic on both)
        let next = Self::q_all(&self.critic_targets, &s2, &a2)?;
        let r_next = next.narrow(0, 0, k)?.min_keepdim(0)?.squeeze(0)?;
        let cost_next = if self.cfg.variant == Variant::NoCostSmoothing {
            Self::q_all(&self.critic_targets, &s2, &mu2)?.narrow(0, k, k)?
        } else {
            next.narrow(0, k, k)?
        };
        let c_next = if self.cfg.variant == Variant::MeanCostTarget {
            cost_next.mean_keepdim(0)?.squeeze(0)?
        } else {
            cost_next.max_keepdim(0)?.squeeze(0)?
        };
        let y_r = (&r + (r_next * &not_done)?.affine(gamma, 0.0)?)?.detach();
        let y_c = (&c + (c_next * &not_done)?.affine(gamma, 0.0)?)?.detach();
        let ys: Vec<&Tensor> = (0..2 * k).map(|m| if m < k { &y_r } else { &y_c }).collect();
        let y = Tensor::stack(&ys, 0)?;
        // the sum over critics of each one's mean squared TD error
        let loss = Self::q_all(&self.critics, &s, &a)?.sub(&y)?.sqr()?.mean(1)?.sum_all()?;
        self.opt_critics.backward_step(&loss)?;
        self.iterations += 1;

        let delay = if self.cfg.td3_tricks() { self.cfg.policy_delay } else { 1 };
        if self.iterations.is_multiple_of(delay) {
            // the first reward and the first cost critic, as constants: the actor's step
            let pa = Self::policy(&self.actor, &s)?;
            let q = self.critics.forward_frozen(&Tensor::cat(&[&s, &pa], 1)?, &[0, k as u32])?;
            let qr = q.get(0)?.mean_all()?;
            let qc = q.get(1)?.mean_all()?;
            let actor_loss = (qc.affine(self.lambda, 0.0)? - qr)?;
            self.opt_actor.backward_step(&actor_loss)?;
            let tau = self.cfg.tau;
            self.actor_target.soft_update(&self.actor, tau)?;
            self.critic_targets.soft_update(&self.critics, tau)?;
        }
        if self.cfg.td3_tricks() && self.iterations.is_multiple_of(self.cfg.lambda_every) {
            if self.cfg.variant == Variant::RolloutLambda {
                // the same step on the deterministic policy's measured average cost (bound 1)
                if let Some(cost) = self.rollout_cost {
                    self.lambda = (self.lambda + self.cfg.lambda_lr * (cost - 1.0)).max(0.0);
                }
            } else {
                // APDO: lambda <- max(0, lambda + beta ((1 - gamma) Q_C(s, mu(s)) - 1)), on replay states
                let pa = Self::policy(&self.actor, &s)?.detach();
                let sa = Tensor::cat(&[&s, &pa], 1)?;
                let qc = self.critics.forward_frozen(&sa, &[k as u32])?.mean_all()?.to_scalar::<f32>()?;
                self.lambda = dual_step(self.lambda, self.cfg.lambda_lr, gamma, f64::from(qc));
            }
        }
        Ok(())
    }

    /// Inputs of the actor.
    pub fn state_dim(&self) -> usize {
        self.dim
    }

    /// Learning updates so far (critic updates; the actor is updated every `policy_delay`).
    pub fn updates(&self) -> usize {
        self.iterations
    }

    /// Actor weights, `[out][in]` per layer (for export).
    pub fn actor_layers(&self) -> Result<Vec<crate::rl::nets::DenseLayer>> {
        self.actor.export()
    }
}

/// candle's CPU kernels split work over rayon's global pool; for these 64-wide networks the
/// splitting costs far more than it saves (measured here: 17x slower on 2 cores), and training
/// runs in parallel per seed instead. Sets the global pool to one thread, once; a pool that already
/// exists is left as it is.
pub fn single_threaded_kernels() {
    let _ = rayon::ThreadPoolBuilder::new().num_threads(1).build_global();
}

/// The APDO dual step with costs normalised by the bound (so the bound is 1):
/// `lambda <- max(0, lambda + beta ((1 - gamma) Q_C - 1))`, the paper's
/// `lambda + beta (Q_C - Gamma_c / (1 - gamma))` scaled by (1 - gamma) / Gamma_c.
pub fn dual_step(lambda: f64, beta: f64, gamma: f64, q_c: f64) -> f64 {
    (lambda + beta * ((1.0 - gamma) * q_c - 1.0)).max(0.0)
}

fn gaussian(rng: &mut ChaCha8Rng) -> f32 {
    let u1: f32 = rng.gen::<f32>().max(f32::MIN_POSITIVE);
    let u2: f32 = rng.gen::<f32>();
    (-2.0 * u1.ln()).sqrt() * (core::f32::consts::TAU * u2).cos()
}

/// The state after a step: the scalar normalised error, or the full state of the ablation.
pub fn observe<P: Predictor>(
    env: &CodesignEnv<P>,
    observation_deg2: f64,
    bound_deg2: f64,
    variant: Variant,
) -> Vec<f32> {
    if variant != Variant::FullState {
        return vec![normalise_state(observation_deg2, bound_deg2)];
    }
    let mut out = vec![0f32; FULL_STATE_DIM];
    let recent = env.recent_segments();
    let Some((_, last_truth, _)) = recent.last() else { return out };
    let anchor = last_truth[last_truth.len() - 1];
    // older segment first; a missing one stays zero (padding)
    let offset = 2 - recent.len();
    for (k, (_, truth, shown)) in recent.iter().enumerate() {
        for (kind, series) in [truth, shown].into_iter().enumerate() {
            for p in 0..FULL_STATE_POINTS {
                let q = series[p * series.len() / FULL_STATE_POINTS];
                for j in 0..JOINTS {
                    let i = (((k + offset) * 2 + kind) * FULL_STATE_POINTS + p) * JOINTS + j;
                    // relative to the newest true angle, in units of 0.1 rad
                    out[i] = ((q[j] - anchor[j]) * 10.0) as f32;
                }
            }
        }
    }
    out
}

/// One training episode's summary (a row of the training log).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EpisodeLog {
    /// Episode, from 0.
    pub episode: usize,
    /// Mean n/W.
    pub load: f64,
    /// Mean segment error, deg^2.
    pub avg_error_deg2: f64,
    /// Dual variable at the end.
    pub lambda: f64,
    /// Segments.
    pub segments: usize,
}

/// A policy run without exploration: per-segment plans and errors.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PolicyRun {
    /// Packets per slot (sum of n over sum of W).
    pub load: f64,
    /// Mean segment error, deg^2.
    pub avg_error_deg2: f64,
    /// (W, n, error deg^2) per segment.
    pub trace: Vec<(u32, u32, f64)>,
}

/// One decision's result in an environment KC-TD3 learns in.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnStep {
    /// The state for the next decision.
    pub state: Vec<f32>,
    /// Reward (minus the load the decision caused).
    pub reward: f64,
    /// Cost, deg^2 (the constraint's error; divided by the bound in training).
    pub cost_deg2: f64,
    /// Whether the episode ended here.
    pub done: bool,
}

/// An episode KC-TD3 learns in: the actor's normalised output (`[-1, 1]`, `[0, 1]`) in, the next
/// state, reward and cost out. The segment co-design ([`CodesignEnv`]) is one; the learned
/// event-triggered sender's ([`crate::event_env::EventEnv`]) another.
pub trait LearningEnv {
    /// Whether the episode is over.
    fn done(&self) -> bool;
    /// Runs one decision.
    fn step(&mut self, action: [f32; 2]) -> LearnStep;
}

/// The segment co-design as a learning environment: the action decodes to (W, n).
struct SegmentEpisode<P: Predictor> {
    env: CodesignEnv<P>,
    space: ActionSpace,
    bound_deg2: f64,
    variant: Variant,
}

impl<P: Predictor> LearningEnv for SegmentEpisode<P> {
    fn done(&self) -> bool {
        self.env.done()
    }
    fn step(&mut self, action: [f32; 2]) -> LearnStep {
        let step = self.env.step(self.space.decode(action));
        LearnStep {
            state: observe(&self.env, step.observation, self.bound_deg2, self.variant),
            reward: step.reward,
            cost_deg2: step.cost,
            done: step.done,
        }
    }
}

/// Trains KC-TD3 on `traj` under `bound_deg2`; returns the learner and the training log.
/// `progress` sees every episode's log row and the learner as it stands (for checkpoints).
pub fn train<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    env_cfg: &EnvConfig,
    predictor: &P,
    space: ActionSpace,
    bound_deg2: f64,
    cfg: KcTd3Config,
    progress: impl FnMut(&EpisodeLog, &KcTd3),
) -> Result<(KcTd3, Vec<EpisodeLog>)> {
    let (dim, variant) = (cfg.state_dim(), cfg.variant);
    train_on(
        cfg,
        dim,
        bound_deg2,
        || SegmentEpisode {
            env: CodesignEnv::new(traj.clone(), *env_cfg, predictor.clone()),
            space,
            bound_deg2,
            variant,
        },
        |agent| {
            let run = run_policy(agent, traj, env_cfg, predictor.clone(), space, bound_deg2)?;
            Ok((run.load, run.avg_error_deg2))
        },
        progress,
    )
}

/// Trains KC-TD3 (or a variant) in the episodes `episode` makes, for a state of `state_dim`
/// numbers, under `bound_deg2`. `rollout` runs the deterministic policy over the session and
/// gives its load and average cost, deg^2 (read only by [`Variant::RolloutLambda`] and
/// [`Variant::BestFeasible`]).
pub fn train_on<E: LearningEnv>(
    cfg: KcTd3Config,
    state_dim: usize,
    bound_deg2: f64,
    mut episode: impl FnMut() -> E,
    mut rollout: impl FnMut(&KcTd3) -> Result<(f64, f64)>,
    mut progress: impl FnMut(&EpisodeLog, &KcTd3),
) -> Result<(KcTd3, Vec<EpisodeLog>)> {
    single_threaded_kernels();
    let mut agent = KcTd3::with_state_dim(cfg, state_dim)?;
    let mut log = Vec::with_capacity(agent.cfg.episodes);
    let mut steps = 0usize;
    let mut kept = Kept::default();
    for episode_index in 0..agent.cfg.episodes {
        let mut env = episode();
        let mut state = vec![0f32; agent.dim];
        let (mut load, mut err, mut segments) = (0.0, 0.0, 0usize);
        while !env.done() {
            let action = if steps < agent.cfg.warmup_steps {
                [agent.rng.gen_range(-1.0..=1.0), agent.rng.gen_range(0.0..=1.0)]
            } else {
                agent.explore(&state)?
            };
            let step = env.step(action);
            agent.replay.push(Transition {
                state: std::mem::take(&mut state),
                action,
                reward: step.reward as f32,
                cost: (step.cost_deg2 / bound_deg2) as f32,
                next_state: step.state.clone(),
                done: step.done,
            });
            state = step.state;
            steps += 1;
            load += -step.reward;
            err += step.cost_deg2;
            segments += 1;
            if agent.cfg.variant == Variant::ForgetWarmup && steps == 2 * agent.cfg.warmup_steps {
                agent.replay.drop_oldest(agent.cfg.warmup_steps);
            }
            if steps >= agent.cfg.warmup_steps && agent.replay.len() >= agent.cfg.batch {
                agent.update()?;
            }
        }
        if agent.cfg.variant == Variant::RolloutLambda && steps >= agent.cfg.warmup_steps {
            agent.rollout_cost = Some(rollout(&agent)?.1 / bound_deg2);
        }
        let last = episode_index + 1 == agent.cfg.episodes;
        if agent.cfg.variant == Variant::BestFeasible
            && steps >= agent.cfg.warmup_steps
            && ((episode_index + 1) % SELECT_EVERY == 0 || last)
        {
            let (load, cost) = rollout(&agent)?;
            kept.offer(load, cost / bound_deg2, &agent.actor)?;
        }
        if !agent.cfg.td3_tricks() && steps >= agent.cfg.warmup_steps {
            // plain primal-dual: the episode's average normalised cost against the bound of 1
            let avg_cost = err / segments.max(1) as f64 / bound_deg2;
            agent.lambda = (agent.lambda + agent.cfg.lambda_lr * (avg_cost - 1.0)).max(0.0);
        }
        let entry = EpisodeLog {
            episode: episode_index,
            load: load / segments as f64,
            avg_error_deg2: err / segments as f64,
            lambda: agent.lambda,
            segments,
        };
        if last {
            if let Some(actor) = kept.actor.take() {
                agent.actor = actor;
            }
        }
        progress(&entry, &agent);
        log.push(entry);
    }
    Ok((agent, log))
}

/// The actor [`Variant::BestFeasible`] keeps: its load and cost (bound 1) over the training
/// session as measured when it was offered.
#[derive(Default)]
struct Kept {
    actor: Option<Mlp>,
    load: f64,
    cost: f64,
}

impl Kept {
    /// Keeps `actor` (a copy) if it is better: feasible (cost <= 1) before infeasible, then the
    /// least load among the feasible and the least cost among the infeasible. A NaN is never kept.
    fn offer(&mut self, load: f64, cost: f64, actor: &Mlp) -> Result<()> {
        if !(load.is_finite() && cost.is_finite()) {
            return Ok(());
        }
        let better = match self.actor {
            None => true,
            Some(_) => match (cost <= 1.0, self.cost <= 1.0) {
                (true, false) => true,
                (false, true) => false,
                (true, true) => load < self.load,
                (false, false) => cost < self.cost,
            },
        };
        if better {
            *self = Self { actor: Some(actor.duplicate()?), load, cost };
        }
        Ok(())
    }
}

/// Runs the deterministic policy over `traj`.
pub fn run_policy<P: Predictor>(
    agent: &KcTd3,
    traj: &Arc<[[f64; JOINTS]]>,
    env_cfg: &EnvConfig,
    predictor: P,
    space: ActionSpace,
    bound_deg2: f64,
) -> Result<PolicyRun> {
    let mut env = CodesignEnv::new(traj.clone(), *env_cfg, predictor);
    let mut state = vec![0f32; agent.cfg.state_dim()];
    let mut trace = Vec::new();
    while !env.done() {
        let plan = space.decode(agent.act(&state)?);
        let step = env.step(plan);
        trace.push((step.segment.plan.segment_len_slots, step.segment.plan.samples_per_segment, step.cost));
        state = observe(&env, step.observation, bound_deg2, agent.cfg.variant);
    }
    let n = trace.len().max(1) as f64;
    Ok(PolicyRun {
        // packets per slot, as for every policy (crate::baselines::Outcome)
        load: trace.iter().map(|t| f64::from(t.1)).sum::<f64>()
            / trace.iter().map(|t| f64::from(t.0)).sum::<f64>().max(1.0),
        avg_error_deg2: trace.iter().map(|t| t.2).sum::<f64>() / n,
        trace,
    })
}

#[cfg(test)]
#[path = "kctd3_training_tests.rs"]
mod training_tests;
