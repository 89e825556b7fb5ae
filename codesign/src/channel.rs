//! The network between device and twin, seeded: delay (constant or a distribution), packets older
//! than D_max dropped, and loss that is Bernoulli or bursty (Gilbert–Elliott).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// One-way delay of a packet.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum DelayModel {
    /// Always the same, ms.
    Constant {
        /// Delay, ms.
        ms: f64,
    },
    /// Uniform between two bounds, ms.
    Uniform {
        /// Lower bound, ms.
        min_ms: f64,
        /// Upper bound, ms.
        max_ms: f64,
    },
    /// A shifted exponential: a floor plus an exponential tail (queueing), ms.
    ShiftedExponential {
        /// Propagation floor, ms.
        floor_ms: f64,
        /// Mean of the tail, ms.
        mean_tail_ms: f64,
    },
}

/// Which packets are lost.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum LossModel {
    /// No loss.
    None,
    /// Each packet lost independently with probability `p`.
    Bernoulli {
        /// Loss probability.
        p: f64,
    },
    /// Two-state Markov chain (good/bad), each state with its own loss probability.
    GilbertElliott {
        /// P(good -> bad) per packet.
        p_good_to_bad: f64,
        /// P(bad -> good) per packet.
        p_bad_to_good: f64,
        /// Loss probability in the good state.
        loss_good: f64,
        /// Loss probability in the bad state.
        loss_bad: f64,
    },
}

impl LossModel {
    /// Gilbert's two-state chain with long-run loss rate `loss` and bursts of `burst` packets on
    /// average: every packet of the bad state lost, none of the good (pi_bad = g / (g + r) = loss
    /// with r = 1 / burst).
    pub fn gilbert(loss: f64, burst: f64) -> Self {
        let r = 1.0 / burst;
        LossModel::GilbertElliott {
            p_good_to_bad: loss * r / (1.0 - loss),
            p_bad_to_good: r,
            loss_good: 0.0,
            loss_bad: 1.0,
        }
    }

    /// Long-run loss rate.
    pub fn mean_loss(&self) -> f64 {
        match *self {
            LossModel::None => 0.0,
            LossModel::Bernoulli { p } => p,
            LossModel::GilbertElliott { p_good_to_bad, p_bad_to_good, loss_good, loss_bad } => {
                let pi_bad = p_good_to_bad / (p_good_to_bad + p_bad_to_good);
                (1.0 - pi_bad) * loss_good + pi_bad * loss_bad
            }
        }
    }
}

/// The channel's settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ChannelConfig {
    /// Device to twin.
    pub forward: DelayModel,
    /// Twin to device (the returned predictions).
    pub feedback: DelayModel,
    /// Packets older than this on arrival are dropped, slots (ms).
    pub d_max_slots: u32,
    /// Loss device to twin.
    pub loss: LossModel,
    /// Loss of the feedback, twin to device (none unless said).
    #[serde(default = "no_loss")]
    pub feedback_loss: LossModel,
}

fn no_loss() -> LossModel {
    LossModel::None
}

impl ChannelConfig {
    /// The paper's Table II setting: 50 ms each way, D_max = 50 ms, no loss.
    pub fn table2() -> Self {
        Self {
            forward: DelayModel::Constant { ms: 50.0 },
            feedback: DelayModel::Constant { ms: 50.0 },
            d_max_slots: 50,
            loss: LossModel::None,
            feedback_loss: LossModel::None,
        }
    }

    /// The paper's Table I setting: D_max = 10 ms, 10 ms each way.
    pub fn table1() -> Self {
        Self {
            forward: DelayModel::Constant { ms: 10.0 },
            feedback: DelayModel::Constant { ms: 10.0 },
            d_max_slots: 10,
            loss: LossModel::None,
            feedback_loss: LossModel::None,
        }
    }
}

/// What happened to a packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Delivery {
    /// Arrives in this slot.
    Arrives(u64),
    /// Lost on the way.
    Lost,
    /// Arrived later than D_max and was dropped.
    Late,
}

/// One packet's fate, as drawn: lost or not, and its one-way delay.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fate {
    /// Lost on the way.
    pub lost: bool,
    /// One-way delay, ms (drawn for lost packets too, so the stream of draws does not depend on
    /// which were lost).
    pub delay_ms: f64,
}

/// The seed of the feedback direction's own stream, derived from a session's seed (the offline
/// environment and the impairment proxy derive it the same way).
pub fn feedback_seed(seed: u64) -> u64 {
    seed ^ 0x9e37_79b9_7f4a_7c15
}

/// A seeded channel.
#[derive(Debug, Clone)]
pub struct Channel {
    cfg: ChannelConfig,
    rng: ChaCha8Rng,
    bad: bool,
}

fn draw_delay_ms(m: &DelayModel, rng: &mut ChaCha8Rng) -> f64 {
    match *m {
        DelayModel::Constant { ms } => ms,
        DelayModel::Uniform { min_ms, max_ms } => {
            if max_ms > min_ms {
                rng.gen_range(min_ms..max_ms)
            } else {
                min_ms
            }
        }
        DelayModel::ShiftedExponential { floor_ms, mean_tail_ms } => {
            let u: f64 = rng.gen::<f64>().max(f64::MIN_POSITIVE);
            floor_ms - mean_tail_ms * u.ln()
        }
    }
}

impl Channel {
    /// A channel with its own random stream.
    pub fn new(cfg: ChannelConfig, seed: u64) -> Self {
        Self { cfg, rng: ChaCha8Rng::seed_from_u64(seed), bad: false }
    }

    /// The settings.
    pub fn config(&self) -> &ChannelConfig {
        &self.cfg
    }

    fn lost(&mut self, model: LossModel) -> bool {
        match model {
            LossModel::None => false,
            LossModel::Bernoulli { p } => self.rng.gen::<f64>() < p,
            LossModel::GilbertElliott { p_good_to_bad, p_bad_to_good, loss_good, loss_bad } => {
                let flip = self.rng.gen::<f64>();
                self.bad = if self.bad { flip >= p_bad_to_good } else { flip < p_good_to_bad };
                self.rng.gen::<f64>() < if self.bad { loss_bad } else { loss_good }
            }
        }
    }

    /// The fate of the next device-to-twin packet (the impairment proxy applies it as drawn).
    pub fn forward_fate(&mut self) -> Fate {
        let lost = self.lost(self.cfg.loss);
        Fate { lost, delay_ms: draw_delay_ms(&self.cfg.forward, &mut self.rng) }
    }

    /// The fate of the next twin-to-device packet (on a channel of its own: [`feedback_seed`]).
    pub fn feedback_fate(&mut self) -> Fate {
        let lost = self.lost(self.cfg.feedback_loss);
        Fate { lost, delay_ms: draw_delay_ms(&self.cfg.feedback, &mut self.rng) }
    }

    /// Sends a device-to-twin packet in `slot`.
    pub fn forward(&mut self, slot: u64) -> Delivery {
        let f = self.forward_fate();
        self.deliver(slot, f)
    }

    /// A device-to-twin packet of `slot` whose loss is known from elsewhere (a live session's
    /// replayed): the channel draws its fate as ever, `lost` overrules the loss drawn.
    pub fn forward_lost_as(&mut self, slot: u64, lost: bool) -> Delivery {
        let f = self.forward_fate();
        self.deliver(slot, Fate { lost, ..f })
    }

    fn deliver(&self, slot: u64, f: Fate) -> Delivery {
        if f.lost {
            return Delivery::Lost;
        }
        let slots = f.delay_ms.max(0.0).ceil() as u64;
        if slots > u64::from(self.cfg.d_max_slots) {
            return Delivery::Late;
        }
        Delivery::Arrives(slot + slots)
    }

    /// Sends a twin-to-device packet in `slot` (no D_max on this side).
    pub fn feedback(&mut self, slot: u64) -> Delivery {
        let f = self.feedback_fate();
        if f.lost {
            return Delivery::Lost;
        }
        Delivery::Arrives(slot + f.delay_ms.max(0.0).ceil() as u64)
    }

    /// Feedback delay of one message, slots.
    pub fn feedback_slots(&mut self) -> u64 {
        draw_delay_ms(&self.cfg.feedback, &mut self.rng).max(0.0).ceil() as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_delay_and_d_max() {
        let mut c = Channel::new(ChannelConfig::table2(), 1);
        assert_eq!(c.forward(100), Delivery::Arrives(150));
        let mut cfg = ChannelConfig::table2();
        cfg.d_max_slots = 49;
        assert_eq!(Channel::new(cfg, 1).forward(100), Delivery::Late);
    }

    #[test]
    fn loss_rates_match_their_models() {
        for (loss, expect) in [
            (LossModel::Bernoulli { p: 0.1 }, 0.1),
            (
                LossModel::GilbertElliott { p_good_to_bad: 0.01, p_bad_to_good: 0.1, loss_good: 0.0, loss_bad: 0.5 },
                0.5 / 11.0,
            ),
        ] {
            assert!((loss.mean_loss() - expect).abs() < 1e-12);
            let mut c = Channel::new(ChannelConfig { loss, ..ChannelConfig::table1() }, 7);
            let n = 200_000;
            let lost = (0..n).filter(|s| c.forward(*s) == Delivery::Lost).count();
            let rate = lost as f64 / n as f64;
            assert!((rate - expect).abs() < 0.01, "{loss:?}: {rate}");
        }
    }

    #[test]
    fn gilbert_elliott_losses_come_in_bursts() {
        let loss = LossModel::GilbertElliott { p_good_to_bad: 0.01, p_bad_to_good: 0.1, loss_good: 0.0, loss_bad: 1.0 };
        let mut c = Channel::new(ChannelConfig { loss, ..ChannelConfig::table1() }, 3);
        let seq: Vec<bool> = (0..100_000).map(|s| c.forward(s) == Delivery::Lost).collect();
        let runs = seq.windows(2).filter(|w| !w[0] && w[1]).count();
        let lost = seq.iter().filter(|l| **l).count();
        // mean burst length is 1 / p_bad_to_good = 10
        let mean_burst = lost as f64 / runs as f64;
        assert!((mean_burst - 10.0).abs() < 1.5, "mean burst {mean_burst}");
    }

    #[test]
    fn the_same_seed_gives_the_same_channel() {
        let cfg = ChannelConfig {
            loss: LossModel::Bernoulli { p: 0.3 },
            forward: DelayModel::Uniform { min_ms: 1.0, max_ms: 9.0 },
            ..ChannelConfig::table1()
        };
        let run = |seed| {
            let mut c = Channel::new(cfg, seed);
            (0..1000).map(|s| c.forward(s)).collect::<Vec<_>>()
        };
        assert_eq!(run(4), run(4));
        assert_ne!(run(4), run(5));
    }
}
