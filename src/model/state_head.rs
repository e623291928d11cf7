//! The driving-state heads (past the paper; [`HeadsConfig`]): one MLP on the pooled
//! feature map concatenated with the target point (ego frame, metres) whose outputs
//! are the logits of the target-speed classes and of the light state (clear, stop).
//! TransFuser++ ("Hidden Biases of End-to-End Driving Models") found that the speed
//! is better classified than read off regressed waypoints: a standstill and a start
//! are two modes the L2 loss averages into a crawl, while the classes keep them apart.
//!
//! Names: `heads.hidden`, `heads.output` (PyTorch's `nn.Linear`).

use candle_core::{Module, Result, Tensor};
use candle_nn::VarBuilder;

use super::config::HeadsConfig;
use super::layers::{linear_default, Linear};

/// Logits of the driving-state heads, `[B, classes]` each.
#[derive(Clone, Debug)]
pub struct StateLogits {
    /// Over [`HeadsConfig::speed_classes`].
    pub speed: Option<Tensor>,
    /// Over (clear, stop for the light).
    pub light: Option<Tensor>,
}

/// The heads' MLP.
#[derive(Clone, Debug)]
pub(crate) struct StateHead {
    hidden: Linear,
    output: Linear,
    speed_classes: usize,
    light: bool,
}

impl StateHead {
    /// `channels` is the pooled feature's width; `vb` the model root.
    pub(crate) fn new(cfg: &HeadsConfig, channels: usize, vb: VarBuilder) -> Result<Self> {
        let vb = vb.pp("heads");
        let outputs = cfg.speed_classes.len() + if cfg.light { 2 } else { 0 };
        Ok(StateHead {
            hidden: linear_default(channels + 2, cfg.hidden, vb.pp("hidden"))?,
            output: linear_default(cfg.hidden, outputs, vb.pp("output"))?,
            speed_classes: cfg.speed_classes.len(),
            light: cfg.light,
        })
    }

    /// The logits from the pooled feature `[B, C]` and the target points `[B, 2]`.
    pub(crate) fn forward(&self, pooled: &Tensor, target: &Tensor) -> Result<StateLogits> {
        let x = Tensor::cat(&[pooled, target], 1)?;
        let out = self.output.forward(&self.hidden.forward(&x)?.relu()?)?;
        let k = self.speed_classes;
        Ok(StateLogits {
            speed: (k > 0).then(|| out.narrow(1, 0, k)).transpose()?,
            light: self.light.then(|| out.narrow(1, k, 2)).transpose()?,
        })
    }
}
