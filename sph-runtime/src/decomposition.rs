//! Domain decomposition by cells, for a run spread over several processes (MPI ranks): which
//! rank owns each particle, and which particles each rank needs copies of (its halo).
//!
//! The box is cut into the cells of a [`CellGrid`] of edge at least `reach` (the kernel's
//! support plus the Verlet skin). Each cell gets the Morton key of its integer coordinates
//! (the bits of `c_0, c_1, ...` interleaved, `c_0` lowest), so that cells close on the curve
//! are close in space. Ranks own contiguous key ranges, balanced by particle count:
//!
//! ```text
//! keys k_1 <= k_2 <= ... <= k_N  (every particle's cell key, sorted)
//! split_r = k_{ceil(r N / P)}    for r = 1 .. P-1,   split_0 = 0,  split_P = infinity
//! owner(x) = r  such that  split_r <= key(cell(x)) < split_{r+1}
//! ```
//!
//! A cell is never split between ranks (all its particles share a key), so a rank's count is
//! off the ideal `N/P` by at most the fullest cell. The imbalance is `max_r n_r / (N/P) - 1`.
//!
//! The halo of rank `r` is every particle another rank owns whose cell is in the `3^D`
//! stencil of a cell holding a particle of `r` (periodic axes wrapped): since cells are at
//! least `reach` wide, it contains every particle within `reach` of one of `r`'s, which is
//! what `r`'s pair passes gather at `j`.
//!
//! Everything here depends on positions only, never on the order particles are stored in, so
//! every rank computes the same decomposition from the same state.

use crate::domain::Domain;
use crate::neighbours::CellGrid;
use crate::vector::Vector;

/// The Morton key of cell coordinates: the bits of `c[0], c[1], ...` interleaved, `c[0]` in
/// the lowest bit (21 bits per axis in 3D, 32 in 2D: enough for any grid that fits memory).
pub fn morton<const D: usize>(c: &[usize; D]) -> u64 {
    let bits = 64 / D as u32;
    let mut key = 0u64;
    for b in 0..bits {
        for (a, &ca) in c.iter().enumerate() {
            key |= ((ca as u64 >> b) & 1) << (b * D as u32 + a as u32);
        }
    }
    key
}

/// Which rank owns which cells: contiguous ranges of Morton keys.
#[derive(Clone, Debug)]
pub struct Decomposition<const D: usize> {
    grid: CellGrid<D>,
    /// `splits[r]..splits[r + 1]` are rank `r`'s keys (`splits[0] = 0`, the last `u64::MAX`).
    splits: Vec<u64>,
    /// The owner of each cell (by linear index).
    cell_owner: Vec<u32>,
}

/// The particle count per cell key of the positions `x` in `grid`, sorted by key, keys
/// distinct: what [`Decomposition::from_key_counts`] cuts.
pub fn key_counts<'a, const D: usize>(
    grid: &CellGrid<D>,
    x: impl Iterator<Item = &'a Vector<D>>,
) -> Vec<(u64, usize)> {
    let mut keys: Vec<(u64, usize)> = x.map(|p| (morton(&grid.coords(p)), 1)).collect();
    keys.sort_unstable();
    merge_key_counts(keys)
}

/// `(key, count)` pairs sorted by key, with the counts of equal keys added: the union of
/// several ranks' [`key_counts`].
pub fn merge_key_counts(sorted: impl IntoIterator<Item = (u64, usize)>) -> Vec<(u64, usize)> {
    let mut out: Vec<(u64, usize)> = Vec::new();
    for (k, n) in sorted {
        match out.last_mut() {
            Some((last, m)) if *last == k => *m += n,
            _ => out.push((k, n)),
        }
    }
    out
}

/// The rank whose key range `splits` holds `key`.
fn owner_in(splits: &[u64], key: u64) -> usize {
    let ranks = splits.len() - 1;
    splits
        .partition_point(|&s| s <= key)
        .saturating_sub(1)
        .min(ranks - 1)
}

impl<const D: usize> Decomposition<D> {
    /// The decomposition of the particles at `x` in `domain` over `ranks` ranks (at least 1),
    /// with cells of edge at least `reach`, balanced by particle count.
    pub fn balanced(x: &[Vector<D>], domain: &Domain<D>, reach: f64, ranks: usize) -> Self {
        let grid = CellGrid::new(domain, reach);
        let counts = key_counts(&grid, x.iter());
        Self::from_key_counts(grid, &counts, ranks)
    }

    /// The decomposition balanced over the particle count per cell key `counts` (sorted by
    /// key, keys distinct; see [`key_counts`]): what ranks that each hold some of the
    /// particles compute from the union of their counts, equal to [`Self::balanced`] of all
    /// the particles.
    pub fn from_key_counts(grid: CellGrid<D>, counts: &[(u64, usize)], ranks: usize) -> Self {
        let ranks = ranks.max(1);
        let n: usize = counts.iter().map(|c| c.1).sum();
        let mut splits = Vec::with_capacity(ranks + 1);
        splits.push(0);
        // `seen` particles lie in the keys before `counts[k]`.
        let (mut k, mut seen) = (0, 0);
        for r in 1..ranks {
            let at = (r * n).div_ceil(ranks);
            while k < counts.len() && seen + counts[k].1 <= at {
                seen += counts[k].1;
                k += 1;
            }
            let split = counts.get(k).map_or(u64::MAX, |c| c.0);
            splits.push(split.max(*splits.last().unwrap()));
        }
        splits.push(u64::MAX);
        let cell_owner = (0..grid.len())
            .map(|c| owner_in(&splits, morton(&grid.coords_of(c))) as u32)
            .collect();
        Self {
            grid,
            splits,
            cell_owner,
        }
    }

    /// The cell grid the decomposition cuts.
    pub fn grid(&self) -> &CellGrid<D> {
        &self.grid
    }

    /// The ranks other than `rank` that own a cell of the stencil around the cell holding
    /// `x` (ascending): the ranks whose halo a particle of `rank` at `x` is in.
    pub fn ranks_near(&self, x: &Vector<D>, rank: usize) -> Vec<usize> {
        let mut near = Vec::new();
        self.grid.for_each_stencil_cell(&self.grid.coords(x), |s| {
            let o = self.cell_owner[s] as usize;
            if o != rank && !near.contains(&o) {
                near.push(o);
            }
        });
        near.sort_unstable();
        near
    }

    /// The number of ranks.
    pub fn ranks(&self) -> usize {
        self.splits.len() - 1
    }

    /// The Morton key of the cell holding `x`.
    pub fn key(&self, x: &Vector<D>) -> u64 {
        morton(&self.grid.coords(x))
    }

    /// The rank owning a particle at `x`.
    pub fn owner(&self, x: &Vector<D>) -> usize {
        self.cell_owner[self.grid.cell(x)] as usize
    }

    /// The owner of every particle.
    pub fn owners(&self, x: &[Vector<D>]) -> Vec<usize> {
        x.iter().map(|p| self.owner(p)).collect()
    }

    /// How many particles each rank owns.
    pub fn counts(&self, x: &[Vector<D>]) -> Vec<usize> {
        let mut counts = vec![0; self.ranks()];
        for p in x {
            counts[self.owner(p)] += 1;
        }
        counts
    }

    /// `max_r n_r / (N/P) - 1`: 0 for a perfect balance (0 for no particles).
    pub fn imbalance(&self, x: &[Vector<D>]) -> f64 {
        if x.is_empty() {
            return 0.0;
        }
        let counts = self.counts(x);
        let ideal = x.len() as f64 / self.ranks() as f64;
        *counts.iter().max().unwrap() as f64 / ideal - 1.0
    }

    /// The halo of `rank`: the indices (ascending) of the particles other ranks own that lie
    /// in a stencil cell of a cell holding one of `rank`'s particles.
    pub fn halo(&self, x: &[Vector<D>], rank: usize) -> Vec<usize> {
        let cells: Vec<usize> = x.iter().map(|p| self.grid.cell(p)).collect();
        self.halo_of(x, &cells, &self.owners(x), rank)
    }

    /// [`Decomposition::halo`] of every rank, the cells and owners found once.
    pub fn halos(&self, x: &[Vector<D>]) -> Vec<Vec<usize>> {
        let cells: Vec<usize> = x.iter().map(|p| self.grid.cell(p)).collect();
        let owners = self.owners(x);
        (0..self.ranks())
            .map(|rank| self.halo_of(x, &cells, &owners, rank))
            .collect()
    }

    /// The halo of `rank`, given each particle's cell and owner.
    fn halo_of(
        &self,
        x: &[Vector<D>],
        cells: &[usize],
        owners: &[usize],
        rank: usize,
    ) -> Vec<usize> {
        let mut near = vec![false; self.grid.len()];
        for (p, _) in x.iter().zip(owners).filter(|(_, &o)| o == rank) {
            self.grid
                .for_each_stencil_cell(&self.grid.coords(p), |s| near[s] = true);
        }
        (0..x.len())
            .filter(|&j| owners[j] != rank && near[cells[j]])
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A jittered lattice of `n^D` particles filling the unit box (a fixed LCG, no crate).
    fn jittered<const D: usize>(n: usize, seed: u64) -> Vec<Vector<D>> {
        let mut state = seed;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let dx = 1.0 / n as f64;
        (0..n.pow(D as u32))
            .map(|k| {
                let mut p = Vector::<D>::zeros();
                let mut rest = k;
                for a in 0..D {
                    p[a] = ((rest % n) as f64 + 0.5 + 0.4 * (next() - 0.5)) * dx;
                    rest /= n;
                }
                p
            })
            .collect()
    }

    /// For `P` ranks: every particle has one owner, the counts are within the fullest cell of
    /// `N/P`, and every particle within `reach` of a rank's particle (minimum image on
    /// periodic axes) is that rank's or in its halo.
    fn check<const D: usize>(x: &[Vector<D>], domain: &Domain<D>, reach: f64, ranks: usize) {
        let d = Decomposition::balanced(x, domain, reach, ranks);
        let owners = d.owners(x);
        let counts = d.counts(x);
        assert_eq!(counts.iter().sum::<usize>(), x.len());
        let grid = CellGrid::new(domain, reach);
        let mut per_cell = vec![0usize; grid.len()];
        for p in x {
            per_cell[grid.cell(p)] += 1;
        }
        let fullest = *per_cell.iter().max().unwrap();
        let ideal = x.len() as f64 / ranks as f64;
        for (r, &c) in counts.iter().enumerate() {
            assert!(
                (c as f64 - ideal).abs() <= fullest as f64 + 1.0,
                "{D}D, {ranks} ranks: rank {r} owns {c}, ideal {ideal}, fullest cell {fullest}"
            );
        }
        for r in 0..ranks {
            let halo = d.halo(x, r);
            assert!(halo.windows(2).all(|w| w[0] < w[1]));
            assert!(halo.iter().all(|&j| owners[j] != r));
            for (i, xi) in x.iter().enumerate().filter(|(i, _)| owners[*i] == r) {
                for (j, xj) in x.iter().enumerate() {
                    if owners[j] != r && domain.delta(xi, xj).norm() < reach {
                        assert!(
                            halo.binary_search(&j).is_ok(),
                            "{D}D, {ranks} ranks: {j} is within reach of rank {r}'s {i} but not in its halo"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn ranks_are_balanced_and_halos_hold_every_neighbour_in_2d_and_3d() {
        let unit2 = Domain::new(Vector::<2>::zeros(), Vector::<2>::repeat(1.0));
        let x2 = jittered::<2>(40, 1);
        for ranks in [2, 3, 4, 7] {
            check(&x2, &unit2, 0.08, ranks);
            check(&x2, &unit2.clone().with_periodic([true, true]), 0.08, ranks);
        }
        let unit3 = Domain::new(Vector::<3>::zeros(), Vector::<3>::repeat(1.0));
        let x3 = jittered::<3>(14, 2);
        for ranks in [2, 4] {
            check(&x3, &unit3, 0.2, ranks);
            check(
                &x3,
                &unit3.clone().with_periodic([true, false, true]),
                0.2,
                ranks,
            );
        }
    }

    #[test]
    fn the_decomposition_does_not_depend_on_the_particle_order() {
        let domain = Domain::new(Vector::<3>::zeros(), Vector::<3>::repeat(1.0));
        let x = jittered::<3>(12, 3);
        let reversed: Vec<Vector<3>> = x.iter().rev().copied().collect();
        let a = Decomposition::balanced(&x, &domain, 0.2, 4);
        let b = Decomposition::balanced(&reversed, &domain, 0.2, 4);
        assert_eq!(a.splits, b.splits);
        let mut owners = b.owners(&reversed);
        owners.reverse();
        assert_eq!(a.owners(&x), owners);
    }

    #[test]
    fn morton_interleaves_the_axes_lowest_first() {
        assert_eq!(morton(&[1usize, 0]), 1);
        assert_eq!(morton(&[0usize, 1]), 2);
        assert_eq!(morton(&[3usize, 3]), 15);
        assert_eq!(morton(&[2usize, 0]), 4);
        assert_eq!(morton(&[1usize, 1, 1]), 7);
        assert_eq!(morton(&[2usize, 0, 0]), 8);
        assert_eq!(morton(&[0usize, 0, 2]), 32);
    }

    #[test]
    fn one_rank_owns_everything_and_has_no_halo() {
        let domain = Domain::new(Vector::<2>::zeros(), Vector::<2>::repeat(1.0));
        let x: Vec<Vector<2>> = (0..100)
            .map(|k| Vector::<2>::new((k % 10) as f64 * 0.1 + 0.05, (k / 10) as f64 * 0.1 + 0.05))
            .collect();
        let d = Decomposition::balanced(&x, &domain, 0.25, 1);
        assert_eq!(d.counts(&x), vec![100]);
        assert_eq!(d.imbalance(&x), 0.0);
        assert!(d.halo(&x, 0).is_empty());
    }
}
