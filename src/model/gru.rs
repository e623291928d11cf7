//! Transfuser/AIM's GRU waypoint decoder (cvpr2021 `transfuser/model.py` and
//! `aim/model.py`; leaderboard-transfuser.md 2.5), the baseline TAT is measured
//! against: the pooled feature goes through the join MLP (ReLU after each layer) to
//! the GRU's initial hidden state; then Z times, the cell reads the last waypoint
//! concatenated with the target point (AIM's and Transfuser 2022's input of 4), a
//! linear layer gives the step's offset, and the offsets accumulate from the origin.
//! Waypoints and target are in the ego frame (x forward, y left, metres).
//!
//! Names as in PyTorch: `join.{0, 2, 4}`, `decoder.{weight_ih, weight_hh, bias_ih,
//! bias_hh}` (an `nn.GRUCell`, whose names lack the `_l0` of candle's `nn.GRU`-style
//! layer), `output`.

use candle_core::{Module, Result, Tensor};
use candle_nn::{Init, VarBuilder};

use super::config::ModelConfig;
use super::layers::{linear_default, Act, Linear, Mlp, MlpNames};

/// `nn.GRUCell`: gates in PyTorch's order (reset, update, new).
#[derive(Clone, Debug)]
struct GruCell {
    weight_ih: Tensor,
    weight_hh: Tensor,
    bias_ih: Tensor,
    bias_hh: Tensor,
}

impl GruCell {
    fn new(input: usize, hidden: usize, vb: VarBuilder) -> Result<Self> {
        // PyTorch: every parameter U(−1/√hidden, 1/√hidden).
        let k = 1.0 / (hidden as f64).sqrt();
        let init = Init::Uniform { lo: -k, up: k };
        Ok(Self {
            weight_ih: vb.get_with_hints((3 * hidden, input), "weight_ih", init)?,
            weight_hh: vb.get_with_hints((3 * hidden, hidden), "weight_hh", init)?,
            bias_ih: vb.get_with_hints(3 * hidden, "bias_ih", init)?,
            bias_hh: vb.get_with_hints(3 * hidden, "bias_hh", init)?,
        })
    }

    /// h' = (1 − z)·n + z·h with r, z, n as in PyTorch's GRUCell.
    fn step(&self, x: &Tensor, h: &Tensor) -> Result<Tensor> {
        let gi = x
            .matmul(&self.weight_ih.t()?)?
            .broadcast_add(&self.bias_ih)?;
        let gh = h
            .matmul(&self.weight_hh.t()?)?
            .broadcast_add(&self.bias_hh)?;
        let gi = gi.chunk(3, 1)?;
        let gh = gh.chunk(3, 1)?;
        let r = candle_nn::ops::sigmoid(&(&gi[0] + &gh[0])?)?;
        let z = candle_nn::ops::sigmoid(&(&gi[1] + &gh[1])?)?;
        let n = (&gi[2] + (r * &gh[2])?)?.tanh()?;
        // (1 − z)·n + z·h = n + z·(h − n)
        &n + (z * (h - &n)?)?
    }
}

/// The GRU waypoint decoder.
#[derive(Clone, Debug)]
pub struct GruDecoder {
    join: Mlp,
    decoder: GruCell,
    output: Linear,
    waypoints: usize,
}

impl GruDecoder {
    /// `vb` is the model root.
    pub(crate) fn new(cfg: &ModelConfig, vb: VarBuilder) -> Result<Self> {
        let join = &cfg.decoder.gru.join;
        let mut dims = vec![cfg.feature_channels()];
        dims.extend(join);
        let hidden = *dims.last().unwrap_or(&1);
        Ok(Self {
            join: Mlp::new(&dims, Act::Relu, true, MlpNames::Sequential, vb.pp("join"))?,
            decoder: GruCell::new(4, hidden, vb.pp("decoder"))?,
            output: linear_default(hidden, 2, vb.pp("output"))?,
            waypoints: cfg.decoder.waypoints,
        })
    }

    /// Waypoints `[B, Z, 2]` from the pooled feature `[B, C]` and target points `[B, 2]`.
    pub fn forward(&self, pooled: &Tensor, target: &Tensor) -> Result<Tensor> {
        let mut h = self.join.forward(pooled)?;
        let mut x = target.zeros_like()?;
        let mut out = Vec::with_capacity(self.waypoints);
        for _ in 0..self.waypoints {
            let input = Tensor::cat(&[&x, target], 1)?;
            h = self.decoder.step(&input, &h)?;
            x = (x + self.output.forward(&h)?)?;
            out.push(x.clone());
        }
        Tensor::stack(&out, 1)
    }
}

#[cfg(test)]
mod tests {
    use candle_core::{DType, Device};
    use candle_nn::VarMap;

    use super::*;

    #[test]
    fn gru_cell_matches_candle_gru() {
        // candle's GRU implements the same equations under `_l0` names.
        use candle_nn::rnn::{GRUConfig, RNN};
        let dev = Device::Cpu;
        let varmap = VarMap::new();
        let vb = VarBuilder::from_varmap(&varmap, DType::F32, &dev);
        let ours = GruCell::new(4, 3, vb.pp("cell")).unwrap();
        let theirs = candle_nn::rnn::gru(
            4,
            3,
            GRUConfig::default(),
            VarBuilder::from_tensors(
                [
                    ("weight_ih_l0", &ours.weight_ih),
                    ("weight_hh_l0", &ours.weight_hh),
                    ("bias_ih_l0", &ours.bias_ih),
                    ("bias_hh_l0", &ours.bias_hh),
                ]
                .into_iter()
                .map(|(k, v)| (k.to_string(), v.clone()))
                .collect(),
                DType::F32,
                &dev,
            ),
        )
        .unwrap();
        let x = Tensor::rand(-1f32, 1f32, (2, 4), &dev).unwrap();
        let h = Tensor::rand(-1f32, 1f32, (2, 3), &dev).unwrap();
        let a = ours.step(&x, &h).unwrap();
        let b = theirs
            .step(&x, &candle_nn::rnn::GRUState { h: h.clone() })
            .unwrap()
            .h;
        let diff = (a - b).unwrap().abs().unwrap().max_all().unwrap();
        assert!(diff.to_scalar::<f32>().unwrap() < 1e-6);
    }
}
