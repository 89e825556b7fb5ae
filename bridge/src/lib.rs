//! twinsync's UDP bridge between the device host and the twin host.
//!
//! - [`wire`]: the protocol (clear header, sealed bodies, at most 1200 bytes a datagram);
//!   [`crypto`]: the authenticated encryption and key derivation; [`replay`]: the replay window;
//!   [`keyfile`]: the pre-shared key file; [`drops`]: why datagrams were dropped;
//! - [`device`]: the device endpoint (frames and plans in over iceoryx2, samples out, reports back
//!   to the agent); [`probe`]: the path probe (clock offset, delay, loss, D_max, N_min);
//! - [`twin`]: the twin endpoint (many sessions on one socket, rebuild and predict with the
//!   co-design core, receive reports back); [`viewer`]: the pose stream to local viewers;
//!   [`web`]: the twin's page (three.js over a WebSocket) served on the twin's host.
#![warn(missing_docs)]

pub mod config;
pub mod crypto;
pub mod device;
pub mod drops;
pub mod keyfile;
pub mod operator;
pub mod probe;
pub mod replay;
pub mod twin;
pub mod viewer;
pub mod web;
pub mod wire;
