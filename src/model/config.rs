//! One config object for every hyper-parameter of a driving model (Transfuser's
//! `GlobalConfig` habit, with serde instead of class attributes), and its two presets:
//!
//! - [`ModelConfig::paper`]: every size as TAT.md gives it (256×256 inputs, image
//!   ResNet34 + LiDAR ResNet18, GPT fusion 8 layers / 4 heads at four scales on 8×8
//!   anchors, d_model 512, a 4-layer / 8-head decoder, Z = 4). About 24 GFLOP a
//!   sample ([`forward_flops`](super::forward_flops)): 14 in the two trunks, 9 in
//!   the fusion transformers. Not trainable on a laptop CPU.
//! - [`ModelConfig::compact`]: the same graph at 128×128 with a quarter of the widths
//!   (base width 16, d_model 128), 4×4 anchors (the 8×8 of the paper scaled with the
//!   input), 2 fusion layers per scale: 3.7 M parameters and 0.29 GFLOP (TAT-CT).
//!
//! The JSON form is what is written beside a model's weights; unknown fields are
//! rejected so that a typo is an error, not a silently ignored option.
//! [`ModelConfig::validate`] checks the combinations serde cannot.

use serde::{Deserialize, Serialize};

use super::ModelError;

/// Everything that decides a model's graph and sizes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelConfig {
    /// The front camera input.
    pub image: ImageInput,
    /// The LiDAR BEV histogram input (unused by the image-only backbones).
    pub lidar: LidarInput,
    pub backbone: BackboneConfig,
    pub decoder: DecoderConfig,
    /// Driving-state heads beside the waypoints (past the paper); off when absent.
    #[serde(default)]
    pub heads: HeadsConfig,
}

/// Driving-state heads on the pooled feature and the target point (TransFuser++'s
/// target-speed classes; a traffic-light head): the waypoints keep the path, these
/// give the speed, which a regressed waypoint spacing blurs between stop and go.
/// Past the paper; the default has none, as TAT.md.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HeadsConfig {
    /// The target-speed classes' speeds, m/s, ascending from 0 (empty: no speed head).
    pub speed_classes: Vec<f64>,
    /// A two-class head: does a red (or yellow) light ahead say stop?
    pub light: bool,
    /// The heads' hidden width (one ReLU layer).
    pub hidden: usize,
}

impl HeadsConfig {
    /// TransFuser++'s choice scaled to the expert's speeds here (cruise 6 m/s, turns
    /// 4 m/s): classes 0, 2, 4, 6 m/s and the light head.
    pub fn driving() -> Self {
        HeadsConfig {
            speed_classes: vec![0.0, 2.0, 4.0, 6.0],
            light: true,
            hidden: 128,
        }
    }

    /// Whether any head is on.
    pub fn any(&self) -> bool {
        !self.speed_classes.is_empty() || self.light
    }
}

/// The RGB front camera image, `[B, 3, height, width]`, values in [0, 1]; the model
/// applies ImageNet's mean/std itself (Transfuser's `normalize_imagenet`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImageInput {
    /// Pixels; a multiple of 32 (the trunk's total stride).
    pub height: usize,
    /// Pixels; a multiple of 32.
    pub width: usize,
}

/// The LiDAR BEV histogram, `[B, channels, height, width]`, counts already clipped
/// and scaled to [0, 1] (TAT.md: 2 channels, below/above the split height).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LidarInput {
    pub channels: usize,
    /// Pixels (rows, forward); a multiple of 32.
    pub height: usize,
    /// Pixels (columns, lateral); a multiple of 32.
    pub width: usize,
}

/// Which perception backbone produces the feature map F.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BackboneKind {
    /// Image ResNet + LiDAR ResNet with GPT fusion at four scales (TAT-*T).
    Transfuser,
    /// Image-only ResNet34 (the AIM backbone, TAT-*R).
    Resnet34,
}

/// How the two final maps of the Transfuser backbone become the decoder's memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FeatureFusion {
    /// F = image map + LiDAR map, H₀·W₀ tokens (TAT.md's default).
    Sum,
    /// Both maps as tokens side by side, 2·H₀·W₀ tokens.
    Concat,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BackboneConfig {
    pub kind: BackboneKind,
    /// Channels of the first ResNet stage; the stages have 1, 2, 4, 8 times this
    /// (torchvision: 64). The feature map F has `8 · base_width` channels.
    pub base_width: usize,
    /// ResNet depth of the image trunk: 18 or 34 (the `resnet34` backbone forces 34).
    pub image_depth: usize,
    /// ResNet depth of the LiDAR trunk: 18 or 34.
    pub lidar_depth: usize,
    /// How the final image and LiDAR maps are joined (Transfuser backbone only).
    pub fusion: FeatureFusion,
    /// The GPT fusion blocks (Transfuser backbone only).
    pub gpt: GptConfig,
}

/// Transfuser's GPT fusion, one per ResNet stage, each as wide as its stage
/// (`n_embd` = stage channels). Names as in Transfuser's `config.py`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GptConfig {
    /// Transformer blocks per scale.
    pub n_layer: usize,
    /// Attention heads; must divide `base_width`.
    pub n_head: usize,
    /// Feed-forward expansion: hidden width = `block_exp · n_embd`.
    pub block_exp: usize,
    /// Dropout on the token embeddings (probability).
    pub embd_pdrop: f32,
    /// Dropout on the attention weights.
    pub attn_pdrop: f32,
    /// Dropout on each residual branch.
    pub resid_pdrop: f32,
    /// Rows of the token grid each stage is average-pooled to; must divide the
    /// height of every stage's map.
    pub vert_anchors: usize,
    /// Columns of the token grid; must divide the width of every stage's map.
    pub horz_anchors: usize,
}

/// Which head turns features into the model's output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DecoderKind {
    /// TAT, "classification": all Z waypoints in one pass.
    TatCt,
    /// TAT, auto-regressive: one waypoint per step, causal over waypoints.
    TatRt,
    /// The TET ablation: the target point embedded into the waypoint queries, no
    /// target token (one pass, as CT).
    Tet,
    /// Transfuser/AIM's GRU decoder on the pooled feature.
    Gru,
    /// CILRS: image ResNet + speed, a control branch per navigation command. It has
    /// its own image encoder and ignores the backbone settings.
    Cilrs,
}

/// The activation of the TAT decoder's feed-forward blocks and head.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Activation {
    /// Leaky ReLU with PyTorch's default slope 0.01 (the paper's choice).
    LeakyRelu,
    /// GELU, the exact (erf) form, as PyTorch's default.
    Gelu,
    Tanh,
}

/// The position embedding added to the decoder's memory (the flattened feature map).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MemoryPe {
    /// A learned `[N, d_model]` embedding (the paper's default).
    Learnable,
    /// None (ablation).
    None,
    /// DETR's fixed 2-D sine embedding: half the channels encode the row, half the
    /// column (ablation).
    Sine2d,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DecoderConfig {
    pub kind: DecoderKind,
    /// Z, the number of future waypoints (0.5 s apart).
    pub waypoints: usize,
    pub tat: TatConfig,
    pub gru: GruConfig,
    pub cilrs: CilrsConfig,
}

/// The Target-point Attention Transformer decoder (TAT.md "TAT decoder").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TatConfig {
    /// Token width; must equal the feature map's channels (`8 · base_width`).
    pub d_model: usize,
    /// Decoder layers.
    pub n_layer: usize,
    /// Attention heads; must divide `d_model`.
    pub n_head: usize,
    /// Hidden width of each layer's feed-forward block (PyTorch's default 2048 at 512).
    pub ff_dim: usize,
    /// Dropout on attention weights, residual branches and the feed-forward hidden layer.
    pub dropout: f32,
    pub activation: Activation,
    /// Add the sine/cosine time encoding p^t to the waypoint tokens (off: ablation).
    pub query_pe: bool,
    pub memory_pe: MemoryPe,
}

/// Transfuser/AIM's GRU waypoint decoder (leaderboard-transfuser.md 2.5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GruConfig {
    /// Output widths of the join MLP (ReLU after each) from the pooled feature; the
    /// last is the GRU's hidden size. Transfuser: 256, 128, 64.
    pub join: Vec<usize>,
}

/// CILRS (leaderboard-transfuser.md 2.8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CilrsConfig {
    /// Depth of its image ResNet: 18 as in Transfuser's `cilrs/model.py`, 34 as in
    /// the CILRS paper. Its width is the backbone's `base_width`.
    pub image_depth: usize,
    /// Command branches (RoadOption 1..=6: branch = command − 1).
    pub branches: usize,
    /// Hidden width of the speed MLPs and the branches.
    pub hidden: usize,
    /// Throttle = sigmoid output × this (Transfuser: 0.75).
    pub max_throttle: f32,
}

/// The names [`ModelConfig::preset`] knows.
pub const PRESETS: [&str; 2] = ["paper", "compact"];

impl ModelConfig {
    /// Every size as the paper (TAT.md), decoder TAT-CT on the Transfuser backbone.
    pub fn paper() -> Self {
        Self {
            image: ImageInput {
                height: 256,
                width: 256,
            },
            lidar: LidarInput {
                channels: 2,
                height: 256,
                width: 256,
            },
            backbone: BackboneConfig {
                kind: BackboneKind::Transfuser,
                base_width: 64,
                image_depth: 34,
                lidar_depth: 18,
                fusion: FeatureFusion::Sum,
                gpt: GptConfig {
                    n_layer: 8,
                    n_head: 4,
                    block_exp: 4,
                    embd_pdrop: 0.1,
                    attn_pdrop: 0.1,
                    resid_pdrop: 0.1,
                    vert_anchors: 8,
                    horz_anchors: 8,
                },
            },
            decoder: DecoderConfig {
                kind: DecoderKind::TatCt,
                waypoints: 4,
                tat: TatConfig {
                    d_model: 512,
                    n_layer: 4,
                    n_head: 8,
                    ff_dim: 2048,
                    dropout: 0.1,
                    activation: Activation::LeakyRelu,
                    query_pe: true,
                    memory_pe: MemoryPe::Learnable,
                },
                gru: GruConfig {
                    join: vec![256, 128, 64],
                },
                cilrs: CilrsConfig {
                    image_depth: 18,
                    branches: 6,
                    hidden: 256,
                    max_throttle: 0.75,
                },
            },
            heads: HeadsConfig::default(),
        }
    }

    /// The paper's graph, narrower and at lower resolution, sized to train on a
    /// laptop CPU: 128×128 inputs, base width 16 (stages 16/32/64/128 channels,
    /// d_model 128), 4×4 anchors, 2 GPT layers per scale, decoder 4 layers / 8 heads
    /// with a 512-wide feed-forward block; the GRU's join MLP 128 → 96 → 64.
    pub fn compact() -> Self {
        let mut cfg = Self::paper();
        cfg.image = ImageInput {
            height: 128,
            width: 128,
        };
        cfg.lidar.height = 128;
        cfg.lidar.width = 128;
        cfg.backbone.base_width = 16;
        cfg.backbone.gpt.n_layer = 2;
        cfg.backbone.gpt.vert_anchors = 4;
        cfg.backbone.gpt.horz_anchors = 4;
        cfg.decoder.tat.d_model = 128;
        cfg.decoder.tat.ff_dim = 512;
        cfg.decoder.gru.join = vec![128, 96, 64];
        cfg.decoder.cilrs.hidden = 128;
        cfg
    }

    /// A preset by name (one of [`PRESETS`]).
    pub fn preset(name: &str) -> Result<Self, ModelError> {
        match name {
            "paper" => Ok(Self::paper()),
            "compact" => Ok(Self::compact()),
            _ => Err(ModelError::config(
                "preset",
                format!("unknown preset {name:?}, expected one of {PRESETS:?}"),
            )),
        }
    }

    /// The same config with another decoder.
    pub fn with_decoder(mut self, kind: DecoderKind) -> Self {
        self.decoder.kind = kind;
        self
    }

    /// The same config with another backbone.
    pub fn with_backbone(mut self, kind: BackboneKind) -> Self {
        self.backbone.kind = kind;
        self
    }

    /// Channels of the final feature map F (ResNet stage 4).
    pub fn feature_channels(&self) -> usize {
        8 * self.backbone.base_width
    }

    /// Channels of each ResNet stage's output.
    pub fn stage_channels(&self) -> [usize; 4] {
        let w = self.backbone.base_width;
        [w, 2 * w, 4 * w, 8 * w]
    }

    /// Whether this model reads the LiDAR input.
    pub fn uses_lidar(&self) -> bool {
        self.decoder.kind != DecoderKind::Cilrs && self.backbone.kind == BackboneKind::Transfuser
    }

    /// Depth of the image trunk actually built.
    pub fn image_trunk_depth(&self) -> usize {
        match (self.decoder.kind, self.backbone.kind) {
            (DecoderKind::Cilrs, _) => self.decoder.cilrs.image_depth,
            (_, BackboneKind::Resnet34) => 34,
            (_, BackboneKind::Transfuser) => self.backbone.image_depth,
        }
    }

    /// Number of memory tokens the TAT decoder attends to (N in TAT.md).
    pub fn memory_tokens(&self) -> usize {
        let (h, w) = feature_map_size(self.image.height, self.image.width);
        match (self.backbone.kind, self.backbone.fusion) {
            (BackboneKind::Transfuser, FeatureFusion::Concat) => {
                let (lh, lw) = feature_map_size(self.lidar.height, self.lidar.width);
                h * w + lh * lw
            }
            // Summing needs both maps the same size; validate() checks it.
            _ => h * w,
        }
    }

    /// Checks what serde cannot: sizes that the graph can be built with.
    pub fn validate(&self) -> Result<(), ModelError> {
        let err = |field: &str, problem: String| Err(ModelError::config(field, problem));
        for (field, v) in [
            ("image.height", self.image.height),
            ("image.width", self.image.width),
            ("lidar.height", self.lidar.height),
            ("lidar.width", self.lidar.width),
        ] {
            if v == 0 || v % 32 != 0 {
                return err(field, format!("{v} px is not a positive multiple of 32"));
            }
        }
        if self.lidar.channels == 0 {
            return err("lidar.channels", "must be at least 1".into());
        }
        let b = &self.backbone;
        if b.base_width == 0 {
            return err("backbone.base_width", "must be at least 1".into());
        }
        for (field, d) in [
            ("backbone.image_depth", b.image_depth),
            ("backbone.lidar_depth", b.lidar_depth),
            ("decoder.cilrs.image_depth", self.decoder.cilrs.image_depth),
        ] {
            if d != 18 && d != 34 {
                return err(field, format!("ResNet depth {d}, expected 18 or 34"));
            }
        }
        let d = &self.decoder;
        if d.waypoints == 0 {
            return err("decoder.waypoints", "must be at least 1".into());
        }
        for (field, p) in [
            ("backbone.gpt.embd_pdrop", b.gpt.embd_pdrop),
            ("backbone.gpt.attn_pdrop", b.gpt.attn_pdrop),
            ("backbone.gpt.resid_pdrop", b.gpt.resid_pdrop),
            ("decoder.tat.dropout", d.tat.dropout),
        ] {
            if !(0.0..1.0).contains(&p) {
                return err(field, format!("dropout probability {p} is not in [0, 1)"));
            }
        }
        if d.kind != DecoderKind::Cilrs && b.kind == BackboneKind::Transfuser {
            self.validate_fusion()?;
        }
        self.validate_heads()?;
        match d.kind {
            DecoderKind::TatCt | DecoderKind::TatRt | DecoderKind::Tet => {
                let t = &d.tat;
                if t.d_model != self.feature_channels() {
                    return err(
                        "decoder.tat.d_model",
                        format!(
                            "{} must equal the feature map's channels 8 × base_width = {}",
                            t.d_model,
                            self.feature_channels()
                        ),
                    );
                }
                if t.n_layer == 0 || t.ff_dim == 0 {
                    return err(
                        "decoder.tat",
                        "n_layer and ff_dim must be at least 1".into(),
                    );
                }
                if t.n_head == 0 || !t.d_model.is_multiple_of(t.n_head) {
                    return err(
                        "decoder.tat.n_head",
                        format!("{} heads do not divide d_model {}", t.n_head, t.d_model),
                    );
                }
                if t.memory_pe == MemoryPe::Sine2d && !t.d_model.is_multiple_of(4) {
                    return err(
                        "decoder.tat.memory_pe",
                        format!("sine2d needs d_model divisible by 4, got {}", t.d_model),
                    );
                }
            }
            DecoderKind::Gru => {
                if d.gru.join.is_empty() || d.gru.join.contains(&0) {
                    return err(
                        "decoder.gru.join",
                        "needs at least one layer, none of width 0".into(),
                    );
                }
            }
            DecoderKind::Cilrs => {
                if d.cilrs.branches == 0 || d.cilrs.hidden == 0 {
                    return err(
                        "decoder.cilrs",
                        "branches and hidden must be at least 1".into(),
                    );
                }
            }
        }
        Ok(())
    }

    fn validate_heads(&self) -> Result<(), ModelError> {
        let h = &self.heads;
        if !h.any() {
            return Ok(());
        }
        if self.decoder.kind == DecoderKind::Cilrs {
            return Err(ModelError::config(
                "heads",
                "CILRS predicts controls; the driving-state heads are for waypoint models",
            ));
        }
        if h.hidden == 0 {
            return Err(ModelError::config("heads.hidden", "must be at least 1"));
        }
        let c = &h.speed_classes;
        if !c.is_empty()
            && (c.len() < 2
                || c[0] != 0.0
                || c.iter().any(|v| !v.is_finite())
                || c.windows(2).any(|w| w[1] <= w[0]))
        {
            return Err(ModelError::config(
                "heads.speed_classes",
                format!("{c:?}: expected at least two finite speeds, ascending from 0 m/s"),
            ));
        }
        Ok(())
    }

    fn validate_fusion(&self) -> Result<(), ModelError> {
        let g = &self.backbone.gpt;
        if g.n_layer == 0 || g.block_exp == 0 {
            return Err(ModelError::config(
                "backbone.gpt",
                "n_layer and block_exp must be at least 1",
            ));
        }
        if g.n_head == 0 || !self.backbone.base_width.is_multiple_of(g.n_head) {
            return Err(ModelError::config(
                "backbone.gpt.n_head",
                format!(
                    "{} heads do not divide the first stage's {} channels",
                    g.n_head, self.backbone.base_width
                ),
            ));
        }
        if g.vert_anchors == 0 || g.horz_anchors == 0 {
            return Err(ModelError::config(
                "backbone.gpt",
                "anchors must be at least 1",
            ));
        }
        for (input, h, w) in [
            ("image", self.image.height, self.image.width),
            ("lidar", self.lidar.height, self.lidar.width),
        ] {
            for (stage, (sh, sw)) in stage_sizes(h, w).into_iter().enumerate() {
                if sh % g.vert_anchors != 0 || sw % g.horz_anchors != 0 {
                    return Err(ModelError::config(
                        "backbone.gpt",
                        format!(
                            "the {input} trunk's stage {} map is {sh}×{sw}, not divisible \
                             into {}×{} anchors",
                            stage + 1,
                            g.vert_anchors,
                            g.horz_anchors
                        ),
                    ));
                }
            }
        }
        if self.backbone.fusion == FeatureFusion::Sum
            && feature_map_size(self.image.height, self.image.width)
                != feature_map_size(self.lidar.height, self.lidar.width)
        {
            return Err(ModelError::config(
                "backbone.fusion",
                "sum needs the image and LiDAR feature maps the same size (use concat)",
            ));
        }
        Ok(())
    }
}

/// Size of each ResNet stage's output map for an input of `h × w` (strides 4, 8, 16,
/// 32; torchvision's stem rounds up odd sizes).
pub fn stage_sizes(h: usize, w: usize) -> [(usize, usize); 4] {
    // conv1 (7×7, stride 2, pad 3) and maxpool (3×3, stride 2, pad 1) each give
    // ⌊(n − 1) / 2⌋ + 1; every later stage a 3×3 stride-2 pad-1 conv, the same.
    let half = |n: usize| (n.max(1) - 1) / 2 + 1;
    let s1 = (half(half(h)), half(half(w)));
    let s2 = (half(s1.0), half(s1.1));
    let s3 = (half(s2.0), half(s2.1));
    let s4 = (half(s3.0), half(s3.1));
    [s1, s2, s3, s4]
}

/// Size of the final feature map F for an input of `h × w`.
pub fn feature_map_size(h: usize, w: usize) -> (usize, usize) {
    stage_sizes(h, w)[3]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_validate_and_round_trip_through_json() {
        for name in PRESETS {
            let cfg = ModelConfig::preset(name).unwrap();
            cfg.validate().unwrap();
            for kind in [
                DecoderKind::TatCt,
                DecoderKind::TatRt,
                DecoderKind::Tet,
                DecoderKind::Gru,
                DecoderKind::Cilrs,
            ] {
                cfg.clone().with_decoder(kind).validate().unwrap();
            }
            cfg.clone()
                .with_backbone(BackboneKind::Resnet34)
                .validate()
                .unwrap();
            let json = serde_json::to_string_pretty(&cfg).unwrap();
            let back: ModelConfig = serde_json::from_str(&json).unwrap();
            assert_eq!(back, cfg);
        }
        assert!(ModelConfig::preset("huge").is_err());
    }

    #[test]
    fn json_names_are_the_documented_ones() {
        let json =
            serde_json::to_value(ModelConfig::paper().with_decoder(DecoderKind::TatRt)).unwrap();
        assert_eq!(json["decoder"]["kind"], "tat-rt");
        assert_eq!(json["backbone"]["kind"], "transfuser");
        assert_eq!(json["decoder"]["tat"]["activation"], "leaky_relu");
        assert_eq!(json["decoder"]["tat"]["memory_pe"], "learnable");
        assert_eq!(json["backbone"]["fusion"], "sum");
    }

    #[test]
    fn unknown_fields_and_bad_sizes_are_rejected() {
        let mut json = serde_json::to_value(ModelConfig::compact()).unwrap();
        json["decoder"]["tat"]["d_modle"] = 3.into();
        assert!(serde_json::from_value::<ModelConfig>(json).is_err());

        let mut cfg = ModelConfig::compact();
        cfg.decoder.tat.d_model = 100;
        let e = cfg.validate().unwrap_err().to_string();
        assert!(e.contains("decoder.tat.d_model"), "{e}");

        let mut cfg = ModelConfig::paper();
        cfg.image.height = 250;
        assert!(cfg.validate().is_err());

        // 128 px gives a 4×4 final map, which 8×8 anchors cannot pool.
        let mut cfg = ModelConfig::compact();
        cfg.backbone.gpt.vert_anchors = 8;
        let e = cfg.validate().unwrap_err().to_string();
        assert!(e.contains("stage 4 map is 4×4"), "{e}");
    }

    #[test]
    fn stage_sizes_follow_torchvision() {
        assert_eq!(
            stage_sizes(256, 256),
            [(64, 64), (32, 32), (16, 16), (8, 8)]
        );
        // 224 → 56, 28, 14, 7 (torchvision's ResNet on ImageNet).
        assert_eq!(stage_sizes(224, 224)[3], (7, 7));
        assert_eq!(ModelConfig::paper().memory_tokens(), 64);
        let mut cat = ModelConfig::paper();
        cat.backbone.fusion = FeatureFusion::Concat;
        assert_eq!(cat.memory_tokens(), 128);
    }
}
