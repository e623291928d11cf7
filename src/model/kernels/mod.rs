//! Our own CPU kernels for the driving model, as candle custom ops with their
//! backward passes: convolution (im2col + GEMM, both gradients), training-mode batch
//! norm (optionally fused with the ReLU after it), the residual add + ReLU, the
//! stem's 3×3/2 max-pool, the fusion's block mean and upsampled add, layer norm,
//! softmax, a bias or embedding added over leading axes, dropout's mask; and a fused
//! AdamW step.
//!
//! Why: a compact TAT-CT training step (batch 16, 128×128, 2 cores) spent most of its
//! time in candle 0.11.1's convolutions: its `conv_transpose2d` (the input gradient
//! of every convolution) is a direct loop of `c_in`-long dot products, its kernel
//! gradient re-runs the tiled forward on transposed tensors, and its batch norm is
//! a dozen element-wise passes forward and as many backward (`tat-sumo bench model`
//! measured candle 14–17× slower than PyTorch's training on the same graph before
//! these kernels, 3.5 against 60 samples/s for compact TAT-CT; with them 66 against
//! 81, and 13 with candle's own ops under the same process settings: README
//! "Speed of the model on the CPU").
//!
//! The element-wise loops are compiled for AVX-512 and AVX2 + FMA besides baseline
//! x86-64 and picked at run time (`multiversion`), as gemm picks its kernels, so the
//! binary runs on any x86-64 CPU.
//!
//! Every op here takes `f32` tensors on the CPU, NCHW, and is tested against
//! candle's own ops (values and gradients) in this module's tests; the callers
//! ([`conv2d`], [`add_relu`], …) fall back to candle's ops for any other dtype or
//! device, or when [`set_enabled`]`(false)`.

mod adamw;
mod bias;
mod conv;
mod dropout;
mod grid;
mod layer_norm;
mod norm;
mod pool;
mod softmax;

pub use adamw::AdamW;
pub use bias::add_rows;
pub use conv::{conv2d, conv2d_bias_act};
pub use dropout::mul_mask;
pub use grid::{add_upsampled, block_mean};
pub use layer_norm::layer_norm;
pub use norm::{add_relu, batch_norm_train, BatchStats};
pub use pool::max_pool_3x3_s2_p1_nonneg;
pub use softmax::softmax_last;

use std::sync::atomic::{AtomicBool, Ordering};

use candle_core::{CpuStorage, DType, Device, Layout, Result, Tensor};

static ENABLED: AtomicBool = AtomicBool::new(true);

/// Turns our kernels off (candle's own ops everywhere, the graph as before them) or
/// on again, for the whole process: `tat-sumo bench model` measures both.
pub fn set_enabled(on: bool) {
    ENABLED.store(on, Ordering::Relaxed);
}

pub fn enabled() -> bool {
    ENABLED.load(Ordering::Relaxed)
}

/// Runs `f` (a forward pass, a training step) on a thread of the pool our kernels
/// and candle's GEMMs use, so that their parallel loops start from inside the pool
/// (the calling thread takes a share of the work, no cross-pool wake-up and sleep
/// per op). Interleaved compact training steps on this machine: median 503 ms
/// inside, 554 ms outside.
pub fn on_pool<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    candle_core::utils::with_threadpool(f)
}

/// Whether our kernels apply: enabled, `f32` on the CPU.
fn ours(t: &Tensor) -> bool {
    enabled() && t.dtype() == DType::F32 && matches!(t.device(), Device::Cpu)
}

/// The `f32` data of a contiguous storage, from its layout's offset.
fn slice<'a>(s: &'a CpuStorage, l: &Layout, what: &str) -> Result<&'a [f32]> {
    let data = s.as_slice::<f32>()?;
    match l.contiguous_offsets() {
        Some((a, b)) => Ok(&data[a..b]),
        None => candle_core::bail!("{what}: input is not contiguous"),
    }
}

/// Fewest elements worth sharing with another thread: below it a loop runs on the
/// calling thread (waking a sleeping worker costs more than such work).
const PAR_MIN: usize = 1 << 15;

/// Rayon's `with_min_len` for items of `per_item` elements each.
fn min_items(per_item: usize) -> usize {
    (PAR_MIN / per_item.max(1)).max(1)
}

/// Threads of the pool our kernels run on (rayon's global pool, as candle's own
/// convolutions).
fn threads() -> usize {
    rayon::current_num_threads().max(1)
}

#[cfg(test)]
pub(crate) mod test_util {
    use candle_core::Tensor;

    /// The gradients of Σ ours·w and Σ theirs·w for one random weighting w of the
    /// outputs: a backward pass of ours to compare with candle's for the same output
    /// gradient.
    pub(crate) fn weighted_grads(
        ours: &Tensor,
        theirs: &Tensor,
    ) -> (
        candle_core::backprop::GradStore,
        candle_core::backprop::GradStore,
    ) {
        let wts = Tensor::rand(-1f32, 1f32, ours.shape(), ours.device()).unwrap();
        let grads = |t: &Tensor| (t * &wts).unwrap().sum_all().unwrap().backward().unwrap();
        (grads(ours), grads(theirs))
    }

    /// The largest absolute difference, relative to the larger magnitude (at least 1).
    pub(crate) fn rel_diff(a: &Tensor, b: &Tensor) -> f32 {
        assert_eq!(a.dims(), b.dims());
        let a = a.flatten_all().unwrap().to_vec1::<f32>().unwrap();
        let b = b.flatten_all().unwrap().to_vec1::<f32>().unwrap();
        let scale = a.iter().chain(&b).fold(1f32, |m, v| m.max(v.abs()));
        a.iter()
            .zip(&b)
            .fold(0f32, |m, (x, y)| m.max((x - y).abs()))
            / scale
    }
}
