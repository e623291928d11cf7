//! The fusion's trips between stage maps and the anchor grid: the block average
//! (`AdaptiveAvgPool2d` for sides that are multiples of the grid) and the nearest
//! upsampling added back onto the map, as single passes both ways.
//!
//! The broadcast-based upsampling they replace has a backward that sums over two
//! strided axes of the whole map, and with candle's `avg_pool2d` the fusion's
//! backward took 150 ms of a 550 ms compact training step (batch 16, measured
//! against the trunks alone).

use candle_core::{CpuStorage, CustomOp1, CustomOp2, Layout, Result, Shape, Tensor};
use rayon::prelude::*;

use super::{min_items, ours, slice};

/// Block sizes of one map/grid pair.
#[derive(Clone, Copy, Debug)]
struct Blocks {
    /// Batch × channels.
    planes: usize,
    gh: usize,
    gw: usize,
    fh: usize,
    fw: usize,
}

impl Blocks {
    fn map_len(&self) -> usize {
        self.gh * self.fh * self.gw * self.fw
    }

    fn grid_len(&self) -> usize {
        self.gh * self.gw
    }

    /// `f(grid index, map row slice of one block row)` over a plane.
    fn for_each_block_row(&self, mut f: impl FnMut(usize, usize, usize)) {
        let w = self.gw * self.fw;
        for y in 0..self.gh * self.fh {
            for gx in 0..self.gw {
                f((y / self.fh) * self.gw + gx, y * w + gx * self.fw, self.fw);
            }
        }
    }
}

/// `map [B, C, gh·fh, gw·fw] → [B, C, gh, gw]`, the mean of each block.
struct BlockMean {
    gh: usize,
    gw: usize,
}

fn map_blocks(l: &Layout, gh: usize, gw: usize) -> Result<Blocks> {
    let (b, c, h, w) = l.shape().dims4()?;
    if gh == 0 || gw == 0 || h % gh != 0 || w % gw != 0 {
        candle_core::bail!("a {h}×{w} map does not divide into {gh}×{gw} blocks")
    }
    Ok(Blocks {
        planes: b * c,
        gh,
        gw,
        fh: h / gh,
        fw: w / gw,
    })
}

impl CustomOp1 for BlockMean {
    fn name(&self) -> &'static str {
        "tat-block-mean"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let bl = map_blocks(l, self.gh, self.gw)?;
        let x = slice(s, l, "block mean")?;
        let scale = 1.0 / (bl.fh * bl.fw) as f32;
        let mut y = vec![0f32; bl.planes * bl.grid_len()];
        y.par_chunks_mut(bl.grid_len())
            .zip(x.par_chunks(bl.map_len()))
            .with_min_len(min_items(bl.map_len()))
            .for_each(|(y, x)| {
                bl.for_each_block_row(|gi, start, len| {
                    y[gi] += x[start..start + len].iter().sum::<f32>();
                });
                for v in y.iter_mut() {
                    *v *= scale;
                }
            });
        let (b, c, _, _) = l.shape().dims4()?;
        Ok((CpuStorage::F32(y), Shape::from((b, c, self.gh, self.gw))))
    }

    fn bwd(&self, x: &Tensor, _y: &Tensor, dy: &Tensor) -> Result<Option<Tensor>> {
        let (_, _, h, w) = x.dims4()?;
        let scale = 1.0 / ((h / self.gh) * (w / self.gw)) as f64;
        let up = Tensor::zeros(x.shape(), x.dtype(), x.device())?
            .apply_op2_no_bwd(&dy.contiguous()?, &AddUpsampled)?;
        Ok(Some((up * scale)?))
    }
}

/// `(map [B, C, gh·fh, gw·fw], grid [B, C, gh, gw]) → map + grid repeated over each
/// block`.
struct AddUpsampled;

impl CustomOp2 for AddUpsampled {
    fn name(&self) -> &'static str {
        "tat-add-upsampled"
    }

    fn cpu_fwd(
        &self,
        ms: &CpuStorage,
        ml: &Layout,
        gs: &CpuStorage,
        gl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let (_, _, gh, gw) = gl.shape().dims4()?;
        let bl = map_blocks(ml, gh, gw)?;
        if gl.shape().dims()[..2] != ml.shape().dims()[..2] {
            candle_core::bail!("add_upsampled: map {:?}, grid {:?}", ml.shape(), gl.shape())
        }
        let map = slice(ms, ml, "add_upsampled map")?;
        let grid = slice(gs, gl, "add_upsampled grid")?;
        let mut y = map.to_vec();
        y.par_chunks_mut(bl.map_len())
            .zip(grid.par_chunks(bl.grid_len()))
            .with_min_len(min_items(bl.map_len()))
            .for_each(|(y, g)| {
                bl.for_each_block_row(|gi, start, len| {
                    for v in &mut y[start..start + len] {
                        *v += g[gi];
                    }
                });
            });
        Ok((CpuStorage::F32(y), ml.shape().clone()))
    }

    fn bwd(
        &self,
        _map: &Tensor,
        grid: &Tensor,
        _y: &Tensor,
        dy: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>)> {
        let (_, _, gh, gw) = grid.dims4()?;
        let (_, _, h, w) = dy.dims4()?;
        // The block sums: block means times the block size.
        let sums = (dy.contiguous()?.apply_op1_no_bwd(&BlockMean { gh, gw })?
            * ((h / gh) * (w / gw)) as f64)?;
        Ok((Some(dy.clone()), Some(sums)))
    }
}

/// `AdaptiveAvgPool2d((gh, gw))` of a map whose sides are multiples of the grid.
pub fn block_mean(map: &Tensor, gh: usize, gw: usize) -> Result<Tensor> {
    if !ours(map) {
        let (_, _, h, w) = map.dims4()?;
        return map.avg_pool2d((h / gh, w / gw));
    }
    map.contiguous()?.apply_op1(BlockMean { gh, gw })
}

/// `map + upsample_nearest(grid)` to the map's size (sides multiples of the grid's).
pub fn add_upsampled(map: &Tensor, grid: &Tensor) -> Result<Tensor> {
    if !ours(map) || !ours(grid) {
        let (_, _, h, w) = map.dims4()?;
        let (_, _, gh, gw) = grid.dims4()?;
        // Broadcasts: candle has no backward for upsample_nearest2d at any factor.
        let (b, c) = (grid.dim(0)?, grid.dim(1)?);
        let (fh, fw) = (h / gh, w / gw);
        let up = grid
            .reshape((b, c, gh, 1, gw, 1))?
            .broadcast_as((b, c, gh, fh, gw, fw))?
            .reshape((b, c, h, w))?;
        return map + up;
    }
    map.contiguous()?
        .apply_op2(&grid.contiguous()?, AddUpsampled)
}

#[cfg(test)]
mod tests {
    use candle_core::{Device, Var};

    use super::super::test_util::rel_diff;
    use super::*;

    #[test]
    fn match_candle_pool_and_broadcast_upsampling_with_gradients() {
        let dev = Device::Cpu;
        for (h, w, gh, gw) in [(8, 8, 4, 4), (6, 9, 2, 3), (4, 4, 4, 4), (4, 6, 1, 1)] {
            let map = Var::rand(-1f32, 1f32, (2, 3, h, w), &dev).unwrap();
            let grid = Var::rand(-1f32, 1f32, (2, 3, gh, gw), &dev).unwrap();
            let (fh, fw) = (h / gh, w / gw);
            let ours = block_mean(map.as_tensor(), gh, gw).unwrap();
            let theirs = map.as_tensor().avg_pool2d((fh, fw)).unwrap();
            assert!(rel_diff(&ours, &theirs) < 1e-6, "{h}×{w}: pool");
            let up = grid
                .as_tensor()
                .reshape((2, 3, gh, 1, gw, 1))
                .unwrap()
                .broadcast_as((2, 3, gh, fh, gw, fw))
                .unwrap()
                .reshape((2, 3, h, w))
                .unwrap();
            let ours_up = add_upsampled(map.as_tensor(), grid.as_tensor()).unwrap();
            let theirs_up = (map.as_tensor() + up).unwrap();
            assert!(rel_diff(&ours_up, &theirs_up) < 1e-6, "{h}×{w}: upsample");
            // Gradients of both through a weighted sum.
            let wp = Tensor::rand(-1f32, 1f32, (2, 3, gh, gw), &dev).unwrap();
            let wu = Tensor::rand(-1f32, 1f32, (2, 3, h, w), &dev).unwrap();
            let loss = |p: Tensor, u: Tensor| {
                ((p * &wp).unwrap().sum_all().unwrap() + (u * &wu).unwrap().sum_all().unwrap())
                    .unwrap()
                    .backward()
                    .unwrap()
            };
            let go = loss(ours, ours_up);
            let gt = loss(theirs, theirs_up);
            for v in [&map, &grid] {
                let (a, e) = (
                    go.get(v.as_tensor()).unwrap(),
                    gt.get(v.as_tensor()).unwrap(),
                );
                assert!(rel_diff(a, e) < 1e-5, "{h}×{w}: gradient");
            }
        }
    }
}
