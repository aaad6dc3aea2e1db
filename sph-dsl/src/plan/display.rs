//! The plan as text: effects, passes with their sums, gathers and pair terms, and the rate
//! assembly (`sph explain --stage plan`, and the `PLAN` constant of an emitted scheme).

use super::{PassKind, Plan};
use crate::builtins::Storage;
use crate::graph::{Node, NodeId};
use std::fmt;

impl Plan {
    /// Writes the per-row nodes of `root`, sums shown as their accumulator `S<k>`.
    fn write_assembly(&self, f: &mut fmt::Formatter<'_>, roots: &[NodeId]) -> fmt::Result {
        let g = &self.graph;
        for n in g.reachable(roots, true) {
            let text = match g.node(n) {
                Node::Sum(_) => match self.sums.iter().position(|s| s.node == n) {
                    Some(k) => format!("S{k}"),
                    None => "S?".into(),
                },
                _ => g.describe(n, &self.param_names),
            };
            writeln!(f, "    %{} = {text}", n.0)?;
        }
        Ok(())
    }
}

impl fmt::Display for Plan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let g = &self.graph;
        let d = |id: NodeId| g.describe(id, &self.param_names);
        if !self.effects.is_empty() {
            let list: Vec<String> = self
                .effects
                .iter()
                .enumerate()
                .map(|(k, e)| {
                    let mut tags = Vec::new();
                    if e.always {
                        tags.push("always");
                    }
                    tags.push(if e.pair_level { "pair" } else { "per row" });
                    if self.active & (1 << k) == 0 {
                        tags.push("off");
                    }
                    format!("{} ({})", e.name, tags.join(", "))
                })
                .collect();
            writeln!(f, "effects: {}", list.join(", "))?;
        }
        let eos = if self.evolves_p {
            "pressure evolved by d(p)/dt; acoustic relation for initial and wall states"
        } else {
            "equation of state"
        };
        writeln!(
            f,
            "{eos}: p = %{}   (dp/drho = %{})",
            self.eos.0 .0, self.eos.1 .0
        )?;
        g.write_nodes(f, &[self.eos.0, self.eos.1], &self.param_names)?;
        if let Some((nu, params)) = &self.viscous_limit {
            let when = if params.is_empty() {
                "always".to_string()
            } else {
                format!("while one active effect reads {}", params.join(" and "))
            };
            writeln!(f, "viscous limit: nu = %{} ({when})", nu.0)?;
            g.write_nodes(f, &[*nu], &self.param_names)?;
        }
        for pass in &self.passes {
            let rows = match pass.kind {
                PassKind::Field(_) => "fluid rows, before the equation of state",
                PassKind::Density => "fluid rows, and wall rows when walls evolve density",
                PassKind::Momentum => "fluid rows",
                PassKind::AfterStep => "fluid rows, once after each step",
            };
            writeln!(f, "pair pass `{:?}` over {rows}:", pass.kind)?;
            let terms: Vec<&str> = pass.pair_terms.iter().map(|t| t.name()).collect();
            writeln!(f, "  pair terms: {}", terms.join(", "))?;
            let gathers: Vec<String> = pass
                .gathers
                .iter()
                .map(|(s, l)| format!("{}_{}", s.name(), l.name()))
                .collect();
            writeln!(f, "  gathers: {}", gathers.join(", "))?;
            writeln!(f, "  per pair:")?;
            for &n in &pass.pair_nodes {
                let i = g.info(n);
                writeln!(
                    f,
                    "    %{} = {}   : {:?} {}",
                    n.0,
                    d(n),
                    i.shape,
                    i.loc.name()
                )?;
            }
            for &k in &pass.sums {
                let s = &self.sums[k];
                writeln!(
                    f,
                    "  S{k} += %{}   ({:?}, {:?}; {})",
                    s.body.0,
                    s.shape,
                    s.access,
                    self.sum_effects(k).join(", ")
                )?;
            }
        }
        for &(field, expr) in &self.fields {
            writeln!(
                f,
                "field {} = %{} (Write per fluid row, after its pass):",
                field.name(),
                expr.0
            )?;
            self.write_assembly(f, &[expr])?;
        }
        for r in &self.rates {
            if r.field == Storage::X {
                writeln!(
                    f,
                    "after the step, x += (per fluid row, effects switched at run time):"
                )?;
            } else {
                writeln!(f, "rate d({})/dt ({:?} per row):", r.field.name(), r.access)?;
            }
            for t in &r.terms {
                let level = match t.effect.as_deref() {
                    Some(e)
                        if self
                            .effects
                            .iter()
                            .any(|p| p.name == e && !p.pair_level && !p.always) =>
                    {
                        "   (per-row term, switched at run time)"
                    }
                    _ => "",
                };
                writeln!(
                    f,
                    "  [{}] %{}{level}",
                    t.effect.as_deref().unwrap_or("-"),
                    t.expr.0
                )?;
            }
            let roots: Vec<NodeId> = r.terms.iter().map(|t| t.expr).collect();
            self.write_assembly(f, &roots)?;
            let sum: Vec<String> = roots.iter().map(|n| format!("%{}", n.0)).collect();
            if r.field == Storage::X {
                writeln!(f, "    x += {}", sum.join(" + "))?;
            } else {
                writeln!(f, "    d({})/dt = {}", r.field.name(), sum.join(" + "))?;
            }
        }
        Ok(())
    }
}
