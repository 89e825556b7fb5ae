//! The arm's link frames for a recording: each link relative to its parent, from the simulated
//! Panda's forward kinematics (Franka's modified DH parameters, which are also the joint origins
//! of the robot description in `bridge/assets/panda.urdf`).

use franka_facts::kinematics::frames;

/// The root every tree hangs from.
pub const WORLD: &str = "world";

const LINKS: [&str; 11] = [
    WORLD,
    "panda_link0",
    "panda_link1",
    "panda_link2",
    "panda_link3",
    "panda_link4",
    "panda_link5",
    "panda_link6",
    "panda_link7",
    "panda_link8",
    "panda_hand_tcp",
];

/// One link's pose in its parent's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// The parent frame.
    pub parent: &'static str,
    /// This link's frame.
    pub child: &'static str,
    /// Translation, m.
    pub t: [f64; 3],
    /// Rotation as a unit quaternion x, y, z, w.
    pub r: [f64; 4],
}

/// The tree for joint angles `q`: world -> panda_link0 (identity, the base) -> panda_link1 ... ->
/// panda_link8 (the flange) -> panda_hand_tcp.
pub fn links(q: &[f64; 7]) -> [Link; 10] {
    let f = frames(q);
    let mut out = [Link { parent: WORLD, child: LINKS[1], t: [0.0; 3], r: [0.0, 0.0, 0.0, 1.0] }; 10];
    let mut parent = nalgebra::Isometry3::identity();
    for (i, abs) in f.iter().enumerate() {
        let rel = parent.inverse() * abs;
        let r = rel.rotation.coords;
        out[i + 1] = Link {
            parent: LINKS[i + 1],
            child: LINKS[i + 2],
            t: [rel.translation.x, rel.translation.y, rel.translation.z],
            r: [r.x, r.y, r.z, r.w],
        };
        parent = *abs;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use franka_facts::kinematics::forward;
    use franka_facts::limits::Q_HOME_RAD;

    #[test]
    fn composing_the_tree_gives_forward_kinematics() {
        let q = [0.3, -0.5, 0.2, -2.0, 0.1, 1.7, 0.9];
        let mut t = nalgebra::Isometry3::identity();
        for l in links(&q) {
            let rot =
                nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(l.r[3], l.r[0], l.r[1], l.r[2]));
            t *= nalgebra::Isometry3::from_parts(nalgebra::Translation3::new(l.t[0], l.t[1], l.t[2]), rot);
        }
        let ee = forward(&q);
        assert!((t.translation.vector - ee.translation.vector).norm() < 1e-12);
        assert!(t.rotation.angle_to(&ee.rotation) < 1e-12);
        let home = links(&Q_HOME_RAD);
        assert_eq!(home[1].parent, "panda_link0");
        assert!((home[1].t[2] - 0.333).abs() < 1e-12, "joint 1 sits 0.333 m above the base");
    }
}
