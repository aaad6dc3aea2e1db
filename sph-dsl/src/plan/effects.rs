//! What each effect's terms need, the effect sets a scheme is compiled for, and the plan of
//! one set (see the module docs of [`super`]).

use super::{EffectPlan, Plan, PlannedRate, PlannedTerm, MAX_VARIANTS};
use crate::check::{Checked, Effects};
use crate::graph::{Graph, Node};

/// What each effect's terms need.
pub(super) fn effect_plans(g: &Graph, checked: &Checked, rates: &[PlannedRate]) -> Vec<EffectPlan> {
    checked
        .effects
        .decls
        .iter()
        .map(|d| {
            let mut e = EffectPlan {
                name: d.name.clone(),
                always: d.always,
                pair_level: false,
                params: Vec::new(),
                rates: Vec::new(),
                body_force: false,
            };
            for r in rates {
                for t in r
                    .terms
                    .iter()
                    .filter(|t| t.effect.as_deref() == Some(&d.name))
                {
                    if !e.rates.contains(&r.field) {
                        e.rates.push(r.field);
                    }
                    for n in g.reachable(&[t.expr], false) {
                        match *g.node(n) {
                            Node::Sum(_) => e.pair_level = true,
                            Node::BodyForce => e.body_force = true,
                            Node::Param(k) if !e.params.contains(&k) => e.params.push(k),
                            _ => {}
                        }
                    }
                }
            }
            e.params.sort_unstable();
            e
        })
        .collect()
}

/// The effect sets to compile (see the module docs), and whether they are all the valid ones.
pub(super) fn variants(effects: &[EffectPlan], decls: &Effects) -> (Vec<u64>, bool) {
    let mut fixed = 0u64; // always-on, row-level and after-step effects: in every variant
    let mut free = Vec::new(); // switchable pair-level effects
    for (k, e) in effects.iter().enumerate() {
        if e.always || !e.pair_level || e.only_after_step() {
            fixed |= 1 << k;
        } else {
            free.push(k);
        }
    }
    // Switchable row-level and after-step effects are guarded at run time, not told apart
    // by variants: two of them may be exclusive (`sun2017`'s `shifting` and
    // `shifting_surface`), so only the always-on ones take part in the exclusions here.
    let always = effects
        .iter()
        .enumerate()
        .filter(|(_, e)| e.always)
        .fold(0u64, |m, (k, _)| m | (1 << k));
    let valid = decls
        .combinations(always, &free)
        .map(|sets| sets.into_iter().map(|m| m | fixed).collect::<Vec<u64>>());
    match (&decls.specialise, valid) {
        (None, Some(all)) if all.len() <= MAX_VARIANTS => (all, true),
        // `check::effects::check_variant_count` refuses a block whose switchable pair
        // effects combine in more ways without `specialise:` (it counts a term as pair-level
        // wherever it has a `sum_j`, the graph only where one is left after folding, so the
        // count here is never larger): every set then runs the generic variant.
        (None, _) => (Vec::new(), false),
        (Some(sets), valid) => {
            let mut list: Vec<u64> = Vec::new();
            for set in sets {
                let m = set.iter().fold(0u64, |m, &k| m | (1 << k));
                // Only the switchable pair-level part tells variants apart.
                let m = fixed | free.iter().fold(0, |acc, &k| acc | (m & (1 << k)));
                if !list.contains(&m) {
                    list.push(m);
                }
            }
            let complete = valid.is_some_and(|v| v.iter().all(|m| list.contains(m)));
            (list, complete)
        }
    }
}

impl Plan {
    /// The plan of the effect set `active` (bit `k` for effect `k`): the terms of the other
    /// effects dropped, and the sums, pair terms, gathers and passes only they needed.
    pub fn restrict(&self, active: u64) -> Plan {
        let mut plan = self.clone();
        plan.active = active;
        for r in &mut plan.rates {
            let keep: Vec<PlannedTerm> = r
                .terms
                .iter()
                .filter(|t| {
                    t.effect
                        .as_deref()
                        .and_then(|e| self.effects.iter().position(|p| p.name == e))
                        .is_none_or(|k| active & (1 << k) != 0)
                })
                .cloned()
                .collect();
            r.terms = keep;
        }
        plan.rates.retain(|r| !r.terms.is_empty());
        let (sums, passes) = super::schedule(&plan.graph, &plan.fields, &plan.rates);
        plan.sums = sums;
        plan.passes = passes;
        plan
    }

    /// The effects (`-` for untagged terms) whose terms read sum slot `k`.
    pub fn sum_effects(&self, k: usize) -> Vec<&str> {
        let node = self.sums[k].node;
        let mut out: Vec<&str> = Vec::new();
        for r in &self.rates {
            for t in &r.terms {
                let name = t.effect.as_deref().unwrap_or("-");
                if !out.contains(&name) && self.graph.reachable(&[t.expr], true).contains(&node) {
                    out.push(name);
                }
            }
        }
        for &(_, e) in &self.fields {
            if !out.contains(&"-") && self.graph.reachable(&[e], true).contains(&node) {
                out.push("-");
            }
        }
        out
    }

    /// The names of the effects of `set`.
    pub fn effect_names(&self, set: u64) -> Vec<&str> {
        self.effects
            .iter()
            .enumerate()
            .filter(|(k, _)| set & (1 << k) != 0)
            .map(|(_, e)| e.name.as_str())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use crate::builtins::Storage;
    use crate::plan::{PassKind, Plan};
    use quote::quote;

    /// A block with a density pass (continuity, diffusion), a momentum pass (pressure,
    /// viscosity) and a row-level body force.
    fn plan() -> Plan {
        crate::compile(quote! {
            pub scheme Passes {
                kernel: wendland_c2;
                param c0: m/s, rho0: kg/m^3, nu: m^2/s, delta: 1;
                field rho: kg/m^3, p: Pa, u: vec m/s;
                p = c0 * c0 * (rho - rho0);
                effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
                effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
                effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
                effect viscosity: d(u)/dt += 8 * nu * sum_j(dot(u_i - u_j, dx_ij) / (r2_ij + 0.01 * h * h) * gradW_ij * V_j);
                effect gravity: d(u)/dt += body_force;
                limit viscous: nu;
                d(x)/dt = u;
            }
        })
        .unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()))
        .plan
    }

    fn bit(p: &Plan, name: &str) -> u64 {
        1 << p.effects.iter().position(|e| e.name == name).unwrap()
    }

    /// Every combination of the four pair-level effects is compiled, the row-level body
    /// force in all of them (it is a branch per row, not a variant).
    #[test]
    fn variants_are_the_combinations_of_the_pair_level_effects() {
        let p = plan();
        assert_eq!(p.variants.len(), 16, "{:?}", p.variants);
        assert!(p.complete);
        let gravity = bit(&p, "gravity");
        assert!(p.variants.iter().all(|v| v & gravity != 0));
        assert!(!p.effects[gravity.trailing_zeros() as usize].pair_level);
    }

    /// Two exclusive `after_step` effects (each guarded at run time, like a body force) are
    /// in every variant: before, the exclusion emptied the list, and the emitted scheme had
    /// no variant to run.
    #[test]
    fn exclusive_after_step_effects_leave_the_variants_whole() {
        let p = crate::compile(quote! {
            pub scheme Shifted {
                kernel: wendland_c2;
                param c0: m/s, rho0: kg/m^3, nu: m^2/s;
                field rho: kg/m^3, p: Pa, u: vec m/s;
                p = c0 * c0 * (rho - rho0);
                effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
                effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
                effect viscosity: d(u)/dt += 8 * nu * sum_j(dot(u_i - u_j, dx_ij) / (r2_ij + 0.01 * h * h) * gradW_ij * V_j);
                effect blind: after_step x += -h * dt * u_max * sum_j(gradW_ij * V_j);
                effect aware: after_step x += -h * dt * u_max * select(surface_i > 1.5, 0, 1) * sum_j(gradW_ij * V_j);
                exclusive: blind, aware;
                always: continuity, pressure;
                limit viscous: nu;
                d(x)/dt = u;
            }
        })
        .unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()))
        .plan;
        assert_eq!(p.variants.len(), 2, "{:?}", p.variants);
        assert!(p.complete);
        let both = bit(&p, "blind") | bit(&p, "aware");
        assert!(p.variants.iter().all(|v| v & both == both));
    }

    /// Restricting to the density effects drops the momentum pass and its sums; restricting
    /// to one momentum effect keeps only that effect's sum in the momentum pass.
    #[test]
    fn restrict_drops_the_passes_and_sums_only_inactive_effects_need() {
        let p = plan();
        let full_momentum = p
            .pass(PassKind::Momentum)
            .expect("a momentum pass")
            .sums
            .len();
        let density = p.restrict(bit(&p, "continuity") | bit(&p, "diffusion"));
        assert!(density.pass(PassKind::Momentum).is_none());
        assert_eq!(density.pass(PassKind::Density).unwrap().sums.len(), 2);
        assert!(density.rate(Storage::U).is_none());
        let pressure = p.restrict(bit(&p, "continuity") | bit(&p, "pressure"));
        let m = pressure.pass(PassKind::Momentum).unwrap();
        assert!(
            m.sums.len() < full_momentum,
            "{} of {full_momentum}",
            m.sums.len()
        );
        assert_eq!(
            pressure.effect_names(pressure.active),
            ["continuity", "pressure"]
        );
    }
}
