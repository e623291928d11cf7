//! Softmax over the last dimension with its backward pass, one op each way
//! (candle-nn's fused `softmax_last_dim` has no backward; its differentiable
//! `softmax` is five ops forward and more backward, in every attention).

use candle_core::{CpuStorage, CustomOp1, CustomOp2, Layout, Result, Shape, Tensor, D};
use rayon::prelude::*;

use super::{min_items, ours, slice};

const ROWS: usize = 64;

struct Softmax;

impl CustomOp1 for Softmax {
    fn name(&self) -> &'static str {
        "tat-softmax-last"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = slice(s, l, "softmax")?;
        let d = l.shape().dims().last().copied().unwrap_or(1).max(1);
        let mut y = vec![0f32; x.len()];
        y.par_chunks_mut(d * ROWS)
            .zip(x.par_chunks(d * ROWS))
            .with_min_len(min_items(d * ROWS))
            .for_each(|(y, x)| {
                for (y, x) in y.chunks_exact_mut(d).zip(x.chunks_exact(d)) {
                    let m = x.iter().copied().fold(f32::NEG_INFINITY, f32::max);
                    let mut sum = 0f32;
                    for (o, &v) in y.iter_mut().zip(x) {
                        *o = (v - m).exp();
                        sum += *o;
                    }
                    let inv = 1.0 / sum;
                    for o in y.iter_mut() {
                        *o *= inv;
                    }
                }
            });
        Ok((CpuStorage::F32(y), l.shape().clone()))
    }

    fn bwd(&self, _x: &Tensor, y: &Tensor, dy: &Tensor) -> Result<Option<Tensor>> {
        Ok(Some(
            y.apply_op2_no_bwd(&dy.contiguous()?, &SoftmaxBackward)?,
        ))
    }
}

/// `(y, dy) → y·(dy − Σ dy·y)` per row.
struct SoftmaxBackward;

impl CustomOp2 for SoftmaxBackward {
    fn name(&self) -> &'static str {
        "tat-softmax-last-backward"
    }

    fn cpu_fwd(
        &self,
        ys: &CpuStorage,
        yl: &Layout,
        gs: &CpuStorage,
        gl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let y = slice(ys, yl, "softmax backward")?;
        let g = slice(gs, gl, "softmax backward gradient")?;
        let d = yl.shape().dims().last().copied().unwrap_or(1).max(1);
        if g.len() != y.len() {
            candle_core::bail!("softmax backward: sizes do not match")
        }
        let mut dx = vec![0f32; y.len()];
        dx.par_chunks_mut(d * ROWS)
            .zip(y.par_chunks(d * ROWS).zip(g.par_chunks(d * ROWS)))
            .with_min_len(min_items(d * ROWS))
            .for_each(|(dx, (y, g))| {
                for ((dx, y), g) in dx
                    .chunks_exact_mut(d)
                    .zip(y.chunks_exact(d))
                    .zip(g.chunks_exact(d))
                {
                    let dot: f32 = y.iter().zip(g).map(|(a, b)| a * b).sum();
                    for ((o, &yv), &gv) in dx.iter_mut().zip(y).zip(g) {
                        *o = yv * (gv - dot);
                    }
                }
            });
        Ok((CpuStorage::F32(dx), yl.shape().clone()))
    }
}

/// Softmax over the last dimension, differentiable.
pub fn softmax_last(x: &Tensor) -> Result<Tensor> {
    if !ours(x) {
        return candle_nn::ops::softmax(x, D::Minus1);
    }
    x.contiguous()?.apply_op1(Softmax)
}

#[cfg(test)]
mod tests {
    use candle_core::{Device, Var};

    use super::super::test_util::{rel_diff, weighted_grads};
    use super::*;

    #[test]
    fn matches_candle_softmax_with_gradients() {
        let dev = Device::Cpu;
        for shape in [(2usize, 3usize, 5usize), (4, 8, 33), (1, 1, 1)] {
            let x = Var::rand(-3f32, 3f32, shape, &dev).unwrap();
            // −∞ entries (masked attention) give zero weight, as candle's.
            let mask = Tensor::from_vec(
                (0..shape.2)
                    .map(|i| if i == 1 { f32::NEG_INFINITY } else { 0.0 })
                    .collect::<Vec<_>>(),
                shape.2,
                &dev,
            )
            .unwrap();
            let xm = x.as_tensor().broadcast_add(&mask).unwrap();
            let ours = softmax_last(&xm).unwrap();
            let theirs = candle_nn::ops::softmax(&xm, D::Minus1).unwrap();
            assert!(rel_diff(&ours, &theirs) < 1e-6, "{shape:?}: values");
            let (go, gt) = weighted_grads(&ours, &theirs);
            let (a, e) = (
                go.get(x.as_tensor()).unwrap(),
                gt.get(x.as_tensor()).unwrap(),
            );
            assert!(rel_diff(a, e) < 1e-5, "{shape:?}: gradient");
        }
    }
}
