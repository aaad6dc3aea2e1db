//! The library's smoothing kernels, each written once as a kernel item in its own file and
//! found by name ([`by_name`]) by scenes, the study and `sph explain`; a scheme block names
//! one with `kernel: NAME;` (the compiler reads the same files).
//!
//! Each file here but this one holds one kernel item named as its file (its module docs give
//! the source); the build script declares the modules and lists them in [`LIBRARY`], and the
//! compiler reads the same files, so adding a kernel is adding its file. `sph explain
//! --kernel NAME` prints one as written and as compiled.

include!(concat!(env!("OUT_DIR"), "/kernel_library.rs"));

use sph_runtime::kernel::{KernelChoice, KernelDef};

/// The library kernel called `name`.
pub fn by_name(name: &str) -> Option<&'static KernelDef> {
    LIBRARY.iter().copied().find(|k| k.name == name)
}

/// The library's names, for error messages.
pub fn names() -> Vec<&'static str> {
    LIBRARY.iter().map(|k| k.name).collect()
}

/// The library kernel called `name` with its support parameter (if it has one) set to
/// `support` (in units of `h`); an error names what is wrong.
pub fn choose(name: &str, support: Option<f64>) -> Result<KernelChoice, crate::Error> {
    let def = by_name(name).ok_or_else(|| crate::Error::unknown("kernel", name, names()))?;
    match support {
        None => Ok(KernelChoice::of(def)),
        Some(s) => Ok(KernelChoice::with_support(def, s)?),
    }
}

/// The kernel as written and as compiled, for `sph explain --kernel NAME`.
pub fn describe(def: &KernelDef) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "kernel `{}`: {}", def.name, def.summary);
    let _ = writeln!(s, "as written: {}", def.source);
    let support = match def.support_param {
        Some(p) => format!("{p} h (default {})", def.support),
        None => format!("{} h", def.support),
    };
    let _ = writeln!(
        s,
        "support: {support}{}",
        if def.truncated { ", truncated" } else { "" }
    );
    for (d, sigma) in def.sigma.iter().enumerate().filter(|(_, s)| **s > 0.0) {
        let _ = writeln!(s, "sigma_{}: {sigma:.15}", d + 1);
    }
    let x = if def.even { "s = q^2" } else { "q" };
    let _ = writeln!(
        s,
        "compiled, in {x} (W = sigma_d/h^d w, F = -(1/r) dW/dr = sigma_d/h^(d+2) f):"
    );
    let poly = |f: &sph_runtime::kernel::Factored| {
        let c: Vec<String> = f.c.iter().map(|c| format!("{c:.6e}")).collect();
        let r = format!("[{}]", c.join(", "));
        if f.power == 0 {
            r
        } else {
            format!("({} - x)^{} {r}", f.root, f.power)
        }
    };
    for p in def.pieces {
        let end = if p.end.is_infinite() {
            "the support".to_string()
        } else {
            format!("x = {}", p.end)
        };
        let exp = if p.exp.is_empty() {
            String::new()
        } else {
            format!(" exp({:?})", p.exp)
        };
        let over_q = if p.f_over_q { " / q" } else { "" };
        let _ = writeln!(
            s,
            "  up to {end}: w = {}{exp}, f = {}{exp}{over_q}",
            poly(&p.w),
            poly(&p.f)
        );
    }
    let _ = write!(
        s,
        "flops: W {}, F {}, both {}",
        def.flops[0], def.flops[1], def.flops[2]
    );
    s
}
