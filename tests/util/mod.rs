//! Shared helpers for integration tests.

use std::path::PathBuf;

/// The project's root directory.
#[allow(dead_code)]
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The SUMO installation tests use (panics with the set-up hint when there is none:
/// integration tests need a real SUMO).
#[allow(dead_code)]
pub fn sumo() -> tat_sumo::provision::SumoInstall {
    tat_sumo::provision::SumoInstall::find().unwrap_or_else(|e| panic!("{e}"))
}

/// Every `*.net.xml` and `*.net.xml.gz` under `dir`, sorted.
#[allow(dead_code)]
pub fn net_files_under(dir: &std::path::Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if p.is_dir() {
                stack.push(p);
            } else if name.ends_with(".net.xml") || name.ends_with(".net.xml.gz") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// A 4×4 traffic-light grid with two lanes a direction, sidewalks and crossings, made
/// by `netgenerate` into `dir`.
#[allow(dead_code)]
pub fn netgenerate_grid(dir: &std::path::Path) -> PathBuf {
    let out = dir.join("grid.net.xml");
    let status = sumo()
        .command("netgenerate")
        .args([
            "--grid",
            "--grid.number",
            "4",
            "--grid.length",
            "120",
            "--default.lanenumber",
            "2",
        ])
        .args([
            "--default-junction-type",
            "traffic_light",
            "--sidewalks.guess",
            "--crossings.guess",
        ])
        .args([
            "--tls.guess",
            "--no-turnarounds",
            "true",
            "--seed",
            "1",
            "-o",
        ])
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .expect("netgenerate runs");
    assert!(status.success(), "netgenerate failed");
    out
}
