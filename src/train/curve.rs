//! A line chart of per-epoch values as a PNG (the run's `loss.png`): one coloured
//! polyline per series over a shared y range, a light grid, no text (the CSV holds the
//! numbers).

use crate::draw::encode_png;

/// Draw `series` (name, colour, one value per epoch) into a `width × height` PNG.
pub fn loss_curve_png(series: &[(&str, [u8; 3], Vec<f64>)], width: u32, height: u32) -> Vec<u8> {
    let (w, h) = (width.max(32) as usize, height.max(32) as usize);
    let mut img = vec![255u8; w * h * 3];
    let finite = series
        .iter()
        .flat_map(|s| s.2.iter().copied())
        .filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let n = series.iter().map(|s| s.2.len()).max().unwrap_or(0);
    let margin = 16.0;
    let (x0, x1, y0, y1) = (margin, w as f64 - margin, margin, h as f64 - margin);
    let mut set = |x: f64, y: f64, c: [u8; 3]| {
        if x >= 0.0 && y >= 0.0 && (x as usize) < w && (y as usize) < h {
            let i = (y as usize * w + x as usize) * 3;
            img[i..i + 3].copy_from_slice(&c);
        }
    };
    for k in 0..=4 {
        let y = y0 + (y1 - y0) * k as f64 / 4.0;
        let mut x = x0;
        while x <= x1 {
            set(x, y, [225, 225, 225]);
            x += 1.0;
        }
    }
    if !(lo.is_finite() && hi.is_finite()) || n == 0 {
        return encode_png(w as u32, h as u32, &img);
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
    for (_, color, values) in series {
        let pts: Vec<(f64, f64)> = values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, &v)| px(i, v))
            .collect();
        for seg in pts.windows(2) {
            let ((ax, ay), (bx, by)) = (seg[0], seg[1]);
            let steps = ((bx - ax).abs().max((by - ay).abs()).ceil() as usize).max(1);
            for s in 0..=steps {
                let t = s as f64 / steps as f64;
                let (x, y) = (ax + (bx - ax) * t, ay + (by - ay) * t);
                for (dx, dy) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)] {
                    set(x + dx, y + dy, *color);
                }
            }
        }
        for &(x, y) in &pts {
            for dy in -2..=2 {
                for dx in -2..=2 {
                    set(x + dx as f64, y + dy as f64, *color);
                }
            }
        }
    }
    encode_png(w as u32, h as u32, &img)
}
