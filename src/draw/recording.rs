//! Recordings of a drive for people: per frame, PNGs of the front camera, the LiDAR BEV
//! histogram and a [`topdown`] view, and one animated GIF of the three
//! side by side.
//!
//! Layout under the recording's folder: `camera/NNNNNN.png`, `bev/NNNNNN.png`,
//! `topdown/NNNNNN.png` (NNNNNN = the tick), and `run.gif`. A failed write stops the
//! recording (the files written so far stay) and is reported by [`Recording::error`];
//! the drive goes on.
//!
//! A [`Recording`] knows nothing of episodes: whoever drives one hands it each tick's
//! world, sensors and overlay ([`Recording::record`]) and says when the drive is over
//! ([`Recording::finish`]); `sim`'s observer does so for a run.

use super::canvas::Canvas;
use super::encode_png;
use super::topdown::{self, Overlay, TopDownConfig};
use crate::sensors::{Observation, Sensing, Sensors};
use crate::world::World;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use tiny_skia::{FilterQuality, PixmapPaint, Transform};

/// How often frames are kept.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordConfig {
    /// A frame every this many ticks (1 = every 0.05 s).
    pub every_ticks: u64,
    /// Every this many recorded frames goes into the GIF.
    pub gif_every: u64,
    /// Write the per-frame PNGs (the GIF is always written).
    pub pngs: bool,
    /// Height of the GIF's panels, pixels (each panel is scaled to it).
    pub gif_height_px: u32,
}

impl Default for RecordConfig {
    fn default() -> Self {
        // 20 Hz PNGs, a 10 fps GIF.
        RecordConfig {
            every_ticks: 1,
            gif_every: 2,
            pngs: true,
            gif_height_px: 256,
        }
    }
}

/// Records a drive (see the module docs).
pub struct Recording {
    dir: PathBuf,
    cfg: RecordConfig,
    sensing: Arc<Sensing>,
    topdown: TopDownConfig,
    gif: Option<gif::Encoder<BufWriter<File>>>,
    frames: u64,
    error: Option<String>,
    sink: Option<Arc<Mutex<Vec<String>>>>,
}

impl Recording {
    /// Record into `dir` (created) with the scene and rig of `sensing`.
    pub fn new(dir: &Path, sensing: Arc<Sensing>, cfg: RecordConfig) -> Recording {
        Recording {
            dir: dir.to_path_buf(),
            cfg,
            sensing,
            topdown: TopDownConfig::default(),
            gif: None,
            frames: 0,
            error: None,
            sink: None,
        }
    }

    /// Also push a failed write's message into `sink` (for a caller that no longer
    /// holds the recording, as the batch runner's observers).
    pub fn with_error_sink(mut self, sink: Arc<Mutex<Vec<String>>>) -> Self {
        self.sink = Some(sink);
        self
    }

    /// The first write that failed, if any.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Frames recorded.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// Whether `tick` is one to record (every `every_ticks`, until a write failed).
    pub fn records(&self, tick: u64) -> bool {
        self.error.is_none() && tick.is_multiple_of(self.cfg.every_ticks.max(1))
    }

    /// The sensors to synthesise at `tick` for the recording.
    pub fn wants(&self, tick: u64) -> Sensors {
        let on = self.records(tick);
        Sensors {
            privileged: false,
            lidar: on,
            camera: on,
        }
    }

    /// Record `tick` if it is one to record and `obs` holds the camera and the BEV: the
    /// world and the overlay make the top-down view. A failed write is logged, kept
    /// (see [`error`](Self::error)) and stops the recording.
    pub fn record(
        &mut self,
        tick: u64,
        world: &World,
        obs: Option<&Observation>,
        overlay: &Overlay<'_>,
    ) {
        if !self.records(tick) {
            return;
        }
        if let Err(e) = self.write(tick, world, obs, overlay) {
            tracing::error!("recording stopped: {e}");
            if let Some(sink) = &self.sink {
                sink.lock()
                    .unwrap_or_else(|p| p.into_inner())
                    .push(e.clone());
            }
            self.error = Some(e);
        }
    }

    /// The drive is over: the GIF gets its trailer.
    pub fn finish(&mut self) {
        // Dropping the encoder writes the GIF's trailer.
        self.gif = None;
    }

    fn write(
        &mut self,
        tick: u64,
        world: &World,
        obs: Option<&Observation>,
        overlay: &Overlay<'_>,
    ) -> Result<(), String> {
        let Some(obs) = obs else {
            return Ok(());
        };
        let (Some(cam), Some(bev)) = (&obs.camera, &obs.bev) else {
            return Ok(());
        };
        let top = topdown::render(&self.sensing.scene, world, overlay, &self.topdown);
        let bev_rgb = bev.to_rgb();
        let n = self.topdown.size_px.max(1);
        if self.cfg.pngs {
            let name = format!("{tick:06}.png");
            for (sub, w, h, rgb) in [
                ("camera", cam.width, cam.height, &cam.rgb),
                ("bev", bev.cols as u32, bev.rows as u32, &bev_rgb),
                ("topdown", n, n, &top),
            ] {
                let dir = self.dir.join(sub);
                std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
                let path = dir.join(&name);
                std::fs::write(&path, encode_png(w, h, rgb))
                    .map_err(|e| format!("{}: {e}", path.display()))?;
            }
        }
        if self.frames.is_multiple_of(self.cfg.gif_every.max(1)) {
            let panels = [
                (cam.width, cam.height, &cam.rgb[..]),
                (bev.cols as u32, bev.rows as u32, &bev_rgb[..]),
                (n, n, &top[..]),
            ];
            let (w, h, strip) = strip(&panels, self.cfg.gif_height_px.max(16));
            if self.gif.is_none() {
                std::fs::create_dir_all(&self.dir)
                    .map_err(|e| format!("{}: {e}", self.dir.display()))?;
                let path = self.dir.join("run.gif");
                let file = File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
                let mut enc = gif::Encoder::new(BufWriter::new(file), w as u16, h as u16, &[])
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                enc.set_repeat(gif::Repeat::Infinite)
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                self.gif = Some(enc);
            }
            let mut frame = gif::Frame::from_rgb_speed(w as u16, h as u16, &strip, 10);
            let seconds = 0.05 * (self.cfg.every_ticks.max(1) * self.cfg.gif_every.max(1)) as f64;
            frame.delay = (seconds * 100.0).round() as u16;
            if let Some(enc) = &mut self.gif {
                enc.write_frame(&frame)
                    .map_err(|e| format!("{}: {e}", self.dir.join("run.gif").display()))?;
            }
        }
        self.frames += 1;
        Ok(())
    }
}

/// The panels (width, height, RGB) side by side, each scaled to `height`: the strip's
/// width, height and RGB. Nearest-pixel scaling: small marks (the target, the
/// waypoints) keep their colours, and the GIF's palette and size stay small (bilinear
/// made the README's 128 px recording 1.6 times as large).
fn strip(panels: &[(u32, u32, &[u8])], height: u32) -> (u32, u32, Vec<u8>) {
    let widths: Vec<u32> = panels
        .iter()
        .map(|&(pw, ph, _)| (pw as u64 * height as u64 / ph.max(1) as u64).max(1) as u32)
        .collect();
    let w: u32 = widths.iter().sum();
    let mut out = Canvas::new(w, height, [0, 0, 0]);
    let paint = PixmapPaint {
        quality: FilterQuality::Nearest,
        ..PixmapPaint::default()
    };
    let mut x0 = 0;
    for (&(pw, ph, rgb), &sw) in panels.iter().zip(&widths) {
        let panel = Canvas::from_rgb(pw, ph, rgb);
        let t = Transform::from_row(
            sw as f32 / pw.max(1) as f32,
            0.0,
            0.0,
            height as f32 / ph.max(1) as f32,
            x0 as f32,
            0.0,
        );
        out.pixmap
            .draw_pixmap(0, 0, panel.pixmap.as_ref(), &paint, t, None);
        x0 += sw;
    }
    (w, height, out.into_rgb())
}

#[cfg(test)]
mod tests {
    use super::strip;

    #[test]
    fn strip_scales_each_panel_to_the_height_side_by_side() {
        // A red 4 × 2 panel and a blue 2 × 2 one, at height 4: 8 + 4 pixels wide.
        let red = [255u8, 0, 0].repeat(8);
        let blue = [0u8, 0, 255].repeat(4);
        let (w, h, rgb) = strip(&[(4, 2, &red), (2, 2, &blue)], 4);
        assert_eq!((w, h, rgb.len()), (12, 4, 12 * 4 * 3));
        for y in 0..4 {
            for x in 0..12 {
                let i = (y * 12 + x) * 3;
                let want = if x < 8 { [255, 0, 0] } else { [0, 0, 255] };
                assert_eq!(rgb[i..i + 3], want, "({x}, {y})");
            }
        }
    }
}
