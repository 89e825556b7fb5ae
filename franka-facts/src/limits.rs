//! The Franka Emika Panda's published limits (Franka's documentation, "Robot and interface
//! specifications"), joint 1 to joint 7.
//!
//! libfranka's own rate limiter works 1e-3 inside each limit; [`LIMIT_EPS`] is that margin.

/// Number of joints of the Panda.
pub const JOINTS: usize = 7;

/// Control period of the Franka Control Interface, in seconds.
pub const PERIOD_S: f64 = 1e-3;

/// libfranka's safety margin below each limit (`kLimitEps`).
pub const LIMIT_EPS: f64 = 1e-3;

/// Lost commands in a row after which the arm stops with a communication-constraints reflex
/// (libfranka: 20).
pub const MAX_LOST_COMMANDS: u32 = 20;

/// Upper joint position limits, rad.
pub const Q_MAX_RAD: [f64; JOINTS] = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973];
/// Lower joint position limits, rad.
pub const Q_MIN_RAD: [f64; JOINTS] = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973];
/// Joint velocity limits, rad/s.
pub const DQ_MAX_RAD_S: [f64; JOINTS] = [2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100];
/// Joint acceleration limits, rad/s^2.
pub const DDQ_MAX_RAD_S2: [f64; JOINTS] = [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0];
/// Joint jerk limits, rad/s^3.
pub const DDDQ_MAX_RAD_S3: [f64; JOINTS] = [7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0];
/// Joint torque limits, Nm.
pub const TAU_MAX_NM: [f64; JOINTS] = [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0];
/// Joint torque rate limit, Nm/s (every joint).
pub const DTAU_MAX_NM_S: f64 = 1000.0;

/// Cartesian translation velocity limit of the end effector, m/s.
pub const P_DOT_MAX_M_S: f64 = 1.7;
/// Cartesian translation acceleration limit, m/s^2.
pub const P_DDOT_MAX_M_S2: f64 = 13.0;
/// Cartesian translation jerk limit, m/s^3.
pub const P_DDDOT_MAX_M_S3: f64 = 6500.0;
/// Cartesian rotation velocity limit, rad/s.
pub const W_MAX_RAD_S: f64 = 2.5;
/// Cartesian rotation acceleration limit, rad/s^2.
pub const W_DOT_MAX_RAD_S2: f64 = 25.0;
/// Cartesian rotation jerk limit, rad/s^3.
pub const W_DDOT_MAX_RAD_S3: f64 = 12500.0;

/// A neutral, well-conditioned start pose (the pose Franka's examples move to first), rad.
pub const Q_HOME_RAD: [f64; JOINTS] = [
    0.0,
    -core::f64::consts::FRAC_PI_4,
    0.0,
    -3.0 * core::f64::consts::FRAC_PI_4,
    0.0,
    core::f64::consts::FRAC_PI_2,
    core::f64::consts::FRAC_PI_4,
];

/// Is `q` inside the joint position limits (inclusive)?
pub fn within_position_limits(q: &[f64; JOINTS]) -> bool {
    q.iter().zip(Q_MIN_RAD.iter().zip(Q_MAX_RAD.iter())).all(|(q, (lo, hi))| *q >= *lo && *q <= *hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn home_pose_is_inside_the_limits() {
        assert!(within_position_limits(&Q_HOME_RAD));
    }

    #[test]
    fn every_lower_limit_is_below_its_upper_limit() {
        for j in 0..JOINTS {
            assert!(Q_MIN_RAD[j] < Q_MAX_RAD[j], "joint {}", j + 1);
        }
    }
}
