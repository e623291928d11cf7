//! Results that can be trusted under bad input and faults: a failure that is not the
//! agent's is an error (exit 2) and no score; nothing already written is lost.

use crate::util::root;
use std::path::Path;
use std::process::{Command, Output};

fn tat_sumo(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tat-sumo"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

/// town05 with one traffic light's phase a character short: our parser reads it,
/// SUMO refuses it ("... has a different length than ...").
fn net_sumo_refuses(dir: &Path) -> std::path::PathBuf {
    let net = std::fs::read_to_string(root().join("sumo-nets/town05.net.xml")).unwrap();
    let bad = net.replacen(
        "<phase duration=\"37\" state=\"gGGgrrrrgGGgrrrrrGrG\"/>",
        "<phase duration=\"37\" state=\"gGGgrrrrgGGgrrrrrGr\"/>",
        1,
    );
    assert_ne!(bad, net, "the fixture's phase is in town05");
    let path = dir.join("town05-bad-tls.net.xml");
    std::fs::write(&path, bad).unwrap();
    path
}

/// A net SUMO refuses is the environment's failure: `eval` and `run` exit 2 with
/// SUMO's own words, and nothing is recorded (before: exit 0, every route
/// "Failed - Simulation crashed" with DS 0, kept by `--resume` for good).
#[test]
fn a_net_sumo_refuses_is_an_error_not_a_score() {
    let dir = tempfile::tempdir().unwrap();
    let net = net_sumo_refuses(dir.path());
    let routes = root().join("routes/town05_short.xml");
    let out = dir.path().join("out");
    let o = tat_sumo(
        &[
            "eval",
            "--routes",
            routes.to_str().unwrap(),
            "--net",
            net.to_str().unwrap(),
            "--agent",
            "expert",
            "--route",
            "0",
            "--route",
            "1",
            "--out",
            out.to_str().unwrap(),
        ],
        dir.path(),
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("SUMO could not start"), "{err}");
    assert!(
        err.contains("A1"),
        "SUMO's own message names the light: {err}"
    );
    assert!(
        !out.join("results.json").exists(),
        "nothing may be recorded for routes not driven"
    );
    let o = tat_sumo(
        &[
            "run",
            "--net",
            net.to_str().unwrap(),
            "--routes",
            routes.to_str().unwrap(),
            "--agent",
            "expert",
            "--out",
            out.to_str().unwrap(),
        ],
        dir.path(),
    );
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!out.join("results.json").exists());
}
