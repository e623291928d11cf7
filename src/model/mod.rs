//! The driving models in candle: ResNet trunks, the Transfuser fusion backbone, the
//! TAT decoder (Du, Zhao, Cheng 2023, `paper/TAT.md`) in its CT, RT and TET forms,
//! and the baselines it is measured against (Transfuser/AIM's GRU decoder, CILRS);
//! serde configs with presets; safetensors I/O.
//!
//! This module depends on candle and serde only, not on the rest of the crate: it
//! takes tensors and returns tensors. Conventions, stated once:
//! - Tensors are batch-first, `f32`; maps are `[B, C, H, W]`, token sequences
//!   `[B, T, C]`.
//! - The image is RGB in [0, 1] (normalised with ImageNet's mean/std inside); the
//!   LiDAR input is the BEV histogram already scaled to [0, 1].
//! - Target points and waypoints are in the **ego frame: x forward, y left, metres**;
//!   waypoints are 0.5 s apart (TAT.md). (Transfuser's own code uses other frames;
//!   converting is the data pipeline's job, not the model's.)
//! - Parameter names follow the PyTorch modules they mirror (torchvision's ResNet,
//!   Transfuser's `encoder.*`, `nn.MultiheadAttention`, `nn.GRUCell`, …) so that
//!   state dicts exported from PyTorch load by name.
//!
//! - [`config`]: [`ModelConfig`] and its presets `paper` and `compact`.
//! - [`resnet`]: ResNet18/34 trunks with per-stage outputs and any input channels.
//! - [`fusion`]: Transfuser's GPT fusion at four scales.
//! - [`decoder`]: the TAT decoder.
//! - [`gru`], [`cilrs`]: the baselines.
//! - [`driving`]: [`DrivingModel`], backbone + decoder behind one `forward`.
//! - [`weights`]: save/load a model directory (safetensors + config JSON).
//! - [`flops`]: the forward cost counted from a config.
//! - [`overrides`]: a partial config merged over a preset (`train --config`).
//!
//! ```
//! use candle_core::{Device, Tensor};
//! use tat_sumo::model::{DrivingModel, ModelConfig, Mode};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let dev = Device::Cpu;
//! let mut cfg = ModelConfig::compact();
//! cfg.image.height = 64; // smaller than the preset, to keep the example fast
//! cfg.image.width = 64;
//! cfg.lidar.height = 64;
//! cfg.lidar.width = 64;
//! cfg.backbone.gpt.vert_anchors = 2;
//! cfg.backbone.gpt.horz_anchors = 2;
//! let (model, _varmap) = DrivingModel::init(&cfg, &dev, 42)?;
//! let image = Tensor::zeros((1, 3, 64, 64), candle_core::DType::F32, &dev)?;
//! let lidar = Tensor::zeros((1, 2, 64, 64), candle_core::DType::F32, &dev)?;
//! let target = Tensor::new(&[[20f32, 5.0]], &dev)?;
//! let waypoints = model.waypoints(&image, Some(&lidar), &target, Mode::Eval)?;
//! assert_eq!(waypoints.dims(), [1, 4, 2]);
//! # Ok(())
//! # }
//! ```

pub mod cilrs;
pub mod config;
pub mod decoder;
pub mod driving;
mod error;
pub mod flops;
pub mod fusion;
pub mod gru;
pub mod kernels;
mod layers;
pub mod overrides;
pub mod resnet;
pub mod state_head;
pub mod weights;

#[cfg(test)]
mod tests;

pub use cilrs::Controls;
pub use config::{
    Activation, BackboneKind, DecoderKind, FeatureFusion, MemoryPe, ModelConfig, PRESETS,
};
pub use decoder::{TatDecoder, TatMode};
pub use driving::{DrivingModel, Mode, ModelInputs, Prediction};
pub use error::ModelError;
pub use flops::{forward_flops, FlopCount};
pub use weights::{load, save};

/// Runs candle's element-wise CPU ops on the calling thread (`CANDLE_NUM_THREADS=1`)
/// unless the environment says otherwise; convolutions, GEMMs and our kernels keep
/// rayon's pool of all (physical) cores, whose count goes into `RAYON_NUM_THREADS`
/// unless set. Call before any tensor op (first thing in `main`).
///
/// Why: candle 0.11.1 splits every element-wise op of ≥ 64 Ki elements over a
/// pool whose threads spin-wait for work and for each other. On 2 cores shared with
/// other work (and with rayon's threads) a compact TAT-CT training step spent a
/// third of its samples in that spin (`BarrierGuard::drop`); `tat-sumo bench model`
/// measured 9.6–11.5 samples/s with the pool and 25.4–26.5 without it
/// (batch-1 forward 23–36 ms against 15–17 ms), interleaved runs on this machine.
///
/// It also tells glibc's allocator to keep freed memory for reuse (no `mmap` per
/// buffer up to 32 MiB, no trimming): every op allocates its output afresh, and a
/// fresh mapping costs a page fault per 4 KiB and the kernel zeroing it. Page faults
/// were 6 % of a compact training step; with these settings the step took 7–8 %
/// less (interleaved runs, both decoders).
pub fn init_cpu_threads() {
    if std::env::var_os("CANDLE_NUM_THREADS").is_none() {
        // Edition 2021: set_var is safe; called before any thread is started.
        std::env::set_var("CANDLE_NUM_THREADS", "1");
    }
    if std::env::var_os("RAYON_NUM_THREADS").is_none() {
        // The count candle picks by default (physical cores), fixed once: without
        // the variable candle counts them afresh on every matmul, parsing
        // /proc/cpuinfo (2 % of a compact training step).
        let n = candle_core::utils::get_num_threads();
        std::env::set_var("RAYON_NUM_THREADS", n.to_string());
    }
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes allocator parameters; called before other threads.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, i32::MAX);
        libc::mallopt(libc::M_TOP_PAD, 64 << 20);
    }
}
