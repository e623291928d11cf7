//! Sensor geometry: boxes land where the rig's geometry says (BEV pixels, camera
//! rectangle), near boxes hide far ones, signal heads show the light's state, the
//! histogram's height split separates ground from obstacles, the same inputs give
//! the same bytes, any net gets a scene, and odd input never panics.
//!
//! Expected pixels are computed here from the documented rig (LiDAR at (1.3, 0, 2.5)
//! and camera at (1.3, 0, 2.3) in the ego frame; BEV row 0 = 32 m ahead, column 0 =
//! 16 m left, 8 px/m; u = cx − f·y/x, v = cy − f·z/x), not read back from the sensors.
//! Exact scenes come from small hand-written nets (flat, no buildings where that
//! matters); the determinism test uses town05.

use std::collections::BTreeMap;

use tat_sumo::draw::topdown::{self, Overlay, TopDownConfig};
use tat_sumo::geom::{Point2, Pose2};
use tat_sumo::net::Net;
use tat_sumo::sensors::lidar::{self, LidarPoint};
use tat_sumo::sensors::scene::LAMP_Z_OFFSETS;
use tat_sumo::sensors::scene::{Lamp, SignalHeads, LAMP_SIZE_M};
use tat_sumo::sensors::Sensors;
use tat_sumo::sensors::{
    camera, observe, Bev, CameraFrame, Class, PointCloud, Scene, SceneConfig, SensorRig, Sweep,
};
use tat_sumo::world::{Actor, ActorKind, Ego, World};

use crate::util::root;

// ---------------------------------------------------------------------------------
// Nets, worlds, rig geometry.

/// A straight two-lane road along +x from (0, 0) to (300, 0), lanes at y = −4.8 and
/// −1.6 (3.2 m wide, so the road spans y ∈ [−6.4, 0]); with `sidewalk`, a 2 m
/// pedestrian-only lane beside it at y = −7.4.
fn straight_net(sidewalk: bool) -> Net {
    let walk = if sidewalk {
        r#"<lane id="WE_s" index="0" allow="pedestrian" speed="2.00" length="300.00" width="2.00" shape="0.00,-7.40 300.00,-7.40"/>"#
    } else {
        ""
    };
    let (i0, i1) = if sidewalk { (1, 2) } else { (0, 1) };
    let xml = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20">
    <location netOffset="0.00,0.00" convBoundary="0.00,-10.00,300.00,10.00" origBoundary="0.00,-10.00,300.00,10.00" projParameter="!"/>
    <edge id="WE" from="W" to="E" priority="1">
        {walk}
        <lane id="WE_{i0}" index="{i0}" speed="13.89" length="300.00" shape="0.00,-4.80 300.00,-4.80"/>
        <lane id="WE_{i1}" index="{i1}" speed="13.89" length="300.00" shape="0.00,-1.60 300.00,-1.60"/>
    </edge>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes=""/>
    <junction id="E" type="dead_end" x="300.00" y="0.00" incLanes="WE_{i0} WE_{i1}" intLanes=""/>
</net>
"#
    );
    Net::from_str(&xml, "straight.net.xml").expect("the hand-written net parses")
}

/// A scene with nothing upright in it: ground only (no lots get buildings).
fn flat_scene(net: &Net) -> Scene {
    Scene::build(
        net,
        &SceneConfig {
            empty_lot_fraction: 1.0,
            ..SceneConfig::default()
        },
    )
}

fn world(ego: Pose2, actors: Vec<Actor>) -> World {
    World {
        time: tat_sumo::units::Seconds(0.0),
        ego: Ego {
            pose: ego,
            speed: 0.0,
            length: 4.5,
            width: 1.8,
            height: 1.5,
        },
        actors,
        lights: BTreeMap::new(),
    }
}

/// An actor whose box centre sits at `(x, y)` in the ego frame of `ego`, turned `yaw`
/// relative to the ego, of `size` = length × width × height.
fn actor_at(
    id: &str,
    kind: ActorKind,
    ego: &Pose2,
    x: f64,
    y: f64,
    yaw: f64,
    size: [f64; 3],
) -> Actor {
    let p = ego_to_net(ego, x, y);
    Actor {
        id: id.into(),
        kind,
        type_id: "t".into(),
        pose: Pose2::new(p.x, p.y, ego.yaw + yaw),
        speed: 0.0,
        length: size[0],
        width: size[1],
        height: size[2],
    }
}

fn ego_to_net(ego: &Pose2, x: f64, y: f64) -> Point2 {
    let (s, c) = ego.yaw.sin_cos();
    Point2::new(ego.x + c * x - s * y, ego.y + s * x + c * y)
}

fn net_to_ego(ego: &Pose2, p: Point2) -> (f64, f64) {
    let (s, c) = ego.yaw.sin_cos();
    let (dx, dy) = (p.x - ego.x, p.y - ego.y);
    (c * dx + s * dy, -s * dx + c * dy)
}

const LIDAR_MOUNT: [f64; 3] = [1.3, 0.0, 2.5];
const CAMERA_MOUNT: [f64; 3] = [1.3, 0.0, 2.3];
const PX_PER_M: f64 = 8.0;
/// 400 / (2 tan 50°) ≈ 167.82 px (TAT.md's 100° over 400 px).
const FOCAL: f64 = 167.819_926_235_456;

/// An actor's footprint corners in the LiDAR's frame (x, y).
fn footprint_in_sensor(ego: &Pose2, a: &Actor) -> Vec<(f64, f64)> {
    a.corners()
        .iter()
        .map(|&p| {
            let (x, y) = net_to_ego(ego, p);
            (x - LIDAR_MOUNT[0], y - LIDAR_MOUNT[1])
        })
        .collect()
}

/// Where a net-frame point projects in the camera (u, v), and its depth.
fn project(ego: &Pose2, p: [f64; 3]) -> (f64, f64, f64) {
    let [x, y, z] = camera_point(ego, p);
    (128.0 - FOCAL * y / x, 128.0 - FOCAL * z / x, x)
}

/// The 8 corners of an actor's box (standing on z = `base`), net frame.
fn box_corners_3d(a: &Actor, base: f64) -> Vec<[f64; 3]> {
    a.corners()
        .iter()
        .flat_map(|p| [[p.x, p.y, base], [p.x, p.y, base + a.height]])
        .collect()
}

/// The camera's near plane, metres (nothing nearer is drawn).
const NEAR: f64 = 0.1;

/// A net-frame point in the camera's frame (x forward, y left, z up).
fn camera_point(ego: &Pose2, p: [f64; 3]) -> [f64; 3] {
    let (x, y) = net_to_ego(ego, Point2::new(p[0], p[1]));
    [
        x - CAMERA_MOUNT[0],
        y - CAMERA_MOUNT[1],
        p[2] - CAMERA_MOUNT[2],
    ]
}

/// The silhouette of an actor's box in the camera: the convex hull of the projections
/// of the box's part in front of the near plane (its corners there, and where its
/// edges cross the plane).
fn camera_hull(ego: &Pose2, a: &Actor, base: f64) -> Vec<(f64, f64)> {
    let c: Vec<[f64; 3]> = box_corners_3d(a, base)
        .into_iter()
        .map(|p| camera_point(ego, p))
        .collect();
    // Corners come as (bottom, top) pairs around the footprint.
    let mut edges = Vec::new();
    for i in 0..4 {
        let j = (i + 1) % 4;
        edges.extend([(2 * i, 2 * i + 1), (2 * i, 2 * j), (2 * i + 1, 2 * j + 1)]);
    }
    let mut kept: Vec<[f64; 3]> = c.iter().copied().filter(|p| p[0] >= NEAR).collect();
    for (i, j) in edges {
        let (p, q) = (c[i], c[j]);
        if (p[0] >= NEAR) != (q[0] >= NEAR) {
            let t = (NEAR - p[0]) / (q[0] - p[0]);
            kept.push([NEAR, p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])]);
        }
    }
    assert!(
        kept.len() >= 3,
        "test set-up: the box is in front of the camera"
    );
    convex_hull(
        kept.iter()
            .map(|p| (128.0 - FOCAL * p[1] / p[0], 128.0 - FOCAL * p[2] / p[0]))
            .collect(),
    )
}

/// Checks that the camera's `class` pixels are exactly `hull`'s inside, up to `margin`
/// pixels: every pixel centre deeper inside is `class`, none farther outside is.
/// Returns how many pixels lie deeper inside.
fn assert_silhouette(frame: &CameraFrame, hull: &[(f64, f64)], class: Class, margin: f64) -> usize {
    let (mut interior, mut missing, mut stray) = (0, Vec::new(), Vec::new());
    for (u, v) in pixels() {
        let d = depth_in(hull, (u as f64 + 0.5, v as f64 + 0.5));
        let is = frame.class_at(u, v) == class;
        if d >= margin {
            interior += 1;
            if !is {
                missing.push((u, v));
            }
        } else if d <= -margin && is {
            stray.push((u, v));
        }
    }
    assert!(
        missing.is_empty(),
        "inside the silhouette but not {class:?}: {missing:?}"
    );
    assert!(stray.is_empty(), "{class:?} off its silhouette: {stray:?}");
    interior
}

/// Counter-clockwise convex hull (Andrew's monotone chain).
fn convex_hull(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    pts.dedup();
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64)> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// How far `p` lies inside the convex counter-clockwise polygon `poly` (negative
/// outside; outside, its magnitude is at most the true distance).
fn depth_in(poly: &[(f64, f64)], p: (f64, f64)) -> f64 {
    let mut d = f64::INFINITY;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (ex, ey) = (b.0 - a.0, b.1 - a.1);
        let len = (ex * ex + ey * ey).sqrt();
        d = d.min((ex * (p.1 - a.1) - ey * (p.0 - a.0)) / len);
    }
    d
}

/// Pixel centres of the 256 × 256 images.
fn pixels() -> impl Iterator<Item = (u32, u32)> {
    (0..256u32).flat_map(|v| (0..256u32).map(move |u| (u, v)))
}

/// A BEV pixel's centre in the LiDAR's frame (x forward, y left).
fn bev_pixel_centre(row: usize, col: usize) -> (f64, f64) {
    (
        32.0 - (row as f64 + 0.5) / PX_PER_M,
        16.0 - (col as f64 + 0.5) / PX_PER_M,
    )
}

fn cast(scene: &Scene, w: &World) -> PointCloud {
    lidar::cast(scene, w, &SensorRig::default().lidar, Sweep::Half, 0)
}

fn bev_of(points: Vec<LidarPoint>) -> Bev {
    let cloud = PointCloud {
        rays: points.len(),
        points,
    };
    Bev::from_points(&cloud, &SensorRig::default().bev)
}

fn of_class(cloud: &PointCloud, class: Class) -> Vec<LidarPoint> {
    cloud
        .points
        .iter()
        .copied()
        .filter(|p| p.class == class)
        .collect()
}

fn render(scene: &Scene, w: &World) -> CameraFrame {
    camera::render(scene, w, &SensorRig::default().camera)
}

fn count_class(frame: &CameraFrame, class: Class) -> usize {
    frame.semantic.iter().filter(|&&c| c == class as u8).count()
}

/// Whether the segment from the origin to `p` passes through the axis-aligned box
/// `[lo, hi]` before reaching `p` (slab test, own implementation).
fn segment_crosses_box(p: [f64; 3], lo: [f64; 3], hi: [f64; 3], before: f64) -> bool {
    let (mut t0, mut t1) = (0.0f64, 1.0 - before);
    for k in 0..3 {
        if p[k].abs() < 1e-12 {
            if 0.0 < lo[k] || 0.0 > hi[k] {
                return false;
            }
            continue;
        }
        let (mut a, mut b) = (lo[k] / p[k], hi[k] / p[k]);
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        t0 = t0.max(a);
        t1 = t1.min(b);
        if t0 > t1 {
            return false;
        }
    }
    true
}

// ---------------------------------------------------------------------------------
// A box at a known pose.

#[test]
fn a_box_ahead_lands_in_the_expected_bev_pixels_and_camera_rectangle() {
    let net = straight_net(false);
    let scene = flat_scene(&net);
    assert_eq!(scene.solids.len(), 0, "test set-up: nothing upright");
    // Straight along the road, and turned (also near ±π) so that the ego frame is not
    // the net's.
    for ego in [0.0, 0.6, 3.0, -2.6].map(|yaw| Pose2::new(100.0, -3.2, yaw)) {
        let car = actor_at(
            "car",
            ActorKind::Vehicle,
            &ego,
            15.0,
            1.0,
            0.3,
            [4.5, 1.8, 1.5],
        );
        let w = world(ego, vec![car.clone()]);

        // LiDAR: every point of the car lies on its footprint, and the obstacle channel
        // is lit inside the footprint and nowhere else.
        let cloud = cast(&scene, &w);
        let foot = convex_hull(footprint_in_sensor(&ego, &car));
        let car_pts = of_class(&cloud, Class::Vehicle);
        assert!(
            car_pts.len() > 50,
            "the car is seen: {} points",
            car_pts.len()
        );
        for p in &car_pts {
            let (x, y) = (p.xyz[0] as f64, p.xyz[1] as f64);
            assert!(
                depth_in(&foot, (x, y)) > -0.02,
                "car point ({x:.3}, {y:.3}) off its footprint {foot:?}"
            );
            // On the box: between the ground and the roof (sensor frame z).
            assert!((-2.5 - 1e-3..=-1.0 + 1e-3).contains(&(p.xyz[2] as f64)));
        }
        let others: Vec<_> = cloud
            .points
            .iter()
            .filter(|p| p.class != Class::Vehicle)
            .collect();
        assert!(others
            .iter()
            .all(|p| matches!(p.class, Class::Road | Class::Marking | Class::Terrain)));
        let bev = Bev::from_points(&cloud, &SensorRig::default().bev);
        let (mut inside, mut outside) = (0, Vec::new());
        for r in 0..bev.rows {
            for c in 0..bev.cols {
                if bev.at(1, r, c) == 0.0 {
                    continue;
                }
                // A pixel holding a point of the footprint has its centre within half a
                // diagonal (0.09 m) of it.
                let d = depth_in(&foot, bev_pixel_centre(r, c));
                if d > -0.1 {
                    inside += 1;
                } else {
                    outside.push((r, c, d));
                }
            }
        }
        assert!(outside.is_empty(), "channel 1 lit off the car: {outside:?}");
        assert!(inside >= 20, "channel 1 lit on the car: {inside} pixels");
        // The rows and columns: the footprint's extent at 8 px/m from 32 m ahead and
        // 16 m left. By hand: the box turned 0.3 rad reaches ±(2.25 cos 0.3 + 0.9 sin
        // 0.3) = ±2.415 m along x and ±1.524 m along y, so x ∈ [11.285, 16.115] m ahead
        // of the sensor (rows 127..=165), y ∈ [−0.525, 2.525] m (columns 107..=132).
        let xs = foot.iter().map(|p| p.0);
        let ys = foot.iter().map(|p| p.1);
        let row_lo = ((32.0 - xs.clone().fold(f64::MIN, f64::max)) * PX_PER_M).floor() as usize;
        let row_hi = ((32.0 - xs.fold(f64::MAX, f64::min)) * PX_PER_M).floor() as usize;
        let col_lo = ((16.0 - ys.clone().fold(f64::MIN, f64::max)) * PX_PER_M).floor() as usize;
        let col_hi = ((16.0 - ys.fold(f64::MAX, f64::min)) * PX_PER_M).floor() as usize;
        assert_eq!((row_lo, row_hi, col_lo, col_hi), (127, 165, 107, 132));
        for r in 0..bev.rows {
            for c in 0..bev.cols {
                if bev.at(1, r, c) > 0.0 {
                    assert!(
                        (row_lo..=row_hi).contains(&r) && (col_lo..=col_hi).contains(&c),
                        "pixel ({r}, {c}) outside rows {row_lo}..={row_hi}, cols {col_lo}..={col_hi}"
                    );
                }
            }
        }

        // Camera: the box's silhouette is the hull of its projected corners.
        let frame = render(&scene, &w);
        let hull = camera_hull(&ego, &car, 0.0);
        let interior = assert_silhouette(&frame, &hull, Class::Vehicle, 0.5);
        assert!(
            interior > 200,
            "test set-up: a sizeable silhouette ({interior} px)"
        );
        // Depth there is the distance along the axis to the box (between its nearest
        // and farthest corner).
        let depths: Vec<f64> = box_corners_3d(&car, 0.0)
            .into_iter()
            .map(|p| project(&ego, p).2)
            .collect();
        let (dmin, dmax) = (
            depths.iter().copied().fold(f64::MAX, f64::min),
            depths.iter().copied().fold(f64::MIN, f64::max),
        );
        for (u, v) in pixels().filter(|&(u, v)| frame.class_at(u, v) == Class::Vehicle) {
            let d = frame.depth[(v * 256 + u) as usize] as f64;
            assert!(
                (dmin - 1e-3..=dmax + 1e-3).contains(&d),
                "depth {d} at ({u}, {v})"
            );
        }
    }
}

#[test]
fn the_flat_ground_is_where_the_camera_and_lidar_geometry_put_it() {
    let scene = flat_scene(&straight_net(false));
    let ego = Pose2::new(100.0, -3.2, 0.4);
    let w = world(ego, vec![]);
    // Camera: the row below the horizon at v sees the ground at depth 2.3·f / (v − cy)
    // (pixel centres), nothing above it.
    let frame = render(&scene, &w);
    for (u, v) in pixels() {
        let dv = v as f64 + 0.5 - 128.0;
        let depth = frame.depth[(v * 256 + u) as usize] as f64;
        let want = if dv > 0.0 {
            2.3 * FOCAL / dv
        } else {
            f64::INFINITY
        };
        if want <= 150.0 {
            assert!(
                (depth - want).abs() <= 1e-4 * want,
                "({u}, {v}): depth {depth}, want {want}"
            );
            assert_ne!(frame.class_at(u, v), Class::Sky);
        } else {
            assert!(
                depth.is_infinite() && frame.class_at(u, v) == Class::Sky,
                "({u}, {v})"
            );
        }
    }
    // LiDAR: ground returns lie on z = −2.5 in the sensor frame, at the range their
    // channel's elevation gives; the top 16 channels (+10° … 0.5°) see nothing.
    let cfg = SensorRig::default().lidar;
    let cloud = cast(&scene, &w);
    assert!(!cloud.points.is_empty());
    for p in &cloud.points {
        let [x, y, z] = p.xyz.map(|v| v as f64);
        assert!((z + 2.5).abs() < 1e-4, "{p:?}");
        let el = z.atan2(x.hypot(y));
        let nearest = (0..cfg.channels)
            .map(|i| (cfg.elevation(i) - el).abs())
            .fold(f64::MAX, f64::min);
        assert!(nearest < 1e-5, "elevation {el} is no channel's");
        assert!(el < 0.0 && x.hypot(y) <= 85.0);
    }
    // A half sweep looks ahead: 938 columns a revolution, 469 a half, all x ≥ 0.
    assert_eq!(cfg.columns_per_revolution(), 938);
    assert_eq!(cloud.rays, 469 * 64);
    assert!(cloud.points.iter().all(|p| p.xyz[0] >= -1e-3));
    // 48 channels point down; all their rays meet the ground within 85 m but for the
    // three shallowest channels' (steeper than atan(2.5 / 85) = 1.69° down: 45).
    let down = (0..64).filter(|&i| cfg.elevation(i) < 0.0).count();
    assert_eq!(down, 48);
    let reach = (0..64)
        .filter(|&i| cfg.elevation(i) < 0.0 && 2.5 / (-cfg.elevation(i)).tan() <= 85.0)
        .count();
    assert_eq!(reach, 45);
    assert_eq!(cloud.points.len(), 469 * reach);
}

#[test]
fn a_box_behind_is_seen_whole_across_the_full_sweeps_seam() {
    // A full sweep starts and ends straight behind: a box there is cut by the seam.
    let scene = flat_scene(&straight_net(false));
    for ego in [0.0, 2.0, -3.1].map(|yaw| Pose2::new(100.0, -3.2, yaw)) {
        let seen = |x: f64, y: f64| {
            let car = actor_at("car", ActorKind::Vehicle, &ego, x, y, 0.0, [4.5, 1.8, 1.5]);
            let w = world(ego, vec![car.clone()]);
            let cloud = lidar::cast(&scene, &w, &SensorRig::default().lidar, Sweep::Full, 0);
            let foot = convex_hull(footprint_in_sensor(&ego, &car));
            let pts = of_class(&cloud, Class::Vehicle);
            for p in &pts {
                assert!(depth_in(&foot, (p.xyz[0] as f64, p.xyz[1] as f64)) > -0.02);
            }
            pts
        };
        // The same car 10 m ahead of the sensor and 10 m behind it: mirror images.
        let ahead = seen(LIDAR_MOUNT[0] + 10.0, 0.0);
        let behind = seen(LIDAR_MOUNT[0] - 10.0, 0.0);
        assert!(ahead.len() > 50);
        assert_eq!(ahead.len(), behind.len(), "yaw {}", ego.yaw);
        // Both halves of the one behind (left and right of the seam).
        assert!(behind.iter().any(|p| p.xyz[1] > 0.3) && behind.iter().any(|p| p.xyz[1] < -0.3));
    }
}

#[test]
fn a_box_cut_by_the_near_plane_fills_its_clipped_silhouette() {
    // A box from behind the camera to 3 m ahead of it, below it (an actor overlapping
    // the ego): the camera looks down onto its roof, cut at the near plane.
    let scene = flat_scene(&straight_net(false));
    let ego = Pose2::new(100.0, -3.2, 0.3);
    let car = actor_at(
        "close",
        ActorKind::Vehicle,
        &ego,
        2.5,
        0.5,
        0.2,
        [4.5, 1.8, 1.5],
    );
    let frame = render(&scene, &world(ego, vec![car.clone()]));
    let hull = camera_hull(&ego, &car, 0.0);
    let interior = assert_silhouette(&frame, &hull, Class::Vehicle, 0.5);
    assert!(
        interior > 5000,
        "the roof fills the bottom of the image ({interior} px)"
    );
    // The LiDAR, above it, sees its roof all round.
    let cloud = lidar::cast(
        &scene,
        &world(ego, vec![car.clone()]),
        &SensorRig::default().lidar,
        Sweep::Full,
        0,
    );
    let foot = convex_hull(footprint_in_sensor(&ego, &car));
    let pts = of_class(&cloud, Class::Vehicle);
    assert!(pts.len() > 100);
    for p in &pts {
        assert!(
            depth_in(&foot, (p.xyz[0] as f64, p.xyz[1] as f64)) > -0.02,
            "{p:?}"
        );
    }
}

// ---------------------------------------------------------------------------------
// Occlusion.

#[test]
fn a_box_behind_another_is_hidden_from_lidar_and_camera() {
    let net = straight_net(false);
    let scene = flat_scene(&net);
    let ego = Pose2::new(100.0, -3.2, 0.0);
    let near = actor_at(
        "near",
        ActorKind::Vehicle,
        &ego,
        12.0,
        0.0,
        0.0,
        [4.5, 1.8, 1.5],
    );
    // A wide, tall pedestrian-class slab 12 m behind the car: partly hidden.
    let slab = actor_at(
        "slab",
        ActorKind::Pedestrian,
        &ego,
        24.0,
        0.0,
        0.0,
        [1.0, 6.0, 4.0],
    );
    // A small pedestrian right behind the car: wholly hidden.
    let small = actor_at(
        "small",
        ActorKind::Pedestrian,
        &ego,
        20.0,
        0.0,
        0.0,
        [0.5, 0.5, 1.0],
    );

    // The near car's box in the LiDAR frame (axis-aligned: yaw 0).
    let (cx, cy) = (12.0 - LIDAR_MOUNT[0], 0.0 - LIDAR_MOUNT[1]);
    let lo = [cx - 2.25, cy - 0.9, -LIDAR_MOUNT[2]];
    let hi = [cx + 2.25, cy + 0.9, 1.5 - LIDAR_MOUNT[2]];
    let shadowed = |p: &LidarPoint| {
        let p = p.xyz.map(|v| v as f64);
        segment_crosses_box(p, lo, hi, 1e-3)
    };

    // LiDAR, the slab alone: some of its points lie in the car's shadow (so the check
    // below could fail).
    let alone = cast(&scene, &world(ego, vec![slab.clone()]));
    let slab_alone = of_class(&alone, Class::Pedestrian);
    let in_shadow = slab_alone.iter().filter(|p| shadowed(p)).count();
    assert!(
        in_shadow > 20,
        "test set-up: the slab spans the car's shadow ({in_shadow})"
    );
    // With the car in front: none of them.
    let both = cast(&scene, &world(ego, vec![near.clone(), slab.clone()]));
    let slab_pts = of_class(&both, Class::Pedestrian);
    let leaked: Vec<_> = slab_pts.iter().filter(|p| shadowed(p)).collect();
    assert!(
        leaked.is_empty(),
        "slab points seen through the car: {leaked:?}"
    );
    assert!(!slab_pts.is_empty(), "the slab shows around the car");
    assert!(slab_pts.len() < slab_alone.len());
    assert!(!of_class(&both, Class::Vehicle).is_empty());
    // The small one: seen alone, not at all behind the car.
    let small_alone = cast(&scene, &world(ego, vec![small.clone()]));
    assert!(!of_class(&small_alone, Class::Pedestrian).is_empty());
    let hidden = cast(&scene, &world(ego, vec![near.clone(), small.clone()]));
    assert_eq!(of_class(&hidden, Class::Pedestrian), vec![]);

    // Camera: where the two silhouettes overlap, the car; where only the slab's is,
    // the slab.
    let frame = render(&scene, &world(ego, vec![near.clone(), slab.clone()]));
    let car_hull = camera_hull(&ego, &near, 0.0);
    let slab_hull = camera_hull(&ego, &slab, 0.0);
    let (mut overlap, mut slab_only) = (0, 0);
    for (u, v) in pixels() {
        let p = (u as f64 + 0.5, v as f64 + 0.5);
        let (dc, ds) = (depth_in(&car_hull, p), depth_in(&slab_hull, p));
        let class = frame.class_at(u, v);
        if dc >= 1.0 && ds >= 1.0 {
            overlap += 1;
            assert_eq!(class, Class::Vehicle, "({u}, {v}) in the overlap");
        } else if dc <= -1.5 && ds >= 1.0 {
            slab_only += 1;
            assert_eq!(
                class,
                Class::Pedestrian,
                "({u}, {v}) where only the slab is"
            );
        }
        if dc >= 1.0 {
            assert_ne!(class, Class::Pedestrian, "slab pixel ({u}, {v}) on the car");
        }
    }
    assert!(
        overlap > 100 && slab_only > 100,
        "test set-up: {overlap} / {slab_only} px"
    );
    // The slab's colour is nowhere on the car (same test through the RGB image).
    let slab_colour_alone = render(&scene, &world(ego, vec![slab.clone()]));
    let slab_rgb: Vec<[u8; 3]> = pixels()
        .filter(|&(u, v)| slab_colour_alone.class_at(u, v) == Class::Pedestrian)
        .map(|(u, v)| slab_colour_alone.rgb_at(u, v))
        .collect();
    for (u, v) in pixels() {
        let p = (u as f64 + 0.5, v as f64 + 0.5);
        if depth_in(&car_hull, p) >= 1.0 {
            assert!(
                !slab_rgb.contains(&frame.rgb_at(u, v)),
                "slab colour at ({u}, {v})"
            );
        }
    }
    // The small one: visible alone, gone behind the car.
    assert!(
        count_class(
            &render(&scene, &world(ego, vec![small.clone()])),
            Class::Pedestrian
        ) > 10
    );
    assert_eq!(
        count_class(
            &render(&scene, &world(ego, vec![near, small])),
            Class::Pedestrian
        ),
        0
    );
}

// ---------------------------------------------------------------------------------
// Traffic lights.

fn tiny_net() -> Net {
    Net::from_file(root().join("tests/fixtures/net/tiny.net.xml")).expect("tiny net")
}

/// Pixels exactly of `colour` (lit lamps are drawn unshaded).
fn pixels_of(frame: &CameraFrame, colour: [u8; 3]) -> Vec<(u32, u32)> {
    pixels()
        .filter(|&(u, v)| frame.rgb_at(u, v) == colour)
        .collect()
}

#[test]
fn a_red_light_renders_red_and_turns_green_with_the_state() {
    let net = tiny_net();
    let scene = Scene::build(&net, &SceneConfig::default());
    // tiny.net: WJ_0 goes straight (link 0), WJ_1 turns left (link 1), both under J.
    assert_eq!(scene.heads.len(), 2, "{:?}", scene.heads);
    // Ego on WJ_0, 12 m before the stop line at x = 92, looking at the heads.
    let ego = Pose2::new(80.0, -4.8, 0.0);
    let shot = |state: Option<&str>| {
        let mut w = world(ego, vec![]);
        if let Some(s) = state {
            w.lights.insert("J".into(), s.into());
        }
        render(&scene, &w)
    };
    // A head's housing, projected: (u range, v range, v of its centre).
    let housing_box = |link: u32| {
        let head = scene.heads.iter().find(|h| h.link_index == link).unwrap();
        assert_eq!(head.tls, "J");
        let s = &scene.solids[head.solid];
        let corners: Vec<_> = s.corners().iter().map(|&p| project(&ego, p)).collect();
        let (u0, u1) = corners
            .iter()
            .fold((f64::MAX, f64::MIN), |a, p| (a.0.min(p.0), a.1.max(p.0)));
        let (v0, v1) = corners
            .iter()
            .fold((f64::MAX, f64::MIN), |a, p| (a.0.min(p.1), a.1.max(p.1)));
        let (_, vc, _) = project(&ego, s.center);
        ((u0 - 1.0, u1 + 1.0), (v0 - 1.0, v1 + 1.0), vc)
    };
    let (red, green, yellow) = (Lamp::Red.color(), Lamp::Green.color(), Lamp::Yellow.color());
    // Red lamps sit above the housing's centre, green below (LAMP_Z_OFFSETS).
    assert!(LAMP_Z_OFFSETS[0] == (Lamp::Red, 0.3) && LAMP_Z_OFFSETS[2] == (Lamp::Green, -0.3));
    let on_head = |px: &[(u32, u32)], link: u32, upper: bool| {
        let ((u0, u1), (v0, v1), vc) = housing_box(link);
        px.iter().all(|&(u, v)| {
            let (x, y) = (u as f64 + 0.5, v as f64 + 0.5);
            (u0..=u1).contains(&x) && (v0..=v1).contains(&y) && ((y < vc) == upper)
        })
    };
    // A lamp is LAMP_SIZE_M (0.24 m) square at ≈ 10 m: ≈ 4 × 4 px.
    let lamp_px = (LAMP_SIZE_M * FOCAL / 10.5).powi(2);
    assert!(lamp_px > 9.0);

    let all_red = shot(Some("rr"));
    let r = pixels_of(&all_red, red);
    assert!(
        r.len() as f64 >= lamp_px,
        "two red lamps lit: {} px",
        r.len()
    );
    assert!(pixels_of(&all_red, green).is_empty());
    assert!(pixels_of(&all_red, yellow).is_empty());
    let (on0, on1): (Vec<_>, Vec<_>) = r.iter().partition(|&&(u, _)| {
        let ((u0, u1), _, _) = housing_box(0);
        (u0..=u1).contains(&(u as f64 + 0.5))
    });
    assert!(!on0.is_empty() && !on1.is_empty(), "both heads red");
    assert!(
        on_head(&on0, 0, true) && on_head(&on1, 1, true),
        "red on top of its head"
    );

    let all_green = shot(Some("GG"));
    let g = pixels_of(&all_green, green);
    assert!(g.len() as f64 >= lamp_px, "green lamps lit: {} px", g.len());
    assert!(pixels_of(&all_green, red).is_empty(), "no red once green");
    let (g0, g1): (Vec<_>, Vec<_>) = g.iter().partition(|&&(u, _)| {
        let ((u0, u1), _, _) = housing_box(0);
        (u0..=u1).contains(&(u as f64 + 0.5))
    });
    assert!(
        on_head(&g0, 0, false) && on_head(&g1, 1, false),
        "green at the bottom"
    );

    // Per link: straight on green, left still red — each head shows its own link.
    let mixed = shot(Some("Gr"));
    let (mg, mr) = (pixels_of(&mixed, green), pixels_of(&mixed, red));
    assert!(!mg.is_empty() && !mr.is_empty());
    assert!(on_head(&mg, 0, false), "link 0's head is green");
    assert!(on_head(&mr, 1, true), "link 1's head is red");

    // Yellow, and a light the world does not know (all off).
    let amber = shot(Some("yy"));
    assert!(!pixels_of(&amber, yellow).is_empty());
    assert!(pixels_of(&amber, red).is_empty() && pixels_of(&amber, green).is_empty());
    let unknown = shot(None);
    for c in [red, green, yellow] {
        assert!(pixels_of(&unknown, c).is_empty());
    }
    // The heads themselves are in the semantic image whatever the state.
    assert!(count_class(&unknown, Class::SignalHead) > 20);
}

/// Standing at the stop line, the near-side head hangs overhead, out of the camera's
/// view; a far-side one (`SignalHeads::NearAndFar` over the lane the head's link leads
/// to, `NearAndOpposite` straight across in line with the lane) is in it and shows the
/// same link's state. Far from the line both heads are in view.
#[test]
fn at_the_stop_line_only_a_far_side_head_is_in_view() {
    let net = tiny_net();
    let near = Scene::build(&net, &SceneConfig::default());
    let red = Lamp::Red.color();
    let shot = |scene: &Scene, x: f64, state: &str| {
        let mut w = world(Pose2::new(x, -4.8, 0.0), vec![]);
        w.lights.insert("J".into(), state.into());
        pixels_of(&render(scene, &w), red).len()
    };
    // Ego on WJ_0, its front 0.5 m before the stop line at x = 92.
    let at_line = 92.0 - 0.5 - 4.5 / 2.0;
    assert_eq!(shot(&near, at_line, "rr"), 0, "the near head is overhead");
    for heads in [SignalHeads::NearAndFar, SignalHeads::NearAndOpposite] {
        let both = Scene::build_with(&net, &SceneConfig::default(), heads);
        assert_eq!(both.heads.len(), 2 * near.heads.len(), "{heads:?}");
        assert!(
            shot(&both, at_line, "rr") > 0,
            "{heads:?}: the far head is in view"
        );
        assert_eq!(
            shot(&both, at_line, "GG"),
            0,
            "{heads:?}: it shows the light's state"
        );
        // 12 m back, the near heads are in view too: more red than with them alone.
        assert!(
            shot(&both, 80.0, "rr") > shot(&near, 80.0, "rr"),
            "{heads:?}"
        );
        for (h, n) in both.heads[near.heads.len()..].iter().zip(&near.heads) {
            let (far, near_head) = (&both.solids[h.solid], &near.solids[n.solid]);
            // Each faces back towards its approach (west, where the ego comes from),
            // beyond the stop line.
            assert!(far.yaw.cos() < 0.0, "{heads:?}: far head yaw {}", far.yaw);
            assert!(
                far.center[0] > 92.0 + 3.0,
                "{heads:?}: far head at {:?}",
                far.center
            );
            if heads == SignalHeads::NearAndOpposite {
                // In line with the lane it serves, as its near head is.
                assert!(
                    (far.center[1] - near_head.center[1]).abs() < 0.05,
                    "far head at y {}, its lane's near head at {}",
                    far.center[1],
                    near_head.center[1]
                );
            }
        }
    }
}

#[test]
fn signal_poles_stand_off_the_carriageway() {
    // town06's interchanges put an outgoing ramp right beside an incoming one: the
    // approach's kerb pole must not stand in the other ramp's lane. Far-side heads
    // bring poles of their own beyond each junction; across a T's stem it is a road.
    for town in [
        "town06", "town05", "town01", "town02", "town03", "town04", "town07", "town10",
    ] {
        let net = Net::from_file(root().join(format!("sumo-nets/{town}.net.xml"))).expect(town);
        for heads in [
            SignalHeads::Near,
            SignalHeads::NearAndFar,
            SignalHeads::NearAndOpposite,
        ] {
            let scene = Scene::build_with(&net, &SceneConfig::default(), heads);
            let poles: Vec<_> = scene
                .solids
                .iter()
                .filter(|b| b.class == Class::Pole && b.z_range().0 < 0.01)
                .collect();
            assert!(poles.len() > 4, "{town} {heads:?}: {} poles", poles.len());
            let car_lanes: Vec<_> = net
                .lanes()
                .iter()
                .filter(|l| l.allows(tat_sumo::net::VClass::Passenger))
                .collect();
            for b in poles {
                let p = Point2::new(b.center[0], b.center[1]);
                let class = scene.ground.class_at(p.x, p.y);
                assert!(
                    !matches!(class, Class::Road | Class::Marking),
                    "{town} {heads:?}: pole at {p:?} on {class:?}"
                );
                for l in &car_lanes {
                    let pr = l.shape.project(p);
                    assert!(
                        pr.distance >= l.width.0 / 2.0 + b.half[0],
                        "{town} {heads:?}: pole at {p:?} in lane {} ({:.2} m from its centre)",
                        l.id,
                        pr.distance
                    );
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------
// The histogram's height split.

#[test]
fn ground_points_fall_in_channel_0_and_a_cars_in_channel_1() {
    // With a raised sidewalk (0.15 m: still ground) and buildings.
    let net = straight_net(true);
    let scene = Scene::build(&net, &SceneConfig::default());
    let ego = Pose2::new(100.0, -3.2, 0.0);
    let car = actor_at(
        "car",
        ActorKind::Vehicle,
        &ego,
        10.0,
        -1.6,
        0.0,
        [4.5, 1.8, 1.5],
    );
    let cloud = cast(&scene, &world(ego, vec![car]));

    let ground: Vec<LidarPoint> = cloud
        .points
        .iter()
        .copied()
        .filter(|p| {
            matches!(
                p.class,
                Class::Road | Class::Marking | Class::Terrain | Class::Sidewalk | Class::Curb
            )
        })
        .collect();
    for class in [Class::Road, Class::Marking, Class::Terrain, Class::Sidewalk] {
        assert!(ground.iter().any(|p| p.class == class), "{class:?} returns");
    }
    let g = bev_of(ground);
    let (rows, cols) = (g.rows, g.cols);
    let ch = |b: &Bev, c: usize| {
        b.data[c * rows * cols..(c + 1) * rows * cols]
            .iter()
            .sum::<f32>()
    };
    assert!(ch(&g, 0) > 100.0, "ground fills channel 0");
    assert_eq!(ch(&g, 1), 0.0, "no ground point in channel 1");

    let car_pts = of_class(&cloud, Class::Vehicle);
    let n = car_pts.len();
    // Only the lowest 0.2 m of the box (the split is 0.2 m above the road) may count as
    // ground.
    let low: Vec<_> = car_pts.iter().filter(|p| p.xyz[2] as f64 <= -2.3).collect();
    assert!(low.iter().all(|p| p.xyz[2] as f64 >= -2.5 - 1e-4));
    let high = n - low.len();
    assert!(
        high as f64 >= 0.8 * n as f64,
        "most of the car is above the split: {high} of {n}"
    );
    let c = bev_of(car_pts);
    assert!(ch(&c, 1) > 0.0);
    // Buildings, too, are obstacles.
    let b = bev_of(of_class(&cloud, Class::Building));
    assert!(ch(&b, 1) > 0.0, "buildings within 16 m are seen");
}

#[test]
fn a_pedestrian_on_the_sidewalk_stands_on_its_top() {
    let net = straight_net(true);
    let scene = flat_scene(&net);
    let ego = Pose2::new(100.0, -3.2, 0.0);
    // On the sidewalk's centre line (y = −7.4), 10 m ahead.
    let ped = actor_at(
        "walker",
        ActorKind::Pedestrian,
        &ego,
        10.0,
        -4.2,
        0.5,
        [0.5, 0.6, 1.8],
    );
    assert_eq!(
        scene.ground.class_at(ped.pose.x, ped.pose.y),
        Class::Sidewalk
    );
    let w = world(ego, vec![ped.clone()]);
    let frame = render(&scene, &w);
    let interior = assert_silhouette(
        &frame,
        &camera_hull(&ego, &ped, 0.15),
        Class::Pedestrian,
        0.5,
    );
    assert!(interior > 50, "{interior} px");
    let pts = of_class(&cast(&scene, &w), Class::Pedestrian);
    assert!(!pts.is_empty());
    let foot = convex_hull(footprint_in_sensor(&ego, &ped));
    for p in &pts {
        let z = p.xyz[2] as f64 + LIDAR_MOUNT[2];
        assert!((0.15 - 1e-4..=1.95 + 1e-4).contains(&z), "{p:?}");
        assert!(depth_in(&foot, (p.xyz[0] as f64, p.xyz[1] as f64)) > -0.02);
    }
}

// ---------------------------------------------------------------------------------
// Same inputs, same bytes.

/// An ego in the middle of the first long car lane of `net`, heading along it, and a
/// few actors ahead.
fn busy_world(net: &Net) -> World {
    let lane = net
        .lanes()
        .iter()
        .find(|l| {
            l.allows(tat_sumo::net::VClass::Passenger)
                && net.edge(l.edge).is_normal()
                && l.shape.length() > 60.0
        })
        .expect("a long car lane");
    let s = lane.shape.length() / 2.0 - 20.0;
    let p = lane.shape.point_at(s);
    let ego = Pose2::new(p.x, p.y, lane.shape.yaw_at(s));
    let actors = vec![
        actor_at(
            "a",
            ActorKind::Vehicle,
            &ego,
            12.0,
            0.0,
            0.0,
            [4.5, 1.8, 1.5],
        ),
        actor_at(
            "b",
            ActorKind::Vehicle,
            &ego,
            25.0,
            3.2,
            0.1,
            [4.5, 1.8, 1.5],
        ),
        actor_at(
            "c",
            ActorKind::Pedestrian,
            &ego,
            8.0,
            -5.0,
            1.5,
            [0.3, 0.5, 1.8],
        ),
        actor_at(
            "d",
            ActorKind::Bicycle,
            &ego,
            18.0,
            -2.0,
            0.0,
            [1.6, 0.65, 1.7],
        ),
    ];
    world(ego, actors)
}

fn f32_bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn cloud_bits(c: &PointCloud) -> Vec<(u32, u32, u32, u8)> {
    c.points
        .iter()
        .map(|p| {
            (
                p.xyz[0].to_bits(),
                p.xyz[1].to_bits(),
                p.xyz[2].to_bits(),
                p.class as u8,
            )
        })
        .collect()
}

#[test]
fn same_inputs_give_the_same_bytes() {
    let net = Net::from_file(root().join("sumo-nets/town05.net.xml")).expect("town05");
    let cfg = SceneConfig::default();
    let (scene_a, scene_b) = (Scene::build(&net, &cfg), Scene::build(&net, &cfg));
    let w = busy_world(&net);
    let rig = SensorRig::default();
    let want = Sensors {
        privileged: false,
        lidar: true,
        camera: true,
    };
    let first = observe(&scene_a, &w, &rig, want, 3);
    let again = observe(&scene_a, &w, &rig, want, 3);
    let other_scene = observe(&scene_b, &w, &rig, want, 3);
    let (bev, cam) = (first.bev.as_ref().unwrap(), first.camera.as_ref().unwrap());
    assert_eq!(
        (bev.rows, bev.cols, bev.data.len()),
        (256, 256, 2 * 256 * 256)
    );
    // Something is in the frame (a blank one would be trivially repeatable).
    assert!(bev.data.iter().filter(|&&v| v > 0.0).count() > 500);
    assert!(count_class(cam, Class::Vehicle) > 100);
    for o in [&again, &other_scene] {
        let (b, c) = (o.bev.as_ref().unwrap(), o.camera.as_ref().unwrap());
        assert!(f32_bits(&b.data) == f32_bits(&bev.data), "BEV bytes differ");
        assert!(c.rgb == cam.rgb, "RGB differs");
        assert!(f32_bits(&c.depth) == f32_bits(&cam.depth), "depth differs");
        assert!(c.semantic == cam.semantic, "semantic differs");
        assert_eq!(o.digest(), first.digest());
    }
    // The digest sees a change: one actor moved by 10 cm.
    let mut moved = w.clone();
    moved.actors[0].pose.x += 0.1;
    assert_ne!(
        observe(&scene_a, &moved, &rig, want, 3).digest(),
        first.digest()
    );

    // Noise and drop-out: same seed, same points; another seed, other points.
    let mut noisy = rig.lidar.clone();
    noisy.noise_stddev_m = 0.02;
    noisy.dropoff_rate = 0.1;
    let c1 = lidar::cast(&scene_a, &w, &noisy, Sweep::Full, 7);
    let c2 = lidar::cast(&scene_b, &w, &noisy, Sweep::Full, 7);
    let c3 = lidar::cast(&scene_a, &w, &noisy, Sweep::Full, 8);
    let clean = lidar::cast(&scene_a, &w, &rig.lidar, Sweep::Full, 7);
    assert!(
        cloud_bits(&c1) == cloud_bits(&c2),
        "same seed, different points"
    );
    assert!(
        cloud_bits(&c1) != cloud_bits(&c3),
        "another seed, same points"
    );
    assert!(
        cloud_bits(&c1) != cloud_bits(&clean),
        "noise changes nothing"
    );
    // Drop-out removes about its share of the returns.
    let kept = c1.points.len() as f64 / clean.points.len() as f64;
    assert!((0.85..0.95).contains(&kept), "kept {kept}");
    // Without noise the seed does not matter.
    let clean8 = lidar::cast(&scene_a, &w, &rig.lidar, Sweep::Full, 8);
    assert!(cloud_bits(&clean) == cloud_bits(&clean8));
}

// ---------------------------------------------------------------------------------
// Any net.

#[test]
fn a_net_without_sidewalks_gets_buildings_and_sensors_run() {
    let net = straight_net(false);
    assert!(net.lanes().iter().all(|l| !l.is_pedestrian_only()));
    let scene = Scene::build(&net, &SceneConfig::default());
    assert!(scene.buildings().count() > 0, "a skyline without sidewalks");
    // Set back from the road (y ∈ [−6.4, 0]) by the configured 3 m.
    for b in scene.buildings() {
        let [x0, y0, x1, y1] = b.aabb2();
        if x1 > -3.0 && x0 < 303.0 {
            assert!(
                y0 >= 3.0 || y1 <= -9.4,
                "building within 3 m of the road: {b:?}"
            );
        }
    }
    let ego = Pose2::new(150.0, -4.8, 0.0);
    let w = world(ego, vec![]);
    let cloud = lidar::cast(&scene, &w, &SensorRig::default().lidar, Sweep::Full, 0);
    assert!(!of_class(&cloud, Class::Building).is_empty());
    assert!(of_class(&cloud, Class::Sidewalk).is_empty());
    let frame = render(&scene, &w);
    assert!(count_class(&frame, Class::Building) > 100);
    assert!(count_class(&frame, Class::Road) > 100);
    assert_eq!(count_class(&frame, Class::Sidewalk), 0);
}

// ---------------------------------------------------------------------------------
// Odd input.

/// Every sensor on `w`; checks shapes and that the BEV holds numbers in [0, 1].
fn run_everything(scene: &Scene, w: &World) -> (PointCloud, CameraFrame) {
    let rig = SensorRig::default();
    let half = lidar::cast(scene, w, &rig.lidar, Sweep::Half, 1);
    let full = lidar::cast(scene, w, &rig.lidar, Sweep::Full, 1);
    assert!(full.rays >= half.rays);
    let bev = Bev::from_points(&full, &rig.bev);
    assert_eq!(bev.data.len(), 2 * 256 * 256);
    assert!(bev.data.iter().all(|v| (0.0..=1.0).contains(v)));
    let frame = render(scene, w);
    assert_eq!(frame.rgb.len(), 3 * 256 * 256);
    assert!(frame.depth.iter().all(|d| !d.is_nan()), "NaN depth");
    let top = topdown::render(scene, w, &Overlay::default(), &TopDownConfig::default());
    assert_eq!(top.len(), 3 * 256 * 256);
    let o = observe(
        scene,
        w,
        &rig,
        Sensors {
            privileged: false,
            lidar: true,
            camera: true,
        },
        1,
    );
    let _ = o.digest();
    (half, frame)
}

#[test]
fn odd_input_never_panics() {
    let net = straight_net(true);
    let scene = Scene::build(&net, &SceneConfig::default());
    let ego = Pose2::new(100.0, -3.2, 0.0);
    let car = |id: &str, x: f64, y: f64, size: [f64; 3]| {
        actor_at(id, ActorKind::Vehicle, &ego, x, y, 0.0, size)
    };
    let nan = f64::NAN;

    // The ego's pose not a number (wholly or only its heading), or infinite.
    for pose in [
        Pose2::new(nan, nan, nan),
        Pose2::new(100.0, -3.2, nan),
        Pose2::new(nan, -3.2, 0.0),
        Pose2::new(f64::INFINITY, 0.0, 0.0),
    ] {
        run_everything(
            &scene,
            &world(pose, vec![car("a", 10.0, 0.0, [4.5, 1.8, 1.5])]),
        );
    }
    // An actor whose pose is not a number, or whose size is.
    let mut lost = car("lost", 10.0, 0.0, [4.5, 1.8, 1.5]);
    lost.pose = Pose2::new(nan, nan, nan);
    let mut shapeless = car("shapeless", 10.0, 0.0, [4.5, 1.8, 1.5]);
    shapeless.length = nan;
    shapeless.height = f64::INFINITY;
    let (cloud, _) = run_everything(&scene, &world(ego, vec![lost, shapeless]));
    assert!(!cloud.points.is_empty());

    // Actors around the sensors: one enclosing both mounts (both sensors inside it),
    // one right under the LiDAR, one of no size at all, one of negative size.
    let enclosing = car("enclosing", 1.3, 0.0, [4.0, 3.0, 3.0]);
    let (cloud, _) = run_everything(&scene, &world(ego, vec![enclosing]));
    assert!(
        !cloud.points.is_empty(),
        "a box around the sensor is not seen from inside"
    );
    let under = car("under", 1.3, 0.0, [4.0, 3.0, 2.0]);
    let (cloud, _) = run_everything(&scene, &world(ego, vec![under]));
    assert!(
        !of_class(&cloud, Class::Vehicle).is_empty(),
        "the roof right below is seen"
    );
    let point = car("point", 10.0, 0.0, [0.0, 0.0, 0.0]);
    let negative = car("negative", 12.0, 0.0, [-4.5, -1.8, -1.5]);
    let at_origin = car("origin", 0.0, 0.0, [4.5, 1.8, 1.5]);
    run_everything(&scene, &world(ego, vec![point, negative, at_origin]));

    // The ego far outside the net: flat terrain all round, nothing upright.
    let far = Pose2::new(1.0e6, -2.0e6, 0.3);
    let (cloud, frame) = run_everything(&scene, &world(far, vec![]));
    assert!(cloud.points.iter().all(|p| p.class == Class::Terrain));
    assert!(!cloud.points.is_empty());
    assert!(count_class(&frame, Class::Terrain) > 1000);
    let (cloud, _) = run_everything(&scene, &world(Pose2::new(1.0e300, 1.0e300, 0.0), vec![]));
    let _ = cloud;
}
