//! A multilayer perceptron with tanh hidden layers and a linear output, on rows of `f32`.
//!
//! Parameters live in one flat slice, layer by layer, each layer as its weight matrix
//! `(out, in)` row-major followed by its bias `(out,)`: the layout of a stack of
//! `torch.nn.Linear` layers, so a policy's tensors can be views of the same buffer.

/// Layer sizes and the parameter layout of one MLP.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mlp {
    sizes: Vec<usize>,
}

/// Activations of one forward pass over `rows` rows, kept for the backward pass.
#[derive(Clone, Debug, Default)]
pub struct Activations {
    /// Output of each layer, `(rows, sizes[l + 1])` row-major; hidden layers after tanh.
    layers: Vec<Vec<f32>>,
    /// Gradient scratch: one buffer per layer of the same shape.
    grads: Vec<Vec<f32>>,
    rows: usize,
}

impl Mlp {
    /// An MLP `sizes[0] -> sizes[1] -> ... -> sizes[last]`; every layer but the last is
    /// followed by tanh.
    ///
    /// # Panics
    /// If there are fewer than two sizes or a size is zero.
    pub fn new(sizes: &[usize]) -> Self {
        assert!(sizes.len() >= 2, "an MLP needs an input and an output size");
        assert!(sizes.iter().all(|&s| s > 0), "layer sizes must be positive");
        Self {
            sizes: sizes.to_vec(),
        }
    }

    /// Layer sizes, input first.
    pub fn sizes(&self) -> &[usize] {
        &self.sizes
    }

    /// Input width.
    pub fn input(&self) -> usize {
        self.sizes[0]
    }

    /// Output width.
    pub fn output(&self) -> usize {
        *self.sizes.last().expect("at least two sizes")
    }

    /// Number of parameters (weights and biases of every layer).
    pub fn n_params(&self) -> usize {
        self.sizes.windows(2).map(|w| w[1] * w[0] + w[1]).sum()
    }

    /// `(weight offset, bias offset)` of layer `l` in the flat parameters.
    fn offsets(&self, l: usize) -> (usize, usize) {
        let start: usize = self.sizes[..=l]
            .windows(2)
            .map(|w| w[1] * w[0] + w[1])
            .sum();
        (start, start + self.sizes[l + 1] * self.sizes[l])
    }

    /// Forward pass of `x` (`(rows, input)` row-major) into `acts`; returns the output,
    /// `(rows, output)`.
    pub fn forward<'a>(&self, params: &[f32], x: &[f32], acts: &'a mut Activations) -> &'a [f32] {
        let rows = x.len() / self.input();
        debug_assert_eq!(x.len(), rows * self.input());
        debug_assert_eq!(params.len(), self.n_params());
        let n_layers = self.sizes.len() - 1;
        acts.resize(self, rows);
        for l in 0..n_layers {
            let (k, n) = (self.sizes[l], self.sizes[l + 1]);
            let (w, b) = self.offsets(l);
            let (before, after) = acts.layers.split_at_mut(l);
            let input: &[f32] = if l == 0 { x } else { &before[l - 1] };
            let out = &mut after[0];
            // out (rows, n) = input (rows, k) * W^T, W stored (n, k).
            gemm(
                View::plain(input, rows, k),
                View::transposed(&params[w..w + n * k], k, n),
                0.0,
                out,
            );
            let bias = &params[b..b + n];
            if l + 1 < n_layers {
                bias_tanh(out, bias);
            } else {
                for row in out.chunks_exact_mut(n) {
                    row.iter_mut().zip(bias).for_each(|(v, b)| *v += b);
                }
            }
        }
        &acts.layers[n_layers - 1]
    }

    /// Backward pass: adds to `grad` (the layout of `params`) the gradient of
    /// `sum(d_out * output)` for the forward pass last run on `x` into `acts`.
    ///
    /// `d_out` is `(rows, output)`; the input's gradient is not formed.
    pub fn backward(
        &self,
        params: &[f32],
        x: &[f32],
        acts: &mut Activations,
        d_out: &[f32],
        grad: &mut [f32],
    ) {
        let rows = acts.rows;
        let n_layers = self.sizes.len() - 1;
        debug_assert_eq!(d_out.len(), rows * self.output());
        acts.grads[n_layers - 1].copy_from_slice(d_out);
        for l in (0..n_layers).rev() {
            let (k, n) = (self.sizes[l], self.sizes[l + 1]);
            let (w, b) = self.offsets(l);
            let input: &[f32] = if l == 0 { x } else { &acts.layers[l - 1] };
            let dz = &acts.grads[l];
            // dW (n, k) += dz^T (n, rows) * input (rows, k).
            gemm(
                View::transposed(dz, n, rows),
                View::plain(input, rows, k),
                1.0,
                &mut grad[w..w + n * k],
            );
            let db = &mut grad[b..b + n];
            for row in dz.chunks_exact(n) {
                db.iter_mut().zip(row).for_each(|(g, d)| *g += d);
            }
            if l > 0 {
                let (lower, upper) = acts.grads.split_at_mut(l);
                let dz = &upper[0];
                let dh = &mut lower[l - 1];
                // dh (rows, k) = dz (rows, n) * W (n, k).
                gemm(
                    View::plain(dz, rows, n),
                    View::plain(&params[w..w + n * k], n, k),
                    0.0,
                    dh,
                );
                // Through tanh: d/dz tanh(z) = 1 - tanh(z)^2.
                dh.iter_mut()
                    .zip(&acts.layers[l - 1])
                    .for_each(|(g, h)| *g *= 1.0 - h * h);
            }
        }
    }
}

/// A `rows x cols` matrix read from a row-major slice, as stored or transposed.
#[derive(Clone, Copy)]
struct View<'a> {
    data: &'a [f32],
    rows: usize,
    cols: usize,
    /// Row and column strides.
    strides: (isize, isize),
}

impl<'a> View<'a> {
    /// `data` holds the matrix row-major.
    fn plain(data: &'a [f32], rows: usize, cols: usize) -> Self {
        Self {
            data,
            rows,
            cols,
            strides: (cols as isize, 1),
        }
    }

    /// `data` holds the transpose (`cols x rows`) row-major.
    fn transposed(data: &'a [f32], rows: usize, cols: usize) -> Self {
        Self {
            data,
            rows,
            cols,
            strides: (1, rows as isize),
        }
    }
}

/// `c = beta * c + a * b`, `c` row-major `a.rows x b.cols`.
///
/// # Panics
/// If the shapes do not agree or a slice is shorter than its matrix.
fn gemm(a: View<'_>, b: View<'_>, beta: f32, c: &mut [f32]) {
    let (m, k, n) = (a.rows, a.cols, b.cols);
    assert_eq!(b.rows, k, "inner dimensions");
    assert!(a.data.len() >= m * k && b.data.len() >= k * n && c.len() >= m * n);
    // An output layer's products (a side of at most NARROW) waste most of a packed
    // kernel's tile; plain loops over the wide side vectorise instead.
    if n.min(m).min(k) <= NARROW && narrow(a, b, beta, c) {
        return;
    }
    packed(a, b, beta, c);
}

/// [`gemm`] through matrixmultiply's packed kernel, whatever the shape.
fn packed(a: View<'_>, b: View<'_>, beta: f32, c: &mut [f32]) {
    let (m, k, n) = (a.rows, a.cols, b.cols);
    assert!(a.data.len() >= m * k && b.data.len() >= k * n && c.len() >= m * n);
    // SAFETY: each view's strides address only elements within its asserted length.
    unsafe {
        matrixmultiply::sgemm(
            m,
            k,
            n,
            1.0,
            a.data.as_ptr(),
            a.strides.0,
            a.strides.1,
            b.data.as_ptr(),
            b.strides.0,
            b.strides.1,
            beta,
            c.as_mut_ptr(),
            n as isize,
            1,
        );
    }
}

/// Widest side the loops of [`narrow`] take.
const NARROW: usize = 8;

/// `c = beta * c + a * b` by plain loops for the three shapes an output layer gives,
/// with AVX2 and FMA where the CPU has them; false (nothing done) for other shapes.
fn narrow(a: View<'_>, b: View<'_>, beta: f32, c: &mut [f32]) -> bool {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the features this function is compiled for were just detected.
        return unsafe { narrow_avx2(a, b, beta, c) };
    }
    narrow_plain(a, b, beta, c)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn narrow_avx2(a: View<'_>, b: View<'_>, beta: f32, c: &mut [f32]) -> bool {
    narrow_plain(a, b, beta, c)
}

#[inline(always)]
fn narrow_plain(a: View<'_>, b: View<'_>, beta: f32, c: &mut [f32]) -> bool {
    let (m, k, n) = (a.rows, a.cols, b.cols);
    let row_major = |v: View<'_>| v.strides == (v.cols as isize, 1);
    let col_major = |v: View<'_>| v.strides == (1, v.rows as isize);
    let c = &mut c[..m * n];
    if n <= NARROW && row_major(a) && col_major(b) {
        // Forward through an output layer: each output is a dot product of two rows.
        for (x, out) in a.data[..m * k].chunks_exact(k).zip(c.chunks_exact_mut(n)) {
            for (o, w) in out.iter_mut().zip(b.data[..k * n].chunks_exact(k)) {
                let d = dot(x, w);
                *o = if beta == 0.0 { d } else { beta * *o + d };
            }
        }
    } else if m <= NARROW && col_major(a) && row_major(b) {
        // An output layer's weight gradient: a sum over rows of outer products.
        scale(c, beta);
        for (d, x) in a.data[..k * m]
            .chunks_exact(m)
            .zip(b.data[..k * n].chunks_exact(n))
        {
            for (out, &s) in c.chunks_exact_mut(n).zip(d) {
                out.iter_mut().zip(x).for_each(|(o, v)| *o += s * v);
            }
        }
    } else if k <= NARROW && row_major(a) && row_major(b) {
        // The gradient into an output layer's input: rows of a few scaled weight rows.
        for (d, out) in a.data[..m * k].chunks_exact(k).zip(c.chunks_exact_mut(n)) {
            scale(out, beta);
            for (&s, w) in d.iter().zip(b.data[..k * n].chunks_exact(n)) {
                out.iter_mut().zip(w).for_each(|(o, v)| *o += s * v);
            }
        }
    } else {
        return false;
    }
    true
}

/// `c *= beta`, with `beta == 0` clearing `c` whatever it held (as BLAS does).
#[inline(always)]
fn scale(c: &mut [f32], beta: f32) {
    if beta == 0.0 {
        c.fill(0.0);
    } else if beta != 1.0 {
        c.iter_mut().for_each(|v| *v *= beta);
    }
}

/// `x . y` in eight lanes summed at the end (a fixed order, so a fixed result).
#[inline(always)]
fn dot(x: &[f32], y: &[f32]) -> f32 {
    let mut lanes = [0.0f32; 8];
    let (xs, ys) = (x.chunks_exact(8), y.chunks_exact(8));
    let tail: f32 = xs
        .remainder()
        .iter()
        .zip(ys.remainder())
        .map(|(a, b)| a * b)
        .sum();
    for (a, b) in xs.zip(ys) {
        for i in 0..8 {
            lanes[i] += a[i] * b[i];
        }
    }
    lanes.iter().sum::<f32>() + tail
}

impl Activations {
    fn resize(&mut self, mlp: &Mlp, rows: usize) {
        let n_layers = mlp.sizes.len() - 1;
        self.rows = rows;
        self.layers.resize_with(n_layers, Vec::new);
        self.grads.resize_with(n_layers, Vec::new);
        for l in 0..n_layers {
            let len = rows * mlp.sizes[l + 1];
            self.layers[l].resize(len, 0.0);
            self.grads[l].resize(len, 0.0);
        }
    }
}

/// `tanh(x + bias)` of every row of `x` (rows of `bias.len()`), with AVX2 and FMA where
/// the CPU has them.
pub fn bias_tanh(x: &mut [f32], bias: &[f32]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the features this function is compiled for were just detected.
        unsafe { bias_tanh_avx2(x, bias) };
        return;
    }
    bias_tanh_plain(x, bias);
}

#[inline(always)]
fn bias_tanh_plain(x: &mut [f32], bias: &[f32]) {
    for row in x.chunks_exact_mut(bias.len()) {
        row.iter_mut()
            .zip(bias)
            .for_each(|(v, b)| *v = tanh(*v + b));
    }
}

/// The same loop compiled for AVX2 and FMA, which the compiler vectorises eight wide.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn bias_tanh_avx2(x: &mut [f32], bias: &[f32]) {
    bias_tanh_plain(x, bias);
}

/// tanh to within a few float ulps, as a rational function that vectorises (Eigen's
/// `generic_fast_tanh_float`); libm's `tanhf` is a call per element.
#[inline]
pub fn tanh(x: f32) -> f32 {
    const CLAMP: f32 = 7.905_311;
    const A1: f32 = 4.893_524_6e-3;
    const A3: f32 = 6.372_619_3e-4;
    const A5: f32 = 1.485_722_4e-5;
    const A7: f32 = 5.122_297e-8;
    const A9: f32 = -8.604_672e-11;
    const A11: f32 = 2.000_188e-13;
    const A13: f32 = -2.760_768_5e-16;
    const B0: f32 = 4.893_525e-3;
    const B2: f32 = 2.268_434_7e-3;
    const B4: f32 = 1.185_347_1e-4;
    const B6: f32 = 1.198_258_4e-6;
    let x = x.clamp(-CLAMP, CLAMP);
    let x2 = x * x;
    let mut p = x2 * A13 + A11;
    p = x2 * p + A9;
    p = x2 * p + A7;
    p = x2 * p + A5;
    p = x2 * p + A3;
    p = x2 * p + A1;
    p *= x;
    let mut q = x2 * B6 + B4;
    q = x2 * q + B2;
    q = x2 * q + B0;
    p / q
}

#[cfg(test)]
mod tests {
    use super::*;

    fn filled(n: usize, s: f32) -> Vec<f32> {
        (0..n).map(|i| ((i as f32) * s).sin()).collect()
    }

    #[test]
    fn narrow_products_match_the_packed_kernel() {
        // (m, k, n, a as stored or transposed, b as stored or transposed): the forward,
        // weight-gradient and input-gradient products of output layers 1 to 8 wide.
        let mut cases = vec![];
        for w in [1, 3, 4, 8] {
            cases.push((37, 29, w, false, true));
            cases.push((w, 37, 29, true, false));
            cases.push((37, w, 29, false, false));
        }
        for (m, k, n, at, bt) in cases {
            let (ad, bd) = (filled(m * k, 0.37), filled(k * n, 0.71));
            let a = if at {
                View::transposed(&ad, m, k)
            } else {
                View::plain(&ad, m, k)
            };
            let b = if bt {
                View::transposed(&bd, k, n)
            } else {
                View::plain(&bd, k, n)
            };
            for beta in [0.0, 1.0, 0.5] {
                let start = filled(m * n, 0.13);
                let (mut want, mut got) = (start.clone(), start.clone());
                if beta == 0.0 {
                    // BLAS semantics: with beta 0 whatever c held is ignored.
                    got.fill(f32::NAN);
                }
                packed(a, b, beta, &mut want);
                assert!(narrow(a, b, beta, &mut got), "shape {m}x{k}x{n} not taken");
                for (x, y) in want.iter().zip(&got) {
                    assert!(
                        (x - y).abs() <= 1e-5 * (1.0 + x.abs()),
                        "{m}x{k}x{n}: {x} vs {y}"
                    );
                }
            }
        }
    }

    #[test]
    fn wide_products_are_left_to_the_packed_kernel() {
        let (ad, bd) = (filled(16 * 16, 0.3), filled(16 * 16, 0.5));
        let mut c = vec![0.0; 16 * 16];
        let (a, b) = (View::plain(&ad, 16, 16), View::plain(&bd, 16, 16));
        assert!(!narrow(a, b, 0.0, &mut c));
    }
}
