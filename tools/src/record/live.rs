//! The recording, live: every message the recorder writes also goes out on Foxglove's WebSocket
//! protocol (the `foxglove` SDK's server), on the same topics with the same schemas and bytes, so
//! the Foxglove app shows a running session as it shows its recording afterwards. The robot
//! description, written once into a file, is sent again to each client that subscribes to it.

use super::topics::Topic;
use foxglove::websocket::{ChannelView, Client, ServerListener};
use foxglove::{ChannelBuilder, Context, PartialMetadata, RawChannel, Schema, WebSocketServer, WebSocketServerHandle};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// The live server and one channel per topic.
pub struct FoxgloveLive {
    /// The server and the channels hold only weak references to their context: it lives here.
    _ctx: Arc<Context>,
    server: Option<WebSocketServerHandle>,
    channels: HashMap<Topic, Arc<RawChannel>>,
    port: u16,
}

impl core::fmt::Debug for FoxgloveLive {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("FoxgloveLive").field("port", &self.port).finish()
    }
}

/// Sends the robot description to whoever subscribes to it.
struct Latch {
    description: Mutex<Option<(Arc<RawChannel>, Vec<u8>)>>,
}

impl ServerListener for Latch {
    fn on_subscribe(&self, _client: Client, channel: ChannelView) {
        let held = self.description.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some((c, data)) = held.as_ref() {
            if c.id() == channel.id() {
                c.log(data);
            }
        }
    }
}

impl FoxgloveLive {
    /// Starts the server on `addr` (host:port) and advertises every topic of a recording;
    /// `description` is the robot description message, latched.
    pub fn start(addr: &str, description: &[u8]) -> anyhow::Result<Self> {
        let (host, port) = addr
            .rsplit_once(':')
            .and_then(|(h, p)| Some((h.trim_start_matches('[').trim_end_matches(']'), p.parse::<u16>().ok()?)))
            .ok_or_else(|| anyhow::anyhow!("--foxglove wants host:port, got {addr:?}"))?;
        let ctx = Context::new();
        let mut channels = HashMap::new();
        for t in Topic::ALL {
            let c = ChannelBuilder::new(t.name())
                .message_encoding("json")
                .schema(Schema::new(t.schema_name(), "jsonschema", t.schema().to_string().into_bytes()))
                .context(&ctx)
                .build_raw()
                .map_err(|e| anyhow::anyhow!("cannot advertise {} to Foxglove: {e}", t.name()))?;
            channels.insert(t, c);
        }
        let latch = Arc::new(Latch {
            description: Mutex::new(Some((channels[&Topic::RobotDescription].clone(), description.to_vec()))),
        });
        let server = WebSocketServer::new()
            .name("twinsync")
            .context(&ctx)
            .bind(host, port)
            .listener(latch)
            .start_blocking()
            .map_err(|e| anyhow::anyhow!("cannot serve Foxglove live on {addr}: {e}"))?;
        let port = server.port();
        Ok(Self { _ctx: ctx, server: Some(server), channels, port })
    }

    /// The port it listens on.
    pub fn port(&self) -> u16 {
        self.port
    }

    /// One message of `topic` at `log_ns` (wall clock, ns); dropped for clients that are behind.
    pub fn log(&self, topic: Topic, log_ns: u64, data: &[u8]) {
        if let Some(c) = self.channels.get(&topic) {
            c.log_with_meta(data, PartialMetadata { log_time: Some(log_ns) });
        }
    }
}

impl Drop for FoxgloveLive {
    fn drop(&mut self) {
        if let Some(s) = self.server.take() {
            // the handle of the shutdown is not waited for: the process is ending
            drop(s.stop());
        }
    }
}
