//! A top-down picture of one route: the map around it (lanes as filled grey
//! polygons, sidewalks lighter, junctions filled), the planned route (blue), the path
//! the ego drove (green, red from the first infraction on), start and end markers,
//! every infraction as a coloured marker, and a key in a side panel.
//!
//! Dependency-light and deterministic: a small rasteriser (polygons filled at 2×2
//! samples per pixel, box-filtered down), a built-in 5×7 pixel font, and a PNG
//! encoder over `flate2`; the same inputs give the same bytes.
//!
//! ```no_run
//! # fn demo(net: &tat_sumo::net::Net, route: &tat_sumo::scenario::PlannedRoute,
//! #         driven: &[tat_sumo::geom::Point2], at: tat_sumo::geom::Point2) -> Result<(), tat_sumo::plot::PlotError> {
//! use tat_sumo::plot::{render_route_png, PlotOptions};
//! let infractions = [(at, "collisions_vehicle")];
//! render_route_png(net, route, driven, &infractions, "out/route_0.png".as_ref(), &PlotOptions::default())?;
//! # Ok(()) }
//! ```
//!
//! Frames: the net's (metres, ENU), drawn north up.

use crate::geom::Point2;
use crate::net::{EdgeFunction, Net};
use crate::scenario::PlannedRoute;
use std::io::Write as _;
use std::path::Path;

/// How the picture is made.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotOptions {
    /// Pixels on the long side of the map (the key panel comes on top, to the right).
    pub long_side_px: u32,
    /// Map shown around the bounding box of the route, the driven path and the
    /// infractions, metres.
    pub margin_m: f64,
    /// A title line at the top of the key (e.g. the route id and its score).
    pub title: Option<String>,
}

impl Default for PlotOptions {
    fn default() -> Self {
        PlotOptions {
            long_side_px: 1000,
            margin_m: 30.0,
            title: None,
        }
    }
}

/// A picture that could not be written.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error("cannot write {path}")]
    Io {
        path: String,
        source: std::io::Error,
    },
}

/// An RGB colour.
pub type Rgb = [u8; 3];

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

    /// The picture as PNG bytes (8-bit RGB, no interlace, zlib level 6).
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
    opts: &PlotOptions,
) -> Result<(), PlotError> {
    let img = render_route(net, route, driven, infractions, opts);
    let io = |source| PlotError::Io {
        path: path.display().to_string(),
        source,
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    std::fs::write(path, img.to_png()).map_err(io)
}

/// Supersampling factor of the canvas.
const SS: f64 = 2.0;
/// Width of the key panel, pixels.
const PANEL_W: u32 = 300;
/// Font scale (a glyph is 5×7 cells of this many pixels).
const FONT_PX: f64 = 2.0;

/// Draw the picture of a route (see the module docs).
pub fn render_route(
    net: &Net,
    route: &PlannedRoute,
    driven: &[Point2],
    infractions: &[(Point2, &str)],
    opts: &PlotOptions,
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
    let px = |p: Point2| {
        let (x, y) = img.to_pxf(p);
        (x * SS, y * SS)
    };
    let in_view =
        |p: &Point2| p.x > x0 - 50.0 && p.x < x1 + 50.0 && p.y > y0 - 50.0 && p.y < y1 + 50.0;

    // The map: junctions, then lanes (roads over sidewalks), then crossings.
    for j in net.junctions() {
        if j.shape.len() >= 3 && j.shape.iter().any(in_view) {
            let poly: Vec<(f64, f64)> = j.shape.iter().map(|&p| px(p)).collect();
            c.fill_polygon(&poly, JUNCTION);
        }
    }
    for pass in 0..3 {
        for lane in net.lanes() {
            let f = net.edge(lane.edge).function;
            let (layer, color) = match f {
                EdgeFunction::WalkingArea => (0, SIDEWALK),
                EdgeFunction::Crossing => (2, CROSSING),
                _ if lane.is_pedestrian_only() => (0, SIDEWALK),
                _ => (1, ROAD),
            };
            if layer != pass || !lane.shape.points().iter().any(in_view) {
                continue;
            }
            let pts: Vec<(f64, f64)> = lane.shape.points().iter().map(|&p| px(p)).collect();
            c.thick_polyline(
                &pts,
                lane.width.0 * scale * SS,
                color,
                f != EdgeFunction::Crossing,
            );
        }
    }

    // The route, the driven path, start and end.
    let route_px: Vec<(f64, f64)> = route.dense.iter().map(|d| px(d.p)).collect();
    c.thick_polyline(&route_px, 6.0 * SS, ROUTE, true);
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
    c.thick_polyline(&drv[..(split + 1).min(drv.len())], 3.0 * SS, DRIVEN, true);
    if split < drv.len() {
        c.thick_polyline(&drv[split..], 3.0 * SS, DRIVEN_AFTER_INFRACTION, true);
    }
    if let (Some(a), Some(b)) = (route.dense.first(), route.dense.last()) {
        c.marker(px(a.p), 8.0 * SS, Shape::Circle, START);
        c.marker(px(b.p), 8.0 * SS, Shape::Square, END);
    }
    for (p, kind) in infractions {
        let st = infraction_style(kind);
        c.marker(px(*p), 7.0 * SS, st.shape, st.color);
    }

    // The key panel.
    let (kx, mut ky) = ((map_w as f64 + 1.0) * SS, 0.0);
    c.fill_rect(kx - SS, 0.0, width as f64 * SS, height as f64 * SS, PANEL);
    c.fill_rect(kx - SS, 0.0, kx, height as f64 * SS, OUTLINE);
    let line = 22.0 * SS;
    let tx = kx + 40.0 * SS;
    ky += 12.0 * SS;
    if let Some(t) = &opts.title {
        c.text(kx + 12.0 * SS, ky, t, TEXT);
        ky += line * 1.5;
    }
    let row = |c: &mut Canvas, ky: f64, label: &str| c.text(tx, ky, label, TEXT);
    let mid = |ky: f64| (kx + 20.0 * SS, ky + 3.5 * FONT_PX * SS);
    c.thick_polyline(
        &[
            (mid(ky).0 - 12.0 * SS, mid(ky).1),
            (mid(ky).0 + 12.0 * SS, mid(ky).1),
        ],
        6.0 * SS,
        ROUTE,
        false,
    );
    row(&mut c, ky, "route");
    ky += line;
    c.thick_polyline(
        &[
            (mid(ky).0 - 12.0 * SS, mid(ky).1),
            (mid(ky).0 + 12.0 * SS, mid(ky).1),
        ],
        3.0 * SS,
        DRIVEN,
        false,
    );
    row(&mut c, ky, "driven");
    ky += line;
    c.thick_polyline(
        &[
            (mid(ky).0 - 12.0 * SS, mid(ky).1),
            (mid(ky).0 + 12.0 * SS, mid(ky).1),
        ],
        3.0 * SS,
        DRIVEN_AFTER_INFRACTION,
        false,
    );
    row(&mut c, ky, "after infraction");
    ky += line;
    c.marker(mid(ky), 8.0 * SS, Shape::Circle, START);
    row(&mut c, ky, "start");
    ky += line;
    c.marker(mid(ky), 8.0 * SS, Shape::Square, END);
    row(&mut c, ky, "end");
    ky += line * 1.5;
    for st in &INFRACTION_STYLES {
        c.marker(mid(ky), 7.0 * SS, st.shape, st.color);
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
    let bar = bar_m * scale * SS;
    c.fill_rect(
        kx + 12.0 * SS,
        ky,
        kx + 12.0 * SS + bar,
        ky + 4.0 * SS,
        OUTLINE,
    );
    c.text(
        kx + 20.0 * SS + bar,
        ky - 4.0 * SS,
        &format!("{bar_m} m"),
        TEXT,
    );

    img.rgb = c.downsample();
    img
}

// --- rasteriser ----------------------------------------------------------------------

/// An RGB canvas at SS× the picture's resolution.
struct Canvas {
    w: usize,
    h: usize,
    px: Vec<u8>,
}

impl Canvas {
    fn new(width: u32, height: u32, bg: Rgb) -> Canvas {
        let (w, h) = ((width as f64 * SS) as usize, (height as f64 * SS) as usize);
        let mut px = Vec::with_capacity(w * h * 3);
        for _ in 0..w * h {
            px.extend_from_slice(&bg);
        }
        Canvas { w, h, px }
    }

    fn set(&mut self, x: usize, y: usize, c: Rgb) {
        let i = (y * self.w + x) * 3;
        self.px[i..i + 3].copy_from_slice(&c);
    }

    fn span(&mut self, y: i64, xa: f64, xb: f64, c: Rgb) {
        if y < 0 || y as usize >= self.h {
            return;
        }
        // Pixel centres x + 0.5 inside [xa, xb).
        let a = (xa - 0.5).ceil().max(0.0);
        let b = ((xb - 0.5).ceil() - 1.0).min(self.w as f64 - 1.0);
        if b < a {
            return;
        }
        for x in a as usize..=b as usize {
            self.set(x, y as usize, c);
        }
    }

    /// Even-odd scanline fill at pixel centres.
    fn fill_polygon(&mut self, pts: &[(f64, f64)], c: Rgb) {
        if pts.len() < 3 {
            return;
        }
        let ymin = pts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        let ymax = pts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        if !ymin.is_finite() || !ymax.is_finite() || ymax < 0.0 || ymin > self.h as f64 {
            return;
        }
        let y0 = (ymin - 0.5).ceil().max(0.0) as i64;
        let y1 = ((ymax - 0.5).floor() as i64).min(self.h as i64 - 1);
        let mut xs: Vec<f64> = Vec::new();
        for y in y0..=y1 {
            let yc = y as f64 + 0.5;
            xs.clear();
            for i in 0..pts.len() {
                let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
                if (a.1 <= yc) != (b.1 <= yc) {
                    xs.push(a.0 + (yc - a.1) / (b.1 - a.1) * (b.0 - a.0));
                }
            }
            xs.sort_by(f64::total_cmp);
            for pair in xs.chunks(2) {
                if let [xa, xb] = pair {
                    self.span(y, *xa, *xb, c);
                }
            }
        }
    }

    fn fill_rect(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, c: Rgb) {
        self.fill_polygon(&[(x0, y0), (x1, y0), (x1, y1), (x0, y1)], c);
    }

    fn fill_circle(&mut self, (cx, cy): (f64, f64), r: f64, c: Rgb) {
        let y0 = (cy - r - 0.5).ceil() as i64;
        let y1 = (cy + r - 0.5).floor() as i64;
        for y in y0..=y1 {
            let dy = y as f64 + 0.5 - cy;
            let dx = (r * r - dy * dy).max(0.0).sqrt();
            self.span(y, cx - dx, cx + dx, c);
        }
    }

    /// A polyline `width` wide: a quad per segment, round joins (and caps).
    fn thick_polyline(&mut self, pts: &[(f64, f64)], width: f64, c: Rgb, round: bool) {
        let r = width / 2.0;
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let len = (dx * dx + dy * dy).sqrt();
            if len < 1e-9 {
                continue;
            }
            let (nx, ny) = (-dy / len * r, dx / len * r);
            self.fill_polygon(
                &[
                    (a.0 + nx, a.1 + ny),
                    (b.0 + nx, b.1 + ny),
                    (b.0 - nx, b.1 - ny),
                    (a.0 - nx, a.1 - ny),
                ],
                c,
            );
        }
        if round {
            for &p in pts {
                self.fill_circle(p, r, c);
            }
        }
    }

    /// A marker of radius `r` with a black outline.
    fn marker(&mut self, p: (f64, f64), r: f64, shape: Shape, c: Rgb) {
        let o = 1.5 * SS;
        self.shape(p, r + o, shape, OUTLINE);
        self.shape(p, r, shape, c);
    }

    fn shape(&mut self, (x, y): (f64, f64), r: f64, shape: Shape, c: Rgb) {
        match shape {
            Shape::Circle => self.fill_circle((x, y), r, c),
            Shape::Square => {
                let h = r * 0.85;
                self.fill_rect(x - h, y - h, x + h, y + h, c)
            }
            Shape::Diamond => {
                self.fill_polygon(&[(x, y - r), (x + r, y), (x, y + r), (x - r, y)], c)
            }
            Shape::Triangle => self.fill_polygon(
                &[
                    (x, y - r),
                    (x + r * 0.95, y + r * 0.7),
                    (x - r * 0.95, y + r * 0.7),
                ],
                c,
            ),
        }
    }

    /// Text in the 5×7 font, upper-cased, top-left at (x, y).
    fn text(&mut self, x: f64, y: f64, s: &str, c: Rgb) {
        let cell = FONT_PX * SS;
        for (i, ch) in s.chars().enumerate() {
            let g = glyph(ch.to_ascii_uppercase());
            let gx = x + i as f64 * 6.0 * cell;
            for (row, bits) in g.iter().enumerate() {
                for col in 0..5 {
                    if bits & (0b10000 >> col) != 0 {
                        let (px, py) = (gx + col as f64 * cell, y + row as f64 * cell);
                        self.fill_rect(px, py, px + cell, py + cell, c);
                    }
                }
            }
        }
    }

    /// Average SS×SS blocks (rounded), giving the picture.
    fn downsample(&self) -> Vec<u8> {
        let s = SS as usize;
        let (w, h) = (self.w / s, self.h / s);
        let mut out = Vec::with_capacity(w * h * 3);
        for y in 0..h {
            for x in 0..w {
                for ch in 0..3 {
                    let mut sum = 0u32;
                    for dy in 0..s {
                        for dx in 0..s {
                            sum += self.px[((y * s + dy) * self.w + x * s + dx) * 3 + ch] as u32;
                        }
                    }
                    let n = (s * s) as u32;
                    out.push(((sum + n / 2) / n) as u8);
                }
            }
        }
        out
    }
}

// --- 5×7 font ------------------------------------------------------------------------

/// The rows of a glyph, top first, bit 4 the leftmost column.
fn glyph(c: char) -> [u8; 7] {
    match c {
        'A' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'D' => [0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'J' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'M' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'N' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'P' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'Q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'S' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'U' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'V' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'W' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        ' ' => [0; 7],
        '-' => [0, 0, 0, 0x1F, 0, 0, 0],
        '_' => [0, 0, 0, 0, 0, 0, 0x1F],
        '.' => [0, 0, 0, 0, 0, 0x0C, 0x0C],
        ',' => [0, 0, 0, 0, 0x0C, 0x04, 0x08],
        ':' => [0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0],
        '/' => [0, 0x01, 0x02, 0x04, 0x08, 0x10, 0],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        '%' => [0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03],
        '=' => [0, 0, 0x1F, 0, 0x1F, 0, 0],
        '+' => [0, 0x04, 0x04, 0x1F, 0x04, 0x04, 0],
        '#' => [0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A],
        _ => [0x1F, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1F],
    }
}

// --- PNG -----------------------------------------------------------------------------

fn crc32(data: &[&[u8]]) -> u32 {
    static TABLE: std::sync::OnceLock<[u32; 256]> = std::sync::OnceLock::new();
    let t = TABLE.get_or_init(|| {
        let mut t = [0u32; 256];
        for (n, e) in t.iter_mut().enumerate() {
            let mut c = n as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
            *e = c;
        }
        t
    });
    let mut c = 0xFFFF_FFFFu32;
    for part in data {
        for &b in *part {
            c = t[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8);
        }
    }
    c ^ 0xFFFF_FFFF
}

fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    out.extend_from_slice(&crc32(&[kind, data]).to_be_bytes());
}

/// Encode 8-bit RGB pixels (row-major, top first) as a PNG.
pub fn encode_png(width: u32, height: u32, rgb: &[u8]) -> Vec<u8> {
    assert_eq!(
        rgb.len(),
        width as usize * height as usize * 3,
        "RGB buffer size"
    );
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::with_capacity(13);
    ihdr.extend_from_slice(&width.to_be_bytes());
    ihdr.extend_from_slice(&height.to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    let stride = width as usize * 3;
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::new(6));
    for row in rgb.chunks(stride.max(1)) {
        // Filter "Sub": each byte minus the one a pixel to the left (flat colours
        // become runs of zeros).
        let mut f = Vec::with_capacity(stride + 1);
        f.push(1u8);
        for (i, &b) in row.iter().enumerate() {
            f.push(b.wrapping_sub(if i >= 3 { row[i - 3] } else { 0 }));
        }
        z.write_all(&f).expect("writing to memory");
    }
    let idat = z.finish().expect("writing to memory");
    chunk(&mut out, b"IDAT", &idat);
    chunk(&mut out, b"IEND", &[]);
    out
}
