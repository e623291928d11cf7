//! The LiDAR's bird's-eye-view histogram, the TAT model's LiDAR input: 2 × 256 × 256,
//! 32 m ahead of the sensor and 16 m to each side at 8 px/m; channel 0 counts the
//! points at or below the split height (the ground), channel 1 those above; counts
//! are clipped at 5 and divided by 5.
//!
//! Every constant lives in [`BevConfig`] (Transfuser's `data.py` hard-codes them in a
//! nested function, and had a lateral-range bug there; this is the 2022 fix's grid).
//!
//! Layout: `data[c][row][col]` as f32, CHW, row-major: row 0 is the farthest ahead,
//! column 0 the farthest left, so the picture looks down with forward up. Frame: the
//! LiDAR's (x forward, y left, z up, metres).

use super::lidar::PointCloud;
use serde::{Deserialize, Serialize};

/// The histogram's grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BevConfig {
    pub pixels_per_meter: f64,
    /// Forward extent ahead of and behind the sensor, metres.
    pub ahead_m: f64,
    pub behind_m: f64,
    /// Lateral extent to each side, metres.
    pub side_m: f64,
    /// Counts are clipped at this and divided by it.
    pub max_hits_per_pixel: u32,
    /// Points with z ≤ this (sensor frame, metres) go to channel 0: with the sensor
    /// 2.5 m up, 0.2 m above the road (Transfuser 2022).
    pub z_split_m: f64,
}

impl Default for BevConfig {
    fn default() -> Self {
        BevConfig {
            pixels_per_meter: 8.0,
            ahead_m: 32.0,
            behind_m: 0.0,
            side_m: 16.0,
            max_hits_per_pixel: 5,
            z_split_m: -2.3,
        }
    }
}

impl BevConfig {
    /// Rows (forward) and columns (lateral).
    pub fn shape(&self) -> (usize, usize) {
        let rows = ((self.ahead_m + self.behind_m) * self.pixels_per_meter)
            .round()
            .max(0.0);
        let cols = (2.0 * self.side_m * self.pixels_per_meter).round().max(0.0);
        (rows as usize, cols as usize)
    }

    /// The (row, column) a sensor-frame point falls in.
    pub fn pixel(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let (rows, cols) = self.shape();
        let r = ((self.ahead_m - x) * self.pixels_per_meter).floor();
        let c = ((self.side_m - y) * self.pixels_per_meter).floor();
        (r >= 0.0 && c >= 0.0 && (r as usize) < rows && (c as usize) < cols)
            .then_some((r as usize, c as usize))
    }
}

/// A histogram: 2 channels × rows × columns of f32 in [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub struct Bev {
    pub rows: usize,
    pub cols: usize,
    pub data: Vec<f32>,
}

impl Bev {
    /// Bin a point cloud.
    pub fn from_points(cloud: &PointCloud, cfg: &BevConfig) -> Bev {
        let (rows, cols) = cfg.shape();
        let mut counts = vec![0u32; 2 * rows * cols];
        for p in &cloud.points {
            let [x, y, z] = p.xyz;
            if let Some((r, c)) = cfg.pixel(x as f64, y as f64) {
                let ch = usize::from(z as f64 > cfg.z_split_m);
                counts[(ch * rows + r) * cols + c] += 1;
            }
        }
        let max = cfg.max_hits_per_pixel.max(1);
        let data = counts
            .iter()
            .map(|&n| n.min(max) as f32 / max as f32)
            .collect();
        Bev { rows, cols, data }
    }

    /// Value of channel `ch` at (row, col).
    pub fn at(&self, ch: usize, row: usize, col: usize) -> f32 {
        self.data[(ch * self.rows + row) * self.cols + col]
    }

    /// A picture for people: ground returns grey-blue, obstacles orange, black where
    /// nothing returned. RGB, row-major, `cols` wide.
    pub fn to_rgb(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.rows * self.cols * 3);
        for r in 0..self.rows {
            for c in 0..self.cols {
                let (g, a) = (self.at(0, r, c), self.at(1, r, c));
                let px = if a > 0.0 {
                    [255, (110.0 + 120.0 * (1.0 - a)) as u8, 30]
                } else {
                    let v = (60.0 + 160.0 * g) as u8;
                    [(v as f32 * 0.8) as u8, v, v]
                };
                out.extend_from_slice(&if a == 0.0 && g == 0.0 { [0, 0, 0] } else { px });
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::super::lidar::LidarPoint;
    use super::super::Class;
    use super::*;

    fn cloud(pts: &[[f32; 3]]) -> PointCloud {
        PointCloud {
            points: pts
                .iter()
                .map(|&xyz| LidarPoint {
                    xyz,
                    class: Class::Road,
                })
                .collect(),
            rays: pts.len(),
        }
    }

    #[test]
    fn grid_and_clipping() {
        let cfg = BevConfig::default();
        assert_eq!(cfg.shape(), (256, 256));
        // 1.01 m ahead, 0.49 m left, on the ground: row ⌊(32 − 1.01)·8⌋ = 247, col
        // ⌊(16 − 0.49)·8⌋ = 124.
        let mut pts = vec![[1.01, 0.49, -2.5]; 7];
        pts.push([1.01, 0.49, -1.0]);
        pts.push([40.0, 0.0, -2.5]); // beyond 32 m
        pts.push([-0.1, 0.0, -2.5]); // behind
        pts.push([5.0, 16.5, -2.5]); // beyond 16 m to the left
        let b = Bev::from_points(&cloud(&pts), &cfg);
        assert_eq!(b.at(0, 247, 124), 1.0); // 7 clipped at 5, /5
        assert_eq!(b.at(1, 247, 124), 0.2);
        let total: f32 = b.data.iter().sum();
        assert!(
            (total - 1.2).abs() < 1e-6,
            "only the two pixels are set: {total}"
        );
    }
}
