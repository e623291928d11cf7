//! The TraCI client against a real `sumo` 1.28 on a generated 3×3 grid town.

use std::path::Path;
use tat_sumo::geom::Point2;
use tat_sumo::provision::SumoInstall;
use tat_sumo::traci::constants::*;
use tat_sumo::traci::subscription::{self, Domain, Filter};
use tat_sumo::traci::vehicle::{AddVehicle, KeepRoute, MoveToXY};
use tat_sumo::traci::{
    person, route, simulation, trafficlight, vehicle, Client, Sumo, SumoConfig, TraciError,
};

const ROUTES: &str = r#"<routes>
  <vType id="car" length="4.5" width="1.8" height="1.5"/>
  <route id="east" edges="A0B0 B0C0"/>
  <route id="north" edges="C0C1 C1C2"/>
  <vehicle id="bg0" type="car" route="north" depart="0"/>
  <person id="p0" depart="0"><walk edges="A0B0 B0C0"/></person>
</routes>
"#;

/// A fresh grid town and route file in a temp dir, plus a config for it.
fn town() -> (tempfile::TempDir, SumoConfig) {
    let dir = tempfile::tempdir().unwrap();
    let install = SumoInstall::find().expect("SUMO 1.28 installed (scripts/setup.sh)");
    let net = dir.path().join("town.net.xml");
    let out = install
        .command("netgenerate")
        .args([
            "--grid",
            "--grid.number",
            "3",
            "--grid.length",
            "100",
            "--default.lanenumber",
            "2",
        ])
        .args(["--sidewalks.guess", "--crossings.guess", "--tls.guess"])
        .args(["--default-junction-type", "traffic_light", "-o"])
        .arg(&net)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "netgenerate: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rou = dir.path().join("town.rou.xml");
    std::fs::write(&rou, ROUTES).unwrap();
    let mut cfg = SumoConfig::new(&net);
    cfg.routes.push(rou);
    cfg.install = Some(install);
    (dir, cfg)
}

async fn start() -> (tempfile::TempDir, Sumo, Client) {
    let (dir, cfg) = town();
    let (sumo, client) = Sumo::start(&cfg).await.expect("sumo starts");
    (dir, sumo, client)
}

/// Add vehicle `id` on route "east" (A0B0 → B0C0, driving +x) departing now.
async fn add_car(c: &mut Client, id: &str) {
    c.call(vehicle::add(
        id,
        AddVehicle {
            type_id: "car",
            ..AddVehicle::on_route("east")
        },
    ))
    .await
    .unwrap();
}

fn near(a: Point2, b: Point2, tol: f64) -> bool {
    (a - b).norm() < tol
}

#[tokio::test]
async fn version_time_and_vehicle_state() {
    let (_d, _sumo, mut c) = start().await;
    assert_eq!(c.version().await.unwrap(), (22, "SUMO 1.28.0".to_string()));
    assert_eq!(c.call(simulation::delta_t()).await.unwrap(), 0.05);
    let bb = c.call(simulation::net_boundary()).await.unwrap();
    assert_eq!(bb.len(), 2);
    assert!(bb[1].x > 150.0 && bb[1].y > 150.0, "{bb:?}");
    add_car(&mut c, "ego").await;
    for _ in 0..40 {
        c.step().await.unwrap();
    }
    assert!((c.call(simulation::time()).await.unwrap() - 2.0).abs() < 1e-9);
    let p = c.call(vehicle::position("ego")).await.unwrap();
    let angle = c.call(vehicle::angle("ego")).await.unwrap();
    let speed = c.call(vehicle::speed("ego")).await.unwrap();
    assert!(p.x > 0.0 && p.x < 100.0, "{p:?}");
    assert!(
        (angle - 90.0).abs() < 1.0,
        "driving east = nav heading 90, got {angle}"
    );
    assert!(speed > 0.5, "{speed}");
    assert_eq!(c.call(vehicle::length("ego")).await.unwrap(), 4.5);
    assert_eq!(c.call(vehicle::road_id("ego")).await.unwrap(), "A0B0");
    assert_eq!(
        c.call(vehicle::route("ego")).await.unwrap(),
        ["A0B0", "B0C0"]
    );
    let ids = c.call(vehicle::id_list()).await.unwrap();
    assert!(
        ids.contains(&"ego".to_string()) && ids.contains(&"bg0".to_string()),
        "{ids:?}"
    );
    // The person from the route file walks on the sidewalk of A0B0.
    let pp = c.call(person::position("p0")).await.unwrap();
    assert!(pp.x > 0.0 && pp.x < 100.0 && pp.y.abs() < 10.0, "{pp:?}");
    assert!(c.call(person::speed("p0")).await.unwrap() > 0.1);
    assert!(c.call(simulation::min_expected_number()).await.unwrap() >= 2);
}

#[tokio::test]
async fn variable_subscription_refreshes_every_step() {
    let (_d, _sumo, mut c) = start().await;
    add_car(&mut c, "ego").await;
    c.step().await.unwrap();
    c.call(subscription::subscribe(
        Domain::VEHICLE,
        "ego",
        &[VAR_POSITION, VAR_SPEED, VAR_ANGLE],
    ))
    .await
    .unwrap();
    // The subscribe's own answer is already there.
    let first = c
        .subscriptions()
        .vars(Domain::VEHICLE, "ego")
        .unwrap()
        .point2(VAR_POSITION)
        .unwrap();
    let mut last = first;
    let mut moved = 0;
    for _ in 0..40 {
        c.step().await.unwrap();
        let v = c
            .subscriptions()
            .vars(Domain::VEHICLE, "ego")
            .expect("refreshed");
        let p = v.point2(VAR_POSITION).unwrap();
        assert_eq!(v.len(), 3);
        if p != last {
            moved += 1;
        }
        last = p;
    }
    assert!(moved > 30, "position changed in only {moved} of 40 steps");
    assert_eq!(c.call(vehicle::position("ego")).await.unwrap(), last);
}

#[tokio::test]
async fn two_context_subscriptions_on_one_ego() {
    let (_d, _sumo, mut c) = start().await;
    add_car(&mut c, "ego").await;
    add_car(&mut c, "follower").await;
    for _ in 0..10 {
        c.step().await.unwrap();
    }
    c.call(subscription::subscribe_context(
        Domain::VEHICLE,
        "ego",
        Domain::VEHICLE,
        50.0,
        &[VAR_POSITION],
    ))
    .await
    .unwrap();
    c.call(subscription::subscribe_context(
        Domain::VEHICLE,
        "ego",
        Domain::PERSON,
        50.0,
        &[VAR_POSITION, VAR_SPEED],
    ))
    .await
    .unwrap();
    for _ in 0..5 {
        c.step().await.unwrap();
    }
    let s = c.subscriptions();
    let cars = s
        .context(Domain::VEHICLE, "ego", Domain::VEHICLE)
        .expect("vehicle context");
    let peds = s
        .context(Domain::VEHICLE, "ego", Domain::PERSON)
        .expect("person context");
    let car_ids: Vec<_> = cars.ids().collect();
    assert!(
        car_ids.contains(&"ego") || car_ids.contains(&"follower"),
        "{car_ids:?}"
    );
    assert!(
        peds.get("p0").is_some(),
        "pedestrian p0 within 50 m: {:?}",
        peds.ids().collect::<Vec<_>>()
    );
    assert!(peds.get("p0").unwrap().f64(VAR_SPEED).is_some());
    assert_eq!(s.contexts().count(), 2);
    // A filter on the latest vehicle context subscription is accepted.
    c.call(subscription::subscribe_context(
        Domain::VEHICLE,
        "ego",
        Domain::VEHICLE,
        50.0,
        &[VAR_SPEED],
    ))
    .await
    .unwrap();
    c.call(subscription::add_filter(&Filter::Lanes(vec![0, 1, -1])))
        .await
        .unwrap();
    c.call(subscription::add_filter(&Filter::DownstreamDistance(80.0)))
        .await
        .unwrap();
    c.step().await.unwrap();
    assert!(c
        .subscriptions()
        .context(Domain::VEHICLE, "ego", Domain::VEHICLE)
        .is_some());
}

/// One tick's observations: ego position, bg0 speed and angle, time, departed ids.
type Obs = (Point2, f64, f64, f64, Vec<String>);

#[tokio::test]
async fn batched_tick_equals_separate_calls() {
    // Two SUMOs, same seed and inputs: one driven by one message per tick, the other by
    // one round trip per command in the order SUMO executes a batch (gets and sets
    // first, the step last). Every value must agree bit for bit.
    let (_d1, _s1, mut a) = start().await;
    let (_d2, _s2, mut b) = start().await;
    for c in [&mut a, &mut b] {
        add_car(c, "ego").await;
        for _ in 0..10 {
            c.step().await.unwrap();
        }
    }
    let (mut batched, mut separate): (Vec<Obs>, Vec<Obs>) = (Vec::new(), Vec::new());
    for k in 0..20 {
        let m = MoveToXY::new(20.0 + k as f64, -4.8, 90.0, KeepRoute::EXACT);
        let mut q = a.batch();
        let step = q.step(); // queued first on purpose: SUMO runs it last anyway
        q.push(vehicle::move_to_xy("ego", m));
        let pos = q.push(vehicle::position("ego"));
        let speed = q.push(vehicle::speed("bg0"));
        let angle = q.push(vehicle::angle("bg0"));
        let t = q.push(simulation::time());
        let dep = q.push(simulation::departed_ids());
        assert_eq!(q.len(), 7);
        let mut r = q.send().await.unwrap();
        assert!(r.first_error().is_none());
        assert_eq!(r.get(step).unwrap(), 0, "no subscriptions");
        batched.push((
            r.get(pos).unwrap(),
            r.get(speed).unwrap(),
            r.get(angle).unwrap(),
            r.get(t).unwrap(),
            r.get(dep).unwrap(),
        ));

        b.call(vehicle::move_to_xy("ego", m)).await.unwrap();
        separate.push((
            b.call(vehicle::position("ego")).await.unwrap(),
            b.call(vehicle::speed("bg0")).await.unwrap(),
            b.call(vehicle::angle("bg0")).await.unwrap(),
            b.call(simulation::time()).await.unwrap(),
            b.call(simulation::departed_ids()).await.unwrap(),
        ));
        b.step().await.unwrap();
    }
    assert_eq!(batched, separate);
    // Reads in a batch see the state before its step: time advances by one step per tick.
    assert!((batched[1].3 - batched[0].3 - 0.05).abs() < 1e-9);
    // moveToXY with keepRoute=2 placed the ego exactly where it was told, one step later.
    assert!(
        near(batched[19].0, Point2::new(38.0, -4.8), 1e-6),
        "{:?}",
        batched[19].0
    );
    let p = a.call(vehicle::position("ego")).await.unwrap();
    assert!(near(p, Point2::new(39.0, -4.8), 1e-6), "{p:?}");
}

#[tokio::test]
async fn subscriptions_deliver_post_step_state_in_the_step_reply() {
    let (_d, _sumo, mut c) = start().await;
    add_car(&mut c, "ego").await;
    c.step().await.unwrap();
    c.call(subscription::subscribe(
        Domain::VEHICLE,
        "ego",
        &[VAR_POSITION],
    ))
    .await
    .unwrap();
    c.call(subscription::subscribe(Domain::SIMULATION, "", &[VAR_TIME]))
        .await
        .unwrap();
    let mut q = c.batch();
    q.push(vehicle::move_to_xy(
        "ego",
        MoveToXY::new(50.0, -4.8, 90.0, KeepRoute::EXACT),
    ));
    let n = q.step();
    let mut r = q.send().await.unwrap();
    assert_eq!(r.get(n).unwrap(), 2);
    let s = r.subscriptions();
    assert!(near(
        s.vars(Domain::VEHICLE, "ego")
            .unwrap()
            .point2(VAR_POSITION)
            .unwrap(),
        Point2::new(50.0, -4.8),
        1e-6
    ));
    assert!(
        (s.vars(Domain::SIMULATION, "")
            .unwrap()
            .f64(VAR_TIME)
            .unwrap()
            - 0.1)
            .abs()
            < 1e-9
    );
}

#[tokio::test]
async fn refused_commands_leave_the_connection_usable() {
    let (_d, _sumo, mut c) = start().await;
    let err = c.call(vehicle::speed("no-such-vehicle")).await.unwrap_err();
    assert!(
        matches!(err, TraciError::Refused { cmd: 0xa4, .. }),
        "{err}"
    );
    assert!(!err.is_fatal());
    assert!(err.to_string().contains("no-such-vehicle"), "{err}");
    assert_eq!(c.call(simulation::time()).await.unwrap(), 0.0);
    // Inside a batch: the refusal is reported per handle, the neighbours still answer.
    let mut b = c.batch();
    let t0 = b.push(simulation::time());
    let bad = b.push(vehicle::set_speed("ghost", 3.0));
    let t1 = b.push(simulation::delta_t());
    let mut r = b.send().await.unwrap();
    assert_eq!(r.get(t0).unwrap(), 0.0);
    assert!(matches!(r.get(bad), Err(TraciError::Refused { .. })));
    assert!(r.first_error().is_some());
    match r.get(t1) {
        Ok(dt) => assert_eq!(dt, 0.05),
        Err(e) => assert!(matches!(e, TraciError::NotExecuted { .. }), "{e}"),
    }
    c.step().await.unwrap();
    assert!(!c.is_broken());
}

#[tokio::test]
async fn traffic_lights_read_and_set() {
    let (_d, _sumo, mut c) = start().await;
    let tls = c.call(trafficlight::id_list()).await.unwrap();
    assert!(!tls.is_empty());
    let tl = tls[0].as_str();
    let state = c.call(trafficlight::state(tl)).await.unwrap();
    let links = c.call(trafficlight::controlled_links(tl)).await.unwrap();
    let lanes = c.call(trafficlight::controlled_lanes(tl)).await.unwrap();
    assert_eq!(state.len(), links.len());
    assert_eq!(lanes.len(), links.len());
    assert!(state.chars().all(|ch| "rygGsuoO".contains(ch)), "{state}");
    assert!(links
        .iter()
        .flatten()
        .any(|l| !l.from_lane.is_empty() && !l.to_lane.is_empty()));
    assert!(c.call(trafficlight::next_switch(tl)).await.unwrap() > 0.0);
    assert_eq!(c.call(trafficlight::program(tl)).await.unwrap(), "0");
    let red = "r".repeat(state.len());
    c.call(trafficlight::set_state(tl, &red)).await.unwrap();
    c.step().await.unwrap();
    assert_eq!(c.call(trafficlight::state(tl)).await.unwrap(), red);
    c.call(trafficlight::set_program(tl, "0")).await.unwrap();
    c.call(trafficlight::set_phase(tl, 2)).await.unwrap();
    assert_eq!(c.call(trafficlight::phase(tl)).await.unwrap(), 2);
    assert!(c
        .call(trafficlight::set_phase(tl, 999))
        .await
        .unwrap_err()
        .to_string()
        .contains("999"));
}

#[tokio::test]
async fn forced_rear_end_collision_is_listed() {
    let (_d, _sumo, mut c) = start().await;
    add_car(&mut c, "lead").await;
    for _ in 0..20 {
        c.step().await.unwrap();
    }
    // Inserted behind the moving leader (insertion itself checks for safe gaps).
    add_car(&mut c, "rammer").await;
    let mut steps = 0;
    while c.call(vehicle::road_id("rammer")).await.unwrap() != "A0B0" {
        c.step().await.unwrap();
        steps += 1;
        assert!(steps < 200, "rammer not inserted within 10 s");
    }
    c.call(vehicle::set_speed("lead", 0.0)).await.unwrap();
    // No safe speed, no lane change: it must run into the stopped leader.
    c.call(vehicle::set_speed_mode("rammer", 0)).await.unwrap();
    c.call(vehicle::set_lane_change_mode("rammer", 0))
        .await
        .unwrap();
    c.call(vehicle::set_speed("rammer", 12.0)).await.unwrap();
    let mut found = None;
    for _ in 0..400 {
        let mut b = c.batch();
        b.step();
        let col = b.push(simulation::collisions());
        let ids = b.push(simulation::colliding_ids());
        let mut r = b.send().await.unwrap();
        let col = r.get(col).unwrap();
        let ids = r.get(ids).unwrap();
        if !col.is_empty() {
            found = Some((col, ids));
            break;
        }
    }
    let (col, ids) = match found {
        Some(f) => f,
        None => panic!(
            "no collision within 20 s: lead {:?} on {:?}, rammer {:?} on {:?}",
            c.call(vehicle::position("lead")).await,
            c.call(vehicle::lane_id("lead")).await,
            c.call(vehicle::position("rammer")).await,
            c.call(vehicle::lane_id("rammer")).await
        ),
    };
    assert_eq!(col[0].collider, "rammer");
    assert_eq!(col[0].victim, "lead");
    assert!(col[0].collider_speed > 1.0);
    assert!(col[0].lane.starts_with("A0B0"), "{:?}", col[0]);
    assert!(ids.contains(&"rammer".to_string()), "{ids:?}");
}

#[tokio::test]
async fn persons_and_routes_can_be_added_and_removed() {
    let (_d, _sumo, mut c) = start().await;
    c.call(route::add("loop", &["A0A1", "A1A2"])).await.unwrap();
    assert_eq!(
        c.call(route::edges("loop")).await.unwrap(),
        ["A0A1", "A1A2"]
    );
    c.call(person::add(
        "walker",
        "B0B1",
        10.0,
        DEPARTFLAG_NOW,
        "DEFAULT_PEDTYPE",
    ))
    .await
    .unwrap();
    c.call(person::append_walking_stage(
        "walker",
        &["B0B1", "B1B2"],
        50.0,
    ))
    .await
    .unwrap();
    c.call(vehicle::add("v", AddVehicle::on_route("loop")))
        .await
        .unwrap();
    for _ in 0..20 {
        c.step().await.unwrap();
    }
    assert_eq!(c.call(person::road_id("walker")).await.unwrap(), "B0B1");
    assert!(c
        .call(person::id_list())
        .await
        .unwrap()
        .contains(&"walker".to_string()));
    c.call(vehicle::set_color(
        "v",
        tat_sumo::traci::Color::rgb(255, 0, 0),
    ))
    .await
    .unwrap();
    assert_eq!(
        c.call(vehicle::color("v")).await.unwrap(),
        tat_sumo::traci::Color::rgb(255, 0, 0)
    );
    c.call(vehicle::slow_down("v", 0.0, 1.0)).await.unwrap();
    c.call(vehicle::set_signals("v", 0b1010)).await.unwrap();
    c.call(vehicle::set_lane_change_mode("v", 0)).await.unwrap();
    assert_eq!(c.call(vehicle::lane_change_mode("v")).await.unwrap(), 0);
    c.call(person::remove("walker", 3)).await.unwrap();
    c.call(vehicle::remove("v", 3)).await.unwrap();
    c.step().await.unwrap();
    assert!(!c
        .call(person::id_list())
        .await
        .unwrap()
        .contains(&"walker".to_string()));
    assert!(!c
        .call(vehicle::id_list())
        .await
        .unwrap()
        .contains(&"v".to_string()));
}

#[tokio::test]
async fn close_ends_sumo_and_the_client() {
    let (_d, mut sumo, mut c) = start().await;
    c.close().await.unwrap();
    let status = tokio::time::timeout(std::time::Duration::from_secs(20), sumo.wait())
        .await
        .unwrap()
        .unwrap();
    assert!(status.success(), "{status}");
    assert!(sumo.exit_status().is_some());
    assert!(matches!(c.step().await, Err(TraciError::Unusable(_))));
}

fn process_state(pid: u32) -> Option<char> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    stat.rsplit(')').next()?.trim().chars().next()
}

#[tokio::test]
async fn dropping_the_handle_stops_sumo() {
    let (_d, sumo, c) = start().await;
    let pid = sumo.pid().unwrap();
    assert!(matches!(process_state(pid), Some(s) if s != 'Z'));
    drop(c);
    drop(sumo);
    let mut gone = false;
    for _ in 0..100 {
        // Killed: either reaped already or a zombie awaiting tokio's reaper.
        if matches!(process_state(pid), None | Some('Z')) {
            gone = true;
            break;
        }
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
    }
    assert!(gone, "sumo {pid} still running");
}

#[tokio::test]
async fn a_failing_start_reports_sumo_output() {
    let (dir, mut cfg) = town();
    cfg.net = dir.path().join("missing.net.xml");
    let err = Sumo::start(&cfg).await.unwrap_err();
    let text = err.to_string();
    assert!(matches!(err, TraciError::Launch { .. }), "{text}");
    assert!(
        text.contains("missing.net.xml"),
        "SUMO's own error should be in the message: {text}"
    );
    assert!(Path::new(&cfg.routes[0]).exists());
}

/// Children of `parent` whose command is `name` (from /proc).
fn children_named(parent: u32, name: &str) -> Vec<u32> {
    let Ok(entries) = std::fs::read_dir("/proc") else {
        return Vec::new();
    };
    entries
        .flatten()
        .filter_map(|e| e.file_name().to_str()?.parse::<u32>().ok())
        .filter(|pid| {
            let Ok(stat) = std::fs::read_to_string(format!("/proc/{pid}/stat")) else {
                return false;
            };
            // pid (comm) state ppid ...
            let Some((head, rest)) = stat.rsplit_once(')') else {
                return false;
            };
            let comm = head.split_once('(').map(|(_, c)| c).unwrap_or("");
            let ppid = rest.split_whitespace().nth(1).and_then(|p| p.parse().ok());
            comm == name && ppid == Some(parent)
        })
        .collect()
}

/// tat-sumo killed while it drives (SIGKILL leaves it no say; SIGTERM is the usual
/// `kill`, and what a batch scheduler sends): its SUMO must not stay behind.
#[test]
fn sumo_dies_with_a_killed_tat_sumo() {
    for signal in [libc::SIGKILL, libc::SIGTERM] {
        let dir = tempfile::tempdir().unwrap();
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_tat-sumo"))
            .args([
                "run",
                "--net",
                "town05",
                "--agent",
                "expert",
                "--no-traffic",
            ])
            .arg("--out")
            .arg(dir.path().join("out"))
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let parent = child.id();
        let mut sumo = Vec::new();
        for _ in 0..600 {
            sumo = children_named(parent, "sumo");
            if !sumo.is_empty() {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        assert_eq!(sumo.len(), 1, "no sumo under tat-sumo {parent}");
        // SAFETY: a signal to our own child.
        unsafe {
            libc::kill(parent as i32, signal);
        }
        let _ = child.wait();
        let pid = sumo[0];
        let mut gone = false;
        for _ in 0..100 {
            if matches!(process_state(pid), None | Some('Z')) {
                gone = true;
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        assert!(gone, "signal {signal}: sumo {pid} outlived tat-sumo");
    }
}
