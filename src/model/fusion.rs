//! Transfuser's multi-scale fusion (Prakash, Chitta, Geiger 2021,
//! <https://arxiv.org/abs/2104.09224>; cvpr2021 `transfuser/model.py`): an image
//! ResNet and a LiDAR ResNet run side by side, and after each of their four stages a
//! GPT (minGPT-style transformer) mixes the two: each map is average-pooled to a grid
//! of anchors (8×8 in the paper), the 2 × anchors tokens (image first, then LiDAR,
//! each row-major) get a learnable position embedding and go through the
//! transformer, and its output is upsampled back to each map's size and added to it.
//!
//! As TAT prescribes, there is no velocity embedding (Transfuser adds
//! `vel_emb(speed)` to every token; TAT removes it against the inertia problem).
//! The upsampling is nearest-neighbour where Transfuser interpolates bilinearly:
//! candle has no backward for bilinear upsampling. Parameter names follow Transfuser:
//! `encoder.image_encoder.features.*`, `encoder.lidar_encoder._model.*`,
//! `encoder.transformer{1..4}.{pos_emb, blocks.N.{ln1, ln2, attn.{key, query, value,
//! proj}, mlp.{0, 2}}, ln_f}`.

use candle_core::{Module, Result, Tensor};
use candle_nn::{Init, VarBuilder};

use super::config::ModelConfig;
use super::layers::{attend, linear_gpt, Dropout, LayerNorm, Linear, SharedRng};
use super::resnet::ResNet;

/// Transfuser's `SelfAttention`: separate key, query, value projections and `proj`.
#[derive(Clone, Debug)]
struct SelfAttention {
    key: Linear,
    query: Linear,
    value: Linear,
    proj: Linear,
    n_head: usize,
    attn_drop: Dropout,
    resid_drop: Dropout,
}

impl SelfAttention {
    fn forward(&self, xs: &Tensor, train: bool) -> Result<Tensor> {
        let k = self.key.forward(xs)?;
        let q = self.query.forward(xs)?;
        let v = self.value.forward(xs)?;
        let (ys, _) = attend(&q, &k, &v, self.n_head, None, &self.attn_drop, train)?;
        self.resid_drop.forward(&self.proj.forward(&ys)?, train)
    }
}

/// Transfuser's `Block`: pre-norm attention and MLP (ReLU), each with a residual.
#[derive(Clone, Debug)]
struct Block {
    ln1: LayerNorm,
    ln2: LayerNorm,
    attn: SelfAttention,
    mlp_fc: Linear,
    mlp_proj: Linear,
    mlp_drop: Dropout,
}

impl Block {
    fn forward(&self, xs: &Tensor, train: bool) -> Result<Tensor> {
        let xs = (xs + self.attn.forward(&self.ln1.forward(xs)?, train)?)?;
        let h = self.mlp_fc.forward(&self.ln2.forward(&xs)?)?.relu()?;
        let h = self.mlp_drop.forward(&self.mlp_proj.forward(&h)?, train)?;
        xs + h
    }
}

/// One fusion transformer (`GPT` in Transfuser), as wide as its stage.
#[derive(Clone, Debug)]
pub(crate) struct Gpt {
    pos_emb: Tensor,
    drop: Dropout,
    blocks: Vec<Block>,
    ln_f: LayerNorm,
    anchors: (usize, usize),
}

impl Gpt {
    pub(crate) fn new(
        n_embd: usize,
        cfg: &ModelConfig,
        rng: &SharedRng,
        vb: VarBuilder,
    ) -> Result<Self> {
        let g = &cfg.backbone.gpt;
        let tokens = 2 * g.vert_anchors * g.horz_anchors;
        let pos_emb = vb.get_with_hints((1, tokens, n_embd), "pos_emb", Init::Const(0.0))?;
        let blocks = (0..g.n_layer)
            .map(|i| {
                let vb = vb.pp("blocks").pp(i);
                let a = vb.pp("attn");
                Ok(Block {
                    ln1: LayerNorm::new(n_embd, vb.pp("ln1"))?,
                    ln2: LayerNorm::new(n_embd, vb.pp("ln2"))?,
                    attn: SelfAttention {
                        key: linear_gpt(n_embd, n_embd, a.pp("key"))?,
                        query: linear_gpt(n_embd, n_embd, a.pp("query"))?,
                        value: linear_gpt(n_embd, n_embd, a.pp("value"))?,
                        proj: linear_gpt(n_embd, n_embd, a.pp("proj"))?,
                        n_head: g.n_head,
                        attn_drop: Dropout::new(g.attn_pdrop, rng),
                        resid_drop: Dropout::new(g.resid_pdrop, rng),
                    },
                    mlp_fc: linear_gpt(n_embd, g.block_exp * n_embd, vb.pp("mlp").pp(0))?,
                    mlp_proj: linear_gpt(g.block_exp * n_embd, n_embd, vb.pp("mlp").pp(2))?,
                    mlp_drop: Dropout::new(g.resid_pdrop, rng),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            pos_emb,
            drop: Dropout::new(g.embd_pdrop, rng),
            blocks,
            ln_f: LayerNorm::new(n_embd, vb.pp("ln_f"))?,
            anchors: (g.vert_anchors, g.horz_anchors),
        })
    }

    /// Fuses two stage maps `[B, C, h, w]` (each divisible into the anchors) and
    /// returns them with the transformer's output added.
    pub(crate) fn fuse(
        &self,
        image: &Tensor,
        lidar: &Tensor,
        train: bool,
    ) -> Result<(Tensor, Tensor)> {
        let (b, c, _, _) = image.dims4()?;
        let (ah, aw) = self.anchors;
        let tokens = |map: &Tensor| -> Result<Tensor> {
            // [B, C, ah, aw] → [B, ah·aw, C], row-major over the grid (Transfuser's
            // permute(0, 1, 3, 4, 2)).
            pool_to(map, ah, aw)?.flatten_from(2)?.transpose(1, 2)
        };
        let xs = Tensor::cat(&[tokens(image)?, tokens(lidar)?], 1)?;
        let xs = self
            .drop
            .forward(&super::kernels::add_rows(&xs, &self.pos_emb)?, train)?;
        let xs = self
            .blocks
            .iter()
            .try_fold(xs, |xs, block| block.forward(&xs, train))?;
        let xs = self.ln_f.forward(&xs)?;
        let n = ah * aw;
        let back = |i: usize, map: &Tensor| -> Result<Tensor> {
            let (_, _, h, w) = map.dims4()?;
            let grid = xs
                .narrow(1, i * n, n)?
                .transpose(1, 2)?
                .reshape((b, c, ah, aw))?;
            if (h, w) == (ah, aw) {
                return map + grid;
            }
            super::kernels::add_upsampled(map, &grid)
        };
        Ok((back(0, image)?, back(1, lidar)?))
    }
}

/// `AdaptiveAvgPool2d((ah, aw))` for maps whose sides are multiples of the grid.
fn pool_to(map: &Tensor, ah: usize, aw: usize) -> Result<Tensor> {
    let (_, _, h, w) = map.dims4()?;
    if h % ah != 0 || w % aw != 0 {
        candle_core::bail!("a {h}×{w} map does not divide into {ah}×{aw} anchors")
    }
    if (h, w) == (ah, aw) {
        return Ok(map.clone());
    }
    super::kernels::block_mean(map, ah, aw)
}

/// Nearest-neighbour upsampling by integer factors, from broadcasts (whose backward
/// candle has for any factors, unlike `upsample_nearest2d`'s).
#[cfg(test)]
pub(crate) fn upsample_nearest(xs: &Tensor, fh: usize, fw: usize) -> Result<Tensor> {
    if (fh, fw) == (1, 1) {
        return Ok(xs.clone());
    }
    let (b, c, h, w) = xs.dims4()?;
    xs.reshape((b, c, h, 1, w, 1))?
        .broadcast_as((b, c, h, fh, w, fw))?
        .reshape((b, c, h * fh, w * fw))
}

/// The Transfuser backbone: image and LiDAR trunks with a GPT after each stage.
#[derive(Clone, Debug)]
pub(crate) struct TransfuserBackbone {
    image: ResNet,
    lidar: ResNet,
    transformers: [Gpt; 4],
}

impl TransfuserBackbone {
    /// `vb` is the model root; parameters go under `encoder.`.
    pub(crate) fn new(cfg: &ModelConfig, rng: &SharedRng, vb: VarBuilder) -> Result<Self> {
        let vb = vb.pp("encoder");
        let b = &cfg.backbone;
        let image = ResNet::new(
            b.image_depth,
            3,
            b.base_width,
            vb.pp("image_encoder").pp("features"),
        )?;
        let lidar = ResNet::new(
            b.lidar_depth,
            cfg.lidar.channels,
            b.base_width,
            vb.pp("lidar_encoder").pp("_model"),
        )?;
        let [c1, c2, c3, c4] = cfg.stage_channels();
        let gpt = |i: usize, c: usize| Gpt::new(c, cfg, rng, vb.pp(format!("transformer{i}")));
        Ok(Self {
            image,
            lidar,
            transformers: [gpt(1, c1)?, gpt(2, c2)?, gpt(3, c3)?, gpt(4, c4)?],
        })
    }

    /// Fold both trunks' batch norms into their convolutions (inference only).
    pub(crate) fn fold_batch_norms(&mut self) -> Result<()> {
        self.image.fold_batch_norms()?;
        self.lidar.fold_batch_norms()
    }

    /// Final image and LiDAR maps `[B, 8w, H/32, W/32]` from a normalised image and
    /// a BEV.
    pub(crate) fn forward(
        &self,
        image: &Tensor,
        lidar: &Tensor,
        train: bool,
    ) -> Result<(Tensor, Tensor)> {
        let mut im = self.image.stem(image, train)?;
        let mut li = self.lidar.stem(lidar, train)?;
        for (i, gpt) in self.transformers.iter().enumerate() {
            im = self.image.stage(i, &im, train)?;
            li = self.lidar.stage(i, &li, train)?;
            (im, li) = gpt.fuse(&im, &li, train)?;
        }
        Ok((im, li))
    }
}

#[cfg(test)]
mod tests {
    use candle_core::{Device, Var};

    use super::*;

    #[test]
    fn nearest_upsampling_repeats_and_sums_gradients() {
        let dev = Device::Cpu;
        let x =
            Var::from_tensor(&Tensor::new(&[[[[1f32, 2.0], [3.0, 4.0]]]], &dev).unwrap()).unwrap();
        let y = upsample_nearest(x.as_tensor(), 2, 3).unwrap();
        assert_eq!(y.dims(), [1, 1, 4, 6]);
        let rows = y
            .squeeze(0)
            .unwrap()
            .squeeze(0)
            .unwrap()
            .to_vec2::<f32>()
            .unwrap();
        assert_eq!(rows[0], [1.0, 1.0, 1.0, 2.0, 2.0, 2.0]);
        assert_eq!(rows[3], [3.0, 3.0, 3.0, 4.0, 4.0, 4.0]);
        let g = y.sum_all().unwrap().backward().unwrap();
        let gx = g
            .get(x.as_tensor())
            .unwrap()
            .flatten_all()
            .unwrap()
            .to_vec1::<f32>()
            .unwrap();
        assert_eq!(gx, [6.0; 4]);
    }

    #[test]
    fn pooling_to_anchors_averages_blocks() {
        let dev = Device::Cpu;
        let x = Tensor::arange(0f32, 16.0, &dev)
            .unwrap()
            .reshape((1, 1, 4, 4))
            .unwrap();
        let p = pool_to(&x, 2, 2)
            .unwrap()
            .flatten_all()
            .unwrap()
            .to_vec1::<f32>()
            .unwrap();
        assert_eq!(p, [2.5, 4.5, 10.5, 12.5]);
        assert!(pool_to(&x, 3, 3).is_err());
        assert_eq!(pool_to(&x, 4, 4).unwrap().dims(), [1, 1, 4, 4]);
    }
}
