//! Each leaderboard criterion triggered on purpose in real SUMO, counted exactly once:
//! a blind agent that follows a route at a set speed (ignoring everything) drives
//! into a parked car, a pedestrian, a red light, a stop sign, off the road, off the
//! route, and out of time.

use crate::util::root;
use tat_sumo::agent::{Agent, AgentError, AgentInput, AgentOutput, RouteContext};
use tat_sumo::control::WaypointController;
use tat_sumo::eval::batch::{run_batch, BatchConfig};
use tat_sumo::geom::{Point2, Vector2};
use tat_sumo::net::Net;
use tat_sumo::scenario::events::{EventKind, ScenarioSpec};
use tat_sumo::scenario::{
    generate_routes, plan_route, Coords, GenConfig, PlanOptions, PlannedRoute, RouteFile, RouteSpec,
};
use tat_sumo::score::{InfractionKind, RouteRecord};
use tat_sumo::sensors::Sensors;

/// Follows a dense route (its own, or the episode's) at `speed`, `offset` metres to
/// the left of it, seeing nothing.
#[derive(Clone)]
struct Blind {
    own: Option<Vec<Point2>>,
    path: Vec<Point2>,
    speed: f64,
    /// Sideways offset (left positive), metres, applied between these path indices
    /// (with 10-point ramps).
    offset: f64,
    offset_range: (usize, usize),
    progress: usize,
    ctl: WaypointController,
    /// Mark every output as a fallback controller's.
    fallback: bool,
}

impl Blind {
    fn new(speed: f64) -> Self {
        Blind {
            own: None,
            path: vec![],
            speed,
            offset: 0.0,
            offset_range: (0, usize::MAX),
            progress: 0,
            ctl: WaypointController::default(),
            fallback: false,
        }
    }
}

impl Agent for Blind {
    fn name(&self) -> &str {
        "blind"
    }
    fn sensors(&self) -> Sensors {
        Sensors {
            privileged: true,
            ..Default::default()
        }
    }
    fn reset(&mut self, route: &RouteContext<'_>) {
        let dense: Vec<Point2> = route.route.dense.iter().map(|d| d.p).collect();
        let base = self.own.clone().unwrap_or(dense);
        // Shift sideways (left of the direction of travel).
        self.path = (0..base.len())
            .map(|i| {
                let (a, b) = if i + 1 < base.len() {
                    (base[i], base[i + 1])
                } else {
                    (base[i - 1], base[i])
                };
                let d = (b - a).normalize();
                let (lo, hi) = self.offset_range;
                let ramp = ((i as f64 - lo as f64) / 10.0)
                    .min((hi as f64 - i as f64) / 10.0)
                    .clamp(0.0, 1.0);
                base[i] + Vector2::new(-d.y, d.x) * self.offset * ramp
            })
            .collect();
        self.progress = 0;
        self.ctl.reset();
    }
    fn run_step(&mut self, input: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        let pose = input.world.ego.pose;
        let end = (self.progress + 30).min(self.path.len());
        self.progress = (self.progress..end)
            .min_by(|&a, &b| {
                (self.path[a] - pose.position())
                    .norm()
                    .total_cmp(&(self.path[b] - pose.position()).norm())
            })
            .unwrap_or(self.progress);
        // Waypoints 0.5 s apart at the set speed along the path.
        let line =
            tat_sumo::geom::PolyLine::new(self.path[self.progress..].to_vec()).expect("a path");
        let here = line.project(pose.position()).s;
        let wps: Vec<Point2> = (1..=4)
            .map(|k| pose.world_to_ego(line.point_at(here + self.speed * 0.5 * k as f64)))
            .collect();
        let control = self.ctl.step(&wps, input.speed);
        let out = AgentOutput::new(control, wps);
        Ok(if self.fallback {
            out.from_fallback()
        } else {
            out
        })
    }
}

fn town(name: &str) -> (std::path::PathBuf, Net) {
    let p = root().join(format!("sumo-nets/{name}.net.xml"));
    let n = Net::from_file(&p).unwrap();
    (p, n)
}

fn drive(
    net_path: &std::path::Path,
    spec: RouteSpec,
    agent: Blind,
    cfg: impl FnOnce(&mut BatchConfig),
) -> RouteRecord {
    let dir = tempfile::tempdir().unwrap();
    let mut c = BatchConfig::new(
        RouteFile {
            path: None,
            routes: vec![spec],
        },
        net_path.to_path_buf(),
        dir.path().join("out"),
    );
    c.episode.seed = 5;
    cfg(&mut c);
    let make = move || Box::new(agent.clone()) as Box<dyn Agent>;
    let r = run_batch(&c, &make, &|_, _, _, _| {}).unwrap();
    r.records[0].clone()
}

/// A SUMO additional file in `dir` giving every light of `net` an all-red program
/// (the last program loaded for a light is the one that runs).
fn all_red(net: &Net, dir: &std::path::Path) -> std::path::PathBuf {
    let mut xml = String::from("<additional>\n");
    for t in net.traffic_lights() {
        let n = t
            .programs
            .first()
            .and_then(|p| p.phases.first())
            .map(|ph| ph.state.len())
            .unwrap_or(0);
        xml.push_str(&format!(
            "  <tlLogic id=\"{}\" type=\"static\" programID=\"allred\" offset=\"0\">\n    <phase duration=\"1000\" state=\"{}\"/>\n  </tlLogic>\n",
            t.id,
            "r".repeat(n)
        ));
    }
    xml.push_str("</additional>\n");
    let path = dir.join("red.add.xml");
    std::fs::write(&path, xml).unwrap();
    path
}

fn counts(r: &RouteRecord) -> Vec<(&'static str, usize)> {
    InfractionKind::ALL
        .iter()
        .filter(|&&k| r.count(k) > 0)
        .map(|&k| (k.key(), r.count(k)))
        .collect()
}

/// The first town05 short route whose plan satisfies `pred`.
fn town05_route(pred: impl Fn(&Net, &PlannedRoute) -> bool) -> (RouteSpec, PlannedRoute) {
    let (_, net) = town("town05");
    let file = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    file.routes
        .iter()
        .map(|r| {
            (
                r.clone(),
                plan_route(&net, r, &PlanOptions::default()).unwrap(),
            )
        })
        .find(|(_, p)| pred(&net, p))
        .expect("a fitting route")
}

#[test]
fn driving_into_a_parked_car_is_one_vehicle_collision() {
    let (path, net) = town("town05");
    let (spec, plan) = town05_route(|net, p| {
        let l = net.lane(p.steps[0].lane);
        l.length.0 - p.steps[0].from > 70.0
    });
    let lane = net.lane(plan.steps[0].lane);
    let pos = plan.steps[0].from + 50.0;
    let dir = tempfile::tempdir().unwrap();
    let parked = dir.path().join("parked.rou.xml");
    let edge = &net.edge(lane.edge).id;
    std::fs::write(
        &parked,
        format!(
            "<routes>\n  <vehicle id=\"parked\" depart=\"0\" departLane=\"{}\" departPos=\"{pos:.1}\">\n    <route edges=\"{edge}\"/>\n    <stop lane=\"{}\" endPos=\"{:.1}\" duration=\"10000\"/>\n  </vehicle>\n</routes>\n",
            lane.index, lane.id, pos + 1.0
        ),
    )
    .unwrap();
    let r = drive(&path, spec, Blind::new(5.0), |c| {
        c.episode.extra_routes.push(parked.clone())
    });
    assert_eq!(
        r.count(InfractionKind::CollisionVehicle),
        1,
        "{:?}",
        counts(&r)
    );
    assert!(r.infractions.collisions_vehicle[0].contains("id=parked"));
}

#[test]
fn driving_into_a_pedestrian_is_one_pedestrian_collision() {
    let (path, _) = town("town05");
    let (spec, _) = town05_route(|_, p| p.length.0 > 150.0);
    let mut pinned = std::collections::BTreeMap::new();
    pinned.insert(
        spec.id.clone(),
        vec![ScenarioSpec::new(EventKind::PedestrianCrossing, 20.0)],
    );
    let r = drive(&path, spec, Blind::new(6.0), |c| c.events.pinned = pinned);
    assert_eq!(
        r.count(InfractionKind::CollisionPedestrian),
        1,
        "{:?}",
        counts(&r)
    );
}

#[test]
fn running_a_red_light_is_one_red_light_infraction() {
    let (path, net) = town("town05");
    // A route through one signalised junction; every light of the town pinned red by an
    // additional tlLogic program (the last program loaded runs).
    let (spec, _) = town05_route(|net, p| {
        let lit: std::collections::BTreeSet<_> = p
            .steps
            .iter()
            .filter_map(|s| {
                net.connections()
                    .iter()
                    .find(|c| c.via == Some(s.lane))
                    .and_then(|c| c.tls)
            })
            .collect();
        lit.len() == 1
    });
    let dir = tempfile::tempdir().unwrap();
    let add = all_red(&net, dir.path());
    let r = drive(&path, spec.clone(), Blind::new(6.0), |c| {
        c.episode.additional.push(add.clone())
    });
    assert_eq!(r.count(InfractionKind::RedLight), 1, "{:?}", counts(&r));
    assert_eq!(r.meta.fallback_red_lights, 0, "the agent itself ran it");
    // The same drive by a fallback controller: the red light is blamed on it.
    let creep = Blind {
        fallback: true,
        ..Blind::new(6.0)
    };
    let r = drive(&path, spec, creep, |c| {
        c.episode.additional.push(add.clone())
    });
    assert_eq!(r.count(InfractionKind::RedLight), 1, "{:?}", counts(&r));
    assert_eq!(r.meta.fallback_red_lights, 1);
}

#[test]
fn rolling_through_a_stop_sign_is_one_stop_infraction_per_sign() {
    let (path, net) = town("town07");
    let file = generate_routes(&net, &GenConfig::new("town07", 20, 150.0, 400.0, 11)).unwrap();
    // A route over exactly one stop-controlled approach.
    let (spec, _) = file
        .routes
        .iter()
        .map(|r| {
            (
                r.clone(),
                plan_route(&net, r, &PlanOptions::default()).unwrap(),
            )
        })
        .find(|(_, p)| {
            p.steps
                .iter()
                .filter(|s| {
                    net.connections()
                        .iter()
                        .any(|c| c.via == Some(s.lane) && c.state.is_stop_sign())
                })
                .count()
                == 1
        })
        .expect("a route over one stop sign");
    let r = drive(&path, spec, Blind::new(6.0), |_| {});
    assert_eq!(r.count(InfractionKind::StopSign), 1, "{:?}", counts(&r));
}

#[test]
fn driving_on_the_sidewalk_hits_the_layout_once_and_goes_outside_the_route_lanes() {
    let (path, _) = town("town05");
    // A route whose first 80 m are on one straight lane, the rightmost one cars use.
    let (spec, _) = town05_route(|net, p| {
        let lane = net.lane(p.steps[0].lane);
        let rightmost = net
            .edge(lane.edge)
            .lanes
            .iter()
            .map(|&l| net.lane(l))
            .filter(|l| l.allows(tat_sumo::net::VClass::Passenger))
            .map(|l| l.index)
            .min();
        p.length.0 > 200.0
            && lane.length.0 - p.steps[0].from > 90.0
            && rightmost == Some(lane.index)
    });
    // From 10 m to 70 m, 4.5 m to the right of the route: over the kerb, on the sidewalk.
    let mut blind = Blind::new(5.0);
    blind.offset = -4.5;
    blind.offset_range = (10, 70);
    let r = drive(&path, spec, blind, |_| {});
    assert_eq!(
        r.count(InfractionKind::CollisionLayout),
        1,
        "{:?}",
        counts(&r)
    );
    assert_eq!(
        r.count(InfractionKind::OutsideRouteLanes),
        1,
        "{:?}",
        counts(&r)
    );
    assert!(r.infractions.outside_route_lanes[0].contains("% of the completed route"));
    assert!(r.scores.score_penalty.0 < 0.65 * 0.9);
}

#[test]
fn following_another_route_deviates_at_30_m() {
    let (path, net) = town("town05");
    let file = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    let plans: Vec<(RouteSpec, PlannedRoute)> = file
        .routes
        .iter()
        .map(|r| {
            (
                r.clone(),
                plan_route(&net, r, &PlanOptions::default()).unwrap(),
            )
        })
        .collect();
    // Two routes that start together and part: the agent drives the other one.
    let (spec, other) = plans
        .iter()
        .find_map(|(s, p)| {
            plans
                .iter()
                .find(|(_, q)| {
                    q.steps[0].lane == p.steps[0].lane
                        && (q.dense[0].p - p.dense[0].p).norm() < 30.0
                        && (q.dense.last().unwrap().p - p.dense.last().unwrap().p).norm() > 100.0
                })
                .map(|(_, q)| (s.clone(), q.clone()))
        })
        .unwrap_or_else(|| {
            // No such pair among the file's routes: a made-up other route from the same start.
            let (s, p) = plans[0].clone();
            let mut other = s.clone();
            let far = plans.iter().max_by(|a, b| {
                let d = |x: &PlannedRoute| {
                    (x.dense.last().unwrap().p - p.dense.last().unwrap().p).norm()
                };
                d(&a.1).total_cmp(&d(&b.1))
            });
            other.keypoints[1] = far.unwrap().0.keypoints[1];
            (
                s,
                plan_route(&net, &other, &PlanOptions::default()).unwrap(),
            )
        });
    let mut blind = Blind::new(6.0);
    blind.own = Some(other.dense.iter().map(|d| d.p).collect());
    let r = drive(&path, spec, blind, |_| {});
    assert_eq!(
        r.status.as_str(),
        "Failed - Agent deviated from the route",
        "{:?}",
        counts(&r)
    );
    assert_eq!(r.count(InfractionKind::RouteDeviation), 1);
}

#[test]
fn crawling_runs_out_of_time() {
    let (path, _) = town("town05");
    let (spec, _) = town05_route(|_, p| p.length.0 > 220.0);
    // 0.6 m/s: moving (not blocked) but slower than the 0.8 s per metre allowed.
    let r = drive(&path, spec, Blind::new(0.6), |_| {});
    assert_eq!(
        r.status.as_str(),
        "Failed - Agent timed out",
        "{:?}",
        counts(&r)
    );
    assert_eq!(r.count(InfractionKind::RouteTimeout), 1);
    assert!(r.scores.score_route.0 > 0.0 && r.scores.score_route.0 < 100.0);
}

/// A scripted event that never happens fails its scenario: an agent that stands still
/// never reaches the event's trigger (before: the scenario passed with the event
/// never run).
#[test]
fn regress_fails_a_scenario_whose_event_never_happened() {
    use tat_sumo::eval::regress::{run_scenario, Scenario};
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("stand.toml");
    std::fs::write(
        &path,
        "name = \"stand\"\nnet = \"town05\"\n[route]\nfile = \"routes/town05_short.xml\"\nid = \"0\"\n[expect]\nred_light = 0\n[[event]]\nkind = \"pedestrian_crossing\"\nat_m = 20\n",
    )
    .unwrap();
    let s = Scenario::read(&path).unwrap();
    let stand = || Box::new(Blind::new(0.0)) as Box<dyn Agent>;
    let o = run_scenario(&s, &root(), &stand, &dir.path().join("run")).unwrap();
    assert_eq!(
        o.failures,
        vec!["event pedestrian_crossing at 20 m: did not happen (Pending)".to_string()],
        "red_light = 0 holds; only the event fails it"
    );
}

/// The regression suite catches a broken agent: the blind agent (which ignores the
/// lights) fails the traffic-light scenario, and the JUnit XML says why.
#[test]
fn regress_fails_a_scenario_for_an_agent_that_ignores_lights() {
    use tat_sumo::eval::regress::{junit_xml, run_scenario, Scenario};
    let s = Scenario::read(&root().join("tests/scenarios/lights_on_a_long_block.toml")).unwrap();
    let dir = tempfile::tempdir().unwrap();
    // All lights red, so a driver that ignores them must run one.
    let (_, net) = town("town05");
    let add = all_red(&net, dir.path());
    let mut s = s;
    s.additional.push(add);
    let blind = || Box::new(Blind::new(6.0)) as Box<dyn Agent>;
    let o = run_scenario(&s, &root(), &blind, dir.path()).unwrap();
    assert!(
        o.failures.iter().any(|f| f.starts_with("red_light: ")),
        "{:?}",
        o.failures
    );
    let x = junit_xml(&[o]);
    assert!(
        x.contains("failures=\"1\"")
            && x.contains("<failure message=\"")
            && x.contains("red_light"),
        "{x}"
    );
    // The expert passes the same scenario.
    let expert = || Box::new(tat_sumo::agent::expert::ExpertAgent::default()) as Box<dyn Agent>;
    let o = run_scenario(&s, &root(), &expert, &dir.path().join("expert")).unwrap();
    assert!(
        o.failures.iter().all(|f| !f.starts_with("red_light")),
        "{:?}",
        o.failures
    );
}
