//! `tat-sumo experiment` end to end in real SUMO: two tiny models (a `--config` file
//! shrinks the compact preset) trained on the expert's frames of two short routes,
//! each driven over both routes, the tables written from the records; a half-done
//! training resumed; a second invocation trains and drives nothing; and on a machine
//! that kept only the archive (no runs, evaluations or data), the same tables again.

use crate::util::root;
use std::path::Path;
use std::process::Command;

fn tat_sumo() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_tat-sumo"));
    c.env("TAT_SUMO_ROOT", root());
    c
}

fn ok(c: &mut Command) -> String {
    let out = c.output().unwrap();
    assert!(
        out.status.success(),
        "{:?}: {}",
        c,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Two ~40 m routes down one straight street of town02.
const ROUTES: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="town02">
    <waypoint x="-1.600" y="89.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="50.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
  <route id="1" town="town02">
    <waypoint x="-1.600" y="82.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
    <waypoint x="-1.600" y="45.000" z="0.000" pitch="0.0" roll="0.0" yaw="-90.000"/>
  </route>
</routes>
"#;

/// The compact graph at 64 px, a quarter of its widths, one layer per block: fast
/// enough to drive in a debug build.
const TINY: &str = "[image]\nheight = 64\nwidth = 64\n[lidar]\nheight = 64\nwidth = 64\n\
[backbone]\nbase_width = 8\n[backbone.gpt]\nn_layer = 1\nvert_anchors = 2\nhorz_anchors = 2\n\
[decoder.tat]\nd_model = 64\nn_layer = 1\nff_dim = 64\n[decoder.gru]\njoin = [32, 16]\n";

const EXPERIMENT: &str = r#"
out = "out"
archive = "records"
title = "Tiny"
[budget]
data = ["data"]
epochs = 2
batch_size = 4
lr = 1e-4
max_train_samples = 8
max_val_samples = 4
validation_share = 0.0
[bootstrap]
resamples = 200
[[models]]
name = "tat"
row = "TAT-CT tiny"
train = ["--decoder", "tat-ct", "--config", "tiny.toml", "--activation", "gelu"]
paper.street = { ds = 48.21, rc = 92.53, is = 0.53 }
[[models]]
name = "gru"
row = "GRU tiny"
train = ["--decoder", "gru", "--config", "tiny.toml"]
paper.street = { ds = 43.31, rc = 82.97, is = 0.55 }
[[evaluations]]
name = "street"
routes = "routes.xml"
seeds = [0]
jobs = 2
flags = ["--no-traffic", "--events-per-km", "0"]
[[tables]]
title = "Scores"
kind = "scores"
evaluations = ["street"]
models = ["tat", "gru"]
[[tables]]
title = "Infractions"
kind = "infractions"
evaluations = ["street"]
models = ["tat", "gru"]
[[claims]]
claim = "TAT beats GRU"
model = "tat"
baseline = "gru"
metric = "ds"
evaluation = "street"
"#;

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Modification time and bytes of a file, to tell that nothing rewrote it.
fn stamp(path: &Path) -> (std::time::SystemTime, Vec<u8>) {
    (
        std::fs::metadata(path).unwrap().modified().unwrap(),
        std::fs::read(path).unwrap(),
    )
}

#[test]
fn a_tiny_experiment_trains_drives_writes_tables_resumes_and_then_skips_everything() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::write(dir.join("routes.xml"), ROUTES).unwrap();
    std::fs::write(dir.join("tiny.toml"), TINY).unwrap();
    let file = dir.join("exp.toml");
    std::fs::write(&file, EXPERIMENT).unwrap();
    let collect = || {
        ok(tat_sumo()
            .args(["collect", "--no-traffic", "--events-per-km", "0", "--out"])
            .arg(dir.join("data"))
            .arg("--routes")
            .arg(dir.join("routes.xml")))
    };
    collect();
    let experiment = |more: &[&str]| ok(tat_sumo().arg("experiment").arg(&file).args(more));

    // Training only: both models, the merged config in each run's config.json.
    let out = experiment(&["--stage", "train"]);
    assert!(out.contains("2 new, 0 resumed, 0 already done"), "{out}");
    let runs = dir.join("out/runs");
    let cfg = json(&runs.join("tat/config.json"));
    assert_eq!(cfg["decoder"]["kind"], "tat-ct");
    assert_eq!(cfg["decoder"]["tat"]["activation"], "gelu");
    assert_eq!(cfg["image"]["width"], 64);
    assert_eq!(cfg["backbone"]["base_width"], 8);
    assert_eq!(
        json(&runs.join("gru/config.json"))["decoder"]["kind"],
        "gru"
    );
    assert!(!dir.join("out/tables.md").exists());

    // An interrupted run: tat's checkpoint after its first epoch.
    let ckpt_path = runs.join("tat/checkpoint.json");
    let mut ckpt = json(&ckpt_path);
    ckpt["epochs_done"] = 1.into();
    ckpt["rows"].as_array_mut().unwrap().truncate(1);
    std::fs::write(&ckpt_path, ckpt.to_string()).unwrap();
    let first_row = std::fs::read_to_string(runs.join("tat/metrics.csv"))
        .unwrap()
        .lines()
        .nth(1)
        .unwrap()
        .to_string();
    let gru_ckpt = stamp(&runs.join("gru/checkpoint.json"));

    // Everything: tat resumes its second epoch, gru is left alone, both are driven.
    let out = experiment(&[]);
    assert!(
        out.contains("train tat: resuming after epoch 1 of 2"),
        "{out}"
    );
    assert!(out.contains("train gru: done (2 epochs)"), "{out}");
    assert!(
        out.contains("0 new, 1 resumed, 1 already done; evaluations done now: 2 new"),
        "{out}"
    );
    let csv = std::fs::read_to_string(runs.join("tat/metrics.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "{csv}");
    assert_eq!(csv.lines().nth(1).unwrap(), first_row);
    assert_eq!(stamp(&runs.join("gru/checkpoint.json")), gru_ckpt);

    // The tables hold the records' numbers.
    let tables = json(&dir.join("out/tables.json"));
    let md = std::fs::read_to_string(dir.join("out/tables.md")).unwrap();
    for model in ["tat", "gru"] {
        let results = json(&dir.join(format!("out/evals/street/{model}/seed-0/results.json")));
        let records = results["_checkpoint"]["records"].as_array().unwrap();
        assert_eq!(records.len(), 2);
        let mean = |key: &str| {
            records
                .iter()
                .map(|r| r["scores"][key].as_f64().unwrap())
                .sum::<f64>()
                / 2.0
        };
        let cell = tables["cells"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["model"] == model)
            .unwrap();
        assert_eq!(cell["complete"], true);
        assert_eq!(cell["records"], 2);
        for (stat, key) in [
            ("ds", "score_composed"),
            ("rc", "score_route"),
            ("is", "score_penalty"),
        ] {
            let v = cell[stat]["value"].as_f64().unwrap();
            assert!((v - mean(key)).abs() < 1e-9, "{model} {stat}: {v}");
            let (lo, hi) = (
                cell[stat]["lo"].as_f64().unwrap(),
                cell[stat]["hi"].as_f64().unwrap(),
            );
            assert!(lo <= v && v <= hi, "{model} {stat}: {cell}");
        }
        let row = if model == "tat" {
            "TAT-CT tiny"
        } else {
            "GRU tiny"
        };
        let paper = if model == "tat" { "48.21" } else { "43.31" };
        assert!(
            md.contains(&format!(
                "| {row} | {paper} | {:.2} [",
                cell["ds"]["value"].as_f64().unwrap()
            )),
            "{md}"
        );
    }
    let claim = &tables["claims"][0];
    assert_eq!(claim["pairs"], 2);
    let ds = |m: &str| {
        tables["cells"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["model"] == m)
            .unwrap()["ds"]["value"]
            .as_f64()
            .unwrap()
    };
    let d = claim["difference"]["value"].as_f64().unwrap();
    assert!((d - (ds("tat") - ds("gru"))).abs() < 1e-9, "{claim}");
    assert!(["holds", "does not hold", "can't tell"].contains(&claim["verdict"].as_str().unwrap()));
    assert!(
        md.contains("tat-sumo train --decoder tat-ct --config tiny.toml --activation gelu"),
        "{md}"
    );

    // Again: nothing to train, nothing to drive, nothing rewritten.
    let watched: Vec<_> = [
        "out/runs/tat/checkpoint.json",
        "out/runs/tat/best/model.safetensors",
        "out/runs/gru/checkpoint.json",
        "out/evals/street/tat/seed-0/results.json",
        "out/evals/street/gru/seed-0/results.json",
    ]
    .iter()
    .map(|f| (f, stamp(&dir.join(f))))
    .collect();
    let out = experiment(&[]);
    assert!(
        out.contains("0 new, 0 resumed, 2 already done; evaluations done now: 0 new, 0 resumed, 2 already done"),
        "{out}"
    );
    for (f, before) in watched {
        assert!(stamp(&dir.join(f)) == before, "{f} was rewritten");
    }
    assert_eq!(
        std::fs::read_to_string(dir.join("out/tables.md")).unwrap(),
        md
    );
    assert!(out.contains("0 records kept now"), "{out}");

    // The archive holds each evaluation's two files and each training's record.
    for model in ["tat", "gru"] {
        let kept = dir.join(format!("records/evals/street/{model}/seed-0"));
        assert_eq!(
            std::fs::read(kept.join("results.json")).unwrap(),
            std::fs::read(dir.join(format!("out/evals/street/{model}/seed-0/results.json")))
                .unwrap()
        );
        assert!(kept.join("provenance.json").is_file());
        assert!(!kept.join("route_0.png").exists());
        let run = json(&dir.join(format!("records/runs/{model}.json")));
        assert_eq!(run["epochs"].as_array().unwrap().len(), 2);
        assert_eq!(
            run["model_sha256"],
            json(&dir.join(format!("out/evals/street/{model}/seed-0/provenance.json")))
                ["model_sha256"]
        );
    }

    // A new machine with the archive alone: no runs, no evaluations, no data. Nothing
    // trains (it could not), nothing drives, and the tables are the same.
    std::fs::remove_dir_all(dir.join("out")).unwrap();
    std::fs::remove_dir_all(dir.join("data")).unwrap();
    let out = experiment(&[]);
    assert!(
        out.contains("train tat: not needed: every evaluation of its weights is archived"),
        "{out}"
    );
    assert!(
        out.contains("eval street gru seed 0: done (2 routes, archived)"),
        "{out}"
    );
    assert!(
        out.contains("2 trainings not needed, 2 evaluations from it, 0 records kept now"),
        "{out}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("out/tables.md")).unwrap(),
        md
    );
    assert!(!dir.join("out/runs").exists());

    // The next session adds a seed. gru must train again (its data collected again
    // by the same command) and come out with the same weights, so its archived seed 0
    // still counts; only seed 1 is driven. (tat's archived weights are those of the
    // doctored checkpoint above, its second epoch trained twice, which no fresh
    // training makes: its records would be refused as another model's.)
    collect();
    std::fs::write(&file, EXPERIMENT.replace("seeds = [0]", "seeds = [0, 1]")).unwrap();
    let out = experiment(&["--model", "gru"]);
    assert!(
        out.contains("training done now: 1 new, 0 resumed, 0 already done"),
        "{out}"
    );
    assert!(
        out.contains("eval street gru seed 0: done (2 routes, archived)"),
        "{out}"
    );
    assert!(
        out.contains("evaluations done now: 1 new, 0 resumed, 1 already done"),
        "{out}"
    );
    assert!(dir
        .join("records/evals/street/gru/seed-1/results.json")
        .is_file());
    let refused = tat_sumo()
        .arg("experiment")
        .arg(&file)
        .args(["--model", "tat"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(!refused.status.success(), "{err}");
    assert!(
        err.contains("records/evals/street/tat/seed-0") && err.contains("model:"),
        "{err}"
    );
}
