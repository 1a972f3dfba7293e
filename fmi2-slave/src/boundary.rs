//! What every C boundary of the workspace needs, and nothing FMI-specific: the panic catch
//! and the raw-pointer conversions (NULL-checked arrays, out-pointer writes, C strings).
//! Used by this crate's fmi2* exports and by the controller's `pfc_*` C API, so each
//! conversion and its safety argument exist once.
//!
//! The functions take pointers as the C caller passed them. Their contract is the one of
//! every C interface that uses them: a non-NULL pointer points to what the C prototype says
//! (`n` readable or writable elements, a NUL-terminated string) for the duration of the call.
//! NULL and misaligned pointers are refused here. They are meant to be called only from the
//! bodies of `unsafe extern "C"` functions with the pointers those received, whose callers
//! took on that contract by writing `unsafe`; that is why they are not `unsafe` themselves.
#![allow(unsafe_code, clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Runs `f`, returning `on_panic` if it panics: the panic is caught here and never unwinds
/// into C.
#[inline]
pub fn catch_panic<T>(on_panic: impl FnOnce() -> T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| on_panic())
}

/// A C array of `n` elements as a slice; `None` when `ptr` is NULL (or misaligned) and
/// `n > 0`.
#[inline]
pub fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: the C contract makes a non-NULL `ptr` point to `n` readable elements that
    // live for the call; NULL and misalignment were excluded above.
    Some(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A writable C array of `n` elements as a slice; `None` when `ptr` is NULL (or
/// misaligned) and `n > 0`.
#[inline]
pub fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if ptr.is_null() || !ptr.is_aligned() {
        return None;
    }
    // SAFETY: the C contract makes a non-NULL `ptr` point to `n` writable elements,
    // borrowed for the call only; NULL and misalignment were excluded above.
    Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// Whether `ptr` is non-NULL and aligned, as one comparison: rotated right by the bits of
/// the alignment, an aligned address is its quotient by the alignment (0 only for NULL),
/// below `usize::MAX >> bits`, and a misaligned one has its remainder in the top bits, at
/// or above `2^(usize::BITS - bits)`; so the pointer is usable exactly when the rotated
/// address minus one (wrapping: NULL gives `usize::MAX`) is below `usize::MAX >> bits`.
#[inline(always)]
pub fn usable<T>(ptr: *const T) -> bool {
    let bits = align_of::<T>().trailing_zeros();
    (ptr as usize).rotate_right(bits).wrapping_sub(1) < usize::MAX >> bits
}

/// Whether two C array pointers are both non-NULL and aligned, in a few instructions: the
/// test of a fast path, which leaves any other case (NULL with `n = 0` included) to its
/// full path. The alignments are powers of two, so the address of the less aligned array
/// is aligned exactly when, multiplied by the ratio of the two alignments (a shift), it is
/// a multiple of the larger one: one test of the low bits then checks both.
#[inline(always)]
fn both_usable<A, B>(a: *const A, b: *const B) -> bool {
    let (x, y) = (a as usize, b as usize);
    let (wide, narrow, ratio, align) = if align_of::<A>() >= align_of::<B>() {
        (x, y, align_of::<A>() / align_of::<B>(), align_of::<A>())
    } else {
        (y, x, align_of::<B>() / align_of::<A>(), align_of::<B>())
    };
    (wide | narrow.wrapping_mul(ratio)) & (align - 1) == 0 && x != 0 && y != 0
}

/// Whether `c` (the pointer to an instance) and two C array pointers are all non-NULL and
/// aligned: [`both_usable`] of the arrays and the instance in one test of the low bits (the
/// instance, at least as aligned as either array, needs no shift) and three of zero.
#[inline(always)]
fn all_usable<C, A, B>(c: *const C, a: *const A, b: *const B) -> bool {
    let (x, y) = (a as usize, b as usize);
    let (wide, narrow, ratio, align) = if align_of::<A>() >= align_of::<B>() {
        (x, y, align_of::<A>() / align_of::<B>(), align_of::<A>())
    } else {
        (y, x, align_of::<B>() / align_of::<A>(), align_of::<B>())
    };
    let z = c as usize;
    if align_of::<C>() < align {
        return both_usable(a, b) && usable(c);
    }
    (z & (align_of::<C>() - 1)) | ((wide | narrow.wrapping_mul(ratio)) & (align - 1)) == 0
        && x != 0
        && y != 0
        && z != 0
}

/// [`slices`], and `c` tested with the arrays in the same test: `None` also when `c` is
/// NULL or misaligned. For the fast path of a call on an instance
/// ([`crate::ffi::try_with_instance_and_slices`]).
#[inline(always)]
pub fn slices_with<'a, C, A, B>(
    c: *const C,
    a: *const A,
    b: *const B,
    n: usize,
) -> Option<(&'a [A], &'a [B])> {
    if !all_usable(c, a, b) {
        return None;
    }
    // SAFETY: as in `slices`: NULL and misalignment were excluded above.
    Some(unsafe {
        (
            std::slice::from_raw_parts(a, n),
            std::slice::from_raw_parts(b, n),
        )
    })
}

/// [`slices_with`] with the second array writable.
#[inline(always)]
pub fn slices_mut_with<'a, C, A, B>(
    c: *const C,
    a: *const A,
    b: *mut B,
    n: usize,
) -> Option<(&'a [A], &'a mut [B])> {
    if !all_usable(c, a, b) {
        return None;
    }
    // SAFETY: as in `slices_mut`: NULL and misalignment were excluded above.
    Some(unsafe {
        (
            std::slice::from_raw_parts(a, n),
            std::slice::from_raw_parts_mut(b, n),
        )
    })
}

/// Two C arrays of `n` elements each as slices, for a fast path: `None` when either pointer
/// is NULL or misaligned, whatever `n` (the full path, with [`slice()`], then decides what
/// that means: NULL is fine for `n = 0`).
#[inline(always)]
pub fn slices<'a, A, B>(a: *const A, b: *const B, n: usize) -> Option<(&'a [A], &'a [B])> {
    if !both_usable(a, b) {
        return None;
    }
    // SAFETY: the C contract makes non-NULL `a` and `b` point to `n` readable elements
    // each that live for the call; NULL and misalignment were excluded above.
    Some(unsafe {
        (
            std::slice::from_raw_parts(a, n),
            std::slice::from_raw_parts(b, n),
        )
    })
}

/// [`slices`] with the second array writable (for the fast path of a getter; the full path
/// uses [`slice()`] and [`slice_mut`]).
#[inline(always)]
pub fn slices_mut<'a, A, B>(a: *const A, b: *mut B, n: usize) -> Option<(&'a [A], &'a mut [B])> {
    if !both_usable(a, b) {
        return None;
    }
    // SAFETY: the C contract makes non-NULL `a` point to `n` readable elements and `b` to
    // `n` writable ones, borrowed for the call only; NULL and misalignment were excluded
    // above.
    Some(unsafe {
        (
            std::slice::from_raw_parts(a, n),
            std::slice::from_raw_parts_mut(b, n),
        )
    })
}

/// Writes `value` through an out-pointer; false (nothing written) when it is NULL or
/// misaligned.
#[inline]
pub fn write<T>(ptr: *mut T, value: T) -> bool {
    if ptr.is_null() || !ptr.is_aligned() {
        return false;
    }
    // SAFETY: the C contract makes a non-NULL out-pointer point to writable storage of
    // type `T`; NULL and misalignment were excluded above.
    unsafe { ptr.write(value) };
    true
}

/// A C string as UTF-8; `None` for NULL or invalid UTF-8.
#[inline]
pub fn c_str<'a>(ptr: *const c_char) -> Option<&'a str> {
    if ptr.is_null() {
        return None;
    }
    // SAFETY: the C contract makes a non-NULL string NUL-terminated and alive for the call.
    unsafe { CStr::from_ptr(ptr) }.to_str().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An address as a pointer, for the tests of the pointer checks (never dereferenced).
    fn at<T>(addr: usize) -> *const T {
        std::ptr::without_provenance(addr)
    }

    #[test]
    fn both_and_all_usable_take_aligned_non_null_pointers_only() {
        let addresses = [
            0usize,
            1,
            2,
            3,
            4,
            5,
            6,
            7,
            8,
            12,
            16,
            0x7fff_fff8,
            0x7fff_fffc,
        ];
        for &x in &addresses {
            for &y in &addresses {
                let expected = x != 0 && x % 4 == 0 && y != 0 && y % 8 == 0;
                assert_eq!(
                    both_usable(at::<u32>(x), at::<f64>(y)),
                    expected,
                    "u32 at {x:#x}, f64 at {y:#x}"
                );
                let expected = x != 0 && x % 8 == 0 && y != 0 && y % 4 == 0;
                assert_eq!(
                    both_usable(at::<f64>(x), at::<u32>(y)),
                    expected,
                    "f64 at {x:#x}, u32 at {y:#x}"
                );
            }
        }
        for &z in &addresses {
            for &x in &addresses {
                for &y in &addresses {
                    let expected =
                        z != 0 && z % 8 == 0 && x != 0 && x % 4 == 0 && y != 0 && y % 8 == 0;
                    assert_eq!(
                        all_usable(at::<u64>(z), at::<u32>(x), at::<f64>(y)),
                        expected,
                        "u64 at {z:#x}, u32 at {x:#x}, f64 at {y:#x}"
                    );
                    let expected = z != 0 && z % 2 == 0 && both_usable(at::<u32>(x), at::<f64>(y));
                    assert_eq!(
                        all_usable(at::<u16>(z), at::<u32>(x), at::<f64>(y)),
                        expected,
                        "u16 at {z:#x}, u32 at {x:#x}, f64 at {y:#x}"
                    );
                }
            }
        }
        let (vrs, values) = ([1u32, 2], [1.0f64, 2.0]);
        assert!(both_usable(vrs.as_ptr(), values.as_ptr()));
        assert_eq!(
            slices(vrs.as_ptr(), values.as_ptr(), 2),
            Some((&vrs[..], &values[..]))
        );
        assert_eq!(slices(std::ptr::null::<u32>(), values.as_ptr(), 0), None);
    }

    /// `usable` is `!is_null() && is_aligned()` for types of every alignment, at NULL, at
    /// every small address, around each power of two and at the top of the address space.
    #[test]
    fn usable_is_non_null_and_aligned() {
        #[repr(align(4096))]
        struct Page;
        fn check<T>(addr: usize) {
            let p = at::<T>(addr);
            assert_eq!(
                usable(p),
                !p.is_null() && p.is_aligned(),
                "{} at {addr:#x}",
                std::any::type_name::<T>()
            );
        }
        let mut addresses: Vec<usize> = (0..=64).collect();
        for b in 0..usize::BITS {
            let p = 1usize << b;
            addresses.extend([p - 1, p, p + 1, p.wrapping_neg(), p.wrapping_neg() - 1]);
        }
        addresses.extend([usize::MAX, usize::MAX - 7, usize::MAX - 8, 0x7fff_fff8]);
        for addr in addresses {
            check::<u8>(addr);
            check::<u16>(addr);
            check::<u32>(addr);
            check::<f64>(addr);
            check::<u128>(addr);
            check::<Page>(addr);
        }
    }
}
