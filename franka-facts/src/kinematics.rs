//! Panda kinematics from Franka's published (modified, Craig) Denavit–Hartenberg parameters:
//! forward kinematics, the geometric Jacobian, damped-least-squares inverse kinematics, and the
//! pose's column-major array form that libfranka's `O_T_EE` uses. (The simulator's gravity model
//! lives with the simulator: it is a model, not a published fact.)
//!
//! # Examples
//! ```
//! use franka_facts::kinematics::{forward, inverse, IkOptions};
//! use franka_facts::limits::Q_HOME_RAD;
//! let pose = forward(&Q_HOME_RAD);
//! let q = inverse(&pose, &Q_HOME_RAD, &IkOptions::default()).expect("home pose is reachable");
//! assert!((forward(&q).translation.vector - pose.translation.vector).norm() < 1e-6);
//! ```

use crate::limits::{JOINTS, Q_MAX_RAD, Q_MIN_RAD};
use nalgebra::{Isometry3, Matrix6, SMatrix, Translation3, UnitQuaternion, Vector3, Vector6};

/// An end-effector pose in the robot base frame (libfranka's `O_T_EE`).
pub type Pose = Isometry3<f64>;

/// Modified DH rows `(a_m, d_m, alpha_rad)` for joints 1..7, then the flange (theta = 0).
pub(crate) const DH: [(f64, f64, f64); JOINTS + 1] = [
    (0.0, 0.333, 0.0),
    (0.0, 0.0, -core::f64::consts::FRAC_PI_2),
    (0.0, 0.316, core::f64::consts::FRAC_PI_2),
    (0.0825, 0.0, core::f64::consts::FRAC_PI_2),
    (-0.0825, 0.384, -core::f64::consts::FRAC_PI_2),
    (0.0, 0.0, core::f64::consts::FRAC_PI_2),
    (0.088, 0.0, core::f64::consts::FRAC_PI_2),
    (0.0, 0.107, 0.0),
];

/// Distance from the flange to the Franka Hand's tool centre point, m (libfranka's default `F_T_EE`).
pub const HAND_TCP_M: f64 = 0.1034;

fn dh_transform(a: f64, d: f64, alpha: f64, theta: f64) -> Isometry3<f64> {
    // Craig: RotX(alpha) * TransX(a) * RotZ(theta) * TransZ(d)
    let rot_x =
        Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), alpha));
    let trans_x = Isometry3::translation(a, 0.0, 0.0);
    let rot_z =
        Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::z_axis(), theta));
    let trans_z = Isometry3::translation(0.0, 0.0, d);
    rot_x * trans_x * rot_z * trans_z
}

fn flange_to_ee() -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(0.0, 0.0, HAND_TCP_M),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -core::f64::consts::FRAC_PI_4),
    )
}

/// Frames of joints 1..7 (their z axis is the joint axis), the flange and the end effector.
pub fn frames(q: &[f64; JOINTS]) -> [Isometry3<f64>; JOINTS + 2] {
    let mut out = [Isometry3::identity(); JOINTS + 2];
    let mut t = Isometry3::identity();
    for (i, (a, d, alpha)) in DH.iter().enumerate() {
        let theta = if i < JOINTS { q[i] } else { 0.0 };
        t *= dh_transform(*a, *d, *alpha, theta);
        out[i] = t;
    }
    out[JOINTS + 1] = t * flange_to_ee();
    out
}

/// End-effector pose (`O_T_EE`, with the Franka Hand) for joint angles `q` (rad).
pub fn forward(q: &[f64; JOINTS]) -> Pose {
    frames(q)[JOINTS + 1]
}

/// Geometric Jacobian of the end effector in the base frame: rows vx, vy, vz, wx, wy, wz.
pub fn jacobian(q: &[f64; JOINTS]) -> SMatrix<f64, 6, JOINTS> {
    let f = frames(q);
    let p_ee = f[JOINTS + 1].translation.vector;
    let mut j = SMatrix::<f64, 6, JOINTS>::zeros();
    for i in 0..JOINTS {
        let z = f[i].rotation * Vector3::z();
        let p = f[i].translation.vector;
        let v = z.cross(&(p_ee - p));
        j.fixed_view_mut::<3, 1>(0, i).copy_from(&v);
        j.fixed_view_mut::<3, 1>(3, i).copy_from(&z);
    }
    j
}

/// The 6-vector from `from` to `to`: translation difference and the rotation vector of
/// `to.rotation * from.rotation^-1` (both in the base frame).
pub fn pose_error(from: &Pose, to: &Pose) -> Vector6<f64> {
    let dp = to.translation.vector - from.translation.vector;
    let dr = (to.rotation * from.rotation.inverse()).scaled_axis();
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

/// Options of [`inverse`].
#[derive(Debug, Clone, Copy)]
pub struct IkOptions {
    /// Damping factor lambda of damped least squares.
    pub damping: f64,
    /// Stop when the translation error is below this (m) and the rotation error below 10x this (rad).
    pub tolerance_m: f64,
    /// Iteration budget.
    pub max_iterations: usize,
    /// Largest joint step per iteration, rad (keeps the solution near the seed).
    pub max_step_rad: f64,
}

impl Default for IkOptions {
    fn default() -> Self {
        Self { damping: 0.01, tolerance_m: 1e-7, max_iterations: 200, max_step_rad: 0.2 }
    }
}

/// Why [`inverse`] found no solution.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("inverse kinematics did not converge: residual {residual_m:.2e} m / {residual_rad:.2e} rad after {iterations} iterations")]
pub struct IkError {
    /// Remaining translation error, m.
    pub residual_m: f64,
    /// Remaining rotation error, rad.
    pub residual_rad: f64,
    /// Iterations used.
    pub iterations: usize,
}

/// Damped-least-squares inverse kinematics from `seed`, staying inside the joint limits.
/// Allocation-free (fixed-size matrices), so it may run every millisecond.
pub fn inverse(target: &Pose, seed: &[f64; JOINTS], opts: &IkOptions) -> Result<[f64; JOINTS], IkError> {
    let mut q = *seed;
    clamp_to_limits(&mut q);
    let lambda2 = opts.damping * opts.damping;
    let mut err = pose_error(&forward(&q), target);
    for it in 0..opts.max_iterations {
        let (ep, er) = (err.fixed_rows::<3>(0).norm(), err.fixed_rows::<3>(3).norm());
        if ep < opts.tolerance_m && er < 10.0 * opts.tolerance_m {
            return Ok(q);
        }
        let j = jacobian(&q);
        let jjt: Matrix6<f64> = j * j.transpose() + Matrix6::identity() * lambda2;
        let Some(chol) = jjt.cholesky() else {
            return Err(IkError { residual_m: ep, residual_rad: er, iterations: it });
        };
        let mut dq = j.transpose() * chol.solve(&err);
        let step = dq.amax();
        if step > opts.max_step_rad {
            dq *= opts.max_step_rad / step;
        }
        for (qi, dqi) in q.iter_mut().zip(dq.iter()) {
            *qi += dqi;
        }
        clamp_to_limits(&mut q);
        err = pose_error(&forward(&q), target);
    }
    let (ep, er) = (err.fixed_rows::<3>(0).norm(), err.fixed_rows::<3>(3).norm());
    if ep < opts.tolerance_m * 100.0 && er < opts.tolerance_m * 1000.0 {
        return Ok(q);
    }
    Err(IkError { residual_m: ep, residual_rad: er, iterations: opts.max_iterations })
}

fn clamp_to_limits(q: &mut [f64; JOINTS]) {
    for j in 0..JOINTS {
        q[j] = q[j].clamp(Q_MIN_RAD[j], Q_MAX_RAD[j]);
    }
}

/// Column-major 4x4 of a pose.
pub fn pose_to_array(p: &Pose) -> [f64; 16] {
    let m = p.to_homogeneous();
    let mut out = [0.0; 16];
    out.copy_from_slice(m.as_slice());
    out
}

/// A pose from a column-major 4x4; `None` when it is not finite or not a rigid transform.
pub fn array_to_pose(a: &[f64; 16]) -> Option<Pose> {
    if a.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let m = nalgebra::Matrix4::from_column_slice(a);
    let r = m.fixed_view::<3, 3>(0, 0).into_owned();
    let orthonormal =
        (r.transpose() * r - nalgebra::Matrix3::identity()).amax() < 1e-6 && (r.determinant() - 1.0).abs() < 1e-6;
    let bottom_ok = (m[(3, 0)].abs() + m[(3, 1)].abs() + m[(3, 2)].abs() + (m[(3, 3)] - 1.0).abs()) < 1e-9;
    if !(orthonormal && bottom_ok) {
        return None;
    }
    let rot = nalgebra::UnitQuaternion::from_matrix(&r);
    Some(Pose::from_parts(nalgebra::Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]), rot))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::limits::Q_HOME_RAD;

    #[test]
    fn home_pose_matches_libfranka() {
        // libfranka's O_T_EE at the home pose with the Franka Hand: (0.307, 0, 0.487), z down.
        let p = forward(&Q_HOME_RAD);
        let t = p.translation.vector;
        assert!((t.x - 0.3069).abs() < 2e-3, "x = {}", t.x);
        assert!(t.y.abs() < 1e-9, "y = {}", t.y);
        assert!((t.z - 0.4869).abs() < 2e-3, "z = {}", t.z);
        let z_axis = p.rotation * Vector3::z();
        assert!((z_axis.z + 1.0).abs() < 1e-9, "tool z must point down: {z_axis:?}");
    }

    #[test]
    fn zero_pose_is_the_stretched_arm() {
        // All DH lengths stacked: flange at x = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107 - 0.1034.
        let t = forward(&[0.0; JOINTS]).translation.vector;
        assert!((t.x - 0.088).abs() < 1e-12);
        assert!((t.z - (0.333 + 0.316 + 0.384 - 0.107 - HAND_TCP_M)).abs() < 1e-12);
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let q = [0.1, -0.5, 0.2, -2.0, 0.3, 1.6, 0.4];
        let j = jacobian(&q);
        let h = 1e-7;
        for i in 0..JOINTS {
            let mut qp = q;
            qp[i] += h;
            let d = pose_error(&forward(&q), &forward(&qp)) / h;
            for r in 0..6 {
                assert!((d[r] - j[(r, i)]).abs() < 1e-5, "J[{r},{i}] = {} vs {}", j[(r, i)], d[r]);
            }
        }
    }

    #[test]
    fn ik_recovers_a_nearby_pose() {
        let q_true = [0.2, -0.6, 0.1, -2.2, 0.1, 1.7, 0.9];
        let target = forward(&q_true);
        let q = inverse(&target, &Q_HOME_RAD, &IkOptions::default()).expect("reachable");
        let e = pose_error(&forward(&q), &target);
        assert!(e.norm() < 1e-6, "residual {e:?}");
        assert!(crate::limits::within_position_limits(&q));
    }

    #[test]
    fn ik_reports_an_unreachable_pose() {
        let target = Isometry3::translation(3.0, 0.0, 0.5) * forward(&Q_HOME_RAD).rotation;
        assert!(
            inverse(&Pose::from(target), &Q_HOME_RAD, &IkOptions { max_iterations: 50, ..Default::default() }).is_err()
        );
    }
}
