//! A line chart of per-epoch values as a PNG (a training's `loss.png`): one coloured
//! polyline with a square at each epoch per series, over a shared y range and a light
//! grid of five lines; a key of the series' names, the values of the top and bottom
//! grid lines and the epochs shown (the run's `metrics.csv` holds every number).

use super::canvas::Canvas;
use super::{encode_png, Rgb};

const BACKGROUND: Rgb = [255, 255, 255];
const GRID: Rgb = [225, 225, 225];
const TEXT: Rgb = [90, 90, 90];
/// Em size of the labels, pixels.
const FONT_PX: f64 = 11.0;
/// Space around the plot, pixels.
const MARGIN: f64 = 16.0;

/// A value as a label: four decimals, or four significant digits when that shows
/// too little.
fn label(v: f64) -> String {
    if v == 0.0 || (0.01..1e5).contains(&v.abs()) {
        format!("{v:.4}")
    } else {
        format!("{v:.3e}")
    }
}

/// Draw `series` (name, colour, one value per epoch) into a `width × height` PNG
/// (at least 32 × 32).
pub fn loss_curve_png(series: &[(&str, Rgb, Vec<f64>)], width: u32, height: u32) -> Vec<u8> {
    let (w, h) = (width.max(32), height.max(32));
    let mut c = Canvas::new(w, h, BACKGROUND);
    let finite = series
        .iter()
        .flat_map(|s| s.2.iter().copied())
        .filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let n = series.iter().map(|s| s.2.len()).max().unwrap_or(0);
    let (x0, x1, y0, y1) = (MARGIN, w as f64 - MARGIN, MARGIN, h as f64 - MARGIN);
    // Grid lines one pixel high, on pixel rows.
    let grid_y = |k: usize| (y0 + (y1 - y0) * k as f64 / 4.0).floor() + 0.5;
    for k in 0..=4 {
        c.polyline(&[(x0, grid_y(k)), (x1 + 1.0, grid_y(k))], 1.0, GRID, false);
    }
    // The key, in the top margin from the right.
    let mut kx = x1;
    for (name, color, _) in series.iter().rev() {
        kx -= super::text::width(name, FONT_PX);
        c.text(kx, MARGIN / 2.0, name, FONT_PX, TEXT);
        kx -= 10.0;
        c.fill_rect(kx, MARGIN / 2.0 - 3.0, kx + 6.0, MARGIN / 2.0 + 3.0, *color);
        kx -= 14.0;
    }
    if !(lo.is_finite() && hi.is_finite()) || n == 0 {
        return encode_png(w, h, &c.into_rgb());
    }
    let span = if hi > lo { hi - lo } else { 1.0 };
    let px = |i: usize, v: f64| {
        let x = if n > 1 {
            x0 + (x1 - x0) * i as f64 / (n - 1) as f64
        } else {
            (x0 + x1) / 2.0
        };
        (x, y1 - (y1 - y0) * (v - lo) / span)
    };
    // The top and bottom grid lines' values, in the margins at the left; the epochs
    // under the plot at the right.
    c.text(x0, MARGIN / 2.0, &label(lo + span), FONT_PX, TEXT);
    c.text(x0, h as f64 - MARGIN / 2.0, &label(lo), FONT_PX, TEXT);
    let epochs = if n > 1 {
        format!("epochs 1–{n}")
    } else {
        "epoch 1".to_string()
    };
    let ew = super::text::width(&epochs, FONT_PX);
    c.text(x1 - ew, h as f64 - MARGIN / 2.0, &epochs, FONT_PX, TEXT);
    for (_, color, values) in series {
        let pts: Vec<(f64, f64)> = values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, &v)| px(i, v))
            .collect();
        c.polyline(&pts, 2.0, *color, true);
        for &(x, y) in &pts {
            c.fill_rect(x - 2.5, y - 2.5, x + 2.5, y + 2.5, *color);
        }
    }
    encode_png(w, h, &c.into_rgb())
}
