//! Pictures for people (`tat_sumo::draw`): the route map, the top-down view, the loss
//! curve and PNG encoding — right pixels where the elements are, valid PNGs of them,
//! and the same bytes for the same inputs.

use std::collections::BTreeMap;
use tat_sumo::geom::{Point2, Pose2, Vector2};
use tat_sumo::net::Net;
use tat_sumo::scenario::{plan_route, Coords, PlanOptions, PlannedRoute, RouteFile};

fn town05() -> Net {
    Net::from_file(super::util::root().join("sumo-nets/town05.net.xml")).unwrap()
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

/// Keep a test's picture for a look by eye: into `$TAT_SUMO_DRAW_OUT/<name>` when set.
fn keep(name: &str, png: &[u8]) {
    if let Ok(dir) = std::env::var("TAT_SUMO_DRAW_OUT") {
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(std::path::Path::new(&dir).join(name), png).unwrap();
    }
}

/// Decode a PNG with the `png` crate: width, height and 8-bit RGB pixels.
fn decode(png: &[u8]) -> (u32, u32, Vec<u8>) {
    let mut r = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .unwrap();
    let mut buf = vec![0; r.output_buffer_size().unwrap()];
    let info = r.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

mod route_map {
    use super::*;
    use tat_sumo::draw::route::*;

    #[test]
    fn route_picture_shows_route_driven_path_and_infractions_deterministically() {
        let net = town05();
        let r = short_route(&net, "4");
        let n = r.dense.len();
        // Driven: the first two thirds of the route, 2.5 m to its left.
        let driven: Vec<Point2> = r.dense[..2 * n / 3]
            .iter()
            .map(|d| d.p + Vector2::new(-d.yaw.sin(), d.yaw.cos()) * 2.5)
            .collect();
        let crash = driven[n / 3];
        let beside = r.dense[n / 2].p + Vector2::new(12.0, 12.0);
        let infractions = [(crash, "collisions_vehicle"), (beside, "red_light")];
        let opts = RouteMapOptions {
            title: Some("town05 route 4".into()),
            ..RouteMapOptions::default()
        };
        let img = render_route(&net, &r, &driven, &infractions, &opts);
        assert_eq!(img, render_route(&net, &r, &driven, &infractions, &opts));
        // About 1000 px on the map's long side, the key beside it.
        assert!(img.width >= 1000 && img.width <= 1400, "{}", img.width);
        assert!(img.height >= 420 && img.height <= 1001, "{}", img.height);
        let at = |p: Point2| {
            let (x, y) = img.to_px(p);
            img.pixel(x as u32, y as u32)
        };
        // The route where no driven path covers it: the last third.
        assert_eq!(at(r.dense[n - 40].p), ROUTE);
        // The driven path: green before the first infraction, red after it.
        assert_eq!(at(driven[n / 6]), DRIVEN);
        assert_eq!(at(driven[n / 2 + 10]), DRIVEN_AFTER_INFRACTION);
        // Infraction markers where they happened, in their colours.
        assert_eq!(at(crash), infraction_style("collisions_vehicle").color);
        assert_eq!(at(beside), [210, 0, 130]);
        // Start and end markers.
        assert_eq!(at(r.dense[0].p), START);
        assert_eq!(at(r.dense[n - 1].p), END);
        // Road away from the route is grey, sidewalks lighter.
        let lane = net.lane_by_id("C0C1_1").unwrap();
        assert_eq!(at(net.lane(lane).point_at(10.0)), ROAD);
        let walk = net.lane_by_id("C0C1_0").unwrap();
        assert_eq!(at(net.lane(walk).point_at(30.0)), SIDEWALK);
        // The key: a white panel right of the map, with dark text in it.
        let panel: Vec<[u8; 3]> = (img.width - 290..img.width)
            .flat_map(|x| (0..img.height).map(move |y| (x, y)))
            .map(|(x, y)| img.pixel(x, y))
            .collect();
        let white = panel.iter().filter(|p| **p == [255, 255, 255]).count();
        let dark = panel.iter().filter(|p| p.iter().all(|&v| v < 80)).count();
        assert!(white > panel.len() / 2, "{white} of {} white", panel.len());
        assert!(dark > 500, "{dark} dark pixels of text in the key");
        // The file: valid PNG of these pixels, same bytes each time.
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub/route_4.png");
        render_route_png(&net, &r, &driven, &infractions, &path, &opts).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(bytes, img.to_png());
        let (w, h, rgb) = decode(&bytes);
        assert_eq!((w, h), (img.width, img.height));
        assert!(rgb == img.rgb, "decoded pixels differ");
        keep("route_4.png", &bytes);
    }

    #[test]
    fn infraction_kinds_map_to_the_key() {
        for (k, label) in [
            ("collisions_vehicle", "collision vehicle"),
            ("collision_pedestrian", "collision pedestrian"),
            ("collisions_layout", "collision layout"),
            ("red_light", "red light"),
            ("stop_infraction", "stop sign"),
            ("outside_route_lanes", "off route"),
            ("route_dev", "route deviation"),
            ("vehicle_blocked", "blocked"),
            ("route_timeout", "timeout"),
            ("something_else", "other"),
        ] {
            assert_eq!(infraction_style(k).label, label, "{k}");
        }
    }
}

mod topdown {
    use super::*;
    use tat_sumo::draw::topdown::{render, Overlay, TopDownConfig};
    use tat_sumo::sensors::{Scene, SceneConfig};
    use tat_sumo::world::{Ego, World};

    #[test]
    fn top_down_view_shows_ego_target_and_waypoints_forward_up() {
        let net = town05();
        let scene = Scene::build(&net, &SceneConfig::default());
        let r = short_route(&net, "4");
        let d = r.dense[20];
        let w = World {
            time: tat_sumo::units::Seconds(0.0),
            ego: Ego {
                pose: Pose2::new(d.p.x, d.p.y, d.yaw),
                speed: 0.0,
                length: 4.5,
                width: 1.8,
                height: 1.5,
            },
            actors: vec![],
            lights: BTreeMap::new(),
        };
        // The route from 5 m ahead on (its points are 1 m apart).
        let route: Vec<Point2> = r.dense[25..100].iter().map(|d| d.p).collect();
        let overlay = Overlay {
            route: &route,
            target: Some(Point2::new(10.0, 0.0)),
            waypoints: &[Point2::new(5.0, 2.0)],
            caption: &[],
        };
        let cfg = TopDownConfig::default();
        let img = render(&scene, &w, &overlay, &cfg);
        assert_eq!(img.len(), 3 * 256 * 256);
        assert_eq!(img, render(&scene, &w, &overlay, &cfg));
        // Ego at (row 192, col 128); 0.2 m a pixel, forward up, left to the left.
        let px = |row: usize, col: usize| {
            let i = (row * 256 + col) * 3;
            [img[i], img[i + 1], img[i + 2]]
        };
        assert_eq!(px(192, 128), [230, 30, 30], "the ego");
        assert_eq!(px(192 - 50, 128), [230, 40, 230], "the target 10 m ahead");
        assert_eq!(
            px(192 - 25, 128 - 10),
            [250, 220, 40],
            "a waypoint 2 m left"
        );
        // The route ahead as blue dots, some of them beyond the target.
        let blue = (0..256 * 256)
            .filter(|&i| img[i * 3..i * 3 + 3] == [40, 110, 240])
            .count();
        assert!(blue > 20, "{blue} route pixels");
        let png = tat_sumo::draw::encode_png(256, 256, &img);
        keep("topdown.png", &png);
        assert_eq!(decode(&png), (256, 256, img.clone()));

        // A caption is printed at the top left, over a dark band, and nowhere else.
        let caption = [
            "heads: speed 0.0 m/s, light stop 0.93".to_string(),
            "driver: creep".to_string(),
        ];
        let captioned = render(
            &scene,
            &w,
            &Overlay {
                caption: &caption,
                ..overlay
            },
            &cfg,
        );
        let ink = (0..32 * 256)
            .filter(|&i| captioned[i * 3..i * 3 + 3].iter().all(|&v| v > 200))
            .count();
        assert!(
            ink > 100,
            "{ink} near-white caption pixels in the top 32 rows"
        );
        assert_eq!(
            captioned[40 * 256 * 3..],
            img[40 * 256 * 3..],
            "below the band nothing changes"
        );
        keep(
            "topdown-caption.png",
            &tat_sumo::draw::encode_png(256, 256, &captioned),
        );
    }
}

mod loss_curve {
    use super::*;
    use tat_sumo::draw::curve::loss_curve_png;

    #[test]
    fn loss_curve_is_a_deterministic_png_with_both_series() {
        let series = [
            ("train loss", [40, 110, 240], vec![3.0, 2.0, 1.5, 1.2, 1.1]),
            (
                "val loss",
                [230, 120, 30],
                vec![3.2, 2.4, f64::NAN, 1.6, 1.5],
            ),
        ];
        let png = loss_curve_png(&series, 640, 360);
        assert_eq!(png, loss_curve_png(&series, 640, 360));
        keep("loss.png", &png);
        let (w, h, rgb) = decode(&png);
        assert_eq!((w, h), (640, 360));
        let count = |c: [u8; 3]| rgb.chunks(3).filter(|p| *p == c).count();
        assert!(count([40, 110, 240]) > 300, "train loss line");
        assert!(count([230, 120, 30]) > 300, "val loss line");
        // The first train point (epoch 1, the top of the range at 3.2 → 3.0) and the
        // lowest point (epoch 5, 1.1, the bottom): 16 px margins.
        let at = |x: usize, y: usize| {
            let i = (y * 640 + x) * 3;
            [rgb[i], rgb[i + 1], rgb[i + 2]]
        };
        let y = |v: f64| (344.0 - 328.0 * (v - 1.1) / 2.1) as usize;
        assert_eq!(at(16, y(3.0)), [40, 110, 240]);
        assert_eq!(at(623, y(1.1)), [40, 110, 240]);
        // No values: the grid alone, still a PNG.
        let (w, h, _) = decode(&loss_curve_png(&[], 10, 10));
        assert_eq!((w, h), (32, 32));
    }
}
