//! The cost of one forward pass of one sample, counted from the config.
//!
//! Counted: every multiply-add of convolutions, linear layers and attention matrix
//! products, as **2 FLOPs** (so the 3.6 G "FLOPs" torchvision quotes for ResNet34 at
//! 224², which are multiply-adds, are 7.3 GFLOP here). Not counted: batch/layer
//! norms, activations, softmax, pooling, additions (each a few percent at most).
//! TAT-RT is counted as inference runs it, step by step (step t re-runs t tokens).

use super::config::{BackboneKind, DecoderKind, ModelConfig};
use super::resnet::blocks_per_stage;

/// FLOPs of one sample's forward pass, by part.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FlopCount {
    /// The image ResNet (or CILRS's encoder).
    pub image_trunk: u64,
    /// The LiDAR ResNet (Transfuser backbone only).
    pub lidar_trunk: u64,
    /// The four GPT fusion transformers.
    pub fusion: u64,
    /// The decoder (TAT, GRU, or CILRS's MLPs and branch).
    pub decoder: u64,
}

impl FlopCount {
    pub fn total(&self) -> u64 {
        self.image_trunk + self.lidar_trunk + self.fusion + self.decoder
    }

    /// The total in GFLOP.
    pub fn gflops(&self) -> f64 {
        self.total() as f64 / 1e9
    }
}

/// 2 · multiply-adds of a `k × k` convolution producing `c_out × h × w`.
fn conv(c_in: usize, c_out: usize, k: usize, h: usize, w: usize) -> u64 {
    2 * (c_in * c_out * k * k * h * w) as u64
}

/// 2 · multiply-adds of a linear layer applied to `tokens` rows.
fn linear(tokens: usize, c_in: usize, c_out: usize) -> u64 {
    2 * (tokens * c_in * c_out) as u64
}

/// FLOPs of a ResNet18/34 trunk (no pool, no fc) on an `h × w × c_in` input.
pub fn resnet_flops(depth: usize, c_in: usize, base_width: usize, h: usize, w: usize) -> u64 {
    let Some(blocks) = blocks_per_stage(depth) else {
        return 0;
    };
    let half = |n: usize| (n.max(1) - 1) / 2 + 1;
    let (mut h, mut w) = (half(h), half(w));
    let mut total = conv(c_in, base_width, 7, h, w);
    (h, w) = (half(h), half(w)); // max-pool
    let mut c_prev = base_width;
    for (i, &n) in blocks.iter().enumerate() {
        let c = base_width << i;
        if i > 0 {
            (h, w) = (half(h), half(w));
        }
        for j in 0..n {
            let c_in = if j == 0 { c_prev } else { c };
            total += conv(c_in, c, 3, h, w) + conv(c, c, 3, h, w);
            if j == 0 && (i > 0 || c_in != c) {
                total += conv(c_in, c, 1, h, w);
            }
        }
        c_prev = c;
    }
    total
}

/// One pass of multi-head attention's projections and products: `tq` queries over
/// `tk` keys/values, width `d` (the head split does not change the count).
fn attention(tq: usize, tk: usize, d: usize) -> u64 {
    linear(tq, d, d) + 2 * linear(tk, d, d) + 2 * (2 * tq * tk * d) as u64 + linear(tq, d, d)
}

/// FLOPs of one GPT fusion transformer of width `c` over `t` tokens.
fn gpt_flops(cfg: &ModelConfig, c: usize, t: usize) -> u64 {
    let g = &cfg.backbone.gpt;
    let block = attention(t, t, c) + linear(t, c, g.block_exp * c) + linear(t, g.block_exp * c, c);
    g.n_layer as u64 * block
}

/// FLOPs of the TAT decoder's layers and head for `t` waypoint tokens over `n`
/// memory tokens.
fn tat_pass(cfg: &ModelConfig, t: usize, n: usize) -> u64 {
    let tat = &cfg.decoder.tat;
    let d = tat.d_model;
    let keys = if cfg.decoder.kind == DecoderKind::Tet {
        t
    } else {
        t + 1
    };
    let layer = attention(t, keys, d)
        + attention(t, n, d)
        + linear(t, d, tat.ff_dim)
        + linear(t, tat.ff_dim, d);
    tat.n_layer as u64 * layer
}

/// The forward cost of `cfg`'s model on one sample.
pub fn forward_flops(cfg: &ModelConfig) -> FlopCount {
    let (ih, iw) = (cfg.image.height, cfg.image.width);
    let b = &cfg.backbone;
    let f = cfg.feature_channels();
    let z = cfg.decoder.waypoints;
    let mut count = FlopCount::default();
    if cfg.decoder.kind == DecoderKind::Cilrs {
        let c = &cfg.decoder.cilrs;
        let h = c.hidden;
        count.image_trunk = resnet_flops(c.image_depth, 3, b.base_width, ih, iw);
        let mlp = linear(1, 1, h) + linear(1, h, f) // speed in
            + linear(1, f, h) + linear(1, h, h) + linear(1, h, 1); // speed out
        let branches = c.branches as u64 * (linear(1, f, h) + linear(1, h, h) + linear(1, h, 3));
        count.decoder = mlp + branches;
        return count;
    }
    match b.kind {
        BackboneKind::Transfuser => {
            count.image_trunk = resnet_flops(b.image_depth, 3, b.base_width, ih, iw);
            count.lidar_trunk = resnet_flops(
                b.lidar_depth,
                cfg.lidar.channels,
                b.base_width,
                cfg.lidar.height,
                cfg.lidar.width,
            );
            let t = 2 * b.gpt.vert_anchors * b.gpt.horz_anchors;
            count.fusion = cfg
                .stage_channels()
                .iter()
                .map(|&c| gpt_flops(cfg, c, t))
                .sum();
        }
        BackboneKind::Resnet34 => {
            count.image_trunk = resnet_flops(34, 3, b.base_width, ih, iw);
        }
    }
    count.decoder = match cfg.decoder.kind {
        DecoderKind::Gru => {
            let mut dims = vec![f];
            dims.extend(&cfg.decoder.gru.join);
            let join: u64 = dims.windows(2).map(|w| linear(1, w[0], w[1])).sum();
            let hidden = *dims.last().unwrap_or(&1);
            let step =
                linear(1, 4, 3 * hidden) + linear(1, hidden, 3 * hidden) + linear(1, hidden, 2);
            join + z as u64 * step
        }
        kind => {
            let n = cfg.memory_tokens();
            let d = cfg.decoder.tat.d_model;
            let head = |t: usize| linear(t, d, d) * 2 + linear(t, d, 2);
            let embed = linear(1, 2, d);
            if kind == DecoderKind::TatRt {
                (1..=z)
                    .map(|t| tat_pass(cfg, t, n) + head(1) + linear(t, 2, d))
                    .sum::<u64>()
                    + embed
            } else {
                tat_pass(cfg, z, n) + head(z) + embed
            }
        }
    };
    count
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resnet_counts_match_torchvision() {
        // torchvision's published multiply-adds at 224² (with fc: resnet18 1.81 G,
        // resnet34 3.66 G; the fc adds 0.0005 G).
        let r18 = resnet_flops(18, 3, 64, 224, 224) as f64 / 2e9;
        let r34 = resnet_flops(34, 3, 64, 224, 224) as f64 / 2e9;
        assert!((r18 - 1.81).abs() < 0.02, "resnet18: {r18} GMAC");
        assert!((r34 - 3.66).abs() < 0.02, "resnet34: {r34} GMAC");
    }
}
