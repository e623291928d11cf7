//! An episode stepped from outside (`sim::SteppedEpisode`, what the Python package's
//! Gymnasium environment drives) runs the loop every episode runs: the same record
//! as `run_episode` for the same actions, the views the agent would see, a clear
//! error for an action out of turn, and an early stop that ends it.

use crate::sim::StandStill;
use crate::util::root;
use std::sync::Arc;
use std::time::{Duration, Instant};
use tat_sumo::control::Control;
use tat_sumo::net::Net;
use tat_sumo::scenario::{plan_route, Coords, PlanOptions, RouteFile};
use tat_sumo::sensors::Sensors;
use tat_sumo::sim::{
    run_episode, EpisodeConfig, StepAction, StepError, StepSetup, Stepped, SteppedEpisode,
};

fn setup(route: usize, dir: &std::path::Path) -> StepSetup {
    let net_path = root().join("sumo-nets/town05.net.xml");
    let net = Net::from_file(&net_path).unwrap();
    let file = RouteFile::read(&root().join("routes/town05_short.xml"), Coords::Net).unwrap();
    let spec = file.routes[route].clone();
    let plan = plan_route(&net, &spec, &PlanOptions::default()).unwrap();
    let mut cfg = EpisodeConfig::new(net_path, dir.to_path_buf());
    cfg.seed = 3;
    StepSetup {
        net: Arc::new(net),
        spec,
        plan: Arc::new(plan),
        cfg,
        index: route,
        events: Vec::new(),
        sensors: Sensors::default(),
        rig: Default::default(),
    }
}

/// Wait for the next view or the end.
fn next(ep: &mut SteppedEpisode) -> Stepped {
    loop {
        if let Some(s) = ep.next(Duration::from_millis(50)).unwrap() {
            return s;
        }
    }
}

/// Braking at every tick from outside ends the route as `run_episode` ends it for an
/// agent that stands still: timed out (a short route's timeout comes before the
/// 180 s of "blocked"), the same record (wall time aside),
/// one view per tick, and the route completion and infractions reported on the way.
#[test]
fn a_stepped_episode_ends_as_the_loop_ends_it() {
    let dir = tempfile::tempdir().unwrap();
    let s = setup(0, &dir.path().join("stepped"));
    let (net, spec, plan) = (s.net.clone(), s.spec.clone(), s.plan.clone());
    let mut cfg = s.cfg.clone();
    cfg.work_dir = dir.path().join("loop");
    let mut ep = SteppedEpisode::begin(s).unwrap();
    assert!(matches!(
        ep.act(StepAction::Control(Control::STOP)),
        Err(StepError::NotAwaiting(_))
    ));
    let mut views = 0u64;
    let ended = loop {
        match next(&mut ep) {
            Stepped::Running(v) => {
                assert_eq!(v.tick, views);
                assert!(v.infractions.is_empty() && v.route_completion.0 == 0.0);
                assert!(v.target.x.is_finite() && v.speed.0 == 0.0);
                views += 1;
                ep.act(StepAction::Control(Control::STOP)).unwrap();
            }
            Stepped::Ended(o) => break o,
        }
    };
    assert!(ep.has_ended() && ep.next(Duration::ZERO).is_err());
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let direct = rt
        .block_on(run_episode(
            &net,
            &spec,
            &plan,
            &mut StandStill,
            &cfg,
            0,
            &[],
        ))
        .unwrap();
    assert_eq!(ended.record.status.as_str(), "Failed - Agent timed out");
    let blank = |r: &tat_sumo::score::RouteRecord| {
        let mut r = r.clone();
        r.meta.duration_system = 0.0;
        r
    };
    assert_eq!(blank(&ended.record), blank(&direct.record));
    assert_eq!(ended.driven, direct.driven);
    assert_eq!(views, ended.stages.ticks);
    assert_eq!(views, direct.stages.ticks);
}

/// Waypoints are driven by the PID controller (the ego moves and completion grows);
/// dropping the episode mid-route stops it at once.
#[test]
fn waypoints_drive_the_ego_and_a_dropped_episode_stops() {
    let dir = tempfile::tempdir().unwrap();
    let mut ep = SteppedEpisode::begin(setup(1, dir.path())).unwrap();
    let mut last = None;
    for _ in 0..200 {
        let Stepped::Running(v) = next(&mut ep) else {
            panic!("the route ended within 10 s");
        };
        // Towards the target point at about 4 m/s (0.5 s apart, ego frame).
        let dir = v.target.coords.normalize();
        let wps = (1..=4)
            .map(|k| tat_sumo::geom::Point2::from(dir * 2.0 * k as f64))
            .collect();
        ep.act(StepAction::Waypoints(wps)).unwrap();
        last = Some(v);
    }
    let v = last.unwrap();
    assert!(v.speed.0 > 2.0, "speed {}", v.speed.0);
    assert!(v.route_completion.0 > 0.0, "RC {}", v.route_completion.0);
    let t = Instant::now();
    drop(ep);
    assert!(t.elapsed() < Duration::from_secs(5), "{:?}", t.elapsed());
}
