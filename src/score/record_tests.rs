//! Scores, global statistics and results.json against hand-computed records and the
//! leaderboard's layout.

use super::penalty::{Infraction, InfractionKind, LeaderboardVersion};
use super::record::*;
use super::summary_markdown;
use crate::units::Percent;
use serde_json::Value;

/// `testdata/one_route.results.json` was written by Python's
/// `json.dumps(d, indent=4, sort_keys=True)` for the dict a leaderboard 1.0 run with
/// one completed route (no infractions) would save.
const ONE_ROUTE: &str = include_str!("testdata/one_route.results.json");

fn ev(kind: InfractionKind, msg: &str) -> Infraction {
    Infraction {
        kind,
        message: msg.into(),
        location: [0.0; 3],
        time: 0.0,
        percentage: None,
    }
}

fn record(index: usize, events: &[Infraction], rc: f64, reached: bool, length: f64) -> RouteRecord {
    RouteRecord::from_events(
        index,
        &index.to_string(),
        events,
        Percent(rc),
        reached,
        None,
        RouteMeta {
            duration_game: 10.0 * (index + 1) as f64,
            duration_system: 1.0,
            route_length: length,
            fallback_red_lights: 0,
        },
        LeaderboardVersion::V1_0,
    )
}

/// Route 0: RC 80 %, a vehicle collision and a red light, 100 m. Route 1: completed,
/// clean, 200 m. Route 2: RC 0 with a vehicle collision, 50 m.
fn three() -> Vec<RouteRecord> {
    vec![
        record(
            0,
            &[
                ev(InfractionKind::CollisionVehicle, "veh"),
                ev(InfractionKind::RedLight, "red"),
            ],
            80.0,
            false,
            100.0,
        ),
        record(1, &[], 99.5, true, 200.0),
        record(
            2,
            &[ev(InfractionKind::CollisionVehicle, "veh")],
            0.0,
            false,
            50.0,
        ),
    ]
}

#[test]
fn route_scores_by_hand() {
    let r = three();
    // IP = 0.6 · 0.7 = 0.42, DS = 80 · 0.42 = 33.6.
    assert!((r[0].scores.score_penalty.0 - 0.42).abs() < 1e-12);
    assert!((r[0].scores.score_composed.0 - 33.6).abs() < 1e-9);
    assert_eq!(r[0].status.as_str(), "Failed");
    assert_eq!(r[0].infractions.collisions_vehicle, vec!["veh".to_string()]);
    assert_eq!(r[0].infractions.red_light, vec!["red".to_string()]);
    // Reaching the destination sets RC to 100 whatever the last point passed.
    assert_eq!(r[1].scores.score_route.0, 100.0);
    assert_eq!(r[1].scores.score_composed.0, 100.0);
    assert_eq!(r[1].status, RouteStatus::Completed);
    assert_eq!(r[2].scores.score_composed.0, 0.0);
    assert!((r[2].scores.score_penalty.0 - 0.6).abs() < 1e-12);
}

#[test]
fn global_means_std_and_per_km_by_hand() {
    let g = GlobalRecord::compute(&three());
    // Means: DS (33.6 + 100 + 0)/3, RC (80 + 100 + 0)/3, IP (0.42 + 1 + 0.6)/3.
    assert!((g.scores.score_composed.0 - 44.53333).abs() < 1e-4);
    assert!((g.scores.score_route.0 - 60.0).abs() < 1e-12);
    assert!((g.scores.score_penalty.0 - 0.673333).abs() < 1e-5);
    // Sample std (n − 1): RC sqrt((20² + 40² + 60²)/2) = sqrt(2800).
    let sd = g.scores_std_dev;
    assert!((sd.score_route.unwrap() - 52.91503).abs() < 1e-4);
    assert!((sd.score_composed.unwrap() - 50.88864).abs() < 1e-4);
    assert!((sd.score_penalty.unwrap() - 0.296873).abs() < 1e-5);
    // Per km: route 0 drove 0.8 · 100 m = 0.08 km → 1/0.08 = 12.5 per km for its
    // vehicle collision and its red light; route 1 had none; route 2 (RC 0) skipped.
    assert!((g.infractions.collisions_vehicle - 12.5).abs() < 1e-9);
    assert!((g.infractions.red_light - 12.5).abs() < 1e-9);
    assert_eq!(g.infractions.collisions_pedestrian, 0.0);
    assert_eq!(g.status.as_str(), "Failed");
    let ex = g.meta.exceptions.as_ref().expect("failed routes listed");
    assert_eq!(
        ex,
        &vec![
            ("RouteScenario_0".to_string(), 0, "Failed".to_string()),
            ("RouteScenario_2".to_string(), 2, "Failed".to_string())
        ]
    );
    assert_eq!(g.meta.total_length, 350.0);
    assert_eq!(g.meta.duration_game, 60.0);
    let v = g.values();
    assert_eq!(v.len(), 12);
    assert_eq!(&v[..5], ["44.533", "60.000", "0.673", "0.000", "12.500"]);
    assert_eq!(v[6], "12.500");
}

#[test]
fn per_km_sums_routes_rates() {
    // Two routes, each 1 collision over 0.5 km and 0.25 km driven: 2 + 4 = 6 per km
    // (leaderboard 1.0 sums per-route rates).
    let a = record(
        0,
        &[ev(InfractionKind::CollisionLayout, "a")],
        50.0,
        false,
        1000.0,
    );
    let b = record(
        1,
        &[ev(InfractionKind::CollisionLayout, "b")],
        25.0,
        false,
        1000.0,
    );
    let g = GlobalRecord::compute(&[a, b]);
    assert!((g.infractions.collisions_layout - 6.0).abs() < 1e-9);
}

#[test]
fn outside_lanes_ten_percent() {
    let mut e = ev(InfractionKind::OutsideRouteLanes, "out");
    e.percentage = Some(Percent(10.0));
    let r = record(0, &[e], 100.0, true, 100.0);
    assert!((r.scores.score_penalty.0 - 0.9).abs() < 1e-12);
    assert!((r.scores.score_composed.0 - 90.0).abs() < 1e-9);
}

#[test]
fn failure_statuses() {
    let dev = record(
        0,
        &[ev(InfractionKind::RouteDeviation, "d")],
        20.0,
        false,
        1.0,
    );
    assert_eq!(
        dev.status.as_str(),
        "Failed - Agent deviated from the route"
    );
    let blk = record(
        0,
        &[ev(InfractionKind::VehicleBlocked, "b")],
        20.0,
        false,
        1.0,
    );
    assert_eq!(blk.status.as_str(), "Failed - Agent got blocked");
    assert_eq!(blk.scores.score_penalty.0, 1.0);
    let to = record(
        0,
        &[ev(InfractionKind::RouteTimeout, "x")],
        20.0,
        false,
        1.0,
    );
    assert_eq!(to.status.as_str(), "Failed - Agent timed out");
    assert_eq!(
        to.infractions.route_timeout,
        vec!["Route timeout.".to_string()]
    );
    for s in [
        "Completed",
        "Failed",
        "Failed - Agent crashed",
        "Failed - Simulation crashed",
        "Failed - Agent's sensors were invalid",
        "Something else",
    ] {
        assert_eq!(RouteStatus::parse(s).as_str(), s);
    }
    assert_eq!(
        RouteStatus::parse("Failed - Agent crashed"),
        RouteStatus::AgentCrashed
    );
}

#[test]
fn one_route_file_is_byte_identical_to_pythons() {
    let mut rec = record(0, &[], 100.0, true, 70.71);
    rec.meta = RouteMeta {
        duration_game: 1.5,
        duration_system: 2.25,
        route_length: 70.71,
        fallback_red_lights: 0,
    };
    let mut res = Results::new(1);
    res.upsert(rec);
    assert_eq!(res.to_json(), ONE_ROUTE);
    // And it reads back to the same thing.
    let back = Results::parse(ONE_ROUTE, "one.json".as_ref()).expect("parses");
    assert_eq!(back, res);
}

#[test]
fn red_lights_of_a_fallback_are_in_meta_only_when_there_are_any() {
    let mut rec = record(0, &[], 100.0, true, 70.71);
    rec.meta.fallback_red_lights = 2;
    let mut res = Results::new(1);
    res.upsert(rec);
    let json = res.to_json();
    assert!(json.contains("\"fallback_red_lights\": 2"), "{json}");
    let back = Results::parse(&json, "one.json".as_ref()).expect("parses");
    assert_eq!(back.records[0].meta.fallback_red_lights, 2);
    // A leaderboard file (no such key) reads as none.
    let lb = Results::parse(ONE_ROUTE, "one.json".as_ref()).expect("parses");
    assert_eq!(lb.records[0].meta.fallback_red_lights, 0);
}

/// Keys and nesting of a JSON value, leaves replaced by their JSON type.
fn shape(v: &Value) -> Value {
    match v {
        Value::Object(m) => Value::Object(m.iter().map(|(k, v)| (k.clone(), shape(v))).collect()),
        Value::Array(a) => Value::Array(a.iter().take(1).map(shape).collect()),
        Value::String(_) => "string".into(),
        Value::Number(_) => "number".into(),
        Value::Bool(_) => "bool".into(),
        Value::Null => "null".into(),
    }
}

#[test]
fn golden_shape_of_a_failed_run() {
    // §1.9's layout, written out by hand: a failed run of two routes.
    let golden: Value = serde_json::from_str(
        r#"{
        "_checkpoint": {
            "global_record": {
                "index": -1, "route_id": -1, "status": "Failed",
                "infractions": {"collisions_layout": 0, "collisions_pedestrian": 0,
                    "collisions_vehicle": 0, "outside_route_lanes": 0, "red_light": 0,
                    "route_dev": 0, "route_timeout": 0, "stop_infraction": 0,
                    "vehicle_blocked": 0},
                "scores": {"score_composed": 0, "score_penalty": 0, "score_route": 0},
                "scores_std_dev": {"score_composed": 0, "score_penalty": 0, "score_route": 0},
                "meta": {"exceptions": [["RouteScenario_0", 0, "Failed"]],
                    "total_length": 0, "duration_game": 0, "duration_system": 0}
            },
            "progress": [2, 2],
            "records": [{
                "index": 0, "route_id": "RouteScenario_0", "status": "Failed",
                "infractions": {"collisions_layout": ["m"], "collisions_pedestrian": ["m"],
                    "collisions_vehicle": ["m"], "outside_route_lanes": ["m"], "red_light": ["m"],
                    "route_dev": ["m"], "route_timeout": ["m"], "stop_infraction": ["m"],
                    "vehicle_blocked": ["m"]},
                "scores": {"score_composed": 0, "score_penalty": 0, "score_route": 0},
                "meta": {"duration_game": 0, "duration_system": 0, "route_length": 0}
            }]
        },
        "sensors": ["carla_camera"],
        "values": ["0.000"],
        "labels": ["Avg. driving score"],
        "entry_status": "Finished with agent errors",
        "eligible": true
    }"#,
    )
    .expect("literal parses");
    let all: Vec<Infraction> = InfractionKind::ALL
        .iter()
        .map(|k| {
            let mut e = ev(*k, "m");
            e.percentage = Some(Percent(5.0));
            e
        })
        .collect();
    let mut res = Results::new(2);
    res.sensors = vec!["carla_camera".into()];
    res.upsert(record(1, &[], 100.0, true, 10.0));
    res.upsert(record(0, &all, 50.0, false, 10.0));
    let v: Value = serde_json::from_str(&res.to_json()).expect("our JSON parses");
    assert_eq!(shape(&v), shape(&golden));
    // Blocked is the last failure named: an "Agent" status.
    assert_eq!(res.records[0].status.as_str(), "Failed - Agent got blocked");
    assert_eq!(res.entry_status, "Finished with agent errors");
    assert_eq!(v["labels"].as_array().unwrap().len(), 12);
    assert_eq!(v["labels"][8], "Off-road infractions");
    assert_eq!(v["values"].as_array().unwrap().len(), 12);
}

#[test]
fn incomplete_run_is_not_eligible() {
    let mut res = Results::new(3);
    res.upsert(record(0, &[], 100.0, true, 10.0));
    assert_eq!(res.progress, [1, 3]);
    assert_eq!(res.entry_status, "Finished with missing data");
    assert!(!res.eligible);
    let empty = Results::new(3).to_value();
    assert_eq!(empty["_checkpoint"]["global_record"], serde_json::json!({}));
    assert_eq!(empty["values"], serde_json::json!([]));
}

#[test]
fn write_read_upsert_merge() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("out/results.json");
    let recs = three();
    let mut a = Results::read_or_new(&path, 3).expect("new");
    a.upsert(recs[2].clone());
    a.upsert(recs[0].clone());
    a.write(&path).expect("writes");
    let names: Vec<_> = std::fs::read_dir(path.parent().unwrap())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(names, vec!["results.json".to_string()], "no temporary left");
    let mut b = Results::read(&path).expect("reads");
    assert_eq!(b, a);
    assert_eq!(
        b.records.iter().map(|r| r.index).collect::<Vec<_>>(),
        [0, 2]
    );
    assert!(b.record(1).is_none() && b.record(2).is_some());
    // Replace route 0 (a rerun) and add route 1: global recomputed.
    let mut rerun = recs[0].clone();
    rerun.scores.score_composed = Percent(50.0);
    b.upsert(rerun);
    b.upsert(recs[1].clone());
    assert_eq!(b.records.len(), 3);
    assert_eq!(b.records[0].scores.score_composed.0, 50.0);
    assert!((b.global_record.as_ref().unwrap().scores.score_composed.0 - 50.0).abs() < 1e-12);
    assert!(b.eligible);

    // Merge two shards in any order: records by index, same bytes.
    let mut s1 = Results::new(3);
    s1.upsert(recs[1].clone());
    let mut s2 = Results::new(3);
    s2.upsert(recs[2].clone());
    s2.upsert(recs[0].clone());
    let m = merge(&[s1.clone(), s2.clone()]);
    let n = merge(&[s2, s1]);
    assert_eq!(m.to_json(), n.to_json());
    assert_eq!(
        m.records.iter().map(|r| r.index).collect::<Vec<_>>(),
        [0, 1, 2]
    );
    let mut whole = Results::new(3);
    for r in three() {
        whole.upsert(r);
    }
    assert_eq!(m.to_json(), whole.to_json());
    assert_eq!(m.entry_status, "Finished");

    // A file that is not a results file: a clear error naming it.
    std::fs::write(&path, "{\"x\": 1}").unwrap();
    let err = Results::read(&path).unwrap_err().to_string();
    assert!(
        err.contains("results.json") && err.contains("_checkpoint"),
        "{err}"
    );
}

#[test]
fn summary_lists_routes_and_rates() {
    let mut res = Results::new(3);
    for r in three() {
        res.upsert(r);
    }
    let md = summary_markdown(&res);
    assert!(
        md.contains("| 0 | RouteScenario_0 | Failed | 33.60 | 80.00 | 0.420 | 0 | 1 | 0 | 1 |"),
        "{md}"
    );
    assert!(
        md.contains("| 1 | RouteScenario_1 | Completed | 100.00 | 100.00 | 1.000 |"),
        "{md}"
    );
    assert!(
        md.contains(
            "| all | mean ± std | Failed | 44.53 ± 50.89 | 60.00 ± 52.92 | 0.673 ± 0.297 |"
        ),
        "{md}"
    );
    assert!(md.contains("| Collisions with vehicles | 12.500 |"), "{md}");
    assert!(md.contains("- 2 RouteScenario_2: Failed"), "{md}");
}
