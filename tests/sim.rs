//! The closed loop in real SUMO: the ego placed by tat-sumo, SUMO's traffic reacting
//! to it, episodes scored by the criteria.

use crate::util::root;
use tat_sumo::agent::{Agent, AgentError, AgentInput, AgentOutput, RouteContext};
use tat_sumo::control::Control;
use tat_sumo::net::Net;
use tat_sumo::scenario::{plan_route, Coords, PlanOptions, RouteFile};
use tat_sumo::sensors::Sensors;
use tat_sumo::sim::{run_episode, EgoSpec, EpisodeConfig};
use tat_sumo::traci::subscription::Domain;
use tat_sumo::traci::vehicle::{self, AddVehicle, KeepRoute, MoveToXY};
use tat_sumo::traci::{route, Sumo, SumoConfig};
use tat_sumo::units::Meters;

/// An agent that never moves.
pub struct StandStill;

impl Agent for StandStill {
    fn name(&self) -> &str {
        "stand-still"
    }
    fn sensors(&self) -> Sensors {
        Sensors::default()
    }
    fn reset(&mut self, _: &RouteContext<'_>) {}
    fn run_step(&mut self, _: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        Ok(AgentOutput::new(Control::STOP, vec![]))
    }
}

/// A car behind the stopped ego stops behind it: SUMO's traffic sees an ego that
/// tat-sumo places with moveToXY (keepRoute=2) every step.
#[tokio::test]
async fn car_behind_a_stopped_ego_stops_behind_it() {
    let net_path = root().join("sumo-nets/town05.net.xml");
    let net = Net::from_file(&net_path).unwrap();
    let file = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    let plan = plan_route(&net, &file.routes[0], &PlanOptions::default()).unwrap();
    // The ego stands 60 m into the route's first lane (or its end, if shorter).
    let lane0 = net.lane(plan.steps[0].lane);
    let ego_pos = (plan.steps[0].from + 60.0).min(lane0.length.0 - 5.0);
    let edge = net.edge(lane0.edge).id.clone();
    let ego_len = EgoSpec::default().length;
    let centre = lane0.point_at(ego_pos - ego_len / 2.0);
    let yaw = lane0.shape.yaw_at(lane0.shape_s(ego_pos));
    let pose = tat_sumo::geom::Pose2::new(centre.x, centre.y, yaw);
    let (front, nav) = pose.to_sumo_front(Meters(ego_len));

    let (mut _sumo, mut c) = Sumo::start(&SumoConfig::new(&net_path)).await.unwrap();
    c.call(route::add("r", &[edge.as_str()])).await.unwrap();
    c.call(vehicle::add("ego", AddVehicle::on_route("r")))
        .await
        .unwrap();
    c.call(vehicle::set_speed_mode("ego", 0)).await.unwrap();
    let place = MoveToXY {
        match_threshold: 10.0,
        ..MoveToXY::new(front.x, front.y, nav.0, KeepRoute::EXACT)
    };
    for _ in 0..5 {
        let mut b = c.batch();
        b.push(vehicle::move_to_xy("ego", place));
        b.step();
        b.send().await.unwrap();
    }
    // A follower on the same lane, behind the ego, at speed.
    let mut add = AddVehicle::on_route("r");
    add.depart_lane = Box::leak(lane0.index.to_string().into_boxed_str());
    add.depart_pos = "0";
    add.depart_speed = "max";
    c.call(vehicle::add("follower", add)).await.unwrap();
    // It may not simply change lanes to pass.
    c.call(vehicle::set_lane_change_mode("follower", 0))
        .await
        .unwrap();
    c.call(tat_sumo::traci::subscription::subscribe(
        Domain::VEHICLE,
        "follower",
        &[
            tat_sumo::traci::constants::VAR_LANEPOSITION,
            tat_sumo::traci::constants::VAR_SPEED,
        ],
    ))
    .await
    .unwrap();
    let mut last = (0.0, 0.0);
    for _ in 0..(40.0 / 0.05) as usize {
        let mut b = c.batch();
        b.push(vehicle::move_to_xy("ego", place));
        b.step();
        let r = b.send().await.unwrap();
        if let Some(v) = r.subscriptions().vars(Domain::VEHICLE, "follower") {
            let pos = v.f64(tat_sumo::traci::constants::VAR_LANEPOSITION).unwrap();
            let speed = v.f64(tat_sumo::traci::constants::VAR_SPEED).unwrap();
            // Its front never reaches the ego's rear.
            assert!(
                pos < ego_pos - ego_len,
                "follower at {pos} passed into the ego (rear at {})",
                ego_pos - ego_len
            );
            last = (pos, speed);
        }
    }
    assert!(
        last.1 < 0.1,
        "the follower is still moving at {} m/s",
        last.1
    );
    let gap = ego_pos - ego_len - last.0;
    assert!(gap > 0.5 && gap < 10.0, "it stopped {gap} m behind the ego");
}

/// An agent that never moves is blocked after 180 s of game time: the route ends with
/// "Failed - Agent got blocked", one infraction, RC 0.
#[tokio::test]
async fn standing_still_is_blocked_after_180_s() {
    let net_path = root().join("sumo-nets/town05.net.xml");
    let net = Net::from_file(&net_path).unwrap();
    let file = RouteFile::read(&root().join("routes/town05_long.xml"), Coords::Net).unwrap();
    let spec = &file.routes[0];
    let plan = plan_route(&net, spec, &PlanOptions::default()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let mut cfg = EpisodeConfig::new(net_path, dir.path().to_path_buf());
    cfg.seed = 1;
    let out = run_episode(&net, spec, &plan, &mut StandStill, &cfg, 0, &[])
        .await
        .unwrap();
    assert_eq!(out.record.status.as_str(), "Failed - Agent got blocked");
    assert_eq!(out.record.infractions.vehicle_blocked.len(), 1);
    assert_eq!(out.record.scores.score_route.0, 0.0);
    let t = out.record.meta.duration_game;
    assert!((180.0..181.5).contains(&t), "blocked at {t} s");
    // It never moved.
    assert!(out.driven.iter().all(|p| (p - out.driven[0]).norm() < 1e-9));
}

/// Stands still, and on route "0" kills its SUMO (found by the work directory in its
/// command line) after 2 s of game time.
struct KillSumo {
    kill: bool,
    work_dir: std::path::PathBuf,
}

impl Agent for KillSumo {
    fn name(&self) -> &str {
        "kill-sumo"
    }
    fn sensors(&self) -> Sensors {
        Sensors::default()
    }
    fn reset(&mut self, route: &RouteContext<'_>) {
        self.kill = route.route.id == "0";
    }
    fn run_step(&mut self, input: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        if self.kill && input.time.0 > 2.0 {
            let pattern = self.work_dir.join("route_0").display().to_string();
            let _ = std::process::Command::new("pkill")
                .args(["-KILL", "-f", &pattern])
                .status();
            self.kill = false;
        }
        Ok(AgentOutput::new(Control::STOP, vec![]))
    }
}

/// A SUMO killed mid-route: that route is recorded as "Failed - Simulation crashed",
/// the batch goes on with the next route, and results.json holds both.
#[test]
fn a_sumo_killed_mid_route_is_recorded_and_the_batch_goes_on() {
    use tat_sumo::eval::batch::{run_batch, BatchConfig};
    let net_path = root().join("sumo-nets/town05.net.xml");
    let mut routes = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    routes.routes.truncate(2);
    let dir = tempfile::tempdir().unwrap();
    let work = dir.path().join("sumo");
    let mut cfg = BatchConfig::new(routes, net_path, dir.path().join("out"));
    cfg.episode.seed = 3;
    cfg.episode.work_dir = work.clone();
    let make = || {
        Box::new(KillSumo {
            kill: false,
            work_dir: work.clone(),
        }) as Box<dyn Agent>
    };
    let results = run_batch(&cfg, &make, &|_, _, _, _| {}).unwrap();
    assert_eq!(results.records.len(), 2);
    assert_eq!(
        results.records[0].status.as_str(),
        "Failed - Simulation crashed"
    );
    assert_ne!(
        results.records[1].status.as_str(),
        "Failed - Simulation crashed"
    );
    let written = tat_sumo::score::Results::read(&dir.path().join("out/results.json")).unwrap();
    assert_eq!(written.records.len(), 2);
    assert!(dir.path().join("out/summary.md").is_file());
}

fn batch(
    routes: RouteFile,
    net_path: std::path::PathBuf,
    out: std::path::PathBuf,
    traffic: bool,
) -> tat_sumo::eval::batch::BatchConfig {
    let mut cfg = tat_sumo::eval::batch::BatchConfig::new(routes, net_path, out);
    cfg.episode.seed = 7;
    cfg.episode.traffic = traffic.then_some(tat_sumo::sim::TrafficConfig {
        vehicles: 60,
        pedestrians: 30,
    });
    cfg.events.per_km = if traffic { 4.0 } else { 0.0 };
    cfg
}

fn expert() -> Box<dyn Agent> {
    Box::new(tat_sumo::agent::expert::ExpertAgent::default())
}

/// The expert on an empty town05 route: completed, DS 100, no infraction.
#[test]
fn expert_drives_a_clean_route_with_ds_100() {
    let mut routes = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    routes.routes.truncate(1);
    let dir = tempfile::tempdir().unwrap();
    let cfg = batch(
        routes,
        root().join("sumo-nets/town05.net.xml"),
        dir.path().to_path_buf(),
        false,
    );
    let r = tat_sumo::eval::batch::run_batch(&cfg, &expert, &|_, _, _, _| {}).unwrap();
    let rec = &r.records[0];
    assert_eq!(rec.status.as_str(), "Completed");
    assert_eq!(rec.scores.score_composed.0, 100.0);
    assert_eq!(rec.scores.score_penalty.0, 1.0);
    assert!(tat_sumo::score::InfractionKind::ALL
        .iter()
        .all(|&k| rec.count(k) == 0));
}

/// Same seed, same inputs: the same results.json, bit for bit, apart from the
/// wall-clock `duration_system` — with traffic, pedestrians and scripted events.
#[test]
fn same_seed_same_results() {
    let mut routes = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    routes.routes.truncate(2);
    let net = root().join("sumo-nets/town05.net.xml");
    let runs: Vec<String> = (0..2)
        .map(|_| {
            let dir = tempfile::tempdir().unwrap();
            let cfg = batch(routes.clone(), net.clone(), dir.path().to_path_buf(), true);
            tat_sumo::eval::batch::run_batch(&cfg, &expert, &|_, _, _, _| {}).unwrap();
            let text = std::fs::read_to_string(dir.path().join("results.json")).unwrap();
            // Blank the wall-clock fields only.
            text.lines()
                .map(|l| {
                    if l.contains("\"duration_system\"") {
                        "duration_system"
                    } else {
                        l
                    }
                })
                .collect::<Vec<_>>()
                .join("\n")
        })
        .collect();
    assert!(runs[0].contains("RouteScenario_1"));
    assert_eq!(runs[0], runs[1]);
}

/// A net nobody here made (one of SUMO's own), routes in the net's coordinates and
/// in CARLA world coordinates: the expert drives them with no change to the code.
#[test]
fn expert_drives_a_foreign_net_in_net_and_carla_coordinates() {
    let home = crate::util::sumo().home.expect("SUMO_HOME");
    let net_path = home.join("tools/game/grid6/grid6.net.xml");
    let net = Net::from_file(&net_path).unwrap();
    let routes = tat_sumo::scenario::generate_routes(
        &net,
        &tat_sumo::scenario::GenConfig::new("grid6", 2, 150.0, 300.0, 4),
    )
    .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let off = tat_sumo::geom::Vector2::from(net.location.net_offset);
    let mut carla = routes.clone();
    for r in &mut carla.routes {
        for k in &mut r.keypoints {
            (k.x, k.y) = tat_sumo::geom::net_to_carla(k.xy(), off);
        }
    }
    let carla_path = dir.path().join("carla.xml");
    std::fs::write(&carla_path, carla.to_xml()).unwrap();
    let carla_read = RouteFile::read(&carla_path, Coords::Carla { net_offset: off }).unwrap();
    for (name, file) in [("net", routes), ("carla", carla_read)] {
        let out = dir.path().join(name);
        let cfg = batch(file, net_path.clone(), out, false);
        let r = tat_sumo::eval::batch::run_batch(&cfg, &expert, &|_, _, _, _| {}).unwrap();
        for rec in &r.records {
            assert_eq!(
                rec.status.as_str(),
                "Completed",
                "{name}: {:?}",
                rec.infractions
            );
            assert!(rec.scores.score_route.0 == 100.0);
        }
    }
}

fn blank_wall_clock(text: &str) -> String {
    text.lines()
        .map(|l| {
            if l.contains("\"duration_system\"") {
                "duration_system"
            } else {
                l
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Three shards merged equal one unsharded run, and a run stopped after its first
/// shard and resumed equals it too (wall-clock fields aside).
#[test]
fn shards_merged_and_resumed_runs_equal_the_unsharded_run() {
    use tat_sumo::eval::batch::{run_batch, Shard};
    let mut routes = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    routes.routes.truncate(3);
    let net = root().join("sumo-nets/town05.net.xml");
    let dir = tempfile::tempdir().unwrap();
    let run = |out: &str, shard: Option<Shard>, resume: bool| {
        let mut cfg = batch(routes.clone(), net.clone(), dir.path().join(out), false);
        cfg.shard = shard;
        cfg.resume = resume;
        run_batch(&cfg, &expert, &|_, _, _, _| {}).unwrap()
    };
    run("all", None, false);
    let parts: Vec<_> = (0..3)
        .map(|i| {
            run(
                &format!("shard{i}"),
                Some(Shard { index: i, count: 3 }),
                false,
            )
        })
        .collect();
    assert!(
        parts.iter().all(|p| p.records.len() == 1),
        "disjoint shards of one route each"
    );
    let merged = tat_sumo::score::merge(&parts);
    merged.write(&dir.path().join("merged.json")).unwrap();
    let whole = std::fs::read_to_string(dir.path().join("all/results.json")).unwrap();
    let merged = std::fs::read_to_string(dir.path().join("merged.json")).unwrap();
    assert_eq!(blank_wall_clock(&whole), blank_wall_clock(&merged));

    // Stopped after shard 0's route, then resumed over the whole file.
    run("resumed", Some(Shard { index: 0, count: 3 }), false);
    let resumed = run("resumed", None, true);
    assert_eq!(resumed.records.len(), 3);
    let resumed = std::fs::read_to_string(dir.path().join("resumed/results.json")).unwrap();
    assert_eq!(blank_wall_clock(&whole), blank_wall_clock(&resumed));
}
