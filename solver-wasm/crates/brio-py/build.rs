//! Links the extension's calls of the C math library's inexact functions (sin, cos, exp, acos, …)
//! to the pure-Rust `libm` crate instead of the system's (glibc), with the linker's `--wrap`.
//!
//! Why: the wasm build has no system math library; its `sin` is compiler-builtins' copy of the
//! same `libm` code (a port of musl's). glibc's functions differ from musl's in the last bit for
//! some inputs, and a solve amplifies such a bit over its iterations (1e-17 at frame 0, 1e-4 rad by
//! frame 20 on Pepper). With the same math functions, the Python and JS States are identical to
//! the last bit (tests/fixtures/parity.*.json). `--wrap` is a GNU ld / lld option: on other
//! platforms the system library stays, and results agree with JS to ~1e-12 rather than exactly.

/// Every inexact libm function of doubles (the exact ones, sqrt, fma, floor, …, agree anyway).
/// Keep in step with `src/math.rs`.
const WRAPPED: [&str; 21] = [
    "sin", "cos", "tan", "sincos", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "exp2", "expm1", "log", "log2", "log10", "log1p", "pow",
    "cbrt", "hypot",
];

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        for name in WRAPPED {
            println!("cargo:rustc-cdylib-link-arg=-Wl,--wrap={name}");
        }
        println!("cargo:rustc-cfg=brio_wrapped_libm");
    }
    println!("cargo:rustc-check-cfg=cfg(brio_wrapped_libm)");
}
