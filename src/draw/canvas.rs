//! A thin layer over `tiny-skia` for the pictures here: solid, anti-aliased fills and
//! strokes given in pixels (f64, as the callers compute them), and text in the built-in
//! font. Points that are not finite make a shape be skipped, not a panic.

use super::text;
use super::Rgb;
use tiny_skia::{FillRule, LineCap, LineJoin, Paint, Path, PathBuilder, Pixmap, Stroke, Transform};

/// An opaque RGB picture being drawn.
pub(crate) struct Canvas {
    pub(crate) pixmap: Pixmap,
}

fn paint(c: Rgb) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c[0], c[1], c[2], 255);
    p.anti_alias = true;
    p
}

/// A closed polygon through `pts`, or `None` when it has fewer than 3 points or a
/// point that is not finite.
fn polygon(pts: &[(f64, f64)]) -> Option<Path> {
    if pts.len() < 3 || pts.iter().any(|p| !p.0.is_finite() || !p.1.is_finite()) {
        return None;
    }
    let mut pb = PathBuilder::with_capacity(pts.len() + 1, pts.len());
    pb.move_to(pts[0].0 as f32, pts[0].1 as f32);
    for p in &pts[1..] {
        pb.line_to(p.0 as f32, p.1 as f32);
    }
    pb.close();
    pb.finish()
}

impl Canvas {
    /// A `width × height` canvas filled with `bg`.
    pub(crate) fn new(width: u32, height: u32, bg: Rgb) -> Canvas {
        let mut pixmap = Pixmap::new(width.max(1), height.max(1)).expect("a picture's size");
        pixmap.fill(tiny_skia::Color::from_rgba8(bg[0], bg[1], bg[2], 255));
        Canvas { pixmap }
    }

    /// A canvas holding `rgb` (`width × height`, row-major).
    pub(crate) fn from_rgb(width: u32, height: u32, rgb: &[u8]) -> Canvas {
        let mut c = Canvas::new(width, height, [0, 0, 0]);
        for (px, s) in c
            .pixmap
            .data_mut()
            .chunks_exact_mut(4)
            .zip(rgb.chunks_exact(3))
        {
            px[..3].copy_from_slice(s);
        }
        c
    }

    pub(crate) fn width(&self) -> u32 {
        self.pixmap.width()
    }

    pub(crate) fn height(&self) -> u32 {
        self.pixmap.height()
    }

    /// Set one pixel (outside the canvas: nothing).
    pub(crate) fn set(&mut self, x: u32, y: u32, c: Rgb) {
        if x < self.width() && y < self.height() {
            let i = (y as usize * self.width() as usize + x as usize) * 4;
            self.pixmap.data_mut()[i..i + 3].copy_from_slice(&c);
        }
    }

    fn fill(&mut self, path: Option<Path>, c: Rgb, rule: FillRule) {
        if let Some(path) = path {
            self.pixmap
                .fill_path(&path, &paint(c), rule, Transform::identity(), None);
        }
    }

    /// Fill a polygon (even-odd).
    pub(crate) fn fill_polygon(&mut self, pts: &[(f64, f64)], c: Rgb) {
        self.fill(polygon(pts), c, FillRule::EvenOdd);
    }

    /// Fill the rectangle from (x0, y0) to (x1, y1).
    pub(crate) fn fill_rect(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, c: Rgb) {
        self.fill_polygon(&[(x0, y0), (x1, y0), (x1, y1), (x0, y1)], c);
    }

    /// Fill a disc.
    pub(crate) fn fill_circle(&mut self, (x, y): (f64, f64), r: f64, c: Rgb) {
        if x.is_finite() && y.is_finite() && r > 0.0 {
            let path = PathBuilder::from_circle(x as f32, y as f32, r as f32);
            self.fill(path, c, FillRule::Winding);
        }
    }

    /// A polyline `width` wide: round joins and caps when `round`, else bevelled joins
    /// and flat ends. One point with `round` is a disc.
    pub(crate) fn polyline(&mut self, pts: &[(f64, f64)], width: f64, c: Rgb, round: bool) {
        self.polylines(&[pts], width, c, round);
    }

    /// Polylines drawn as one shape, so that where they touch or overlap no seam of
    /// anti-aliased edges shows (the lanes of a road).
    pub(crate) fn polylines<P: AsRef<[(f64, f64)]>>(
        &mut self,
        lines: &[P],
        width: f64,
        c: Rgb,
        round: bool,
    ) {
        let mut pb = PathBuilder::new();
        for pts in lines {
            let pts: Vec<(f64, f64)> = pts
                .as_ref()
                .iter()
                .copied()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .collect();
            match pts.len() {
                0 => {}
                1 if round => self.fill_circle(pts[0], width / 2.0, c),
                1 => {}
                _ => {
                    pb.move_to(pts[0].0 as f32, pts[0].1 as f32);
                    for p in &pts[1..] {
                        pb.line_to(p.0 as f32, p.1 as f32);
                    }
                }
            }
        }
        let Some(path) = pb.finish() else { return };
        let stroke = Stroke {
            width: width as f32,
            line_cap: if round { LineCap::Round } else { LineCap::Butt },
            line_join: if round {
                LineJoin::Round
            } else {
                LineJoin::Bevel
            },
            ..Stroke::default()
        };
        self.pixmap
            .stroke_path(&path, &paint(c), &stroke, Transform::identity(), None);
    }

    /// `s` at `size_px` (em size), its left end at `x`, its capitals' middle at `mid_y`.
    pub(crate) fn text(&mut self, x: f64, mid_y: f64, s: &str, size_px: f64, c: Rgb) {
        let baseline = mid_y + text::cap_height(size_px) / 2.0;
        self.fill(text::path(s, x, baseline, size_px), c, FillRule::Winding);
    }

    /// The picture's pixels as RGB (every pixel is opaque).
    pub(crate) fn into_rgb(self) -> Vec<u8> {
        let data = self.pixmap.data();
        let mut out = Vec::with_capacity(data.len() / 4 * 3);
        for px in data.chunks_exact(4) {
            out.extend_from_slice(&px[..3]);
        }
        out
    }
}
