//! Output arrays of `VecCore.step` that Python no longer references, written again instead of
//! allocated: a fresh array costs an allocation, a memset done serially while the workers wait,
//! and a Python object, per step.
//!
//! An array is reused only while this ring holds the sole reference to it (reference count 1):
//! then no Python object, view or buffer export can reach its memory, so rewriting it cannot
//! be observed, and `step` still hands out arrays that nothing else shares. In the usual loop
//! `obs, ... = env.step(a)` the caller still holds step t - 1's arrays during step t, so each
//! ring keeps two generations and step t rewrites step t - 2's; a loop that drops them gets
//! step t - 1's again.

use numpy::ndarray::Dimension;
use numpy::npyffi::{npy_intp, NPY_ARRAY_WRITEABLE};
use numpy::{
    dtype, Element, PyArray, PyArrayDescrMethods, PyArrayMethods, PyUntypedArrayMethods,
    PY_ARRAY_API,
};
use pyo3::prelude::*;

/// The last two arrays handed out for one output.
pub(super) struct Ring<T, D> {
    slots: [Option<Py<PyArray<T, D>>>; 2],
    next: usize,
}

impl<T, D> Default for Ring<T, D> {
    fn default() -> Self {
        Self {
            slots: [None, None],
            next: 0,
        }
    }
}

impl<T: Element, D: Dimension> Ring<T, D> {
    /// An array of shape `dims` to return from this step: the one handed out last, when the
    /// caller has already dropped it (a loop that discards what `step` returns writes one
    /// array, still in cache, instead of two in turn), else the older one, when free; else a
    /// new zero-filled one (or numpy's `MemoryError`). Its contents are stale: the caller
    /// overwrites every element.
    pub(super) fn take<'py>(
        &mut self,
        py: Python<'py>,
        dims: D,
    ) -> PyResult<Bound<'py, PyArray<T, D>>> {
        if let Some(a) = Self::free(py, &self.slots[self.next ^ 1], &dims) {
            return Ok(a);
        }
        let k = self.next;
        self.next ^= 1;
        if let Some(a) = Self::free(py, &self.slots[k], &dims) {
            return Ok(a);
        }
        let a = zeros::<T, D>(py, &dims)?;
        self.slots[k] = Some(a.clone().unbind());
        Ok(a)
    }

    /// `slot`'s array, when nothing else references it and it still has the shape `dims`,
    /// dtype, layout and write flag it was made with.
    fn free<'py>(
        py: Python<'py>,
        slot: &Option<Py<PyArray<T, D>>>,
        dims: &D,
    ) -> Option<Bound<'py, PyArray<T, D>>> {
        let a = slot.as_ref()?.bind(py);
        let ok = a.get_refcnt() == 1
            && a.shape() == dims.slice()
            && a.is_c_contiguous()
            && {
                // SAFETY: `a` is a live array object; its flags field is plain data.
                let flags = unsafe { (*a.as_array_ptr()).flags };
                flags & NPY_ARRAY_WRITEABLE != 0
            }
            && a.dtype().is_equiv_to(&dtype::<T>(py));
        ok.then(|| a.clone())
    }
}

/// A new zero-filled C-order array of shape `dims`, or the error numpy raised (`MemoryError`):
/// `PyArray::zeros` panics when numpy cannot allocate.
fn zeros<'py, T: Element, D: Dimension>(
    py: Python<'py>,
    dims: &D,
) -> PyResult<Bound<'py, PyArray<T, D>>> {
    let mut shape = [0 as npy_intp; 2];
    let nd = dims.ndim();
    assert!(nd <= shape.len(), "outputs have one or two dimensions");
    for (s, &d) in shape.iter_mut().zip(dims.slice()) {
        *s = d as npy_intp;
    }
    // SAFETY: numpy's C API with a shape of `nd` dimensions; `PyArray_Zeros` steals the
    // reference to the dtype that `into_dtype_ptr` gives up, and returns a new reference or
    // null with the error set.
    unsafe {
        let ptr = PY_ARRAY_API.PyArray_Zeros(
            py,
            nd as std::os::raw::c_int,
            shape.as_mut_ptr(),
            T::get_dtype(py).into_dtype_ptr(),
            0,
        );
        Ok(Bound::from_owned_ptr_or_err(py, ptr)?.cast_into_unchecked())
    }
}

/// The contents of an array from [`Ring::take`] as a mutable slice, to be written while the
/// GIL is released.
///
/// # Safety
/// `a` must come from [`Ring::take`] in this call, and no other reference into its data may
/// be created until the slice is dropped. Both hold by construction: a reused array had no
/// other reference, a new one has none yet, and the caller returns it to Python only after
/// writing.
// A `&mut` from a shared borrow: the array is a Python object, reached only through shared
// handles; exclusivity is the caller's promise, stated in the safety contract.
#[allow(clippy::mut_from_ref)]
pub(super) unsafe fn slice_mut<'a, T: Element, D: Dimension>(
    a: &'a Bound<'_, PyArray<T, D>>,
) -> &'a mut [T] {
    unsafe { a.as_slice_mut() }.expect("ring arrays are C-contiguous")
}
