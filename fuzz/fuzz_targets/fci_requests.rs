//! The simulated arm's FCI server on what a client sends it: the TCP byte stream cut into
//! requests (`next_request`) and handled one by one against a simulated Panda, as the server does;
//! the server's own TCP path on the same bytes (`serve_request_bytes`: its framing, its requests
//! and what it reads of them itself, its replies on a real loopback connection); and the UDP
//! command datagram (`RobotCommand::parse`), each on both protocols. Nothing may panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use sim_backend::fci::requests::{handle, next_request, Effect, Framed, Robot, RobotSettings};
use franka_facts::fci_wire::{Protocol, RobotCommand};
use franka_facts::model::RobotModel;
use sim_backend::world::{SimConfig, SimPanda};

fuzz_target!(|data: &[u8]| {
    for p in Protocol::ALL {
        let _ = RobotCommand::parse(data, p);
    }
    let _ = sim_backend::fci::server::serve_request_bytes(data);
    // the same stream against a Panda (protocol 5) and an FR3 (protocol 10)
    for model in RobotModel::ALL {
        let mut arm = SimPanda::new(SimConfig { model, ..SimConfig::default() });
        let (mut motion, mut settings, mut connected) = (None, RobotSettings::default(), false);
        let mut inbox = data.to_vec();
        loop {
            let (h, msg) = match next_request(&mut inbox) {
                Framed::Request(h, m) => (h, m),
                Framed::Incomplete | Framed::Bad => break,
            };
            let mut robot = Robot {
                arm: &mut arm,
                motion: &mut motion,
                settings: &mut settings,
                protocol: model.protocol(),
                connected: &mut connected,
            };
            if handle(&mut robot, &h, &msg).effect == Effect::Close {
                break;
            }
        }
    }
});
