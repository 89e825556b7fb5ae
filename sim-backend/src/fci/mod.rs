//! The arm's network interface (FCI), served by the simulated arm so that FCI clients can be run
//! and tested without the arm: protocol 5 as a Panda (system 4.2.1 and later; libfranka-rs 0.9's
//! protocol) and protocol 10 as an FR3 (system 5.9 and later), by the model of its
//! [`crate::world::SimConfig`]. Written from the protocol's message definitions:
//!
//! - `franka_facts::fci_wire`: the byte layout of requests, responses, states and commands;
//! - [`requests`]: what the robot does with each TCP request;
//! - [`server`]: the 1 kHz cycle on loopback, with faults injected on demand.
//!
//! # Examples
//! A Panda on 127.0.0.9 that refuses a client speaking another version:
//! ```
//! use sim_backend::fci::server::{FciServer, FciServerConfig};
//! use franka_facts::fci_wire as wire;
//! use std::io::{Read, Write};
//! let server = FciServer::start(FciServerConfig { address: [127, 0, 0, 9].into(), ..FciServerConfig::default() })?;
//! let mut tcp = std::net::TcpStream::connect(server.address())?;
//! let mut connect = Vec::new();
//! for v in [wire::CommandKind::Connect as u32, 0, 16] { connect.extend_from_slice(&v.to_le_bytes()); }
//! connect.extend_from_slice(&4u16.to_le_bytes()); // version 4
//! connect.extend_from_slice(&40000u16.to_le_bytes()); // the client's UDP port
//! tcp.write_all(&connect)?;
//! let mut response = [0u8; 15];
//! tcp.read_exact(&mut response)?;
//! assert_eq!(response[12], wire::connect_status::INCOMPATIBLE_LIBRARY_VERSION);
//! assert_eq!(u16::from_le_bytes([response[13], response[14]]), 5);
//! # Ok::<(), std::io::Error>(())
//! ```

pub mod requests;
pub mod server;
