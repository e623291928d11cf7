//! `net info` numbers against sumolib's, for nets nobody here made (the SUMO wheel's
//! tools), a netgenerate grid, the hand-written fixture and every shipped town; and
//! the command line.

use crate::util;
use std::path::PathBuf;
use std::process::Command;
use tat_sumo::net::{Net, NetInfo};

fn sumolib_infos(paths: &[PathBuf]) -> serde_json::Value {
    let python =
        tat_sumo::provision::venv_python().expect(".venv/bin/python (scripts/setup.sh makes it)");
    let out = Command::new(python)
        .arg(util::root().join("tests/python/net_info_sumolib.py"))
        .args(paths)
        .output()
        .expect("python runs");
    assert!(
        out.status.success(),
        "sumolib script failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("the script prints JSON")
}

#[test]
fn net_info_equals_sumolib() {
    let home = util::sumo().home.expect("SUMO_HOME with tools/");
    let tmp = tempfile::tempdir().unwrap();
    let mut nets = util::net_files_under(&home.join("tools/game"));
    let game = nets.len();
    nets.extend(util::net_files_under(&home.join("tools/sumolib/scenario")));
    nets.push(util::netgenerate_grid(tmp.path()));
    nets.push(util::root().join("tests/fixtures/net/tiny.net.xml"));
    nets.extend(util::net_files_under(
        &tat_sumo::provision::project_root().join("sumo-nets"),
    ));
    assert!(game >= 10, "expected the wheel's game nets, found {game}");

    let theirs = sumolib_infos(&nets);
    let mut checked = 0;
    for path in &nets {
        let ours = NetInfo::of(&Net::from_file(path).unwrap_or_else(|e| panic!("{e}")));
        let t = &theirs[path.to_str().unwrap()];
        let count = |k: &str| t[k].as_u64().unwrap_or_else(|| panic!("{k} in {t}")) as usize;
        let name = path.display();
        assert_eq!(ours.edges, count("edges"), "edges of {name}");
        assert_eq!(ours.lanes, count("lanes"), "lanes of {name}");
        assert_eq!(ours.junctions, count("junctions"), "junctions of {name}");
        assert_eq!(ours.tls, count("tls"), "tls of {name}");
        assert_eq!(ours.crossings, count("crossings"), "crossings of {name}");
        assert_eq!(ours.sidewalks, count("sidewalks"), "sidewalks of {name}");
        let km = t["drivable_km"].as_f64().unwrap();
        assert!(
            (ours.drivable_km - km).abs() <= 1e-6 * km.abs().max(1e-9),
            "drivable_km of {name}: {} vs {km}",
            ours.drivable_km
        );
        let bbox: Vec<f64> = t["bbox"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert_eq!(ours.bbox.to_vec(), bbox, "bbox of {name}");
        checked += 1;
    }
    assert_eq!(checked, nets.len());
}

#[test]
fn cli_net_info_json() {
    let net = util::root().join("tests/fixtures/net/tiny.net.xml");
    let out = Command::new(env!("CARGO_BIN_EXE_tat-sumo"))
        .args(["net", "info", "--json", "--net"])
        .arg(&net)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        [
            "bbox",
            "crossings",
            "drivable_km",
            "edges",
            "junctions",
            "lanes",
            "net",
            "sidewalks",
            "tls"
        ]
    );
    let expected = NetInfo::of(&Net::from_file(&net).unwrap());
    assert_eq!(v["edges"], expected.edges);
    assert_eq!(v["lanes"], expected.lanes);
    assert_eq!(v["sidewalks"], expected.sidewalks);
    assert_eq!(v["drivable_km"].as_f64().unwrap(), expected.drivable_km);
    assert_eq!(v["net"], net.display().to_string());

    // The plain table names each number.
    let out = Command::new(env!("CARGO_BIN_EXE_tat-sumo"))
        .args(["net", "info", "--net"])
        .arg(&net)
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.lines()
            .any(|l| l.split_whitespace().collect::<Vec<_>>() == ["lanes", "5"]),
        "{text}"
    );
}

#[test]
fn cli_malformed_net_fails_with_file_and_line() {
    let tmp = tempfile::tempdir().unwrap();
    let good =
        std::fs::read_to_string(util::root().join("tests/fixtures/net/tiny.net.xml")).unwrap();
    let bad = good.replacen("length=\"192.00\"", "length=\"long\"", 1);
    let path = tmp.path().join("bad.net.xml");
    std::fs::write(&path, &bad).unwrap();
    let line = bad
        .lines()
        .position(|l| l.contains("length=\"long\""))
        .unwrap()
        + 1;
    let out = Command::new(env!("CARGO_BIN_EXE_tat-sumo"))
        .args(["net", "info", "--net"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(&format!("{}:{line}:", path.display())),
        "{err}"
    );
    assert!(
        err.contains("<lane id=\"JN_0\">: attribute \"length\""),
        "{err}"
    );

    // A town name that is not there names the path it looked for.
    let out = Command::new(env!("CARGO_BIN_EXE_tat-sumo"))
        .args(["net", "info", "--net", "no_such_town"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("sumo-nets/no_such_town.net.xml"));
}
