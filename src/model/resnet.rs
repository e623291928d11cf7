//! ResNet18/34 trunks (He et al. 2016, <https://arxiv.org/abs/1512.03385>) for any
//! input channel count, giving the output of every stage, with no final pool or fc.
//!
//! Parameter names are torchvision's (`conv1`, `bn1`, `layer1.0.conv1`, …,
//! `layer2.0.downsample.0` / `.1`), so a torchvision state dict, minus `fc.*`,
//! loads by name; so is the initialisation (Kaiming-normal, fan-out, for convolutions;
//! batch norms at weight 1, bias 0). candle's own `resnet.rs` pools, and hard-codes
//! three input channels, which the 2-channel LiDAR trunk cannot use.
//!
//! Maps are `[B, C, H, W]`. The stem (7×7 conv, stride 2; 3×3 max-pool, stride 2)
//! divides the resolution by 4, stages 2–4 by 2 more each: a 256×256 input gives
//! stage maps of 64², 32², 16², 8² with `w, 2w, 4w, 8w` channels (`w` = base width,
//! 64 in torchvision).

use candle_core::{Result, Tensor, Var};
use candle_nn::{Init, VarBuilder};

use super::kernels;
use super::layers::NORM_EPS;

/// torchvision's convolution init: `kaiming_normal_(mode="fan_out", nonlinearity="relu")`.
const CONV_INIT: Init = Init::Kaiming {
    dist: candle_nn::init::NormalOrUniform::Normal,
    fan: candle_nn::init::FanInOut::FanOut,
    non_linearity: candle_nn::init::NonLinearity::ReLU,
};

/// A bias-free convolution (`nn.Conv2d(..., bias=False)`: `weight`), run by our
/// im2col + GEMM kernel ([`kernels::conv2d`]; candle's own convolution gradients
/// were most of a training step).
#[derive(Clone, Debug)]
struct Conv {
    weight: Tensor,
    stride: usize,
    padding: usize,
}

impl Conv {
    fn forward(&self, xs: &Tensor) -> Result<Tensor> {
        kernels::conv2d(xs, &self.weight, self.padding, self.stride)
    }
}

fn conv(
    c_in: usize,
    c_out: usize,
    kernel: usize,
    stride: usize,
    padding: usize,
    vb: VarBuilder,
) -> Result<Conv> {
    let weight = vb.get_with_hints((c_out, c_in, kernel, kernel), "weight", CONV_INIT)?;
    Ok(Conv {
        weight,
        stride,
        padding,
    })
}

/// `nn.BatchNorm2d` (`weight`, `bias`, `running_mean`, `running_var`; momentum 0.1,
/// the running variance unbiased as PyTorch's and candle's), training mode by our
/// one-pass kernel with the following ReLU fused where there is one.
#[derive(Clone, Debug)]
struct BatchNorm {
    weight: Tensor,
    bias: Tensor,
    // Variables of the store, so they are saved and loaded with the weights.
    running_mean: Var,
    running_var: Var,
}

const BN_MOMENTUM: f64 = 0.1;

impl BatchNorm {
    fn forward(&self, xs: &Tensor, train: bool, relu: bool) -> Result<Tensor> {
        if !train {
            // y = x·γ/√(var + ε) + (β − mean·γ/√(var + ε)), per channel.
            let (scale, shift) = self.scale_shift()?;
            let c = scale.dim(0)?;
            let ys = xs
                .broadcast_mul(&scale.reshape((1, c, 1, 1))?)?
                .broadcast_add(&shift.reshape((1, c, 1, 1))?)?;
            return if relu { ys.relu() } else { Ok(ys) };
        }
        if !kernels::enabled() {
            // candle's own batch norm, as before our kernels (it updates the shared
            // running statistics itself).
            let bn = candle_nn::BatchNorm::new(
                self.weight.dim(0)?,
                self.running_mean.as_tensor().clone(),
                self.running_var.as_tensor().clone(),
                self.weight.clone(),
                self.bias.clone(),
                NORM_EPS,
            )?;
            let ys = candle_core::ModuleT::forward_t(&bn, xs, true)?;
            return if relu { ys.relu() } else { Ok(ys) };
        }
        let (ys, stats) = kernels::batch_norm_train(xs, &self.weight, &self.bias, NORM_EPS, relu)?;
        let m = (xs.elem_count() / xs.dim(1)?) as f64;
        let dev = xs.device();
        let mean = Tensor::new(stats.mean.as_slice(), dev)?;
        let var = Tensor::new(stats.var.as_slice(), dev)?;
        self.running_mean.set(
            &((self.running_mean.as_tensor() * (1.0 - BN_MOMENTUM))? + (mean * BN_MOMENTUM)?)?,
        )?;
        let unbiased = BN_MOMENTUM * m / (m - 1.0).max(1.0);
        self.running_var
            .set(&((self.running_var.as_tensor() * (1.0 - BN_MOMENTUM))? + (var * unbiased)?)?)?;
        Ok(ys)
    }
}

impl BatchNorm {
    /// Eval mode's per-channel scale `γ/√(var + ε)` and shift `β − mean·scale`.
    fn scale_shift(&self) -> Result<(Tensor, Tensor)> {
        let scale = (&self.weight / (self.running_var.as_tensor() + NORM_EPS)?.sqrt()?)?;
        let shift = (&self.bias - (self.running_mean.as_tensor() * &scale)?)?;
        Ok((scale, shift))
    }
}

fn batch_norm(c: usize, vb: VarBuilder) -> Result<BatchNorm> {
    let running_mean = vb.get_with_hints(c, "running_mean", Init::Const(0.0))?;
    let running_var = vb.get_with_hints(c, "running_var", Init::Const(1.0))?;
    Ok(BatchNorm {
        weight: vb.get_with_hints(c, "weight", Init::Const(1.0))?,
        bias: vb.get_with_hints(c, "bias", Init::Const(0.0))?,
        running_mean: Var::from_tensor(&running_mean)?,
        running_var: Var::from_tensor(&running_var)?,
    })
}

/// A convolution and the batch norm after it. For inference the batch norm can be
/// folded into the convolution ([`ConvBn::fold`]): `W' = W·scale` per output channel
/// and a bias `shift`, run as one op with the ReLU fused — the eval-mode batch norm's
/// three passes over each feature map (scale, shift, ReLU) go away.
#[derive(Clone, Debug)]
struct ConvBn {
    conv: Conv,
    bn: BatchNorm,
    /// The folded kernel and bias, once [`fold`](Self::fold) was called.
    folded: Option<(Tensor, Tensor)>,
}

impl ConvBn {
    fn new(conv: Conv, bn: BatchNorm) -> Self {
        ConvBn {
            conv,
            bn,
            folded: None,
        }
    }

    fn forward(&self, xs: &Tensor, train: bool, relu: bool) -> Result<Tensor> {
        match &self.folded {
            Some((w, b)) if !train => {
                kernels::conv2d_bias_act(xs, w, b, self.conv.padding, self.conv.stride, relu)
            }
            _ => self.bn.forward(&self.conv.forward(xs)?, train, relu),
        }
    }

    /// Fold the batch norm's current statistics into the convolution for eval-mode
    /// forwards. Training afterwards would leave the folded copy stale: fold only a
    /// model that is done training.
    fn fold(&mut self) -> Result<()> {
        let (scale, shift) = self.bn.scale_shift()?;
        let c = scale.dim(0)?;
        let w = self
            .conv
            .weight
            .broadcast_mul(&scale.reshape((c, 1, 1, 1))?)?
            .contiguous()?;
        self.folded = Some((w, shift.contiguous()?));
        Ok(())
    }
}

/// torchvision's `BasicBlock`: two 3×3 convolutions with a shortcut.
#[derive(Clone, Debug)]
struct BasicBlock {
    conv1: ConvBn,
    conv2: ConvBn,
    downsample: Option<ConvBn>,
}

impl BasicBlock {
    fn new(c_in: usize, c_out: usize, stride: usize, vb: VarBuilder) -> Result<Self> {
        let downsample = if stride != 1 || c_in != c_out {
            let vb = vb.pp("downsample");
            Some(ConvBn::new(
                conv(c_in, c_out, 1, stride, 0, vb.pp(0))?,
                batch_norm(c_out, vb.pp(1))?,
            ))
        } else {
            None
        };
        Ok(Self {
            conv1: ConvBn::new(
                conv(c_in, c_out, 3, stride, 1, vb.pp("conv1"))?,
                batch_norm(c_out, vb.pp("bn1"))?,
            ),
            conv2: ConvBn::new(
                conv(c_out, c_out, 3, 1, 1, vb.pp("conv2"))?,
                batch_norm(c_out, vb.pp("bn2"))?,
            ),
            downsample,
        })
    }

    fn forward_t(&self, xs: &Tensor, train: bool) -> Result<Tensor> {
        let ys = self.conv1.forward(xs, train, true)?;
        let ys = self.conv2.forward(&ys, train, false)?;
        let shortcut = match &self.downsample {
            Some(d) => d.forward(xs, train, false)?,
            None => xs.clone(),
        };
        kernels::add_relu(&ys, &shortcut)
    }

    fn fold(&mut self) -> Result<()> {
        self.conv1.fold()?;
        self.conv2.fold()?;
        if let Some(d) = &mut self.downsample {
            d.fold()?;
        }
        Ok(())
    }
}

/// Blocks per stage of the BasicBlock ResNets.
pub(crate) fn blocks_per_stage(depth: usize) -> Option<[usize; 4]> {
    match depth {
        18 => Some([2, 2, 2, 2]),
        34 => Some([3, 4, 6, 3]),
        _ => None,
    }
}

/// A ResNet18/34 trunk: stem plus four stages, each callable on its own so that a
/// caller (the Transfuser backbone) can act between stages.
#[derive(Clone, Debug)]
pub struct ResNet {
    stem: ConvBn,
    layers: [Vec<BasicBlock>; 4],
}

impl ResNet {
    /// A trunk of `depth` 18 or 34 with `in_channels` input channels and stage
    /// widths `base_width · (1, 2, 4, 8)`.
    pub fn new(
        depth: usize,
        in_channels: usize,
        base_width: usize,
        vb: VarBuilder,
    ) -> Result<Self> {
        let Some(blocks) = blocks_per_stage(depth) else {
            candle_core::bail!("ResNet depth {depth} is not 18 or 34")
        };
        let mut c_in = base_width;
        let mut stage = |i: usize| -> Result<Vec<BasicBlock>> {
            let c_out = base_width << i;
            let vb = vb.pp(format!("layer{}", i + 1));
            let blocks = (0..blocks[i])
                .map(|j| {
                    let stride = if i > 0 && j == 0 { 2 } else { 1 };
                    BasicBlock::new(if j == 0 { c_in } else { c_out }, c_out, stride, vb.pp(j))
                })
                .collect::<Result<Vec<_>>>()?;
            c_in = c_out;
            Ok(blocks)
        };
        let layers = [stage(0)?, stage(1)?, stage(2)?, stage(3)?];
        Ok(Self {
            stem: ConvBn::new(
                conv(in_channels, base_width, 7, 2, 3, vb.pp("conv1"))?,
                batch_norm(base_width, vb.pp("bn1"))?,
            ),
            layers,
        })
    }

    /// Fold every batch norm into its convolution for inference (see `ConvBn`):
    /// eval-mode forwards then give the same maps up to float rounding.
    pub fn fold_batch_norms(&mut self) -> Result<()> {
        self.stem.fold()?;
        for block in self.layers.iter_mut().flatten() {
            block.fold()?;
        }
        Ok(())
    }

    /// conv1, bn1, ReLU, 3×3/2 max-pool: `[B, c_in, H, W]` → `[B, w, H/4, W/4]`.
    pub fn stem(&self, xs: &Tensor, train: bool) -> Result<Tensor> {
        let xs = self.stem.forward(xs, train, true)?;
        kernels::max_pool_3x3_s2_p1_nonneg(&xs)
    }

    /// Stage `i` (0-based: torchvision's `layer{i+1}`).
    pub fn stage(&self, i: usize, xs: &Tensor, train: bool) -> Result<Tensor> {
        let Some(blocks) = self.layers.get(i) else {
            candle_core::bail!("ResNet has 4 stages, asked for stage {i}")
        };
        blocks
            .iter()
            .try_fold(xs.clone(), |xs, block| block.forward_t(&xs, train))
    }

    /// The four stages' outputs.
    pub fn forward_stages(&self, xs: &Tensor, train: bool) -> Result<[Tensor; 4]> {
        let s0 = self.stage(0, &self.stem(xs, train)?, train)?;
        let s1 = self.stage(1, &s0, train)?;
        let s2 = self.stage(2, &s1, train)?;
        let s3 = self.stage(3, &s2, train)?;
        Ok([s0, s1, s2, s3])
    }
}

#[cfg(test)]
mod tests {
    use candle_core::{DType, Device, Var};
    use candle_nn::VarMap;

    use super::*;

    #[test]
    fn max_pool_matches_candle_and_torch_sizes() {
        let dev = Device::Cpu;
        for (h, w) in [(8, 8), (7, 9), (5, 6)] {
            let xs = Tensor::rand(0f32, 1f32, (2, 3, h, w), &dev).unwrap();
            let ours = kernels::max_pool_3x3_s2_p1_nonneg(&xs).unwrap();
            // Reference: pad with zeros (exact for ≥ 0 input), then candle's unpadded pool.
            let padded = xs
                .pad_with_zeros(2, 1, 1)
                .unwrap()
                .pad_with_zeros(3, 1, 1)
                .unwrap();
            let reference = padded.max_pool2d_with_stride(3, 2).unwrap();
            assert_eq!(ours.dims(), reference.dims(), "{h}×{w}");
            assert_eq!(ours.dims()[2..], [(h - 1) / 2 + 1, (w - 1) / 2 + 1]);
            let diff = (ours - reference)
                .unwrap()
                .abs()
                .unwrap()
                .max_all()
                .unwrap();
            assert_eq!(diff.to_scalar::<f32>().unwrap(), 0.0);
        }
        // And it can be trained through.
        let x = Var::rand(0f32, 1f32, (1, 1, 6, 6), &dev).unwrap();
        let y = kernels::max_pool_3x3_s2_p1_nonneg(x.as_tensor()).unwrap();
        let g = y.sum_all().unwrap().backward().unwrap();
        let gx = g.get(x.as_tensor()).unwrap().sum_all().unwrap();
        assert!(gx.to_scalar::<f32>().unwrap() >= 9.0);
    }

    #[test]
    fn trunks_have_torchvision_names_and_stage_shapes() {
        let dev = Device::Cpu;
        for (depth, params) in [(18usize, 11_176_512usize), (34, 21_284_672)] {
            let varmap = VarMap::new();
            let vb = VarBuilder::from_varmap(&varmap, DType::F32, &dev);
            // Full width at first, only to count parameters against torchvision
            // (resnet18: 11,689,512 − fc 513,000; resnet34: 21,797,672 − 513,000).
            ResNet::new(depth, 3, 64, vb).unwrap();
            let data = varmap.data().lock().unwrap();
            let count: usize = data
                .iter()
                .filter(|(k, _)| !k.ends_with("running_mean") && !k.ends_with("running_var"))
                .map(|(_, v)| v.elem_count())
                .sum();
            assert_eq!(count, params, "resnet{depth}");
            for key in [
                "conv1.weight",
                "bn1.running_var",
                "layer1.0.conv1.weight",
                "layer2.0.downsample.0.weight",
                "layer2.0.downsample.1.bias",
                "layer4.1.bn2.weight",
            ] {
                assert!(data.contains_key(key), "resnet{depth} lacks {key}");
            }
            assert!(!data.contains_key("layer1.0.downsample.0.weight"));
        }
        let varmap = VarMap::new();
        let vb = VarBuilder::from_varmap(&varmap, DType::F32, &dev);
        let net = ResNet::new(18, 2, 4, vb).unwrap();
        let xs = Tensor::rand(0f32, 1f32, (2, 2, 64, 96), &dev).unwrap();
        for train in [true, false] {
            let stages = net.forward_stages(&xs, train).unwrap();
            let dims: Vec<_> = stages.iter().map(|s| s.dims().to_vec()).collect();
            assert_eq!(
                dims,
                [[2, 4, 16, 24], [2, 8, 8, 12], [2, 16, 4, 6], [2, 32, 2, 3]]
            );
        }
        assert!(ResNet::new(50, 3, 4, VarBuilder::zeros(DType::F32, &dev)).is_err());
    }
}
