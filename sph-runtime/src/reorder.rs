//! Renumbering the fluid particles in cell order, so that a pair loop's reads stay local.
//!
//! A pair pass reads, for every row `i`, the fields of its neighbours `j`. Particles are built
//! in lattice order, which keeps neighbours close in memory, but a flow mixes them: after a
//! while the neighbours of one particle are scattered over the whole arrays and every read of
//! `x_j`, `u_j`, `rho_j` is a cache miss once the arrays outgrow the cache. Every
//! `reorder_every` steps the fluid particles are therefore sorted by the cell of a fixed grid
//! they are in (cells of edge the kernel support, numbered with the first axis fastest, as
//! [`CellGrid::linear`] numbers them): a neighbour's row is then a few contiguous ranges of
//! the arrays — the particles of the `3^D` cells of the stencil — and the rows come out of the
//! neighbour search sorted in that order.
//!
//! **Keys and determinism.** Particle `i` gets the key `(c_i, id_i)` with `c_i` its cell at
//! the renumbering, and the fluid range is sorted by it (the key is kept as
//! [`Particles::order`]). The key depends on the positions alone, so the order is the same
//! for any thread count, after a restart from a checkpoint (the steps at which it happens
//! are multiples of `reorder_every`, and the step count is part of the state), and on every
//! rank of a run over several processes, which sort their particles — owned and halo copies
//! — by the same key: any two particles are visited in the same relative order everywhere,
//! so every sum is the same bit for bit. Walls never move relative to each other in a way
//! that scatters them and keep their build order (key 0).
//!
//! **What moves with a particle.** Its columns in [`Particles`], its rates (kick-drift-kick
//! starts a step from the last momentum pass's), its free-surface class, the last good state
//! when it is of the same particles, and the monitor's records (by id). The pair list and
//! the neighbour search's own lists index particles by position in storage: they are built
//! afresh, and the kernel values the momentum pass kept are dropped.

use crate::neighbours::CellGrid;
use crate::particles::Particles;

/// The fluid particles of `p` in cell order: `perm[k]` is the particle that becomes fluid
/// particle `k`, `keys[k]` its cell in `grid`. [`is_identity`] tells whether anything moves.
pub fn cell_order<const D: usize>(p: &Particles<D>, grid: &CellGrid<D>) -> (Vec<usize>, Vec<u64>) {
    let cells = cell_keys(p, grid);
    let mut perm: Vec<usize> = p.fluid().collect();
    // Keys are distinct (ids are), so an unstable sort gives the one order.
    perm.sort_unstable_by_key(|&i| (cells[i], p.id[i]));
    let keys = perm.iter().map(|&i| cells[i]).collect();
    (perm, keys)
}

/// Each fluid particle's cell in `grid`, the first key of the storage order.
pub fn cell_keys<const D: usize>(p: &Particles<D>, grid: &CellGrid<D>) -> Vec<u64> {
    p.fluid().map(|i| grid.cell(&p.x[i]) as u64).collect()
}

/// True when `perm` leaves every particle where it is.
pub fn is_identity(perm: &[usize]) -> bool {
    perm.iter().enumerate().all(|(k, &i)| k == i)
}

/// `column[..perm.len()]` renumbered: entry `k` becomes the old `perm[k]`. A column that
/// does not hold every fluid particle (a rate the scheme does not keep) is left as it is.
pub fn permute<T: Copy>(column: &mut [T], perm: &[usize]) {
    if column.len() < perm.len() {
        return;
    }
    let moved: Vec<T> = perm.iter().map(|&k| column[k]).collect();
    column[..perm.len()].copy_from_slice(&moved);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::Domain;
    use crate::particles::Particle;
    use crate::vector::Vector2;

    fn particle(x: f64, y: f64) -> Particle<2> {
        Particle {
            x: Vector2::new(x, y),
            u: Vector2::new(x, -y),
            rho: 1000.0 + x,
            p: y,
            m: 1.0,
        }
    }

    #[test]
    fn fluid_particles_are_sorted_by_cell_then_id_and_keep_their_values() {
        let domain = Domain::<2>::new(Vector2::new(0.0, 0.0), Vector2::new(4.0, 4.0));
        let grid = CellGrid::new(&domain, 1.0);
        // Built out of cell order: cells (3, 3), (0, 0), (1, 0), (0, 0) again.
        let fluid = [
            particle(3.5, 3.5),
            particle(0.5, 0.5),
            particle(1.5, 0.2),
            particle(0.2, 0.7),
        ];
        let wall = [particle(3.9, 0.1), particle(0.1, 0.1)];
        let mut p = Particles::new(&fluid, &wall);
        let (perm, keys) = cell_order(&p, &grid);
        assert_eq!(perm, vec![1, 3, 2, 0]);
        assert_eq!(keys, vec![0, 0, 1, 15]);
        p.permute_fluid(&perm, &keys);
        assert_eq!(p.id, vec![1, 3, 2, 0, 4, 5]);
        for i in 0..p.len() {
            let built = if i < 4 {
                fluid[p.id[i] as usize]
            } else {
                wall[i - 4]
            };
            assert_eq!(p.x[i], built.x);
            assert_eq!(p.u[i], built.u);
            assert_eq!(p.rho[i], built.rho);
            assert_eq!(p.p[i], built.p);
        }
        assert_eq!(p.order, vec![0, 0, 1, 15, 0, 0]);
        // In order now: nothing moves.
        let (again, same) = cell_order(&p, &grid);
        assert!(is_identity(&again) && !is_identity(&perm));
        assert_eq!(same, keys);
    }

    #[test]
    fn a_column_shorter_than_the_fluid_is_left_alone() {
        let mut short = vec![1.0, 2.0];
        permute(&mut short, &[2, 1, 0]);
        assert_eq!(short, vec![1.0, 2.0]);
        let mut full = vec![1.0, 2.0, 3.0, 9.0];
        permute(&mut full, &[2, 1, 0]);
        assert_eq!(full, vec![3.0, 2.0, 1.0, 9.0]);
    }
}
