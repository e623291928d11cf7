//! 2-D convolution without bias or groups (the ResNets' only kind), as im2col +
//! GEMM with the `gemm` crate candle itself uses, forward and backward.
//!
//! Per sample, with `K = c_in·kh·kw` and `N = oh·ow`:
//! - forward: `col [K, N] = im2col(x)`, `y [c_out, N] = W [c_out, K] · col`;
//! - weight gradient: `dW += dy · colᵀ`, summed over the batch;
//! - input gradient: `dcol = Wᵀ · dy`, `dx = col2im(dcol)`.
//!
//! Samples are spread over the pool's threads (each with its own column buffer and
//! its own `dW` accumulator, summed at the end); a batch smaller than the pool runs
//! its GEMMs multi-threaded instead. Where a sample's matrices are thin (the deep
//! stages) several samples' columns go side by side into one GEMM.

use std::cell::RefCell;
use std::ops::Range;

use candle_core::{CpuStorage, CustomOp2, CustomOp3, Layout, Result, Shape, Tensor};
use gemm::Parallelism;
use multiversion::multiversion;
use rayon::prelude::*;

use super::{ours, slice, threads};

/// Sizes of one convolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Geom {
    b: usize,
    c_in: usize,
    h: usize,
    w: usize,
    c_out: usize,
    kh: usize,
    kw: usize,
    stride: usize,
    pad: usize,
    oh: usize,
    ow: usize,
}

impl Geom {
    fn new(x: &Layout, k: &Layout, stride: usize, pad: usize) -> Result<Self> {
        let (b, c_in, h, w) = x.shape().dims4()?;
        let (c_out, kc, kh, kw) = k.shape().dims4()?;
        if kc != c_in {
            candle_core::bail!("conv2d: input has {c_in} channels, the kernel {kc}")
        }
        if h + 2 * pad < kh || w + 2 * pad < kw || stride == 0 {
            candle_core::bail!("conv2d: a {kh}×{kw} kernel does not fit a {h}×{w} input")
        }
        Ok(Self {
            b,
            c_in,
            h,
            w,
            c_out,
            kh,
            kw,
            stride,
            pad,
            oh: (h + 2 * pad - kh) / stride + 1,
            ow: (w + 2 * pad - kw) / stride + 1,
        })
    }

    fn k(&self) -> usize {
        self.c_in * self.kh * self.kw
    }

    fn n(&self) -> usize {
        self.oh * self.ow
    }

    fn x_len(&self) -> usize {
        self.c_in * self.h * self.w
    }

    fn y_len(&self) -> usize {
        self.c_out * self.n()
    }

    /// Samples whose column matrices go side by side into one GEMM: as many as keep
    /// the group's column matrix near 1 MiB. The deep stages' per-sample matrices
    /// are thin (a 4×4 map: N = 16), and one GEMM over a group is much faster than
    /// a GEMM each; the early stages' are wide enough alone. At most a thread's
    /// share of the batch, so that every thread gets work.
    fn group(&self) -> usize {
        const COL_FLOATS: usize = 1 << 18;
        let share = self.b.div_ceil(threads()).max(1);
        (COL_FLOATS / (self.k() * self.n()).max(1)).clamp(1, share)
    }
}

/// A sample's input with each row's columns regrouped by their phase modulo the
/// stride (`[c_in, h, stride, wp]`, `wp = ⌈w / stride⌉`): a strided convolution's
/// column gathers become contiguous copies (the stem's 7×7/2 im2col took a tenth
/// of a training step as strided element copies).
struct Phased<'a> {
    data: &'a [f32],
    /// Row length of the regrouped rows: `stride · wp`.
    row: usize,
    wp: usize,
}

impl Geom {
    fn wp(&self) -> usize {
        self.w.div_ceil(self.stride)
    }

    /// Columns `j` of phase `ph` that exist: `j·s + ph < w`.
    fn phase_len(&self, ph: usize) -> usize {
        if ph < self.w {
            (self.w - ph).div_ceil(self.stride)
        } else {
            0
        }
    }

    /// For kernel column `kx`: the phase it reads, the offset `d` (input phase column
    /// = ox + d) and the output columns `lo..hi` that fall inside the image.
    fn col_map(&self, kx: usize) -> (usize, isize, usize, usize) {
        let q = kx as isize - self.pad as isize;
        let s = self.stride as isize;
        let (ph, d) = (q.rem_euclid(s) as usize, q.div_euclid(s));
        let len = self.phase_len(ph) as isize;
        let lo = (-d).max(0) as usize;
        let hi = (len - d).clamp(0, self.ow as isize) as usize;
        (ph, d, lo.min(hi), hi)
    }

    /// Whether output rows are as long as input rows at stride 1 (a "same"
    /// convolution): then a kernel tap's rows are one contiguous run in both.
    fn same_rows(&self) -> bool {
        self.stride == 1 && self.ow == self.w
    }

    /// At stride 1, the output rows `y0..y1` whose input row for kernel row `ky`
    /// is inside the image.
    fn valid_rows(&self, ky: usize) -> (usize, usize) {
        let y0 = self.pad.saturating_sub(ky).min(self.oh);
        let y1 = (self.h + self.pad).saturating_sub(ky).min(self.oh);
        (y0, y1.max(y0))
    }

    /// [`Self::col_map`] of every kernel column (the same for every channel and row;
    /// its divisions were a fiftieth of a training step inside the loops).
    fn col_maps(&self) -> Vec<(usize, isize, usize, usize)> {
        (0..self.kw).map(|kx| self.col_map(kx)).collect()
    }
}

/// `x [c_in, h, w]` regrouped by column phase into `buf` (stride 1: `x` itself).
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn phased<'a>(g: &Geom, x: &'a [f32], buf: &'a mut Vec<f32>) -> Phased<'a> {
    let s = g.stride;
    if s == 1 {
        return Phased {
            data: x,
            row: g.w,
            wp: g.w,
        };
    }
    let wp = g.wp();
    let row = s * wp;
    let buf = at_least(buf, g.c_in * g.h * row);
    for (src, dst) in x.chunks_exact(g.w).zip(buf.chunks_exact_mut(row)) {
        for ph in 0..s.min(g.w) {
            for (o, v) in dst[ph * wp..].iter_mut().zip(src[ph..].iter().step_by(s)) {
                *o = *v;
            }
        }
    }
    Phased { data: buf, row, wp }
}

/// Columns `off..off + N` of `col [K, ld]`: the column matrix of one sample
/// `x [c_in, h, w]`.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn im2col(g: &Geom, x: &[f32], scratch: &mut Vec<f32>, col: &mut [f32], ld: usize, off: usize) {
    let n = g.n();
    let (s, p) = (g.stride, g.pad);
    let xp = phased(g, x, scratch);
    let maps = g.col_maps();
    let same = g.same_rows();
    let mut r = 0;
    for ci in 0..g.c_in {
        let plane = &xp.data[ci * g.h * xp.row..(ci + 1) * g.h * xp.row];
        for ky in 0..g.kh {
            for &(ph, d, lo, hi) in &maps {
                let dst = &mut col[r * ld + off..r * ld + off + n];
                r += 1;
                if same {
                    let (y0, y1) = g.valid_rows(ky);
                    let ow = g.ow;
                    if lo >= hi || y0 >= y1 {
                        dst.fill(0.0);
                        continue;
                    }
                    dst[..y0 * ow].fill(0.0);
                    dst[y1 * ow..].fill(0.0);
                    // One copy across the valid rows; the columns it wraps into
                    // (outside lo..hi) are zeroed after.
                    let (a, b) = (y0 * ow + lo, (y1 - 1) * ow + hi);
                    let s0 = (y0 + ky - p) * g.w + (lo as isize + d) as usize;
                    dst[a..b].copy_from_slice(&plane[s0..s0 + b - a]);
                    zero_outside(dst, ow, y0..y1, lo..hi);
                    continue;
                }
                for oy in 0..g.oh {
                    let out = &mut dst[oy * g.ow..(oy + 1) * g.ow];
                    let iy = (oy * s + ky) as isize - p as isize;
                    if iy < 0 || iy >= g.h as isize || lo >= hi {
                        out.fill(0.0);
                        continue;
                    }
                    let start = iy as usize * xp.row + ph * xp.wp;
                    let src = &plane[start..start + xp.wp];
                    out[..lo].fill(0.0);
                    out[hi..].fill(0.0);
                    let j0 = (lo as isize + d) as usize;
                    out[lo..hi].copy_from_slice(&src[j0..j0 + hi - lo]);
                }
            }
        }
    }
}

/// Zeroes the columns outside `cols` of rows `rows` of `m` (rows of `ow`).
fn zero_outside(m: &mut [f32], ow: usize, rows: Range<usize>, cols: Range<usize>) {
    for oy in rows {
        let row = &mut m[oy * ow..(oy + 1) * ow];
        row[..cols.start].fill(0.0);
        row[cols.end..].fill(0.0);
    }
}

/// `dx [c_in, h, w] += col2im(dcol)`, from columns `off..off + N` of `dcol [K, ld]`.
#[multiversion(targets("x86_64+avx512f+avx512bw+avx512dq+avx512vl", "x86_64+avx2+fma"))]
fn col2im(
    g: &Geom,
    dcol: &mut [f32],
    ld: usize,
    off: usize,
    scratch: &mut Vec<f32>,
    dx: &mut [f32],
) {
    let n = g.n();
    let (s, p) = (g.stride, g.pad);
    let (row, wp) = if s == 1 {
        (g.w, g.w)
    } else {
        (s * g.wp(), g.wp())
    };
    if s > 1 {
        scratch.clear();
        scratch.resize(g.c_in * g.h * row, 0.0);
    }
    {
        let buf: &mut [f32] = if s == 1 { dx } else { scratch };
        let maps = g.col_maps();
        let same = g.same_rows();
        let mut r = 0;
        for ci in 0..g.c_in {
            let plane = &mut buf[ci * g.h * row..(ci + 1) * g.h * row];
            for ky in 0..g.kh {
                for &(ph, d, lo, hi) in &maps {
                    let src = &mut dcol[r * ld + off..r * ld + off + n];
                    r += 1;
                    if lo >= hi {
                        continue;
                    }
                    if same {
                        let (y0, y1) = g.valid_rows(ky);
                        if y0 >= y1 {
                            continue;
                        }
                        // The columns outside lo..hi fall outside the image: zeroed,
                        // so that one sum across the valid rows adds nothing there.
                        let ow = g.ow;
                        zero_outside(src, ow, y0..y1, lo..hi);
                        let (a, b) = (y0 * ow + lo, (y1 - 1) * ow + hi);
                        let d0 = (y0 + ky - p) * g.w + (lo as isize + d) as usize;
                        for (o, v) in plane[d0..d0 + b - a].iter_mut().zip(&src[a..b]) {
                            *o += *v;
                        }
                        continue;
                    }
                    for oy in 0..g.oh {
                        let iy = (oy * s + ky) as isize - p as isize;
                        if iy < 0 || iy >= g.h as isize {
                            continue;
                        }
                        let start = iy as usize * row + ph * wp;
                        let j0 = (lo as isize + d) as usize;
                        let dst = &mut plane[start + j0..start + j0 + hi - lo];
                        for (dv, v) in dst.iter_mut().zip(&src[oy * g.ow + lo..oy * g.ow + hi]) {
                            *dv += *v;
                        }
                    }
                }
            }
        }
    }
    if s > 1 {
        for (src, dst) in scratch.chunks_exact(row).zip(dx.chunks_exact_mut(g.w)) {
            for ph in 0..s.min(g.w) {
                for (o, v) in dst[ph..].iter_mut().step_by(s).zip(&src[ph * wp..]) {
                    *o += *v;
                }
            }
        }
    }
}

/// `dst [m, n] (+)= lhs [m, k] · rhs [k, n]`, each operand given by its pointer and
/// (row, column) strides; `dst` row-major, or column-major if `dst_col_major`.
#[allow(clippy::too_many_arguments)]
fn matmul(
    m: usize,
    n: usize,
    k: usize,
    dst: &mut [f32],
    dst_col_major: bool,
    accumulate: bool,
    lhs: &[f32],
    lhs_strides: (usize, usize),
    rhs: &[f32],
    rhs_strides: (usize, usize),
    par: Parallelism,
) {
    debug_assert!(dst.len() >= m * n);
    debug_assert!(
        m == 0 || k == 0 || lhs.len() > (m - 1) * lhs_strides.0 + (k - 1) * lhs_strides.1
    );
    debug_assert!(
        k == 0 || n == 0 || rhs.len() > (k - 1) * rhs_strides.0 + (n - 1) * rhs_strides.1
    );
    // SAFETY: the asserted lengths cover every element the strides address; dst is
    // exclusively borrowed and does not alias lhs or rhs.
    unsafe {
        gemm::gemm(
            m,
            n,
            k,
            dst.as_mut_ptr(),
            if dst_col_major { m as isize } else { 1 },
            if dst_col_major { 1 } else { n as isize },
            accumulate,
            lhs.as_ptr(),
            lhs_strides.1 as isize,
            lhs_strides.0 as isize,
            rhs.as_ptr(),
            rhs_strides.1 as isize,
            rhs_strides.0 as isize,
            1.0,
            1.0,
            false,
            false,
            false,
            par,
        )
    }
}

/// GEMM parallelism for a batch of `b`: samples go to threads when there are enough
/// of them, otherwise each GEMM is split.
fn gemm_par(b: usize) -> Parallelism {
    let t = threads();
    if b >= t || t == 1 {
        Parallelism::None
    } else {
        Parallelism::Rayon(t)
    }
}

/// A thread's column matrices and GEMM products, kept for the thread's life: fresh
/// ones per call were zero-filled (megabytes a convolution, a twentieth of a
/// training step) only to be overwritten.
#[derive(Default)]
struct Buffers {
    col: Vec<f32>,
    tmp: Vec<f32>,
    dyg: Vec<f32>,
    scratch: Vec<f32>,
}

thread_local! {
    static BUFFERS: RefCell<Buffers> = RefCell::default();
}

/// Runs `f` with this thread's buffers, or fresh ones where they are lent already
/// (a multi-threaded GEMM's thread may run another convolution's task meanwhile).
fn with_buffers<R>(f: impl FnOnce(&mut Buffers) -> R) -> R {
    BUFFERS.with(|b| match b.try_borrow_mut() {
        Ok(mut b) => f(&mut b),
        Err(_) => f(&mut Buffers::default()),
    })
}

/// The first `len` elements of `v`, which grows (never shrinks) to hold them; their
/// old values are left for the caller to overwrite.
fn at_least(v: &mut Vec<f32>, len: usize) -> &mut [f32] {
    if v.len() < len {
        v.resize(len, 0.0);
    }
    &mut v[..len]
}

/// The forward convolution of a batch, `epilogue` applied to each sample's output
/// `[c_out, oh·ow]` right after its GEMM (while it is still in cache).
fn forward(g: &Geom, x: &[f32], w: &[f32], epilogue: impl Fn(&mut [f32]) + Sync) -> Vec<f32> {
    let g = *g;
    let (k, n) = (g.k(), g.n());
    let mut y = vec![0f32; g.b * g.y_len()];
    let par = gemm_par(g.b);
    let group = g.group();
    y.par_chunks_mut((group * g.y_len()).max(1))
        .zip(x.par_chunks((group * g.x_len()).max(1)))
        .for_each(|(y, x)| {
            with_buffers(|bufs| {
                let Buffers {
                    col, tmp, scratch, ..
                } = bufs;
                let gs = x.len() / g.x_len().max(1);
                let ld = gs * n;
                let col = at_least(col, k * ld);
                for s in 0..gs {
                    let xs = &x[s * g.x_len()..(s + 1) * g.x_len()];
                    im2col(&g, xs, scratch, col, ld, s * n);
                }
                if gs == 1 {
                    matmul(g.c_out, n, k, y, false, false, w, (k, 1), col, (n, 1), par);
                    epilogue(y);
                    return;
                }
                // Y [c_out, gs·N] = W · col, then each sample's columns to its place.
                let tmp = at_least(tmp, g.c_out * ld);
                matmul(
                    g.c_out,
                    ld,
                    k,
                    tmp,
                    false,
                    false,
                    w,
                    (k, 1),
                    col,
                    (ld, 1),
                    par,
                );
                for s in 0..gs {
                    for co in 0..g.c_out {
                        y[s * g.y_len() + co * n..s * g.y_len() + (co + 1) * n]
                            .copy_from_slice(&tmp[co * ld + s * n..co * ld + (s + 1) * n]);
                    }
                }
                for ys in y.chunks_mut(g.y_len().max(1)) {
                    epilogue(ys);
                }
            })
        });
    y
}

/// Per output channel: `y += bias[c]`, then ReLU when asked.
#[multiversion(targets(
    "x86_64+avx512f+avx512bw+avx512cd+avx512dq+avx512vl+avx2+fma",
    "x86_64+avx2+fma"
))]
fn add_bias_act(y: &mut [f32], bias: &[f32], n: usize, relu: bool) {
    for (row, &b) in y.chunks_exact_mut(n.max(1)).zip(bias) {
        if relu {
            row.iter_mut().for_each(|v| *v = (*v + b).max(0.0));
        } else {
            row.iter_mut().for_each(|v| *v += b);
        }
    }
}

/// The forward op of a convolution whose batch norm was folded into it, for
/// inference: `(x, kernel, bias) → act(conv(x, kernel) + bias)`. No backward pass:
/// a folded model is not trained.
struct Conv2dBiasAct {
    stride: usize,
    pad: usize,
    relu: bool,
}

impl CustomOp3 for Conv2dBiasAct {
    fn name(&self) -> &'static str {
        "tat-conv2d-bias-act"
    }

    fn cpu_fwd(
        &self,
        xs: &CpuStorage,
        xl: &Layout,
        ks: &CpuStorage,
        kl: &Layout,
        bs: &CpuStorage,
        bl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let g = Geom::new(xl, kl, self.stride, self.pad)?;
        let x = slice(xs, xl, "conv2d")?;
        let w = slice(ks, kl, "conv2d kernel")?;
        let bias = slice(bs, bl, "conv2d bias")?;
        if bias.len() != g.c_out {
            candle_core::bail!("conv2d: {} biases for {} channels", bias.len(), g.c_out)
        }
        let n = g.n();
        let y = forward(&g, x, w, |ys| add_bias_act(ys, bias, n, self.relu));
        Ok((CpuStorage::F32(y), Shape::from((g.b, g.c_out, g.oh, g.ow))))
    }
}

/// The forward op: `(x, kernel) → y`.
struct Conv2d {
    stride: usize,
    pad: usize,
}

impl CustomOp2 for Conv2d {
    fn name(&self) -> &'static str {
        "tat-conv2d"
    }

    fn cpu_fwd(
        &self,
        xs: &CpuStorage,
        xl: &Layout,
        ks: &CpuStorage,
        kl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let g = Geom::new(xl, kl, self.stride, self.pad)?;
        let x = slice(xs, xl, "conv2d")?;
        let w = slice(ks, kl, "conv2d kernel")?;
        let y = forward(&g, x, w, |_| {});
        Ok((CpuStorage::F32(y), Shape::from((g.b, g.c_out, g.oh, g.ow))))
    }

    fn bwd(
        &self,
        x: &Tensor,
        kernel: &Tensor,
        _y: &Tensor,
        dy: &Tensor,
    ) -> Result<(Option<Tensor>, Option<Tensor>)> {
        let dy = dy.contiguous()?;
        let want_dx = x.track_op();
        let both = x.apply_op3_no_bwd(
            kernel,
            &dy,
            &Conv2dBackward {
                stride: self.stride,
                pad: self.pad,
                want_dx,
            },
        )?;
        let nx = if want_dx { x.elem_count() } else { 0 };
        let dk = both
            .narrow(0, nx, kernel.elem_count())?
            .reshape(kernel.shape())?;
        let dx = if want_dx {
            Some(both.narrow(0, 0, nx)?.reshape(x.shape())?)
        } else {
            None
        };
        Ok((dx, Some(dk)))
    }
}

/// Both gradients in one pass over the batch: `(x, kernel, dy) → [dx…, dW…]`, flat
/// (`dx` left out when the input needs none, e.g. the image itself).
struct Conv2dBackward {
    stride: usize,
    pad: usize,
    want_dx: bool,
}

impl CustomOp3 for Conv2dBackward {
    fn name(&self) -> &'static str {
        "tat-conv2d-backward"
    }

    fn cpu_fwd(
        &self,
        xs: &CpuStorage,
        xl: &Layout,
        ks: &CpuStorage,
        kl: &Layout,
        gs: &CpuStorage,
        gl: &Layout,
    ) -> Result<(CpuStorage, Shape)> {
        let g = Geom::new(xl, kl, self.stride, self.pad)?;
        if gl.shape().dims() != [g.b, g.c_out, g.oh, g.ow] {
            candle_core::bail!("conv2d backward: gradient of shape {:?}", gl.shape())
        }
        let x = slice(xs, xl, "conv2d backward")?;
        let w = slice(ks, kl, "conv2d backward kernel")?;
        let dy = slice(gs, gl, "conv2d backward gradient")?;
        let (k, n) = (g.k(), g.n());
        let nx = if self.want_dx { g.b * g.x_len() } else { 0 };
        let mut dx = vec![0f32; nx];
        // Contiguous runs of samples, one per thread.
        let chunks = threads().min(g.b).max(1);
        let per = g.b.div_ceil(chunks);
        let mut dx_parts: Vec<&mut [f32]> = if self.want_dx {
            dx.chunks_mut(per * g.x_len()).collect()
        } else {
            Vec::new()
        };
        dx_parts.resize_with(g.b.div_ceil(per), || &mut []);
        let par = gemm_par(g.b);
        let group = g.group();
        let partials: Vec<Vec<f32>> = dx_parts
            .into_par_iter()
            .enumerate()
            .map(|(c, dx_part)| {
                with_buffers(|bufs| {
                    let Buffers {
                        col,
                        tmp: dcol,
                        dyg,
                        scratch,
                    } = bufs;
                    let mut dw = vec![0f32; g.c_out * k];
                    let end = ((c + 1) * per).min(g.b);
                    let mut b0 = c * per;
                    while b0 < end {
                        let gs = group.min(end - b0);
                        let ld = gs * n;
                        let col = at_least(col, k * ld);
                        for s in 0..gs {
                            let b = b0 + s;
                            let xs = &x[b * g.x_len()..(b + 1) * g.x_len()];
                            im2col(&g, xs, scratch, col, ld, s * n);
                        }
                        // dy of the group as one [c_out, gs·N] matrix.
                        let dy_g: &[f32] = if gs == 1 {
                            &dy[b0 * g.y_len()..(b0 + 1) * g.y_len()]
                        } else {
                            let dyg = at_least(dyg, g.c_out * ld);
                            for s in 0..gs {
                                let src = &dy[(b0 + s) * g.y_len()..(b0 + s + 1) * g.y_len()];
                                for co in 0..g.c_out {
                                    dyg[co * ld + s * n..co * ld + (s + 1) * n]
                                        .copy_from_slice(&src[co * n..(co + 1) * n]);
                                }
                            }
                            dyg
                        };
                        // dW [c_out, K] += dy [c_out, gs·N] · colᵀ [gs·N, K], kept
                        // column-major: the GEMM then packs dy, not the K/c_out times
                        // larger column matrix (a tenth of a training step packed col).
                        matmul(
                            g.c_out,
                            k,
                            ld,
                            &mut dw,
                            true,
                            true,
                            dy_g,
                            (ld, 1),
                            col,
                            (1, ld),
                            par,
                        );
                        if self.want_dx {
                            // dcol [K, gs·N] = Wᵀ [K, c_out] · dy [c_out, gs·N]
                            let dcol = at_least(dcol, k * ld);
                            matmul(
                                k,
                                ld,
                                g.c_out,
                                dcol,
                                false,
                                false,
                                w,
                                (1, k),
                                dy_g,
                                (ld, 1),
                                par,
                            );
                            for s in 0..gs {
                                let local = b0 + s - c * per;
                                let dxb = &mut dx_part[local * g.x_len()..(local + 1) * g.x_len()];
                                col2im(&g, dcol, ld, s * n, scratch, dxb);
                            }
                        }
                        b0 += gs;
                    }
                    dw
                })
            })
            .collect();
        // The threads' column-major dW [K, c_out] summed, out row-major [c_out, K].
        let mut dw_t = vec![0f32; g.c_out * k];
        for p in &partials {
            for (a, b) in dw_t.iter_mut().zip(p) {
                *a += *b;
            }
        }
        let mut out = dx;
        out.reserve(g.c_out * k);
        for co in 0..g.c_out {
            out.extend(dw_t.iter().skip(co).step_by(g.c_out));
        }
        let len = out.len();
        Ok((CpuStorage::F32(out), Shape::from(len)))
    }
}

/// `x [B, c_in, H, W]` convolved with `kernel [c_out, c_in, kh, kw]` (no bias, no
/// groups, dilation 1), as `Tensor::conv2d(kernel, padding, stride, 1, 1)`.
pub fn conv2d(x: &Tensor, kernel: &Tensor, padding: usize, stride: usize) -> Result<Tensor> {
    if !ours(x) || !ours(kernel) {
        return x.conv2d(kernel, padding, stride, 1, 1);
    }
    x.contiguous()?.apply_op2(
        &kernel.contiguous()?,
        Conv2d {
            stride,
            pad: padding,
        },
    )
}

/// `act(conv2d(x, kernel) + bias)` with `bias [c_out]` per output channel and ReLU
/// when `relu`: a convolution with its batch norm folded in, for inference only.
pub fn conv2d_bias_act(
    x: &Tensor,
    kernel: &Tensor,
    bias: &Tensor,
    padding: usize,
    stride: usize,
    relu: bool,
) -> Result<Tensor> {
    if !ours(x) || !ours(kernel) || !ours(bias) {
        let c = bias.dim(0)?;
        let ys = x
            .conv2d(kernel, padding, stride, 1, 1)?
            .broadcast_add(&bias.reshape((1, c, 1, 1))?)?;
        return if relu { ys.relu() } else { Ok(ys) };
    }
    x.contiguous()?.apply_op3(
        &kernel.contiguous()?,
        &bias.contiguous()?,
        Conv2dBiasAct {
            stride,
            pad: padding,
            relu,
        },
    )
}

#[cfg(test)]
mod tests {
    use candle_core::{Device, Var};

    use super::super::test_util::rel_diff;
    use super::*;

    /// Values and both gradients against candle's conv2d, for the ResNets' kinds of
    /// convolution and some odd ones.
    #[test]
    fn matches_candle_values_and_gradients() {
        let dev = Device::Cpu;
        // (b, c_in, h, w, c_out, k, stride, pad)
        let cases = [
            (2, 3, 13, 11, 4, 7, 2, 3),
            (3, 4, 8, 8, 5, 3, 1, 1),
            (2, 4, 9, 7, 6, 3, 2, 1),
            (2, 5, 6, 6, 3, 1, 1, 0),
            (3, 4, 7, 7, 6, 1, 2, 0),
            (1, 2, 5, 5, 3, 3, 1, 0),
            (2, 2, 5, 5, 2, 3, 3, 2),
            // "Same" stride-1 convolutions (one copy across rows), one with a kernel
            // taller than the map.
            (2, 3, 6, 9, 4, 5, 1, 2),
            (2, 3, 2, 3, 4, 5, 1, 2),
        ];
        // (candle's own input gradient takes its output padding from the height
        // only, so a strided case whose width rounds differently fails there, not
        // here: the cases above avoid that.)
        for (b, ci, h, w, co, k, s, p) in cases {
            let what = format!("b{b} c{ci}→{co} {h}×{w} k{k} s{s} p{p}");
            let x = Var::rand(-1f32, 1f32, (b, ci, h, w), &dev).unwrap();
            let kern = Var::rand(-1f32, 1f32, (co, ci, k, k), &dev).unwrap();
            let ours = conv2d(x.as_tensor(), kern.as_tensor(), p, s).unwrap();
            let theirs = x.as_tensor().conv2d(kern.as_tensor(), p, s, 1, 1).unwrap();
            assert!(rel_diff(&ours, &theirs) < 1e-5, "{what}: values");
            // A weighted sum, so that every output position has its own gradient.
            let wts = Tensor::rand(-1f32, 1f32, ours.shape(), &dev).unwrap();
            let g_ours = (ours * &wts)
                .unwrap()
                .sum_all()
                .unwrap()
                .backward()
                .unwrap();
            let g_theirs = (theirs * &wts)
                .unwrap()
                .sum_all()
                .unwrap()
                .backward()
                .unwrap();
            for (name, v) in [("input", &x), ("kernel", &kern)] {
                let a = g_ours.get(v.as_tensor()).unwrap();
                let e = g_theirs.get(v.as_tensor()).unwrap();
                assert!(rel_diff(a, e) < 1e-5, "{what}: {name} gradient");
            }
        }
    }

    #[test]
    fn no_input_gradient_for_a_constant_input() {
        let dev = Device::Cpu;
        let x = Tensor::rand(0f32, 1f32, (2, 3, 8, 8), &dev).unwrap();
        let kern = Var::rand(-1f32, 1f32, (4, 3, 3, 3), &dev).unwrap();
        let y = conv2d(&x, kern.as_tensor(), 1, 2).unwrap();
        let g = y.sum_all().unwrap().backward().unwrap();
        assert!(g.get(&x).is_none());
        let expected = x
            .conv2d(kern.as_tensor(), 1, 2, 1, 1)
            .unwrap()
            .sum_all()
            .unwrap()
            .backward()
            .unwrap();
        assert!(
            rel_diff(
                g.get(kern.as_tensor()).unwrap(),
                expected.get(kern.as_tensor()).unwrap()
            ) < 1e-5
        );
    }
}
