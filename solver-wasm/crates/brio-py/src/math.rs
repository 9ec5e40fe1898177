//! The targets of the linker's `--wrap` of the C math functions (see build.rs): `__wrap_sin` is
//! what every call of `sin` in the extension (brio-core, nalgebra, parry, std) reaches, and it is
//! the `libm` crate's `sin`, the code the wasm build's `sin` is made from.

use std::os::raw::c_double as D;

macro_rules! wrap {
    ($($wrapper:ident => $f:ident($($arg:ident),*);)*) => {
        $(
            #[no_mangle]
            pub extern "C" fn $wrapper($($arg: D),*) -> D {
                libm::$f($($arg),*)
            }
        )*
    };
}

wrap! {
    __wrap_sin => sin(x);
    __wrap_cos => cos(x);
    __wrap_tan => tan(x);
    __wrap_asin => asin(x);
    __wrap_acos => acos(x);
    __wrap_atan => atan(x);
    __wrap_atan2 => atan2(y, x);
    __wrap_sinh => sinh(x);
    __wrap_cosh => cosh(x);
    __wrap_tanh => tanh(x);
    __wrap_exp => exp(x);
    __wrap_exp2 => exp2(x);
    __wrap_expm1 => expm1(x);
    __wrap_log => log(x);
    __wrap_log2 => log2(x);
    __wrap_log10 => log10(x);
    __wrap_log1p => log1p(x);
    __wrap_pow => pow(x, y);
    __wrap_cbrt => cbrt(x);
    __wrap_hypot => hypot(x, y);
}

/// LLVM merges a `sin` and a `cos` of the same value into one `sincos` call on GNU targets; wasm
/// has no `sincos` and computes the two apart, so this does too.
///
/// # Safety
/// `s` and `c` point to writable doubles (LLVM's own call passes two stack slots).
#[no_mangle]
pub unsafe extern "C" fn __wrap_sincos(x: D, s: *mut D, c: *mut D) {
    *s = libm::sin(x);
    *c = libm::cos(x);
}
