//! Text as paths: `ab_glyph` reads the glyph outlines of Hack (from the
//! `epaint_default_fonts` crate), laid out by their advances and kerning, and the
//! canvas fills them with tiny-skia like any other shape.

use ab_glyph::{Font, FontRef, OutlineCurve};
use tiny_skia::{Path, PathBuilder};

/// The font, parsed once.
fn font() -> &'static FontRef<'static> {
    static FONT: std::sync::OnceLock<FontRef<'static>> = std::sync::OnceLock::new();
    FONT.get_or_init(|| {
        FontRef::try_from_slice(epaint_default_fonts::HACK_REGULAR).expect("the built-in font")
    })
}

/// Pixels per font unit at an em size of `size_px`.
fn unit(size_px: f64) -> f64 {
    size_px / font().units_per_em().unwrap_or(1000.0) as f64
}

/// Height of the capitals at `size_px`, pixels.
pub(crate) fn cap_height(size_px: f64) -> f64 {
    let f = font();
    let h = f
        .outline(f.glyph_id('H'))
        // ab_glyph's unscaled bounds hold the top (y_max, font units are y up) in
        // `min.y`; either way the larger is the top.
        .map(|o| o.bounds.min.y.max(o.bounds.max.y) as f64)
        .unwrap_or(0.7 * f.units_per_em().unwrap_or(1000.0) as f64);
    h * unit(size_px)
}

/// Width of `s` laid out at `size_px`, pixels.
pub(crate) fn width(s: &str, size_px: f64) -> f64 {
    let f = font();
    let mut w = 0.0;
    let mut prev = None;
    for ch in s.chars() {
        let id = f.glyph_id(ch);
        if let Some(p) = prev {
            w += f.kern_unscaled(p, id) as f64;
        }
        w += f.h_advance_unscaled(id) as f64;
        prev = Some(id);
    }
    w * unit(size_px)
}

/// The outlines of `s` at `size_px`, starting at `x` on the baseline `baseline`
/// (pixels, y down); `None` for text with no ink (spaces) or a position not finite.
pub(crate) fn path(s: &str, x: f64, baseline: f64, size_px: f64) -> Option<Path> {
    if !(x.is_finite() && baseline.is_finite() && size_px > 0.0) {
        return None;
    }
    let f = font();
    let k = unit(size_px);
    let mut pb = PathBuilder::new();
    let mut pen = x;
    let mut prev = None;
    for ch in s.chars() {
        let id = f.glyph_id(ch);
        if let Some(p) = prev {
            pen += f.kern_unscaled(p, id) as f64 * k;
        }
        prev = Some(id);
        if let Some(outline) = f.outline(id) {
            // Font units are y up from the baseline.
            let at = |p: ab_glyph::Point| {
                (
                    (pen + p.x as f64 * k) as f32,
                    (baseline - p.y as f64 * k) as f32,
                )
            };
            let mut last: Option<ab_glyph::Point> = None;
            for c in &outline.curves {
                let (start, end) = match *c {
                    OutlineCurve::Line(a, b) => (a, b),
                    OutlineCurve::Quad(a, _, b) => (a, b),
                    OutlineCurve::Cubic(a, _, _, b) => (a, b),
                };
                if last != Some(start) {
                    if last.is_some() {
                        pb.close();
                    }
                    let (sx, sy) = at(start);
                    pb.move_to(sx, sy);
                }
                match *c {
                    OutlineCurve::Line(_, b) => {
                        let (bx, by) = at(b);
                        pb.line_to(bx, by);
                    }
                    OutlineCurve::Quad(_, c1, b) => {
                        let ((cx, cy), (bx, by)) = (at(c1), at(b));
                        pb.quad_to(cx, cy, bx, by);
                    }
                    OutlineCurve::Cubic(_, c1, c2, b) => {
                        let ((c1x, c1y), (c2x, c2y), (bx, by)) = (at(c1), at(c2), at(b));
                        pb.cubic_to(c1x, c1y, c2x, c2y, bx, by);
                    }
                }
                last = Some(end);
            }
            if last.is_some() {
                pb.close();
            }
        }
        pen += f.h_advance_unscaled(id) as f64 * k;
    }
    pb.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_laid_out_at_its_size_on_its_baseline() {
        // Hack is monospaced: ten characters are ten advances, twice as wide at twice
        // the size.
        let w = width("0123456789", 10.0);
        assert!((w - 10.0 * width("0", 10.0)).abs() < 1e-9, "{w}");
        assert!((width("0123456789", 20.0) - 2.0 * w).abs() < 1e-9);
        let cap = cap_height(16.0);
        assert!(cap > 10.0 && cap < 13.0, "{cap}");
        // Ink from the baseline up to the capitals' height, from the left end on.
        let b = path("H", 10.0, 50.0, 16.0).unwrap().bounds();
        assert!(b.left() >= 10.0 && b.right() <= 10.0 + width("H", 16.0) as f32);
        assert!((b.bottom() - 50.0).abs() < 0.01 && (b.top() as f64 - (50.0 - cap)).abs() < 0.01);
        assert!(path("   ", 0.0, 10.0, 16.0).is_none());
        assert!(path("x", f64::NAN, 10.0, 16.0).is_none());
    }
}
