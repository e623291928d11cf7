//! Unit tests on the hand-written `tests/fixtures/net/tiny.net.xml`.

use super::*;
use proptest::prelude::*;

const TINY: &str = include_str!("../../tests/fixtures/net/tiny.net.xml");

fn tiny() -> Net {
    Net::from_str(TINY, "tiny.net.xml").expect("the fixture parses")
}

fn lane(net: &Net, id: &str) -> LaneId {
    net.lane_by_id(id).unwrap_or_else(|| panic!("lane {id}"))
}

/// 1-based line of the first line of `text` containing `needle`.
fn line_of(text: &str, needle: &str) -> u32 {
    text.lines()
        .position(|l| l.contains(needle))
        .expect("needle in text") as u32
        + 1
}

#[test]
fn reads_every_element() {
    let net = tiny();
    assert_eq!(net.edges().len(), 5);
    assert_eq!(net.lanes().len(), 7);
    assert_eq!(net.junctions().len(), 4);
    assert_eq!(net.connections().len(), 4);
    assert_eq!(net.location.conv_boundary, [0.0, 0.0, 200.0, 200.0]);
    assert_eq!(net.location.proj_parameter, "!");

    let wj = net.edge(net.edge_by_id("WJ").unwrap());
    assert_eq!(wj.function, EdgeFunction::Normal);
    assert_eq!(net.junction(wj.to.unwrap()).id, "J");
    let internal = net.edge(net.edge_by_id(":J_1").unwrap());
    assert_eq!(internal.function, EdgeFunction::Internal);
    assert_eq!(net.junction(internal.from.unwrap()).id, "J");

    let wj0 = net.lane(lane(&net, "WJ_0"));
    assert_eq!(wj0.width.0, DEFAULT_LANE_WIDTH);
    assert_eq!(net.lane(lane(&net, "WJ_1")).width.0, 3.0);
    assert!(wj0.allows(VClass::Pedestrian) && wj0.allows(VClass::Passenger));
    assert!(!net.lane(lane(&net, "WJ_1")).allows(VClass::Pedestrian));
    assert!(net.lane(lane(&net, "JE_0")).is_pedestrian_only());
    assert_eq!(
        net.lane_beside(lane(&net, "WJ_0"), 1),
        Some(lane(&net, "WJ_1"))
    );
    assert_eq!(net.lane_beside(lane(&net, "WJ_0"), -1), None);

    let left = net.outgoing(lane(&net, "WJ_1")).next().unwrap();
    assert_eq!(left.dir, Direction::Left);
    assert_eq!(left.via, Some(lane(&net, ":J_1_0")));
    assert_eq!(left.link_index, Some(1));
    assert_eq!(net.traffic_light(left.tls.unwrap()).id, "J");

    let j = net.junction(net.junction_by_id("J").unwrap());
    assert_eq!(j.junction_type, "traffic_light");
    assert_eq!(j.inc_lanes, vec![lane(&net, "WJ_0"), lane(&net, "WJ_1")]);
    assert_eq!(j.shape.len(), 4);

    let tl = &net.traffic_lights()[0];
    assert_eq!(tl.programs.len(), 1);
    let phases = &tl.programs[0].phases;
    assert_eq!(phases.len(), 3);
    assert_eq!(phases[0].name, "go");
    assert_eq!(phases[2].min_dur, Some(Seconds(5.0)));
    assert_eq!(phases[2].max_dur, Some(Seconds(50.0)));
    assert_eq!(format!("{}", net.name(lane(&net, ":J_0_0"))), ":J_0_0");
}

#[test]
fn net_info_counts() {
    let info = NetInfo::of(&tiny());
    assert_eq!(
        (info.edges, info.lanes, info.junctions, info.tls),
        (3, 5, 4, 1)
    );
    assert_eq!((info.crossings, info.sidewalks), (0, 1));
    assert!((info.drivable_km - 0.468).abs() < 1e-12);
}

#[test]
fn routes_a_turn_only_the_other_lane_offers() {
    let net = tiny();
    let opts = RouteOptions::default();
    let r = net
        .route_lanes(lane(&net, "WJ_0"), 10.0, lane(&net, "JN_0"), 50.0, &opts)
        .unwrap();
    let ids: Vec<_> = r.lanes().map(|l| net.lane(l).id.as_str()).collect();
    assert_eq!(ids, ["WJ_0", "WJ_1", ":J_1_0", "JN_0"]);
    let kinds: Vec<_> = r.steps.iter().map(|s| s.kind).collect();
    assert_eq!(
        kinds,
        [
            StepKind::Start,
            StepKind::LaneChange,
            StepKind::Follow,
            StepKind::Follow
        ]
    );
    assert_eq!(r.lane_changes(), 1);
    assert!(
        (r.length.0 - (82.0 + 13.58 + 50.0)).abs() < 1e-9,
        "{}",
        r.length.0
    );
    assert!((r.cost - r.length.0 - opts.lane_change_penalty).abs() < 1e-9);
    assert_eq!(
        r.edges(&net),
        vec![net.edge_by_id("WJ").unwrap(), net.edge_by_id("JN").unwrap()]
    );

    let line = r.polyline(&net);
    assert!((line.points()[0] - Point2::new(10.0, -4.8)).norm() < 1e-9);
    assert!((line.points().last().unwrap() - Point2::new(101.6, 58.0)).norm() < 1e-9);

    // The same request twice gives the same route.
    assert_eq!(
        net.route_lanes(lane(&net, "WJ_0"), 10.0, lane(&net, "JN_0"), 50.0, &opts),
        Some(r)
    );
}

#[test]
fn routes_along_one_lane_and_refuses_what_is_closed() {
    let net = tiny();
    let opts = RouteOptions::default();
    let wj0 = lane(&net, "WJ_0");
    let r = net.route_lanes(wj0, 10.0, wj0, 50.0, &opts).unwrap();
    assert_eq!(r.steps.len(), 1);
    assert_eq!(r.length.0, 40.0);
    // Backwards on a dead-end net: nothing.
    assert_eq!(net.route_lanes(wj0, 50.0, wj0, 10.0, &opts), None);
    // A sidewalk is closed to cars; cars cannot reach it either.
    assert_eq!(
        net.route_lanes(wj0, 0.0, lane(&net, "JE_0"), 5.0, &opts),
        None
    );
    // Straight on from the left lane needs a change to the right lane.
    let r = net
        .route_lanes(lane(&net, "WJ_1"), 0.0, lane(&net, "JE_1"), 92.0, &opts)
        .unwrap();
    let ids: Vec<_> = r.lanes().map(|l| net.lane(l).id.as_str()).collect();
    assert_eq!(ids, ["WJ_1", "WJ_0", ":J_0_0", "JE_1"]);
}

#[test]
fn edge_routes() {
    let net = tiny();
    let (wj, jn, je) = (
        net.edge_by_id("WJ").unwrap(),
        net.edge_by_id("JN").unwrap(),
        net.edge_by_id("JE").unwrap(),
    );
    let r = net.route_edges(wj, jn, Some(VClass::Passenger)).unwrap();
    assert_eq!(r.edges, vec![wj, jn]);
    assert_eq!(r.length.0, 92.0 + 192.0);
    assert!(net.route_edges(jn, wj, None).is_none());
    // Pedestrians may walk WJ_0, whose only connection goes straight on: the left
    // turn is from WJ_1, closed to them.
    assert!(net.route_edges(wj, jn, Some(VClass::Pedestrian)).is_none());
    assert_eq!(
        net.route_edges(wj, je, Some(VClass::Pedestrian))
            .unwrap()
            .edges,
        vec![wj, je]
    );
}

#[test]
fn nearest_lane_with_filter() {
    let net = tiny();
    let p = net
        .nearest_lane(Point2::new(50.0, -5.0), 5.0, |_| true)
        .unwrap();
    assert_eq!(net.lane(p.lane).id, "WJ_0");
    assert!((p.s - 50.0).abs() < 1e-9 && (p.lateral + 0.2).abs() < 1e-9);
    let p = net
        .nearest_lane(Point2::new(50.0, -5.0), 5.0, |l| {
            !l.allows(VClass::Pedestrian)
        })
        .unwrap();
    assert_eq!(net.lane(p.lane).id, "WJ_1");
    assert!(net
        .nearest_lane(Point2::new(50.0, 50.0), 5.0, |_| true)
        .is_none());
    let walk = net
        .nearest_lane(Point2::new(150.0, -3.0), 10.0, Lane::is_pedestrian_only)
        .unwrap();
    assert_eq!(net.lane(walk.lane).id, "JE_0");
}

/// Parse `TINY` with `from` replaced by `to`; the error message.
fn broken(from: &str, to: &str) -> String {
    assert!(TINY.contains(from), "fixture holds {from:?}");
    let text = TINY.replacen(from, to, 1);
    Net::from_str(&text, "tiny.net.xml")
        .expect_err("broken net must fail")
        .to_string()
}

#[test]
fn bad_shape_names_file_line_element_attribute() {
    let msg = broken(
        "shape=\"0.00,-4.80 92.00,-4.80\"",
        "shape=\"0.00;-4.80 92.00\"",
    );
    let line = line_of(TINY, "<lane id=\"WJ_0\"");
    assert!(msg.starts_with(&format!("tiny.net.xml:{line}:")), "{msg}");
    assert!(
        msg.contains("<lane id=\"WJ_0\">: attribute \"shape\": expected \"x,y[,z] x,y[,z] ...\", found \"0.00;-4.80 92.00\""),
        "{msg}"
    );
}

#[test]
fn other_malformed_inputs_are_errors_with_positions() {
    let msg = broken(
        "<lane id=\"WJ_1\" index=\"1\" disallow=\"pedestrian\" speed=\"13.89\"",
        "<lane id=\"WJ_1\" index=\"1\" disallow=\"pedestrian\"",
    );
    assert!(
        msg.contains(&format!(":{}:", line_of(TINY, "<lane id=\"WJ_1\""))),
        "{msg}"
    );
    assert!(
        msg.contains("<lane id=\"WJ_1\">: attribute \"speed\": missing required attribute"),
        "{msg}"
    );

    let msg = broken("length=\"192.00\"", "length=\"19x\"");
    assert!(
        msg.contains("attribute \"length\": expected a non-negative number (m), found \"19x\""),
        "{msg}"
    );

    let msg = broken(
        "fromLane=\"1\" toLane=\"0\" via=\":J_1_0\"",
        "fromLane=\"7\" toLane=\"0\" via=\":J_1_0\"",
    );
    let line = line_of(TINY, "fromLane=\"1\" toLane=\"0\" via=\":J_1_0\"");
    assert!(msg.starts_with(&format!("tiny.net.xml:{line}:")), "{msg}");
    assert!(
        msg.contains("attribute \"fromLane\": names unknown lane \"WJ_7\""),
        "{msg}"
    );

    let msg = broken("via=\":J_0_0\"", "via=\":J_9_0\"");
    assert!(
        msg.contains("attribute \"via\": names unknown lane \":J_9_0\""),
        "{msg}"
    );

    let msg = broken("allow=\"pedestrian\"", "allow=\"pedestrain\"");
    assert!(
        msg.contains("expected SUMO vehicle classes, found \"pedestrain\""),
        "{msg}"
    );

    let msg = broken("<edge id=\"JN\"", "<edge id=\"JE\"");
    assert!(msg.contains("duplicate edge id \"JE\""), "{msg}");

    // Broken XML: roxmltree's position.
    let cut = &TINY[..TINY.find("<junction id=\"N\"").unwrap() + 10];
    let msg = Net::from_str(cut, "tiny.net.xml").unwrap_err().to_string();
    assert!(
        msg.starts_with("tiny.net.xml:") && msg.contains("XML:"),
        "{msg}"
    );
}

#[test]
fn lanes_with_impossible_numbers_are_refused_at_parse_time() {
    let line = line_of(TINY, "<lane id=\"WJ_0\"");
    let at = format!("tiny.net.xml:{line}:");
    for (from, to, want) in [
        (
            "length=\"92.00\"",
            "length=\"-92.00\"",
            "attribute \"length\": expected a non-negative number (m), found \"-92.00\"",
        ),
        (
            "speed=\"13.89\" length=\"92.00\"",
            "speed=\"-13.89\" length=\"92.00\"",
            "attribute \"speed\": expected a positive number (m/s), found \"-13.89\"",
        ),
        (
            "shape=\"0.00,-4.80 92.00,-4.80\"",
            "shape=\"0.00,-4.80\"",
            "attribute \"shape\": expected at least two points",
        ),
        (
            "shape=\"0.00,-4.80 92.00,-4.80\"",
            "shape=\"0.00,-4.80 92.00,1e12\"",
            "attribute \"shape\": expected",
        ),
    ] {
        let msg = broken(from, to);
        assert!(msg.starts_with(&at) && msg.contains(want), "{to}: {msg}");
    }
    let msg = broken(
        "<lane id=\"WJ_0\" index=\"0\"",
        "<lane id=\"WJ_0\" index=\"0\" width=\"-3\"",
    );
    assert!(
        msg.contains("attribute \"width\": expected a positive number (m), found \"-3\""),
        "{msg}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// Random truncations, deletions and insertions of the fixture: Ok or Err, never a panic.
    #[test]
    fn mutated_nets_never_panic(
        cut in 0usize..TINY.len(),
        del_at in 0usize..TINY.len(),
        del_len in 0usize..40,
        ins_at in 0usize..TINY.len(),
        ins in "[<>\"=/ ,.:_a-z0-9-]{0,12}",
        truncate in any::<bool>(),
    ) {
        let mut s: Vec<u8> = TINY.as_bytes().to_vec();
        let d = del_at.min(s.len());
        let e = (d + del_len).min(s.len());
        s.drain(d..e);
        let i = ins_at.min(s.len());
        s.splice(i..i, ins.bytes());
        if truncate {
            s.truncate(cut.min(s.len()));
        }
        // The fixture is ASCII and so is the insertion, so this is valid UTF-8.
        let text = String::from_utf8(s).unwrap();
        if let Ok(net) = Net::from_str(&text, "fuzz.net.xml") {
            let _ = NetInfo::of(&net);
            if let (Some(a), Some(b)) = (net.lane_ids().next(), net.lane_ids().last()) {
                let _ = net.route_lanes(a, 0.0, b, 1.0, &RouteOptions::default());
                let _ = net.nearest_lane(Point2::new(50.0, 0.0), 10.0, |_| true);
            }
        }
    }
}
