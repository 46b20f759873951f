//! The rotation group: `hat`, the exponential map by Rodrigues' formula (paper eq. 55) and
//! the pieces the Lie-group integrators need. Matrices are row-major `[r00, r01, .., r22]`.

use crate::lanes::Real;

/// A 3-vector.
pub type V3<T> = [T; 3];
/// A row-major 3x3 matrix.
pub type M3<T> = [T; 9];

/// `a x b`.
#[inline(always)]
pub fn cross<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `a . b`.
#[inline(always)]
pub fn dot<T: Real>(a: V3<T>, b: V3<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `A B` for row-major 3x3 matrices.
#[inline(always)]
pub fn matmul<T: Real>(a: &M3<T>, b: &M3<T>) -> M3<T> {
    let mut r = [a[0]; 9];
    for i in 0..3 {
        for j in 0..3 {
            r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
        }
    }
    r
}

/// `A x` for a row-major 3x3 matrix.
#[inline(always)]
pub fn matvec<T: Real>(a: &M3<T>, x: V3<T>) -> V3<T> {
    [
        a[0] * x[0] + a[1] * x[1] + a[2] * x[2],
        a[3] * x[0] + a[4] * x[1] + a[5] * x[2],
        a[6] * x[0] + a[7] * x[1] + a[8] * x[2],
    ]
}

/// `A^T x` for a row-major 3x3 matrix.
#[inline(always)]
pub fn matvec_t<T: Real>(a: &M3<T>, x: V3<T>) -> V3<T> {
    [
        a[0] * x[0] + a[3] * x[1] + a[6] * x[2],
        a[1] * x[0] + a[4] * x[1] + a[7] * x[2],
        a[2] * x[0] + a[5] * x[1] + a[8] * x[2],
    ]
}

/// Squared angle below which the series form of [`exp_series`] is exact to rounding
/// (angles under 0.5 rad: 0.5 rad per physics step is 250 rad/s at 2 ms).
pub const SERIES_MAX_ANGLE2: f64 = 0.25;

/// `sin(x)/x` and `(1 - cos x)/x^2` as series in `t = x^2`, truncated where the next term is
/// below half an ulp for `t < SERIES_MAX_ANGLE2` (the t^7 terms are 4.7e-17 and 2.9e-18).
#[inline(always)]
fn rodrigues_coeffs_series<T: Real>(t: T) -> (T, T) {
    let c = T::splat;
    let a = c(1.0)
        - t * (c(1.0 / 6.0)
            - t * (c(1.0 / 120.0)
                - t * (c(1.0 / 5040.0)
                    - t * (c(1.0 / 362_880.0)
                        - t * (c(1.0 / 39_916_800.0) - t * c(1.0 / 6_227_020_800.0))))));
    let b = c(0.5)
        - t * (c(1.0 / 24.0)
            - t * (c(1.0 / 720.0)
                - t * (c(1.0 / 40_320.0)
                    - t * (c(1.0 / 3_628_800.0)
                        - t * (c(1.0 / 479_001_600.0) - t * c(1.0 / 87_178_291_200.0))))));
    (a, b)
}

/// `exp(hat(w))` given the Rodrigues coefficients `a = sin|w|/|w|`, `b = (1-cos|w|)/|w|^2`:
/// `I + a hat(w) + b hat(w)^2`, with `hat(w)^2 = w w^T - |w|^2 I` (paper eq. 55).
#[inline(always)]
fn rodrigues<T: Real>(w: V3<T>, t: T, a: T, b: T) -> M3<T> {
    let d = T::splat(1.0) - b * t;
    let (x, y, z) = (w[0], w[1], w[2]);
    let (bxy, bxz, byz) = (b * x * y, b * x * z, b * y * z);
    let (ax, ay, az) = (a * x, a * y, a * z);
    [
        d + b * x * x,
        bxy - az,
        bxz + ay,
        bxy + az,
        d + b * y * y,
        byz - ax,
        bxz - ay,
        byz + ax,
        d + b * z * z,
    ]
}

/// `exp(hat(w))` by the series form; exact to rounding while `|w|^2 < SERIES_MAX_ANGLE2`.
/// Returns the matrix and `|w|^2` so callers can detect lanes that need [`exp_exact`].
#[inline(always)]
pub fn exp_series<T: Real>(w: V3<T>) -> (M3<T>, T) {
    let t = dot(w, w);
    let (a, b) = rodrigues_coeffs_series(t);
    (rodrigues(w, t, a, b), t)
}

/// `exp(hat(w))` for any angle, with the trigonometric Rodrigues coefficients; equals
/// [`exp_series`] where that is valid (up to rounding), and identity at `w = 0`.
#[inline]
pub fn exp_exact(w: V3<f64>) -> M3<f64> {
    let t = dot(w, w);
    if t < SERIES_MAX_ANGLE2 {
        return exp_series(w).0;
    }
    let th = t.sqrt();
    let (s, c) = th.sin_cos();
    rodrigues(w, t, s / th, (1.0 - c) / t)
}

/// `hat(w)` as a row-major matrix (paper eq. 21).
pub fn hat(w: V3<f64>) -> M3<f64> {
    [0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0]
}

/// Largest entry of `|R^T R - I|`.
pub fn orthonormality_error(r: &M3<f64>) -> f64 {
    let mut e: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let s = r[i] * r[j] + r[3 + i] * r[3 + j] + r[6 + i] * r[6 + j];
            let target = if i == j { 1.0 } else { 0.0 };
            e = e.max((s - target).abs());
        }
    }
    e
}

/// Determinant of a row-major 3x3 matrix.
pub fn det(r: &M3<f64>) -> f64 {
    r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6])
        + r[2] * (r[3] * r[7] - r[4] * r[6])
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Vector3};

    fn to_na(r: &M3<f64>) -> Matrix3<f64> {
        Matrix3::from_row_slice(r)
    }

    #[test]
    fn series_matches_nalgebra_exponential() {
        for &w in &[
            [0.3, -0.2, 0.1],
            [0.0, 0.0, 0.49],
            [1e-9, 2e-9, -1e-9],
            [0.0; 3],
        ] {
            let ours = to_na(&exp_series(w).0);
            let v = Vector3::from(w);
            let theirs = nalgebra::Rotation3::new(v).into_inner();
            assert!(
                (ours - theirs).amax() < 4e-16,
                "{w:?}: {}",
                (ours - theirs).amax()
            );
        }
    }

    #[test]
    fn exact_matches_nalgebra_at_large_angles() {
        for &w in &[[3.0, -2.0, 1.0], [0.0, 0.0, 3.1], [10.0, 0.0, 0.0]] {
            let ours = to_na(&exp_exact(w));
            let theirs = nalgebra::Rotation3::new(Vector3::from(w)).into_inner();
            assert!((ours - theirs).amax() < 1e-14, "{w:?}");
            assert!(orthonormality_error(&exp_exact(w)) < 1e-15);
        }
    }

    #[test]
    fn hat_is_the_cross_product() {
        let (u, v) = ([1.0, 2.0, 3.0], [-0.5, 0.25, 4.0]);
        let h = matvec(&hat(u), v);
        let c = cross(u, v);
        assert_eq!(h, c);
    }
}
