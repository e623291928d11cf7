//! Recordings of a run for people: per frame, PNGs of the front camera, the LiDAR BEV
//! histogram and a top-down view, and one animated GIF of the three side by side.
//!
//! Layout under the recording's folder: `camera/NNNNNN.png`, `bev/NNNNNN.png`,
//! `topdown/NNNNNN.png` (NNNNNN = the tick), and `run.gif`. A failed write stops the
//! recording (the files written so far stay) and is reported by [`Recorder::error`];
//! the drive goes on.

use crate::draw::encode_png;
use crate::sensors::topdown::{self, Overlay, TopDownConfig};
use crate::sensors::Sensing;
use crate::sensors::Sensors;
use crate::sim::{TickObserver, TickView};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::Arc;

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

/// Records an episode (see the module docs).
pub struct Recorder {
    dir: PathBuf,
    cfg: RecordConfig,
    sensing: Arc<Sensing>,
    topdown: TopDownConfig,
    gif: Option<gif::Encoder<BufWriter<File>>>,
    frames: u64,
    error: Option<String>,
    sink: Option<Arc<std::sync::Mutex<Vec<String>>>>,
}

impl Recorder {
    /// Record into `dir` (created) with the scene and rig of `sensing`.
    pub fn new(dir: &Path, sensing: Arc<Sensing>, cfg: RecordConfig) -> Recorder {
        Recorder {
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
    /// holds the recorder, as the batch runner's observers).
    pub fn with_error_sink(mut self, sink: Arc<std::sync::Mutex<Vec<String>>>) -> Self {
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

    fn record(&mut self, view: &TickView<'_>) -> Result<(), String> {
        let Some(obs) = view.observation else {
            return Ok(());
        };
        let (Some(cam), Some(bev)) = (&obs.camera, &obs.bev) else {
            return Ok(());
        };
        let route = &view.plan.dense[view.progress.min(view.plan.dense.len())..];
        let route: Vec<_> = route.iter().take(80).map(|p| p.p).collect();
        let waypoints = view.output.map(|o| o.waypoints.as_slice()).unwrap_or(&[]);
        let overlay = Overlay {
            route: &route,
            target: Some(view.target),
            waypoints,
        };
        let top = topdown::render(&self.sensing.scene, view.world, &overlay, &self.topdown);
        let bev_rgb = bev.to_rgb();
        let n = self.topdown.size_px;
        if self.cfg.pngs {
            let name = format!("{:06}.png", view.tick);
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
            // Camera | BEV | top-down, each scaled to the GIF's height.
            let h = self.cfg.gif_height_px.max(16) as usize;
            let panels = [
                (cam.width as usize, cam.height as usize, &cam.rgb),
                (bev.cols, bev.rows, &bev_rgb),
                (n as usize, n as usize, &top),
            ];
            let w: usize = panels.iter().map(|(pw, ph, _)| pw * h / ph.max(&1)).sum();
            let mut strip = vec![0u8; w * h * 3];
            let mut x0 = 0;
            for (pw, ph, rgb) in panels {
                let sw = pw * h / ph.max(1);
                for y in 0..h {
                    for x in 0..sw {
                        let (sx, sy) = (x * pw / sw.max(1), y * ph / h);
                        let (s, d) = ((sy * pw + sx) * 3, (y * w + x0 + x) * 3);
                        strip[d..d + 3].copy_from_slice(&rgb[s..s + 3]);
                    }
                }
                x0 += sw;
            }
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
            let seconds = 0.05 * (self.cfg.every_ticks * self.cfg.gif_every.max(1)) as f64;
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

impl TickObserver for Recorder {
    fn wants(&self, tick: u64) -> Sensors {
        let on = self.error.is_none() && tick.is_multiple_of(self.cfg.every_ticks.max(1));
        Sensors {
            privileged: false,
            lidar: on,
            camera: on,
        }
    }

    fn on_tick(&mut self, view: &TickView<'_>) {
        if self.error.is_some() || !view.tick.is_multiple_of(self.cfg.every_ticks.max(1)) {
            return;
        }
        if let Err(e) = self.record(view) {
            tracing::error!("recording stopped: {e}");
            if let Some(sink) = &self.sink {
                sink.lock()
                    .unwrap_or_else(|p| p.into_inner())
                    .push(e.clone());
            }
            self.error = Some(e);
        }
    }

    fn on_finish(&mut self, _record: &crate::score::RouteRecord) {
        // Dropping the encoder writes the GIF's trailer.
        self.gif = None;
    }
}
