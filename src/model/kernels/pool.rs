//! `nn.MaxPool2d(kernel_size=3, stride=2, padding=1)`, the ResNet stem's pool, with
//! −∞ padding as PyTorch's; the gradient goes to the first maximum of each window
//! (row-major), as PyTorch's.
//!
//! candle's `max_pool2d` has no padding and its backward needs kernel = stride; the
//! composite of pads, narrows and maxima it replaces cost a dozen passes.

use std::sync::{Arc, Mutex};

use candle_core::{CpuStorage, CustomOp1, CustomOp2, Layout, Result, Shape, Tensor};
use multiversion::multiversion;
use rayon::prelude::*;

use super::{ours, slice};

fn out_size(n: usize) -> usize {
    (n.max(1) - 1) / 2 + 1
}

fn plane_dims(l: &Layout) -> Result<(usize, usize, usize)> {
    let (b, c, h, w) = l.shape().dims4()?;
    Ok((b * c, h, w))
}

/// Pools one plane: `y` gets each window's maximum, `arg` its first position
/// (row-major) in the plane. The plane's rows are copied with a −∞ border and split
/// into even and odd columns first, so that each of a window's nine candidates is a
/// contiguous row slice across the outputs and the compare-select loops vectorise
/// (a window at a time, with its bounds checks, was 3× slower).
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn pool_plane(x: &[f32], h: usize, w: usize, pad: &mut Vec<f32>, y: &mut [f32], arg: &mut [u32]) {
    let (oh, ow) = (out_size(h), out_size(w));
    // Padded rows 0..2·oh + 1 (row r holds input row r − 1), columns split:
    // even[j] = padded column 2j (j ≤ ow), odd[j] = padded column 2j + 1 (j < ow).
    let ph = 2 * oh + 1;
    let (ne, no) = (ow + 1, ow);
    let row_len = ne + no;
    pad.clear();
    pad.resize(ph * row_len, f32::NEG_INFINITY);
    for r in 0..h {
        let src = &x[r * w..(r + 1) * w];
        let dst = &mut pad[(r + 1) * row_len..(r + 2) * row_len];
        // Input column c is padded column c + 1: odd columns of the input go to
        // even padded slots.
        for (j, &v) in src.iter().enumerate() {
            let pc = j + 1;
            if pc % 2 == 0 {
                dst[pc / 2] = v;
            } else {
                dst[ne + pc / 2] = v;
            }
        }
    }
    let mut code = vec![0u8; ow];
    for oy in 0..oh {
        let yrow = &mut y[oy * ow..(oy + 1) * ow];
        yrow.fill(f32::NEG_INFINITY);
        code.fill(u8::MAX);
        for dy in 0..3 {
            let r = &pad[(2 * oy + dy) * row_len..(2 * oy + dy + 1) * row_len];
            let cands: [&[f32]; 3] = [&r[..ow], &r[ne..ne + ow], &r[1..ow + 1]];
            for (dx, c) in cands.iter().enumerate() {
                let k = (dy * 3 + dx) as u8;
                for ((b, at), &v) in yrow.iter_mut().zip(code.iter_mut()).zip(c.iter()) {
                    // `>`: the first maximum wins; the first candidate always sets.
                    let take = v > *b || *at == u8::MAX;
                    *b = if take { v } else { *b };
                    *at = if take { k } else { *at };
                }
            }
        }
        for (ox, (&k, a)) in code
            .iter()
            .zip(arg[oy * ow..(oy + 1) * ow].iter_mut())
            .enumerate()
        {
            let (dy, dx) = ((k / 3) as usize, (k % 3) as usize);
            // Back to plane coordinates; a −∞ pad only wins over −∞ input, and then
            // the nearest input element takes the gradient.
            let iy = (2 * oy + dy).saturating_sub(1).min(h - 1);
            let ix = (2 * ox + dx).saturating_sub(1).min(w - 1);
            *a = (iy * w + ix) as u32;
        }
    }
}

/// The forward op; keeps each window's argmax for its backward pass.
struct MaxPool {
    arg: Arc<Mutex<Vec<u32>>>,
}

impl CustomOp1 for MaxPool {
    fn name(&self) -> &'static str {
        "tat-max-pool-3x3-s2-p1"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let (planes, h, w) = plane_dims(l)?;
        let x = slice(s, l, "max pool")?;
        let (oh, ow) = (out_size(h), out_size(w));
        let mut y = vec![0f32; planes * oh * ow];
        let mut arg = vec![0u32; planes * oh * ow];
        if h > 0 && w > 0 {
            y.par_chunks_mut(oh * ow)
                .zip(arg.par_chunks_mut(oh * ow))
                .zip(x.par_chunks(h * w))
                .for_each_init(Vec::new, |pad, ((y, arg), plane)| {
                    pool_plane(plane, h, w, pad, y, arg)
                });
        }
        *self
            .arg
            .lock()
            .map_err(|_| candle_core::Error::Msg("max-pool lock poisoned".into()))? = arg;
        let (b, c, _, _) = l.shape().dims4()?;
        Ok((CpuStorage::F32(y), Shape::from((b, c, oh, ow))))
    }

    fn bwd(&self, x: &Tensor, _y: &Tensor, dy: &Tensor) -> Result<Option<Tensor>> {
        let arg = self
            .arg
            .lock()
            .map_err(|_| candle_core::Error::Msg("max-pool lock poisoned".into()))?
            .clone();
        Ok(Some(x.apply_op2_no_bwd(
            &dy.contiguous()?,
            &MaxPoolBackward { arg },
        )?))
    }
}

/// `(x, dy) → dx`: each window's gradient to its first maximum.
struct MaxPoolBackward {
    arg: Vec<u32>,
}

impl CustomOp2 for MaxPoolBackward {
    fn name(&self) -> &'static str {
        "tat-max-pool-backward"
    }

    fn cpu_fwd(
        &self,
        xs: &CpuStorage,
        xl: &Layout,
        gs: &CpuStorage,
        gl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let (planes, h, w) = plane_dims(xl)?;
        let dy = slice(gs, gl, "max pool backward gradient")?;
        let _ = xs;
        let (oh, ow) = (out_size(h), out_size(w));
        if dy.len() != planes * oh * ow || self.arg.len() != dy.len() {
            candle_core::bail!("max pool backward: gradient of shape {:?}", gl.shape())
        }
        let mut dx = vec![0f32; planes * h * w];
        if h > 0 && w > 0 {
            dx.par_chunks_mut(h * w)
                .zip(dy.par_chunks(oh * ow).zip(self.arg.par_chunks(oh * ow)))
                .for_each(|(dx, (g, arg))| {
                    for (&gv, &a) in g.iter().zip(arg) {
                        dx[a as usize] += gv;
                    }
                });
        }
        Ok((CpuStorage::F32(dx), xl.shape().clone()))
    }
}

/// 3×3 max-pool, stride 2, padding 1 of `[B, C, H, W]` input that is ≥ 0 (the stem
/// pools after a ReLU): our op pads with −∞ as PyTorch; the fallback (candle's ops)
/// pads with zeros, the same for such input.
pub fn max_pool_3x3_s2_p1_nonneg(x: &Tensor) -> Result<Tensor> {
    if !ours(x) {
        return composite(x);
    }
    x.contiguous()?.apply_op1(MaxPool {
        arg: Arc::new(Mutex::new(Vec::new())),
    })
}

/// The composite of candle ops this op replaced: pad with zeros, then take the
/// maximum of the three row offsets and then of the three column offsets (a 3×3
/// max is separable). candle's `max_pool2d` has no padding and its backward needs
/// kernel = stride.
fn composite(xs: &Tensor) -> Result<Tensor> {
    let along = |xs: &Tensor, dim: usize| -> Result<Tensor> {
        let n = xs.dim(dim)?;
        let out = out_size(n);
        let padded = xs.pad_with_zeros(dim, 1, 2 * out + 1 - n)?;
        let mut dims = padded.dims().to_vec();
        dims[dim] = out;
        let mut pairs = dims.clone();
        pairs.insert(dim + 1, 2);
        let mut best: Option<Tensor> = None;
        for offset in 0..3 {
            let every_second = padded
                .narrow(dim, offset, 2 * out)?
                .reshape(pairs.clone())?
                .narrow(dim + 1, 0, 1)?
                .squeeze(dim + 1)?;
            best = Some(match best {
                Some(b) => b.maximum(&every_second)?,
                None => every_second,
            });
        }
        best.ok_or_else(|| candle_core::Error::Msg("empty max-pool window".into()))
    };
    along(&along(xs, 2)?, 3)
}

#[cfg(test)]
mod tests {
    use candle_core::{Device, Var};

    use super::super::test_util::{rel_diff, weighted_grads};
    use super::*;

    #[test]
    fn matches_a_direct_loop_and_the_composite_gradient() {
        let dev = Device::Cpu;
        for (h, w) in [(8, 8), (7, 9), (5, 6), (1, 3)] {
            let x = Var::rand(-1f32, 1f32, (2, 3, h, w), &dev).unwrap();
            let ours = max_pool_3x3_s2_p1_nonneg(x.as_tensor()).unwrap();
            assert_eq!(ours.dims(), [2, 3, out_size(h), out_size(w)]);
            let planes = x.as_tensor().flatten_to(1).unwrap();
            let mut direct = Vec::new();
            for p in 0..6 {
                let v = planes.get(p).unwrap().to_vec2::<f32>().unwrap();
                for oy in 0..out_size(h) {
                    for ox in 0..out_size(w) {
                        let mut m = f32::NEG_INFINITY;
                        for row in &v[(2 * oy).saturating_sub(1)..(2 * oy + 2).min(h)] {
                            for &e in &row[(2 * ox).saturating_sub(1)..(2 * ox + 2).min(w)] {
                                m = m.max(e);
                            }
                        }
                        direct.push(m);
                    }
                }
            }
            let direct = Tensor::from_vec(direct, ours.shape(), &dev).unwrap();
            assert_eq!(rel_diff(&ours, &direct), 0.0, "{h}×{w}: values");

            // Positive input (no ties in random data): the composite is exact, and
            // its gradient is candle's own.
            let pos = Var::rand(0.1f32, 1f32, (2, 3, h, w), &dev).unwrap();
            let ours = max_pool_3x3_s2_p1_nonneg(pos.as_tensor()).unwrap();
            let theirs = composite(pos.as_tensor()).unwrap();
            assert_eq!(rel_diff(&ours, &theirs), 0.0, "{h}×{w}: composite");
            let (go, gt) = weighted_grads(&ours, &theirs);
            let (a, e) = (
                go.get(pos.as_tensor()).unwrap(),
                gt.get(pos.as_tensor()).unwrap(),
            );
            assert!(rel_diff(a, e) < 1e-6, "{h}×{w}: gradient");
        }
    }
}
