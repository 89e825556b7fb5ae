//! The session file (TOML) as every process reads it: the whole file, then each process's own
//! sections validated (rt-core, the bridge device, the bridge twin, the agent unless it loads its
//! learned actor). Files the session names (key, model, trajectory) are not opened here: their
//! contents have targets of their own, so a file naming one is only parsed and validated up to
//! that point. Nothing may panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use rt_core::config::FileConfig;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(c) = FileConfig::parse(text, Path::new("fuzz.toml")) else { return };
    let names_files = c.session.trajectory.is_some() || c.twin.model.is_some() || c.agent.model.is_some();
    let _ = bridge::config::device(&c, None);
    let _ = bridge::config::duration("duration", c.session.duration.as_deref());
    if !names_files {
        let _ = rt_core::config::Settings::from_file_config(&c);
        let _ = bridge::config::twin(&c, None);
        // the agent's settings, unless they load the learned actor (its file has a target)
        if c.agent.policy.as_deref().is_some_and(|p| p != "kc-td3") {
            let _ = agent::live::AgentSettings::from_file_config(&c);
        }
    }
});
