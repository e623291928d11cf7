//! Building blocks shared by the model's parts: activations, a layer norm and a
//! softmax that can be trained through, seeded dropout, multi-head attention with
//! PyTorch's parameter names, small MLPs, and a variable store whose random
//! initialisation depends only on a seed and the parameter's name.
//!
//! Why not candle-nn's own: `candle_nn::LayerNorm` (on contiguous input) and
//! `ops::softmax_last_dim` run fused kernels that have **no backward pass**, so
//! gradients would silently stop there; candle's CPU random generator cannot be
//! seeded, so neither `VarMap`'s initialisation nor `ops::dropout` is reproducible.

use std::sync::{Arc, Mutex};

use candle_core::{DType, Device, Module, Result, Shape, Tensor, Var};
use candle_nn::{Init, VarBuilder, VarMap};

use super::config::Activation;
use crate::numeric::{Fnv1a, SplitMix64};

/// PyTorch's default negative slope of `nn.LeakyReLU`.
pub(crate) const LEAKY_SLOPE: f64 = 0.01;

/// PyTorch's default `eps` of `nn.LayerNorm` and `nn.BatchNorm2d`.
pub(crate) const NORM_EPS: f64 = 1e-5;

/// An activation function, applied element-wise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Act {
    Relu,
    LeakyRelu,
    Gelu,
    Tanh,
}

impl From<Activation> for Act {
    fn from(a: Activation) -> Self {
        match a {
            Activation::LeakyRelu => Act::LeakyRelu,
            Activation::Gelu => Act::Gelu,
            Activation::Tanh => Act::Tanh,
        }
    }
}

impl Act {
    pub(crate) fn apply(self, xs: &Tensor) -> Result<Tensor> {
        match self {
            Act::Relu => xs.relu(),
            Act::LeakyRelu => candle_nn::ops::leaky_relu(xs, LEAKY_SLOPE),
            Act::Gelu => xs.gelu_erf(),
            Act::Tanh => xs.tanh(),
        }
    }
}

/// Layer norm over the last dimension (`nn.LayerNorm`: `weight`, `bias`), with a
/// backward pass (candle-nn's fused kernel has none).
#[derive(Clone, Debug)]
pub(crate) struct LayerNorm {
    weight: Tensor,
    bias: Tensor,
}

impl LayerNorm {
    pub(crate) fn new(size: usize, vb: VarBuilder) -> Result<Self> {
        Ok(Self {
            weight: vb.get_with_hints(size, "weight", Init::Const(1.0))?,
            bias: vb.get_with_hints(size, "bias", Init::Const(0.0))?,
        })
    }
}

impl Module for LayerNorm {
    fn forward(&self, xs: &Tensor) -> Result<Tensor> {
        // Our one-pass kernel (candle's `layer_norm_slow` without it).
        super::kernels::layer_norm(xs, &self.weight, &self.bias, NORM_EPS as f32)
    }
}

/// Softmax over the last dimension that gradients flow through.
pub(crate) fn softmax_last(xs: &Tensor) -> Result<Tensor> {
    super::kernels::softmax_last(xs)
}

/// The values candle's `Init` describes, drawn from `rng` instead of candle's
/// unseedable generator.
fn init_values(shape: &Shape, init: Init, rng: &mut SplitMix64) -> Vec<f32> {
    let n = shape.elem_count();
    let uniform = |rng: &mut SplitMix64, lo: f64, up: f64| lo + (up - lo) * rng.uniform();
    match init {
        Init::Const(c) => vec![c as f32; n],
        Init::Randn { mean, stdev } => (0..n)
            .map(|_| (mean + stdev * rng.normal()) as f32)
            .collect(),
        Init::Uniform { lo, up } => (0..n).map(|_| uniform(rng, lo, up) as f32).collect(),
        Init::Kaiming {
            dist,
            fan,
            non_linearity,
        } => {
            let std = non_linearity.gain() / (fan.for_shape(shape) as f64).sqrt();
            match dist {
                candle_nn::init::NormalOrUniform::Normal => {
                    (0..n).map(|_| (std * rng.normal()) as f32).collect()
                }
                candle_nn::init::NormalOrUniform::Uniform => {
                    let bound = 3f64.sqrt() * std;
                    (0..n).map(|_| uniform(rng, -bound, bound) as f32).collect()
                }
            }
        }
    }
}

/// A `VarMap` backend for `VarBuilder` that creates missing variables from a seed:
/// the same seed and parameter name always give the same initial values, whatever
/// the order the model asks for them.
pub(crate) struct SeededVarMap {
    pub(crate) varmap: VarMap,
    pub(crate) seed: u64,
}

impl candle_nn::var_builder::SimpleBackend for SeededVarMap {
    fn get(&self, s: Shape, name: &str, h: Init, dtype: DType, dev: &Device) -> Result<Tensor> {
        let mut data = self
            .varmap
            .data()
            .lock()
            .map_err(|_| candle_core::Error::Msg("variable store lock poisoned".into()))?;
        if let Some(var) = data.get(name) {
            if var.shape() != &s {
                candle_core::bail!(
                    "shape mismatch on {name}: {s:?} requested, {:?} stored",
                    var.shape()
                )
            }
            return Ok(var.as_tensor().clone());
        }
        let mut rng = SplitMix64::new(self.seed ^ Fnv1a::of(name));
        let values = init_values(&s, h, &mut rng);
        let t = Tensor::from_vec(values, s, dev)?.to_dtype(dtype)?;
        let var = Var::from_tensor(&t)?;
        let out = var.as_tensor().clone();
        data.insert(name.to_string(), var);
        Ok(out)
    }

    fn get_unchecked(&self, name: &str, dtype: DType, _dev: &Device) -> Result<Tensor> {
        let data = self
            .varmap
            .data()
            .lock()
            .map_err(|_| candle_core::Error::Msg("variable store lock poisoned".into()))?;
        match data.get(name) {
            Some(var) => var.as_tensor().to_dtype(dtype),
            None => candle_core::bail!("no variable {name}"),
        }
    }

    fn contains_tensor(&self, name: &str) -> bool {
        self.varmap
            .data()
            .lock()
            .map(|d| d.contains_key(name))
            .unwrap_or(false)
    }
}

/// The random stream all dropout layers of one model draw their masks from.
pub(crate) type SharedRng = Arc<Mutex<SplitMix64>>;

/// Inverted dropout (`nn.Dropout`): in training, zero each element with probability
/// `p` and scale the rest by 1 / (1 − p); identity in evaluation.
#[derive(Clone, Debug)]
pub(crate) struct Dropout {
    p: f32,
    rng: SharedRng,
}

impl Dropout {
    pub(crate) fn new(p: f32, rng: &SharedRng) -> Self {
        Self {
            p,
            rng: rng.clone(),
        }
    }

    pub(crate) fn forward(&self, xs: &Tensor, train: bool) -> Result<Tensor> {
        if !train || self.p == 0.0 {
            return Ok(xs.clone());
        }
        let keep = 1.0 - f64::from(self.p);
        let scale = (1.0 / keep) as f32;
        let n = xs.elem_count();
        let mask: Vec<f32> = {
            let mut rng = self
                .rng
                .lock()
                .map_err(|_| candle_core::Error::Msg("dropout generator lock poisoned".into()))?;
            (0..n)
                .map(|_| if rng.uniform() < keep { scale } else { 0.0 })
                .collect()
        };
        super::kernels::mul_mask(xs, mask)
    }
}

/// `nn.Linear`: `y = x·Wᵀ + b` over the last axis, `weight [out, in]`, `bias [out]`.
///
/// candle-nn's `Linear` adds the bias with `broadcast_add`, whose backward is a slow
/// strided reduction; ours adds it with [`kernels::add_rows`](super::kernels::add_rows).
#[derive(Clone, Debug)]
pub(crate) struct Linear {
    weight: Tensor,
    bias: Option<Tensor>,
}

impl Linear {
    pub(crate) fn new(weight: Tensor, bias: Option<Tensor>) -> Self {
        Self { weight, bias }
    }
}

impl Module for Linear {
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        let w = self.weight.t()?;
        // One 2-D GEMM over all leading axes (a broadcast weight's gradient would be
        // summed over them).
        let y = match x.dims() {
            [lead @ .., k] if lead.len() > 1 => {
                let rows: usize = lead.iter().product();
                let mut out = lead.to_vec();
                out.push(self.weight.dim(0)?);
                x.contiguous()?
                    .reshape((rows, *k))?
                    .matmul(&w)?
                    .reshape(out)?
            }
            _ => x.matmul(&w)?,
        };
        match &self.bias {
            Some(b) => super::kernels::add_rows(&y, b),
            None => Ok(y),
        }
    }
}

/// A linear layer `y = x·Wᵀ + b` (`nn.Linear`: `weight [out, in]`, `bias [out]`)
/// with an explicit weight initialisation.
pub(crate) fn linear(
    in_dim: usize,
    out_dim: usize,
    bias: bool,
    init: Init,
    vb: VarBuilder,
) -> Result<Linear> {
    let weight = vb.get_with_hints((out_dim, in_dim), "weight", init)?;
    let bias = if bias {
        // PyTorch's nn.Linear default bias: U(−1/√in, 1/√in).
        let bound = 1.0 / (in_dim as f64).sqrt();
        Some(vb.get_with_hints(
            out_dim,
            "bias",
            Init::Uniform {
                lo: -bound,
                up: bound,
            },
        )?)
    } else {
        None
    };
    Ok(Linear::new(weight, bias))
}

/// A linear layer with PyTorch's default initialisation (Kaiming-uniform with
/// a = √5, which is U(−1/√in, 1/√in) for the weight too).
pub(crate) fn linear_default(in_dim: usize, out_dim: usize, vb: VarBuilder) -> Result<Linear> {
    let bound = 1.0 / (in_dim as f64).sqrt();
    linear(
        in_dim,
        out_dim,
        true,
        Init::Uniform {
            lo: -bound,
            up: bound,
        },
        vb,
    )
}

/// A linear layer initialised as minGPT/Transfuser's `_init_weights`: weight
/// N(0, 0.02), bias 0.
pub(crate) fn linear_gpt(in_dim: usize, out_dim: usize, vb: VarBuilder) -> Result<Linear> {
    let weight = vb.get_with_hints(
        (out_dim, in_dim),
        "weight",
        Init::Randn {
            mean: 0.0,
            stdev: 0.02,
        },
    )?;
    let bias = vb.get_with_hints(out_dim, "bias", Init::Const(0.0))?;
    Ok(Linear::new(weight, Some(bias)))
}

/// Scaled dot-product attention over heads.
///
/// `q [B, Tq, d]`, `k` and `v [B, Tk, d]`, already projected; `mask [Tq, Tk]` is
/// added to the scores (0 = visible, −∞ = hidden). Returns the heads' outputs joined
/// back to `[B, Tq, d]` and the attention weights `[B, heads, Tq, Tk]`.
pub(crate) fn attend(
    q: &Tensor,
    k: &Tensor,
    v: &Tensor,
    n_head: usize,
    mask: Option<&Tensor>,
    dropout: &Dropout,
    train: bool,
) -> Result<(Tensor, Tensor)> {
    let (b, tq, d) = q.dims3()?;
    let tk = k.dim(1)?;
    let dh = d / n_head;
    let split = |x: &Tensor, t: usize| -> Result<Tensor> {
        x.reshape((b, t, n_head, dh))?.transpose(1, 2)?.contiguous()
    };
    let (q, k, v) = (split(q, tq)?, split(k, tk)?, split(v, tk)?);
    let scores = (q.matmul(&k.t()?)? * (1.0 / (dh as f64).sqrt()))?;
    let scores = match mask {
        Some(m) => scores.broadcast_add(m)?,
        None => scores,
    };
    let weights = softmax_last(&scores)?;
    let out = dropout.forward(&weights, train)?.matmul(&v)?;
    let out = out.transpose(1, 2)?.reshape((b, tq, d))?;
    Ok((out, weights))
}

/// Multi-head attention with `nn.MultiheadAttention`'s parameters: the query, key
/// and value projections packed in `in_proj_weight [3d, d]` / `in_proj_bias [3d]`
/// (rows 0..d: M_q, d..2d: M_k, 2d..3d: M_v), then `out_proj`.
#[derive(Clone, Debug)]
pub(crate) struct MultiHeadAttention {
    w_q: Linear,
    w_k: Linear,
    w_v: Linear,
    out_proj: Linear,
    n_head: usize,
    dropout: Dropout,
}

impl MultiHeadAttention {
    pub(crate) fn new(
        d: usize,
        n_head: usize,
        dropout: f32,
        rng: &SharedRng,
        vb: VarBuilder,
    ) -> Result<Self> {
        // PyTorch: xavier_uniform_ on the packed [3d, d] matrix, zero biases.
        let bound = (6.0 / (4 * d) as f64).sqrt();
        let w = vb.get_with_hints(
            (3 * d, d),
            "in_proj_weight",
            Init::Uniform {
                lo: -bound,
                up: bound,
            },
        )?;
        let b = vb.get_with_hints(3 * d, "in_proj_bias", Init::Const(0.0))?;
        let part = |i: usize| -> Result<Linear> {
            Ok(Linear::new(
                w.narrow(0, i * d, d)?,
                Some(b.narrow(0, i * d, d)?),
            ))
        };
        let out_proj = {
            let vb = vb.pp("out_proj");
            let bound = 1.0 / (d as f64).sqrt();
            let weight = vb.get_with_hints(
                (d, d),
                "weight",
                Init::Uniform {
                    lo: -bound,
                    up: bound,
                },
            )?;
            let bias = vb.get_with_hints(d, "bias", Init::Const(0.0))?;
            Linear::new(weight, Some(bias))
        };
        Ok(Self {
            w_q: part(0)?,
            w_k: part(1)?,
            w_v: part(2)?,
            out_proj,
            n_head,
            dropout: Dropout::new(dropout, rng),
        })
    }

    /// Q = q_in·M_qᵀ + b_q, K = k_in·M_kᵀ + b_k, V = v_in·M_vᵀ + b_v, before the
    /// split into heads.
    pub(crate) fn project(
        &self,
        q_in: &Tensor,
        k_in: &Tensor,
        v_in: &Tensor,
    ) -> Result<(Tensor, Tensor, Tensor)> {
        Ok((
            self.w_q.forward(q_in)?,
            self.w_k.forward(k_in)?,
            self.w_v.forward(v_in)?,
        ))
    }

    /// Attention output `[B, Tq, d]` and weights `[B, heads, Tq, Tk]`.
    pub(crate) fn forward(
        &self,
        q_in: &Tensor,
        k_in: &Tensor,
        v_in: &Tensor,
        mask: Option<&Tensor>,
        train: bool,
    ) -> Result<(Tensor, Tensor)> {
        let (q, k, v) = self.project(q_in, k_in, v_in)?;
        let (out, weights) = attend(&q, &k, &v, self.n_head, mask, &self.dropout, train)?;
        Ok((self.out_proj.forward(&out)?, weights))
    }
}

/// Where an MLP's layers sit in the state dict.
#[derive(Clone, Copy, Debug)]
pub(crate) enum MlpNames {
    /// `nn.Sequential(Linear, act, Linear, act, ...)`: linears at 0, 2, 4, ...
    Sequential,
    /// DETR's `MLP`: `layers.0`, `layers.1`, ...
    Layers,
}

/// Linear layers with an activation between them (and after the last one if
/// `act_last`).
#[derive(Clone, Debug)]
pub(crate) struct Mlp {
    layers: Vec<Linear>,
    act: Act,
    act_last: bool,
}

impl Mlp {
    /// `dims = [in, h1, ..., out]`.
    pub(crate) fn new(
        dims: &[usize],
        act: Act,
        act_last: bool,
        names: MlpNames,
        vb: VarBuilder,
    ) -> Result<Self> {
        let layers = dims
            .windows(2)
            .enumerate()
            .map(|(i, w)| {
                let vb = match names {
                    MlpNames::Sequential => vb.pp(2 * i),
                    MlpNames::Layers => vb.pp("layers").pp(i),
                };
                linear_default(w[0], w[1], vb)
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            layers,
            act,
            act_last,
        })
    }
}

impl Module for Mlp {
    fn forward(&self, xs: &Tensor) -> Result<Tensor> {
        let mut xs = xs.clone();
        let n = self.layers.len();
        for (i, layer) in self.layers.iter().enumerate() {
            xs = layer.forward(&xs)?;
            if i + 1 < n || self.act_last {
                xs = self.act.apply(&xs)?;
            }
        }
        Ok(xs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeded_init_depends_on_seed_and_name_only() {
        let dev = Device::Cpu;
        let make = |seed: u64, order: &[&str]| {
            let varmap = VarMap::new();
            let vb = VarBuilder::from_backend(
                Box::new(SeededVarMap {
                    varmap: varmap.clone(),
                    seed,
                }),
                DType::F32,
                dev.clone(),
            );
            for name in order {
                vb.get_with_hints(
                    16,
                    name,
                    Init::Randn {
                        mean: 0.0,
                        stdev: 1.0,
                    },
                )
                .unwrap();
            }
            let data = varmap.data().lock().unwrap();
            let get = |n: &str| data[n].as_tensor().to_vec1::<f32>().unwrap();
            (get("a"), get("b"))
        };
        let (a1, b1) = make(7, &["a", "b"]);
        let (a2, b2) = make(7, &["b", "a"]);
        let (a3, _) = make(8, &["a", "b"]);
        assert_eq!((&a1, &b1), (&a2, &b2));
        assert_ne!(a1, b1);
        assert_ne!(a1, a3);
    }

    #[test]
    fn layer_norm_matches_candle_and_has_a_gradient() {
        let dev = Device::Cpu;
        let x =
            Var::from_tensor(&Tensor::new(&[[1f32, 2.0, 4.0], [0.5, -1.0, 3.0]], &dev).unwrap())
                .unwrap();
        let ln = LayerNorm {
            weight: Tensor::new(&[1f32, 2.0, 0.5], &dev).unwrap(),
            bias: Tensor::new(&[0f32, 1.0, -1.0], &dev).unwrap(),
        };
        let ours = ln.forward(x.as_tensor()).unwrap();
        let fast = candle_nn::ops::layer_norm(x.as_tensor(), &ln.weight, &ln.bias, 1e-5).unwrap();
        let diff = (ours.clone() - fast)
            .unwrap()
            .abs()
            .unwrap()
            .max_all()
            .unwrap();
        assert!(diff.to_scalar::<f32>().unwrap() < 1e-5);
        // Weighted so that the gradient is not zero by symmetry.
        let w = Tensor::new(&[[1f32, 0.0, 0.0], [0.0, 1.0, 0.0]], &dev).unwrap();
        let grads = (ours * w).unwrap().sum_all().unwrap().backward().unwrap();
        let g = grads
            .get(x.as_tensor())
            .unwrap()
            .abs()
            .unwrap()
            .sum_all()
            .unwrap();
        assert!(g.to_scalar::<f32>().unwrap() > 0.0);
    }

    #[test]
    fn dropout_is_seeded_and_identity_in_eval() {
        let dev = Device::Cpu;
        let x = Tensor::ones(1000, DType::F32, &dev).unwrap();
        let run = |seed| {
            let rng: SharedRng = Arc::new(Mutex::new(SplitMix64::new(seed)));
            Dropout::new(0.25, &rng)
                .forward(&x, true)
                .unwrap()
                .to_vec1::<f32>()
                .unwrap()
        };
        let a = run(1);
        assert_eq!(a, run(1));
        assert_ne!(a, run(2));
        let dropped = a.iter().filter(|&&v| v == 0.0).count();
        assert!((180..320).contains(&dropped), "{dropped} of 1000 dropped");
        assert!(a.iter().all(|&v| v == 0.0 || (v - 1.0 / 0.75).abs() < 1e-6));
        let rng: SharedRng = Arc::new(Mutex::new(SplitMix64::new(0)));
        let eval = Dropout::new(0.25, &rng).forward(&x, false).unwrap();
        assert_eq!(eval.to_vec1::<f32>().unwrap(), vec![1.0; 1000]);
    }
}
