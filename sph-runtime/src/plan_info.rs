//! What a compiled scheme reports about the code it runs for its effect set: the passes over
//! the pair list, what each evaluates and gathers per pair, and an estimate of its cost.
//! `sph plan SCENE` prints it.

use crate::kernel::KernelChoice;
use std::fmt;

/// One loop over the pair list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PassInfo {
    /// `density`, `momentum` or `field NAME`.
    pub kind: &'static str,
    /// Which rows it runs over.
    pub rows: &'static str,
    /// Effects whose sums it computes (`-`: terms without an effect).
    pub effects: &'static [&'static str],
    /// Built-in pair terms evaluated per pair (`dx_ij`, `r2_ij`, `W_ij`, `F_ij`).
    pub pair_terms: &'static [&'static str],
    /// Fields read per pair (`rho_j`, `u_i`, ...).
    pub gathers: &'static [&'static str],
    /// Estimated floating-point operations per pair, the kernel evaluation excluded (see
    /// `sph_dsl::cost`; [`PlanInfo::flops`] adds it).
    pub flops: u32,
    /// Estimated bytes read per pair from `j`-indexed arrays, the column index included.
    pub bytes: u32,
    /// The pass reads the kernel value `W`.
    pub reads_w: bool,
    /// The pass reads `F` (`gradW = F dx`).
    pub reads_f: bool,
}

/// The plan a scheme runs with its current effects.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanInfo {
    pub scheme: &'static str,
    /// The number of space dimensions the scheme runs in (its `D`).
    pub dimension: usize,
    /// The dimensions its block was checked for (`dimensions: ...;`).
    pub checked_in: &'static [usize],
    /// The kernel the scheme runs with.
    pub kernel: KernelChoice,
    /// The effects switched on.
    pub effects: Vec<&'static str>,
    /// False when the set runs the generic variant (every pair term computed).
    pub specialised: bool,
    /// Number of effect sets compiled into specialised code.
    pub variants: usize,
    /// The passes a step's rate evaluation runs.
    pub passes: &'static [PassInfo],
    /// The whole plan as text (the compiler's `Display`).
    pub text: &'static str,
}

impl PlanInfo {
    /// Estimated flops per pair of `pass`, its kernel evaluation included.
    pub fn flops(&self, pass: &PassInfo) -> u32 {
        pass.flops + self.kernel.flops(pass.reads_w, pass.reads_f)
    }

    /// True when some pass evaluates sums of `effect`.
    pub fn pass_effects_contain(&self, effect: &str) -> bool {
        self.passes.iter().any(|p| p.effects.contains(&effect))
    }
}

impl fmt::Display for PlanInfo {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "scheme: {}", self.scheme)?;
        let checked: Vec<String> = self.checked_in.iter().map(|d| format!("{d}D")).collect();
        writeln!(
            f,
            "dimension: {}D (the block is checked for {})",
            self.dimension,
            checked.join(", ")
        )?;
        writeln!(f, "active effects: {}", self.effects.join(", "))?;
        writeln!(
            f,
            "kernel: {}; code: {} ({} effect sets compiled)",
            self.kernel.label(),
            if self.specialised {
                "specialised for this effect set"
            } else {
                "generic variant (this set is not compiled on its own)"
            },
            self.variants
        )?;
        for p in self.passes {
            writeln!(f, "pass `{}` over {}:", p.kind, p.rows)?;
            writeln!(f, "  sums of: {}", p.effects.join(", "))?;
            writeln!(f, "  pair terms: {}", p.pair_terms.join(", "))?;
            writeln!(f, "  gathers: {}", p.gathers.join(", "))?;
            writeln!(
                f,
                "  per pair (estimate): {} flops, {} bytes",
                self.flops(p),
                p.bytes
            )?;
        }
        let (flops, bytes) = self
            .passes
            .iter()
            .fold((0, 0), |(f, b), p| (f + self.flops(p), b + p.bytes));
        write!(
            f,
            "all passes, per pair (estimate): {flops} flops, {bytes} bytes"
        )
    }
}
