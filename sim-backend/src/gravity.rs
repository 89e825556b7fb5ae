//! A point-mass gravity model of the Panda, for plausible measured torques: each link's mass sits
//! midway between its joint frame and the next. Approximate (the masses are rounded from Franka's
//! published inertial parameters), but of the right shape and size: J2 and J4 carry most.

use franka_facts::kinematics::frames;
use franka_facts::limits::JOINTS;
use nalgebra::{Point3, Vector3};

/// Approximate link masses (kg) for links 1..7 and the hand.
const LINK_MASS_KG: [f64; JOINTS + 1] = [2.74, 2.74, 2.38, 2.38, 2.74, 1.55, 0.54, 0.73];

/// Gravity torques (Nm) that hold the arm at `q`.
pub fn gravity_torque(q: &[f64; JOINTS]) -> [f64; JOINTS] {
    const G: f64 = 9.81;
    let f = frames(q);
    let mut tau = [0.0; JOINTS];
    for link in 0..=JOINTS {
        let a = Point3::from(f[link].translation.vector);
        let b = Point3::from(f[link + 1].translation.vector);
        let com = nalgebra::center(&a, &b);
        let force = Vector3::new(0.0, 0.0, -LINK_MASS_KG[link] * G);
        for (i, t) in tau.iter_mut().enumerate().take(link.min(JOINTS - 1) + 1) {
            let z = f[i].rotation * Vector3::z();
            let r = com.coords - f[i].translation.vector;
            // torque needed to hold the link: minus the torque gravity exerts about the axis
            *t -= z.dot(&r.cross(&force));
        }
    }
    tau
}

#[cfg(test)]
mod tests {
    use super::*;
    use franka_facts::limits::{Q_HOME_RAD, TAU_MAX_NM};

    #[test]
    fn gravity_loads_the_shoulder_and_elbow_but_not_the_base() {
        let tau = gravity_torque(&Q_HOME_RAD);
        assert!(tau[0].abs() < 1e-9, "base axis is vertical: {}", tau[0]);
        assert!(tau[1].abs() > 1.0 && tau[1].abs() < 87.0, "J2 {}", tau[1]);
        assert!(tau[3].abs() > 1.0 && tau[3].abs() < 87.0, "J4 {}", tau[3]);
        for (j, t) in tau.iter().enumerate() {
            assert!(t.abs() < TAU_MAX_NM[j], "joint {} {}", j + 1, t);
        }
    }
}
