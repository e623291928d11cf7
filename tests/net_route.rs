//! Routing and the spatial index on nets made by SUMO's own tools: a netgenerate grid
//! and a real OSM-derived city net from the SUMO wheel.

use crate::util;
use tat_sumo::geom::Point2;
use tat_sumo::net::{EdgeFunction, LaneId, LaneRoute, Net, RouteOptions, StepKind, VClass};

/// Every step of `r` follows from the one before, every lane admits the class, and the
/// length adds up.
fn assert_valid(net: &Net, r: &LaneRoute, from: LaneId, to: LaneId, vclass: VClass) {
    assert_eq!(r.steps.first().unwrap().lane, from);
    assert_eq!(r.steps.last().unwrap().lane, to);
    assert_eq!(r.steps[0].kind, StepKind::Start);
    for w in r.steps.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        assert!(
            net.lane(b.lane).allows(vclass),
            "{} closed to {vclass}",
            net.name(b.lane)
        );
        match b.kind {
            StepKind::Follow => assert!(
                net.outgoing(a.lane)
                    .any(|c| c.via.unwrap_or(c.to_lane) == b.lane),
                "no connection {} -> {}",
                net.name(a.lane),
                net.name(b.lane)
            ),
            StepKind::LaneChange => {
                let (la, lb) = (net.lane(a.lane), net.lane(b.lane));
                assert_eq!(la.edge, lb.edge);
                assert_eq!(la.index.abs_diff(lb.index), 1);
            }
            StepKind::Start => panic!("Start after the first step"),
        }
    }
    let sum: f64 = r.steps.iter().map(|s| s.to - s.from).sum();
    assert!((sum - r.length.0).abs() < 1e-9);
    assert!(r.steps.iter().all(|s| s.to >= s.from));
}

fn car_lanes(net: &Net) -> Vec<LaneId> {
    net.lane_ids()
        .filter(|l| {
            net.lane_edge(*l).function == EdgeFunction::Normal
                && net.lane(*l).allows(VClass::Passenger)
        })
        .collect()
}

#[test]
fn grid_routes_are_valid_deterministic_and_no_shorter_than_edge_routes() {
    let tmp = tempfile::tempdir().unwrap();
    let net = Net::from_file(util::netgenerate_grid(tmp.path())).unwrap();
    let lanes = car_lanes(&net);
    assert_eq!(lanes.len(), 96);
    let opts = RouteOptions {
        vclass: Some(VClass::Passenger),
        lane_change_penalty: 0.0,
    };
    let mut routes = 0;
    let mut with_changes = 0;
    for (i, &a) in lanes.iter().enumerate().step_by(5) {
        for &b in lanes.iter().skip(i % 3).step_by(3) {
            if net.lane(a).edge == net.lane(b).edge {
                continue;
            }
            let r = net
                .route_lanes(a, 0.0, b, net.lane(b).length.0, &opts)
                .unwrap_or_else(|| panic!("no route {} -> {}", net.name(a), net.name(b)));
            assert_valid(&net, &r, a, b, VClass::Passenger);
            let e = net
                .route_edges(net.lane(a).edge, net.lane(b).edge, Some(VClass::Passenger))
                .unwrap();
            // The lane route drives every normal edge it uses in full and junctions
            // besides, so it is never shorter than the shortest edge route.
            assert!(
                r.length.0 >= e.length.0 - 1e-6,
                "{} < {}",
                r.length.0,
                e.length.0
            );
            assert_eq!(
                net.route_lanes(a, 0.0, b, net.lane(b).length.0, &opts)
                    .as_ref(),
                Some(&r)
            );
            with_changes += (r.lane_changes() > 0) as usize;
            routes += 1;
        }
    }
    assert!(routes > 200, "{routes}");
    assert!(with_changes > 0, "some turns need a lane change");

    // Pedestrians get from a sidewalk over a crossing to another street's sidewalk.
    let walks: Vec<LaneId> = net
        .lane_ids()
        .filter(|l| net.lane(*l).is_pedestrian_only())
        .collect();
    let walk = RouteOptions {
        vclass: Some(VClass::Pedestrian),
        lane_change_penalty: 10.0,
    };
    let crossed = walks
        .iter()
        .skip(1)
        .filter_map(|b| net.route_lanes(walks[0], 0.0, *b, 1.0, &walk))
        .any(|r| {
            r.lanes()
                .any(|l| net.lane_edge(l).function == EdgeFunction::Crossing)
        });
    assert!(crossed, "some walk uses a crossing");
}

#[test]
fn nearest_lane_finds_the_lane_a_point_lies_on() {
    let home = util::sumo().home.unwrap();
    let net = Net::from_file(home.join("tools/game/DRT/osm.net.xml")).unwrap();
    let lanes = car_lanes(&net);
    assert!(lanes.len() > 500, "{}", lanes.len());
    let mut exact = 0;
    for &l in lanes.iter().step_by(7) {
        let lane = net.lane(l);
        let pos = lane.length.0 * 0.5;
        let p = lane.point_at(pos);
        let hit = net
            .nearest_lane(p, 1.0, |x| x.allows(VClass::Passenger))
            .expect("a lane under the point");
        assert!(hit.distance < 1e-6);
        if hit.lane == l {
            exact += 1;
            assert!(
                (hit.s - pos).abs() < 1e-6 * lane.length.0.max(1.0),
                "{} vs {pos}",
                hit.s
            );
        }
        // Shift it 0.5 m to the right: still this lane, negative lateral offset.
        let d = lane.shape.direction_at(lane.shape_s(pos));
        let right = p + tat_sumo::geom::Vector2::new(d.y, -d.x) * 0.5;
        let seen = net.project_onto(l, right);
        assert!((seen.lateral + 0.5).abs() < 1e-6, "{}", seen.lateral);
    }
    // Points on a lane may also lie on an overlapping one (bidi edges, shared
    // geometry), so allow a few to resolve elsewhere at distance 0.
    assert!(exact * 10 >= (lanes.len() / 7) * 9, "{exact}");

    // Routing in a real city: a few pairs, every route valid.
    let opts = RouteOptions::default();
    let mut found = 0;
    for (&a, &b) in lanes.iter().step_by(97).zip(lanes.iter().rev().step_by(89)) {
        if let Some(r) = net.route_lanes(a, 0.0, b, 0.0, &opts) {
            assert_valid(&net, &r, a, b, VClass::Passenger);
            found += 1;
        }
    }
    assert!(found >= 5, "{found}");
    let far = net.nearest_lane(Point2::new(-1e4, -1e4), 50.0, |_| true);
    assert!(far.is_none());
}
