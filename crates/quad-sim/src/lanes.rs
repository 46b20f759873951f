//! The numeric trait the dynamics is written against, and the SIMD block width.
//!
//! The physics is scalar code over `f64`; the batch runs it in a loop over [`LANES`] neighbouring
//! instances that LLVM vectorises. Every operation is plain IEEE arithmetic with no fused
//! multiply-add, so the vector and scalar paths give bitwise the same result per instance.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// Instances stepped together in one SIMD block.
pub const LANES: usize = 8;

/// Arithmetic the dynamics needs.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Mask type of comparisons.
    type Mask: Copy;
    /// The same value in every lane.
    fn splat(v: f64) -> Self;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Lane-wise `self < other`.
    fn lt(self, other: Self) -> Self::Mask;
    /// Lane-wise `if mask { a } else { b }`.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
    /// Lane-wise minimum (`other` where `self` is NaN).
    fn min(self, other: Self) -> Self;
    /// Lane-wise maximum (`other` where `self` is NaN).
    fn max(self, other: Self) -> Self;
}

impl Real for f64 {
    type Mask = bool;
    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self < other
    }
    #[inline(always)]
    fn select(mask: bool, a: Self, b: Self) -> Self {
        if mask {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        if self < other {
            self
        } else {
            other
        }
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        if self > other {
            self
        } else {
            other
        }
    }
}
