//! `tat-sumo dataset`: re-create a logged frame's sensors (`render`, `verify`), count
//! a dataset (`stats`), check that its camera shows the lights the expert stops for
//! (`lights`).

use crate::dataset::{render_frame, Dataset, Stats};
use crate::draw::encode_png;
use crate::sensors::Sensing;
use anyhow::Context;
use clap::{Args, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(Debug, Args)]
pub struct DatasetArgs {
    #[command(subcommand)]
    pub command: DatasetCommand,
}

#[derive(Debug, Subcommand)]
pub enum DatasetCommand {
    /// Re-create frame K's sensors and check them against the log.
    Render {
        dir: PathBuf,
        /// The frame, counting through the routes in index order.
        #[arg(long)]
        frame: usize,
        /// Write camera.png, bev.png, bev.f32 (2×H×W little-endian) there.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Re-render every K-th frame and compare with the logged digests.
    Verify {
        dir: PathBuf,
        #[arg(long, default_value_t = 1, value_parser = super::at_least_one)]
        every: usize,
    },
    /// Where the expert stops for a light: how often the camera shows a lit red or
    /// yellow lamp, by distance to the stop line, moving and standing.
    Lights {
        dir: PathBuf,
        /// Look at every K-th frame with a stopping light ahead.
        #[arg(long, default_value_t = 1, value_parser = super::at_least_one)]
        every: usize,
        /// Rebuild the scene with these signal heads (what they would show) instead
        /// of the dataset's: `near-and-far`, `near-and-opposite` (see `train
        /// --signal-heads`).
        #[arg(long, value_enum)]
        signal_heads: Option<crate::sensors::scene::SignalHeads>,
        /// Render the camera this many pixels across (a model's input size, 128 for
        /// the compact preset) instead of the dataset's.
        #[arg(long, value_parser = super::at_least_one)]
        camera_px: Option<usize>,
        #[arg(long)]
        json: bool,
    },
    /// Frames, towns, commands, speeds.
    Stats {
        dir: PathBuf,
        #[arg(long)]
        json: bool,
    },
}

pub fn dataset(args: DatasetArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        DatasetCommand::Render { dir, frame, out } => {
            let ds = Dataset::open(&dir)?;
            let (entry, f) = ds.frame(frame)?;
            let sensing = ds.sensing(entry)?;
            let obs = render_frame(&sensing, &f);
            let digest = format!("{:016x}", obs.digest());
            let r = &ds.index.routes[entry];
            println!(
                "frame {frame}: route {} of {} ({}), tick {}, {} actors, digest {digest}",
                r.route_id,
                r.routes_file,
                r.town,
                f.tick,
                f.world.actors.len()
            );
            if let Some(out) = out {
                std::fs::create_dir_all(&out)
                    .with_context(|| format!("creating {}", out.display()))?;
                if let Some(cam) = &obs.camera {
                    std::fs::write(
                        out.join("camera.png"),
                        encode_png(cam.width, cam.height, &cam.rgb),
                    )?;
                }
                if let Some(bev) = &obs.bev {
                    std::fs::write(
                        out.join("bev.png"),
                        encode_png(bev.cols as u32, bev.rows as u32, &bev.to_rgb()),
                    )?;
                    let bytes: Vec<u8> = bev.data.iter().flat_map(|v| v.to_le_bytes()).collect();
                    std::fs::write(out.join("bev.f32"), bytes)?;
                }
                println!("wrote camera.png, bev.png, bev.f32 to {}", out.display());
            }
            if digest != f.digest {
                eprintln!(
                    "the re-rendered sensors differ from the log (logged digest {})",
                    f.digest
                );
                return Ok(ExitCode::from(1));
            }
            println!("same as logged");
            Ok(ExitCode::SUCCESS)
        }
        DatasetCommand::Verify { dir, every } => {
            let ds = Dataset::open(&dir)?;
            let wall = Instant::now();
            let mut scenes: std::collections::BTreeMap<String, Sensing> = Default::default();
            let (mut checked, mut bad) = (0usize, 0usize);
            let mut k = 0usize;
            for (i, r) in ds.index.routes.iter().enumerate() {
                if !scenes.contains_key(&r.net) {
                    scenes.insert(r.net.clone(), ds.sensing(i)?);
                }
                let sensing = &scenes[&r.net];
                for f in ds.route_frames(i)? {
                    if k.is_multiple_of(every.max(1)) {
                        checked += 1;
                        let d = format!("{:016x}", render_frame(sensing, &f).digest());
                        if d != f.digest {
                            bad += 1;
                            eprintln!(
                                "route {} of {}, tick {}: digest {d}, logged {}",
                                r.route_id, r.routes_file, f.tick, f.digest
                            );
                        }
                    }
                    k += 1;
                }
            }
            println!(
                "{checked} frames re-rendered in {:.0} s: {} differ from the log",
                wall.elapsed().as_secs_f64(),
                bad
            );
            Ok(if bad == 0 {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
        DatasetCommand::Stats { dir, json } => {
            let ds = Dataset::open(&dir)?;
            let s = Stats::of(&ds)?;
            if json {
                println!("{}", serde_json::to_string(&s)?);
                return Ok(ExitCode::SUCCESS);
            }
            println!(
                "{}: {} frames from {} routes",
                dir.display(),
                s.frames,
                s.routes
            );
            let line = |name: &str, m: &std::collections::BTreeMap<String, usize>| {
                let parts: Vec<String> = m.iter().map(|(k, v)| format!("{k} {v}")).collect();
                println!("  {name:<9} {}", parts.join(", "));
            };
            line("towns", &s.towns);
            line("commands", &s.commands);
            line("routes", &s.statuses);
            println!(
                "  speed     mean {:.2} m/s, p10 {:.2}, p50 {:.2}, p90 {:.2}; braking in {:.1} % of frames; {:.1} actors a frame",
                s.speed_mean,
                s.speed_p10,
                s.speed_p50,
                s.speed_p90,
                100.0 * s.braking,
                s.actors_mean
            );
            Ok(ExitCode::SUCCESS)
        }
        DatasetCommand::Lights {
            dir,
            every,
            signal_heads,
            camera_px,
            json,
        } => {
            let ds = Dataset::open(&dir)?;
            let px = camera_px.map(|p| p.min(u32::MAX as usize) as u32);
            let v = crate::dataset::lights::LampVisibility::of(&ds, every, signal_heads, px)?;
            if json {
                println!("{}", serde_json::to_string(&v)?);
                return Ok(ExitCode::SUCCESS);
            }
            let pct = |a: usize, n: usize| {
                if n == 0 {
                    "—".to_string()
                } else {
                    format!("{:.1} %", 100.0 * a as f64 / n as f64)
                }
            };
            println!(
                "{}: a lit red or yellow lamp in the {}×{} camera, frames with a stopping light ahead (every {}), signal heads {:?}:",
                dir.display(),
                v.camera_px[0],
                v.camera_px[1],
                v.every,
                v.signal_heads
            );
            println!("  to the stop line  frames  lamp seen  standing  lamp seen standing");
            for b in &v.bins {
                println!(
                    "  {:<16} {:>7}  {:>9}  {:>8}  {:>9}",
                    b.label,
                    b.frames,
                    pct(b.lamp_seen, b.frames),
                    b.standing,
                    pct(b.standing_lamp_seen, b.standing)
                );
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}
