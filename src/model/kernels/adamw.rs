//! AdamW (Loshchilov & Hutter 2019) with candle-nn's `AdamW` semantics and
//! parameters, as two fused in-place passes per parameter instead of candle-nn's
//! fourteen tensor ops (each a pass and an allocation): ~25 ms of a ~500 ms compact
//! training step went to candle-nn's (3.7 M parameters).
//!
//! Per parameter θ with gradient g, step t (from 1):
//! m ← β₁m + (1 − β₁)g, v ← β₂v + (1 − β₂)g²,
//! θ ← θ(1 − lr·λ) − lr · (m / (1 − β₁ᵗ)) / (√(v / (1 − β₂ᵗ)) + ε).

use candle_core::{CpuStorage, InplaceOp2, Layout, Result, Tensor, Var};
use candle_nn::{Optimizer, ParamsAdamW};
use rayon::prelude::*;

use super::{ours, slice};

/// One parameter and its moments, `[2, n]`: m in row 0, v in row 1.
#[derive(Debug)]
struct Slot {
    var: Var,
    moments: Var,
}

/// AdamW over a model's variables; a drop-in for `candle_nn::AdamW`.
#[derive(Debug)]
pub struct AdamW {
    slots: Vec<Slot>,
    step_t: usize,
    params: ParamsAdamW,
}

const CHUNK: usize = 1 << 14;

impl AdamW {
    /// Steps taken so far (t of the bias corrections).
    pub fn steps(&self) -> usize {
        self.step_t
    }

    /// Each parameter with its moments `[2, n]` (m, then v): what a checkpoint keeps
    /// beside the weights, so that a resumed training goes on exactly as one that was
    /// never stopped (fresh moments would restart Adam's warm-up).
    pub fn moments(&self) -> impl Iterator<Item = (&Var, &Tensor)> {
        self.slots.iter().map(|s| (&s.var, s.moments.as_tensor()))
    }

    /// Restore a checkpoint's state: `steps` and each parameter's moments from
    /// `moments_of` (`None`: that parameter's are missing, an error naming it by
    /// `name_of`).
    pub fn restore(
        &mut self,
        steps: usize,
        moments_of: impl Fn(&Var) -> Option<Tensor>,
        name_of: impl Fn(&Var) -> String,
    ) -> Result<()> {
        for slot in &self.slots {
            let Some(t) = moments_of(&slot.var) else {
                candle_core::bail!("no optimizer moments for {}", name_of(&slot.var))
            };
            if t.dims() != slot.moments.dims() {
                candle_core::bail!(
                    "optimizer moments for {}: shape {:?}, expected {:?}",
                    name_of(&slot.var),
                    t.dims(),
                    slot.moments.dims()
                )
            }
            slot.moments.set(&t.to_dtype(slot.moments.dtype())?)?;
        }
        self.step_t = steps;
        Ok(())
    }
}

fn slice_mut<'a>(s: &'a mut CpuStorage, l: &Layout, what: &str) -> Result<&'a mut [f32]> {
    let (a, b) = l
        .contiguous_offsets()
        .ok_or_else(|| candle_core::Error::Msg(format!("{what}: not contiguous")))?;
    match s {
        CpuStorage::F32(v) => Ok(&mut v[a..b]),
        _ => candle_core::bail!("{what}: not f32"),
    }
}

/// `moments [2, n]` updated in place from `g [n]`.
struct Moments {
    beta1: f32,
    beta2: f32,
}

impl InplaceOp2 for Moments {
    fn name(&self) -> &'static str {
        "tat-adamw-moments"
    }

    fn cpu_fwd(
        &self,
        dst: &mut CpuStorage,
        dst_l: &Layout,
        gs: &CpuStorage,
        gl: &Layout,
    ) -> Result<()> {
        let mv = slice_mut(dst, dst_l, "adamw moments")?;
        let g = slice(gs, gl, "adamw gradient")?;
        let n = g.len();
        if mv.len() != 2 * n {
            candle_core::bail!("adamw: {} moments for {n} gradients", mv.len())
        }
        let (m, v) = mv.split_at_mut(n);
        let (b1, b2) = (self.beta1, self.beta2);
        m.par_chunks_mut(CHUNK)
            .zip(v.par_chunks_mut(CHUNK))
            .zip(g.par_chunks(CHUNK))
            .for_each(|((m, v), g)| {
                for ((m, v), &g) in m.iter_mut().zip(v.iter_mut()).zip(g) {
                    *m = b1 * *m + (1.0 - b1) * g;
                    *v = b2 * *v + (1.0 - b2) * g * g;
                }
            });
        Ok(())
    }
}

/// `theta [n]` updated in place from `moments [2, n]`.
struct Update {
    decay: f32,
    lr: f32,
    scale_m: f32,
    scale_v: f32,
    eps: f32,
}

impl InplaceOp2 for Update {
    fn name(&self) -> &'static str {
        "tat-adamw-update"
    }

    fn cpu_fwd(
        &self,
        dst: &mut CpuStorage,
        dst_l: &Layout,
        ms: &CpuStorage,
        ml: &Layout,
    ) -> Result<()> {
        let theta = slice_mut(dst, dst_l, "adamw parameter")?;
        let mv = slice(ms, ml, "adamw moments")?;
        let n = theta.len();
        if mv.len() != 2 * n {
            candle_core::bail!("adamw: {} moments for {n} parameters", mv.len())
        }
        let (m, v) = mv.split_at(n);
        let u = self;
        theta
            .par_chunks_mut(CHUNK)
            .zip(m.par_chunks(CHUNK).zip(v.par_chunks(CHUNK)))
            .for_each(|(t, (m, v))| {
                for ((t, &m), &v) in t.iter_mut().zip(m).zip(v) {
                    let step = (m * u.scale_m) / ((v * u.scale_v).sqrt() + u.eps);
                    *t = *t * u.decay - u.lr * step;
                }
            });
        Ok(())
    }
}

impl Optimizer for AdamW {
    type Config = ParamsAdamW;

    fn new(vars: Vec<Var>, params: ParamsAdamW) -> Result<Self> {
        let slots = vars
            .into_iter()
            .filter(|v| v.dtype().is_float())
            .map(|var| {
                let n = var.elem_count();
                let moments = Var::zeros((2, n), var.dtype(), var.device())?;
                Ok(Slot { var, moments })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            slots,
            step_t: 0,
            params,
        })
    }

    fn learning_rate(&self) -> f64 {
        self.params.lr
    }

    fn set_learning_rate(&mut self, lr: f64) {
        self.params.lr = lr;
    }

    fn step(&mut self, grads: &candle_core::backprop::GradStore) -> Result<()> {
        self.step_t += 1;
        let p = &self.params;
        let scale_m = 1.0 / (1.0 - p.beta1.powi(self.step_t as i32));
        let scale_v = 1.0 / (1.0 - p.beta2.powi(self.step_t as i32));
        for slot in &self.slots {
            let theta = slot.var.as_tensor();
            let Some(g) = grads.get(theta) else {
                continue;
            };
            if !(ours(theta) && ours(g)) {
                step_with_candle_ops(slot, g, p, scale_m, scale_v)?;
                continue;
            }
            let g = g.flatten_all()?.contiguous()?;
            slot.moments.inplace_op2(
                &g,
                &Moments {
                    beta1: p.beta1 as f32,
                    beta2: p.beta2 as f32,
                },
            )?;
            theta.inplace_op2(
                slot.moments.as_tensor(),
                &Update {
                    decay: (1.0 - p.lr * p.weight_decay) as f32,
                    lr: p.lr as f32,
                    scale_m: scale_m as f32,
                    scale_v: scale_v as f32,
                    eps: p.eps as f32,
                },
            )?;
        }
        Ok(())
    }
}

/// candle-nn's own AdamW step (with our kernels off, or another dtype/device).
fn step_with_candle_ops(
    slot: &Slot,
    g: &Tensor,
    p: &ParamsAdamW,
    scale_m: f64,
    scale_v: f64,
) -> Result<()> {
    let theta = slot.var.as_tensor();
    let g = g.flatten_all()?;
    let mv = slot.moments.as_tensor();
    let (m, v) = (mv.get(0)?, mv.get(1)?);
    let next_m = ((m * p.beta1)? + (&g * (1.0 - p.beta1))?)?;
    let next_v = ((v * p.beta2)? + (g.sqr()? * (1.0 - p.beta2))?)?;
    let adjusted = ((&next_m * scale_m)? / ((&next_v * scale_v)?.sqrt()? + p.eps)?)?;
    let next_theta =
        ((theta * (1.0 - p.lr * p.weight_decay))? - (adjusted * p.lr)?.reshape(theta.shape())?)?;
    slot.moments.set(&Tensor::stack(&[next_m, next_v], 0)?)?;
    slot.var.set(&next_theta)
}

#[cfg(test)]
mod tests {
    use candle_core::{DType, Device};

    use super::super::test_util::rel_diff;
    use super::*;

    #[test]
    fn matches_candle_nn_adamw_over_steps() {
        let dev = Device::Cpu;
        let init = [
            Tensor::rand(-1f32, 1f32, (3, 5), &dev).unwrap(),
            Tensor::rand(-1f32, 1f32, 7, &dev).unwrap(),
        ];
        let params = ParamsAdamW {
            lr: 1e-2,
            weight_decay: 0.1,
            ..ParamsAdamW::default()
        };
        let ours_vars: Vec<Var> = init
            .iter()
            .map(|t| Var::from_tensor(&t.copy().unwrap()).unwrap())
            .collect();
        let theirs_vars: Vec<Var> = init
            .iter()
            .map(|t| Var::from_tensor(&t.copy().unwrap()).unwrap())
            .collect();
        let mut ours = AdamW::new(ours_vars.clone(), params.clone()).unwrap();
        let mut theirs = candle_nn::AdamW::new(theirs_vars.clone(), params).unwrap();
        for step in 0..5 {
            // A loss whose gradients differ per element and per step.
            let w = |shape: &candle_core::Shape| Tensor::rand(-1f32, 1f32, shape, &dev).unwrap();
            let ws: Vec<Tensor> = ours_vars.iter().map(|v| w(v.shape())).collect();
            let loss = |vars: &[Var]| {
                vars.iter()
                    .zip(&ws)
                    .map(|(v, w)| {
                        (v.as_tensor().sqr().unwrap() * w)
                            .unwrap()
                            .sum_all()
                            .unwrap()
                    })
                    .reduce(|a, b| (a + b).unwrap())
                    .unwrap()
            };
            ours.backward_step(&loss(&ours_vars)).unwrap();
            theirs.backward_step(&loss(&theirs_vars)).unwrap();
            for (a, b) in ours_vars.iter().zip(&theirs_vars) {
                assert!(rel_diff(a.as_tensor(), b.as_tensor()) < 1e-6, "step {step}");
            }
        }
        // Non-float variables are left alone, as candle-nn's.
        let ints = Var::zeros(3, DType::U32, &dev).unwrap();
        assert!(AdamW::new(vec![ints], ParamsAdamW::default())
            .unwrap()
            .slots
            .is_empty());
    }
}
