//! Which Franka arm: the Panda (Franka Emika Robot, protocol 5) or the Franka Research 3
//! (protocol 10). Both have the same kinematics (the same modified DH rows, checked against the
//! FR3's URDF in libfranka 0.21's tests); they differ in their joint limits, in the FR3's
//! position-dependent velocity limits, and in the protocol they speak.
//!
//! The FR3's figures are those of its URDF as libfranka 0.21 reads it (`test/fr3.urdf`: each
//! joint's `<limit>` and `<position_based_velocity_limits>`) and of libfranka 0.21's
//! `rate_limiting.h` (acceleration, jerk and torque rate); the Panda's are [`crate::limits`].

use crate::fci_wire::Protocol;
use crate::limits::{self, JOINTS};

/// A Franka arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum RobotModel {
    /// The Franka Emika Robot (Panda): protocol 5.
    #[default]
    Panda,
    /// The Franka Research 3: protocol 10.
    Fr3,
}

/// A joint's velocity limit near its position limits, as libfranka 0.21 computes it for the FR3:
/// `min(v_max, max(0, -offset + sqrt(2 a (q_max - q))))` going up and its mirror going down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositionBasedVelocity {
    /// `velocity_offset`, rad/s.
    pub offset_rad_s: f64,
    /// `deceleration_limit`, rad/s^2.
    pub deceleration_rad_s2: f64,
}

/// A model's joint limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits {
    /// Lower position limits, rad.
    pub q_min_rad: [f64; JOINTS],
    /// Upper position limits, rad.
    pub q_max_rad: [f64; JOINTS],
    /// Velocity limits, rad/s.
    pub dq_max_rad_s: [f64; JOINTS],
    /// Acceleration limits, rad/s^2.
    pub ddq_max_rad_s2: [f64; JOINTS],
    /// Jerk limits, rad/s^3.
    pub dddq_max_rad_s3: [f64; JOINTS],
    /// Torque limits, Nm.
    pub tau_max_nm: [f64; JOINTS],
    /// Torque rate limit, Nm/s.
    pub dtau_max_nm_s: f64,
    /// The FR3's velocity limits near the position limits (none on the Panda).
    pub position_based: Option<[PositionBasedVelocity; JOINTS]>,
}

/// The Panda's.
pub const PANDA_LIMITS: JointLimits = JointLimits {
    q_min_rad: limits::Q_MIN_RAD,
    q_max_rad: limits::Q_MAX_RAD,
    dq_max_rad_s: limits::DQ_MAX_RAD_S,
    ddq_max_rad_s2: limits::DDQ_MAX_RAD_S2,
    dddq_max_rad_s3: limits::DDDQ_MAX_RAD_S3,
    tau_max_nm: limits::TAU_MAX_NM,
    dtau_max_nm_s: limits::DTAU_MAX_NM_S,
    position_based: None,
};

const fn pbv(offset_rad_s: f64, deceleration_rad_s2: f64) -> PositionBasedVelocity {
    PositionBasedVelocity { offset_rad_s, deceleration_rad_s2 }
}

/// The FR3's.
pub const FR3_LIMITS: JointLimits = JointLimits {
    q_min_rad: [-2.7501, -1.7918, -2.9065, -3.0481, -2.8101, 0.54092, -3.0196],
    q_max_rad: [2.7501, 1.7918, 2.9065, -0.1458, 2.8101, 4.5205, 3.0196],
    dq_max_rad_s: [2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26],
    ddq_max_rad_s2: [10.0; JOINTS],
    dddq_max_rad_s3: [5000.0; JOINTS],
    tau_max_nm: [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0],
    dtau_max_nm_s: 1000.0,
    position_based: Some([
        pbv(0.30, 6.0),
        pbv(0.20, 2.585),
        pbv(0.20, 3.5),
        pbv(0.30, 4.0),
        pbv(0.35, 17.0),
        pbv(0.35, 5.5),
        pbv(0.35, 17.0),
    ]),
};

impl RobotModel {
    /// Both.
    pub const ALL: [RobotModel; 2] = [RobotModel::Panda, RobotModel::Fr3];

    /// The name used in settings and on the command line (`panda`, `fr3`).
    pub fn name(self) -> &'static str {
        match self {
            RobotModel::Panda => "panda",
            RobotModel::Fr3 => "fr3",
        }
    }

    /// The name people call it by (`Panda`, `FR3`).
    pub fn display_name(self) -> &'static str {
        match self {
            RobotModel::Panda => "Panda",
            RobotModel::Fr3 => "FR3",
        }
    }

    /// The model of a name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == s)
    }

    /// The protocol its control unit speaks.
    pub fn protocol(self) -> Protocol {
        match self {
            RobotModel::Panda => Protocol::V5,
            RobotModel::Fr3 => Protocol::V10,
        }
    }

    /// Its joint limits.
    pub fn limits(self) -> &'static JointLimits {
        match self {
            RobotModel::Panda => &PANDA_LIMITS,
            RobotModel::Fr3 => &FR3_LIMITS,
        }
    }

    /// The prefix of its links' and joints' names in Franka's descriptions.
    pub fn prefix(self) -> &'static str {
        match self {
            RobotModel::Panda => "panda",
            RobotModel::Fr3 => "fr3",
        }
    }
}

impl JointLimits {
    /// Is `q` inside the position limits (inclusive)?
    pub fn within(&self, q: &[f64; JOINTS]) -> bool {
        (0..JOINTS).all(|j| q[j] >= self.q_min_rad[j] && q[j] <= self.q_max_rad[j])
    }

    /// The velocity range each joint may have at `q`, rad/s (lower, upper): the flat limit, and
    /// on the FR3 the position-based one inside it (libfranka 0.21 without its 1e-3 margin).
    pub fn velocity_range(&self, q: &[f64; JOINTS]) -> ([f64; JOINTS], [f64; JOINTS]) {
        let mut lo = self.dq_max_rad_s.map(|v| -v);
        let mut hi = self.dq_max_rad_s;
        if let Some(pb) = &self.position_based {
            for j in 0..JOINTS {
                let (v, a, off) = (self.dq_max_rad_s[j], pb[j].deceleration_rad_s2, pb[j].offset_rad_s);
                hi[j] = v.min((-off + (2.0 * a * (self.q_max_rad[j] - q[j])).max(0.0).sqrt()).max(0.0));
                lo[j] = (-v).max((off - (2.0 * a * (q[j] - self.q_min_rad[j])).max(0.0).sqrt()).min(0.0));
            }
        }
        (lo, hi)
    }
}

/// A kinematic URDF of `model`: its joints (the DH rows as origins, each with its limits, and on
/// the FR3 its `<position_based_velocity_limits>`, the element libfranka 0.21 reads from the
/// robot's GetRobotModel answer) and bare links. What the simulated FR3 serves through
/// GetRobotModel; the twin draws its own description with geometry.
pub fn kinematic_urdf(model: RobotModel) -> String {
    let p = model.prefix();
    let l = model.limits();
    let mut s = format!("<?xml version=\"1.0\"?>\n<robot name=\"{p}\">\n  <link name=\"{p}_link0\"/>\n");
    for (j, (a, d, alpha)) in crate::kinematics::DH.iter().enumerate() {
        let (child, parent) = (j + 1, j);
        let xyz = format!("{a:.6} {:.6} {:.6}", -d * alpha.sin() + 0.0, d * alpha.cos());
        s.push_str(&format!("  <link name=\"{p}_link{child}\"/>\n"));
        if j < JOINTS {
            s.push_str(&format!(
                "  <joint name=\"{p}_joint{child}\" type=\"revolute\">\n    <origin rpy=\"{alpha:.15} 0 0\" xyz=\"{xyz}\"/>\n    <parent link=\"{p}_link{parent}\"/>\n    <child link=\"{p}_link{child}\"/>\n    <axis xyz=\"0 0 1\"/>\n    <limit effort=\"{:.1}\" lower=\"{:.5}\" upper=\"{:.5}\" velocity=\"{:.2}\"/>\n",
                l.tau_max_nm[j], l.q_min_rad[j], l.q_max_rad[j], l.dq_max_rad_s[j]
            ));
            if let Some(pb) = &l.position_based {
                s.push_str(&format!(
                    "    <position_based_velocity_limits deceleration_limit=\"{}\" velocity_offset=\"{}\"/>\n",
                    pb[j].deceleration_rad_s2, pb[j].offset_rad_s
                ));
            }
            s.push_str("  </joint>\n");
        } else {
            s.push_str(&format!(
                "  <joint name=\"{p}_joint8\" type=\"fixed\">\n    <origin rpy=\"0 0 0\" xyz=\"{xyz}\"/>\n    <parent link=\"{p}_link{parent}\"/>\n    <child link=\"{p}_link{child}\"/>\n  </joint>\n"
            ));
        }
    }
    s.push_str("</robot>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fr3_limits_are_its_urdfs_and_home_is_inside_both() {
        let fr3 = RobotModel::Fr3.limits();
        assert_eq!((fr3.q_min_rad[3], fr3.q_max_rad[3]), (-3.0481, -0.1458));
        assert_eq!((fr3.q_min_rad[5], fr3.q_max_rad[5]), (0.54092, 4.5205));
        for m in RobotModel::ALL {
            let l = m.limits();
            assert!(l.within(&limits::Q_HOME_RAD), "{m:?}");
            assert!((0..JOINTS).all(|j| l.q_min_rad[j] < l.q_max_rad[j]));
            assert_eq!(RobotModel::from_name(m.name()), Some(m));
        }
        assert_eq!(RobotModel::Fr3.protocol(), Protocol::V10);
        assert_eq!(RobotModel::from_name("ur5"), None);
    }

    #[test]
    fn the_fr3_velocity_range_narrows_to_zero_at_its_position_limits() {
        let l = RobotModel::Fr3.limits();
        let (lo, hi) = l.velocity_range(&limits::Q_HOME_RAD);
        // far from the limits: the flat limit (joint 1 at 0: sqrt(2 * 6 * 2.75) - 0.3 > 2.62)
        assert_eq!((lo[0], hi[0]), (-2.62, 2.62));
        // joint 4 at home (-2.356) is 2.2 rad below its upper limit (flat going up) but 0.69
        // above its lower one: going down it is held to 0.3 - sqrt(2 * 4 * 0.69) = -2.05 rad/s
        assert_eq!(hi[3], 2.62);
        let down = 0.3 - (2.0 * 4.0 * (limits::Q_HOME_RAD[3] - l.q_min_rad[3])).sqrt();
        assert!((lo[3] - down).abs() < 1e-12 && lo[3] > -2.1, "{}", lo[3]);
        // at the upper limit it may not go up, and it may go down
        let mut q = limits::Q_HOME_RAD;
        q[1] = l.q_max_rad[1];
        let (lo, hi) = l.velocity_range(&q);
        assert_eq!(hi[1], 0.0);
        assert!(lo[1] < -2.0);
        // 0.05 rad before it: sqrt(2 * 2.585 * 0.05) - 0.2 = 0.308
        q[1] = l.q_max_rad[1] - 0.05;
        let hi = l.velocity_range(&q).1[1];
        assert!((hi - ((2.0f64 * 2.585 * 0.05).sqrt() - 0.2)).abs() < 1e-12, "{hi}");
        // the Panda has none
        let (lo, hi) = RobotModel::Panda.limits().velocity_range(&q);
        assert_eq!((lo, hi), (limits::DQ_MAX_RAD_S.map(|v| -v), limits::DQ_MAX_RAD_S));
    }

    #[test]
    fn the_kinematic_urdf_has_every_joint_with_its_limits_and_the_dh_origins() {
        let u = kinematic_urdf(RobotModel::Fr3);
        for j in 1..=7 {
            assert!(u.contains(&format!("<joint name=\"fr3_joint{j}\" type=\"revolute\">")), "joint {j}");
        }
        assert_eq!(u.matches("<position_based_velocity_limits").count(), 7);
        assert!(u.contains("lower=\"-3.04810\" upper=\"-0.14580\""));
        // joint 3's origin is libfranka's FR3 URDF's: 0.316 along -y, rolled by pi/2
        assert!(u.contains("<origin rpy=\"1.570796326794897 0 0\" xyz=\"0.000000 -0.316000 0.000000\"/>"), "{u}");
        assert!(u.contains("xyz=\"0.000000 0.000000 0.107000\""), "the flange");
        assert!(!kinematic_urdf(RobotModel::Panda).contains("position_based"));
    }
}
