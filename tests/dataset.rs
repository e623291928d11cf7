//! The training-data log end to end, in real SUMO: `collect` drives the expert and
//! logs frames; every frame's sensors re-render to the same bytes; `dataset render`,
//! `dataset stats`, `--resume`; `run --record` writes pictures a person can look at.

use crate::util::root;
use std::path::{Path, PathBuf};
use std::process::Command;
use tat_sumo::dataset::{read_frames, render_frame, Dataset};

fn tat_sumo() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_tat-sumo"));
    c.env("TAT_SUMO_ROOT", root());
    c
}

/// The first `n` routes of a shipped route file, as a file of their own.
fn first_routes(src: &str, n: usize, dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(root().join(src)).unwrap();
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n");
    for chunk in text.split("<route ").skip(1).take(n) {
        let body = chunk.split("</route>").next().unwrap();
        out.push_str(&format!("  <route {body}</route>\n"));
    }
    out.push_str("</routes>\n");
    let path = dir.join("few.xml");
    std::fs::write(&path, out).unwrap();
    path
}

#[test]
fn collected_frames_render_to_the_logged_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let routes = first_routes("routes/town02_short.xml", 2, tmp.path());
    let out = tmp.path().join("ds");
    // `collect` of the two routes in light traffic, with more flags as given.
    let collect = |more: &[&str]| {
        let run = tat_sumo()
            .arg("collect")
            .args(more)
            .args(["--vehicles", "20", "--pedestrians", "10", "--out"])
            .arg(&out)
            .arg("--routes")
            .arg(&routes)
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
    };
    collect(&["--jobs", "2"]);

    let ds = Dataset::open(&out).unwrap();
    assert_eq!(ds.index.routes.len(), 2);
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("runs/few/results.json")).unwrap())
            .unwrap();
    let sensing = ds.sensing(0).unwrap();
    for (i, entry) in ds.index.routes.iter().enumerate() {
        assert_eq!(entry.town, "town02");
        let frames = ds.route_frames(i).unwrap();
        assert_eq!(frames.len(), entry.frames);
        // Two frames a second of game time.
        let record = results["_checkpoint"]["records"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| {
                r["route_id"]
                    .as_str()
                    .unwrap()
                    .ends_with(&format!("_{}", entry.route_id))
            })
            .unwrap();
        let game = record["meta"]["duration_game"].as_f64().unwrap();
        let want = game * 2.0;
        assert!(
            (frames.len() as f64 - want).abs() <= 2.0,
            "{} frames for {game} s of game time",
            frames.len()
        );
        // Compact: a few KB a frame before compression.
        let bytes: usize = frames
            .iter()
            .map(|f| serde_json::to_string(f).unwrap().len())
            .sum();
        assert!(
            bytes / frames.len() < 8000,
            "{} bytes a frame",
            bytes / frames.len()
        );
        // Every frame's sensors re-render to the bytes logged during the run.
        for f in &frames {
            let obs = render_frame(&sensing, f);
            assert_eq!(
                format!("{:016x}", obs.digest()),
                f.digest,
                "tick {}",
                f.tick
            );
        }
        // The expert's waypoints and a target point are there to learn from.
        assert!(frames.iter().all(|f| f.waypoints.len() == 4));
    }

    // Training samples: ground-truth waypoints are the ego's next four logged
    // positions in its frame; moving the ego (augmentation) keeps their distances.
    let cfg = tat_sumo::train::SampleConfig {
        image_px: 64,
        bev_px: 64,
        augment_prob: 1.0,
        validation_share: 0.0,
        ..Default::default()
    };
    let set = tat_sumo::train::SampleSet::open(
        std::slice::from_ref(&out),
        tat_sumo::train::Split::Train,
        &cfg,
    )
    .unwrap();
    assert_eq!(
        set.len(),
        ds.len() - 2 * 4,
        "all but the last four frames of each route"
    );
    let frames0 = ds.route_frames(0).unwrap();
    let s0 = set.sample(0, None);
    assert_eq!(s0.image.len(), 3 * 64 * 64);
    assert_eq!(s0.bev.len(), 2 * 64 * 64);
    let ego = frames0[0].world.ego.pose;
    for (j, w) in s0.waypoints.iter().enumerate() {
        let want = ego.world_to_ego(frames0[j + 1].world.ego.pose.position());
        assert!((w[0] as f64 - want.x).abs() < 1e-4 && (w[1] as f64 - want.y).abs() < 1e-4);
    }
    assert!((s0.target[0] as f64 - frames0[0].target.x).abs() < 1e-4);
    let moved = set.sample(0, Some(7));
    assert_ne!(moved.image, s0.image, "a moved ego sees something else");
    let far = |w: &[[f32; 2]; 4]| {
        let d = |p: [f32; 2], q: [f32; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
        (d(w[0], w[1]), d(w[1], w[2]), d(w[2], w[3]))
    };
    let (a, b) = (far(&moved.waypoints), far(&s0.waypoints));
    assert!((a.0 - b.0).abs() < 1e-3 && (a.1 - b.1).abs() < 1e-3 && (a.2 - b.2).abs() < 1e-3);
    assert_eq!(set.sample(0, Some(7)), moved, "seeded");

    // `dataset render` writes the tensors and agrees with the log.
    let pics = tmp.path().join("frame3");
    let r = tat_sumo()
        .args(["dataset", "render"])
        .arg(&out)
        .args(["--frame", "3", "--out"])
        .arg(&pics)
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(String::from_utf8_lossy(&r.stdout).contains("same as logged"));
    assert_eq!(
        std::fs::metadata(pics.join("bev.f32")).unwrap().len(),
        2 * 256 * 256 * 4
    );
    assert!(std::fs::read(pics.join("camera.png"))
        .unwrap()
        .starts_with(b"\x89PNG"));
    let r = tat_sumo()
        .args(["dataset", "render"])
        .arg(&out)
        .args(["--frame", "100000"])
        .output()
        .unwrap();
    assert!(!r.status.success());
    assert!(String::from_utf8_lossy(&r.stderr).contains("frame 100000"));

    // `dataset verify` re-renders every frame and finds none changed.
    let v = tat_sumo()
        .args(["dataset", "verify", "--every", "3"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(v.status.success(), "{}", String::from_utf8_lossy(&v.stderr));
    assert!(
        String::from_utf8_lossy(&v.stdout).contains(": 0 differ"),
        "{}",
        String::from_utf8_lossy(&v.stdout)
    );

    // `dataset stats` counts the same frames.
    let s = tat_sumo()
        .args(["dataset", "stats", "--json"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(s.status.success());
    let stats: serde_json::Value = serde_json::from_slice(&s.stdout).unwrap();
    assert_eq!(stats["frames"].as_u64().unwrap() as usize, ds.len());
    assert_eq!(
        stats["towns"]["town02"].as_u64().unwrap() as usize,
        ds.len()
    );

    // --resume drives nothing again and keeps what was written.
    let file0 = out.join(&ds.index.routes[0].file);
    let before = std::fs::metadata(&file0).unwrap().modified().unwrap();
    collect(&["--resume"]);
    assert_eq!(
        std::fs::metadata(&file0).unwrap().modified().unwrap(),
        before
    );
    assert_eq!(Dataset::open(&out).unwrap().index, ds.index);

    // A deleted frames file is collected again by --resume, to the same frames
    // (before: the route stayed done with 0 frames for good).
    let kept = std::fs::read(&file0).unwrap();
    std::fs::remove_file(&file0).unwrap();
    collect(&["--resume"]);
    assert_eq!(Dataset::open(&out).unwrap().index, ds.index);
    assert_eq!(
        read_frames(&file0).unwrap(),
        read_frames_bytes(&kept),
        "the same frames again"
    );

    // A frames file with fewer frames than index.json promises: stats says so.
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    let first_line = {
        let mut text = String::new();
        std::io::Read::read_to_string(&mut flate2::read::GzDecoder::new(&kept[..]), &mut text)
            .unwrap();
        text.lines().next().unwrap().to_string() + "\n"
    };
    std::io::Write::write_all(&mut enc, first_line.as_bytes()).unwrap();
    std::fs::write(&file0, enc.finish().unwrap()).unwrap();
    let s = tat_sumo()
        .args(["dataset", "stats"])
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&s.stderr);
    assert_eq!(s.status.code(), Some(2), "{err}");
    assert!(err.contains("1 frames, but index.json promises"), "{err}");

    // A damaged frames file is an error naming the file and line.
    let bad = tmp.path().join("bad.jsonl.gz");
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    std::io::Write::write_all(&mut enc, b"{\"route_id\": 3}\n").unwrap();
    std::fs::write(&bad, enc.finish().unwrap()).unwrap();
    let e = read_frames(&bad).unwrap_err().to_string();
    assert!(e.contains("bad.jsonl.gz:1"), "{e}");
}

/// The frames of a gzipped frames file held in memory.
fn read_frames_bytes(gz: &[u8]) -> Vec<tat_sumo::dataset::Frame> {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("f.jsonl.gz");
    std::fs::write(&p, gz).unwrap();
    read_frames(&p).unwrap()
}

#[test]
fn run_record_writes_pictures_and_a_gif() {
    let tmp = tempfile::tempdir().unwrap();
    let rec = tmp.path().join("rec");
    let r = tat_sumo()
        .args([
            "run",
            "--agent",
            "expert",
            "--net",
            "town02",
            "--route",
            "1",
            "--no-traffic",
            "--record-every",
            "20",
            "--out",
        ])
        .arg(tmp.path().join("out"))
        .arg("--record")
        .arg(&rec)
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let count = |d: &str| std::fs::read_dir(rec.join(d)).unwrap().count();
    let n = count("camera");
    assert!(n > 5, "{n} camera frames");
    assert_eq!(count("bev"), n);
    assert_eq!(count("topdown"), n);
    let gif = std::fs::read(rec.join("run.gif")).unwrap();
    assert!(gif.starts_with(b"GIF89a"));
    assert_eq!(gif.last(), Some(&0x3b), "the GIF has its trailer");
}
