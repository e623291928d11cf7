//! Layer norm over the last dimension with its backward pass, one op each way.
//!
//! candle-nn's fused `layer_norm` has no backward; its differentiable
//! `layer_norm_slow` is ~10 ops forward and ~20 backward, each an allocation and a
//! pass; the compact model has 32 layer norms (fusion and decoder).

use candle_core::{CpuStorage, CustomOp3, Layout, Result, Shape, Tensor};
use rayon::prelude::*;

use super::{min_items, ours, slice};

/// Rows per parallel task.
const ROWS: usize = 64;

struct LayerNorm {
    eps: f32,
}

fn row_stats(x: &[f32], eps: f32) -> (f32, f32) {
    let d = x.len() as f32;
    let mu = x.iter().sum::<f32>() / d;
    let var = x.iter().map(|v| (v - mu) * (v - mu)).sum::<f32>() / d;
    (mu, 1.0 / (var + eps).sqrt())
}

impl CustomOp3 for LayerNorm {
    fn name(&self) -> &'static str {
        "tat-layer-norm"
    }

    fn cpu_fwd(
        &self,
        xs: &CpuStorage,
        xl: &Layout,
        ws: &CpuStorage,
        wl: &Layout,
        bs: &CpuStorage,
        bl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let x = slice(xs, xl, "layer norm")?;
        let w = slice(ws, wl, "layer norm weight")?;
        let b = slice(bs, bl, "layer norm bias")?;
        let d = w.len();
        if d == 0 || x.len() % d != 0 || b.len() != d {
            candle_core::bail!("layer norm: {} values, {d} weights", x.len())
        }
        let mut y = vec![0f32; x.len()];
        y.par_chunks_mut(d * ROWS)
            .zip(x.par_chunks(d * ROWS))
            .with_min_len(min_items(d * ROWS))
            .for_each(|(y, x)| {
                for (y, x) in y.chunks_exact_mut(d).zip(x.chunks_exact(d)) {
                    let (mu, rs) = row_stats(x, self.eps);
                    for (((o, &v), &w), &b) in y.iter_mut().zip(x).zip(w).zip(b) {
                        *o = (v - mu) * rs * w + b;
                    }
                }
            });
        Ok((CpuStorage::F32(y), xl.shape().clone()))
    }

    fn bwd(
        &self,
        x: &Tensor,
        w: &Tensor,
        _b: &Tensor,
        _y: &Tensor,
        dy: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>, Option<Tensor>)> {
        let all = x.apply_op3_no_bwd(w, &dy.contiguous()?, &LayerNormBackward { eps: self.eps })?;
        let (n, d) = (x.elem_count(), w.elem_count());
        Ok((
            Some(all.narrow(0, 0, n)?.reshape(x.shape())?),
            Some(all.narrow(0, n, d)?.reshape(w.shape())?),
            Some(all.narrow(0, n + d, d)?.reshape(w.shape())?),
        ))
    }
}

/// `(x, w, dy) → [dx…, dw…, db…]`.
struct LayerNormBackward {
    eps: f32,
}

impl CustomOp3 for LayerNormBackward {
    fn name(&self) -> &'static str {
        "tat-layer-norm-backward"
    }

    fn cpu_fwd(
        &self,
        xs: &CpuStorage,
        xl: &Layout,
        ws: &CpuStorage,
        wl: &Layout,
        gs: &CpuStorage,
        gl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let x = slice(xs, xl, "layer norm backward")?;
        let w = slice(ws, wl, "layer norm backward weight")?;
        let dy = slice(gs, gl, "layer norm backward gradient")?;
        let d = w.len();
        if d == 0 || x.len() % d != 0 || dy.len() != x.len() {
            candle_core::bail!("layer norm backward: sizes do not match")
        }
        let mut out = vec![0f32; x.len() + 2 * d];
        let (dx, rest) = out.split_at_mut(x.len());
        // Per task: its rows' dx, and its partial dw, db.
        let partials: Vec<Vec<f32>> = dx
            .par_chunks_mut(d * ROWS)
            .zip(x.par_chunks(d * ROWS).zip(dy.par_chunks(d * ROWS)))
            .with_min_len(min_items(d * ROWS))
            .map(|(dx, (x, dy))| {
                let mut acc = vec![0f32; 2 * d];
                let (dw, db) = acc.split_at_mut(d);
                for ((dx, x), g) in dx
                    .chunks_exact_mut(d)
                    .zip(x.chunks_exact(d))
                    .zip(dy.chunks_exact(d))
                {
                    let (mu, rs) = row_stats(x, self.eps);
                    // mean(g·w) and mean(g·w·x̂)
                    let (mut m1, mut m2) = (0f32, 0f32);
                    for ((&xv, &gv), &wv) in x.iter().zip(g).zip(w) {
                        let xhat = (xv - mu) * rs;
                        m1 += gv * wv;
                        m2 += gv * wv * xhat;
                    }
                    let (m1, m2) = (m1 / d as f32, m2 / d as f32);
                    for (i, o) in dx.iter_mut().enumerate() {
                        let xhat = (x[i] - mu) * rs;
                        *o = rs * (g[i] * w[i] - m1 - xhat * m2);
                        dw[i] += g[i] * xhat;
                        db[i] += g[i];
                    }
                }
                acc
            })
            .collect();
        for p in &partials {
            for (a, b) in rest.iter_mut().zip(p) {
                *a += *b;
            }
        }
        let len = out.len();
        Ok((CpuStorage::F32(out), Shape::from(len)))
    }
}

/// Layer norm of `x [..., d]` with `weight`, `bias [d]` (PyTorch's `nn.LayerNorm`).
pub fn layer_norm(x: &Tensor, weight: &Tensor, bias: &Tensor, eps: f32) -> Result<Tensor> {
    if !(ours(x) && ours(weight) && ours(bias)) {
        return candle_nn::ops::layer_norm_slow(x, weight, bias, eps);
    }
    x.contiguous()?.apply_op3(
        &weight.contiguous()?,
        &bias.contiguous()?,
        LayerNorm { eps },
    )
}

#[cfg(test)]
mod tests {
    use candle_core::{Device, Var};

    use super::super::test_util::{rel_diff, weighted_grads};
    use super::*;

    #[test]
    fn matches_candle_slow_layer_norm_with_gradients() {
        let dev = Device::Cpu;
        for shape in [(2usize, 3usize, 8usize), (5, 70, 16), (1, 1, 5)] {
            let d = shape.2;
            let x = Var::rand(-2f32, 3f32, shape, &dev).unwrap();
            let w = Var::rand(0.5f32, 1.5f32, d, &dev).unwrap();
            let b = Var::rand(-0.5f32, 0.5f32, d, &dev).unwrap();
            let ours = layer_norm(x.as_tensor(), w.as_tensor(), b.as_tensor(), 1e-5).unwrap();
            let theirs =
                candle_nn::ops::layer_norm_slow(x.as_tensor(), w.as_tensor(), b.as_tensor(), 1e-5)
                    .unwrap();
            assert!(rel_diff(&ours, &theirs) < 1e-5, "{shape:?}: values");
            let (go, gt) = weighted_grads(&ours, &theirs);
            for (name, v) in [("x", &x), ("weight", &w), ("bias", &b)] {
                let (a, e) = (
                    go.get(v.as_tensor()).unwrap(),
                    gt.get(v.as_tensor()).unwrap(),
                );
                assert!(rel_diff(a, e) < 1e-4, "{shape:?}: {name} gradient");
            }
        }
    }
}
