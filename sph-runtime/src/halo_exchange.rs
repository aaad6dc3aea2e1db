//! The [`Halo`] of one rank over a [`Transport`]: ownership by a [`Decomposition`], halo
//! copies, migration and rebalancing.
//!
//! **Ownership and halo.** Ranks own contiguous Morton ranges of cells of edge
//! `reach = R + margin` (`R` the kernel's support). A particle of rank `r` in cell `c` is
//! copied to every other rank that owns a cell of `c`'s `3^D` stencil: so every rank holds a
//! copy of each particle within `reach` of a cell it owns, which is every neighbour its
//! particles can have until some particle has moved `margin / 2`.
//!
//! **Rebuilds.** At the start of a step the ranks agree on the largest displacement of any
//! particle since the halo was built (a max over ranks); once it passes `margin / 4` (the
//! other quarter is left for the step about to be taken), or every `rebuild_every` steps,
//! the halo is rebuilt: particles whose cell another rank now owns migrate to it (with
//! everything stored per particle: state, auxiliary columns, rates, surface class), and the
//! halo copies are sent afresh. Every `rebalance_every` rebuilds, or when a rank holds more
//! than `(1 + max_imbalance)` times its share, the key ranges are first recut from every
//! rank's count of particles per cell (an all-gather of those counts), which gives the same
//! cut as [`Decomposition::balanced`] of all particles.
//!
//! **Exchanges.** Between rebuilds each rank sends each rank whose halo holds some of its
//! particles one message per exchange, with the asked-for fields of those particles in id
//! order; a rank that holds no copy of another's particles exchanges nothing with it.

use crate::decomposition::{key_counts, merge_key_counts, Decomposition};
use crate::domain::Domain;
use crate::free_surface::SurfaceClass;
use crate::halo::{Copies, Field, Halo, HaloStats, Local};
use crate::neighbours::CellGrid;
use crate::particles::Particles;
use crate::scheme::{RateSet, Rates};
use crate::transport::Transport;
use crate::vector::Vector;

/// When a rank rebuilds its halo and recuts the decomposition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HaloConfig {
    /// The interaction radius `R` (the kernel's support).
    pub radius: f64,
    /// How far past `R` the halo reaches; it is rebuilt once a particle has moved a quarter
    /// of it.
    pub margin: f64,
    /// Rebuild at least every this many steps (0: only when particles moved far enough).
    pub rebuild_every: u64,
    /// Recut the key ranges every this many rebuilds (0: only for imbalance).
    pub rebalance_every: u64,
    /// Recut when the fullest rank holds more than `1 + max_imbalance` times its share.
    pub max_imbalance: f64,
}

impl HaloConfig {
    /// A halo `margin` past the support `radius`, rebuilt when particles moved, rebalanced
    /// at 10% imbalance.
    pub fn new(radius: f64, margin: f64) -> Self {
        Self {
            radius,
            margin,
            rebuild_every: 0,
            rebalance_every: 0,
            max_imbalance: 0.1,
        }
    }
}

/// One rank's halo.
pub struct RankHalo<const D: usize> {
    transport: Box<dyn Transport>,
    domain: Domain<D>,
    config: HaloConfig,
    decomposition: Option<Decomposition<D>>,
    owned: Vec<bool>,
    /// Per rank whose halo holds some of ours: the local indices sent, in storage order.
    send: Vec<(usize, Vec<usize>)>,
    /// Per rank some of whose particles we copy: the local indices of the copies, in the
    /// order it sends them.
    recv: Vec<(usize, Vec<usize>)>,
    /// Positions when the halo was built.
    built_at: Vec<Vector<D>>,
    steps_since_rebuild: u64,
    rebuilds_since_rebalance: u64,
    stats: HaloStats,
}

impl<const D: usize> RankHalo<D> {
    /// The halo of the rank `transport` is, in `domain`. The first
    /// [`Halo::redistribute`] expects every rank to hold every particle (the scene as built
    /// in one process) and keeps this rank's and its halo.
    pub fn new(transport: Box<dyn Transport>, domain: Domain<D>, config: HaloConfig) -> Self {
        Self {
            transport,
            domain,
            config,
            decomposition: None,
            owned: Vec::new(),
            send: Vec::new(),
            recv: Vec::new(),
            built_at: Vec::new(),
            steps_since_rebuild: 0,
            rebuilds_since_rebalance: 0,
            stats: HaloStats::default(),
        }
    }

    /// The current decomposition (none before the first distribution).
    pub fn decomposition(&self) -> Option<&Decomposition<D>> {
        self.decomposition.as_ref()
    }

    /// The transport (its traffic counts, for one).
    pub fn transport(&self) -> &dyn Transport {
        self.transport.as_ref()
    }

    fn reach(&self) -> f64 {
        self.config.radius + self.config.margin
    }

    fn others(&self) -> Vec<usize> {
        let me = self.transport.rank();
        (0..self.transport.size()).filter(|&r| r != me).collect()
    }

    /// The key ranges recut over every rank's particles `x[i]` with `keep(i)`.
    fn rebalance(&mut self, x: &[Vector<D>], keep: impl Fn(usize) -> bool) {
        let grid = CellGrid::new(&self.domain, self.reach());
        let kept = (0..x.len()).filter(|&i| keep(i)).map(|i| &x[i]);
        let mine: Vec<f64> = key_counts(&grid, kept)
            .iter()
            .flat_map(|&(k, n)| [f64::from_bits(k), n as f64])
            .collect();
        let mut all: Vec<(u64, usize)> = self
            .all_gather(&mine)
            .iter()
            .flat_map(|m| m.chunks(2).map(|c| (c[0].to_bits(), c[1] as usize)))
            .collect();
        all.sort_unstable();
        let merged = merge_key_counts(all);
        self.decomposition = Some(Decomposition::from_key_counts(
            grid,
            &merged,
            self.transport.size(),
        ));
        self.stats.rebalances += 1;
        self.rebuilds_since_rebalance = 0;
    }

    /// Sends the owned particles of `local` that another rank now owns to it, receives
    /// those it now owns, then sends and receives the halo copies, and stores the new local
    /// set sorted by kind and storage key ([`crate::particles`]).
    fn rebuild(&mut self, local: Local<'_, D>, owned: &[bool]) {
        let me = self.transport.rank();
        let d = self.decomposition.take().expect("decomposed");
        let record = Record::of(local.particles, local.surface);
        let pack = |i| record.one(local.particles, local.rates, local.surface, i);
        // Migration: every owned particle whose cell is another rank's goes there.
        let mut staying = Vec::new();
        let mut leaving: Vec<Vec<f64>> = vec![Vec::new(); self.transport.size()];
        for i in (0..local.particles.len()).filter(|&i| owned[i]) {
            let o = d.owner(&local.particles.x[i]);
            if o == me {
                staying.push(pack(i));
            } else {
                leaving[o].extend(pack(i));
                self.stats.migrated += 1;
            }
        }
        let others = self.others();
        let messages = others
            .iter()
            .map(|&r| (r, std::mem::take(&mut leaving[r])))
            .collect();
        let arrived = self.send_and_receive(messages, &others, false);
        let mut mine: Vec<Vec<f64>> = staying;
        for m in &arrived {
            mine.extend(m.chunks(record.width).map(<[f64]>::to_vec));
        }
        mine.sort_by_key(|r| record.order(r));
        // Halo copies: each owned particle goes to the ranks owning its stencil's cells.
        let mut copies: Vec<Vec<f64>> = vec![Vec::new(); self.transport.size()];
        let mut sent: Vec<Vec<usize>> = vec![Vec::new(); self.transport.size()];
        for (k, r) in mine.iter().enumerate() {
            for s in d.ranks_near(&record.position(r), me) {
                copies[s].extend_from_slice(r);
                sent[s].push(k);
            }
        }
        let messages = others
            .iter()
            .map(|&r| (r, std::mem::take(&mut copies[r])))
            .collect();
        let received = self.send_and_receive(messages, &others, false);
        // The new local set: owned records tagged by their index in `mine`, copies by their
        // sender and place in its message.
        enum From {
            Mine(usize),
            Copy(usize, usize),
        }
        let mut all: Vec<(Vec<f64>, From)> = mine
            .into_iter()
            .enumerate()
            .map(|(k, r)| (r, From::Mine(k)))
            .collect();
        for (m, &s) in received.iter().zip(&others) {
            for (k, r) in m.chunks(record.width).enumerate() {
                all.push((r.to_vec(), From::Copy(s, k)));
            }
        }
        all.sort_by_key(|(r, _)| record.order(r));
        let mut local_of_mine = vec![0; all.len()];
        let mut recv: Vec<(usize, Vec<usize>)> = others
            .iter()
            .zip(&received)
            .filter(|(_, m)| !m.is_empty())
            .map(|(&s, m)| (s, vec![0; m.len() / record.width]))
            .collect();
        self.owned = Vec::with_capacity(all.len());
        for (i, (_, from)) in all.iter().enumerate() {
            match *from {
                From::Mine(k) => local_of_mine[k] = i,
                From::Copy(s, k) => {
                    let slot = recv.iter_mut().find(|(r, _)| *r == s).expect("sender");
                    slot.1[k] = i;
                }
            }
            self.owned.push(matches!(from, From::Mine(_)));
        }
        self.recv = recv;
        self.send = (0..self.transport.size())
            .filter(|&s| !sent[s].is_empty())
            .map(|s| (s, sent[s].iter().map(|&k| local_of_mine[k]).collect()))
            .collect();
        let records: Vec<Vec<f64>> = all.into_iter().map(|(r, _)| r).collect();
        record.unpack(&records, local.particles, local.rates, local.surface);
        self.stats.record_bytes = 8 * record.width as u64;
        self.decomposition = Some(d);
        self.built_at = local.particles.x.clone();
        self.steps_since_rebuild = 0;
        self.rebuilds_since_rebalance += 1;
        self.stats.rebuilds += 1;
    }

    /// The fullest rank's count over the mean, minus one.
    fn imbalance(&mut self) -> f64 {
        let mine = self.owned.iter().filter(|&&o| o).count() as f64;
        let counts: Vec<f64> = self.all_gather(&[mine]).concat();
        let total: f64 = counts.iter().sum();
        if total == 0.0 {
            return 0.0;
        }
        counts.iter().fold(0.0, |m: f64, &c| m.max(c)) * counts.len() as f64 / total - 1.0
    }

    /// [`Transport::all_gather`], counted in the stats.
    fn all_gather(&mut self, value: &[f64]) -> Vec<Vec<f64>> {
        self.stats.reductions += 1;
        self.transport.all_gather(value)
    }

    /// [`Transport::exchange`], counted in the stats (as a halo exchange between rebuilds
    /// when `exchange`, else as a rebuild's traffic).
    fn send_and_receive(
        &mut self,
        messages: Vec<(usize, Vec<f64>)>,
        from: &[usize],
        exchange: bool,
    ) -> Vec<Vec<f64>> {
        let bytes: u64 = messages.iter().map(|m| 8 * m.1.len() as u64).sum();
        let count = messages.len() as u64;
        if exchange {
            self.stats.exchanges += 1;
            self.stats.exchange_messages += count;
            self.stats.exchange_bytes += bytes;
        } else {
            self.stats.rebuild_messages += count;
            self.stats.rebuild_bytes += bytes;
        }
        self.transport.exchange(messages, from)
    }

    /// Sends the values `put` writes of the particles in the send lists (kind `copies`) and
    /// gives `get` the received ones at their copies' indices.
    fn exchange(
        &mut self,
        kinds: impl Fn(usize) -> bool,
        width: usize,
        put: impl Fn(usize, &mut Vec<f64>),
        mut get: impl FnMut(usize, &[f64]),
    ) {
        let messages = self
            .send
            .iter()
            .map(|(s, list)| {
                let mut m = Vec::new();
                for &i in list.iter().filter(|&&i| kinds(i)) {
                    put(i, &mut m);
                }
                (*s, m)
            })
            .collect();
        let from: Vec<usize> = self.recv.iter().map(|r| r.0).collect();
        let got = self.send_and_receive(messages, &from, true);
        for ((_, list), m) in self.recv.iter().zip(&got) {
            let targets = list.iter().filter(|&&i| kinds(i));
            for (&i, values) in targets.zip(m.chunks(width.max(1))) {
                get(i, values);
            }
        }
    }
}

impl<const D: usize> Halo<D> for RankHalo<D> {
    fn rank(&self) -> usize {
        self.transport.rank()
    }

    fn ranks(&self) -> usize {
        self.transport.size()
    }

    fn redistribute(&mut self, local: Local<'_, D>, force: bool) -> bool {
        if self.decomposition.is_none() {
            // Every rank holds every particle: cut, then keep this rank's.
            let x = &local.particles.x;
            let reach = self.reach();
            self.decomposition = Some(Decomposition::balanced(
                x,
                &self.domain,
                reach,
                self.transport.size(),
            ));
            self.stats.rebalances += 1;
            let d = self.decomposition.as_ref().unwrap();
            let me = self.transport.rank();
            let owned: Vec<bool> = x.iter().map(|p| d.owner(p) == me).collect();
            // No particle leaves: every rank already holds its own.
            self.rebuild_owned_only(local, &owned);
            return true;
        }
        self.steps_since_rebuild += 1;
        let moved = (0..local.particles.len())
            .filter(|&i| self.owned[i])
            .map(|i| {
                self.domain
                    .delta(&self.built_at[i], &local.particles.x[i])
                    .norm()
            })
            .fold(0.0, f64::max);
        let moved = self.max(moved);
        let due = force
            || moved > 0.25 * self.config.margin
            || (self.config.rebuild_every > 0
                && self.steps_since_rebuild >= self.config.rebuild_every);
        if !due {
            return false;
        }
        let rebalance = (self.config.rebalance_every > 0
            && self.rebuilds_since_rebalance >= self.config.rebalance_every)
            || self.imbalance() > self.config.max_imbalance;
        let owned = self.owned.clone();
        if rebalance {
            self.rebalance(&local.particles.x, |i| owned[i]);
        }
        self.rebuild(local, &owned);
        true
    }

    fn copy_fields(&mut self, p: &mut Particles<D>, fields: &[Field], copies: Copies) {
        let nf = p.n_fluid();
        let kinds = move |i: usize| match copies {
            Copies::All => true,
            Copies::Fluid => i < nf,
            Copies::Walls => i >= nf,
        };
        let n_aux = p.aux.len();
        let width: usize = fields.iter().map(|f| field_width::<D>(*f, n_aux)).sum();
        // The received values, flat, `width` per copy, and the copies' indices.
        let (mut at, mut values) = (Vec::new(), Vec::new());
        let source: &Particles<D> = p;
        self.exchange(
            kinds,
            width,
            |i, m| {
                for f in fields {
                    put_field(source, *f, i, m);
                }
            },
            |i, v| {
                at.push(i);
                values.extend_from_slice(v);
            },
        );
        for (&i, v) in at.iter().zip(values.chunks(width.max(1))) {
            let mut k = 0;
            for f in fields {
                k += get_field(p, *f, i, &v[k..]);
            }
        }
    }

    fn copy_rates(&mut self, rates: &mut Rates<D>, set: RateSet) {
        let n = rates.drho.len();
        let (dp, r2) = (rates.dp.len() == n, rates.min_r2.len() == n);
        let width = usize::from(set.density()) * (1 + usize::from(dp))
            + usize::from(set.momentum()) * (D + usize::from(r2));
        let (mut targets, mut values) = (Vec::new(), Vec::new());
        let source: &Rates<D> = rates;
        self.exchange(
            |_| true,
            width,
            |i, m| {
                if set.density() {
                    m.push(source.drho[i]);
                    if dp {
                        m.push(source.dp[i]);
                    }
                }
                if set.momentum() {
                    m.extend(source.du[i].iter());
                    if r2 {
                        m.push(source.min_r2[i]);
                    }
                }
            },
            |i, v| {
                targets.push(i);
                values.extend_from_slice(v);
            },
        );
        for (&i, v) in targets.iter().zip(values.chunks(width.max(1))) {
            let mut at = 0;
            if set.density() {
                rates.drho[i] = v[at];
                at += 1;
                if dp {
                    rates.dp[i] = v[at];
                    at += 1;
                }
            }
            if set.momentum() {
                for a in 0..D {
                    rates.du[i][a] = v[at + a];
                }
                if r2 {
                    rates.min_r2[i] = v[at + D];
                }
            }
        }
    }

    fn copy_classes(&mut self, classes: &mut [SurfaceClass]) {
        let mut codes: Vec<f64> = classes.iter().map(|c| f64::from(c.code())).collect();
        self.copy_fluid_values(&mut codes, 1);
        for (c, code) in classes.iter_mut().zip(codes) {
            *c = SurfaceClass::from_code(code as u8);
        }
    }

    fn copy_fluid_values(&mut self, values: &mut [f64], width: usize) {
        let nf = values.len() / width.max(1);
        let mut got: Vec<(usize, Vec<f64>)> = Vec::new();
        let source: &[f64] = values;
        self.exchange(
            |i| i < nf,
            width,
            |i, m| m.extend_from_slice(&source[i * width..(i + 1) * width]),
            |i, v| got.push((i, v.to_vec())),
        );
        for (i, v) in got {
            values[i * width..(i + 1) * width].copy_from_slice(&v);
        }
    }

    fn max(&mut self, value: f64) -> f64 {
        (self.all_gather(&[value]).concat())
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    fn sum(&mut self, values: &[f64]) -> Vec<f64> {
        let all = self.all_gather(values);
        let mut total = vec![0.0; values.len()];
        for part in &all {
            for (t, v) in total.iter_mut().zip(part) {
                *t += v;
            }
        }
        total
    }

    fn first(&mut self, value: Option<u32>) -> Option<(usize, u32)> {
        let mine = value.map_or(-1.0, f64::from);
        let all = self.all_gather(&[mine]).concat();
        all.iter()
            .position(|&v| v >= 0.0)
            .map(|r| (r, all[r] as u32))
    }

    fn gather_bytes(&mut self, bytes: &[u8]) -> Option<Vec<Vec<u8>>> {
        self.stats.reductions += 1;
        self.transport.gather_bytes(bytes)
    }

    fn owned(&self) -> &[bool] {
        &self.owned
    }

    fn stats(&self) -> HaloStats {
        let mut stats = self.stats;
        stats.halo = self.owned.iter().filter(|&&o| !o).count() as u64;
        stats.owned = self.owned.len() as u64 - stats.halo;
        stats.shared = self.send.iter().map(|(_, list)| list.len() as u64).sum();
        stats
    }
}

impl<const D: usize> RankHalo<D> {
    /// The first distribution: every rank holds every particle and keeps those `owned`
    /// marks and the copies its halo needs, with no message but the halo's own.
    fn rebuild_owned_only(&mut self, local: Local<'_, D>, owned: &[bool]) {
        // Dropping the other ranks' particles first makes it an ordinary rebuild in which
        // nothing migrates.
        let record = Record::of(local.particles, local.surface);
        let kept: Vec<Vec<f64>> = (0..owned.len())
            .filter(|&i| owned[i])
            .map(|i| record.one(local.particles, local.rates, local.surface, i))
            .collect();
        record.unpack(&kept, local.particles, local.rates, local.surface);
        let all_owned = vec![true; kept.len()];
        self.rebuild(local, &all_owned);
    }
}

/// The number of values of `field` per particle.
fn field_width<const D: usize>(field: Field, n_aux: usize) -> usize {
    match field {
        Field::Position | Field::Velocity | Field::GhostVelocity => D,
        Field::Density | Field::Pressure => 1,
        Field::Aux => n_aux,
    }
}

fn put_field<const D: usize>(p: &Particles<D>, field: Field, i: usize, m: &mut Vec<f64>) {
    match field {
        Field::Position => m.extend(p.x[i].iter()),
        Field::Velocity => m.extend(p.u[i].iter()),
        Field::GhostVelocity => m.extend(p.ug[i].iter()),
        Field::Density => m.push(p.rho[i]),
        Field::Pressure => m.push(p.p[i]),
        Field::Aux => m.extend(p.aux.iter().map(|c| c[i])),
    }
}

/// Writes `field` of particle `i` from `v`; returns how many values it read.
fn get_field<const D: usize>(p: &mut Particles<D>, field: Field, i: usize, v: &[f64]) -> usize {
    let vector = |v: &[f64]| Vector::<D>::from_fn(|a, _| v[a]);
    match field {
        Field::Position => p.x[i] = vector(v),
        Field::Velocity => p.u[i] = vector(v),
        Field::GhostVelocity => p.ug[i] = vector(v),
        Field::Density => p.rho[i] = v[0],
        Field::Pressure => p.p[i] = v[0],
        Field::Aux => {
            for (c, col) in p.aux.iter_mut().enumerate() {
                col[i] = v[c];
            }
        }
    }
    field_width::<D>(field, p.aux.len())
}

/// The layout of one particle as a message carries it, everything a rank stores per
/// particle: `[kind, id, order, x, u, ug, rho, p, m, aux.., drho, dp, du, class]` (ids and
/// orders as their bits; rates the owner has not computed travel as 0).
struct Record {
    width: usize,
    n_aux: usize,
    classes: bool,
}

impl Record {
    fn of<const D: usize>(p: &Particles<D>, surface: &[SurfaceClass]) -> Self {
        let n_aux = p.aux.len();
        Self {
            width: 3 + 3 * D + 3 + n_aux + 2 + D + 1,
            n_aux,
            classes: !surface.is_empty(),
        }
    }

    fn pack<const D: usize>(
        &self,
        p: &Particles<D>,
        rates: &Rates<D>,
        surface: &[SurfaceClass],
        i: usize,
        out: &mut Vec<f64>,
    ) {
        let fluid = i < p.n_fluid();
        out.push(if fluid { 0.0 } else { 1.0 });
        out.push(f64::from_bits(p.id[i]));
        out.push(f64::from_bits(p.order_key(i)));
        out.extend(p.x[i].iter());
        out.extend(p.u[i].iter());
        out.extend(p.ug[i].iter());
        out.extend([p.rho[i], p.p[i], p.m[i]]);
        out.extend(p.aux.iter().map(|c| c[i]));
        out.push(rates.drho.get(i).copied().unwrap_or(0.0));
        out.push(rates.dp.get(i).copied().unwrap_or(0.0));
        match rates.du.get(i) {
            Some(du) => out.extend(du.iter()),
            None => out.extend([0.0; D]),
        }
        let class = (fluid && self.classes).then(|| surface[i].code());
        out.push(class.map_or(0.0, f64::from));
    }

    fn one<const D: usize>(
        &self,
        p: &Particles<D>,
        rates: &Rates<D>,
        surface: &[SurfaceClass],
        i: usize,
    ) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.width);
        self.pack(p, rates, surface, i, &mut out);
        out
    }

    /// Sort key: fluid first, then by the storage order's key `(order, id)` (that of one
    /// process, [`crate::particles`]).
    fn order(&self, r: &[f64]) -> (u64, u64, u64) {
        (r[0] as u64, r[2].to_bits(), r[1].to_bits())
    }

    fn position<const D: usize>(&self, r: &[f64]) -> Vector<D> {
        Vector::<D>::from_fn(|a, _| r[3 + a])
    }

    /// Replaces the particles, rates and classes with `records` (sorted by [`Self::order`]).
    fn unpack<const D: usize>(
        &self,
        records: &[Vec<f64>],
        p: &mut Particles<D>,
        rates: &mut Rates<D>,
        surface: &mut Vec<SurfaceClass>,
    ) {
        let n = records.len();
        let mut q = Particles::<D>::default();
        let mut r = Rates::<D>::zeros(n);
        q.aux = vec![Vec::with_capacity(n); self.n_aux];
        surface.clear();
        let mut n_fluid = 0;
        let vector = |v: &[f64]| Vector::<D>::from_fn(|a, _| v[a]);
        for (i, rec) in records.iter().enumerate() {
            let fluid = rec[0] == 0.0;
            n_fluid += usize::from(fluid);
            q.id.push(rec[1].to_bits());
            q.order.push(rec[2].to_bits());
            let mut at = 3;
            q.x.push(vector(&rec[at..]));
            at += D;
            q.u.push(vector(&rec[at..]));
            at += D;
            q.ug.push(vector(&rec[at..]));
            at += D;
            q.rho.push(rec[at]);
            q.p.push(rec[at + 1]);
            q.m.push(rec[at + 2]);
            at += 3;
            for (c, col) in q.aux.iter_mut().enumerate() {
                col.push(rec[at + c]);
            }
            at += self.n_aux;
            r.drho[i] = rec[at];
            r.dp[i] = rec[at + 1];
            r.du[i] = vector(&rec[at + 2..]);
            at += 2 + D;
            if fluid && self.classes {
                surface.push(SurfaceClass::from_code(rec[at] as u8));
            }
        }
        q.set_fluid_count(n_fluid);
        *p = q;
        *rates = r;
    }
}
