//! A top-down picture of one route: the map around it (lanes as grey bands, sidewalks
//! lighter, junctions filled), the planned route (blue), the path the ego drove (green,
//! red from the first infraction on), start and end markers, every infraction as a
//! coloured marker, and a key with a scale bar in a side panel.
//!
//! ```no_run
//! # fn demo(net: &tat_sumo::net::Net, route: &tat_sumo::scenario::PlannedRoute,
//! #         driven: &[tat_sumo::geom::Point2], at: tat_sumo::geom::Point2) -> Result<(), tat_sumo::draw::DrawError> {
//! use tat_sumo::draw::route::{render_route_png, RouteMapOptions};
//! let infractions = [(at, "collisions_vehicle")];
//! render_route_png(net, route, driven, &infractions, "out/route_0.png".as_ref(), &RouteMapOptions::default())?;
//! # Ok(()) }
//! ```
//!
//! Frames: the net's (metres, ENU), drawn north up; the picture's pixels are x right,
//! y down, [`RouteImage::to_px`] converts.

use super::canvas::Canvas;
use super::{encode_png, write_png, DrawError, Rgb};
use crate::geom::Point2;
use crate::net::{EdgeFunction, Net};
use crate::scenario::PlannedRoute;
use std::collections::BTreeMap;
use std::path::Path;

/// Points in pixels.
type Polyline = Vec<(f64, f64)>;

/// How the picture is made.
#[derive(Clone, Debug, PartialEq)]
pub struct RouteMapOptions {
    /// Pixels on the long side of the map (the key panel comes on top, to the right).
    pub long_side_px: u32,
    /// Map shown around the bounding box of the route, the driven path and the
    /// infractions, metres.
    pub margin_m: f64,
    /// A title line at the top of the key (e.g. the route id and its score).
    pub title: Option<String>,
}

impl Default for RouteMapOptions {
    fn default() -> Self {
        RouteMapOptions {
            long_side_px: 1000,
            margin_m: 30.0,
            title: None,
        }
    }
}

pub const BACKGROUND: Rgb = [246, 246, 240];
pub const ROAD: Rgb = [168, 168, 168];
pub const JUNCTION: Rgb = [158, 158, 158];
pub const SIDEWALK: Rgb = [214, 212, 204];
pub const CROSSING: Rgb = [232, 232, 232];
pub const ROUTE: Rgb = [30, 90, 230];
pub const DRIVEN: Rgb = [0, 160, 60];
pub const DRIVEN_AFTER_INFRACTION: Rgb = [220, 30, 30];
pub const START: Rgb = [0, 110, 0];
pub const END: Rgb = [20, 20, 20];
const OUTLINE: Rgb = [0, 0, 0];
const TEXT: Rgb = [20, 20, 20];
const PANEL: Rgb = [255, 255, 255];

/// The shape of a marker in the key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    Circle,
    Square,
    Diamond,
    Triangle,
}

/// What an infraction kind looks like: its key label, colour and shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InfractionStyle {
    pub label: &'static str,
    pub color: Rgb,
    pub shape: Shape,
}

/// Every infraction style, in the key's order (the last one is for unknown kinds).
pub const INFRACTION_STYLES: [InfractionStyle; 10] = [
    InfractionStyle {
        label: "collision vehicle",
        color: [230, 0, 0],
        shape: Shape::Circle,
    },
    InfractionStyle {
        label: "collision pedestrian",
        color: [255, 140, 0],
        shape: Shape::Circle,
    },
    InfractionStyle {
        label: "collision layout",
        color: [140, 70, 20],
        shape: Shape::Circle,
    },
    InfractionStyle {
        label: "red light",
        color: [210, 0, 130],
        shape: Shape::Square,
    },
    InfractionStyle {
        label: "stop sign",
        color: [120, 0, 210],
        shape: Shape::Square,
    },
    InfractionStyle {
        label: "off route",
        color: [0, 190, 210],
        shape: Shape::Diamond,
    },
    InfractionStyle {
        label: "route deviation",
        color: [0, 90, 120],
        shape: Shape::Diamond,
    },
    InfractionStyle {
        label: "blocked",
        color: [240, 200, 0],
        shape: Shape::Triangle,
    },
    InfractionStyle {
        label: "timeout",
        color: [110, 110, 110],
        shape: Shape::Triangle,
    },
    InfractionStyle {
        label: "other",
        color: [0, 0, 0],
        shape: Shape::Circle,
    },
];

/// The style of an infraction kind, by the leaderboard's names
/// (`collisions_vehicle`, `collisions_pedestrian`, `collisions_layout`, `red_light`,
/// `stop_infraction`, `outside_route_lanes`, `route_dev`, `vehicle_blocked`,
/// `route_timeout`) or short forms of them (`collision_vehicle`, `off_route`,
/// `deviation`, `blocked`, `timeout`, …); case does not matter.
pub fn infraction_style(kind: &str) -> InfractionStyle {
    let k = kind.to_ascii_lowercase();
    let i = if k.contains("pedestrian") || k.contains("walker") {
        1
    } else if k.contains("blocked") {
        7
    } else if k.contains("vehicle") {
        0
    } else if k.contains("layout") || k.contains("static") {
        2
    } else if k.contains("red") {
        3
    } else if k.contains("stop") {
        4
    } else if k.contains("outside") || k.contains("off") {
        5
    } else if k.contains("dev") {
        6
    } else if k.contains("timeout") {
        8
    } else {
        9
    };
    INFRACTION_STYLES[i]
}

/// A rendered picture: RGB pixels, row-major from the top-left, and the map's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct RouteImage {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
    /// Net x, y of the map's top-left corner, and pixels per metre.
    origin: (f64, f64),
    scale: f64,
}

impl RouteImage {
    /// The pixel (column, row) a point of the net falls in.
    pub fn to_px(&self, p: Point2) -> (i64, i64) {
        let (x, y) = self.to_pxf(p);
        (x.floor() as i64, y.floor() as i64)
    }

    fn to_pxf(&self, p: Point2) -> (f64, f64) {
        (
            (p.x - self.origin.0) * self.scale,
            (self.origin.1 - p.y) * self.scale,
        )
    }

    /// Pixels per metre of the map.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The colour at (column, row).
    pub fn pixel(&self, x: u32, y: u32) -> Rgb {
        let i = ((y * self.width + x) * 3) as usize;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// The picture as PNG bytes (see [`encode_png`]).
    pub fn to_png(&self) -> Vec<u8> {
        encode_png(self.width, self.height, &self.rgb)
    }
}

/// Draw the picture of a route and write it as a PNG to `path`.
pub fn render_route_png(
    net: &Net,
    route: &PlannedRoute,
    driven: &[Point2],
    infractions: &[(Point2, &str)],
    path: &Path,
    opts: &RouteMapOptions,
) -> Result<(), DrawError> {
    let img = render_route(net, route, driven, infractions, opts);
    write_png(path, img.width, img.height, &img.rgb)
}

/// Width of the key panel, pixels.
const PANEL_W: u32 = 300;
/// Em size of the key's text, pixels.
const FONT_PX: f64 = 16.0;
/// The black outline around a marker, pixels.
const MARKER_OUTLINE: f64 = 1.5;

/// Draw the picture of a route (see the module docs).
pub fn render_route(
    net: &Net,
    route: &PlannedRoute,
    driven: &[Point2],
    infractions: &[(Point2, &str)],
    opts: &RouteMapOptions,
) -> RouteImage {
    // The map's extent.
    let mut lo = Point2::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point2::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    let pts = route
        .dense
        .iter()
        .map(|d| d.p)
        .chain(driven.iter().copied())
        .chain(infractions.iter().map(|i| i.0));
    for p in pts.filter(|p| p.x.is_finite() && p.y.is_finite()) {
        lo = Point2::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point2::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    if !lo.x.is_finite() {
        lo = Point2::new(0.0, 0.0);
        hi = lo;
    }
    let m = opts.margin_m.max(1.0);
    let (x0, y0, x1, y1) = (lo.x - m, lo.y - m, hi.x + m, hi.y + m);
    let long = (x1 - x0).max(y1 - y0);
    let scale = opts.long_side_px.max(16) as f64 / long;
    let map_w = ((x1 - x0) * scale).ceil() as u32;
    let map_h = ((y1 - y0) * scale).ceil() as u32;
    let width = map_w + PANEL_W;
    let height = map_h.max(420);
    let mut img = RouteImage {
        width,
        height,
        rgb: Vec::new(),
        origin: (x0, y1),
        scale,
    };
    let mut c = Canvas::new(width, height, BACKGROUND);
    let px = |p: Point2| img.to_pxf(p);
    let in_view =
        |p: &Point2| p.x > x0 - 50.0 && p.x < x1 + 50.0 && p.y > y0 - 50.0 && p.y < y1 + 50.0;

    // The map: junctions, then lanes (roads over sidewalks), then crossings.
    for j in net.junctions() {
        if j.shape.len() >= 3 && j.shape.iter().any(in_view) {
            let poly: Vec<(f64, f64)> = j.shape.iter().map(|&p| px(p)).collect();
            c.fill_polygon(&poly, JUNCTION);
        }
    }
    // Lanes of one layer and width are stroked as one shape (no seams between them).
    let mut bands: BTreeMap<(u8, u64), Vec<Polyline>> = BTreeMap::new();
    for lane in net.lanes() {
        let layer = match net.edge(lane.edge).function {
            EdgeFunction::WalkingArea => 0,
            EdgeFunction::Crossing => 2,
            _ if lane.is_pedestrian_only() => 0,
            _ => 1,
        };
        if !lane.shape.points().iter().any(in_view) {
            continue;
        }
        let pts: Vec<(f64, f64)> = lane.shape.points().iter().map(|&p| px(p)).collect();
        let w = lane.width.0 * scale;
        bands.entry((layer, w.to_bits())).or_default().push(pts);
    }
    for ((layer, w), lines) in &bands {
        let (color, round) = match layer {
            0 => (SIDEWALK, true),
            1 => (ROAD, true),
            _ => (CROSSING, false),
        };
        c.polylines(lines, f64::from_bits(*w), color, round);
    }

    // The route, the driven path, start and end.
    let route_px: Vec<(f64, f64)> = route.dense.iter().map(|d| px(d.p)).collect();
    c.polyline(&route_px, 6.0, ROUTE, true);
    let split = infractions
        .first()
        .and_then(|(q, _)| {
            driven
                .iter()
                .enumerate()
                .min_by(|a, b| {
                    (a.1 - q)
                        .norm()
                        .total_cmp(&(b.1 - q).norm())
                        .then(a.0.cmp(&b.0))
                })
                .map(|(i, _)| i)
        })
        .unwrap_or(driven.len());
    let drv: Vec<(f64, f64)> = driven.iter().map(|&p| px(p)).collect();
    c.polyline(&drv[..(split + 1).min(drv.len())], 3.0, DRIVEN, true);
    if split < drv.len() {
        c.polyline(&drv[split..], 3.0, DRIVEN_AFTER_INFRACTION, true);
    }
    if let (Some(a), Some(b)) = (route.dense.first(), route.dense.last()) {
        marker(&mut c, px(a.p), 8.0, Shape::Circle, START);
        marker(&mut c, px(b.p), 8.0, Shape::Square, END);
    }
    for (p, kind) in infractions {
        let st = infraction_style(kind);
        marker(&mut c, px(*p), 7.0, st.shape, st.color);
    }

    // The key panel: a row per element, its sample at the left, its label beside it.
    let kx = map_w as f64 + 1.0;
    let mut ky = 12.0;
    c.fill_rect(kx - 1.0, 0.0, width as f64, height as f64, PANEL);
    c.fill_rect(kx - 1.0, 0.0, kx, height as f64, OUTLINE);
    let line = 22.0;
    // Rows are 14 px high; `mid` is a row's middle, where its sample and text sit.
    let mid = |ky: f64| (kx + 20.0, ky + 7.0);
    if let Some(t) = &opts.title {
        // Smaller to fit the panel when it is long.
        let room = PANEL_W as f64 - 24.0;
        let size = FONT_PX.min(FONT_PX * room / super::text::width(t, FONT_PX).max(1.0));
        c.text(kx + 12.0, mid(ky).1, t, size, TEXT);
        ky += line * 1.5;
    }
    let row =
        |c: &mut Canvas, ky: f64, label: &str| c.text(kx + 40.0, mid(ky).1, label, FONT_PX, TEXT);
    let sample = |c: &mut Canvas, ky: f64, width: f64, color: Rgb| {
        let (x, y) = mid(ky);
        c.polyline(&[(x - 12.0, y), (x + 12.0, y)], width, color, false);
    };
    sample(&mut c, ky, 6.0, ROUTE);
    row(&mut c, ky, "route");
    ky += line;
    sample(&mut c, ky, 3.0, DRIVEN);
    row(&mut c, ky, "driven");
    ky += line;
    sample(&mut c, ky, 3.0, DRIVEN_AFTER_INFRACTION);
    row(&mut c, ky, "after infraction");
    ky += line;
    marker(&mut c, mid(ky), 8.0, Shape::Circle, START);
    row(&mut c, ky, "start");
    ky += line;
    marker(&mut c, mid(ky), 8.0, Shape::Square, END);
    row(&mut c, ky, "end");
    ky += line * 1.5;
    for st in &INFRACTION_STYLES {
        marker(&mut c, mid(ky), 7.0, st.shape, st.color);
        let n = infractions
            .iter()
            .filter(|(_, k)| infraction_style(k) == *st)
            .count();
        let label = if n > 0 {
            format!("{} ({n})", st.label)
        } else {
            st.label.to_string()
        };
        row(&mut c, ky, &label);
        ky += line;
    }
    // A scale bar of a round length near 100 px.
    let bar_m = [10.0, 20.0, 50.0, 100.0, 200.0, 500.0]
        .into_iter()
        .find(|m| m * scale >= 80.0)
        .unwrap_or(1000.0);
    ky += line * 0.5;
    let bar = bar_m * scale;
    c.fill_rect(kx + 12.0, ky, kx + 12.0 + bar, ky + 4.0, OUTLINE);
    c.text(
        kx + 20.0 + bar,
        ky + 2.0,
        &format!("{bar_m} m"),
        FONT_PX,
        TEXT,
    );

    img.rgb = c.into_rgb();
    img
}

/// A marker of radius `r` with a black outline.
fn marker(c: &mut Canvas, p: (f64, f64), r: f64, shape: Shape, color: Rgb) {
    fill_shape(c, p, r + MARKER_OUTLINE, shape, OUTLINE);
    fill_shape(c, p, r, shape, color);
}

fn fill_shape(c: &mut Canvas, (x, y): (f64, f64), r: f64, shape: Shape, color: Rgb) {
    match shape {
        Shape::Circle => c.fill_circle((x, y), r, color),
        Shape::Square => {
            let h = r * 0.85;
            c.fill_rect(x - h, y - h, x + h, y + h, color)
        }
        Shape::Diamond => c.fill_polygon(&[(x, y - r), (x + r, y), (x, y + r), (x - r, y)], color),
        Shape::Triangle => c.fill_polygon(
            &[
                (x, y - r),
                (x + r * 0.95, y + r * 0.7),
                (x - r * 0.95, y + r * 0.7),
            ],
            color,
        ),
    }
}
