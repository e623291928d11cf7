//! Training and neural agents end to end: `collect` a small dataset in real SUMO,
//! `train` the compact TAT-CT on it (two epochs, then one more with `--resume`), and
//! drive a route with the trained model as the agent.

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

fn one_route(dir: &Path) -> std::path::PathBuf {
    routes_from_40(dir, 1)
}

/// A route file of town02 short's routes 40, 41, ... (`n` of them), in `dir`.
fn routes_from_40(dir: &Path, n: usize) -> std::path::PathBuf {
    let text = std::fs::read_to_string(root().join("routes/town02_short.xml")).unwrap();
    let routes: Vec<&str> = text
        .split("<route ")
        .skip(40)
        .take(n)
        .map(|r| r.split("</route>").next().unwrap())
        .collect();
    let path = dir.join(format!("from-40-{n}.xml"));
    let body: String = routes
        .iter()
        .map(|r| format!("  <route {r}</route>\n"))
        .collect();
    std::fs::write(
        &path,
        format!("<?xml version=\"1.0\"?>\n<routes>\n{body}</routes>\n"),
    )
    .unwrap();
    path
}

#[test]
fn train_resume_and_drive_with_the_model() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    ok(tat_sumo()
        .args(["collect", "--no-traffic", "--events-per-km", "0", "--out"])
        .arg(&data)
        .arg("--routes")
        .arg(one_route(tmp.path())));
    let model = tmp.path().join("model");
    let train_into = |epochs: &str, resume: bool, out: &Path| {
        let mut c = tat_sumo();
        c.args(["train", "--quiet", "--epochs", epochs, "--batch-size", "4"])
            .args([
                "--max-train-samples",
                "8",
                "--max-val-samples",
                "4",
                "--validation-share",
                "0",
            ])
            .arg("--data")
            .arg(&data)
            .arg("--out")
            .arg(out);
        if resume {
            c.arg("--resume");
        }
        ok(&mut c)
    };
    let train = |epochs: &str, resume: bool| train_into(epochs, resume, &model);
    let out = train("2", false);
    assert!(out.contains("epoch 2:"), "{out}");
    for f in [
        "config.json",
        "model.safetensors",
        "rig.json",
        "train.json",
        "checkpoint.json",
        "loss.png",
        "best/model.safetensors",
        "best/rig.json",
    ] {
        assert!(model.join(f).exists(), "{f} missing");
    }
    let csv = std::fs::read_to_string(model.join("metrics.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 2);
    for r in &rows {
        let loss: f64 = r.split(',').nth(2).unwrap().parse().unwrap();
        assert!(loss.is_finite() && loss > 0.0, "{r}");
    }
    // --resume continues after the last finished epoch and keeps the earlier rows.
    train("3", true);
    let csv = std::fs::read_to_string(model.join("metrics.csv")).unwrap();
    assert_eq!(csv.lines().skip(1).count(), 3);
    assert!(csv.lines().nth(1).unwrap() == rows[0]);
    // Resumed bit for bit: the optimizer's moments and the dropout stream are kept,
    // so 1 epoch and 1 more resumed (on a 2-epoch budget: the same learning rates)
    // are the same weights as 2 never stopped.
    let (stopped, straight) = (tmp.path().join("stopped"), tmp.path().join("straight"));
    train_into("1", false, &stopped);
    assert!(stopped.join("optimizer.safetensors").is_file());
    train_into("2", true, &stopped);
    train_into("2", false, &straight);
    assert!(
        std::fs::read(stopped.join("model.safetensors")).unwrap()
            == std::fs::read(straight.join("model.safetensors")).unwrap(),
        "a resumed run's weights differ from an uninterrupted one's"
    );
    // The rig beside the weights is the model's input size.
    let rig: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(model.join("rig.json")).unwrap()).unwrap();
    assert_eq!(rig["camera"]["width"], 128);

    // The trained model as an agent: sensors rendered with its rig, four finite
    // waypoints, a control; without sensors it fails (the runner brakes), not panics.
    use tat_sumo::agent::neural::NeuralAgent;
    use tat_sumo::agent::{Agent, AgentInput, RouteContext};
    let mut agent = NeuralAgent::load(tat_sumo::agent::AgentKind::TatCt, &model, 1).unwrap();
    let net = tat_sumo::net::Net::from_file(root().join("sumo-nets/town02.net.xml")).unwrap();
    let routes = tat_sumo::scenario::RouteFile::read(
        &one_route(tmp.path()),
        tat_sumo::scenario::Coords::Net,
    )
    .unwrap();
    let plan =
        tat_sumo::scenario::plan_route(&net, &routes.routes[0], &Default::default()).unwrap();
    let sparse = tat_sumo::scenario::route_planner::sparse_plan(&plan, &net);
    let ctx = RouteContext {
        net: &net,
        route: &plan,
        plan: &sparse,
    };
    agent.reset(&ctx);
    let frame = tat_sumo::dataset::Dataset::open(&data)
        .unwrap()
        .frame(0)
        .unwrap()
        .1;
    let sensing = tat_sumo::sensors::Sensing::new(&net, &Default::default(), agent.rig().unwrap());
    let obs = sensing.observe(&frame.world, agent.sensors(), 0);
    assert_eq!(obs.camera.as_ref().unwrap().width, 128);
    let mut input = AgentInput {
        time: tat_sumo::units::Seconds(0.0),
        speed: tat_sumo::units::MetersPerSecond(0.0),
        target: frame.target,
        command: frame.command,
        world: &frame.world,
        route: ctx,
        observation: Some(&obs),
    };
    let out = agent.run_step(&input).unwrap();
    assert_eq!(out.waypoints.len(), 4);
    assert!(out
        .waypoints
        .iter()
        .all(|p| p.x.is_finite() && p.y.is_finite()));
    assert!(out.control.throttle.is_finite() && out.control.steer.abs() <= 1.0);
    let mut fresh = NeuralAgent::load(tat_sumo::agent::AgentKind::TatCt, &model, 1).unwrap();
    fresh.reset(&ctx);
    input.observation = None;
    assert!(fresh.run_step(&input).is_err());

    // Exported for shipping: f16 weights, half the size, the rig and the training's
    // settings beside them; it drives as the f32 model does, to f16's precision.
    let shipped = tmp.path().join("shipped");
    ok(tat_sumo()
        .args(["model", "export", "--out"])
        .arg(&shipped)
        .arg(model.join("best")));
    for f in ["config.json", "model.safetensors", "rig.json", "train.json"] {
        assert!(shipped.join(f).is_file(), "{f} missing");
    }
    let size = |d: &Path| {
        std::fs::metadata(d.join("model.safetensors"))
            .unwrap()
            .len() as f64
    };
    let ratio = size(&shipped) / size(&model);
    assert!((0.45..0.55).contains(&ratio), "f16 / f32 size {ratio}");
    let mut f16 = NeuralAgent::load(tat_sumo::agent::AgentKind::TatCt, &shipped, 1).unwrap();
    let mut f32 =
        NeuralAgent::load(tat_sumo::agent::AgentKind::TatCt, &model.join("best"), 1).unwrap();
    f16.reset(&ctx);
    f32.reset(&ctx);
    input.observation = Some(&obs);
    let (a, b) = (f16.run_step(&input).unwrap(), f32.run_step(&input).unwrap());
    for (p, q) in a.waypoints.iter().zip(&b.waypoints) {
        assert!((p - q).norm() < 0.05, "f16 {p:?}, f32 {q:?}");
    }

    // Fine-tuned from the shipped model (`--init`): at learning rate 0 every trained
    // parameter stays the shipped one (the batch norms' running statistics move, as
    // in any training epoch); train.json says where it started. Another architecture
    // is refused by name; the driving-state heads may be added (they start fresh).
    let init_train = |decoder: &str, extra: &[&str], tuned: &Path| {
        let mut c = tat_sumo();
        c.args([
            "train",
            "--quiet",
            "--epochs",
            "1",
            "--batch-size",
            "4",
            "--lr",
            "0",
        ])
        .args(["--max-train-samples", "8", "--validation-share", "0"])
        .args(extra)
        .args(["--decoder", decoder, "--init"])
        .arg(&shipped)
        .arg("--data")
        .arg(&data)
        .arg("--out")
        .arg(tuned);
        c.output().unwrap()
    };
    let tuned = tmp.path().join("tuned");
    let out = init_train("gru", &[], &tuned);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--init") && err.contains("is not the model being trained"),
        "{err}"
    );
    let weights = |d: &Path| {
        candle_core::safetensors::load(d.join("model.safetensors"), &candle_core::Device::Cpu)
            .unwrap()
    };
    // Every trained tensor of `shipped` is in `tuned`, unchanged; the names `tuned`
    // has beyond them.
    let unchanged = |tuned: &Path| {
        let (from, after) = (weights(&shipped), weights(tuned));
        let mut compared = 0;
        for (name, t) in &from {
            if name.contains("running_") || name.ends_with("num_batches_tracked") {
                continue;
            }
            let a = t
                .to_dtype(candle_core::DType::F32)
                .unwrap()
                .flatten_all()
                .unwrap();
            let b = after[name].flatten_all().unwrap();
            assert_eq!(
                a.to_vec1::<f32>().unwrap(),
                b.to_vec1::<f32>().unwrap(),
                "{name}"
            );
            compared += 1;
        }
        assert!(compared > 100, "{compared} tensors");
        let mut more: Vec<String> = after
            .keys()
            .filter(|k| !from.contains_key(*k))
            .cloned()
            .collect();
        more.sort();
        more
    };
    for (extra, tuned, new_tensors) in [
        (&[][..], &tuned, &[][..]),
        (
            &["--heads"][..],
            &tmp.path().join("tuned-heads"),
            &[
                "heads.hidden.bias",
                "heads.hidden.weight",
                "heads.output.bias",
                "heads.output.weight",
            ][..],
        ),
    ] {
        let out = init_train("tat-ct", extra, tuned);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert_eq!(unchanged(tuned), new_tensors, "{extra:?}");
    }
    let settings = std::fs::read_to_string(tuned.join("train.json")).unwrap();
    assert!(settings.contains("\"init\""), "{settings}");

    // The expert's labels are in every frame; a model with driving-state heads
    // trains on them and drives; on frames without them it is refused.
    let ds = tat_sumo::dataset::Dataset::open(&data).unwrap();
    let frames = ds.route_frames(0).unwrap();
    assert!(frames.iter().all(|f| f
        .expert
        .as_ref()
        .is_some_and(|e| e.target_speed.is_finite() && e.target_speed >= 0.0)));
    assert!(
        frames
            .iter()
            .any(|f| f.expert.as_ref().unwrap().target_speed > 1.0),
        "the expert never meant to drive"
    );
    let heads = tmp.path().join("heads");
    let heads_train = |data: &Path| {
        let mut c = tat_sumo();
        c.args(["train", "--quiet", "--heads", "--epochs", "1"])
            .args(["--batch-size", "4", "--max-train-samples", "8"])
            .args(["--validation-share", "0", "--data"])
            .arg(data)
            .arg("--out")
            .arg(&heads);
        c.output().unwrap()
    };
    let out = heads_train(&data);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let cfg: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(heads.join("config.json")).unwrap()).unwrap();
    assert_eq!(cfg["heads"]["light"], true);
    let mut agent = NeuralAgent::load(tat_sumo::agent::AgentKind::TatCt, &heads, 1).unwrap();
    agent.reset(&ctx);
    input.observation = Some(&obs);
    let out = agent.run_step(&input).unwrap();
    assert_eq!(out.waypoints.len(), 4);
    assert!(out.control.throttle.is_finite());
    // What the heads read comes out with the control (recordings caption it).
    let reading = out.heads.expect("a heads model's reading");
    assert!(reading
        .state
        .light_stop
        .is_some_and(|p| (0.0..=1.0).contains(&p)));
    assert!(
        reading.to_string().starts_with("heads: speed "),
        "{reading}"
    );
    // Open-loop scores: none without a validation split; with every route held out,
    // the heads' rates are shares.
    let validate = || {
        let mut c = tat_sumo();
        c.args(["model", "validate", "--json", "--data"])
            .arg(&data)
            .arg("--")
            .arg(&heads);
        c.output().unwrap()
    };
    let out = validate();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no validation samples") && err.contains("train.json"),
        "{err}"
    );
    let train_json = heads.join("train.json");
    let mut settings: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&train_json).unwrap()).unwrap();
    settings["samples"]["validation_share"] = 1.0.into();
    std::fs::write(&train_json, settings.to_string()).unwrap();
    let out = validate();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["samples"].as_u64().unwrap() > 0, "{v}");
    assert!(v["ade"].as_f64().unwrap().is_finite(), "{v}");
    for k in ["speed_acc", "light_acc", "light_false_stop"] {
        let x = v[k].as_f64().unwrap_or(-1.0);
        assert!((0.0..=1.0).contains(&x), "{k}: {v}");
    }
    let old = tmp.path().join("old");
    copy_without_labels(&data, &old);
    let out = heads_train(&old);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no expert labels"), "{err}");

    // DAgger: the trained model drives with the expert beside it; the frames carry
    // the expert's plan and labels, the index says so, and they train. `--first 1`:
    // the first route of the file only.
    let dagger = tmp.path().join("dagger");
    ok(tat_sumo()
        .args([
            "collect",
            "--no-traffic",
            "--events-per-km",
            "0",
            "--first",
            "1",
        ])
        .args(["--learner", "tat-ct", "--model"])
        .arg(&model)
        .arg("--out")
        .arg(&dagger)
        .arg("--routes")
        .arg(routes_from_40(tmp.path(), 2)));
    let ds = tat_sumo::dataset::Dataset::open(&dagger).unwrap();
    assert_eq!(ds.index.routes.len(), 1, "--first 1");
    assert_eq!(ds.index.driver, "dagger-tat-ct");
    assert_eq!(
        ds.index.waypoint_targets,
        tat_sumo::dataset::WaypointTargets::ExpertPlan
    );
    let frames = ds.route_frames(0).unwrap();
    assert!(!frames.is_empty());
    assert!(frames
        .iter()
        .all(|f| f.waypoints.len() == 4 && f.expert.is_some()));
    let set = tat_sumo::train::samples::SampleSet::open(
        std::slice::from_ref(&dagger),
        tat_sumo::train::samples::Split::Train,
        &tat_sumo::train::samples::SampleConfig {
            validation_share: 0.0,
            image_px: 128,
            bev_px: 128,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(set.len(), frames.len(), "every DAgger frame is a sample");
    let s = set.sample(0, None);
    let w = frames[0].waypoints[1];
    assert!(
        (s.waypoints[1][0] as f64 - w.x).abs() < 1e-4
            && (s.waypoints[1][1] as f64 - w.y).abs() < 1e-4
    );

    // A model folder without its rig is refused with the file named.
    std::fs::remove_file(model.join("rig.json")).unwrap();
    let bad = tat_sumo()
        .args([
            "run",
            "--net",
            "town02",
            "--no-traffic",
            "--agent",
            "gru",
            "--model",
        ])
        .arg(&model)
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("rig.json"));
}

/// A copy of dataset `src` as logged before the expert's labels were.
fn copy_without_labels(src: &Path, dst: &Path) {
    use std::io::{BufRead, Write};
    for entry in walk(src) {
        let rel = entry.strip_prefix(src).unwrap();
        let to = dst.join(rel);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        if entry.to_string_lossy().ends_with(".jsonl.gz") {
            let r = std::io::BufReader::new(flate2::read::GzDecoder::new(
                std::fs::File::open(&entry).unwrap(),
            ));
            let mut w = flate2::write::GzEncoder::new(
                std::fs::File::create(&to).unwrap(),
                flate2::Compression::fast(),
            );
            for line in r.lines() {
                let mut v: serde_json::Value = serde_json::from_str(&line.unwrap()).unwrap();
                v.as_object_mut().unwrap().remove("expert");
                writeln!(w, "{v}").unwrap();
            }
            w.finish().unwrap();
        } else {
            std::fs::copy(&entry, &to).unwrap();
        }
    }
}

fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(walk(&p));
        } else {
            out.push(p);
        }
    }
    out
}
