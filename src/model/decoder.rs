//! The Target-point Attention Transformer decoder (Du, Zhao, Cheng 2023,
//! <https://arxiv.org/abs/2308.01496>; `paper/TAT.md` "TAT decoder"): Z waypoint
//! tokens attend to a target-point token and to the flattened feature map, and a
//! small head turns each token into a 2-D offset; the waypoints are the offsets'
//! cumulative sum, in the ego frame (x forward, y left, metres).
//!
//! Per layer, with the layer's waypoint tokens `e_w` (`[B, T, d]`):
//! - `E = e_w + p^t`, `p^t` the sine/cosine time encoding of the token index
//!   t = 0..T−1 (`p[t, d] = sin(t / 10000^(d / d_model))` for even d, `cos` for odd
//!   d, d 0-based, exactly TAT.md's formula).
//! - Target token: `e_t = target_embed(u)` (bias-free `Linear(2 → d)`),
//!   `U = e_t + p^u` with `p^u` learnable; the same in every layer.
//! - Self-attention: `Q = E·M_q`, `K = [E; U]·M_k`, `V = [e_w; e_t]·M_v`: values
//!   carry no position encoding, and only the waypoint tokens are updated.
//! - Cross-attention: `Q = SA·M_q`, `K = memory·M_k`, `V = memory·M_v`, where
//!   `memory = flatten(F) + PE` (TAT.md puts the position embedding into the memory
//!   itself, so keys and values both carry it, as ViT's patch tokens do).
//! - Each sub-layer is followed by dropout, the residual and a layer norm (PyTorch's
//!   post-norm `nn.TransformerDecoderLayer`); the feed-forward block uses the
//!   configured activation (Leaky ReLU in the paper).
//!
//! Modes:
//! - **CT**: Z learned queries (`query_embed`), one pass, no mask.
//! - **RT**: token t is `waypoint_embed(w_t)` for the waypoints w_0 = origin, w_1, …
//!   already known; a causal mask lets token t see tokens ≤ t, and the target token is
//!   visible to all. Training feeds the ground truth (teacher forcing, one pass);
//!   inference feeds its own predictions, one step at a time. The causal mask makes
//!   both give the same output for the same prefix.
//! - **TET** (ablation): no target token; `e_t` is added to `E` as a second position
//!   embedding (queries and keys, not values), the paper's "target point embedded into
//!   the queries".
//!
//! Parameter names follow PyTorch: `query_embed.weight`, `waypoint_embed`,
//! `target_embed.weight`, `target_pos`, `memory_pos`,
//! `decoder.layers.N.{self_attn, multihead_attn}.{in_proj_weight, in_proj_bias,
//! out_proj}`, `decoder.layers.N.{linear1, linear2, norm1, norm2, norm3}`,
//! `head.layers.{0, 1, 2}` (DETR's MLP).

use candle_core::{Device, Module, Result, Tensor};
use candle_nn::{Init, VarBuilder};

use super::config::{DecoderKind, MemoryPe, ModelConfig};
use super::kernels::add_rows;
use super::layers::{
    linear, linear_default, Act, Dropout, LayerNorm, Linear, Mlp, MlpNames, MultiHeadAttention,
    SharedRng,
};

/// Which TAT variant a [`TatDecoder`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TatMode {
    Ct,
    Rt,
    Tet,
}

/// The sine/cosine time encoding `p^t`, `[tokens, d]` (TAT.md's formula).
pub fn time_encoding(tokens: usize, d: usize, device: &Device) -> Result<Tensor> {
    let mut v = Vec::with_capacity(tokens * d);
    for t in 0..tokens {
        for k in 0..d {
            let angle = t as f64 / 10000f64.powf(k as f64 / d as f64);
            v.push(if k % 2 == 0 { angle.sin() } else { angle.cos() } as f32);
        }
    }
    Tensor::from_vec(v, (tokens, d), device)
}

/// DETR's 2-D sine position embedding (`PositionEmbeddingSine`, normalised to
/// [0, 2π]) for an `h × w` grid, row-major, `[h·w, d]`: the first d/2 channels encode
/// the row, the last d/2 the column, alternating sin and cos.
pub fn sine_encoding_2d(h: usize, w: usize, d: usize, device: &Device) -> Result<Tensor> {
    let half = d / 2;
    let scale = std::f64::consts::TAU;
    let eps = 1e-6;
    let channel = |pos: f64, i: usize| {
        let dim_t = 10000f64.powf((2 * (i / 2)) as f64 / half as f64);
        if i.is_multiple_of(2) {
            (pos / dim_t).sin()
        } else {
            (pos / dim_t).cos()
        }
    };
    let mut v = Vec::with_capacity(h * w * d);
    for r in 0..h {
        for c in 0..w {
            let y = (r + 1) as f64 / (h as f64 + eps) * scale;
            let x = (c + 1) as f64 / (w as f64 + eps) * scale;
            v.extend((0..half).map(|i| channel(y, i) as f32));
            v.extend((0..half).map(|i| channel(x, i) as f32));
        }
    }
    Tensor::from_vec(v, (h * w, d), device)
}

/// The RT mask over `[t waypoint tokens; target token]` for t queries: query i sees
/// waypoint tokens j ≤ i and the target token (0 = visible, −∞ = hidden).
pub fn causal_mask(t: usize, device: &Device) -> Result<Tensor> {
    let v: Vec<f32> = (0..t)
        .flat_map(|i| {
            (0..=t).map(move |j| {
                if j <= i || j == t {
                    0.0
                } else {
                    f32::NEG_INFINITY
                }
            })
        })
        .collect();
    Tensor::from_vec(v, (t, t + 1), device)
}

/// One decoder layer: target-point self-attention, cross-attention, feed-forward.
#[derive(Clone, Debug)]
struct TatLayer {
    self_attn: MultiHeadAttention,
    multihead_attn: MultiHeadAttention,
    linear1: Linear,
    linear2: Linear,
    norm1: LayerNorm,
    norm2: LayerNorm,
    norm3: LayerNorm,
    dropout: [Dropout; 4],
    act: Act,
}

/// What the self-attention's keys and values get beyond the waypoint tokens.
struct TargetToken<'a> {
    /// `U = e_t + p^u`, `[B, 1, d]`, appended to the keys.
    key: &'a Tensor,
    /// `e_t`, `[B, 1, d]`, appended to the values.
    value: &'a Tensor,
}

impl TatLayer {
    fn new(cfg: &ModelConfig, rng: &SharedRng, vb: VarBuilder) -> Result<Self> {
        let t = &cfg.decoder.tat;
        let d = t.d_model;
        Ok(Self {
            self_attn: MultiHeadAttention::new(d, t.n_head, t.dropout, rng, vb.pp("self_attn"))?,
            multihead_attn: MultiHeadAttention::new(
                d,
                t.n_head,
                t.dropout,
                rng,
                vb.pp("multihead_attn"),
            )?,
            linear1: linear_default(d, t.ff_dim, vb.pp("linear1"))?,
            linear2: linear_default(t.ff_dim, d, vb.pp("linear2"))?,
            norm1: LayerNorm::new(d, vb.pp("norm1"))?,
            norm2: LayerNorm::new(d, vb.pp("norm2"))?,
            norm3: LayerNorm::new(d, vb.pp("norm3"))?,
            dropout: std::array::from_fn(|_| Dropout::new(t.dropout, rng)),
            act: t.activation.into(),
        })
    }

    /// The self-attention's query, key and value inputs (before `M_q`, `M_k`, `M_v`):
    /// `E`, `[E; U]`, `[e_w; e_t]`.
    fn self_attention_inputs(
        xs: &Tensor,
        pos: Option<&Tensor>,
        target: Option<&TargetToken>,
    ) -> Result<(Tensor, Tensor, Tensor)> {
        let e = match pos {
            Some(p) => add_rows(xs, p)?,
            None => xs.clone(),
        };
        match target {
            Some(tt) => {
                let k = Tensor::cat(&[&e, tt.key], 1)?;
                let v = Tensor::cat(&[xs, tt.value], 1)?;
                Ok((e, k, v))
            }
            None => Ok((e.clone(), e, xs.clone())),
        }
    }

    /// Returns the updated tokens and the self-attention weights `[B, h, T, T(+1)]`.
    fn forward(
        &self,
        xs: &Tensor,
        pos: Option<&Tensor>,
        target: Option<&TargetToken>,
        memory: &Tensor,
        mask: Option<&Tensor>,
        train: bool,
    ) -> Result<(Tensor, Tensor)> {
        let (q, k, v) = Self::self_attention_inputs(xs, pos, target)?;
        let (sa, weights) = self.self_attn.forward(&q, &k, &v, mask, train)?;
        let xs = self
            .norm1
            .forward(&(xs + self.dropout[0].forward(&sa, train)?)?)?;
        let (ca, _) = self
            .multihead_attn
            .forward(&xs, memory, memory, None, train)?;
        let xs = self
            .norm2
            .forward(&(&xs + self.dropout[1].forward(&ca, train)?)?)?;
        let ff = self.act.apply(&self.linear1.forward(&xs)?)?;
        let ff = self
            .linear2
            .forward(&self.dropout[2].forward(&ff, train)?)?;
        let xs = self
            .norm3
            .forward(&(&xs + self.dropout[3].forward(&ff, train)?)?)?;
        Ok((xs, weights))
    }
}

/// The TAT decoder in one of its modes.
#[derive(Clone, Debug)]
pub struct TatDecoder {
    mode: TatMode,
    waypoints: usize,
    /// CT and TET: the learned waypoint queries e_w, `[Z, d]`.
    query_embed: Option<Tensor>,
    /// RT: embeds a known waypoint (x, y) as a token.
    waypoint_embed: Option<Linear>,
    target_embed: Linear,
    /// p^u, `[1, 1, d]` (CT and RT).
    target_pos: Option<Tensor>,
    /// p^t for Z tokens, `[Z, d]`; `None` with `query_pe` off.
    time_pe: Option<Tensor>,
    /// Added to the memory tokens, `[N, d]`; `None` for `memory_pe = none`.
    memory_pe: Option<Tensor>,
    layers: Vec<TatLayer>,
    head: Mlp,
}

impl TatDecoder {
    /// `grids` are the feature maps' sizes whose tokens make up the memory, in order
    /// (one grid, or two for concatenated image and LiDAR maps); `vb` is the model root.
    pub(crate) fn new(
        cfg: &ModelConfig,
        grids: &[(usize, usize)],
        rng: &SharedRng,
        vb: VarBuilder,
    ) -> Result<Self> {
        let t = &cfg.decoder.tat;
        let d = t.d_model;
        let z = cfg.decoder.waypoints;
        let mode = match cfg.decoder.kind {
            DecoderKind::TatCt => TatMode::Ct,
            DecoderKind::TatRt => TatMode::Rt,
            DecoderKind::Tet => TatMode::Tet,
            other => candle_core::bail!("{other:?} is not a TAT decoder"),
        };
        let dev = vb.device().clone();
        let small = Init::Randn {
            mean: 0.0,
            stdev: 0.02,
        };
        let query_embed = match mode {
            // nn.Embedding's init, N(0, 1).
            TatMode::Ct | TatMode::Tet => Some(vb.pp("query_embed").get_with_hints(
                (z, d),
                "weight",
                Init::Randn {
                    mean: 0.0,
                    stdev: 1.0,
                },
            )?),
            TatMode::Rt => None,
        };
        let waypoint_embed = match mode {
            TatMode::Rt => Some(linear_default(2, d, vb.pp("waypoint_embed"))?),
            _ => None,
        };
        let bound = 1.0 / 2f64.sqrt();
        let target_embed = linear(
            2,
            d,
            false,
            Init::Uniform {
                lo: -bound,
                up: bound,
            },
            vb.pp("target_embed"),
        )?;
        let target_pos = match mode {
            TatMode::Ct | TatMode::Rt => Some(vb.get_with_hints((1, 1, d), "target_pos", small)?),
            TatMode::Tet => None,
        };
        let time_pe = if t.query_pe {
            Some(time_encoding(z, d, &dev)?)
        } else {
            None
        };
        let n: usize = grids.iter().map(|(h, w)| h * w).sum();
        let memory_pe = match t.memory_pe {
            MemoryPe::Learnable => Some(vb.get_with_hints((n, d), "memory_pos", small)?),
            MemoryPe::None => None,
            MemoryPe::Sine2d => {
                let parts = grids
                    .iter()
                    .map(|&(h, w)| sine_encoding_2d(h, w, d, &dev))
                    .collect::<Result<Vec<_>>>()?;
                Some(Tensor::cat(&parts, 0)?)
            }
        };
        let layers = (0..t.n_layer)
            .map(|i| TatLayer::new(cfg, rng, vb.pp("decoder").pp("layers").pp(i)))
            .collect::<Result<Vec<_>>>()?;
        let head = Mlp::new(
            &[d, d, d, 2],
            t.activation.into(),
            false,
            MlpNames::Layers,
            vb.pp("head"),
        )?;
        Ok(Self {
            mode,
            waypoints: z,
            query_embed,
            waypoint_embed,
            target_embed,
            target_pos,
            time_pe,
            memory_pe,
            layers,
            head,
        })
    }

    pub fn mode(&self) -> TatMode {
        self.mode
    }

    /// Waypoints `[B, Z, 2]` from memory tokens `[B, N, d]` and target points
    /// `[B, 2]`. RT uses `teacher` (`[B, Z, 2]` ground truth) for teacher forcing when
    /// given and decodes step by step otherwise; CT and TET ignore it.
    pub fn forward(
        &self,
        memory: &Tensor,
        target: &Tensor,
        teacher: Option<&Tensor>,
        train: bool,
    ) -> Result<Tensor> {
        Ok(self
            .forward_with_attention(memory, target, teacher, train)?
            .0)
    }

    /// As [`forward`](Self::forward), also returning each layer's self-attention
    /// weights `[B, heads, Z, keys]` (keys: the Z waypoint tokens, then the target
    /// token for CT and RT), e.g. to draw them as the paper's Fig. 4. For RT decoded
    /// step by step these are the last step's (the whole prefix).
    pub fn forward_with_attention(
        &self,
        memory: &Tensor,
        target: &Tensor,
        teacher: Option<&Tensor>,
        train: bool,
    ) -> Result<(Tensor, Vec<Tensor>)> {
        let memory = match &self.memory_pe {
            Some(pe) => add_rows(memory, pe)?,
            None => memory.clone(),
        };
        // [B, 2] → [B, 1, d]
        let e_t = self.target_embed.forward(&target.unsqueeze(1)?)?;
        match self.mode {
            TatMode::Ct => {
                let xs = self.queries(memory.dim(0)?)?;
                let u = self.target_key(&e_t)?;
                let tt = TargetToken {
                    key: &u,
                    value: &e_t,
                };
                let (out, w) =
                    self.run_layers(&xs, self.time_pe.clone(), Some(&tt), &memory, None, train)?;
                Ok((self.head.forward(&out)?.cumsum(1)?, w))
            }
            TatMode::Tet => {
                let xs = self.queries(memory.dim(0)?)?;
                let pos = match &self.time_pe {
                    Some(p) => e_t.broadcast_add(p)?,
                    None => e_t.clone(),
                };
                let (out, w) = self.run_layers(&xs, Some(pos), None, &memory, None, train)?;
                Ok((self.head.forward(&out)?.cumsum(1)?, w))
            }
            TatMode::Rt => {
                let u = self.target_key(&e_t)?;
                let tt = TargetToken {
                    key: &u,
                    value: &e_t,
                };
                match teacher {
                    Some(gt) => self.rt_teacher_forced(&memory, &tt, gt, train),
                    None => self.rt_step_by_step(&memory, &tt, train),
                }
            }
        }
    }

    /// The learned queries for a batch, `[B, Z, d]`.
    fn queries(&self, b: usize) -> Result<Tensor> {
        let Some(q) = &self.query_embed else {
            candle_core::bail!("this TAT mode has no learned queries")
        };
        let (z, d) = q.dims2()?;
        q.unsqueeze(0)?.broadcast_as((b, z, d))?.contiguous()
    }

    /// U = e_t + p^u.
    fn target_key(&self, e_t: &Tensor) -> Result<Tensor> {
        match &self.target_pos {
            Some(p) => e_t.broadcast_add(p),
            None => Ok(e_t.clone()),
        }
    }

    fn run_layers(
        &self,
        xs: &Tensor,
        pos: Option<Tensor>,
        target: Option<&TargetToken>,
        memory: &Tensor,
        mask: Option<&Tensor>,
        train: bool,
    ) -> Result<(Tensor, Vec<Tensor>)> {
        let mut xs = xs.clone();
        let mut weights = Vec::with_capacity(self.layers.len());
        for layer in &self.layers {
            let (next, w) = layer.forward(&xs, pos.as_ref(), target, memory, mask, train)?;
            xs = next;
            weights.push(w);
        }
        Ok((xs, weights))
    }

    /// Tokens for known waypoints `[B, t, 2]` → `[B, t, d]`.
    fn embed_waypoints(&self, known: &Tensor) -> Result<Tensor> {
        let Some(e) = &self.waypoint_embed else {
            candle_core::bail!("only RT embeds waypoints")
        };
        e.forward(known)
    }

    fn time_pe_prefix(&self, t: usize) -> Result<Option<Tensor>> {
        self.time_pe.as_ref().map(|p| p.narrow(0, 0, t)).transpose()
    }

    fn rt_teacher_forced(
        &self,
        memory: &Tensor,
        tt: &TargetToken,
        gt: &Tensor,
        train: bool,
    ) -> Result<(Tensor, Vec<Tensor>)> {
        let b = gt.dim(0)?;
        let z = self.waypoints;
        let origin = Tensor::zeros((b, 1, 2), gt.dtype(), gt.device())?;
        let known = if z > 1 {
            Tensor::cat(&[&origin, &gt.narrow(1, 0, z - 1)?], 1)?
        } else {
            origin
        };
        let xs = self.embed_waypoints(&known)?;
        let mask = causal_mask(z, gt.device())?.to_dtype(memory.dtype())?;
        let (out, w) = self.run_layers(
            &xs,
            self.time_pe_prefix(z)?,
            Some(tt),
            memory,
            Some(&mask),
            train,
        )?;
        Ok((self.head.forward(&out)?.cumsum(1)?, w))
    }

    fn rt_step_by_step(
        &self,
        memory: &Tensor,
        tt: &TargetToken,
        train: bool,
    ) -> Result<(Tensor, Vec<Tensor>)> {
        let b = memory.dim(0)?;
        let mut known = vec![Tensor::zeros((b, 1, 2), memory.dtype(), memory.device())?];
        let mut weights = Vec::new();
        for t in 1..=self.waypoints {
            // Recomputing the prefix each step costs O(Z²) token passes, nothing at
            // Z = 4, and keeps one code path with the teacher-forced pass.
            let xs = self.embed_waypoints(&Tensor::cat(&known, 1)?)?;
            let mask = causal_mask(t, memory.device())?.to_dtype(memory.dtype())?;
            let (out, w) = self.run_layers(
                &xs,
                self.time_pe_prefix(t)?,
                Some(tt),
                memory,
                Some(&mask),
                train,
            )?;
            let offset = self.head.forward(&out.narrow(1, t - 1, 1)?)?;
            let next = (&known[t - 1] + offset)?;
            known.push(next);
            weights = w;
        }
        Ok((Tensor::cat(&known[1..], 1)?, weights))
    }

    /// Layer 0's self-attention Q, K, V (after `M_q`, `M_k`, `M_v`, before the split
    /// into heads) for target points `[B, 2]`, CT and TET only: for checking the
    /// paper's equations.
    #[cfg(test)]
    pub(crate) fn first_layer_qkv(&self, target: &Tensor) -> Result<(Tensor, Tensor, Tensor)> {
        let e_t = self.target_embed.forward(&target.unsqueeze(1)?)?;
        let xs = self.queries(target.dim(0)?)?;
        let u = self.target_key(&e_t)?;
        let (q, k, v) = match self.mode {
            TatMode::Tet => {
                let pos = match &self.time_pe {
                    Some(p) => e_t.broadcast_add(p)?,
                    None => e_t.clone(),
                };
                TatLayer::self_attention_inputs(&xs, Some(&pos), None)?
            }
            _ => {
                let tt = TargetToken {
                    key: &u,
                    value: &e_t,
                };
                TatLayer::self_attention_inputs(&xs, self.time_pe.as_ref(), Some(&tt))?
            }
        };
        self.layers[0].self_attn.project(&q, &k, &v)
    }
}

#[cfg(test)]
mod tests {
    use std::sync::{Arc, Mutex};

    use candle_core::DType;
    use candle_nn::VarMap;

    use super::*;
    use crate::numeric::SplitMix64;

    fn tiny(kind: DecoderKind, d: usize, heads: usize, z: usize) -> ModelConfig {
        let mut cfg = ModelConfig::compact().with_decoder(kind);
        cfg.decoder.waypoints = z;
        cfg.decoder.tat.d_model = d;
        cfg.decoder.tat.n_head = heads;
        cfg.decoder.tat.n_layer = 2;
        cfg.decoder.tat.ff_dim = 2 * d;
        cfg
    }

    fn build(cfg: &ModelConfig, grid: (usize, usize)) -> (TatDecoder, VarMap) {
        let varmap = VarMap::new();
        let vb = VarBuilder::from_varmap(&varmap, DType::F32, &Device::Cpu);
        let rng = Arc::new(Mutex::new(SplitMix64::new(0)));
        (TatDecoder::new(cfg, &[grid], &rng, vb).unwrap(), varmap)
    }

    fn rows(t: &Tensor) -> Vec<Vec<f32>> {
        t.squeeze(0).unwrap().to_vec2::<f32>().unwrap()
    }

    fn assert_close(a: &[Vec<f32>], b: &[Vec<f64>]) {
        assert_eq!(a.len(), b.len());
        for (ra, rb) in a.iter().zip(b) {
            for (x, y) in ra.iter().zip(rb) {
                assert!((f64::from(*x) - y).abs() < 1e-5, "{a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn time_encoding_follows_the_papers_formula() {
        let p = time_encoding(3, 4, &Device::Cpu)
            .unwrap()
            .to_vec2::<f32>()
            .unwrap();
        assert_eq!(p[0], [0.0, 1.0, 0.0, 1.0]);
        // t = 2: sin(2), cos(2 / 10000^¼), sin(2 / 10000^½), cos(2 / 10000^¾)
        let want = [2f64.sin(), 0.2f64.cos(), 0.02f64.sin(), 0.002f64.cos()];
        for (got, want) in p[2].iter().zip(want) {
            assert!((f64::from(*got) - want).abs() < 1e-6);
        }
    }

    #[test]
    fn self_attention_keys_and_values_follow_the_equations() {
        // d_model 4, Z = 2, one target point u = (1, 2).
        let cfg = tiny(DecoderKind::TatCt, 4, 1, 2);
        let (dec, mut varmap) = build(&cfg, (1, 1));
        let dev = Device::Cpu;
        let t = |v: &[f32], shape: &[usize]| Tensor::from_slice(v, shape, &dev).unwrap();
        let e_w = [1f32, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        varmap
            .set_one("query_embed.weight", t(&e_w, &[2, 4]))
            .unwrap();
        // target_embed: e_t = W_t·u with W_t = [[1,0],[0,1],[1,1],[0,0]] → (1, 2, 3, 0).
        varmap
            .set_one(
                "target_embed.weight",
                t(&[1., 0., 0., 1., 1., 1., 0., 0.], &[4, 2]),
            )
            .unwrap();
        varmap
            .set_one("target_pos", t(&[0.5, 0., 0., 0.], &[1, 1, 4]))
            .unwrap();
        // M_q = 2·I, M_k = I, M_v = I, biases 0.
        let mut w = vec![0f32; 48];
        for i in 0..4 {
            w[i * 4 + i] = 2.0;
            w[16 + i * 4 + i] = 1.0;
            w[32 + i * 4 + i] = 1.0;
        }
        varmap
            .set_one("decoder.layers.0.self_attn.in_proj_weight", t(&w, &[12, 4]))
            .unwrap();
        varmap
            .set_one(
                "decoder.layers.0.self_attn.in_proj_bias",
                t(&[0.; 12], &[12]),
            )
            .unwrap();
        let u = t(&[1.0, 2.0], &[1, 2]);
        let (q, k, v) = dec.first_layer_qkv(&u).unwrap();
        // By hand: p^0 = (0, 1, 0, 1); p^1 = (sin 1, cos 0.1, sin 0.01, cos 0.001).
        let p1 = [1f64.sin(), 0.1f64.cos(), 0.01f64.sin(), 0.001f64.cos()];
        let e = [
            vec![1.0, 1.0, 0.0, 1.0],
            vec![p1[0], p1[1], 1.0 + p1[2], p1[3]],
        ];
        let u_key = vec![1.5, 2.0, 3.0, 0.0]; // U = e_t + p^u
        assert_close(
            &rows(&q),
            &[
                e[0].iter().map(|x| 2.0 * x).collect(),
                e[1].iter().map(|x| 2.0 * x).collect(),
            ],
        );
        // K = [E; U]·M_k: the waypoint keys carry the time encoding, the target key p^u.
        assert_close(&rows(&k), &[e[0].clone(), e[1].clone(), u_key]);
        // V = [e_w; e_t]·M_v: no position encoding in the values.
        assert_close(
            &rows(&v),
            &[
                vec![1.0, 0.0, 0.0, 0.0],
                vec![0.0, 0.0, 1.0, 0.0],
                vec![1.0, 2.0, 3.0, 0.0],
            ],
        );

        // TET: no target token; e_t joins the position encoding of queries and keys.
        let cfg = tiny(DecoderKind::Tet, 4, 1, 2);
        let (dec, mut varmap) = build(&cfg, (1, 1));
        varmap
            .set_one("query_embed.weight", t(&e_w, &[2, 4]))
            .unwrap();
        varmap
            .set_one(
                "target_embed.weight",
                t(&[1., 0., 0., 1., 1., 1., 0., 0.], &[4, 2]),
            )
            .unwrap();
        varmap
            .set_one("decoder.layers.0.self_attn.in_proj_weight", t(&w, &[12, 4]))
            .unwrap();
        varmap
            .set_one(
                "decoder.layers.0.self_attn.in_proj_bias",
                t(&[0.; 12], &[12]),
            )
            .unwrap();
        let (_, k, v) = dec.first_layer_qkv(&u).unwrap();
        let plus_et = |r: &[f64]| -> Vec<f64> {
            r.iter()
                .zip([1.0, 2.0, 3.0, 0.0])
                .map(|(a, b)| a + b)
                .collect()
        };
        assert_close(&rows(&k), &[plus_et(&e[0]), plus_et(&e[1])]);
        assert_close(
            &rows(&v),
            &[vec![1.0, 0.0, 0.0, 0.0], vec![0.0, 0.0, 1.0, 0.0]],
        );
        assert!(varmap.data().lock().unwrap().get("target_pos").is_none());
    }

    #[test]
    fn attention_masks() {
        let dev = Device::Cpu;
        let z = 4;
        let memory = Tensor::randn(0f32, 1f32, (2, 6, 16), &dev).unwrap();
        let target = Tensor::new(&[[10f32, 2.0], [5.0, -3.0]], &dev).unwrap();
        let teacher = Tensor::randn(0f32, 1f32, (2, z, 2), &dev).unwrap();

        let m = causal_mask(3, &dev).unwrap().to_vec2::<f32>().unwrap();
        let inf = f32::NEG_INFINITY;
        assert_eq!(
            m,
            [
                [0.0, inf, inf, 0.0],
                [0.0, 0.0, inf, 0.0],
                [0.0, 0.0, 0.0, 0.0]
            ]
        );

        for kind in [DecoderKind::TatRt, DecoderKind::TatCt, DecoderKind::Tet] {
            let (dec, _) = build(&tiny(kind, 16, 2, z), (2, 3));
            let (_, weights) = dec
                .forward_with_attention(&memory, &target, Some(&teacher), false)
                .unwrap();
            assert_eq!(weights.len(), 2);
            for w in weights {
                let keys = if kind == DecoderKind::Tet { z } else { z + 1 };
                // [B, heads, Z queries, keys]; TET has no target token.
                assert_eq!(w.dims(), [2, 2, z, keys], "{kind:?}");
                let w = w.reshape((4, z, keys)).unwrap().to_vec3::<f32>().unwrap();
                for per_head in &w {
                    for (i, row) in per_head.iter().enumerate() {
                        let sum: f32 = row.iter().sum();
                        assert!((sum - 1.0).abs() < 1e-5);
                        for (j, &p) in row.iter().enumerate() {
                            let is_target = kind != DecoderKind::Tet && j == z;
                            let hidden = kind == DecoderKind::TatRt && j > i && !is_target;
                            if hidden {
                                assert_eq!(p, 0.0, "{kind:?}: query {i} sees future token {j}");
                            } else {
                                assert!(p > 0.0, "{kind:?}: query {i} cannot see key {j}");
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn rt_step_by_step_equals_teacher_forcing_on_its_own_predictions() {
        let dev = Device::Cpu;
        let (dec, _) = build(&tiny(DecoderKind::TatRt, 16, 2, 4), (2, 2));
        let memory = Tensor::randn(0f32, 1f32, (3, 4, 16), &dev).unwrap();
        let target = Tensor::randn(0f32, 5f32, (3, 2), &dev).unwrap();
        let stepwise = dec.forward(&memory, &target, None, false).unwrap();
        assert_eq!(stepwise.dims(), [3, 4, 2]);
        let forced = dec
            .forward(&memory, &target, Some(&stepwise), false)
            .unwrap();
        let diff = (stepwise - forced)
            .unwrap()
            .abs()
            .unwrap()
            .max_all()
            .unwrap();
        assert!(diff.to_scalar::<f32>().unwrap() < 1e-5);
    }

    #[test]
    fn sine_2d_encodes_rows_then_columns() {
        let pe = sine_encoding_2d(2, 3, 8, &Device::Cpu)
            .unwrap()
            .to_vec2::<f32>()
            .unwrap();
        assert_eq!(pe.len(), 6);
        // Tokens in one row share the row half; tokens in one column the column half.
        assert_eq!(pe[0][..4], pe[2][..4]);
        assert_eq!(pe[1][4..], pe[4][4..]);
        assert_ne!(pe[0][4..], pe[1][4..]);
        let y = std::f64::consts::TAU / (2.0 + 1e-6); // row 0: (0 + 1) / 2 · 2π
        assert!((f64::from(pe[0][0]) - y.sin()).abs() < 1e-6);
        assert!((f64::from(pe[0][1]) - y.cos()).abs() < 1e-6);
    }
}
