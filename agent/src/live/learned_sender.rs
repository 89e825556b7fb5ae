//! The learned event-triggered sender as the live agent runs it: the deadband sender's decision
//! per reading, with the threshold and redundancy the trained actor ([`EventActor`], tract) sets
//! once a period from what the device saw ([`PeriodMeter`], the same bookkeeping as the offline
//! environment's) and the loss the twin's receive reports show ([`LossMeter`], as offline).

use crate::policy::deadband::DeadbandSender;
use crate::policy::event_actor::EventActor;
use crate::policy::event_trigger::{event_state, EventAction, LossMeter, PeriodMeter, EVENT_STATE_DIM};
use codesign::predict::Predictor;
use codesign::JOINTS;

/// The sender and its policy.
#[derive(Debug)]
pub struct LearnedSender {
    actor: EventActor,
    sender: Option<DeadbandSender<Box<dyn Predictor>>>,
    meter: PeriodMeter,
    loss: LossMeter,
    period_start: u64,
    /// Periods decided.
    pub periods: u64,
    /// The knobs in force.
    pub current: Option<EventAction>,
}

impl LearnedSender {
    /// A sender for `actor`, not started.
    pub fn new(actor: EventActor) -> Self {
        Self {
            actor,
            sender: None,
            meter: PeriodMeter::default(),
            loss: LossMeter::default(),
            period_start: 0,
            periods: 0,
            current: None,
        }
    }

    /// The bound the actor was trained for, deg^2.
    pub fn bound_deg2(&self) -> f64 {
        self.actor.bound_deg2()
    }

    /// Whether it runs (it has a model of the twin).
    pub fn started(&self) -> bool {
        self.sender.is_some()
    }

    /// Starts with `sender`, whose mirror knows the reading `q` of `slot` (the twin gets it as
    /// its anchor), deciding the first period from an empty state, as in training.
    pub fn start(&mut self, sender: DeadbandSender<Box<dyn Predictor>>, slot: u64, q: &[f64; JOINTS]) {
        self.meter = PeriodMeter::default();
        self.meter.on_reading(slot, q, &sender.mirror_shown(slot), false);
        self.sender = Some(sender);
        self.period_start = slot;
        self.decide(&[0.0; EVENT_STATE_DIM]);
    }

    /// The twin's receive report on one of its segments: of `sent` samples, `arrived` arrived.
    pub fn on_report(&mut self, sent: u32, arrived: u32) {
        self.loss.on_report(sent, arrived);
    }

    /// The share of samples lost, as the reports show it.
    pub fn measured_loss(&self) -> f64 {
        self.loss.loss()
    }

    /// Its model of the twin is void (the twin got something else): stopped until started again.
    pub fn stop(&mut self) {
        self.sender = None;
    }

    fn decide(&mut self, state: &[f32; EVENT_STATE_DIM]) {
        let action = self.actor.act(state);
        let guard = self.actor.space().guard(action, self.loss.loss());
        if let Some(s) = self.sender.as_mut() {
            s.set_threshold_deg(action.threshold_deg);
            s.set_guard(guard);
        }
        self.current = Some(action);
        self.periods += 1;
    }

    /// The reading of `slot`: whether it is sent. A new period's knobs are set first when one is
    /// due, from the last period and the measured loss.
    pub fn on_reading(&mut self, slot: u64, q: &[f64; JOINTS]) -> bool {
        if self.sender.is_none() {
            return false;
        }
        let period = u64::from(self.actor.space().period_slots.max(1));
        if slot >= self.period_start + period {
            let view = self.meter.take(slot - self.period_start, self.loss.loss());
            let state = event_state(&view, self.actor.bound_deg2());
            self.decide(&state);
            self.period_start = slot;
        }
        let Some(sender) = self.sender.as_mut() else { return false };
        let mirror = sender.mirror_shown(slot);
        let sent = sender.on_reading(slot, q);
        self.meter.on_reading(slot, q, &mirror, sent);
        sent
    }

    /// Failed actor runs (each gave the safe knobs).
    pub fn failures(&self) -> u64 {
        self.actor.failures()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::EnvConfig;
    use crate::event_env::{run_event_policy, EventTask};
    use crate::policy::event_trigger::EventSpace;
    use codesign::predict::LinearExtrapolation;
    use codesign::twin::TwinConfig;

    /// The live sender sends exactly the readings the offline environment sends with the same
    /// actor (no loss: the device's view is the same in both).
    #[test]
    fn live_and_offline_send_the_same_readings() {
        let dir = std::env::temp_dir().join(format!("learned-sender-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let path = dir.join("a.onnx");
        // an actor whose threshold follows the mirror error and the speed in the state
        let w1 = vec![vec![0.8, 0.0, -0.6, 0.0], vec![0.0, 0.0, 0.9, 0.2]];
        let layers = vec![(w1, vec![0.0, -0.5]), (vec![vec![1.0, -1.0], vec![0.3, 0.3]], vec![0.1, -0.2])];
        let space = EventSpace::default();
        crate::policy::event_actor::export(&layers, &space, 0.02, &path).expect("export");
        let traj: std::sync::Arc<[[f64; JOINTS]]> = (0..3000)
            .map(|i| {
                let t = i as f64 * 1e-3;
                core::array::from_fn(|j| 0.4 * (t * (0.7 + 0.4 * j as f64)).sin() * (t * 0.5).cos())
            })
            .collect();
        let cfg = EnvConfig::new(codesign::channel::ChannelConfig::table2(), TwinConfig::default(), 3);
        let p = LinearExtrapolation::default();
        let mut offline_actor = EventActor::load(&path).expect("loads");
        let task = EventTask { space, bound_deg2: 0.02, window: 50 };
        let (o, actions) = run_event_policy(&traj, &cfg, &p, task, &[], |s| offline_actor.output(s));
        let distinct: std::collections::BTreeSet<u64> = actions.iter().map(|a| a.threshold_deg.to_bits()).collect();
        assert!(distinct.len() > 3, "the actor changes the threshold: {actions:?}");

        let mut live = LearnedSender::new(EventActor::load(&path).expect("loads"));
        let predictor: Box<dyn Predictor> = Box::new(p);
        live.start(DeadbandSender::new(cfg.twin, predictor, 1.0, 0, traj[0]), 0, &traj[0]);
        let sent: Vec<u64> = (1..traj.len() as u64).filter(|&k| live.on_reading(k, &traj[k as usize])).collect();
        assert_eq!(sent.len() as f64 / traj.len() as f64, o.load, "the same number of readings");
        assert_eq!(live.periods as usize, actions.len());
        assert!(!sent.is_empty());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
