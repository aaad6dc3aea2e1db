//! The block's kernel: a library kernel it names, or one it defines, resolved and lowered
//! (see [`crate::kernel`]) so that the check knows its support and the emitter its
//! descriptor.

use crate::diagnostics::{did_you_mean, Diagnostics};
use crate::kernel::emit::static_name;
use crate::kernel::lower::{lower, Lowered};
use crate::kernel::KernelItem;
use crate::library;
use crate::syntax::{Item, KernelSpec, SchemeDef};
use proc_macro2::TokenStream;
use quote::quote;

/// The kernel a checked scheme runs with by default.
#[derive(Clone)]
pub struct CheckedKernel {
    /// The support in units of `h` (the block's number for a parameterised support).
    pub support: f64,
    pub lowered: Lowered,
    /// The path of the descriptor static.
    pub path: TokenStream,
    /// The block's own kernel item, whose descriptor is emitted beside the scheme.
    pub item: Option<KernelItem>,
}

impl CheckedKernel {
    /// As a block writes it: `gaussian(3)`, `wendland_c2`.
    pub fn label(&self) -> String {
        match self.lowered.support_param {
            Some(_) => format!("{}({})", self.lowered.name, self.support),
            None => self.lowered.name.clone(),
        }
    }
}

/// Resolves the block's `kernel: NAME;` against the kernels it defines and the library's.
/// `spec` is the `kernel:` item, if any; `None` (with errors in `diag`) when there is no
/// usable kernel.
pub fn resolve(
    def: &SchemeDef,
    spec: Option<&KernelSpec>,
    diag: &mut Diagnostics,
) -> Option<CheckedKernel> {
    let own: Vec<&KernelItem> = def
        .items
        .iter()
        .filter_map(|i| match i {
            Item::KernelItem(k) => Some(&**k),
            _ => None,
        })
        .collect();
    let mut lowered_own = Vec::new();
    let mut ok = true;
    for (n, k) in own.iter().enumerate() {
        let name = k.name.to_string();
        if library::kernel_names().any(|l| l == name) {
            diag.error(
                k.name.span(),
                format!("the library has a kernel called `{name}`: give this one another name, or write `kernel: {name};` to use the library's"),
            );
            ok = false;
            continue;
        }
        if own[..n].iter().any(|o| o.name == k.name) {
            diag.error(
                k.name.span(),
                format!("the kernel `{name}` is defined twice"),
            );
            ok = false;
            continue;
        }
        match lower(k, diag) {
            Some(l) => lowered_own.push((*k, l)),
            None => ok = false,
        }
    }
    let Some(spec) = spec else {
        return match (own.len(), lowered_own.pop()) {
            (1, Some((k, l))) => Some(CheckedKernel {
                support: l.support,
                path: {
                    let s = static_name(&l.name);
                    quote!(#s)
                },
                lowered: l,
                item: Some(k.clone()),
            }),
            (0, _) => {
                if !def.broken_head("kernel") {
                    diag.error(
                        def.name.span(),
                        format!(
                            "no kernel: add `kernel: wendland_c2;` (the library has {}), or define one with `kernel name {{ ... }}`",
                            library::kernel_names().collect::<Vec<_>>().join(", ")
                        ),
                    );
                }
                None
            }
            _ => {
                if ok {
                    diag.error(
                        def.name.span(),
                        "the block defines several kernels: say which it uses with `kernel: NAME;`",
                    );
                }
                None
            }
        };
    };
    let name = spec.name.to_string();
    for (k, _) in &lowered_own {
        if k.name != spec.name {
            diag.error(
                k.name.span(),
                format!(
                    "the kernel `{}` is defined but the block uses `{name}`",
                    k.name
                ),
            );
        }
    }
    let (lowered, item, path) =
        if let Some((k, l)) = lowered_own.iter().find(|(k, _)| k.name == spec.name) {
            let s = static_name(&l.name);
            (l.clone(), Some((*k).clone()), quote!(#s))
        } else if own.iter().any(|k| k.name == spec.name) {
            // Defined in the block, with errors of its own.
            return None;
        } else {
            match library::kernel(&name) {
                Some(Ok(item)) => {
                    let mut inner = Diagnostics::default();
                    let Some(l) = lower(&item, &mut inner) else {
                        diag.error(
                            spec.name.span(),
                            format!(
                                "the library kernel `{name}` does not compile: {}",
                                inner.messages().join("; ")
                            ),
                        );
                        return None;
                    };
                    let s = static_name(&name);
                    (l, None, quote!(::sph::kernels::#s))
                }
                Some(Err(e)) => {
                    diag.error(
                        spec.name.span(),
                        format!("the library kernel `{name}` does not parse: {e}"),
                    );
                    return None;
                }
                None => {
                    let mut candidates: Vec<String> =
                        library::kernel_names().map(String::from).collect();
                    candidates.extend(own.iter().map(|k| k.name.to_string()));
                    diag.error(
                        spec.name.span(),
                        format!(
                            "unknown kernel `{name}`: the library has {}{}",
                            library::kernel_names().collect::<Vec<_>>().join(", "),
                            did_you_mean(&name, candidates.iter().map(String::as_str)),
                        ),
                    );
                    return None;
                }
            }
        };
    let support = match (spec.support, &lowered.support_param) {
        (None, _) => lowered.support,
        (Some((s, _)), Some(_)) => s,
        (Some((_, span)), None) => {
            diag.error(
                span,
                format!(
                    "`{name}` has a fixed support ({} h) and no parameter: write `kernel: {name};`",
                    lowered.support
                ),
            );
            return None;
        }
    };
    ok.then_some(CheckedKernel {
        support,
        lowered,
        path,
        item,
    })
}
