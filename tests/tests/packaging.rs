//! What a build links. libfranka-rs is EUPL-1.2: it is opt-in everywhere, so
//! `cargo build --release --workspace` (feature unification over every member) must not reach it.
//! Asked of cargo's own resolver, for the whole workspace and for each shipped binary's package;
//! and a Franka-only rt-core links no simulator.

use std::process::Command;

fn workspace_root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The packages `cargo tree` resolves for the workspace with `args`, one name per line.
fn resolved(args: &[&str]) -> String {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .current_dir(workspace_root())
        .args(["tree", "--locked", "--offline", "--prefix", "none", "--format", "{p}"])
        .args(["-e", "normal,build"])
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run cargo tree: {e}"));
    assert!(out.status.success(), "cargo tree {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn links_libfranka(tree: &str) -> bool {
    tree.lines().any(|l| l.starts_with("libfranka-rs "))
}

#[test]
fn a_default_workspace_build_does_not_link_libfranka() {
    let tree = resolved(&["--workspace"]);
    assert!(tree.lines().any(|l| l.starts_with("rt-core ")), "cargo tree listed no rt-core:\n{tree}");
    assert!(!links_libfranka(&tree), "a default workspace build links libfranka-rs");
    for package in ["rt-core", "agent", "bridge", "tools", "system-tests"] {
        assert!(!links_libfranka(&resolved(&["-p", package])), "{package} links libfranka-rs by default");
    }
}

#[test]
fn the_franka_feature_is_what_brings_it_in() {
    // the check above can see libfranka-rs: asking for it is enough to make it appear
    assert!(links_libfranka(&resolved(&["--workspace", "--features", "rt-core/franka"])));
    assert!(links_libfranka(&resolved(&["-p", "tools", "--features", "tools/franka"])));
}

#[test]
fn the_twin_side_links_no_training_stack() {
    let tree = resolved(&["-p", "bridge"]);
    assert!(tree.lines().any(|l| l.starts_with("tract-onnx ")), "bridge runs the predictor with tract");
    assert!(!tree.lines().any(|l| l.starts_with("candle-")), "bridge links candle:\n{tree}");
}

#[test]
fn a_franka_only_rt_core_links_no_simulator() {
    let tree = resolved(&["-p", "rt-core", "--no-default-features", "--features", "rt-core/franka"]);
    assert!(links_libfranka(&tree), "the Franka-only build has no libfranka-rs:\n{tree}");
    assert!(tree.lines().any(|l| l.starts_with("motion ")), "the Franka-only build has no motion sources:\n{tree}");
    assert!(!tree.lines().any(|l| l.starts_with("sim-backend ")), "the Franka-only build links the simulator:\n{tree}");
    // the check can see the simulator: the default build has it
    assert!(resolved(&["-p", "rt-core"]).lines().any(|l| l.starts_with("sim-backend ")));
}
