//! The synthetic operator of the paper's experiment: a person draws a five-pointed star in the
//! air for 20 s, tracked by motion capture at 120 Hz, and the arm follows.
//!
//! The hand moves vertex to vertex with a minimum-jerk (bell-shaped) speed profile, pauses at each
//! vertex, misses each vertex by a few millimetres, trembles (physiological tremor, 8–12 Hz) and
//! the markers add noise. The teleoperation station turns each captured pose into joint targets
//! by inverse kinematics, warm-started from the previous solution. Everything is seeded.
//!
//! # Examples
//! ```
//! use motion::operator::{star_session, StarConfig};
//! let s = star_session(7, &StarConfig { duration_s: 2.0, ..StarConfig::default() })?;
//! assert_eq!(s.targets.len(), 241); // 120 Hz for 2 s, both ends included
//! # Ok::<(), franka_facts::kinematics::IkError>(())
//! ```

use crate::noise::gauss;
use crate::replay::tool_down;
use crate::targets::{Target, TargetStream, TimedTarget};
use franka_facts::kinematics::{forward, inverse, IkError, IkOptions, Pose};
use franka_facts::limits::{JOINTS, Q_HOME_RAD};
use nalgebra::{Translation3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The operator's habits and the capture system.
#[derive(Debug, Clone)]
pub struct StarConfig {
    /// Length of the session, s (the paper: 20 s).
    pub duration_s: f64,
    /// Motion-capture rate, Hz.
    pub capture_rate_hz: f64,
    /// Centre of the star (base frame, m); the star lies in the vertical y–z plane.
    pub center_m: [f64; 3],
    /// Radius of the star's circumscribed circle, m.
    pub radius_m: f64,
    /// Mean duration of one stroke between vertices, s.
    pub stroke_s: f64,
    /// Pause at a vertex, s (uniform between the two).
    pub pause_s: (f64, f64),
    /// How far the hand misses a vertex, m (standard deviation, in the plane).
    pub vertex_miss_m: f64,
    /// Tremor amplitude, m.
    pub tremor_m: f64,
    /// Marker noise, m (standard deviation per axis and sample).
    pub marker_noise_m: f64,
}

impl Default for StarConfig {
    fn default() -> Self {
        Self {
            duration_s: 20.0,
            capture_rate_hz: 120.0,
            center_m: [0.45, 0.0, 0.45],
            radius_m: 0.12,
            stroke_s: 1.1,
            pause_s: (0.1, 0.4),
            vertex_miss_m: 0.003,
            tremor_m: 0.0003,
            marker_noise_m: 0.0002,
        }
    }
}

/// One leg of the hand's motion: from `a` to `b` over `[t0, t0 + dur]`, then still until the next.
#[derive(Debug, Clone, Copy)]
struct Leg {
    t0: f64,
    dur: f64,
    a: Vector3<f64>,
    b: Vector3<f64>,
}

fn min_jerk(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
}

/// The hand's path: a hold, an approach from the home pose to the top vertex, then strokes in
/// star order (0, 2, 4, 1, 3, 0, ...) with pauses, until the session ends.
fn plan_legs(cfg: &StarConfig, rng: &mut ChaCha8Rng) -> Vec<Leg> {
    let c = Vector3::from(cfg.center_m);
    let vertex = |i: usize, rng: &mut ChaCha8Rng| {
        let th = core::f64::consts::FRAC_PI_2 + i as f64 * 2.0 * core::f64::consts::PI / 5.0;
        let miss = Vector3::new(0.0, gauss(rng), gauss(rng)) * cfg.vertex_miss_m;
        c + Vector3::new(0.0, th.cos(), th.sin()) * cfg.radius_m + miss
    };
    let home = forward(&Q_HOME_RAD).translation.vector;
    let mut legs = Vec::new();
    let mut t = 0.5;
    let mut at = vertex(0, rng);
    legs.push(Leg { t0: t, dur: 1.5, a: home, b: at });
    t += 1.5;
    let order = [2usize, 4, 1, 3, 0];
    let mut k = 0;
    while t < cfg.duration_s {
        t += rng.gen_range(cfg.pause_s.0..=cfg.pause_s.1);
        let next = vertex(order[k % order.len()], rng);
        let dur = cfg.stroke_s * rng.gen_range(0.85..=1.15);
        legs.push(Leg { t0: t, dur, a: at, b: next });
        t += dur;
        at = next;
        k += 1;
    }
    legs
}

fn hand_at(legs: &[Leg], t: f64) -> Vector3<f64> {
    let i = legs.iter().rposition(|l| l.t0 <= t);
    match i {
        None => legs.first().map_or_else(Vector3::zeros, |l| l.a),
        Some(i) => {
            let l = &legs[i];
            l.a + (l.b - l.a) * min_jerk((t - l.t0) / l.dur)
        }
    }
}

/// The captured end-effector poses of a star session (tool pointing down), at the capture rate.
pub fn star_capture(seed: u64, cfg: &StarConfig) -> Vec<(u64, Pose)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let legs = plan_legs(cfg, &mut rng);
    let tremor: Vec<(f64, f64)> =
        (0..3).map(|_| (rng.gen_range(8.0..12.0), rng.gen_range(0.0..core::f64::consts::TAU))).collect();
    let rotation = tool_down(0.0);
    let n = (cfg.duration_s * cfg.capture_rate_hz).round() as u64;
    (0..=n)
        .map(|k| {
            let t = k as f64 / cfg.capture_rate_hz;
            let mut p = hand_at(&legs, t);
            for (axis, (f, ph)) in tremor.iter().enumerate() {
                p[axis] +=
                    cfg.tremor_m * (core::f64::consts::TAU * f * t + ph).sin() + cfg.marker_noise_m * gauss(&mut rng);
            }
            let t_ns = (k as f64 * 1e9 / cfg.capture_rate_hz).round() as u64;
            (t_ns, Pose::from_parts(Translation3::from(p), rotation))
        })
        .collect()
}

/// A star session as joint targets: each captured pose through IK, warm-started from the last.
pub fn star_session(seed: u64, cfg: &StarConfig) -> Result<TargetStream, IkError> {
    let capture = star_capture(seed, cfg);
    let ik = IkOptions { max_iterations: 100, ..IkOptions::default() };
    let mut q: [f64; JOINTS] = Q_HOME_RAD;
    let mut targets = Vec::with_capacity(capture.len());
    for (t_ns, pose) in capture {
        q = inverse(&pose, &q, &ik)?;
        targets.push(TimedTarget { t_ns, target: Target::Joint(q) });
    }
    Ok(TargetStream {
        targets,
        start_q_rad: Q_HOME_RAD,
        description: format!("star operator, seed {seed}, {} s at {} Hz", cfg.duration_s, cfg.capture_rate_hz),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_draws_the_same_star() {
        let cfg = StarConfig { duration_s: 3.0, ..StarConfig::default() };
        assert_eq!(star_capture(1, &cfg), star_capture(1, &cfg));
        assert_ne!(star_capture(1, &cfg), star_capture(2, &cfg));
    }

    #[test]
    fn the_hand_draws_in_the_star_plane_at_human_speed() {
        let cfg = StarConfig::default();
        let cap = star_capture(3, &cfg);
        let mut peak: f64 = 0.0;
        for w in cap.windows(2) {
            let d = w[1].1.translation.vector - w[0].1.translation.vector;
            peak = peak.max(d.norm() * cfg.capture_rate_hz);
        }
        // a person drawing: tens of cm/s, well under the arm's 1.7 m/s
        assert!(peak > 0.2 && peak < 1.0, "peak speed {peak} m/s");
        let ys: Vec<f64> = cap.iter().map(|(_, p)| p.translation.vector.y).collect();
        let span = ys.iter().cloned().fold(f64::MIN, f64::max) - ys.iter().cloned().fold(f64::MAX, f64::min);
        assert!(span > 1.5 * cfg.radius_m, "the star spans {span} m sideways");
    }

    #[test]
    fn every_captured_pose_has_a_joint_target_that_reaches_it() {
        let cfg = StarConfig { duration_s: 8.0, ..StarConfig::default() };
        let s = star_session(5, &cfg).expect("reachable star");
        let cap = star_capture(5, &cfg);
        for (tt, (_, pose)) in s.targets.iter().zip(cap.iter()) {
            let Target::Joint(q) = tt.target else { panic!("joint targets expected") };
            let e = (forward(&q).translation.vector - pose.translation.vector).norm();
            assert!(e < 1e-5, "IK residual {e} m at {} ns", tt.t_ns);
            assert!(franka_facts::limits::within_position_limits(&q));
        }
    }
}
