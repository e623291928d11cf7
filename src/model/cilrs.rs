//! CILRS (Codevilla et al. 2019, <https://arxiv.org/abs/1904.08980>; Transfuser's
//! cvpr2021 `cilrs/model.py`; leaderboard-transfuser.md 2.8): conditional imitation
//! with a ResNet image encoder (global-average-pooled to `8w` channels, 512 at
//! torchvision width), the measured speed embedded by an MLP (1 → hidden → 8w) and
//! added to the feature, one control branch per navigation command (8w → hidden →
//! hidden → 3, sigmoid), and a speed-prediction head (8w → hidden → hidden → 1).
//!
//! Outputs: steer = 2·s₀ − 1 ∈ [−1, 1] (**CARLA's sign**, positive = right, as the
//! data it imitates; the control module's own convention is positive = left),
//! throttle = s₁ · max_throttle, brake = s₂ ∈ [0, 1]; predicted speed in m/s.
//! Commands are CARLA's RoadOption values 1..=6 (branch = command − 1).
//!
//! One deliberate difference: Transfuser's code adds the speed embedding to the
//! feature *in place*, so its speed head sees the measured speed too; here the speed
//! head reads the image feature alone, as the CILRS paper intends (predicting speed
//! from the image is what counters the inertia problem).
//!
//! Names as Transfuser's: `encoder.features.*` (torchvision ResNet),
//! `controller.vel_in.{0, 2}`, `controller.vel_out.{0, 2, 4}`,
//! `controller.branches.N.{0, 2, 4}`.

use candle_core::{Module, Result, Tensor, D};
use candle_nn::VarBuilder;

use super::config::ModelConfig;
use super::layers::{Act, Mlp, MlpNames};
use super::resnet::ResNet;

/// CILRS's controls for a batch, each `[B]`.
#[derive(Clone, Debug)]
pub struct Controls {
    /// [−1, 1], positive = right (CARLA's convention).
    pub steer: Tensor,
    /// [0, max_throttle].
    pub throttle: Tensor,
    /// [0, 1].
    pub brake: Tensor,
    /// Predicted current speed, m/s.
    pub speed: Tensor,
}

/// The CILRS network.
#[derive(Clone, Debug)]
pub struct Cilrs {
    encoder: ResNet,
    vel_in: Mlp,
    vel_out: Mlp,
    branches: Vec<Mlp>,
    max_throttle: f64,
}

impl Cilrs {
    /// Fold the encoder's batch norms into its convolutions (inference only).
    pub(crate) fn fold_batch_norms(&mut self) -> Result<()> {
        self.encoder.fold_batch_norms()
    }

    /// `vb` is the model root.
    pub(crate) fn new(cfg: &ModelConfig, vb: VarBuilder) -> Result<Self> {
        let c = &cfg.decoder.cilrs;
        let f = cfg.feature_channels();
        let h = c.hidden;
        let ctl = vb.pp("controller");
        let branches = (0..c.branches)
            .map(|i| {
                Mlp::new(
                    &[f, h, h, 3],
                    Act::Relu,
                    false,
                    MlpNames::Sequential,
                    ctl.pp("branches").pp(i),
                )
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            encoder: ResNet::new(
                c.image_depth,
                3,
                cfg.backbone.base_width,
                vb.pp("encoder").pp("features"),
            )?,
            vel_in: Mlp::new(
                &[1, h, f],
                Act::Relu,
                false,
                MlpNames::Sequential,
                ctl.pp("vel_in"),
            )?,
            vel_out: Mlp::new(
                &[f, h, h, 1],
                Act::Relu,
                false,
                MlpNames::Sequential,
                ctl.pp("vel_out"),
            )?,
            branches,
            max_throttle: f64::from(c.max_throttle),
        })
    }

    /// Controls from a normalised image `[B, 3, H, W]`, speeds `[B]` (m/s) and the
    /// 0-based branch of each sample (command − 1, checked by the caller).
    pub(crate) fn forward(
        &self,
        image: &Tensor,
        speed: &Tensor,
        branch: &[usize],
        train: bool,
    ) -> Result<Controls> {
        let [.., map] = self.encoder.forward_stages(image, train)?;
        let feature = map.mean(D::Minus1)?.mean(D::Minus1)?; // [B, C]
        let encoding = (&feature + self.vel_in.forward(&speed.unsqueeze(1)?)?)?;
        let nb = self.branches.len();
        let all = self
            .branches
            .iter()
            .map(|b| b.forward(&encoding))
            .collect::<Result<Vec<_>>>()?;
        let all = Tensor::stack(&all, 1)?; // [B, branches, 3]
        let one_hot: Vec<f32> = branch
            .iter()
            .flat_map(|&k| (0..nb).map(move |i| if i == k { 1.0 } else { 0.0 }))
            .collect();
        let one_hot = Tensor::from_vec(one_hot, (branch.len(), nb, 1), image.device())?
            .to_dtype(all.dtype())?;
        let s = candle_nn::ops::sigmoid(&all.broadcast_mul(&one_hot)?.sum(1)?)?; // [B, 3]
        let col = |i: usize| s.narrow(1, i, 1)?.squeeze(1);
        Ok(Controls {
            steer: col(0)?.affine(2.0, -1.0)?,
            throttle: (col(1)? * self.max_throttle)?,
            brake: col(2)?,
            speed: self.vel_out.forward(&feature)?.squeeze(1)?,
        })
    }
}
