//! The whole driving model: a backbone and a decoder chosen by the config, behind one
//! `forward` that checks its inputs and never panics on a bad one.
//!
//! | decoder \ backbone | `transfuser`              | `resnet34`              |
//! |--------------------|---------------------------|-------------------------|
//! | `tat-ct`, `tat-rt` | TAT-CT, TAT-RT            | TAT-CR, TAT-RR          |
//! | `tet`              | TET ablation              | TET on ResNet34         |
//! | `gru`              | Transfuser (no speed)     | AIM                     |
//! | `cilrs`            | CILRS (own image encoder, speed and command inputs) |
//!
//! Inputs, batch-first, `f32`:
//! - `image [B, 3, H, W]`: RGB in [0, 1] (ImageNet normalisation happens inside);
//! - `lidar [B, C, H', W']`: the BEV histogram (Transfuser backbone only);
//! - `target [B, 2]`: the target point in the ego frame (x forward, y left), metres;
//! - `speed [B]` (m/s) and `command [B]` (RoadOption 1..=6): CILRS only;
//! - `teacher [B, Z, 2]`: ground-truth waypoints for TAT-RT's teacher forcing.
//!
//! Output: waypoints `[B, Z, 2]`, ego frame, metres, 0.5 s apart; or CILRS's controls.

use std::sync::{Arc, Mutex};

use candle_core::{DType, Device, Tensor, D};
use candle_nn::{VarBuilder, VarMap};

use super::cilrs::{Cilrs, Controls};
use super::config::{BackboneKind, DecoderKind, FeatureFusion, ModelConfig};
use super::decoder::TatDecoder;
use super::fusion::TransfuserBackbone;
use super::gru::GruDecoder;
use super::layers::{SeededVarMap, SharedRng};
use super::resnet::ResNet;
use super::state_head::{StateHead, StateLogits};
use super::ModelError;
use crate::numeric::SplitMix64;

/// ImageNet's per-channel mean and standard deviation (torchvision; Transfuser's
/// `normalize_imagenet`).
const IMAGENET_MEAN: [f32; 3] = [0.485, 0.456, 0.406];
const IMAGENET_STD: [f32; 3] = [0.229, 0.224, 0.225];

/// Training (batch statistics, dropout, running statistics updated) or evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Train,
    Eval,
}

/// The tensors of one forward pass; which are needed depends on the model (see the
/// module docs). Build with [`ModelInputs::new`] and the setters.
#[derive(Clone, Copy, Debug)]
pub struct ModelInputs<'a> {
    pub image: &'a Tensor,
    pub lidar: Option<&'a Tensor>,
    pub target: Option<&'a Tensor>,
    pub speed: Option<&'a Tensor>,
    pub command: Option<&'a Tensor>,
    pub teacher: Option<&'a Tensor>,
}

impl<'a> ModelInputs<'a> {
    pub fn new(image: &'a Tensor) -> Self {
        Self {
            image,
            lidar: None,
            target: None,
            speed: None,
            command: None,
            teacher: None,
        }
    }

    pub fn lidar(mut self, lidar: &'a Tensor) -> Self {
        self.lidar = Some(lidar);
        self
    }

    pub fn target(mut self, target: &'a Tensor) -> Self {
        self.target = Some(target);
        self
    }

    pub fn speed(mut self, speed: &'a Tensor) -> Self {
        self.speed = Some(speed);
        self
    }

    pub fn command(mut self, command: &'a Tensor) -> Self {
        self.command = Some(command);
        self
    }

    pub fn teacher(mut self, waypoints: &'a Tensor) -> Self {
        self.teacher = Some(waypoints);
        self
    }
}

/// What a model predicts.
#[derive(Clone, Debug)]
pub enum Prediction {
    /// `[B, Z, 2]`, ego frame (x forward, y left), metres.
    Waypoints(Tensor),
    /// CILRS's controls and predicted speed.
    Controls(Controls),
}

impl Prediction {
    pub fn waypoints(&self) -> Option<&Tensor> {
        match self {
            Prediction::Waypoints(w) => Some(w),
            Prediction::Controls(_) => None,
        }
    }

    pub fn controls(&self) -> Option<&Controls> {
        match self {
            Prediction::Controls(c) => Some(c),
            Prediction::Waypoints(_) => None,
        }
    }
}

#[derive(Clone, Debug)]
enum WaypointHead {
    Tat(Box<TatDecoder>),
    Gru(GruDecoder),
}

#[derive(Clone, Debug)]
enum Net {
    Transfuser {
        backbone: Box<TransfuserBackbone>,
        head: WaypointHead,
    },
    Image {
        trunk: Box<ResNet>,
        head: WaypointHead,
    },
    Cilrs(Box<Cilrs>),
}

/// A driving model as its config describes it.
#[derive(Clone, Debug)]
pub struct DrivingModel {
    config: ModelConfig,
    net: Net,
    /// The driving-state heads, when the config has any.
    state_head: Option<StateHead>,
    /// The stream every dropout layer draws from (see [`Self::set_dropout_seed`]).
    rng: SharedRng,
    mean: Tensor,
    std: Tensor,
}

impl DrivingModel {
    /// Builds the model with its parameters taken from (or created in) `vb`, candle's
    /// habit; the config is validated first.
    pub fn new(config: &ModelConfig, vb: VarBuilder) -> Result<Self, ModelError> {
        config.validate()?;
        let rng: SharedRng = Arc::new(Mutex::new(SplitMix64::new(0)));
        let cfg = config;
        let image_grid = super::config::feature_map_size(cfg.image.height, cfg.image.width);
        let lidar_grid = super::config::feature_map_size(cfg.lidar.height, cfg.lidar.width);
        let head = |grids: &[(usize, usize)]| -> candle_core::Result<WaypointHead> {
            Ok(match cfg.decoder.kind {
                DecoderKind::Gru => WaypointHead::Gru(GruDecoder::new(cfg, vb.clone())?),
                _ => WaypointHead::Tat(Box::new(TatDecoder::new(cfg, grids, &rng, vb.clone())?)),
            })
        };
        let net = match (cfg.decoder.kind, cfg.backbone.kind) {
            (DecoderKind::Cilrs, _) => Net::Cilrs(Box::new(Cilrs::new(cfg, vb.clone())?)),
            (_, BackboneKind::Transfuser) => {
                let grids = match cfg.backbone.fusion {
                    FeatureFusion::Sum => vec![image_grid],
                    FeatureFusion::Concat => vec![image_grid, lidar_grid],
                };
                Net::Transfuser {
                    backbone: Box::new(TransfuserBackbone::new(cfg, &rng, vb.clone())?),
                    head: head(&grids)?,
                }
            }
            (_, BackboneKind::Resnet34) => Net::Image {
                // AIM's names: `encoder.features.*`.
                trunk: Box::new(ResNet::new(
                    34,
                    3,
                    cfg.backbone.base_width,
                    vb.pp("encoder").pp("features"),
                )?),
                head: head(&[image_grid])?,
            },
        };
        let state_head = if cfg.heads.any() {
            Some(StateHead::new(
                &cfg.heads,
                cfg.feature_channels(),
                vb.clone(),
            )?)
        } else {
            None
        };
        let dev = vb.device();
        let mean = Tensor::from_slice(&IMAGENET_MEAN, (1, 3, 1, 1), dev)?.to_dtype(vb.dtype())?;
        let std = Tensor::from_slice(&IMAGENET_STD, (1, 3, 1, 1), dev)?.to_dtype(vb.dtype())?;
        Ok(Self {
            config: config.clone(),
            net,
            state_head,
            rng,
            mean,
            std,
        })
    }

    /// A freshly initialised model and the store holding its parameters (to train
    /// with, or to load weights into). The same `seed` gives the same initial
    /// weights, bit for bit.
    pub fn init(
        config: &ModelConfig,
        device: &Device,
        seed: u64,
    ) -> Result<(Self, VarMap), ModelError> {
        let varmap = VarMap::new();
        let backend = SeededVarMap {
            varmap: varmap.clone(),
            seed,
        };
        let vb = VarBuilder::from_backend(Box::new(backend), DType::F32, device.clone());
        let model = Self::new(config, vb)?;
        model.set_dropout_seed(seed);
        Ok((model, varmap))
    }

    pub fn config(&self) -> &ModelConfig {
        &self.config
    }

    /// Fold every batch norm into the convolution before it, for inference: eval-mode
    /// forwards then skip the batch norms' passes and give the same outputs up to
    /// float rounding (a test holds waypoints to 1e-4 m). Train-mode forwards still
    /// run the batch norms, but the folded copies would then be stale: fold only a
    /// model that is done training (the neural agents do, at load).
    pub fn fold_batch_norms(&mut self) -> Result<(), ModelError> {
        match &mut self.net {
            Net::Transfuser { backbone, .. } => backbone.fold_batch_norms()?,
            Net::Image { trunk, .. } => trunk.fold_batch_norms()?,
            Net::Cilrs(c) => c.fold_batch_norms()?,
        }
        Ok(())
    }

    /// Restarts the dropout masks' random stream (training runs seed it once).
    pub fn set_dropout_seed(&self, seed: u64) {
        // A poisoned lock only means another thread panicked mid-draw; the state is
        // a plain integer and still usable.
        let mut rng = self.rng.lock().unwrap_or_else(|e| e.into_inner());
        *rng = SplitMix64::new(seed ^ 0xD809_0D7E_0F5E_ED00);
    }

    /// Where the dropout masks' random stream stands: a checkpoint keeps it, so a
    /// resumed training draws the masks an uninterrupted one would.
    pub fn dropout_state(&self) -> u64 {
        self.rng.lock().unwrap_or_else(|e| e.into_inner()).state()
    }

    /// Put the dropout stream where [`Self::dropout_state`] found it.
    pub fn set_dropout_state(&self, state: u64) {
        *self.rng.lock().unwrap_or_else(|e| e.into_inner()) = SplitMix64::new(state);
    }

    /// Runs the model. Checks every input it needs against the config first; an
    /// input it does not need is ignored.
    pub fn forward(&self, inputs: &ModelInputs, mode: Mode) -> Result<Prediction, ModelError> {
        Ok(self.forward_all(inputs, mode)?.0)
    }

    /// [`Self::forward`] and the driving-state heads' logits (`None` without heads).
    pub fn forward_all(
        &self,
        inputs: &ModelInputs,
        mode: Mode,
    ) -> Result<(Prediction, Option<StateLogits>), ModelError> {
        let train = mode == Mode::Train;
        let cfg = &self.config;
        let b = check_image(inputs.image, cfg)?;
        let image = inputs
            .image
            .broadcast_sub(&self.mean)?
            .broadcast_div(&self.std)?;
        match &self.net {
            Net::Cilrs(c) => {
                let speed = inputs.speed.ok_or(ModelError::MissingInput {
                    name: "speed",
                    model: "CILRS",
                })?;
                check_dims("speed", speed, &[b])?;
                let command = inputs.command.ok_or(ModelError::MissingInput {
                    name: "command",
                    model: "CILRS",
                })?;
                let branch = command_branches(command, b, cfg.decoder.cilrs.branches)?;
                Ok((
                    Prediction::Controls(c.forward(&image, speed, &branch, train)?),
                    None,
                ))
            }
            Net::Transfuser { backbone, head } => {
                let lidar = inputs.lidar.ok_or(ModelError::MissingInput {
                    name: "lidar",
                    model: "Transfuser-backbone",
                })?;
                check_dims(
                    "lidar",
                    lidar,
                    &[b, cfg.lidar.channels, cfg.lidar.height, cfg.lidar.width],
                )?;
                let target = self.target(inputs, b)?;
                let (im, li) = backbone.forward(&image, lidar, train)?;
                // Transfuser sums the two pooled vectors.
                let pooled = || -> candle_core::Result<Tensor> { pool(&im)? + pool(&li)? };
                let state = self.heads(pooled, target)?;
                let w = match head {
                    WaypointHead::Tat(tat) => {
                        let memory = match cfg.backbone.fusion {
                            FeatureFusion::Sum => tokens(&(&im + &li)?)?,
                            FeatureFusion::Concat => Tensor::cat(&[tokens(&im)?, tokens(&li)?], 1)?,
                        };
                        tat.forward(&memory, target, self.teacher(inputs, b)?, train)?
                    }
                    WaypointHead::Gru(gru) => gru.forward(&pooled()?, target)?,
                };
                Ok((Prediction::Waypoints(w), state))
            }
            Net::Image { trunk, head } => {
                let target = self.target(inputs, b)?;
                let [.., map] = trunk.forward_stages(&image, train)?;
                let state = self.heads(|| pool(&map), target)?;
                let w = match head {
                    WaypointHead::Tat(tat) => {
                        tat.forward(&tokens(&map)?, target, self.teacher(inputs, b)?, train)?
                    }
                    WaypointHead::Gru(gru) => gru.forward(&pool(&map)?, target)?,
                };
                Ok((Prediction::Waypoints(w), state))
            }
        }
    }

    /// Waypoints `[B, Z, 2]` of a waypoint model (every decoder but CILRS).
    pub fn waypoints(
        &self,
        image: &Tensor,
        lidar: Option<&Tensor>,
        target: &Tensor,
        mode: Mode,
    ) -> Result<Tensor, ModelError> {
        let mut inputs = ModelInputs::new(image).target(target);
        inputs.lidar = lidar;
        match self.forward(&inputs, mode)? {
            Prediction::Waypoints(w) => Ok(w),
            Prediction::Controls(_) => Err(ModelError::config(
                "decoder.kind",
                "CILRS predicts controls, not waypoints",
            )),
        }
    }

    /// The heads' logits on the pooled feature (computed only when there are heads).
    fn heads(
        &self,
        pooled: impl FnOnce() -> candle_core::Result<Tensor>,
        target: &Tensor,
    ) -> candle_core::Result<Option<StateLogits>> {
        match &self.state_head {
            Some(h) => Ok(Some(h.forward(&pooled()?, target)?)),
            None => Ok(None),
        }
    }

    fn target<'a>(&self, inputs: &ModelInputs<'a>, b: usize) -> Result<&'a Tensor, ModelError> {
        let target = inputs.target.ok_or(ModelError::MissingInput {
            name: "target",
            model: "waypoint",
        })?;
        check_dims("target", target, &[b, 2])?;
        Ok(target)
    }

    fn teacher<'a>(
        &self,
        inputs: &ModelInputs<'a>,
        b: usize,
    ) -> Result<Option<&'a Tensor>, ModelError> {
        if self.config.decoder.kind != DecoderKind::TatRt {
            return Ok(None);
        }
        if let Some(t) = inputs.teacher {
            check_dims("teacher", t, &[b, self.config.decoder.waypoints, 2])?;
        }
        Ok(inputs.teacher)
    }
}

/// `[B, C, h, w]` → `[B, h·w, C]`, row-major over the map.
fn tokens(map: &Tensor) -> candle_core::Result<Tensor> {
    map.flatten_from(2)?.transpose(1, 2)?.contiguous()
}

/// Global average pool, `[B, C, h, w]` → `[B, C]`.
fn pool(map: &Tensor) -> candle_core::Result<Tensor> {
    map.mean(D::Minus1)?.mean(D::Minus1)
}

fn shape_str(dims: &[usize]) -> String {
    format!("{dims:?}")
}

fn check_dims(name: &'static str, t: &Tensor, expected: &[usize]) -> Result<(), ModelError> {
    if t.dims() != expected || t.dtype() != DType::F32 {
        return Err(ModelError::Input {
            name,
            expected: format!("f32 {}", shape_str(expected)),
            found: format!("{:?} {}", t.dtype(), shape_str(t.dims())),
        });
    }
    Ok(())
}

/// Checks the image and returns the batch size.
fn check_image(image: &Tensor, cfg: &ModelConfig) -> Result<usize, ModelError> {
    let b = image.dims().first().copied().unwrap_or(0);
    if b == 0 {
        return Err(ModelError::Input {
            name: "image",
            expected: "a non-empty batch [B, 3, H, W]".into(),
            found: shape_str(image.dims()),
        });
    }
    check_dims("image", image, &[b, 3, cfg.image.height, cfg.image.width])?;
    Ok(b)
}

/// The 0-based branch of each sample from RoadOption commands 1..=branches.
fn command_branches(command: &Tensor, b: usize, branches: usize) -> Result<Vec<usize>, ModelError> {
    let bad = |found: String| ModelError::Input {
        name: "command",
        expected: format!("[{b}] navigation commands in 1..={branches}"),
        found,
    };
    if command.dims() != [b] {
        return Err(bad(shape_str(command.dims())));
    }
    let values = command.to_dtype(DType::F64)?.to_vec1::<f64>()?;
    values
        .iter()
        .map(|&c| {
            if c.fract() == 0.0 && c >= 1.0 && c <= branches as f64 {
                Ok(c as usize - 1)
            } else {
                Err(bad(format!("value {c}")))
            }
        })
        .collect()
}
