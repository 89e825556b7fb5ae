use super::*;
use codesign::channel::ChannelConfig;
use codesign::predict::LinearExtrapolation;
use codesign::sampling::SegmentPlan;
use codesign::twin::TwinConfig;

fn setup() -> (Arc<[[f64; JOINTS]]>, EnvConfig, ActionSpace) {
    let traj: Vec<[f64; JOINTS]> =
        (0..3000).map(|i| core::array::from_fn(|j| 0.3 * ((i as f64) * 1e-3 * (1.0 + 0.2 * j as f64)).sin())).collect();
    let env = EnvConfig::new(ChannelConfig::table2(), TwinConfig::default(), 1);
    (traj.into(), env, ActionSpace { w_min: 50, w_max: 100, n_min: 2, interdependent: true })
}

fn short() -> KcTd3Config {
    KcTd3Config { episodes: 6, warmup_steps: 100, batch: 32, hidden: 16, ..KcTd3Config::default() }
}

#[test]
fn the_same_seed_trains_the_same_policy() {
    let (traj, env, space) = setup();
    let run = |seed| {
        let (agent, log) = train(
            &traj,
            &env,
            &LinearExtrapolation::default(),
            space,
            0.01,
            KcTd3Config { seed, ..short() },
            |_, _| {},
        )
        .expect("trains");
        (agent.actor_layers().expect("weights"), log)
    };
    let (a, log_a) = run(3);
    let (b, log_b) = run(3);
    assert_eq!(a, b, "same seed, same actor");
    assert_eq!(log_a, log_b, "same seed, same training log");
    let (c, _) = run(4);
    assert_ne!(a, c);
}

#[test]
fn each_isolating_variant_changes_the_run_it_isolates() {
    let (traj, env, space) = setup();
    let run = |variant, bound| {
        let cfg = KcTd3Config { seed: 3, variant, ..short() };
        let (agent, log) =
            train(&traj, &env, &LinearExtrapolation::default(), space, bound, cfg, |_, _| {}).expect("trains");
        (agent.actor_layers().expect("weights"), log, agent.lambda)
    };
    // a bound well below the policies' error, so that lambda leaves 0 and the cost critics,
    // which the first three variants change, reach the actor
    let bound = 1e-5;
    let (paper, _, lambda) = run(Variant::KcTd3, bound);
    assert!(lambda > 0.0, "the bound binds");
    // the cost critics' variants show in lambda (which APDO reads off Q_C) before the actor,
    // which lambda weights, has had time to move; the other two move the actor
    for v in [Variant::MeanCostTarget, Variant::NoCostSmoothing] {
        let (actor, log, l) = run(v, bound);
        assert_ne!(l.to_bits(), lambda.to_bits(), "{v:?} changes Q_C and so lambda");
        assert_eq!(log.len(), short().episodes);
        assert_eq!(run(v, bound), (actor, log, l), "{v:?} is deterministic");
    }
    for v in [Variant::RolloutLambda, Variant::ForgetWarmup] {
        let (actor, log, l) = run(v, bound);
        assert_ne!(actor, paper, "{v:?} trains another actor than the paper's KC-TD3");
        assert_eq!(run(v, bound), (actor, log, l), "{v:?} is deterministic");
    }
    // a bound far below any policy's error: the measured cost is far above 1 after every
    // episode, so lambda from rollouts only rises
    let (_, log, lambda) = run(Variant::RolloutLambda, 1e-6);
    assert!(lambda > 0.0);
    assert!(log.windows(2).all(|w| w[1].lambda >= w[0].lambda), "{log:?}");
}

#[test]
fn keeping_the_best_feasible_actor_trains_as_the_paper_and_reports_a_better_actor() {
    let (traj, env, space) = setup();
    let lin = LinearExtrapolation::default();
    let cfg = |variant| KcTd3Config { seed: 3, variant, episodes: 2 * SELECT_EVERY + 3, ..short() };
    // a bound near what these short runs reach, so that feasibility is in question (here, on
    // this machine, the last actor misses it at 1.11 of it and an earlier one meets it at
    // 0.99, for more load)
    let bound = 0.13;
    let (paper, paper_log) = train(&traj, &env, &lin, space, bound, cfg(Variant::KcTd3), |_, _| {}).expect("trains");
    let (kept, kept_log) =
        train(&traj, &env, &lin, space, bound, cfg(Variant::BestFeasible), |_, _| {}).expect("trains");
    assert_eq!(paper_log, kept_log, "the same training, update for update");
    let score = |a: &KcTd3| {
        let r = run_policy(a, &traj, &env, lin, space, bound).expect("runs");
        (r.load, r.avg_error_deg2 / bound)
    };
    let (last, best) = (score(&paper), score(&kept));
    // the last actor is one of those offered, so the kept one is at least as good by the order
    match (best.1 <= 1.0, last.1 <= 1.0) {
        (true, true) => assert!(best.0 <= last.0, "kept {best:?}, last {last:?}"),
        (false, true) => panic!("the last actor met the bound and the kept one does not: {best:?}, {last:?}"),
        (true, false) => {}
        (false, false) => assert!(best.1 <= last.1, "kept {best:?}, last {last:?}"),
    }
    let again = train(&traj, &env, &lin, space, bound, cfg(Variant::BestFeasible), |_, _| {}).expect("trains");
    assert_eq!(again.0.actor_layers().expect("w"), kept.actor_layers().expect("w"), "deterministic");
}

#[test]
fn the_kept_actor_is_the_least_load_that_met_the_bound_else_the_least_error() {
    let net = |seed| Mlp::new(&[1, 2, 2], &mut init_rng(seed), &Device::Cpu).expect("net");
    let weights =
        |m: &Mlp| m.vars().iter().map(|v| v.as_tensor().flatten_all()?.to_vec1::<f32>()).collect::<Result<Vec<_>>>();
    let mut k = Kept::default();
    for (seed, load, cost) in [(1, 0.05, 1.2), (2, 0.04, 0.9), (3, 0.03, 1.01), (4, 0.06, 0.8), (5, f64::NAN, 0.1)] {
        k.offer(load, cost, &net(seed)).expect("offer");
    }
    assert_eq!((k.load, k.cost), (0.04, 0.9));
    assert_eq!(weights(k.actor.as_ref().expect("kept")).expect("w"), weights(&net(2)).expect("w"), "a copy of it");
    let mut none_met = Kept::default();
    for (seed, load, cost) in [(1, 0.02, 1.3), (2, 0.05, 1.1), (3, 0.01, 1.4)] {
        none_met.offer(load, cost, &net(seed)).expect("offer");
    }
    assert_eq!((none_met.load, none_met.cost), (0.05, 1.1));
}

#[test]
fn the_full_state_is_two_segments_of_truth_and_twin_padded_at_the_start() {
    let (traj, env_cfg, _) = setup();
    let mut env = CodesignEnv::new(traj, env_cfg, LinearExtrapolation::default());
    let step = env.step(SegmentPlan { segment_len_slots: 50, samples_per_segment: 5 });
    let s = observe(&env, step.observation, 0.01, Variant::FullState);
    assert_eq!(s.len(), FULL_STATE_DIM);
    let half = FULL_STATE_DIM / 2;
    assert!(s[..half].iter().all(|v| *v == 0.0), "no older segment yet: zero padding");
    assert!(s[half..].iter().any(|v| *v != 0.0));
    env.step(SegmentPlan { segment_len_slots: 60, samples_per_segment: 6 });
    let s = observe(&env, 0.0, 0.01, Variant::FullState);
    assert!(s[..half].iter().any(|v| *v != 0.0), "two segments now");
    assert_eq!(observe(&env, 0.02, 0.01, Variant::KcTd3), vec![2.0]);
}

#[test]
fn the_dual_step_by_hand() {
    // Q_C = 20 with gamma 0.9 is an average cost of 2, twice the bound: lambda rises
    assert!((dual_step(0.0, 0.1, 0.9, 20.0) - 0.1).abs() < 1e-12);
    // an average cost of half the bound lowers lambda, never below zero
    assert!((dual_step(0.2, 0.1, 0.9, 5.0) - 0.15).abs() < 1e-12);
    assert_eq!(dual_step(0.01, 0.1, 0.9, 5.0), 0.0);
}
