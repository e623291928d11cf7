//! Closed-loop tests of the expert: its waypoints through the `WaypointController`
//! into the `KinematicBicycle`, on real tat-sumo towns, with scripted actors and
//! light states (no SUMO).

use super::profile::Rule;
use super::*;
use crate::control::{EgoState, KinematicBicycle};
use crate::geom::PolyLine;
use crate::geom::{Point2, Pose2, Vector2};
use crate::net::{Direction, EdgeFunction, Net};
use crate::scenario::route_planner::{sparse_plan, PlanPoint, RoadOption};
use crate::scenario::PlannedRoute;
use crate::scenario::{plan_route, Coords, PlanOptions, RouteFile};
use crate::units::{MetersPerSecond, Seconds};
use crate::world::{box_corners, Actor, Ego};
use crate::world::{ActorKind, World};
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::OnceLock;

const DT: f64 = 0.05;
const EGO_LENGTH: f64 = 4.6;
const EGO_WIDTH: f64 = 2.0;

fn town(name: &str) -> &'static Net {
    static T05: OnceLock<Net> = OnceLock::new();
    static T07: OnceLock<Net> = OnceLock::new();
    let cell = match name {
        "town05" => &T05,
        "town07" => &T07,
        _ => panic!("no such test town {name}"),
    };
    cell.get_or_init(|| {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("sumo-nets/{name}.net.xml"));
        Net::from_file(path).expect("town net reads")
    })
}

fn routes(name: &str) -> Vec<PlannedRoute> {
    let net = town(name);
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("routes/{name}_short.xml"));
    let file = RouteFile::read(&path, Coords::Net).expect("route file reads");
    file.routes
        .iter()
        .map(|spec| plan_route(net, spec, &PlanOptions::default()).expect("route plans"))
        .collect()
}

fn town05_route(id: usize) -> PlannedRoute {
    routes("town05").swap_remove(id)
}

/// One tick of a closed-loop run.
#[derive(Clone, Debug, PartialEq)]
struct Tick {
    t: f64,
    pose: Pose2,
    speed: f64,
    /// The expert's progress and hazard.
    s: f64,
    hazard: Option<Hazard>,
    /// Distance of the ego's centre from the dense route's polyline, measured here.
    off_route: f64,
    waypoints: Vec<Point2>,
    actors: Vec<Actor>,
}

struct Run {
    ticks: Vec<Tick>,
}

impl Run {
    fn last(&self) -> &Tick {
        self.ticks.last().expect("at least one tick")
    }
    fn max_off_route(&self) -> f64 {
        self.ticks.iter().map(|t| t.off_route).fold(0.0, f64::max)
    }
}

fn ego_box(pose: &Pose2) -> [Point2; 4] {
    box_corners(pose, EGO_LENGTH, EGO_WIDTH)
}

/// Drive `route` from `start` for up to `max_time` s; `scene(t, ego)` gives the
/// actors and light states of each tick. Ends 1 s after the ego has stopped within
/// 2 m of the route's end.
fn drive_from(
    net: &Net,
    route: &PlannedRoute,
    config: ExpertConfig,
    start: Pose2,
    max_time: f64,
    mut scene: impl FnMut(f64, &EgoState) -> (Vec<Actor>, BTreeMap<String, String>),
) -> Run {
    let plan: Vec<PlanPoint> = sparse_plan(route, net);
    let ctx = RouteContext {
        net,
        route,
        plan: &plan,
    };
    let mut agent = ExpertAgent::new(config);
    agent.reset(&ctx);
    let line = PolyLine::new(route.dense.iter().map(|d| d.p).collect()).expect("dense route");
    let end = route.dense.last().expect("dense route").p;
    let car = KinematicBicycle::default();
    let mut ego = EgoState::at_rest(start);
    let mut ticks = Vec::new();
    let mut at_end_since: Option<f64> = None;
    let mut t = 0.0;
    while t < max_time {
        let (actors, lights) = scene(t, &ego);
        let world = World {
            time: Seconds(t),
            ego: Ego {
                pose: ego.pose,
                speed: ego.speed,
                length: EGO_LENGTH,
                width: EGO_WIDTH,
                height: 1.5,
            },
            actors,
            lights,
        };
        let input = AgentInput {
            time: Seconds(t),
            speed: MetersPerSecond(ego.speed),
            target: Point2::origin(),
            command: RoadOption::LaneFollow,
            world: &world,
            route: ctx,
            observation: None,
        };
        let out = agent.run_step(&input).expect("expert step");
        let d = agent.last_decision().expect("a decision").clone();
        ticks.push(Tick {
            t,
            pose: ego.pose,
            speed: ego.speed,
            s: d.s,
            hazard: d.hazard,
            off_route: line.project(ego.pose.position()).distance,
            waypoints: out.waypoints.clone(),
            actors: world.actors.clone(),
        });
        car.step(&mut ego, &out.control, Seconds(DT));
        t += DT;
        if (ego.pose.position() - end).norm() < 2.0 && ego.speed < 0.01 {
            let since = *at_end_since.get_or_insert(t);
            if t - since > 1.0 {
                break;
            }
        } else {
            at_end_since = None;
        }
    }
    Run { ticks }
}

fn route_start(route: &PlannedRoute) -> Pose2 {
    let d = route.dense[0];
    Pose2::new(d.p.x, d.p.y, d.yaw)
}

fn drive(
    net: &Net,
    route: &PlannedRoute,
    max_time: f64,
    scene: impl FnMut(f64, &EgoState) -> (Vec<Actor>, BTreeMap<String, String>),
) -> Run {
    drive_from(
        net,
        route,
        ExpertConfig::default(),
        route_start(route),
        max_time,
        scene,
    )
}

fn empty(_: f64, _: &EgoState) -> (Vec<Actor>, BTreeMap<String, String>) {
    (Vec::new(), BTreeMap::new())
}

fn timeout(route: &PlannedRoute) -> f64 {
    0.8 * route.length.0 + 5.0
}

fn reached_end(run: &Run, route: &PlannedRoute) -> bool {
    let end = route.dense.last().unwrap().p;
    let last = run.last();
    (last.pose.position() - end).norm() < 2.0 && last.speed < 0.01
}

/// A dense point's pose at arc length ~`s`.
fn pose_at(route: &PlannedRoute, s: f64) -> (Pose2, usize) {
    let i = route
        .dense
        .iter()
        .position(|d| d.s >= s)
        .unwrap_or(route.dense.len() - 1);
    let d = route.dense[i];
    (Pose2::new(d.p.x, d.p.y, d.yaw), i)
}

fn actor(id: &str, kind: ActorKind, pose: Pose2, speed: f64, length: f64, width: f64) -> Actor {
    Actor {
        id: id.into(),
        kind,
        type_id: "test".into(),
        pose,
        speed,
        length,
        width,
        height: 1.5,
    }
}

fn never_overlaps(run: &Run) -> bool {
    run.ticks.iter().all(|t| {
        let e = ego_box(&t.pose);
        t.actors
            .iter()
            .all(|a| !crate::geom::polygons_overlap(&e, &a.corners()))
    })
}

#[test]
fn drives_every_town05_short_route_on_its_lanes() {
    let net = town("town05");
    let cfg = ExpertConfig::default();
    let mut worst_off = 0.0f64;
    let mut slowest_avg = f64::INFINITY;
    for route in routes("town05") {
        let run = drive(net, &route, timeout(&route), empty);
        let off = run.max_off_route();
        let vmax = run.ticks.iter().map(|t| t.speed).fold(0.0, f64::max);
        let duration = run.last().t;
        let avg = route.length.0 / duration;
        eprintln!(
            "route {}: {:.0} m in {:.1} s (avg {:.2} m/s, max {:.2} m/s), max off-route {:.2} m",
            route.id, route.length.0, duration, avg, vmax, off
        );
        assert!(reached_end(&run, &route), "route {} did not end", route.id);
        assert!(off < 1.0, "route {}: {off:.2} m off the route", route.id);
        assert!(
            vmax <= cfg.cruise_speed_m_s + 0.3,
            "route {}: {vmax}",
            route.id
        );
        assert!(duration < timeout(&route), "route {}", route.id);
        // No hazard in an empty world (blinking 'o' fallback yields to nobody).
        assert!(
            run.ticks.iter().all(|t| t.hazard.is_none()),
            "route {}",
            route.id
        );
        worst_off = worst_off.max(off);
        slowest_avg = slowest_avg.min(avg);
    }
    eprintln!("worst off-route {worst_off:.2} m, slowest average {slowest_avg:.2} m/s");
    assert!(slowest_avg > 3.5, "{slowest_avg}");
}

#[test]
fn slows_for_turns() {
    let net = town("town05");
    let cfg = ExpertConfig::default();
    // A route with a turning junction lane, the speed on it measured.
    let mut checked = 0;
    for route in routes("town05").into_iter().take(12) {
        let turning: Vec<bool> = route
            .dense
            .iter()
            .map(|d| {
                net.lane_edge(d.lane).function == EdgeFunction::Internal
                    && net.connections().iter().any(|c| {
                        c.via == Some(d.lane) && matches!(c.dir, Direction::Left | Direction::Right)
                    })
            })
            .collect();
        if !turning.iter().any(|&b| b) {
            continue;
        }
        let run = drive(net, &route, timeout(&route), empty);
        let mut vmax_turn = 0.0f64;
        for t in &run.ticks {
            let (_, i) = pose_at(&route, t.s);
            if turning[i] {
                vmax_turn = vmax_turn.max(t.speed);
            }
        }
        eprintln!(
            "route {}: max speed on turning lanes {vmax_turn:.2} m/s",
            route.id
        );
        assert!(vmax_turn > 2.0, "it does drive through the turn");
        // The controller brakes only beyond 1.1 × the desired speed.
        let cap = cfg.turn_speed_m_s * cfg.controller.brake_ratio + 0.5;
        assert!(vmax_turn <= cap, "{vmax_turn} > {cap}");
        checked += 1;
    }
    assert!(checked >= 2, "{checked} routes with turns");
}

#[test]
fn stops_behind_a_standing_vehicle_without_touching_it() {
    let net = town("town05");
    let route = town05_route(0);
    let (pose, _) = pose_at(&route, 80.0);
    let car = actor("parked", ActorKind::Vehicle, pose, 0.0, 4.5, 1.9);
    let run = drive(net, &route, 40.0, |_, _| {
        (vec![car.clone()], BTreeMap::new())
    });
    assert!(never_overlaps(&run));
    let last = run.last();
    assert!(last.speed < 0.01, "{}", last.speed);
    // Gap from the ego's front to the car's rear, along the route.
    let gap = (80.0 - 2.25) - (last.s + EGO_LENGTH / 2.0);
    eprintln!("stopped {gap:.2} m behind the standing vehicle");
    assert!((2.0..=6.0).contains(&gap), "{gap}");
    assert_eq!(last.hazard, Some(Hazard::Vehicle("parked".into())));
}

#[test]
fn follows_a_slower_leader_at_a_gap() {
    let net = town("town05");
    let route = town05_route(0);
    let line = PolyLine::new(route.dense.iter().map(|d| d.p).collect()).unwrap();
    let v_lead = 4.0;
    let run = drive(net, &route, 25.0, |t, _| {
        let s = 30.0 + v_lead * t;
        let p = line.point_at(s);
        let yaw = line.yaw_at(s);
        let a = actor(
            "lead",
            ActorKind::Vehicle,
            Pose2::new(p.x, p.y, yaw),
            v_lead,
            4.5,
            1.9,
        );
        (vec![a], BTreeMap::new())
    });
    assert!(never_overlaps(&run));
    let last = run.last();
    let gap = (30.0 + v_lead * last.t - 2.25) - (last.s + EGO_LENGTH / 2.0);
    eprintln!("following at {:.2} m/s, gap {gap:.2} m", last.speed);
    assert!((last.speed - v_lead).abs() < 0.6, "{}", last.speed);
    assert!((4.0..=12.0).contains(&gap), "{gap}");
}

/// The first junction entry governed by a light, and its route.
fn route_with_light(left: bool) -> (PlannedRoute, String, u32, f64) {
    let net = town("town05");
    for route in routes("town05") {
        let cache = RouteCache::new(net, &route, &ExpertConfig::default()).unwrap();
        for c in &cache.crossings {
            let is_left = matches!(c.dir, Direction::Left);
            if let Rule::Light { tls, link, .. } = &c.rule {
                if c.s_line > 40.0 && is_left == left {
                    return (route, tls.clone(), *link, c.s_line);
                }
            }
        }
    }
    panic!("no route with a light");
}

fn light(tls: &str, link: u32, state: char) -> BTreeMap<String, String> {
    let mut s: Vec<char> = vec!['G'; link as usize + 4];
    s[link as usize] = state;
    BTreeMap::from([(tls.to_string(), s.into_iter().collect())])
}

#[test]
fn stops_at_a_red_light_and_goes_on_green() {
    let net = town("town05");
    let (route, tls, link, s_line) = route_with_light(false);
    let green_at = 30.0;
    let run = drive(net, &route, 120.0, |t, _| {
        let st = if t < green_at { 'r' } else { 'G' };
        (Vec::new(), light(&tls, link, st))
    });
    let red: Vec<&Tick> = run.ticks.iter().filter(|t| t.t < green_at).collect();
    let max_front = red
        .iter()
        .map(|t| t.s + EGO_LENGTH / 2.0)
        .fold(f64::NEG_INFINITY, f64::max);
    let before = red.last().unwrap();
    eprintln!(
        "route {}: stopped with the front {:.2} m before the stop line",
        route.id,
        s_line - max_front
    );
    assert!(
        max_front < s_line,
        "ran the red: front {max_front} line {s_line}"
    );
    assert!(s_line - max_front < 4.0, "stopped too early");
    assert!(before.speed < 0.01);
    assert_eq!(before.hazard, Some(Hazard::RedLight(tls.clone())));
    // Standing: the waypoints bunch up at the ego.
    assert!(
        before.waypoints.iter().all(|w| w.coords.norm() < 1.0),
        "{:?}",
        before.waypoints
    );
    assert!(reached_end(&run, &route));
}

#[test]
fn yellow_stops_when_it_can_and_goes_when_too_close() {
    let net = town("town05");
    let (route, tls, link, s_line) = route_with_light(false);
    for (switch_before, expect_stop) in [(30.0, true), (5.0, false)] {
        // Yellow once the front is `switch_before` m from the line, red 3 s later.
        let mut yellow_at: Option<f64> = None;
        let line = PolyLine::new(route.dense.iter().map(|d| d.p).collect()).unwrap();
        let run = drive(net, &route, 60.0, |t, ego| {
            let s = line.project(ego.pose.position()).s;
            if yellow_at.is_none() && s + EGO_LENGTH / 2.0 > s_line - switch_before {
                yellow_at = Some(t);
            }
            let st = match yellow_at {
                Some(t0) if t - t0 < 3.0 => 'y',
                Some(t0) if t - t0 < 20.0 => 'r',
                _ => 'G',
            };
            (Vec::new(), light(&tls, link, st))
        });
        let t0 = yellow_at.expect("reached the light");
        // From the switch until the front is 10 m past the line (or 15 s).
        let window: Vec<&Tick> = run
            .ticks
            .iter()
            .filter(|t| t.t > t0 && t.t < t0 + 15.0 && t.s + EGO_LENGTH / 2.0 < s_line + 10.0)
            .collect();
        let passed = run
            .ticks
            .iter()
            .filter(|t| t.t < t0 + 15.0)
            .map(|t| t.s + EGO_LENGTH / 2.0)
            .fold(0.0, f64::max);
        let min_speed = window.iter().map(|t| t.speed).fold(f64::INFINITY, f64::min);
        let max_front = if expect_stop {
            window
                .iter()
                .map(|t| t.s + EGO_LENGTH / 2.0)
                .fold(0.0, f64::max)
        } else {
            passed
        };
        eprintln!(
            "yellow {switch_before} m before: min speed {min_speed:.2}, front - line {:.2}",
            max_front - s_line
        );
        if expect_stop {
            assert!(
                min_speed < 0.01 && max_front < s_line,
                "{min_speed} {max_front}"
            );
        } else {
            assert!(
                min_speed > 3.0 && max_front > s_line + 20.0,
                "{min_speed} {max_front}"
            );
        }
        assert!(reached_end(&run, &route));
    }
}

#[test]
fn stops_for_a_pedestrian_crossing_and_goes_on() {
    let net = town("town05");
    let route = town05_route(0);
    let (at, _) = pose_at(&route, 70.0);
    let right = at.yaw - std::f64::consts::FRAC_PI_2;
    let walk = at.yaw + std::f64::consts::FRAC_PI_2;
    // A walker 8 m right of the route reaches its centre line at t = 10 s, when
    // the ego would be there, stands there 4 s, then walks on across and away.
    let v_ped = 0.8;
    let run = drive(net, &route, 90.0, |t, _| {
        let (d, v) = if t < 10.0 {
            (-8.0 + v_ped * t, v_ped)
        } else if t < 14.0 {
            (0.0, 0.0)
        } else {
            (v_ped * (t - 14.0), v_ped)
        };
        let p = at.position() + Vector2::new(right.cos(), right.sin()) * -d;
        let ped = actor(
            "walker",
            ActorKind::Pedestrian,
            Pose2::new(p.x, p.y, walk),
            v,
            0.5,
            0.6,
        );
        (vec![ped], BTreeMap::new())
    });
    assert!(never_overlaps(&run));
    let min_dist = run
        .ticks
        .iter()
        .map(|t| (t.pose.position() - t.actors[0].pose.position()).norm())
        .fold(f64::INFINITY, f64::min);
    let stopped = run
        .ticks
        .iter()
        .any(|t| t.speed < 0.01 && t.hazard == Some(Hazard::Pedestrian("walker".into())));
    eprintln!("closest approach to the pedestrian (centres) {min_dist:.2} m");
    assert!(stopped, "it stopped for the pedestrian");
    assert!(min_dist > EGO_LENGTH / 2.0 + 1.0, "{min_dist}");
    assert!(reached_end(&run, &route));
}

#[test]
fn full_stop_at_stop_signs_then_goes() {
    let net = town("town07");
    let mut served = 0;
    for route in routes("town07") {
        let cache = RouteCache::new(net, &route, &ExpertConfig::default()).unwrap();
        let signs: Vec<f64> = cache
            .crossings
            .iter()
            .filter(|c| matches!(c.rule, Rule::Sign(s) if s.is_stop_sign()))
            .map(|c| c.s_line)
            .collect();
        if signs.is_empty() {
            continue;
        }
        let run = drive(net, &route, timeout(&route) + 20.0, empty);
        for &line in &signs {
            // Ticks with the front within 6 m before the line.
            let near: Vec<&Tick> = run
                .ticks
                .iter()
                .filter(|t| {
                    let front = t.s + EGO_LENGTH / 2.0;
                    front <= line && front > line - 6.0
                })
                .collect();
            let stopped = near.iter().filter(|t| t.speed < 0.1).count() as f64 * DT;
            let gap = near
                .iter()
                .filter(|t| t.speed < 0.1)
                .map(|t| line - t.s - EGO_LENGTH / 2.0)
                .fold(f64::INFINITY, f64::min);
            eprintln!(
                "route {}: stood {stopped:.2} s at the stop line, front {gap:.2} m before it",
                route.id
            );
            assert!(
                stopped >= 1.0,
                "route {} stop sign at {line}: {stopped}",
                route.id
            );
        }
        assert!(reached_end(&run, &route), "route {}", route.id);
        served += signs.len();
    }
    assert!(served >= 2, "{served} stop signs");
}

#[test]
fn yields_to_oncoming_traffic_before_turning_left() {
    let net = town("town05");
    let (route, tls, link, s_line) = route_with_light(true);
    let cache = RouteCache::new(net, &route, &ExpertConfig::default()).unwrap();
    let c = cache
        .crossings
        .iter()
        .find(|c| c.s_line == s_line)
        .unwrap()
        .clone();
    // When does the ego reach the line without traffic ('g' all along)?
    let base = drive(net, &route, 100.0, |_, _| {
        (Vec::new(), light(&tls, link, 'g'))
    });
    let t_line = base
        .ticks
        .iter()
        .find(|t| t.s + EGO_LENGTH / 2.0 > s_line)
        .expect("passes the line")
        .t;
    // An oncoming straight path through the same junction.
    let jid = net
        .lane_edge(
            route
                .dense
                .iter()
                .find(|d| {
                    net.lane_edge(d.lane).function == EdgeFunction::Internal && d.s > s_line - 1.0
                })
                .unwrap()
                .lane,
        )
        .from
        .unwrap();
    let path = net
        .connections()
        .iter()
        .filter(|k| k.dir == Direction::Straight && k.via.is_some())
        .filter(|k| net.lane_edge(k.via.unwrap()).from == Some(jid))
        .find(|k| {
            let l = net.lane(k.from_lane);
            let yaw = l.shape.yaw_at(l.shape.length());
            (yaw - c.approach_yaw).cos() < -0.9
        })
        .map(|k| {
            let mut pts = net.lane(k.from_lane).shape.points().to_vec();
            pts.extend_from_slice(net.lane(k.via.unwrap()).shape.points());
            pts.extend_from_slice(net.lane(k.to_lane).shape.points());
            PolyLine::new(pts).unwrap()
        })
        .expect("an oncoming straight lane");
    let s_centre = path.project(c.centre).s;
    let v = 8.0;
    // Reaches the junction centre 1.5 s after the ego would have crossed the line.
    let s0 = s_centre - v * (t_line + 1.5);
    let place = |t: f64| {
        let s = s0 + v * t;
        let (p, yaw) = if s < 0.0 {
            let yaw = path.yaw_at(0.0);
            (
                path.point_at(0.0) + Vector2::new(yaw.cos(), yaw.sin()) * s,
                yaw,
            )
        } else {
            (path.point_at(s), path.yaw_at(s))
        };
        actor(
            "oncoming",
            ActorKind::Vehicle,
            Pose2::new(p.x, p.y, yaw),
            v,
            4.5,
            1.9,
        )
    };
    let run = drive(net, &route, 90.0, |t, _| {
        (vec![place(t)], light(&tls, link, 'g'))
    });
    assert!(never_overlaps(&run));
    let t_pass = s_centre.max(0.0) / v - s0 / v; // time the oncoming car is at the centre
    let t_ego = run
        .ticks
        .iter()
        .find(|t| t.s + EGO_LENGTH / 2.0 > s_line)
        .expect("turns eventually")
        .t;
    eprintln!("alone it crosses the line at {t_line:.2} s; oncoming at the centre at {t_pass:.2} s; it crossed at {t_ego:.2} s");
    assert!(run.ticks.iter().any(|t| t.hazard == Some(Hazard::Yield)));
    assert!(t_ego > t_pass, "turned in front of the oncoming car");
    assert!(reached_end(&run, &route));
}

#[test]
fn rejoins_the_route_from_an_offset_start_and_never_goes_back() {
    let net = town("town05");
    let route = town05_route(0);
    let d = route.dense[0];
    let left = Vector2::new(-d.yaw.sin(), d.yaw.cos());
    let p = d.p + left * 1.5;
    let start = Pose2::new(p.x, p.y, d.yaw + 0.15);
    let run = drive_from(
        net,
        &route,
        ExpertConfig::default(),
        start,
        timeout(&route),
        empty,
    );
    let later = run
        .ticks
        .iter()
        .filter(|t| t.s > 60.0)
        .map(|t| t.off_route)
        .fold(0.0, f64::max);
    eprintln!("offset start: max off-route after 60 m {later:.2} m");
    assert!(later < 0.5, "{later}");
    assert!(run.ticks.windows(2).all(|w| w[1].s >= w[0].s));
    assert!(reached_end(&run, &route));

    // A pose jumping back along the route does not move the projection back.
    let plan = sparse_plan(&route, net);
    let ctx = RouteContext {
        net,
        route: &route,
        plan: &plan,
    };
    let mut agent = ExpertAgent::default();
    agent.reset(&ctx);
    let mut step = |pose: Pose2| {
        let world = World {
            time: Seconds(0.0),
            ego: Ego {
                pose,
                speed: 5.0,
                length: EGO_LENGTH,
                width: EGO_WIDTH,
                height: 1.5,
            },
            actors: Vec::new(),
            lights: BTreeMap::new(),
        };
        let input = AgentInput {
            time: Seconds(0.0),
            speed: MetersPerSecond(5.0),
            target: Point2::origin(),
            command: RoadOption::LaneFollow,
            world: &world,
            route: ctx,
            observation: None,
        };
        agent.run_step(&input).unwrap();
        agent.last_decision().unwrap().s
    };
    let s1 = step(pose_at(&route, 10.0).0);
    let s2 = step(pose_at(&route, 20.0).0);
    let s3 = step(pose_at(&route, 5.0).0);
    assert!(
        (s1 - 10.0).abs() < 1.0 && (s2 - 20.0).abs() < 1.0,
        "{s1} {s2}"
    );
    assert_eq!(s3, s2);
}

#[test]
fn waypoints_are_four_future_positions_in_the_ego_frame() {
    let net = town("town05");
    let route = town05_route(0);
    let run = drive(net, &route, 12.0, empty);
    // Cruising straight: waypoints ahead, 0.5 s × speed apart.
    let t = run
        .ticks
        .iter()
        .find(|t| t.t > 8.0 && t.hazard.is_none())
        .unwrap();
    assert_eq!(t.waypoints.len(), 4);
    for (k, w) in t.waypoints.iter().enumerate() {
        let expect = 0.5 * (k + 1) as f64 * t.speed;
        assert!(
            (w.x - expect).abs() < 1.0 && w.y.abs() < 0.5,
            "{k}: {w:?} speed {}",
            t.speed
        );
    }
    // The first waypoint predicts the pose 0.5 s later within half a metre.
    let later = run
        .ticks
        .iter()
        .find(|u| (u.t - t.t - 0.5).abs() < 1e-6)
        .unwrap();
    let predicted = t.pose.ego_to_world(t.waypoints[0]);
    let err = (predicted - later.pose.position()).norm();
    eprintln!("0.5 s waypoint error {err:.3} m");
    assert!(err < 0.5, "{err}");
}

#[test]
fn same_inputs_same_run() {
    let net = town("town05");
    let route = town05_route(3);
    let (pose, _) = pose_at(&route, 60.0);
    let car = actor("parked", ActorKind::Vehicle, pose, 0.0, 4.5, 1.9);
    let a = drive(net, &route, 20.0, |_, _| {
        (vec![car.clone()], BTreeMap::new())
    });
    let b = drive(net, &route, 20.0, |_, _| {
        (vec![car.clone()], BTreeMap::new())
    });
    assert_eq!(a.ticks, b.ticks);
    assert!(a.ticks.len() > 100);
}

#[test]
fn errors_without_a_route_and_on_bad_input() {
    let net = town("town05");
    let route = town05_route(0);
    let plan = sparse_plan(&route, net);
    let ctx = RouteContext {
        net,
        route: &route,
        plan: &plan,
    };
    let mut agent = ExpertAgent::default();
    assert_eq!(agent.name(), "expert");
    assert!(agent.sensors().privileged);
    let world = World {
        time: Seconds(0.0),
        ego: Ego {
            pose: route_start(&route),
            speed: 0.0,
            length: EGO_LENGTH,
            width: EGO_WIDTH,
            height: 1.5,
        },
        actors: Vec::new(),
        lights: BTreeMap::new(),
    };
    let input = |speed: f64| AgentInput {
        time: Seconds(0.0),
        speed: MetersPerSecond(speed),
        target: Point2::origin(),
        command: RoadOption::LaneFollow,
        world: &world,
        route: ctx,
        observation: None,
    };
    assert!(agent.run_step(&input(0.0)).is_err());
    agent.reset(&ctx);
    assert!(agent.run_step(&input(f64::NAN)).is_err());
    assert!(agent.run_step(&input(0.0)).is_ok());
    assert!(!agent.stop_lines().is_empty() || route.steps.len() < 3);
}

#[test]
fn lets_a_crossing_vehicle_pass() {
    let net = town("town05");
    let route = town05_route(0);
    let (at, _) = pose_at(&route, 70.0);
    let right = at.yaw - std::f64::consts::FRAC_PI_2;
    let walk = at.yaw + std::f64::consts::FRAC_PI_2;
    // A car from the right at 6 m/s reaching the route's centre line at t = 9.5 s,
    // about when the ego would get there.
    let v = 6.0;
    let run = drive(net, &route, 90.0, |t, _| {
        let d = v * (t - 9.5);
        let p = at.position() + Vector2::new(right.cos(), right.sin()) * -d;
        let car = actor(
            "crossing",
            ActorKind::Vehicle,
            Pose2::new(p.x, p.y, walk),
            v,
            4.5,
            1.9,
        );
        (vec![car], BTreeMap::new())
    });
    assert!(never_overlaps(&run));
    let min_dist = run
        .ticks
        .iter()
        .map(|t| (t.pose.position() - t.actors[0].pose.position()).norm())
        .fold(f64::INFINITY, f64::min);
    eprintln!("closest approach to the crossing car (centres) {min_dist:.2} m");
    assert!(run
        .ticks
        .iter()
        .any(|t| t.hazard == Some(Hazard::Vehicle("crossing".into()))));
    assert!(min_dist > 4.0, "{min_dist}");
    assert!(reached_end(&run, &route));
}
