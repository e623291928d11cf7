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

fn eval_route(out: &Path, route: &str, agent: &str, extra: &[&str]) -> Output {
    let routes = root().join("routes/town05_short.xml");
    let mut args = vec![
        "eval",
        "--routes",
        routes.to_str().unwrap(),
        "--agent",
        agent,
        "--no-traffic",
        "--events-per-km",
        "0",
        "--route",
        route,
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    tat_sumo(&args, &root())
}

fn records(dir: &Path) -> usize {
    tat_sumo::score::Results::read(&dir.join("results.json"))
        .unwrap()
        .records
        .len()
}

/// A results folder knows what made it: `eval` into a folder with results needs
/// `--resume` (same inputs only) or `--force`; `merge` refuses parts of different
/// runs and overlapping parts. Before: `--resume` mixed records of another agent or
/// seed in, `eval` replaced results without a word, and `merge` let one part's
/// record overwrite another's.
#[test]
fn results_of_different_runs_are_never_mixed_or_overwritten() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b, c, m) = (
        dir.path().join("a"),
        dir.path().join("b"),
        dir.path().join("c"),
        dir.path().join("m"),
    );
    let ok = |o: Output| {
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    let refused = |o: Output, want: &str| {
        let err = String::from_utf8_lossy(&o.stderr).to_string();
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains(want), "expected {want:?} in: {err}");
    };
    ok(eval_route(&a, "0", "expert", &[]));
    assert!(a.join("provenance.json").is_file());
    let before = std::fs::read(a.join("results.json")).unwrap();

    refused(eval_route(&a, "0", "expert", &[]), "pass --resume");
    // A folder another process is writing is refused before anything is driven.
    {
        let _held = tat_sumo::dir_lock::DirLock::acquire(&a).unwrap();
        refused(
            eval_route(&a, "0", "expert", &["--resume"]),
            "another tat-sumo process is writing this folder",
        );
    }
    refused(
        eval_route(&a, "0", "expert", &["--resume", "--seed", "5"]),
        "seed: 0 there, 5 here",
    );
    refused(
        eval_route(&a, "0", "gru", &["--resume"]),
        "agent: expert there, gru here",
    );
    assert_eq!(
        std::fs::read(a.join("results.json")).unwrap(),
        before,
        "untouched"
    );

    ok(eval_route(&b, "1", "expert", &[]));
    ok(eval_route(&c, "2", "expert", &["--seed", "3"]));
    let merge = |parts: &[&Path], extra: &[&str]| {
        let mut args: Vec<String> = vec!["merge".into()];
        args.extend(parts.iter().map(|p| p.display().to_string()));
        args.extend(["--out".to_string(), m.display().to_string()]);
        args.extend(extra.iter().map(|s| s.to_string()));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        tat_sumo(&args, &root())
    };
    refused(merge(&[&a, &c], &[]), "seed: 3 there, 0 here");
    refused(merge(&[&a, &a], &[]), "has a record in both");
    ok(merge(&[&a, &b], &[]));
    assert_eq!(records(&m), 2);
    refused(merge(&[&a, &b], &[]), "--force");
    ok(merge(&[&a, &b], &["--force"]));

    ok(eval_route(&a, "0", "expert", &["--force", "--seed", "5"]));
    let p = tat_sumo::eval::provenance::Provenance::read(&a)
        .unwrap()
        .unwrap();
    assert_eq!(p.seed, 5);
    assert_eq!(p.agent, "expert");
    assert_eq!(records(&a), 1);
}

/// Values that used to be taken silently (`--jobs 0` ran one job, a GIF of height 0,
/// NaN events per km, `--every 0`) are refused by the parser, naming the flag.
#[test]
fn nonsense_flag_values_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let (routes, out) = (
        root().join("routes/town05_short.xml").display().to_string(),
        out.display().to_string(),
    );
    for (args, flag) in [
        (
            vec!["eval", "--routes", &routes, "--out", &out, "--jobs", "0"],
            "--jobs",
        ),
        (vec!["regress", "tests/scenarios", "--jobs", "0"], "--jobs"),
        (
            vec!["collect", "--routes", &routes, "--out", &out, "--jobs", "0"],
            "--jobs",
        ),
        (
            vec!["run", "--record", &out, "--record-gif-height", "0"],
            "--record-gif-height",
        ),
        (
            vec!["run", "--record", &out, "--record-every", "0"],
            "--record-every",
        ),
        (
            vec![
                "eval",
                "--routes",
                &routes,
                "--out",
                &out,
                "--events-per-km",
                "nan",
            ],
            "--events-per-km",
        ),
        (
            vec!["routes", "events", "--routes", &routes, "--per-km", "nan"],
            "--per-km",
        ),
        (
            vec!["routes", "events", "--routes", &routes, "--per-km=-1"],
            "--per-km",
        ),
        (vec!["dataset", "verify", &out, "--every", "0"], "--every"),
    ] {
        let o = tat_sumo(&args, &root());
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(flag) && err.contains("invalid value"),
            "{args:?}: {err}"
        );
    }
    assert!(!dir.path().join("o").exists(), "nothing ran");
}

/// A model whose rig.json renders other sizes than its config.json takes is refused
/// when it loads (before: it loaded, failed every tick with a warning, and the route
/// was scored "blocked", DS 0).
#[test]
fn a_model_whose_rig_does_not_match_its_config_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("model");
    std::fs::create_dir(&model).unwrap();
    for f in ["config.json", "model.safetensors"] {
        std::fs::copy(root().join("models/tat-ct").join(f), model.join(f)).unwrap();
    }
    let rig = std::fs::read_to_string(root().join("models/tat-ct/rig.json")).unwrap();
    let mut rig: serde_json::Value = serde_json::from_str(&rig).unwrap();
    rig["camera"]["width"] = 256.into();
    std::fs::write(model.join("rig.json"), rig.to_string()).unwrap();
    let out = dir.path().join("out");
    let o = tat_sumo(
        &[
            "run",
            "--agent",
            "tat-ct",
            "--model",
            model.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        &root(),
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains(
            "rig.json: a 256×128 camera, but the model's config.json expects 128×128 images"
        ),
        "{err}"
    );
    assert!(!out.join("results.json").exists());
}

const SCENARIO: &str = "name = \"NAME\"\nnet = \"town05\"\n[route]\nfile = \"routes/town05_short.xml\"\nid = \"0\"\n[expect]\nstatus = \"Completed\"\n";

/// Every scenario of a folder is read, its route found and its events placed before
/// any is driven: one with a missing route file, or an event that cannot be placed,
/// is an error naming it, at once (before: the others were driven first and their
/// results and the JUnit file thrown away, or the event never ran and the scenario
/// passed).
#[test]
fn regress_checks_every_scenario_before_driving_any() {
    let dir = tempfile::tempdir().unwrap();
    let suite = dir.path().join("suite");
    std::fs::create_dir(&suite).unwrap();
    std::fs::write(suite.join("a_good.toml"), SCENARIO.replace("NAME", "good")).unwrap();
    std::fs::write(
        suite.join("b_gone.toml"),
        SCENARIO
            .replace("NAME", "gone")
            .replace("town05_short.xml", "town55_short.xml"),
    )
    .unwrap();
    let junit = dir.path().join("junit.xml");
    let o = tat_sumo(
        &[
            "regress",
            suite.to_str().unwrap(),
            "--agent",
            "expert",
            "--junit",
            junit.to_str().unwrap(),
        ],
        &root(),
    );
    assert!(!junit.exists());
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("b_gone.toml: [route] file") && err.contains("town55_short.xml"),
        "{err}"
    );
    assert!(
        String::from_utf8_lossy(&o.stdout).is_empty(),
        "nothing was driven"
    );

    // Route 0 of town05 short is about 160 m: an event at 5 km cannot be placed, and
    // that too is found before anything is driven.
    let far = dir.path().join("far.toml");
    std::fs::write(
        &far,
        SCENARIO.replace("NAME", "far")
            + "[[event]]\nkind = \"pedestrian_crossing\"\nat_m = 5000\n",
    )
    .unwrap();
    let o = tat_sumo(
        &["regress", far.to_str().unwrap(), "--agent", "expert"],
        &root(),
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("far.toml: [[event]]: ") && err.contains("past the route's end"),
        "{err}"
    );
    assert!(
        String::from_utf8_lossy(&o.stdout).is_empty(),
        "nothing was driven"
    );
}

/// No SUMO to be found is the user's problem to fix, not a score: exit 2 with the
/// set-up hint, nothing recorded (before: exit 0 and every route "Failed -
/// Simulation crashed").
#[test]
fn no_sumo_is_an_error_not_a_score() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_tat-sumo"))
        .args(["eval", "--agent", "expert", "--route", "0", "--routes"])
        .arg(root().join("routes/town05_short.xml"))
        .arg("--net")
        .arg(root().join("sumo-nets/town05.net.xml"))
        .arg("--out")
        .arg(&out)
        // A project root without .venv, no SUMO_HOME, a PATH without sumo.
        .env("TAT_SUMO_ROOT", dir.path())
        .env_remove("SUMO_HOME")
        .env("PATH", "/usr/bin:/bin")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("no SUMO >= 1.28.0 found") && err.contains("scripts/setup.sh"),
        "{err}"
    );
    assert!(!out.join("results.json").exists());
}

/// SIGTERM (what a scheduler sends) mid-batch: the routes finished so far stay in
/// results.json, nothing half-written is left, and no SUMO outlives tat-sumo.
#[test]
fn a_terminated_batch_keeps_what_it_wrote() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_tat-sumo"))
        .args(["eval", "--agent", "expert", "--no-traffic", "--routes"])
        .arg(root().join("routes/town05_short.xml"))
        .arg("--out")
        .arg(&out)
        .current_dir(root())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let results = out.join("results.json");
    let mut waited = 0;
    while !results.exists() && waited < 1200 {
        std::thread::sleep(std::time::Duration::from_millis(50));
        waited += 1;
    }
    assert!(results.exists(), "no route finished in 60 s");
    // SAFETY: a signal to our own child.
    unsafe {
        libc::kill(child.id() as i32, libc::SIGTERM);
    }
    let _ = child.wait();
    let kept = tat_sumo::score::Results::read(&results).unwrap();
    assert!(
        !kept.records.is_empty() && kept.records.len() < 32,
        "{}",
        kept.records.len()
    );
    assert!(out.join("provenance.json").is_file());
    // Resuming drives only what is missing, to the end.
    let o = tat_sumo(
        &[
            "eval",
            "--agent",
            "expert",
            "--no-traffic",
            "--routes",
            "routes/town05_short.xml",
            "--route",
            "0",
            "--route",
            "1",
            "--resume",
            "--out",
            out.to_str().unwrap(),
        ],
        &root(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}
