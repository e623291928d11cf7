//! Pictures for people: what a run, a recording or a training looks like. Nothing here
//! is an agent's input or feeds a score (what an agent sees is synthesised in
//! [`sensors`](crate::sensors)).
//!
//! - [`route`]: a PNG per route — the map around it, the planned route, the driven
//!   path, start and end, every infraction, and a key (`OUT/route_<id>.png`).
//! - [`topdown`]: a top-down view around the ego, turning with it (recordings).
//! - [`recording`]: a recording of a drive — per tick, PNGs of the camera, the LiDAR
//!   BEV and the top-down view, and one animated GIF of the three side by side.
//! - [`curve`]: a line chart of per-epoch values (a training's `loss.png`).
//! - [`encode_png`]: 8-bit RGB pixels as PNG bytes (the camera, the BEV, the maps).
//!
//! Units and frames: pictures are RGB, row-major from the top-left, 8 bits a channel;
//! sizes and positions on them are pixels (x right, y down). The route map is in the
//! net's frame (metres, ENU) drawn north up; the top-down view is in the ego frame
//! (x forward, y left, metres), forward up.
//!
//! Drawn and encoded by kept crates, nothing hand-written: `tiny-skia` (a port of a
//! subset of Skia) fills and strokes anti-aliased paths — polygons, polylines with
//! round joins, circles; `ab_glyph` gives the outlines of a real font's glyphs, which
//! tiny-skia fills like any path, so text is as smooth as the rest; the font is Hack,
//! shipped inside the `epaint_default_fonts` crate (egui's), so no system font is
//! needed where the pictures are made; `png` encodes, `gif` the animation. None of it
//! reads a clock, a random source or the system: a build gives the same bytes for the
//! same inputs (the tests check it).

mod canvas;
pub mod curve;
mod encode;
pub mod recording;
pub mod route;
mod text;
pub mod topdown;

pub use encode::{encode_png, write_png};
pub use recording::{RecordConfig, Recording};
pub use route::{render_route, render_route_png, RouteImage, RouteMapOptions};

/// An RGB colour.
pub type Rgb = [u8; 3];

/// A picture that could not be written.
#[derive(Debug, thiserror::Error)]
pub enum DrawError {
    #[error("cannot write {path}")]
    Io {
        path: String,
        source: std::io::Error,
    },
}
