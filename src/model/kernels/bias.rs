//! A tensor plus a smaller one repeated over its leading axes: a linear layer's
//! bias `[out]` over `[B, T, out]`, a learned position embedding `[1, T, C]` over
//! `[B, T, C]`.
//!
//! Why: candle's `broadcast_add` takes the second operand's gradient with
//! `sum_keepdim` over the leading axes, a strided reduction that ran at about
//! 150 M elements/s here (1.8 ms for one `[16, 32, 512]` bias gradient, a few
//! hundredths of that as the row sum below); the compact model's linear layers
//! spent a twentieth of a training step in it.

use candle_core::{CpuStorage, CustomOp1, CustomOp2, Layout, Result, Shape, Tensor};

use super::{ours, slice};

/// `x + p`, with `p`'s elements repeated over `x`'s leading axes. `p`'s shape, less
/// its leading 1s, must be the end of `x`'s (`[C]` or `[1, T, C]` for `[B, T, C]`);
/// other shapes take candle's `broadcast_add`.
pub fn add_rows(x: &Tensor, p: &Tensor) -> Result<Tensor> {
    let pd = p.dims();
    let lead = pd.iter().take_while(|&&d| d == 1).count();
    let tail = &pd[lead..];
    let xd = x.dims();
    let fits = tail.len() <= xd.len() && xd[xd.len() - tail.len()..] == *tail;
    if !(fits && ours(x) && ours(p)) || pd.len() > xd.len() {
        return x.broadcast_add(p);
    }
    x.contiguous()?.apply_op2(&p.contiguous()?, AddRows)
}

/// `(x [R, L], p [L]) → x + p` on each row, over the flat data.
struct AddRows;

impl CustomOp2 for AddRows {
    fn name(&self) -> &'static str {
        "tat-add-rows"
    }

    fn cpu_fwd(
        &self,
        xs: &CpuStorage,
        xl: &Layout,
        ps: &CpuStorage,
        pl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let x = slice(xs, xl, "add_rows")?;
        let p = slice(ps, pl, "add_rows operand")?;
        if p.is_empty() || x.len() % p.len() != 0 {
            candle_core::bail!("add_rows: {:?} over {:?}", pl.shape(), xl.shape())
        }
        let mut y = x.to_vec();
        for row in y.chunks_exact_mut(p.len()) {
            for (v, b) in row.iter_mut().zip(p) {
                *v += b;
            }
        }
        Ok((CpuStorage::F32(y), xl.shape().clone()))
    }

    fn bwd(
        &self,
        x: &Tensor,
        p: &Tensor,
        _y: &Tensor,
        dy: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>)> {
        let dy = dy.contiguous()?;
        let dp = dy
            .apply_op1_no_bwd(&RowSum {
                len: p.elem_count(),
            })?
            .reshape(p.shape())?;
        let dx = x.track_op().then(|| dy.clone());
        Ok((dx, Some(dp)))
    }
}

/// `[R, len] → [len]`, the sum of the rows.
struct RowSum {
    len: usize,
}

impl CustomOp1 for RowSum {
    fn name(&self) -> &'static str {
        "tat-row-sum"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = slice(s, l, "row sum")?;
        if self.len == 0 || x.len() % self.len != 0 {
            candle_core::bail!("row sum: rows of {} in {:?}", self.len, l.shape())
        }
        let mut sum = vec![0f32; self.len];
        for row in x.chunks_exact(self.len) {
            for (a, v) in sum.iter_mut().zip(row) {
                *a += v;
            }
        }
        Ok((CpuStorage::F32(sum), Shape::from(self.len)))
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_util::{rel_diff, weighted_grads};
    use super::*;
    use candle_core::{Device, Var};

    #[test]
    fn add_rows_matches_broadcast_add_with_gradients() {
        let dev = Device::Cpu;
        for (xs, ps) in [
            (vec![4usize, 3, 5], vec![5usize]),
            (vec![4, 3, 5], vec![1, 3, 5]),
            (vec![6, 5], vec![1, 5]),
        ] {
            let x =
                Var::from_tensor(&Tensor::randn(0f32, 1., xs.as_slice(), &dev).unwrap()).unwrap();
            let p =
                Var::from_tensor(&Tensor::randn(0f32, 1., ps.as_slice(), &dev).unwrap()).unwrap();
            let ours = add_rows(&x, &p).unwrap();
            let theirs = x.broadcast_add(&p).unwrap();
            assert!(rel_diff(&ours, &theirs) < 1e-6, "{xs:?} + {ps:?}");
            let (go, gt) = weighted_grads(&ours, &theirs);
            for v in [&x, &p] {
                let d = rel_diff(go.get(v).unwrap(), gt.get(v).unwrap());
                assert!(d < 1e-5, "{xs:?} + {ps:?}: gradient differs by {d}");
            }
        }
    }

    #[test]
    fn add_rows_takes_broadcast_add_for_other_shapes() {
        let dev = Device::Cpu;
        let x = Tensor::randn(0f32, 1., (4, 3, 5), &dev).unwrap();
        // [4, 1, 5] repeats over the middle axis, not the leading ones.
        let p = Tensor::randn(0f32, 1., (4, 1, 5), &dev).unwrap();
        let ours = add_rows(&x, &p).unwrap();
        assert!(rel_diff(&ours, &x.broadcast_add(&p).unwrap()) < 1e-6);
        assert!(add_rows(
            &x,
            &Tensor::zeros(4, candle_core::DType::F32, &dev).unwrap()
        )
        .is_err());
    }
}
