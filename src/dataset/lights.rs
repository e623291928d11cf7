//! Can the camera see the light the expert stops for? For every frame whose expert
//! labels put a red (or stoppable yellow) light ahead, the camera is rendered again
//! and searched for a lit red or yellow lamp (the lamps are drawn unshaded, in
//! [`Lamp::color`], so a pixel of exactly that colour is a lamp). Binned by the
//! distance to the stop line, this says whether a camera model can learn the light at
//! all where it matters: standing at the line, its signal head overhead.

use super::{Dataset, DatasetError};
use crate::sensors::scene::{Lamp, SignalHeads};
use crate::sensors::{Sensing, Sensors};
use serde::Serialize;
use std::collections::BTreeMap;

/// The upper ends of the distance bins, metres from the ego's centre to the stop line
/// (the expert's `light_stop_m`); the last bin is open.
pub const BINS_M: [f64; 4] = [5.0, 10.0, 15.0, 25.0];
/// Below this the ego stands, m/s.
const STANDING_BELOW: f64 = 0.1;

/// One distance bin.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct LampBin {
    /// `0–5 m`, ..., `25 m+`.
    pub label: String,
    /// Frames with a stopping light this far ahead, and of those with a lit red or
    /// yellow lamp pixel in the camera.
    pub frames: usize,
    pub lamp_seen: usize,
    /// The same for the frames where the ego stands.
    pub standing: usize,
    pub standing_lamp_seen: usize,
}

/// [`LampBin`]s of a dataset, nearest first, and the camera size they were seen at.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LampVisibility {
    pub camera_px: [u32; 2],
    /// Where the scene's signal heads hung.
    pub signal_heads: SignalHeads,
    /// Frames looked at (every `every`-th with a stopping light).
    pub every: usize,
    pub bins: Vec<LampBin>,
}

fn bin_of(d: f64) -> usize {
    BINS_M.iter().position(|&hi| d < hi).unwrap_or(BINS_M.len())
}

fn bin_label(i: usize) -> String {
    match i {
        0 => format!("0–{} m", BINS_M[0]),
        i if i < BINS_M.len() => format!("{}–{} m", BINS_M[i - 1], BINS_M[i]),
        _ => format!("{} m+", BINS_M[BINS_M.len() - 1]),
    }
}

/// Whether an RGB image shows a lit red or yellow lamp.
pub fn shows_stop_lamp(rgb: &[u8]) -> bool {
    let lamps = [Lamp::Red.color(), Lamp::Yellow.color()];
    rgb.chunks_exact(3).any(|p| lamps.iter().any(|c| p == c))
}

impl LampVisibility {
    /// Look at every `every`-th frame of `ds` with a stopping light ahead, its scene
    /// rebuilt with `heads` where given (what another placement would show), its
    /// camera `camera_px` wide where given (a model's input: `train` renders at it).
    pub fn of(
        ds: &Dataset,
        every: usize,
        heads: Option<SignalHeads>,
        camera_px: Option<u32>,
    ) -> Result<LampVisibility, DatasetError> {
        let mut rig = ds.index.rig.clone();
        if let Some(h) = heads {
            rig.signal_heads = h;
        }
        if let Some(px) = camera_px {
            rig.camera = rig.camera.at_width(px);
        }
        let scene_cfg = &ds.index.scene;
        let every = every.max(1);
        let mut bins: Vec<LampBin> = (0..=BINS_M.len())
            .map(|i| LampBin {
                label: bin_label(i),
                ..LampBin::default()
            })
            .collect();
        let camera_only = Sensors {
            camera: true,
            ..Sensors::default()
        };
        let mut scenes: BTreeMap<String, Sensing> = BTreeMap::new();
        let mut k = 0usize;
        let mut camera_px = [0, 0];
        for (i, r) in ds.index.routes.iter().enumerate() {
            let frames = ds.route_frames(i)?;
            for f in &frames {
                let Some(d) = f.expert.as_ref().and_then(|e| e.light_stop_m) else {
                    continue;
                };
                k += 1;
                if !(k - 1).is_multiple_of(every) {
                    continue;
                }
                if !scenes.contains_key(&r.net) {
                    let net = crate::net::Net::from_file(ds.net_path(i))?;
                    let s = Sensing::new(&net, scene_cfg, rig.clone());
                    scenes.insert(r.net.clone(), s);
                }
                let obs = scenes[&r.net].observe(&f.world, camera_only, f.sensor_seed);
                let Some(cam) = obs.camera else { continue };
                camera_px = [cam.width, cam.height];
                let seen = shows_stop_lamp(&cam.rgb);
                let b = &mut bins[bin_of(d)];
                b.frames += 1;
                b.lamp_seen += usize::from(seen);
                if f.world.ego.speed < STANDING_BELOW {
                    b.standing += 1;
                    b.standing_lamp_seen += usize::from(seen);
                }
            }
        }
        Ok(LampVisibility {
            camera_px,
            signal_heads: rig.signal_heads,
            every,
            bins,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_and_lamp_pixels() {
        assert_eq!(bin_of(0.0), 0);
        assert_eq!(bin_of(7.0), 1);
        assert_eq!(bin_of(24.9), 3);
        assert_eq!(bin_of(40.0), 4);
        assert_eq!(bin_label(0), "0–5 m");
        assert_eq!(bin_label(2), "10–15 m");
        assert_eq!(bin_label(4), "25 m+");
        let mut rgb = vec![35u8; 3 * 16];
        assert!(!shows_stop_lamp(&rgb));
        rgb[9..12].copy_from_slice(&Lamp::Green.color());
        assert!(!shows_stop_lamp(&rgb), "green says go");
        rgb[30..33].copy_from_slice(&Lamp::Red.color());
        assert!(shows_stop_lamp(&rgb));
    }
}
