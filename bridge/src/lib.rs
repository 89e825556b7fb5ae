//! twinsync's UDP bridge between the device host and the twin host.
//!
//! - [`wire`]: the protocol (clear header, sealed bodies, at most 1200 bytes a datagram);
//!   [`crypto`]: the authenticated encryption and key derivation; [`replay`]: the replay window;
//!   [`keyfile`]: the pre-shared key file; [`drops`]: why datagrams were dropped; [`cookie`]:
//!   the stateless challenges both handshakes open with;
//! - [`operator`]: the operator pose stream (handshake, freshness, one owner) for teleoperation;
//! - [`device`]: the device endpoint (frames and plans in over iceoryx2, samples out, reports back
//!   to the agent); [`probe`]: the path probe (clock offset, delay, loss, D_max, N_min);
//! - [`twin`]: the twin endpoint (many sessions on one socket, rebuild and predict with the
//!   co-design core, receive reports back); [`viewer`]: the pose stream to local viewers;
//!   [`web`]: the twin's page (three.js over a WebSocket) served on the twin's host.
#![warn(missing_docs)]

pub mod config;
pub mod cookie;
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

/// The fuzzers' seeds in `fuzz/seeds/` (tests): `TWINSYNC_WRITE_FUZZ_SEEDS=1` writes them, and
/// without it the committed seed must still be the message it stands for.
#[cfg(test)]
pub(crate) mod fuzz_seeds {
    /// Writes or checks the seed `name` (`target/file`).
    pub(crate) fn check(name: &str, bytes: &[u8]) {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/seeds").join(name);
        if std::env::var_os("TWINSYNC_WRITE_FUZZ_SEEDS").is_some() {
            std::fs::create_dir_all(path.parent().expect("a folder")).expect("seed folder");
            std::fs::write(&path, bytes).expect("write a seed");
        }
        let committed =
            std::fs::read(&path).unwrap_or_else(|e| panic!("seed {name}: {e} (TWINSYNC_WRITE_FUZZ_SEEDS=1 writes it)"));
        assert_eq!(committed, bytes, "seed {name} is not the message it stands for");
    }
}
