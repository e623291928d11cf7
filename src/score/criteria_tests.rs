//! Criteria on synthetic worlds over the hand-written `tests/fixtures/net/tiny.net.xml`:
//! a two-lane approach W→J (x 0..92) into a signalised junction J (x 92..108), on to
//! JE (x 108..200, car lane JE_1 at y = −1.6 beside the sidewalk JE_0 at y = −4.8).
//! The route runs WJ_0 → :J_0_0 → JE_1.

use super::criteria::*;
use super::penalty::InfractionKind;
use super::record::RouteStatus;
use crate::geom::{Point2, Pose2};
use crate::net::Net;
use crate::scenario::{plan_route, Keypoint, PlanOptions, PlannedRoute, RouteSpec};
use crate::units::{Meters, Seconds};
use crate::world::{Actor, ActorKind, Ego, World};
use std::collections::BTreeMap;

const TINY: &str = include_str!("../../tests/fixtures/net/tiny.net.xml");
const DT: f64 = 0.05;

fn tiny() -> Net {
    Net::from_str(TINY, "tiny.net.xml").expect("fixture parses")
}

/// The tiny net with the light removed and J made a `priority_stop` whose links are
/// stop-controlled (`s`), as netconvert writes minor-road stops.
fn tiny_stop() -> Net {
    let text = TINY
        .replace(" tl=\"J\" linkIndex=\"0\"", "")
        .replace(" tl=\"J\" linkIndex=\"1\"", "")
        .replace("type=\"traffic_light\"", "type=\"priority_stop\"")
        .replace("state=\"O\"", "state=\"s\"");
    Net::from_str(&text, "tiny-stop.net.xml").expect("variant parses")
}

fn spec() -> RouteSpec {
    let kp = |x, y| Keypoint {
        x,
        y,
        z: 0.0,
        yaw_deg: None,
    };
    RouteSpec {
        id: "7".into(),
        town: "tiny".into(),
        keypoints: vec![kp(10.0, -4.8), kp(190.0, -1.6)],
        weather: BTreeMap::new(),
        line: 1,
    }
}

fn route(net: &Net) -> PlannedRoute {
    let r = plan_route(net, &spec(), &PlanOptions::default()).expect("route plans");
    assert!(r.length.0 > 170.0 && r.length.0 < 185.0, "{}", r.length.0);
    r
}

fn world(time: f64, pose: Pose2, speed: f64, lights: &str) -> World {
    World {
        time: Seconds(time),
        ego: Ego {
            pose,
            speed,
            length: 4.5,
            width: 2.0,
            height: 1.5,
        },
        actors: Vec::new(),
        lights: [("J".to_string(), lights.to_string())].into(),
    }
}

/// The pose at arc length `s` along the dense route, moved `lateral` metres left.
fn on_route(r: &PlannedRoute, s: f64, lateral: f64) -> Pose2 {
    let i = r
        .dense
        .partition_point(|d| d.s <= s)
        .clamp(1, r.dense.len() - 1);
    let (a, b) = (&r.dense[i - 1], &r.dense[i]);
    let t = ((s - a.s) / (b.s - a.s).max(1e-9)).clamp(0.0, 1.0);
    let p = a.p + (b.p - a.p) * t;
    let yaw = a.yaw;
    Pose2::new(p.x - yaw.sin() * lateral, p.y + yaw.cos() * lateral, yaw)
}

fn actor(id: &str, kind: ActorKind, at: Point2) -> Actor {
    Actor {
        id: id.into(),
        kind,
        type_id: "bg_sedan".into(),
        pose: Pose2::new(at.x, at.y, 0.0),
        speed: 0.0,
        length: 4.0,
        width: 1.8,
        height: 1.5,
    }
}

/// Drive the whole route at `speed`, `lights` fixed; every infraction and the end.
fn drive(
    net: &Net,
    r: &PlannedRoute,
    speed: f64,
    lights: &str,
) -> (
    Vec<super::Infraction>,
    Option<RouteStatus>,
    super::RouteRecord,
) {
    let mut c = RouteCriteria::new(net, r);
    let mut all = Vec::new();
    let mut end = None;
    let mut s = 0.0;
    let mut t = 0.0;
    while end.is_none() && t < 1000.0 {
        let out = c.tick(&world(t, on_route(r, s, 0.0), speed, lights));
        all.extend(out.infractions);
        end = out.terminate;
        s = (s + speed * DT).min(r.length.0);
        t += DT;
    }
    let rec = c.finish(super::FinishInfo {
        index: 0,
        route_length: Meters(spec().keypoint_length()),
        duration_system: Seconds(1.0),
        failure: None,
    });
    (all, end, rec)
}

#[test]
fn clean_drive_completes_with_full_score() {
    let net = tiny();
    let r = route(&net);
    let (inf, end, rec) = drive(&net, &r, 10.0, "GG");
    assert!(inf.is_empty(), "{inf:?}");
    assert_eq!(end, Some(RouteStatus::Completed));
    assert_eq!(rec.status.as_str(), "Completed");
    assert_eq!(rec.route_id, "RouteScenario_7");
    assert_eq!(rec.scores.score_route.0, 100.0);
    assert_eq!(rec.scores.score_penalty.0, 1.0);
    assert_eq!(rec.scores.score_composed.0, 100.0);
    assert!(rec.meta.duration_game > 16.0 && rec.meta.duration_game < 19.0);
}

#[test]
fn route_completion_tracks_progress() {
    let net = tiny();
    let r = route(&net);
    let mut rc = RouteCompletion::default();
    for k in 0..=90 {
        rc.tick(
            &world(k as f64 * DT, on_route(&r, k as f64, 0.0), 10.0, "GG"),
            &r,
        );
    }
    // Passed points: the one just behind the ego (s = 90 − a little).
    let want = 100.0 * r.dense[rc.current_index()].s / r.length.0;
    assert_eq!(rc.percentage().0, want);
    assert!(
        (want - 100.0 * 89.0 / r.length.0).abs() < 100.0 * 1.01 / r.length.0,
        "{want}"
    );
    assert!(!rc.completed());
}

#[test]
fn red_light_counts_on_red_not_on_green_or_yellow() {
    let net = tiny();
    let r = route(&net);
    let (inf, end, rec) = drive(&net, &r, 10.0, "rr");
    let red: Vec<_> = inf
        .iter()
        .filter(|i| i.kind == InfractionKind::RedLight)
        .collect();
    assert_eq!(red.len(), 1, "{inf:?}");
    assert_eq!(
        red[0].message,
        "Agent ran a red light J at (x=92.0, y=-4.8, z=0.0)"
    );
    // Crossed at x = 92 with the bumper 2.25 m ahead of the centre: about 90/10 s.
    assert!(
        (red[0].time - (92.0 - 10.0 - 2.25) / 10.0).abs() < 0.2,
        "{}",
        red[0].time
    );
    assert_eq!(end, Some(RouteStatus::Completed));
    assert!((rec.scores.score_penalty.0 - 0.7).abs() < 1e-12);
    assert!((rec.scores.score_composed.0 - 70.0).abs() < 1e-9);

    for lights in ["GG", "yy", "Gr"] {
        let (inf, _, _) = drive(&net, &r, 10.0, lights);
        assert!(
            inf.iter().all(|i| i.kind != InfractionKind::RedLight),
            "{lights}: {inf:?}"
        );
    }
    // Link 0 (straight, the route's) red while link 1 is green: counted.
    let (inf, _, _) = drive(&net, &r, 10.0, "rG");
    assert_eq!(
        inf.iter()
            .filter(|i| i.kind == InfractionKind::RedLight)
            .count(),
        1
    );
}

#[test]
fn stop_sign_run_once_and_not_after_a_stop() {
    let net = tiny_stop();
    let r = route(&net);
    let (inf, _, rec) = drive(&net, &r, 10.0, "");
    let stops: Vec<_> = inf
        .iter()
        .filter(|i| i.kind == InfractionKind::StopSign)
        .collect();
    assert_eq!(stops.len(), 1, "{inf:?}");
    assert_eq!(
        stops[0].message,
        "Agent ran a stop with id=WJ_0 at (x=92.0, y=-4.8, z=0.0)"
    );
    assert_eq!(rec.infractions.stop_infraction.len(), 1);
    assert!((rec.scores.score_penalty.0 - 0.8).abs() < 1e-12);

    // Same drive, but halting for a second with the bumper 1 m before the line.
    let mut c = RouteCriteria::new(&net, &r);
    let mut n = 0;
    let (mut s, mut t, mut wait) = (0.0, 0.0, 0.0);
    let stop_at = 92.0 - 10.0 - 2.25 - 1.0;
    while s < r.length.0 && t < 100.0 {
        let halted = s >= stop_at && wait < 1.0;
        let speed = if halted { 0.0 } else { 10.0 };
        let out = c.tick(&world(t, on_route(&r, s, 0.0), speed, ""));
        n += out
            .infractions
            .iter()
            .filter(|i| i.kind == InfractionKind::StopSign)
            .count();
        if halted {
            wait += DT;
        } else {
            s += speed * DT;
        }
        t += DT;
    }
    assert_eq!(n, 0);
    // On the lit net there are no stop signs.
    let lit = tiny();
    let (inf, _, _) = drive(&lit, &route(&lit), 10.0, "GG");
    assert!(inf.iter().all(|i| i.kind != InfractionKind::StopSign));
}

#[test]
fn collision_latching() {
    let net = tiny();
    let r = route(&net);
    let mut c = Collisions::new(&net);
    let mut events = Vec::new();
    // Two seconds pushing against veh12 at 0.5 m/s: one event.
    let mut t = 0.0;
    let mut s = 20.0;
    while t < 2.0 {
        let mut w = world(t, on_route(&r, s, 0.0), 0.5, "GG");
        let front = on_route(&r, s + 4.0, 0.0);
        w.actors
            .push(actor("veh12", ActorKind::Vehicle, front.position()));
        events.extend(c.tick(&w, &net));
        t += DT;
        s += 0.5 * DT;
    }
    assert_eq!(events.len(), 1, "{events:?}");
    assert_eq!(events[0].kind, InfractionKind::CollisionVehicle);
    assert!(
        events[0]
            .message
            .starts_with("Agent collided against object with type=vehicle.bg_sedan and id=veh12 at (x=30.0, y=-4.8, z=0.0)"),
        "{}",
        events[0].message
    );
    // Touching veh12 again within MAX_ID_TIME, even 10 m on: ignored (same id).
    let mut w = world(3.0, on_route(&r, 31.0, 0.0), 10.0, "GG");
    w.actors.push(actor(
        "veh12",
        ActorKind::Vehicle,
        on_route(&r, 34.0, 0.0).position(),
    ));
    assert!(c.tick(&w, &net).is_empty());
    // A second actor, a pedestrian, more than 3 m from the first location: a second event.
    let mut w = world(3.5, on_route(&r, 36.0, 0.0), 10.0, "GG");
    let mut p = actor(
        "ped3",
        ActorKind::Pedestrian,
        on_route(&r, 38.0, 0.0).position(),
    );
    p.type_id = "ped_type".into();
    p.length = 0.5;
    p.width = 0.5;
    w.actors.push(p);
    let e = c.tick(&w, &net);
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].kind, InfractionKind::CollisionPedestrian);
    assert!(e[0]
        .message
        .contains("type=walker.pedestrian.ped_type and id=ped3"));
    // No contact: nothing.
    assert!(c
        .tick(&world(3.55, on_route(&r, 50.0, 0.0), 10.0, "GG"), &net)
        .is_empty());
}

#[test]
fn layout_collisions_curb_and_terrain() {
    let net = tiny();
    let r = route(&net);
    let mut c = Collisions::new(&net);
    // On the road (both lanes of WJ): nothing, even straddling them.
    for y in [-4.8, -3.2, -1.6] {
        assert!(c
            .tick(&world(0.0, Pose2::new(40.0, y, 0.0), 5.0, ""), &net)
            .is_empty());
    }
    // Off the right edge of WJ_0 (y < −6.4) by more than the margin, for 2 s: once.
    let mut n = 0;
    for k in 0..40 {
        let w = world(1.0 + k as f64 * DT, Pose2::new(40.0, -7.5, 0.0), 0.0, "");
        for e in c.tick(&w, &net) {
            assert_eq!(e.kind, InfractionKind::CollisionLayout);
            assert!(
                e.message.contains("type=static.terrain and id=0"),
                "{}",
                e.message
            );
            n += 1;
        }
    }
    assert_eq!(n, 1);
    // A corner on the sidewalk JE_0 beside JE_1: the curb.
    let mut c = Collisions::new(&net);
    let e = c.tick(&world(0.0, Pose2::new(150.0, -3.4, 0.0), 5.0, ""), &net);
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(
        e[0].message.contains("type=static.curb"),
        "{}",
        e[0].message
    );
    // Within the margin of JE_1 (corner 0.3 m past its edge): nothing.
    let mut c = Collisions::new(&net);
    assert!(c
        .tick(&world(0.0, Pose2::new(150.0, -2.5, 0.0), 5.0, ""), &net)
        .is_empty());
    // Inside the junction outline, off every lane: nothing.
    assert!(c
        .tick(&world(1.0, Pose2::new(100.0, -3.0, 0.3), 5.0, ""), &net)
        .is_empty());
    let _ = r;
}

#[test]
fn outside_route_lanes_share() {
    let net = tiny();
    let r = route(&net);
    // 18 m of the route (s 20..38) driven 4.6 m right of WJ_0 (3 m beyond its lane edge).
    let mut c = RouteCriteria::new(&net, &r);
    let (mut s, mut t) = (0.0, 0.0);
    let mut end = None;
    while end.is_none() && t < 100.0 {
        let lateral = if (20.0..38.0).contains(&s) { -4.6 } else { 0.0 };
        end = c
            .tick(&world(t, on_route(&r, s, lateral), 10.0, "GG"))
            .terminate;
        s = (s + 10.0 * DT).min(r.length.0);
        t += DT;
    }
    assert_eq!(end, Some(RouteStatus::Completed));
    let rec = c.finish(super::FinishInfo {
        index: 3,
        route_length: Meters(180.0),
        duration_system: Seconds(0.5),
        failure: None,
    });
    assert_eq!(rec.infractions.outside_route_lanes.len(), 1);
    let msg = &rec.infractions.outside_route_lanes[0];
    assert!(
        msg.starts_with("Agent went outside its route lanes for about 18.0 meters ("),
        "{msg}"
    );
    // The share is of the route passed (the end is reached within 10 m of the goal).
    let pct: f64 = msg
        .split_once(" meters (")
        .and_then(|(_, rest)| rest.split_once('%'))
        .map(|(p, _)| p.parse().expect("a number"))
        .expect("a percentage");
    assert!(
        pct > 100.0 * 18.0 / r.length.0 && pct < 100.0 * 18.0 / (r.length.0 - 12.0),
        "{pct}"
    );
    let ip = rec.scores.score_penalty.0;
    // The one layout collision of leaving the road, and the share outside.
    assert_eq!(rec.infractions.collisions_layout.len(), 1);
    assert!(
        (ip - 0.65 * (1.0 - pct / 100.0)).abs() < 1e-4,
        "{ip} vs {pct}"
    );
}

#[test]
fn deviation_at_30_m_not_before() {
    let net = tiny();
    let r = route(&net);
    let mut d = InRoute::default();
    for k in 0..=50 {
        assert!(d
            .tick(
                &world(k as f64 * DT, on_route(&r, k as f64, 0.0), 10.0, ""),
                &r
            )
            .is_none());
    }
    // 29.9 m beside the route: still in it.
    assert!(d
        .tick(&world(3.0, on_route(&r, 50.0, 29.9), 0.0, ""), &r)
        .is_none());
    let e = d
        .tick(&world(3.05, on_route(&r, 50.0, 30.0), 0.0, ""), &r)
        .expect("deviates at 30 m");
    assert_eq!(e.kind, InfractionKind::RouteDeviation);
    assert!(
        e.message
            .starts_with("Agent deviated from the route at (x=60.0, y="),
        "{}",
        e.message
    );
    // Once only.
    assert!(d
        .tick(&world(3.1, on_route(&r, 50.0, 40.0), 0.0, ""), &r)
        .is_none());

    // Through the bundle: the route ends, status names the deviation.
    let mut c = RouteCriteria::new(&net, &r);
    for k in 0..=40 {
        let out = c.tick(&world(
            k as f64 * DT,
            on_route(&r, k as f64 * 0.5, 0.0),
            10.0,
            "",
        ));
        assert!(out.terminate.is_none());
    }
    // Jump 35 m aside without passing another route point.
    let out = c.tick(&world(2.05, on_route(&r, 20.0, 35.0), 0.0, ""));
    assert_eq!(out.terminate, Some(RouteStatus::Deviated));
    let rec = c.finish(super::FinishInfo {
        index: 0,
        route_length: Meters(180.0),
        duration_system: Seconds(0.0),
        failure: None,
    });
    assert_eq!(
        rec.status.as_str(),
        "Failed - Agent deviated from the route"
    );
    assert_eq!(rec.infractions.route_dev.len(), 1);
    // The jump off the road is a layout hit; the deviation itself has no factor.
    let layout = rec.infractions.collisions_layout.len() as i32;
    assert_eq!(layout, 1);
    assert_eq!(
        rec.scores.score_penalty.0,
        0.65f64.powi(layout),
        "{:?}",
        rec.infractions
    );
}

#[test]
fn deviation_by_distance_driven_off_route() {
    let net = tiny();
    let r = route(&net);
    let mut d = InRoute::default();
    // 20 m beside the route (between offroad_min and offroad_max) while advancing:
    // deviation once the advanced route exceeds 30 % of its length.
    let mut fired_at = None;
    for k in 0..170 {
        if d.tick(
            &world(k as f64 * DT, on_route(&r, k as f64, 20.0), 1.0, ""),
            &r,
        )
        .is_some()
        {
            fired_at = Some(k as f64);
            break;
        }
    }
    let at = fired_at.expect("deviation fires");
    let limit = 0.3 * r.length.0;
    assert!(at > limit - 2.0 && at < limit + 2.0, "{at} vs {limit}");
}

#[test]
fn blocked_after_180_s() {
    let mut b = Blocked::default();
    let mut fired = None;
    let mut k = 0u32;
    while fired.is_none() && k < 10_000 {
        let t = k as f64 / 20.0;
        let speed = if k < 20 { 5.0 } else { 0.05 };
        if let Some(e) = b.tick(&world(t, Pose2::new(1.0, 2.0, 0.0), speed, "")) {
            assert_eq!(e.message, "Agent got blocked at (x=1.0, y=2.0, z=0.0)");
            fired = Some(t);
        }
        k += 1;
    }
    // Last moving tick at t = 0.95; blocked at the first tick more than 180 s later.
    let t = fired.expect("blocked fires");
    assert_eq!(t, 181.0);
}

#[test]
fn timeout_at_int_of_route_length() {
    let net = tiny();
    let r = route(&net);
    let mut c = RouteCriteria::new(&net, &r);
    let want = (0.8 * r.length.0 + 5.0).floor();
    assert_eq!(c.timeout().0, want);
    assert_eq!(route_timeout(Meters(100.0)).0, 85.0);
    let mut k = 0u32;
    let start = 10.0;
    let end = loop {
        let t = start + k as f64 * DT;
        // Creeping along (not blocked), never reaching the end.
        let out = c.tick(&world(t, on_route(&r, k as f64 * 0.01, 0.0), 0.2, "GG"));
        if let Some(st) = out.terminate {
            assert_eq!(out.infractions.len(), 1);
            assert_eq!(out.infractions[0].message, "Route timeout.");
            break (st, t);
        }
        k += 1;
    };
    assert_eq!(end.0, RouteStatus::TimedOut);
    assert!(
        end.1 - start > want && end.1 - start <= want + DT + 1e-9,
        "{}",
        end.1
    );
    let rec = c.finish(super::FinishInfo {
        index: 1,
        route_length: Meters(180.0),
        duration_system: Seconds(2.0),
        failure: None,
    });
    assert_eq!(rec.status.as_str(), "Failed - Agent timed out");
    assert_eq!(
        rec.infractions.route_timeout,
        vec!["Route timeout.".to_string()]
    );
    // Crept 0.2 m/s for the whole timeout: RC is the share of the route passed.
    let crept = 0.2 * want;
    let rc = rec.scores.score_route.0;
    assert!(
        (rc - 100.0 * crept / r.length.0).abs() < 100.0 * 1.5 / r.length.0,
        "{rc}"
    );
    assert!((rec.meta.duration_game - (end.1 - start)).abs() < 1e-9);
}

#[test]
fn crash_status_from_the_runner() {
    let net = tiny();
    let r = route(&net);
    let mut c = RouteCriteria::new(&net, &r);
    c.tick(&world(0.0, on_route(&r, 0.0, 0.0), 5.0, "GG"));
    let rec = c.finish(super::FinishInfo {
        index: 0,
        route_length: Meters(180.0),
        duration_system: Seconds(0.1),
        failure: Some(RouteStatus::SimulationCrashed),
    });
    assert_eq!(rec.status.as_str(), "Failed - Simulation crashed");
}

#[test]
fn wrong_direction_after_a_junction() {
    let net = tiny();
    let r = route(&net);
    for (yaw, wrong) in [
        (std::f64::consts::PI, true),
        (0.0, false),
        (2.2, true),
        (1.9, false),
    ] {
        let mut o = OutsideRouteLanes::default();
        // In the junction (on :J_0_0), then on JE_1 with heading `yaw`.
        o.tick(&world(0.0, Pose2::new(100.0, -3.2, 0.2), 5.0, ""), &net, &r);
        assert!(!o.active());
        o.tick(
            &world(0.05, Pose2::new(150.0, -1.6, yaw), 5.0, ""),
            &net,
            &r,
        );
        assert_eq!(o.active(), wrong, "yaw {yaw}");
    }
}

fn town(name: &str) -> (Net, crate::scenario::RouteFile) {
    let root = env!("CARGO_MANIFEST_DIR");
    let net = Net::from_file(format!("{root}/sumo-nets/{name}.net.xml")).expect("town reads");
    let routes = crate::scenario::RouteFile::read(
        format!("{root}/routes/{name}_short.xml").as_ref(),
        crate::scenario::Coords::Net,
    )
    .expect("routes read");
    (net, routes)
}

/// On a real town, following the dense route through signalised junctions (lights
/// unknown) scores 100: no layout hits, nothing outside the lanes.
#[test]
fn town05_routes_drive_clean() {
    let (net, routes) = town("town05");
    for spec in routes.routes.iter().take(4) {
        let r = plan_route(&net, spec, &PlanOptions::default()).expect("plans");
        let (inf, end, rec) = drive(&net, &r, 8.0, "");
        assert!(inf.is_empty(), "route {}: {inf:?}", spec.id);
        assert_eq!(end, Some(RouteStatus::Completed));
        assert_eq!(rec.scores.score_composed.0, 100.0);
    }
}

/// town07's stop-controlled approaches: rolling through at 8 m/s runs stops and
/// nothing else.
#[test]
fn town07_rolling_through_stops() {
    let (net, routes) = town("town07");
    let mut stops = 0;
    for spec in routes.routes.iter().take(4) {
        let r = plan_route(&net, spec, &PlanOptions::default()).expect("plans");
        let (inf, end, _) = drive(&net, &r, 8.0, "");
        assert_eq!(end, Some(RouteStatus::Completed));
        assert!(
            inf.iter().all(|i| i.kind == InfractionKind::StopSign),
            "{inf:?}"
        );
        stops += inf.len();
    }
    assert!(stops >= 3, "{stops}");
}
