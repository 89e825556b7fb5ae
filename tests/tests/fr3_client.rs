//! The simulated FR3 (protocol 10) judged by an FCI client nobody here wrote: franka-rs 0.4
//! (Apache-2.0, pure Rust, mirroring libfranka 0.21.2 for the FR3 and 0.9.2 for the Panda).
//!
//! franka-rs negotiates as libfranka does: it tries protocol 10 and, told version 5, connects
//! again as 5. After Connect it waits for the first state and, on 10, asks for the robot's URDF
//! (GetRobotModel) to read each joint's position-based velocity limits, refusing a robot whose
//! URDF lacks them. So these tests check, from outside, our layout of the FR3's state (floats,
//! the accelerometer arrays), its command, its renumbered commands and shifted statuses, and
//! the Panda server's answer to a client that speaks 10 first.

use fr3_client::{ControllerMode, FciVersion, JointPositions, RealtimeConfig, Robot, MAX_CUTOFF_FREQUENCY};
use franka_facts::Reflex;
use sim_backend::fci::server::LinkFault;
use system_tests::fci::{real_time_thread, server, test_address, RobotModel};

/// Test numbers (addresses 127.0.0.(10 + n)) of this binary: 25 to 27.
const FR3: u8 = 25;
const PANDA: u8 = 26;
const REFLEX: u8 = 27;

/// A cosine move of joint 4 by `rad` over `seconds` from where the arm stands; the last command
/// finishes the motion.
fn move_joint_4(robot: &Robot, rad: f64, seconds: f64) -> fr3_client::FrankaResult<[f64; 7]> {
    move_joint_4_with(robot, rad, seconds, |_| {})
}

/// As [`move_joint_4`], calling `at_cycle` with the number of each cycle of the motion.
fn move_joint_4_with(
    robot: &Robot,
    rad: f64,
    seconds: f64,
    mut at_cycle: impl FnMut(u64),
) -> fr3_client::FrankaResult<[f64; 7]> {
    let q0 = robot.read_once()?.q_d;
    let mut t = 0.0;
    let mut cycle = 0;
    robot.control_joint_positions(
        |_, period| {
            cycle += 1;
            at_cycle(cycle);
            t += period.as_secs_f64();
            let mut q = q0;
            q[3] += rad * 0.5 * (1.0 - (std::f64::consts::PI * (t / seconds).min(1.0)).cos());
            let mut out = JointPositions::new(q);
            out.motion_finished = t >= seconds;
            out
        },
        ControllerMode::JointImpedance,
        true,
        MAX_CUTOFF_FREQUENCY,
    )?;
    Ok(q0)
}

#[test]
fn franka_rs_connects_to_the_simulated_fr3_on_protocol_10_reads_it_and_moves_it() {
    real_time_thread();
    let srv = server(FR3, RobotModel::Fr3);
    let robot = Robot::new(&test_address(FR3).to_string(), RealtimeConfig::Ignore).expect("franka-rs connects");
    assert_eq!((robot.fci_version(), robot.server_version()), (FciVersion::V10, 10));

    // GetRobotModel (command 11 on 10): the URDF franka-rs read its velocity limits from
    let urdf = robot.robot_model().expect("the robot's URDF");
    assert_eq!(urdf.matches("<position_based_velocity_limits").count(), 7, "{urdf}");

    // the state in floats, read where libfranka 0.21 reads it: the arm at home (to f32 and the
    // simulated sensor noise), idle, and nothing in the accelerometer arrays after dtheta
    let s = robot.read_once().expect("a state");
    for j in 0..7 {
        assert!((s.q[j] - franka_facts::limits::Q_HOME_RAD[j]).abs() < 1e-4, "joint {}: {}", j + 1, s.q[j]);
        assert!((s.q_d[j] - franka_facts::limits::Q_HOME_RAD[j]).abs() < 1e-6, "q_d {}", s.q_d[j]);
    }
    assert_eq!(s.robot_mode, fr3_client::RobotMode::Idle);
    assert_eq!(s.accelerometer_top, [[0.0; 3]; 6]);
    assert!(!s.current_errors.any(), "{}", s.current_errors);

    // a motion under franka-rs's rate limiter (which keeps to the FR3's position-based velocity
    // limits from our URDF): it runs to its end and the arm is where it was sent
    let q0 = move_joint_4(&robot, 0.2, 1.5).expect("the motion runs to its end");
    let end = robot.read_once().expect("a state after the motion");
    // (idle again, the arm holds where it is: q_d is the measured angle, not the last command)
    eprintln!("joint 4 from {} to {} (q_d {})", q0[3], end.q[3], end.q_d[3]);
    assert!((end.q[3] - (q0[3] + 0.2)).abs() < 1e-3, "joint 4 at {}, sent to {}", end.q[3], q0[3] + 0.2);
    drop(robot);
    let st = srv.stop();
    assert_eq!((st.motions_started, st.motions_finished, st.motions_aborted), (1, 1, 0), "{st:?}");
    assert_eq!(st.bad_datagrams, 0, "every command parsed as protocol 10's 371 bytes");
    assert!(st.commands_used >= 1400, "{st:?}");
}

#[test]
fn franka_rs_told_version_5_by_the_simulated_panda_connects_again_as_5() {
    real_time_thread();
    let srv = server(PANDA, RobotModel::Panda);
    let robot = Robot::new(&test_address(PANDA).to_string(), RealtimeConfig::Ignore).expect("franka-rs connects");
    assert_eq!((robot.fci_version(), robot.server_version()), (FciVersion::V5, 5));
    let s = robot.read_once().expect("a state in doubles");
    assert!((s.q_d[3] - franka_facts::limits::Q_HOME_RAD[3]).abs() < 1e-12, "{}", s.q_d[3]);
    // protocol 5 has no GetRobotModel
    assert!(robot.robot_model().is_err());
    move_joint_4(&robot, -0.1, 1.0).expect("a protocol 5 motion runs to its end");
    drop(robot);
    let st = srv.stop();
    assert_eq!(st.connections, 2, "the first, as 10, refused: {st:?}");
    assert_eq!(st.version_refusals, 1);
    assert_eq!((st.motions_started, st.motions_finished), (1, 1));
}

#[test]
fn a_reflex_of_the_simulated_fr3_reaches_franka_rs_by_name_and_is_recovered_from() {
    real_time_thread();
    let srv = server(REFLEX, RobotModel::Fr3);
    let robot = Robot::new(&test_address(REFLEX).to_string(), RealtimeConfig::Ignore).expect("franka-rs connects");
    // a push of 30 Nm on joint 2 (above the 20 Nm collision threshold) 500 cycles into the motion
    let faults = srv.injector();
    let push = |cycle| {
        if cycle == 500 {
            faults.inject(LinkFault::Push { joint: 1, torque_nm: 30.0, cycles: 50 });
        }
    };
    let e = move_joint_4_with(&robot, 0.2, 3.0, push).expect_err("the push stops the motion");
    // the Move's final status (ReflexAborted, 8 on protocol 10) and the reflex in the state's
    // float-layout error flags, as franka-rs reads them
    let msg = e.to_string();
    assert!(msg.contains("reflex") && msg.contains("joint_reflex"), "{msg}");
    let s = robot.read_once().expect("a state");
    assert_eq!(s.robot_mode, fr3_client::RobotMode::Reflex);
    assert!(s.last_motion_errors.get("joint_reflex"), "{}", s.last_motion_errors);
    robot.automatic_error_recovery().expect("recovery (protocol 10's status numbering)");
    assert_eq!(robot.read_once().expect("a state").robot_mode, fr3_client::RobotMode::Idle);
    drop(robot);
    let st = srv.stop();
    assert_eq!(st.last_reflex, Some(Reflex::JointReflex));
    assert_eq!(st.motions_aborted, 1);
}
