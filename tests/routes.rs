//! Route files, the route planner and route generation, on the shipped towns and on
//! nets nobody here made.

use crate::util::{net_files_under, root, sumo};
use std::process::Command;
use tat_sumo::geom::{net_to_carla, Vector2};
use tat_sumo::net::Net;
use tat_sumo::scenario::{
    generate_routes, plan_route, Coords, GenConfig, Keypoint, PlanOptions, RouteFile, RouteSpec,
};

const TOWNS: [&str; 8] = [
    "town01", "town02", "town03", "town04", "town05", "town06", "town07", "town10",
];

fn town(name: &str) -> Net {
    Net::from_file(root().join("sumo-nets").join(format!("{name}.net.xml"))).unwrap()
}

/// Every shipped route file plans on its town: every route drivable, its dense route
/// within the file's length range, the counts the evaluation needs.
#[test]
fn shipped_route_files_are_drivable() {
    for t in TOWNS {
        let net = town(t);
        for (kind, min, max) in [("short", 100.0, 500.0), ("long", 1000.0, 2000.0)] {
            let path = root().join("routes").join(format!("{t}_{kind}.xml"));
            let file = RouteFile::read(&path, Coords::Net).unwrap();
            let want = match (t, kind) {
                ("town05", "short") => 32,
                ("town05", "long") => 10,
                _ => 50,
            };
            assert!(
                file.routes.len() >= want,
                "{}: {} routes",
                path.display(),
                file.routes.len()
            );
            for spec in &file.routes {
                let p = plan_route(&net, spec, &PlanOptions::default())
                    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                assert!(
                    p.length.0 >= min - 1.0 && p.length.0 <= max + 1.0,
                    "{} route {}: {} m",
                    path.display(),
                    spec.id,
                    p.length.0
                );
                assert!(
                    p.keypoints.iter().all(|k| k.moved_m < 0.01),
                    "generated keypoints lie on lanes"
                );
            }
        }
    }
}

/// The dense route is about 1 m apart, continuous (no jumps, lane changes spread
/// out), and runs from the first snapped keypoint to the last.
#[test]
fn dense_route_is_continuous_at_one_metre() {
    let net = town("town05");
    let file = RouteFile::read(&root().join("routes/town05_long.xml"), Coords::Net).unwrap();
    for spec in &file.routes {
        let p = plan_route(&net, spec, &PlanOptions::default()).unwrap();
        let d = &p.dense;
        assert!((d[0].p - p.keypoints[0].snapped).norm() < 1e-6);
        assert!((d[d.len() - 1].p - p.keypoints[p.keypoints.len() - 1].snapped).norm() < 1e-6);
        for w in d.windows(2) {
            let gap = (w[1].p - w[0].p).norm();
            assert!(
                gap <= 1.0 + 1e-6,
                "route {}: gap {gap} at s={}",
                spec.id,
                w[0].s
            );
            assert!(w[1].s > w[0].s);
            // no sudden heading flips (a jump sideways would turn the heading ~90°)
            let turn = (w[1].yaw - w[0].yaw + std::f64::consts::PI)
                .rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            assert!(
                turn.abs() < 0.8,
                "route {}: heading jumps {turn} rad at s={}",
                spec.id,
                w[0].s
            );
        }
        assert!((p.length.0 - d[d.len() - 1].s).abs() < 1e-9);
    }
}

/// Keypoints metres off the road, with headings that fit no lane, snap to a lane of
/// the road they lie beside, say how far they moved, and give the same route; one
/// hundreds of metres from any lane is a clear error.
#[test]
fn keypoints_off_the_road_are_snapped() {
    let net = town("town05");
    let file = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    let spec = &file.routes[3];
    let exact = plan_route(&net, spec, &PlanOptions::default()).unwrap();
    let mut moved = spec.clone();
    let mut expect_moved = Vec::new();
    // Push each keypoint 1.5 m beyond the right edge of its carriageway (onto the
    // kerb) and give it an absurd heading.
    for (k, kp) in moved.keypoints.iter_mut().zip(&exact.keypoints) {
        let lane = net.lane(kp.lane);
        let edge = net.edge(lane.edge);
        let right: f64 = edge
            .lanes
            .iter()
            .map(|&l| net.lane(l))
            .filter(|l| l.index < lane.index && l.allows(tat_sumo::net::VClass::Passenger))
            .map(|l| l.width.0)
            .sum();
        let off = lane.width.0 / 2.0 + right + 1.5;
        let yaw = lane.shape.yaw_at(lane.shape_s(kp.pos));
        k.x += off * yaw.sin();
        k.y -= off * yaw.cos();
        k.yaw_deg = Some(123.0);
        expect_moved.push((edge.id.clone(), off - right));
    }
    let p = plan_route(&net, &moved, &PlanOptions::default()).unwrap();
    for (a, (edge, rightmost_moved)) in p.keypoints.iter().zip(&expect_moved) {
        assert_eq!(
            &net.edge(net.lane(a.lane).edge).id,
            edge,
            "snapped onto the road it lies beside"
        );
        assert!(
            a.moved_m >= rightmost_moved - 0.3 && a.moved_m < 8.0,
            "moved {}",
            a.moved_m
        );
    }
    assert!(
        (p.length.0 - exact.length.0).abs() < 15.0,
        "{} vs {}",
        p.length.0,
        exact.length.0
    );

    // Far away from everything: a clear error naming the route and keypoint.
    let mut lost = spec.clone();
    lost.keypoints[1] = Keypoint {
        x: 5000.0,
        y: 5000.0,
        z: 0.0,
        yaw_deg: None,
    };
    let e = plan_route(&net, &lost, &PlanOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains(&format!("route {}", spec.id)) && e.contains("keypoint 1"),
        "{e}"
    );
}

/// A keypoint beside a two-way street on the far side (over the opposite
/// carriageway, on its kerb): the lanes of both directions are weighed and the one that does not
/// send the route round the block wins.
#[test]
fn off_road_keypoint_takes_the_direction_that_fits_the_route() {
    let net = town("town05");
    let file = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    let drivable_lanes = |e: &tat_sumo::net::Edge| {
        e.lanes
            .iter()
            .filter(|&&l| net.lane(l).allows(tat_sumo::net::VClass::Passenger))
            .count()
    };
    // A route ending on a grid street (two lanes each way; the ring has three).
    let (spec, exact) = file
        .routes
        .iter()
        .map(|r| (r, plan_route(&net, r, &PlanOptions::default()).unwrap()))
        .find(|(_, p)| {
            drivable_lanes(net.edge(net.lane(p.keypoints.last().unwrap().lane).edge)) == 2
        })
        .expect("a route ending on a two-lane street");
    let last = exact.keypoints[exact.keypoints.len() - 1];
    let lane = net.lane(last.lane);
    let edge = net.edge(lane.edge);
    let drivable = |e: &tat_sumo::net::Edge| -> Vec<f64> {
        e.lanes
            .iter()
            .map(|&l| net.lane(l))
            .filter(|l| l.allows(tat_sumo::net::VClass::Passenger))
            .map(|l| l.width.0)
            .collect()
    };
    let opposite = net
        .edges()
        .iter()
        .find(|e| e.from == edge.to && e.to == edge.from && e.is_normal())
        .expect("a two-way road");
    let left_of_lane: f64 = edge
        .lanes
        .iter()
        .map(|&l| net.lane(l))
        .filter(|l| l.index > lane.index && l.allows(tat_sumo::net::VClass::Passenger))
        .map(|l| l.width.0)
        .sum();
    let off = lane.width.0 / 2.0 + left_of_lane + drivable(opposite).iter().sum::<f64>() + 1.5;
    let yaw = lane.shape.yaw_at(lane.shape_s(last.pos));
    let mut moved = spec.clone();
    let k = moved.keypoints.last_mut().unwrap();
    k.x = last.snapped.x - off * yaw.sin();
    k.y = last.snapped.y + off * yaw.cos();
    // The nearest lane is the opposite direction's...
    let nearest = net
        .nearest_lane(k.xy(), 50.0, |l| l.allows(tat_sumo::net::VClass::Passenger))
        .unwrap();
    assert_eq!(
        net.lane(nearest.lane).edge,
        net.edge_by_id(&opposite.id).unwrap()
    );
    // ...but the route keeps to its own.
    let p = plan_route(&net, &moved, &PlanOptions::default()).unwrap();
    assert_eq!(net.lane(p.keypoints.last().unwrap().lane).edge, lane.edge);
    assert!(
        p.length.0 < exact.length.0 + 15.0,
        "{} vs {}",
        p.length.0,
        exact.length.0
    );
}

/// Same seed, same file; another seed, other routes; lengths inside the range; on a
/// net nobody here made too.
#[test]
fn generation_is_seeded_and_works_on_foreign_nets() {
    let net = town("town03");
    let a = generate_routes(&net, &GenConfig::new("town03", 10, 200.0, 400.0, 7)).unwrap();
    let b = generate_routes(&net, &GenConfig::new("town03", 10, 200.0, 400.0, 7)).unwrap();
    let c = generate_routes(&net, &GenConfig::new("town03", 10, 200.0, 400.0, 8)).unwrap();
    assert_eq!(a.to_xml(), b.to_xml());
    assert_ne!(a.to_xml(), c.to_xml());

    let home = sumo().home.expect("SUMO_HOME of the installation");
    let nets = net_files_under(&home.join("tools/game"));
    let foreign: Vec<_> = nets
        .iter()
        .filter(|p| {
            ["cross.net.xml", "square.net.xml", "grid6.net.xml"]
                .iter()
                .any(|n| p.ends_with(n))
        })
        .collect();
    assert_eq!(foreign.len(), 3, "{foreign:?}");
    for path in foreign {
        let net = Net::from_file(path).unwrap();
        let file = generate_routes(&net, &GenConfig::new("foreign", 5, 100.0, 300.0, 1))
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let back = RouteFile::parse(&file.to_xml(), "written", Coords::Net).unwrap();
        for spec in &back.routes {
            let p = plan_route(&net, spec, &PlanOptions::default()).unwrap();
            assert!(
                p.length.0 >= 99.0 && p.length.0 <= 301.0,
                "{}: {}",
                path.display(),
                p.length.0
            );
        }
    }
}

/// A route file written in CARLA world coordinates reads back with `--carla-coords`
/// to the same routes.
#[test]
fn carla_coordinates_plan_the_same_route() {
    let net = town("town05");
    let off = Vector2::from(net.location.net_offset);
    let file = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    let mut carla = file.clone();
    for r in &mut carla.routes {
        for k in &mut r.keypoints {
            let (x, y) = net_to_carla(k.xy(), off);
            (k.x, k.y) = (x, y);
        }
    }
    let back = RouteFile::parse(
        &carla.to_xml(),
        "carla.xml",
        Coords::Carla { net_offset: off },
    )
    .unwrap();
    for (a, b) in file.routes.iter().zip(&back.routes) {
        let pa = plan_route(&net, a, &PlanOptions::default()).unwrap();
        let pb = plan_route(&net, b, &PlanOptions::default()).unwrap();
        assert_eq!(pa.steps, pb.steps);
    }
}

fn cli(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tat-sumo"))
        .args(args)
        .output()
        .unwrap()
}

/// `routes gen` writes a file that `routes check` accepts; a broken file fails with
/// its path and line.
#[test]
fn routes_cli_gen_and_check() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.xml");
    let o = cli(&[
        "routes",
        "gen",
        "--net",
        "town02",
        "--count",
        "5",
        "--min-m",
        "100",
        "--max-m",
        "300",
        "--seed",
        "3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = cli(&["routes", "check", "--routes", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("5 routes"),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );

    let bad = dir.path().join("bad.xml");
    std::fs::write(&bad, "<routes>\n<route id=\"0\" town=\"town02\">\n<waypoint x=\"1\" y=\"nope\"/>\n</route>\n</routes>\n")
        .unwrap();
    let o = cli(&["routes", "check", "--routes", bad.to_str().unwrap()]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("bad.xml:3:"), "{err}");

    // A keypoint nowhere near a lane: the route is reported as not drivable, exit 1.
    let far = dir.path().join("far.xml");
    let spec = RouteSpec {
        id: "9".into(),
        town: "town02".into(),
        keypoints: vec![
            Keypoint {
                x: 1e5,
                y: 1e5,
                z: 0.0,
                yaw_deg: None,
            },
            Keypoint {
                x: 2e5,
                y: 1e5,
                z: 0.0,
                yaw_deg: None,
            },
        ],
        weather: Default::default(),
        line: 0,
    };
    std::fs::write(
        &far,
        RouteFile {
            path: None,
            routes: vec![spec],
        }
        .to_xml(),
    )
    .unwrap();
    let o = cli(&["routes", "check", "--routes", far.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("route 9: keypoint 0"));
}

/// `bench traci --json` runs every method on a small workload and prints the
/// documented shape (the numbers themselves are for people, not for tests).
#[test]
fn bench_traci_json_shape() {
    let o = cli(&[
        "bench",
        "traci",
        "--net",
        "town02",
        "--steps",
        "40",
        "--repeats",
        "1",
        "--vehicles",
        "20",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v["rows"].as_array().unwrap();
    let methods: Vec<&str> = rows.iter().map(|r| r["method"].as_str().unwrap()).collect();
    assert_eq!(
        methods,
        [
            "sumo-alone",
            "traci-floor",
            "tat-sumo",
            "python-traci",
            "libsumo"
        ]
    );
    for r in rows {
        assert_eq!(r["vehicles"], 20);
        assert!(r["steps_per_s"].as_f64().unwrap() > 0.0);
        assert_eq!(r.as_object().unwrap().len(), 3);
    }
}

/// A net whose lane says it is 1e12 m long (shape and all) is refused by the
/// planner with an error instead of a dense route the machine cannot hold; before,
/// `routes check` and `run` allocated until the kernel killed them.
#[test]
fn an_absurdly_long_lane_is_an_error_not_an_allocation() {
    let dir = tempfile::tempdir().unwrap();
    let tiny = std::fs::read_to_string(root().join("tests/fixtures/net/tiny.net.xml")).unwrap();
    let huge = tiny.replace(
        "<lane id=\"WJ_1\" index=\"1\" disallow=\"pedestrian\" speed=\"13.89\" length=\"92.00\"",
        "<lane id=\"WJ_1\" index=\"1\" disallow=\"pedestrian\" speed=\"13.89\" length=\"1e12\"",
    );
    assert_ne!(huge, tiny);
    let net = Net::from_str(&huge, "huge.net.xml").unwrap();
    let routes = dir.path().join("r.xml");
    std::fs::write(
        &routes,
        "<routes>\n<route id=\"0\" town=\"tiny\">\n<waypoint x=\"5.0\" y=\"-1.6\" z=\"0.0\"/>\n<waypoint x=\"80.0\" y=\"-1.6\" z=\"0.0\"/>\n</route>\n</routes>\n",
    )
    .unwrap();
    let file = RouteFile::read(&routes, Coords::Net).unwrap();
    let err = plan_route(&net, &file.routes[0], &PlanOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("route 0:") && err.contains("are refused"),
        "{err}"
    );
}

/// `bench loop --json` drives real episodes and prints one row per (agent, jobs)
/// with the fields other tools read; the stages add up to the tick.
#[test]
fn bench_loop_json_shape() {
    let o = cli(&[
        "bench",
        "loop",
        "--agents",
        "expert",
        "--jobs",
        "1,2",
        "--route",
        "0",
        "--no-traffic",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for (r, jobs) in rows.iter().zip([1, 2]) {
        assert_eq!(r["agent"], "expert");
        assert_eq!(r["jobs"], jobs);
        assert_eq!(r["routes"], 1);
        assert!(r["real_time_factor"].as_f64().unwrap() > 1.0, "{r}");
        assert!(r["routes_per_hour"].as_f64().unwrap() > 0.0, "{r}");
        let stages = r["stages_ms"].as_object().unwrap();
        for k in [
            "sumo_traci",
            "snapshot",
            "criteria",
            "sensors",
            "model",
            "agent",
            "vehicle_model",
            "other",
        ] {
            assert!(stages.contains_key(k), "{k} in {r}");
        }
        let sum: f64 = stages.values().map(|x| x.as_f64().unwrap()).sum();
        let tick = r["tick_ms"].as_f64().unwrap();
        assert!(
            (sum - tick).abs() < 1e-6 * tick.max(1.0) + 1e-9,
            "{sum} vs {tick}"
        );
        assert_eq!(stages["model"], 0.0, "the expert has no model");
    }
}
