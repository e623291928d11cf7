//! `nn.MaxPool2d(kernel_size=3, stride=2, padding=1)`, the ResNet stem's pool, with
//! −∞ padding as PyTorch's; the gradient goes to the first maximum of each window
//! (row-major), as PyTorch's.
//!
//! candle's `max_pool2d` has no padding and its backward needs kernel = stride; the
//! composite of pads, narrows and maxima it replaces cost a dozen passes.

use candle_core::{CpuStorage, CustomOp1, CustomOp2, Layout, Result, Shape, Tensor};
use rayon::prelude::*;

use super::{ours, slice};

fn out_size(n: usize) -> usize {
    (n.max(1) - 1) / 2 + 1
}

/// Index (in the plane) of the first maximum of the window of output (oy, ox).
fn argmax(plane: &[f32], h: usize, w: usize, oy: usize, ox: usize) -> usize {
    let (y0, x0) = ((2 * oy).saturating_sub(1), (2 * ox).saturating_sub(1));
    let (y1, x1) = ((2 * oy + 2).min(h), (2 * ox + 2).min(w));
    let mut best = y0 * w + x0;
    for y in y0..y1 {
        for x in x0..x1 {
            // `>`: the first maximum wins; NaN never replaces.
            if plane[y * w + x] > plane[best] {
                best = y * w + x;
            }
        }
    }
    best
}

fn plane_dims(l: &Layout) -> Result<(usize, usize, usize)> {
    let (b, c, h, w) = l.shape().dims4()?;
    Ok((b * c, h, w))
}

struct MaxPool;

impl CustomOp1 for MaxPool {
    fn name(&self) -> &'static str {
        "tat-max-pool-3x3-s2-p1"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let (planes, h, w) = plane_dims(l)?;
        let x = slice(s, l, "max pool")?;
        let (oh, ow) = (out_size(h), out_size(w));
        let mut y = vec![0f32; planes * oh * ow];
        y.par_chunks_mut((oh * ow).max(1))
            .zip(x.par_chunks((h * w).max(1)))
            .for_each(|(y, plane)| {
                for oy in 0..oh {
                    for ox in 0..ow {
                        y[oy * ow + ox] = plane[argmax(plane, h, w, oy, ox)];
                    }
                }
            });
        let (b, c, _, _) = l.shape().dims4()?;
        Ok((CpuStorage::F32(y), Shape::from((b, c, oh, ow))))
    }

    fn bwd(&self, x: &Tensor, _y: &Tensor, dy: &Tensor) -> Result<Option<Tensor>> {
        Ok(Some(
            x.apply_op2_no_bwd(&dy.contiguous()?, &MaxPoolBackward)?,
        ))
    }
}

/// `(x, dy) → dx`: each window's gradient to its first maximum.
struct MaxPoolBackward;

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
        let x = slice(xs, xl, "max pool backward")?;
        let dy = slice(gs, gl, "max pool backward gradient")?;
        let (oh, ow) = (out_size(h), out_size(w));
        if dy.len() != planes * oh * ow {
            candle_core::bail!("max pool backward: gradient of shape {:?}", gl.shape())
        }
        let mut dx = vec![0f32; x.len()];
        dx.par_chunks_mut((h * w).max(1))
            .zip(x.par_chunks((h * w).max(1)))
            .zip(dy.par_chunks((oh * ow).max(1)))
            .for_each(|((dx, plane), g)| {
                for oy in 0..oh {
                    for ox in 0..ow {
                        dx[argmax(plane, h, w, oy, ox)] += g[oy * ow + ox];
                    }
                }
            });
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
    x.contiguous()?.apply_op1(MaxPool)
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

    use super::super::test_util::rel_diff;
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
            let wts = Tensor::rand(-1f32, 1f32, ours.shape(), &dev).unwrap();
            let go = (ours * &wts)
                .unwrap()
                .sum_all()
                .unwrap()
                .backward()
                .unwrap();
            let gt = (theirs * &wts)
                .unwrap()
                .sum_all()
                .unwrap()
                .backward()
                .unwrap();
            let (a, e) = (
                go.get(pos.as_tensor()).unwrap(),
                gt.get(pos.as_tensor()).unwrap(),
            );
            assert!(rel_diff(a, e) < 1e-6, "{h}×{w}: gradient");
        }
    }
}
