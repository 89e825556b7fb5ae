//! The replay buffer: a fixed-capacity ring of transitions, sampled with a seeded generator.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// One transition. Actions are the actor's normalised outputs.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// State (the normalised error of the last segment, or the full state of the ablation).
    pub state: Vec<f32>,
    /// Normalised action: segment length in [-1, 1], share of samples in [0, 1].
    pub action: [f32; 2],
    /// Reward, -n/W.
    pub reward: f32,
    /// Cost, e(k) / bound.
    pub cost: f32,
    /// Next state.
    pub next_state: Vec<f32>,
    /// Whether the episode ended here.
    pub done: bool,
}

/// A ring buffer of transitions.
#[derive(Debug, Clone)]
pub struct ReplayBuffer {
    items: Vec<Transition>,
    capacity: usize,
    next: usize,
}

impl ReplayBuffer {
    /// An empty buffer of `capacity`.
    pub fn new(capacity: usize) -> Self {
        Self { items: Vec::with_capacity(capacity.min(1 << 20)), capacity: capacity.max(1), next: 0 }
    }

    /// Adds a transition, overwriting the oldest when full.
    pub fn push(&mut self, t: Transition) {
        if self.items.len() < self.capacity {
            self.items.push(t);
        } else {
            self.items[self.next] = t;
        }
        self.next = (self.next + 1) % self.capacity;
    }

    /// Forgets the `n` oldest transitions (all of them if it holds fewer).
    pub fn drop_oldest(&mut self, n: usize) {
        if self.items.len() == self.capacity {
            // full: the oldest is where the next one would go
            self.items.rotate_left(self.next);
        }
        self.items.drain(..n.min(self.items.len()));
        self.next = self.items.len() % self.capacity;
    }

    /// Transitions held.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether it holds none.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// `n` transitions drawn uniformly with replacement (borrowed: a mini-batch is read once, into
    /// tensors, and copying each transition's states would cost two allocations apiece).
    pub fn sample(&self, n: usize, rng: &mut ChaCha8Rng) -> Vec<&Transition> {
        (0..n).map(|_| &self.items[rng.gen_range(0..self.items.len())]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn t(state: f32) -> Transition {
        Transition {
            state: vec![state],
            action: [0.0, 0.0],
            reward: 0.0,
            cost: 0.0,
            next_state: vec![0.0],
            done: false,
        }
    }

    #[test]
    fn the_ring_keeps_the_newest() {
        let mut b = ReplayBuffer::new(3);
        for i in 0..5 {
            b.push(t(i as f32));
        }
        assert_eq!(b.len(), 3);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let s = b.sample(100, &mut rng);
        assert!(s.iter().all(|x| x.state[0] >= 2.0));
    }

    #[test]
    fn dropping_the_oldest_keeps_the_newest_in_order_full_or_not() {
        let states = |b: &ReplayBuffer| b.items.iter().map(|t| t.state[0]).collect::<Vec<_>>();
        let mut b = ReplayBuffer::new(5);
        for i in 0..4 {
            b.push(t(i as f32));
        }
        b.drop_oldest(2);
        assert_eq!(states(&b), vec![2.0, 3.0]);
        for i in 4..9 {
            b.push(t(i as f32));
        }
        // full and wrapped: 4..=8 held, oldest (4) at the write position
        b.drop_oldest(3);
        assert_eq!(states(&b), vec![7.0, 8.0]);
        b.push(t(9.0));
        assert_eq!(states(&b), vec![7.0, 8.0, 9.0]);
        b.drop_oldest(10);
        assert!(b.is_empty());
        b.push(t(10.0));
        assert_eq!(states(&b), vec![10.0]);
    }
}
