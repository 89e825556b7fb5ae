//! The bridge binary's refusals: a key file others can read, no key file, a bad setting.

use std::os::unix::fs::PermissionsExt;
use std::process::Command;

fn bridge(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_bridge")).args(args).output().expect("bridge runs")
}

/// A folder for one test, removed when dropped.
fn tmp(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new().prefix(&format!("twinsync-bridge-cli-{name}-")).tempdir().expect("dir")
}

#[test]
fn a_key_file_others_can_read_is_refused_with_the_fix() {
    let d = tmp("open");
    let key = d.path().join("key");
    let out = bridge(&["keygen", "--out", key.to_str().expect("utf8")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let secret = std::fs::read_to_string(&key).expect("key");
    std::fs::set_permissions(&key, std::fs::Permissions::from_mode(0o644)).expect("chmod");
    for endpoint in [&["twin", "--listen", "127.0.0.1:0"][..], &["device", "--twin", "127.0.0.1:9"][..]] {
        let mut args = endpoint.to_vec();
        args.extend(["--key-file", key.to_str().expect("utf8"), "--duration", "1s"]);
        let out = bridge(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(err.contains("open to others") && err.contains("chmod 600"), "{err}");
        // the key never shows up in what the bridge prints
        assert!(!err.contains(secret.trim()) && !String::from_utf8_lossy(&out.stdout).contains(secret.trim()));
    }
}

#[test]
fn no_key_file_and_a_bad_setting_are_clear_errors() {
    let out = bridge(&["twin", "--listen", "127.0.0.1:0", "--duration", "1s"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(err.contains("link.key-file") && err.contains("bridge keygen"), "{err}");
    let d = tmp("bad");
    let cfg = d.path().join("s.toml");
    std::fs::write(&cfg, "[link]\nfeedback = \"telepathy\"\n").expect("write");
    let out = bridge(&["device", "--config", cfg.to_str().expect("utf8")]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("link.feedback") && err.contains("telepathy"), "{err}");
    std::fs::write(&cfg, "[twin]\nlisten = \"127.0.0.1:0\"\nlisen = 3\n").expect("write");
    let out = bridge(&["twin", "--config", cfg.to_str().expect("utf8")]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("lisen") && err.contains("line 3"), "{err}");
}
