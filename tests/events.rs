//! Scripted events: the scenario file format, the seeded generator, and each kind of
//! event run in a real `sumo` on town05 with a scripted constant-speed ego (moved by
//! moveToXY along the dense route every tick).

use std::collections::BTreeMap;
use tat_sumo::geom::Point2;
use tat_sumo::net::Net;
use tat_sumo::scenario::events::*;
use tat_sumo::scenario::{plan_route, Coords, PlanOptions, PlannedRoute, RouteFile};
use tat_sumo::sim::events::EventRunner;
use tat_sumo::traci::vehicle::{AddVehicle, KeepRoute, MoveToXY};
use tat_sumo::traci::{person, route, trafficlight, vehicle, Sumo, SumoConfig};
use tat_sumo::units::Radians;

const DT: f64 = 0.05;

fn net_path() -> std::path::PathBuf {
    super::util::root().join("sumo-nets/town05.net.xml")
}

fn town05() -> Net {
    Net::from_file(net_path()).unwrap()
}

fn short_route(net: &Net, id: &str) -> PlannedRoute {
    let f = RouteFile::read(
        &super::util::root().join("routes/town05_short.xml"),
        Coords::Net,
    )
    .unwrap();
    let r = f.routes.iter().find(|r| r.id == id).unwrap();
    plan_route(net, r, &PlanOptions::default()).unwrap()
}

/// The dense route's point and yaw at arc length `s` (linear between points).
fn along(route: &PlannedRoute, s: f64) -> (Point2, f64) {
    let d = &route.dense;
    let k = d.partition_point(|q| q.s < s).clamp(1, d.len() - 1);
    let (a, b) = (d[k - 1], d[k]);
    let t = if b.s > a.s {
        ((s - a.s) / (b.s - a.s)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a.p + (b.p - a.p) * t, a.yaw)
}

/// What the test saw of one actor at one tick.
#[derive(Clone, Debug, PartialEq)]
struct Seen {
    p: Point2,
    speed: f64,
    lane: String,
}

/// One tick: time, the ego's progress and position, the event actors present, the
/// states of the lights asked for.
#[derive(Clone, Debug, PartialEq)]
struct Tick {
    t: f64,
    ego_s: f64,
    ego: Point2,
    actors: BTreeMap<String, Seen>,
    lights: BTreeMap<String, String>,
}

/// Drive `route` at `speed` for `secs` seconds with `specs` running; `phase` pins a
/// traffic light's phase for the whole run (so the ego's light is green).
async fn drive(
    net: &Net,
    route: &PlannedRoute,
    specs: &[ScenarioSpec],
    speed: f64,
    secs: f64,
    phase: Option<(&str, i32)>,
) -> (EventRunner, Vec<Tick>) {
    let mut cfg = SumoConfig::new(net_path());
    cfg.install = Some(super::util::sumo());
    cfg.extra_args = vec!["--collision.action".into(), "none".into()];
    let (_sumo, mut c) = Sumo::start(&cfg).await.expect("sumo starts");
    let mut runner = EventRunner::new(net, route, specs).unwrap();
    let mut edges: Vec<String> = Vec::new();
    for d in &route.dense {
        let e = net.lane_edge(d.lane);
        if e.is_normal() && edges.last() != Some(&e.id) {
            edges.push(e.id.clone());
        }
    }
    c.call(route::add("ego_route", &edges)).await.unwrap();
    c.call(vehicle::add("ego", AddVehicle::on_route("ego_route")))
        .await
        .unwrap();
    c.call(vehicle::set_speed_mode("ego", 0)).await.unwrap();
    if let Some((tls, i)) = phase {
        c.call(trafficlight::set_phase(tls, i)).await.unwrap();
        c.call(trafficlight::set_phase_duration(tls, 1000.0))
            .await
            .unwrap();
    }
    c.step().await.unwrap();
    let lights: Vec<String> = runner
        .events()
        .iter()
        .filter_map(|e| match &e.placement {
            Placement::Approach { ego_link, .. } => ego_link.as_ref().map(|l| l.0.clone()),
            _ => None,
        })
        .collect();
    let mut log = Vec::new();
    let mut t = DT;
    let mut s = 0.0;
    while t < secs {
        let (p, yaw) = along(route, s);
        let ids: Vec<(String, bool)> = runner
            .events()
            .iter()
            .flat_map(|e| {
                let ped = e.spec.kind == EventKind::PedestrianCrossing;
                e.actors.iter().map(move |a| (a.clone(), ped))
            })
            .collect();
        let mut b = c.batch();
        b.push(vehicle::move_to_xy(
            "ego",
            MoveToXY::new(p.x, p.y, Radians(yaw).to_nav_heading().0, KeepRoute::EXACT),
        ));
        b.push(vehicle::set_speed("ego", speed));
        runner.tick(&mut b, s, t);
        let gets: Vec<_> = ids
            .iter()
            .map(|(id, ped)| {
                if *ped {
                    (
                        b.push(person::position(id)),
                        b.push(person::speed(id)),
                        b.push(person::lane_id(id)),
                    )
                } else {
                    (
                        b.push(vehicle::position(id)),
                        b.push(vehicle::speed(id)),
                        b.push(vehicle::lane_id(id)),
                    )
                }
            })
            .collect();
        let lh: Vec<_> = lights
            .iter()
            .map(|l| b.push(trafficlight::state(l)))
            .collect();
        b.step();
        let mut r = b.send().await.unwrap();
        let mut tick = Tick {
            t,
            ego_s: s,
            ego: p,
            actors: BTreeMap::new(),
            lights: BTreeMap::new(),
        };
        for ((id, _), (hp, hs, hl)) in ids.iter().zip(gets) {
            if let (Ok(p), Ok(speed), Ok(lane)) = (r.get(hp), r.get(hs), r.get(hl)) {
                if p.x.abs() < 1e6 {
                    tick.actors.insert(id.clone(), Seen { p, speed, lane });
                }
            }
        }
        for (l, h) in lights.iter().zip(lh) {
            tick.lights.insert(l.clone(), r.get(h).unwrap());
        }
        log.push(tick);
        t += DT;
        s = (s + speed * DT).min(route.length.0);
    }
    (runner, log)
}

fn block_on<F: std::future::Future>(f: F) -> F::Output {
    tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap()
        .block_on(f)
}

/// The phase of `tls`'s first program whose state has `a` at link `ia` and `b` at
/// link `ib` (chars as SUMO writes them).
fn phase_with(net: &Net, tls: &str, ia: u32, a: &[char], ib: u32, b: &[char]) -> i32 {
    let prog = &net.traffic_light(net.tls_by_id(tls).unwrap()).programs[0];
    prog.phases
        .iter()
        .position(|ph| {
            let c: Vec<char> = ph.state.chars().collect();
            a.contains(&c[ia as usize]) && b.contains(&c[ib as usize])
        })
        .unwrap_or_else(|| panic!("{tls}: no phase with {a:?} at {ia} and {b:?} at {ib}"))
        as i32
}

// --- data ------------------------------------------------------------------------------

const ROUTE_FILE: &str = r#"<?xml version="1.0"?>
<routes>
  <route id="0" town="town05">
    <waypoint x="841.250" y="688.205" z="0.0"/>
    <waypoint x="841.250" y="530.700" z="0.0"/>
    <scenario kind="pedestrian_crossing" at_m="40" ahead_m="30" side="left"/>
    <scenario kind="hard_braking_leader" at_m="10" decel="7.5"/>
  </route>
  <route id="1" town="town05">
    <waypoint x="546.0" y="261.6" z="0.0"/>
    <waypoint x="451.3" y="594.8" z="0.0"/>
    <scenario kind="oncoming_left_turn" at_m="100" count="3" headway_s="1.5"/>
  </route>
  <route id="2" town="town05">
    <waypoint x="546.0" y="261.6" z="0.0"/>
    <waypoint x="451.3" y="594.8" z="0.0"/>
  </route>
</routes>
"#;

#[test]
fn scenarios_in_a_route_file_are_read_and_written_back() {
    let map = parse_scenarios(ROUTE_FILE, "r.xml").unwrap();
    assert_eq!(map.keys().collect::<Vec<_>>(), ["0", "1"]);
    let r0 = &map["0"];
    // Sorted by trigger.
    assert_eq!(r0[0].kind, EventKind::HardBrakingLeader);
    assert_eq!(r0[0].trigger_s, 10.0);
    assert_eq!(r0[0].params.decel, 7.5);
    assert_eq!(r0[0].params.ahead_m, 22.0, "default kept");
    assert_eq!(r0[1].kind, EventKind::PedestrianCrossing);
    assert_eq!(
        (r0[1].params.ahead_m, r0[1].params.side),
        (30.0, Side::Left)
    );
    assert_eq!(map["1"][0].params.count, 3);
    assert_eq!(map["1"][0].params.headway_s, 1.5);
    // A scenario file of the same events reads back the same.
    let text = scenarios_xml(&map);
    assert!(text.contains("<scenarios>"), "{text}");
    assert_eq!(parse_scenarios(&text, "s.xml").unwrap(), map);
    // The route file itself still reads as a leaderboard route file.
    let rf = RouteFile::parse(ROUTE_FILE, "r.xml", Coords::Net).unwrap();
    assert_eq!(rf.routes.len(), 3);
    assert_eq!(rf.routes[0].keypoints.len(), 2);
}

#[test]
fn bad_scenarios_are_named_by_file_line_kind_and_attribute() {
    let bad = |body: &str| {
        let text = format!("<routes>\n<route id=\"7\">\n{body}\n</route>\n</routes>");
        parse_scenarios(&text, "bad.xml").unwrap_err().to_string()
    };
    let e = bad(r#"<scenario kind="meteor_strike" at_m="3"/>"#);
    assert!(
        e.starts_with(
            "bad.xml:3:1: <scenario kind=\"meteor_strike\">: attribute \"kind\": expected one of"
        ),
        "{e}"
    );
    assert!(
        e.contains("found \"meteor_strike\"") && e.contains("red_light_runner"),
        "{e}"
    );
    let e = bad(r#"<scenario kind="red_light_runner" at_m="3" decel="9"/>"#);
    assert!(e.starts_with("bad.xml:3:1:"), "{e}");
    assert!(
        e.contains("attribute \"decel\": expected one of the attributes kind, at_m,"),
        "{e}"
    );
    let e = bad(r#"<scenario kind="red_light_runner"/>"#);
    assert!(
        e.contains("attribute \"at_m\": missing required attribute"),
        "{e}"
    );
    let e = bad(r#"<scenario kind="hard_braking_leader" at_m="-4"/>"#);
    assert!(
        e.contains("attribute \"at_m\": expected a non-negative number, found \"-4\""),
        "{e}"
    );
    let e = bad(r#"<scenario kind="pedestrian_crossing" at_m="4" side="up"/>"#);
    assert!(
        e.contains("attribute \"side\": expected right or left, found \"up\""),
        "{e}"
    );
    let e = parse_scenarios("<nope/>", "x.xml").unwrap_err().to_string();
    assert!(e.starts_with("x.xml:1:1:") && e.contains("<nope>"), "{e}");
}

#[test]
fn generator_is_seeded_and_places_each_kind_where_it_fits() {
    let net = town05();
    let f = RouteFile::read(
        &super::util::root().join("routes/town05_short.xml"),
        Coords::Net,
    )
    .unwrap();
    let mut kinds = std::collections::BTreeSet::new();
    let mut differs = false;
    for spec in &f.routes {
        let r = plan_route(&net, spec, &PlanOptions::default()).unwrap();
        let a = place_events(&net, &r, 7, 8.0);
        assert_eq!(a, place_events(&net, &r, 7, 8.0), "route {}", r.id);
        differs |= a != place_events(&net, &r, 8, 8.0);
        assert!(!a.is_empty(), "route {}: nothing placed", r.id);
        assert!(a.windows(2).all(|w| w[0].trigger_s <= w[1].trigger_s));
        let runner = EventRunner::new(&net, &r, &a).unwrap();
        for ev in runner.events() {
            kinds.insert(ev.spec.kind);
            assert!(ev.actors.iter().all(|id| is_event_actor(id)));
            match (&ev.placement, ev.spec.kind) {
                (
                    Placement::Walker {
                        edge, conflict_s, ..
                    },
                    EventKind::PedestrianCrossing,
                ) => {
                    let e = &net.edges()[net.edge_by_id(edge).unwrap().index()];
                    assert!(net.lane(e.lanes[0]).is_pedestrian_only());
                    assert!((conflict_s - ev.spec.trigger_s - 35.0).abs() < 1.5);
                }
                (
                    Placement::Approach {
                        ego_link, lanes, ..
                    },
                    EventKind::RedLightRunner,
                ) => {
                    assert!(ego_link.is_some() && lanes[0].link.is_some());
                }
                (Placement::Approach { entry_s, .. }, EventKind::OncomingLeftTurn) => {
                    assert!((entry_s - ev.spec.trigger_s - 40.0).abs() < 1e-6);
                }
                (Placement::Leader { insert_s, .. }, EventKind::HardBrakingLeader) => {
                    assert!((insert_s - ev.spec.trigger_s - 22.0).abs() < 1.5);
                }
                (p, k) => panic!("{k}: {p:?}"),
            }
        }
    }
    assert!(differs, "another seed changes some route's events");
    assert_eq!(kinds.len(), 4, "every kind fits somewhere: {kinds:?}");
    // No density, no events.
    let r = short_route(&net, "4");
    assert!(place_events(&net, &r, 7, 0.0).is_empty());
}

#[test]
fn runner_commands_are_a_function_of_progress_and_time() {
    let net = town05();
    let r = short_route(&net, "4");
    let specs = place_events(&net, &r, 3, 10.0);
    let run = || {
        let mut runner = EventRunner::new(&net, &r, &specs).unwrap();
        let mut all = Vec::new();
        for k in 0..1600 {
            let t = k as f64 * DT;
            all.push(runner.commands((t * 9.0).min(r.length.0), t));
        }
        (all, runner.busy())
    };
    let (a, busy) = run();
    assert_eq!(a, run().0);
    assert!(!busy, "every event finished or was skipped");
    let n: usize = a.iter().map(Vec::len).sum();
    assert!(n > 100, "{n} commands");
    assert!(a.iter().flatten().all(|c| is_event_actor(c.id())));
}

// --- in SUMO ----------------------------------------------------------------------------

#[test]
fn pedestrian_steps_out_in_front_of_the_ego() {
    let net = town05();
    let r = short_route(&net, "4");
    let spec = ScenarioSpec::new(EventKind::PedestrianCrossing, 125.0);
    let v = 8.0;
    let (runner, log) = block_on(drive(&net, &r, &[spec], v, 26.0, None));
    let ev = &runner.events()[0];
    let Placement::Walker {
        conflict,
        conflict_s,
        start,
        ..
    } = ev.placement
    else {
        panic!()
    };
    let id = &ev.actors[0];
    let lane = r.dense[r.dense.partition_point(|d| d.s < conflict_s)].lane;
    let half = net.lane(lane).width.0 / 2.0;
    // It appears on the sidewalk beside the ego's lane, ~35 m ahead of the ego.
    let k = log.iter().position(|t| t.actors.contains_key(id)).unwrap();
    let first = &log[k];
    // (In the step it is inserted SUMO shows it at its own spot by the sidewalk, a few
    // metres off, never nearer the road; a tick later it is where it is put.)
    let p0 = first.actors[id].p;
    assert!((p0 - start).norm() < 3.5, "{p0:?} vs {start:?}");
    assert!(net.project_onto(lane, p0).distance >= net.project_onto(lane, start).distance - 0.1);
    // (The first placement takes effect over two steps.)
    let next = &log[k + 2].actors[id];
    assert!((next.p - start).norm() < 0.2, "{next:?} vs {start:?}");
    assert!(
        (30.0..=36.0).contains(&(conflict_s - first.ego_s)),
        "{}",
        conflict_s - first.ego_s
    );
    // It walks into the ego's lane while the ego is still short of it, ~lead_s (0.5 s)
    // before the ego gets there.
    let inside = log
        .iter()
        .find(|t| {
            t.actors
                .get(id)
                .is_some_and(|a| net.project_onto(lane, a.p).distance < half)
        })
        .expect("the walker enters the ego's lane");
    assert!(inside.ego_s < conflict_s);
    let centre = log
        .iter()
        .find(|t| {
            t.actors
                .get(id)
                .is_some_and(|a| (a.p - start).norm() >= (conflict - start).norm())
        })
        .unwrap();
    let lead = (conflict_s - centre.ego_s) / v;
    assert!(
        (0.3..=0.8).contains(&lead),
        "reached the lane centre {lead:.2} s before the ego"
    );
    // When the ego gets there, the walker is in front of it, within its width.
    let at = log.iter().find(|t| t.ego_s >= conflict_s).unwrap();
    let w = &at.actors[id];
    assert!(net.project_onto(lane, w.p).distance < 0.9 + 0.3, "{w:?}");
}

#[test]
fn hard_braking_leader_brakes_hard_in_front_of_the_ego() {
    let net = town05();
    let r = short_route(&net, "6");
    let spec = ScenarioSpec::new(EventKind::HardBrakingLeader, 45.0);
    let v = 9.0;
    let (runner, log) = block_on(drive(&net, &r, &[spec], v, 18.0, None));
    let ev = &runner.events()[0];
    let id = &ev.actors[0];
    let Placement::Leader { lane, .. } = &ev.placement else {
        panic!()
    };
    let seen: Vec<(&Tick, &Seen)> = log
        .iter()
        .filter_map(|t| t.actors.get(id).map(|a| (t, a)))
        .collect();
    let (t0, a0) = seen[0];
    // Inserted ~22 m ahead of the ego on its lane, at its speed.
    assert_eq!(&a0.lane, lane);
    let gap = (a0.p - t0.ego).norm();
    assert!((19.0..=25.0).contains(&gap), "gap {gap:.1}");
    assert!((a0.speed - v).abs() < 0.5, "{a0:?}");
    // Cruises, then brakes at ~8 m/s² to a stop.
    let decel: Vec<f64> = seen
        .windows(2)
        .map(|w| (w[0].1.speed - w[1].1.speed) / DT)
        .collect();
    let max = decel.iter().cloned().fold(0.0, f64::max);
    assert!((7.0..=9.0).contains(&max), "max decel {max:.2}");
    let braking_from = seen
        .windows(2)
        .position(|w| w[0].1.speed - w[1].1.speed > 1.0 * DT)
        .unwrap();
    let tb = seen[braking_from].0.t - t0.t;
    assert!(
        (2.5..=3.5).contains(&tb),
        "brakes {tb:.2} s after insertion"
    );
    let stop = seen.iter().find(|(_, a)| a.speed < 0.01).expect("stops");
    let tstop = stop.0.t - seen[braking_from].0.t;
    assert!((0.9..=1.5).contains(&tstop), "stops in {tstop:.2} s");
    // ... and stays stopped for hold_s.
    assert!(seen
        .iter()
        .filter(|(t, _)| t.t > stop.0.t && t.t < stop.0.t + 3.5)
        .all(|(_, a)| a.speed < 0.01));
}

#[test]
fn red_light_runner_crosses_on_red_as_the_ego_arrives() {
    let net = town05();
    let r = short_route(&net, "4");
    let spec = ScenarioSpec::new(EventKind::RedLightRunner, 248.0);
    let runner = EventRunner::new(&net, &r, &[spec]).unwrap();
    let Placement::Approach {
        entry_s,
        lanes,
        ego_link,
        ..
    } = runner.events()[0].placement.clone()
    else {
        panic!()
    };
    let (tls, ego_i) = ego_link.unwrap();
    let (rtls, run_i) = lanes[0].link.clone().unwrap();
    assert_eq!(tls, rtls);
    // The ego has green: the crossing approach has red.
    let phase = phase_with(&net, &tls, ego_i, &['G', 'g'], run_i, &['r']);
    let v = 9.0;
    let (runner, log) = block_on(drive(&net, &r, &[spec], v, 36.0, Some((&tls, phase))));
    let id = &runner.events()[0].actors[0];
    // The tick where the runner's front has passed its stop line (off its approach lane).
    let k = log
        .iter()
        .position(|t| t.actors.get(id).is_some_and(|a| a.lane != lanes[0].id))
        .expect("the runner enters the junction");
    assert_eq!(
        log[k - 1].actors[id].lane,
        lanes[0].id,
        "came from its approach"
    );
    let state: Vec<char> = log[k - 1].lights[&tls].chars().collect();
    assert_eq!(state[run_i as usize], 'r', "its light was red");
    assert!(log[k].actors[id].speed > 10.0, "did not slow for it");
    // Timed with the ego: it crosses lead_s (1 s) before the ego reaches its line.
    let ego_at = log.iter().find(|t| t.ego_s >= entry_s).unwrap().t;
    let dt = ego_at - log[k].t;
    assert!(
        (0.4..=1.6).contains(&dt),
        "runner {dt:.2} s ahead of the ego"
    );
}

#[test]
fn oncoming_traffic_meets_the_unprotected_left_turn() {
    let net = town05();
    let r = short_route(&net, "4");
    let spec = ScenarioSpec::new(EventKind::OncomingLeftTurn, 41.0);
    let runner = EventRunner::new(&net, &r, &[spec]).unwrap();
    let Placement::Approach {
        entry_s,
        lanes,
        ego_link,
        ..
    } = runner.events()[0].placement.clone()
    else {
        panic!()
    };
    let (tls, ego_i) = ego_link.unwrap();
    let (_, onc_i) = lanes[0].link.clone().unwrap();
    // Unprotected: the ego's left turn yields ('g') while the oncoming goes ('G').
    let phase = phase_with(&net, &tls, ego_i, &['g'], onc_i, &['G']);
    let v = 8.0;
    let (runner, log) = block_on(drive(&net, &r, &[spec], v, 20.0, Some((&tls, phase))));
    let ego_at = log.iter().find(|t| t.ego_s >= entry_s).unwrap().t;
    for (k, id) in runner.events()[0].actors.iter().enumerate() {
        let i = log
            .iter()
            .position(|t| {
                t.actors
                    .get(id)
                    .is_some_and(|a| !lanes.iter().any(|l| l.id == a.lane))
            })
            .unwrap_or_else(|| panic!("{id} enters the junction"));
        assert!(lanes.iter().any(|l| l.id == log[i - 1].actors[id].lane));
        let off = log[i].t - ego_at;
        let want = k as f64 * 2.0;
        assert!(
            (off - want).abs() < 0.8,
            "{id}: {off:.2} s after the ego, want {want}"
        );
    }
}

#[test]
fn same_seed_same_actor_positions() {
    let net = town05();
    let r = short_route(&net, "4");
    let specs = place_events(&net, &r, 11, 10.0);
    assert!(specs.len() >= 2, "{specs:?}");
    let (_, a) = block_on(drive(&net, &r, &specs, 9.0, 40.0, None));
    let (_, b) = block_on(drive(&net, &r, &specs, 9.0, 40.0, None));
    let seen = a.iter().filter(|t| !t.actors.is_empty()).count();
    assert!(seen > 100, "actors seen in {seen} ticks");
    assert_eq!(a, b);
}
