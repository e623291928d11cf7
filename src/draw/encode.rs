//! PNG encoding (the `png` crate) of 8-bit RGB pixels.

use super::DrawError;
use std::path::Path;

/// Encode 8-bit RGB pixels (row-major, top first) as a PNG: no interlace, the `png`
/// crate's balanced compression with its adaptive filter; the same pixels give the same
/// bytes.
pub fn encode_png(width: u32, height: u32, rgb: &[u8]) -> Vec<u8> {
    assert_eq!(
        rgb.len(),
        width as usize * height as usize * 3,
        "RGB buffer size"
    );
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, width, height);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Balanced);
    enc.set_filter(png::Filter::Adaptive);
    // Writing into memory fails only on a bad size, which the assert rules out (and a
    // zero width or height, which no picture here has).
    let mut w = enc.write_header().expect("PNG header in memory");
    w.write_image_data(rgb).expect("PNG data in memory");
    w.finish().expect("PNG end in memory");
    out
}

/// Encode `rgb` as a PNG and write it to `path`, creating its folder.
pub fn write_png(path: &Path, width: u32, height: u32, rgb: &[u8]) -> Result<(), DrawError> {
    let io = |source| DrawError::Io {
        path: path.display().to_string(),
        source,
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    std::fs::write(path, encode_png(width, height, rgb)).map_err(io)
}
