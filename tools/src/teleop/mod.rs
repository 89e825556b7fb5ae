//! Teleoperation: `twinsync operator` sends an end-effector path (the synthetic star, or a
//! recorded one) as the operator pose stream (`bridge::operator`); `twinsync teleop` is the whole
//! system of the demo with that stream, not the star, as rt-core's targets. The stream is taken
//! here, outside the real-time core ([`input::TeleopInput`]: handshake, freshness, one owner),
//! and handed on as `TeleopTarget`s over iceoryx2 stamped with the sender's time on rt-core's
//! clock; rt-core's envelope and watchdog judge them again. When the stream stops the arm holds
//! and the status line says so; a stream refused because another owns the arm is an alarm.

pub mod input;
pub mod operator;

pub use input::{spawn_input, InputSummary, TeleopInput};
pub use operator::{send, OperatorOptions, OperatorSummary};

/// A stream with nothing for this long is called stopped (rt-core's watchdog holds the arm
/// after its own `max-target-age-ms`).
pub const STOPPED_AFTER: std::time::Duration = std::time::Duration::from_millis(100);

/// Reads the receiver's settings from the session file's `[operator]` section (defaults where
/// it is silent).
pub fn receiver_settings(
    s: &rt_core::session_config::OperatorSection,
) -> anyhow::Result<bridge::operator::ReceiverSettings> {
    let d = bridge::operator::ReceiverSettings::default();
    let ms = |v: Option<f64>, key: &str, default_ns: u64, range: core::ops::RangeInclusive<f64>| match v {
        None => Ok(default_ns),
        Some(v) if v.is_finite() && range.contains(&v) => Ok((v * 1e6) as u64),
        Some(v) => anyhow::bail!("operator.{key}: must be within {range:?} ms, got {v}"),
    };
    let max_age_ns = ms(s.max_age_ms, "max-age-ms", d.max_age_ns, 1.0..=1000.0)?;
    Ok(bridge::operator::ReceiverSettings {
        max_age_ns,
        owner_timeout_ns: ms(s.owner_timeout_ms, "owner-timeout-ms", d.owner_timeout_ns, 10.0..=60_000.0)?,
        // a handshake or a clock probe slower than two ages would leave every pose stale anyway
        max_rtt_ns: 2 * max_age_ns,
        ..d
    })
}
