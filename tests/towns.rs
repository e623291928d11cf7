//! The shipped towns: they rebuild byte for byte from their sources, and they are
//! plausible for their character (checked by `tests/python/town_check.py` with sumolib,
//! independently of tat-sumo's own net parser), load in `sumo`, and let pedestrians walk.
//!
//! After changing the sources (`sumo-nets/gen_towns.py`, `sumo-nets/<town>/`), refresh the
//! committed nets with `TAT_SUMO_UPDATE_NETS=1 cargo test --test integration towns::` and
//! commit them (or use `tat-sumo net build`).

use std::path::{Path, PathBuf};
use std::process::Command;

use tat_sumo::net::build::{self, BuildError, TOWNS};
use tat_sumo::provision::{project_root, venv_python, SumoInstall};

fn sumo() -> SumoInstall {
    SumoInstall::find().expect("SUMO >= 1.28 (run scripts/setup.sh)")
}

fn root() -> PathBuf {
    project_root()
}

/// First line where two texts differ, for a readable failure.
fn first_difference(a: &str, b: &str) -> String {
    for (i, (la, lb)) in a.lines().zip(b.lines()).enumerate() {
        if la != lb {
            return format!("line {}:\n  committed: {la}\n  rebuilt:   {lb}", i + 1);
        }
    }
    format!(
        "one is a prefix of the other ({} vs {} lines)",
        a.lines().count(),
        b.lines().count()
    )
}

#[test]
fn every_town_rebuilds_byte_identical_to_the_committed_net() {
    let sumo = sumo();
    let root = root();
    if std::env::var_os("TAT_SUMO_UPDATE_NETS").is_some() {
        for r in build::build_all(&root, &sumo).expect("build") {
            eprintln!(
                "{}: {} bytes, changed: {}, {} warnings",
                r.town,
                r.bytes,
                r.changed,
                r.warnings.len()
            );
        }
    }
    let tmp = tempfile::tempdir().unwrap();
    let mut stale = Vec::new();
    for town in TOWNS {
        let report = build::build_town_into(&root, town, &sumo, tmp.path()).expect("build");
        assert_eq!(
            report.output,
            tmp.path()
                .canonicalize()
                .unwrap()
                .join(format!("{town}.net.xml"))
        );
        let rebuilt = std::fs::read(&report.output).unwrap();
        assert_eq!(rebuilt.len() as u64, report.bytes);
        assert!(
            report.bytes < 5_000_000,
            "{town}: {} bytes is too big",
            report.bytes
        );
        let committed_path = build::committed_net(&root, town);
        let committed = std::fs::read(&committed_path).unwrap_or_default();
        if committed != rebuilt {
            stale.push(format!(
                "{town}: {} is not what its sources build ({}); SUMO {:?}",
                committed_path.display(),
                first_difference(
                    &String::from_utf8_lossy(&committed),
                    &String::from_utf8_lossy(&rebuilt)
                ),
                sumo.version
            ));
        }
        // building again gives the same bytes (no date, no path in the output)
        let again = build::build_town_into(&root, town, &sumo, tmp.path()).unwrap();
        assert!(
            !again.changed,
            "{town}: a second build differs from the first"
        );
    }
    // only temporary files of ours would be left behind on failure: none may remain
    let leftovers: Vec<_> = std::fs::read_dir(tmp.path())
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    assert!(
        stale.is_empty(),
        "committed nets are stale (rebuild: TAT_SUMO_UPDATE_NETS=1 cargo test --test integration towns::):\n{}",
        stale.join("\n")
    );
}

#[test]
fn unknown_town_and_missing_sources_are_named_errors() {
    let sumo = sumo();
    let err =
        build::build_town_into(&root(), "town08", &sumo, Path::new("/nonexistent")).unwrap_err();
    assert!(matches!(err, BuildError::UnknownTown { .. }));
    assert!(
        err.to_string().contains("town08") && err.to_string().contains("town05"),
        "{err}"
    );

    let empty = tempfile::tempdir().unwrap();
    let err = build::build_town_into(empty.path(), "town01", &sumo, empty.path()).unwrap_err();
    assert!(matches!(err, BuildError::MissingSources { .. }), "{err}");
    assert!(err.to_string().starts_with("town01: "), "{err}");
}

#[test]
fn a_failing_netconvert_is_reported_with_its_stderr() {
    let sumo = sumo();
    let fake = tempfile::tempdir().unwrap();
    let dir = fake.path().join("sumo-nets/town02");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("town02.netccfg"),
        "<configuration><input><node-files value=\"missing.nod.xml\"/></input></configuration>\n",
    )
    .unwrap();
    let out = fake.path().join("out");
    let err = build::build_town_into(fake.path(), "town02", &sumo, &out).unwrap_err();
    match &err {
        BuildError::ToolFailed {
            town,
            tool,
            status,
            stderr_tail,
        } => {
            assert_eq!((town.as_str(), tool.as_str()), ("town02", "netconvert"));
            assert!(!status.success());
            assert!(stderr_tail.contains("missing.nod.xml"), "{stderr_tail}");
        }
        other => panic!("expected ToolFailed, got {other}"),
    }
    assert!(!out.join("town02.net.xml").exists());
    assert_eq!(
        std::fs::read_dir(&out).unwrap().count(),
        0,
        "temporary files left"
    );
}

#[test]
fn committed_towns_are_plausible_load_in_sumo_and_pedestrians_walk() {
    let sumo = sumo();
    let root = root();
    let nets: Vec<PathBuf> = TOWNS
        .iter()
        .map(|t| build::committed_net(&root, t))
        .collect();
    // sumolib: the project's venv, else SUMO's own tools folder with any python3
    let mut cmd = match venv_python() {
        Some(py) => Command::new(py),
        None => {
            let mut c = Command::new("python3");
            if let Some(home) = &sumo.home {
                c.env("PYTHONPATH", home.join("tools"));
            }
            c
        }
    };
    if let Some(home) = &sumo.home {
        cmd.env("SUMO_HOME", home);
    }
    let out = cmd
        .arg(root.join("tests/python/town_check.py"))
        .arg("--sumo")
        .arg(sumo.binary("sumo"))
        .args(&nets)
        .output()
        .expect("python3 with sumolib");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "town_check.py failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for town in TOWNS {
        assert!(
            stdout.contains(&format!("town={town} ")),
            "no statistics for {town}:\n{stdout}"
        );
    }

    // every town loads in sumo without errors
    for net in &nets {
        let run = sumo
            .command("sumo")
            .arg("-n")
            .arg(net)
            .args(["--end", "1", "--no-step-log"])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert!(
            run.status.success() && !stderr.contains("Error"),
            "{}: {stderr}",
            net.display()
        );
    }
}

#[test]
fn committed_sources_are_what_gen_towns_py_writes() {
    let root = root();
    let tmp = tempfile::tempdir().unwrap();
    let python = venv_python().unwrap_or_else(|| PathBuf::from("python3"));
    let out = Command::new(python)
        .arg(root.join("sumo-nets/gen_towns.py"))
        .arg("--out")
        .arg(tmp.path())
        .output()
        .expect("python3");
    assert!(
        out.status.success(),
        "gen_towns.py failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for town in TOWNS {
        for ext in ["nod.xml", "edg.xml", "netccfg"] {
            let name = format!("{town}/{town}.{ext}");
            let generated = std::fs::read(tmp.path().join(&name)).unwrap();
            let committed = std::fs::read(build::nets_dir(&root).join(&name)).unwrap_or_default();
            assert!(
                generated == committed,
                "sumo-nets/{name} is not what sumo-nets/gen_towns.py writes: run it, rebuild the nets, commit"
            );
        }
    }
}
