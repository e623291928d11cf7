//! Training-mode batch norm over `[B, C, H, W]` (statistics over B, H, W per
//! channel), optionally followed by a ReLU, in one pass forward and one backward;
//! and the residual join `relu(a + b)`.
//!
//! candle-nn's `BatchNorm::forward_train` is built of ~10 element-wise ops (with a
//! transpose and a copy), each a pass over the map forward and again backward; the
//! ResNet trunks have one after every convolution.

use std::sync::{Arc, Mutex};

use candle_core::{CpuStorage, CustomOp2, CustomOp3, Layout, Result, Shape, Tensor};
use multiversion::multiversion;
use rayon::prelude::*;

use super::{min_items, ours, slice};

/// Per-channel batch statistics of one forward pass: mean, 1/√(var + eps), and the
/// biased variance (for the running statistics).
#[derive(Clone, Debug, Default)]
pub struct BatchStats {
    pub mean: Vec<f32>,
    pub inv_std: Vec<f32>,
    pub var: Vec<f32>,
}

/// Σ f(v) over a slice, in 8 f32 lanes (so that it vectorises), as f64.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn lane_sum(v: &[f32], f: impl Fn(f32) -> f32) -> f64 {
    let mut acc = [0f32; 8];
    let chunks = v.chunks_exact(8);
    let rest = chunks.remainder();
    for ch in chunks {
        for (a, &x) in acc.iter_mut().zip(ch) {
            *a += f(x);
        }
    }
    let tail: f32 = rest.iter().map(|&x| f(x)).sum();
    acc.iter().map(|&a| a as f64).sum::<f64>() + tail as f64
}

/// (Σ g, Σ g·x) over a plane, `g = dy` masked where the ReLU'd output is 0.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn masked_sums(x: &[f32], y: &[f32], dy: &[f32], relu: bool) -> (f64, f64) {
    let (mut sg, mut sgx) = ([0f32; 8], [0f32; 8]);
    let n = x.len() / 8 * 8;
    for ((xc, yc), gc) in x[..n]
        .chunks_exact(8)
        .zip(y[..n].chunks_exact(8))
        .zip(dy[..n].chunks_exact(8))
    {
        for l in 0..8 {
            let g = if relu && yc[l] <= 0.0 { 0.0 } else { gc[l] };
            sg[l] += g;
            sgx[l] += g * xc[l];
        }
    }
    let (mut tg, mut tgx) = (0f64, 0f64);
    for i in n..x.len() {
        let g = if relu && y[i] <= 0.0 { 0.0 } else { dy[i] };
        tg += g as f64;
        tgx += (g * x[i]) as f64;
    }
    let sum = |a: [f32; 8]| a.iter().map(|&v| v as f64).sum::<f64>();
    (sum(sg) + tg, sum(sgx) + tgx)
}

/// `y = x·scale + shift` over a plane, ReLU'd if `relu`.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn normalize(y: &mut [f32], x: &[f32], scale: f32, shift: f32, relu: bool) {
    if relu {
        for (o, &v) in y.iter_mut().zip(x) {
            *o = (v * scale + shift).max(0.0);
        }
    } else {
        for (o, &v) in y.iter_mut().zip(x) {
            *o = v * scale + shift;
        }
    }
}

/// A plane's input gradient from its `(x, y, dy)`:
/// `dx = k·(g − mean(g) − x̂·mean(g·x̂))`, `x̂ = (x − μ)·σ⁻¹`, `g` = `dy` through
/// the ReLU's mask; `c = [k, mean(g), μ, σ⁻¹, mean(g·x̂)]`.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn input_grad(dx: &mut [f32], (x, y, dy): (&[f32], &[f32], &[f32]), relu: bool, c: [f32; 5]) {
    let [k, mg, mu, is, mgx] = c;
    for (((o, &xv), &yv), &gv) in dx.iter_mut().zip(x).zip(y).zip(dy) {
        let g = if relu && yv <= 0.0 { 0.0 } else { gv };
        *o = k * (g - mg - (xv - mu) * is * mgx);
    }
}

/// `(x, weight, bias) → y = γ·(x − μ)/σ + β`, ReLU'd if `relu`. Keeps the statistics
/// for its backward pass and for the caller's running statistics.
struct BatchNormTrain {
    eps: f64,
    relu: bool,
    stats: Arc<Mutex<BatchStats>>,
}

fn dims(l: &Layout) -> Result<(usize, usize, usize)> {
    let d = l.shape().dims();
    if d.len() < 2 {
        candle_core::bail!("batch norm: input of shape {d:?}")
    }
    Ok((d[0], d[1], d[2..].iter().product()))
}

impl CustomOp3 for BatchNormTrain {
    fn name(&self) -> &'static str {
        "tat-batch-norm"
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
        let (b, c, hw) = dims(xl)?;
        let x = slice(xs, xl, "batch norm")?;
        let gamma = slice(ws, wl, "batch norm weight")?;
        let beta = slice(bs, bl, "batch norm bias")?;
        if gamma.len() != c || beta.len() != c {
            candle_core::bail!("batch norm: {c} channels, {} weights", gamma.len())
        }
        let m = (b * hw) as f64;
        // Two passes per channel: the mean, then the centred squares (lane sums in
        // f32 within a plane, f64 across planes).
        let (mean, var): (Vec<f32>, Vec<f32>) = (0..c)
            .into_par_iter()
            .with_min_len(min_items(b * hw))
            .map(|ch| {
                let planes = || (0..b).map(|n| &x[(n * c + ch) * hw..(n * c + ch + 1) * hw]);
                let sum: f64 = planes().map(|p| lane_sum(p, |v| v)).sum();
                let mu = sum / m;
                let muf = mu as f32;
                let sq: f64 = planes()
                    .map(|p| lane_sum(p, |v| (v - muf) * (v - muf)))
                    .sum();
                (mu as f32, (sq / m) as f32)
            })
            .unzip();
        let inv_std: Vec<f32> = var
            .iter()
            .map(|&v| (1.0 / (v as f64 + self.eps).sqrt()) as f32)
            .collect();
        let mut y = vec![0f32; x.len()];
        y.par_chunks_mut(hw.max(1))
            .zip(x.par_chunks(hw.max(1)))
            .enumerate()
            .with_min_len(min_items(hw))
            .for_each(|(i, (y, x))| {
                let ch = i % c;
                let scale = gamma[ch] * inv_std[ch];
                normalize(y, x, scale, beta[ch] - mean[ch] * scale, self.relu);
            });
        let mut stats = self
            .stats
            .lock()
            .map_err(|_| candle_core::Error::Msg("batch-norm statistics lock poisoned".into()))?;
        *stats = BatchStats { mean, inv_std, var };
        Ok((CpuStorage::F32(y), xl.shape().clone()))
    }

    fn bwd(
        &self,
        x: &Tensor,
        weight: &Tensor,
        _bias: &Tensor,
        y: &Tensor,
        dy: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>, Option<Tensor>)> {
        let stats = self
            .stats
            .lock()
            .map_err(|_| candle_core::Error::Msg("batch-norm statistics lock poisoned".into()))?
            .clone();
        let back = BatchNormBackward {
            gamma: weight.flatten_all()?.to_vec1::<f32>()?,
            stats,
            relu: self.relu,
        };
        let all = x.apply_op3_no_bwd(y, &dy.contiguous()?, &back)?;
        let (n, c) = (x.elem_count(), weight.elem_count());
        let dx = all.narrow(0, 0, n)?.reshape(x.shape())?;
        let dw = all.narrow(0, n, c)?.reshape(weight.shape())?;
        let db = all.narrow(0, n + c, c)?.reshape(weight.shape())?;
        Ok((Some(dx), Some(dw), Some(db)))
    }
}

/// `(x, y, dy) → [dx…, dγ…, dβ…]`, flat.
struct BatchNormBackward {
    gamma: Vec<f32>,
    stats: BatchStats,
    relu: bool,
}

impl CustomOp3 for BatchNormBackward {
    fn name(&self) -> &'static str {
        "tat-batch-norm-backward"
    }

    fn cpu_fwd(
        &self,
        xs: &CpuStorage,
        xl: &Layout,
        ys: &CpuStorage,
        yl: &Layout,
        gs: &CpuStorage,
        gl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let (b, c, hw) = dims(xl)?;
        let x = slice(xs, xl, "batch norm backward")?;
        let y = slice(ys, yl, "batch norm backward output")?;
        let dy = slice(gs, gl, "batch norm backward gradient")?;
        let st = &self.stats;
        if st.mean.len() != c || y.len() != x.len() || dy.len() != x.len() {
            candle_core::bail!("batch norm backward: sizes do not match the forward pass")
        }
        let relu = self.relu;
        let plane = |n: usize, ch: usize| (n * c + ch) * hw..(n * c + ch + 1) * hw;
        // Σ g and Σ g·x̂ per channel, g the gradient through the ReLU's mask.
        let (sum_g, sum_gx): (Vec<f64>, Vec<f64>) = (0..c)
            .into_par_iter()
            .with_min_len(min_items(b * hw))
            .map(|ch| {
                let (mut sg, mut sgx) = (0f64, 0f64);
                for n in 0..b {
                    let r = plane(n, ch);
                    let (g, gx) = masked_sums(&x[r.clone()], &y[r.clone()], &dy[r], relu);
                    sg += g;
                    sgx += gx;
                }
                // Σ g·(x − μ)/σ = (Σ g·x − μ Σ g)/σ
                let (mu, is) = (st.mean[ch] as f64, st.inv_std[ch] as f64);
                (sg, (sgx - mu * sg) * is)
            })
            .unzip();
        let m = (b * hw) as f64;
        let mut out = vec![0f32; x.len() + 2 * c];
        out[..x.len()]
            .par_chunks_mut(hw.max(1))
            .enumerate()
            .with_min_len(min_items(hw))
            .for_each(|(p, dx)| {
                let ch = p % c;
                let (mu, is) = (st.mean[ch], st.inv_std[ch]);
                let k = self.gamma[ch] * is;
                let mg = (sum_g[ch] / m) as f32;
                let mgx = (sum_gx[ch] / m) as f32;
                let r = p * hw..(p + 1) * hw;
                let planes = (&x[r.clone()], &y[r.clone()], &dy[r]);
                input_grad(dx, planes, relu, [k, mg, mu, is, mgx]);
            });
        for ch in 0..c {
            out[x.len() + ch] = sum_gx[ch] as f32;
            out[x.len() + c + ch] = sum_g[ch] as f32;
        }
        let len = out.len();
        Ok((CpuStorage::F32(out), Shape::from(len)))
    }
}

/// Training-mode batch norm of `x [B, C, …]` with batch statistics (biased variance,
/// as PyTorch normalises), then ReLU if `relu`; returns the output and the batch
/// statistics (for the running averages).
pub fn batch_norm_train(
    x: &Tensor,
    weight: &Tensor,
    bias: &Tensor,
    eps: f64,
    relu: bool,
) -> Result<(Tensor, BatchStats)> {
    if !(ours(x) && ours(weight) && ours(bias)) {
        candle_core::bail!("batch_norm_train takes f32 tensors on the CPU, kernels enabled")
    }
    let stats = Arc::new(Mutex::new(BatchStats::default()));
    let y = x.contiguous()?.apply_op3(
        &weight.contiguous()?,
        &bias.contiguous()?,
        BatchNormTrain {
            eps,
            relu,
            stats: stats.clone(),
        },
    )?;
    let s = stats
        .lock()
        .map_err(|_| candle_core::Error::Msg("batch-norm statistics lock poisoned".into()))?
        .clone();
    Ok((y, s))
}

/// `(a, b) → relu(a + b)`: the residual join of a BasicBlock.
struct AddRelu;

impl CustomOp2 for AddRelu {
    fn name(&self) -> &'static str {
        "tat-add-relu"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        if l1.shape() != l2.shape() {
            candle_core::bail!("add_relu: shapes {:?} and {:?}", l1.shape(), l2.shape())
        }
        let a = slice(s1, l1, "add_relu")?;
        let b = slice(s2, l2, "add_relu")?;
        let mut y = vec![0f32; a.len()];
        const CHUNK: usize = 1 << 14;
        y.par_chunks_mut(CHUNK)
            .zip(a.par_chunks(CHUNK).zip(b.par_chunks(CHUNK)))
            .with_min_len(min_items(CHUNK))
            .for_each(|(y, (a, b))| add_relu_into(y, a, b));
        Ok((CpuStorage::F32(y), l1.shape().clone()))
    }

    fn bwd(
        &self,
        _a: &Tensor,
        _b: &Tensor,
        y: &Tensor,
        dy: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>)> {
        let g = dy.contiguous()?.apply_op2_no_bwd(y, &ReluMask)?;
        Ok((Some(g.clone()), Some(g)))
    }
}

/// `y = relu(a + b)`.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn add_relu_into(y: &mut [f32], a: &[f32], b: &[f32]) {
    for ((o, &u), &v) in y.iter_mut().zip(a).zip(b) {
        *o = (u + v).max(0.0);
    }
}

/// `o = g where y > 0, else 0`.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn relu_mask_into(o: &mut [f32], g: &[f32], y: &[f32]) {
    for ((o, &g), &y) in o.iter_mut().zip(g).zip(y) {
        *o = if y > 0.0 { g } else { 0.0 };
    }
}

/// `(dy, y) → dy where y > 0, else 0`.
struct ReluMask;

impl CustomOp2 for ReluMask {
    fn name(&self) -> &'static str {
        "tat-relu-mask"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let g = slice(s1, l1, "relu mask gradient")?;
        let y = slice(s2, l2, "relu mask")?;
        let mut out = vec![0f32; g.len()];
        const CHUNK: usize = 1 << 14;
        out.par_chunks_mut(CHUNK)
            .zip(g.par_chunks(CHUNK).zip(y.par_chunks(CHUNK)))
            .with_min_len(min_items(CHUNK))
            .for_each(|(o, (g, y))| relu_mask_into(o, g, y));
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }
}

/// `relu(a + b)` for two maps of the same shape.
pub fn add_relu(a: &Tensor, b: &Tensor) -> Result<Tensor> {
    if !ours(a) || !ours(b) {
        return (a + b)?.relu();
    }
    a.contiguous()?.apply_op2(&b.contiguous()?, AddRelu)
}

#[cfg(test)]
mod tests {
    use candle_core::{Device, Var};
    use candle_nn::{BatchNorm, ModuleT};

    use super::super::test_util::{rel_diff, weighted_grads};
    use super::*;

    #[test]
    fn batch_norm_matches_candle_values_gradients_and_statistics() {
        let dev = Device::Cpu;
        for (shape, relu) in [
            ((4, 3, 5, 6), false),
            ((2, 5, 4, 4), true),
            ((3, 2, 1, 7), true),
        ] {
            let c = shape.1;
            let x = Var::rand(-2f32, 3f32, shape, &dev).unwrap();
            let w = Var::rand(0.5f32, 1.5f32, c, &dev).unwrap();
            let b = Var::rand(-0.5f32, 0.5f32, c, &dev).unwrap();
            let (ours, stats) =
                batch_norm_train(x.as_tensor(), w.as_tensor(), b.as_tensor(), 1e-5, relu).unwrap();
            let bn = BatchNorm::new(
                c,
                Tensor::zeros(c, candle_core::DType::F32, &dev).unwrap(),
                Tensor::ones(c, candle_core::DType::F32, &dev).unwrap(),
                w.as_tensor().clone(),
                b.as_tensor().clone(),
                1e-5,
            )
            .unwrap();
            let mut theirs = bn.forward_t(x.as_tensor(), true).unwrap();
            if relu {
                theirs = theirs.relu().unwrap();
            }
            assert!(rel_diff(&ours, &theirs) < 1e-5, "{shape:?}: values");
            // candle's running mean after one step from 0 with momentum 0.1: 0.1·μ.
            let mean = Tensor::new(stats.mean.as_slice(), &dev).unwrap();
            let rm = (bn.running_mean() * 10.0).unwrap();
            assert!(rel_diff(&mean, &rm) < 1e-5, "{shape:?}: mean");
            let (go, gt) = weighted_grads(&ours, &theirs);
            for (name, v) in [("x", &x), ("weight", &w), ("bias", &b)] {
                let a = go.get(v.as_tensor()).unwrap();
                let e = gt.get(v.as_tensor()).unwrap();
                assert!(rel_diff(a, e) < 2e-4, "{shape:?}: {name} gradient");
            }
        }
    }

    #[test]
    fn add_relu_matches_candle() {
        let dev = Device::Cpu;
        let a = Var::rand(-1f32, 1f32, (2, 3, 4, 5), &dev).unwrap();
        let b = Var::rand(-1f32, 1f32, (2, 3, 4, 5), &dev).unwrap();
        let ours = add_relu(a.as_tensor(), b.as_tensor()).unwrap();
        let theirs = (a.as_tensor() + b.as_tensor()).unwrap().relu().unwrap();
        assert_eq!(rel_diff(&ours, &theirs), 0.0);
        let (go, gt) = weighted_grads(&ours, &theirs);
        for v in [&a, &b] {
            assert_eq!(
                rel_diff(
                    go.get(v.as_tensor()).unwrap(),
                    gt.get(v.as_tensor()).unwrap()
                ),
                0.0
            );
        }
    }
}
