//! The reflex errors the Panda reports (libfranka's `Errors` names) when a command or the measured
//! motion breaks a limit. The simulated arm raises the same ones, so CI refuses what the arm would.

/// A reflex: the arm stops the motion and reports this error.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum Reflex {
    /// Measured joint position outside the limits.
    JointPositionLimitsViolation = 1,
    /// Measured joint velocity above the limit.
    JointVelocityViolation = 2,
    /// Measured joint torque above the limit.
    TauJRangeViolation = 3,
    /// The first command of a motion is not the current pose.
    JointPositionMotionGeneratorStartPoseInvalid = 4,
    /// Commanded joint position outside the limits.
    JointMotionGeneratorPositionLimitsViolation = 5,
    /// Commanded joint velocity (finite difference) above the limit.
    JointMotionGeneratorVelocityLimitsViolation = 6,
    /// Commanded joint acceleration above the limit.
    JointMotionGeneratorVelocityDiscontinuity = 7,
    /// Commanded joint jerk above the limit.
    JointMotionGeneratorAccelerationDiscontinuity = 8,
    /// The first Cartesian command is not the current pose.
    CartesianPositionMotionGeneratorStartPoseInvalid = 9,
    /// Commanded Cartesian velocity above the limit.
    CartesianMotionGeneratorVelocityLimitsViolation = 10,
    /// Commanded Cartesian acceleration above the limit.
    CartesianMotionGeneratorVelocityDiscontinuity = 11,
    /// Commanded Cartesian jerk above the limit.
    CartesianMotionGeneratorAccelerationDiscontinuity = 12,
    /// The Cartesian command needs joint positions outside the limits (or has no IK solution).
    CartesianMotionGeneratorJointPositionLimitsViolation = 13,
    /// The Cartesian command needs joint velocities above the limits.
    CartesianMotionGeneratorJointVelocityLimitsViolation = 14,
    /// A command that is not a number (NaN or infinite).
    CommandNotFinite = 15,
    /// Too many commands lost in a row (libfranka: 20).
    CommunicationConstraintsViolation = 16,
    /// A reflex injected by a fault plan (an external collision, say).
    CartesianReflex = 17,
    /// A joint's external torque above its collision threshold (a real arm's collision).
    JointReflex = 18,
    /// The arm would have collided with itself (reported by a real arm).
    SelfCollisionAvoidanceViolation = 19,
    /// The commanded motion needs more power than allowed (reported by a real arm).
    PowerLimitViolation = 20,
}

impl Reflex {
    /// Every reflex, in code order.
    pub const ALL: [Reflex; 20] = [
        Reflex::JointPositionLimitsViolation,
        Reflex::JointVelocityViolation,
        Reflex::TauJRangeViolation,
        Reflex::JointPositionMotionGeneratorStartPoseInvalid,
        Reflex::JointMotionGeneratorPositionLimitsViolation,
        Reflex::JointMotionGeneratorVelocityLimitsViolation,
        Reflex::JointMotionGeneratorVelocityDiscontinuity,
        Reflex::JointMotionGeneratorAccelerationDiscontinuity,
        Reflex::CartesianPositionMotionGeneratorStartPoseInvalid,
        Reflex::CartesianMotionGeneratorVelocityLimitsViolation,
        Reflex::CartesianMotionGeneratorVelocityDiscontinuity,
        Reflex::CartesianMotionGeneratorAccelerationDiscontinuity,
        Reflex::CartesianMotionGeneratorJointPositionLimitsViolation,
        Reflex::CartesianMotionGeneratorJointVelocityLimitsViolation,
        Reflex::CommandNotFinite,
        Reflex::CommunicationConstraintsViolation,
        Reflex::CartesianReflex,
        Reflex::JointReflex,
        Reflex::SelfCollisionAvoidanceViolation,
        Reflex::PowerLimitViolation,
    ];

    /// libfranka's name of the error.
    pub fn name(self) -> &'static str {
        match self {
            Reflex::JointPositionLimitsViolation => "joint_position_limits_violation",
            Reflex::JointVelocityViolation => "joint_velocity_violation",
            Reflex::TauJRangeViolation => "tau_j_range_violation",
            Reflex::JointPositionMotionGeneratorStartPoseInvalid => {
                "joint_position_motion_generator_start_pose_invalid"
            }
            Reflex::JointMotionGeneratorPositionLimitsViolation => "joint_motion_generator_position_limits_violation",
            Reflex::JointMotionGeneratorVelocityLimitsViolation => "joint_motion_generator_velocity_limits_violation",
            Reflex::JointMotionGeneratorVelocityDiscontinuity => "joint_motion_generator_velocity_discontinuity",
            Reflex::JointMotionGeneratorAccelerationDiscontinuity => {
                "joint_motion_generator_acceleration_discontinuity"
            }
            Reflex::CartesianPositionMotionGeneratorStartPoseInvalid => {
                "cartesian_position_motion_generator_start_pose_invalid"
            }
            Reflex::CartesianMotionGeneratorVelocityLimitsViolation => {
                "cartesian_motion_generator_velocity_limits_violation"
            }
            Reflex::CartesianMotionGeneratorVelocityDiscontinuity => {
                "cartesian_motion_generator_velocity_discontinuity"
            }
            Reflex::CartesianMotionGeneratorAccelerationDiscontinuity => {
                "cartesian_motion_generator_acceleration_discontinuity"
            }
            Reflex::CartesianMotionGeneratorJointPositionLimitsViolation => {
                "cartesian_motion_generator_joint_position_limits_violation"
            }
            Reflex::CartesianMotionGeneratorJointVelocityLimitsViolation => {
                "cartesian_motion_generator_joint_velocity_limits_violation"
            }
            Reflex::CommandNotFinite => "command_not_finite",
            Reflex::CommunicationConstraintsViolation => "communication_constraints_violation",
            Reflex::CartesianReflex => "cartesian_reflex",
            Reflex::JointReflex => "joint_reflex",
            Reflex::SelfCollisionAvoidanceViolation => "self_collision_avoidance_violation",
            Reflex::PowerLimitViolation => "power_limit_violation",
        }
    }

    /// The integer that crosses process boundaries.
    pub fn code(self) -> u32 {
        self as u32
    }
}

impl TryFrom<u32> for Reflex {
    type Error = u32;
    fn try_from(code: u32) -> Result<Self, u32> {
        Reflex::ALL.iter().copied().find(|r| r.code() == code).ok_or(code)
    }
}

impl core::fmt::Display for Reflex {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip_and_unknown_codes_are_refused() {
        for r in Reflex::ALL {
            assert_eq!(Reflex::try_from(r.code()), Ok(r));
        }
        assert_eq!(Reflex::try_from(0), Err(0));
        assert_eq!(Reflex::try_from(999), Err(999));
    }
}
