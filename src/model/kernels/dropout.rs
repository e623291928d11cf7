//! `x · mask` for a constant mask (inverted dropout's 0 or 1/(1 − p) per element),
//! whose backward pass is `dy · mask` alone.
//!
//! Why: candle's `mul` takes the gradient of both operands in its backward pass, the
//! constant mask's too: per dropout a product, a zero tensor and a sum, all wasted,
//! beside building the mask as a tensor and the product forward.

use std::sync::Arc;

use candle_core::{CpuStorage, CustomOp1, Layout, Result, Shape, Tensor};

use super::{ours, slice};

/// `x · mask`, `mask` in `x`'s (row-major) element order.
pub fn mul_mask(x: &Tensor, mask: Vec<f32>) -> Result<Tensor> {
    if mask.len() != x.elem_count() {
        candle_core::bail!("mul_mask: {} mask values for {:?}", mask.len(), x.shape())
    }
    if !ours(x) {
        let mask = Tensor::from_vec(mask, x.shape(), x.device())?.to_dtype(x.dtype())?;
        return x * mask;
    }
    x.contiguous()?.apply_op1(MulMask {
        mask: Arc::new(mask),
    })
}

struct MulMask {
    mask: Arc<Vec<f32>>,
}

impl CustomOp1 for MulMask {
    fn name(&self) -> &'static str {
        "tat-mul-mask"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = slice(s, l, "mul_mask")?;
        if x.len() != self.mask.len() {
            candle_core::bail!(
                "mul_mask: {} mask values for {:?}",
                self.mask.len(),
                l.shape()
            )
        }
        let y = x.iter().zip(self.mask.iter()).map(|(a, m)| a * m).collect();
        Ok((CpuStorage::F32(y), l.shape().clone()))
    }

    fn bwd(&self, _x: &Tensor, _y: &Tensor, dy: &Tensor) -> Result<Option<Tensor>> {
        let back = MulMask {
            mask: self.mask.clone(),
        };
        Ok(Some(dy.contiguous()?.apply_op1_no_bwd(&back)?))
    }
}

#[cfg(test)]
mod tests {
    use candle_core::{Device, Var};

    use super::super::test_util::{rel_diff, weighted_grads};
    use super::*;

    #[test]
    fn matches_candle_mul_values_and_gradient() {
        let dev = Device::Cpu;
        let x = Var::rand(-1f32, 1f32, (3, 4, 5), &dev).unwrap();
        let mask: Vec<f32> = (0..60)
            .map(|i| if i % 3 == 0 { 0.0 } else { 1.25 })
            .collect();
        let ours = mul_mask(&x, mask.clone()).unwrap();
        let m = Tensor::from_vec(mask, (3, 4, 5), &dev).unwrap();
        let theirs = (x.as_tensor() * &m).unwrap();
        // The same products, bit for bit.
        assert_eq!(rel_diff(&ours, &theirs), 0.0);
        let (go, gt) = weighted_grads(&ours, &theirs);
        assert_eq!(rel_diff(go.get(&x).unwrap(), gt.get(&x).unwrap()), 0.0);
        assert!(mul_mask(&x, vec![1.0; 59]).is_err());
    }
}
