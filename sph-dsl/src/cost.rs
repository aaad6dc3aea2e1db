//! An estimate of the arithmetic and memory traffic of one pair in a pass.
//!
//! Counted as one flop each: `+ - * /`, a comparison, `sqrt`, `exp`, `abs`, `min`, `max`,
//! `select`; a vector operation counts once per component, `dot` as `2D - 1`, `norm` as
//! `2D`, `powi(n)` as `|n| - 1` multiplies, the accumulation `+=` once per component. The
//! geometry costs `D` (the difference `x_j - x_i`, the periodic correction not counted) and
//! `2D - 1` for `r^2`. The kernel evaluation is not in [`Cost::flops`]: it depends on the
//! kernel the scheme runs with, which may differ from the one the block names, so the runtime
//! adds it (`KernelChoice::flops`) for the parts the pass reads, [`Cost::reads_w`] and
//! [`Cost::reads_f`]. Constants hoisted before the loop cost nothing.
//!
//! Bytes are what one pair reads from arrays indexed by `j`: the column index (4 bytes) and
//! each `j` field it gathers (8 bytes a scalar, `8 D` a vector; `V_j = m_j / rho_j` reads two
//! scalars). Values of `i` are read once per row, shared by the row's pairs, and not counted.

use crate::builtins::{Func, Locality, PairTerm, Shape, Storage};
use crate::graph::Node;
use crate::plan::{PairPass, Plan};
use crate::syntax::BinOp;
use std::collections::BTreeSet;

/// Flops (the kernel evaluation excluded) and bytes per pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cost {
    pub flops: u32,
    pub bytes: u32,
    /// The pass reads the kernel value `W`.
    pub reads_w: bool,
    /// The pass reads `F` (`gradW = F dx`).
    pub reads_f: bool,
}

/// The estimate for `pass` in `D` dimensions.
pub fn pass_cost(plan: &Plan, pass: &PairPass, d: u32) -> Cost {
    let g = &plan.graph;
    let size = |shape: Shape| match shape {
        Shape::Scalar => 1,
        Shape::Vector => d,
        Shape::Matrix => d * d,
    };
    let mut flops = 0;
    let terms: BTreeSet<PairTerm> = pass.pair_terms.iter().copied().collect();
    let reads_w = terms.contains(&PairTerm::W);
    let reads_f = terms.contains(&PairTerm::F) || terms.contains(&PairTerm::GradW);
    if reads_w || reads_f || terms.contains(&PairTerm::R2) || terms.contains(&PairTerm::Dx) {
        flops += d; // dx
    }
    if reads_w || reads_f || terms.contains(&PairTerm::R2) {
        flops += 2 * d - 1; // r^2
    }
    let mut j_scalars: BTreeSet<&str> = BTreeSet::new();
    let mut j_vectors: BTreeSet<&str> = BTreeSet::new();
    if terms.contains(&PairTerm::Dx) || reads_w || reads_f {
        j_vectors.insert("x");
    }
    for &n in &pass.pair_nodes {
        let info = g.info(n);
        if info.loc == Locality::Const {
            continue;
        }
        flops += match g.node(n) {
            Node::Neg(_) => size(info.shape),
            Node::Bin(op, a, b) => {
                let widest = size(g.info(*a).shape).max(size(g.info(*b).shape));
                match op {
                    BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div => widest,
                    _ => 1,
                }
            }
            Node::Call(f, args) => match f {
                Func::Dot => 2 * d - 1,
                Func::Norm => 2 * d,
                _ => args
                    .iter()
                    .map(|a| size(g.info(*a).shape))
                    .max()
                    .unwrap_or(1),
            },
            Node::Pow(_, n) => n.unsigned_abs().saturating_sub(1) * size(info.shape),
            Node::Field(Storage::V, _) => 1,
            Node::Field(Storage::Fluid, _) => 1,
            _ => 0,
        };
        if let Node::Field(s, Locality::J) = g.node(n) {
            match s {
                Storage::Rho | Storage::P | Storage::M => {
                    j_scalars.insert(s.name());
                }
                Storage::V => {
                    j_scalars.insert("m");
                    j_scalars.insert("rho");
                }
                Storage::U | Storage::X | Storage::Ug => {
                    j_vectors.insert(s.name());
                }
                // Not a column the pass gathers (and never read at `j`, the check refuses it).
                Storage::Fluid | Storage::Surface | Storage::SurfaceNormal => {}
                Storage::Aux(name) => {
                    if info.shape == Shape::Vector {
                        j_vectors.insert(name.as_str());
                    } else {
                        j_scalars.insert(name.as_str());
                    }
                }
            }
        }
    }
    for &k in &pass.sums {
        flops += size(plan.sums[k].shape);
    }
    let bytes = 4 + 8 * j_scalars.len() as u32 + 8 * d * j_vectors.len() as u32;
    Cost {
        flops,
        bytes,
        reads_w,
        reads_f,
    }
}
