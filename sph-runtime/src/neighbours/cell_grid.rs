//! Bin sort of particles into a regular grid of cells of edge at least `R`.
//!
//! The grid covers the domain box. On a closed axis the number of cells is
//! `max(1, ceil(L/R))` and a particle outside the box is clamped into the edge cell; clamping
//! never separates two particles closer than `R` by more than one cell, so the `3^D` stencil
//! still finds them. On a periodic axis the number is `max(1, floor(L/R))`, so each cell is at
//! least `R` wide, and stencil cells wrap around (duplicates removed when there are fewer than
//! three cells). The bin of a coordinate is `floor((x - min) / cell)` (the paper's §5.3, with
//! the erratum "floor", not "ceil").

use crate::domain::Domain;
use crate::vector::Vector;

/// A regular grid of cells and the particles sorted into them.
#[derive(Clone, Debug, Default)]
pub struct CellGrid<const D: usize> {
    n_cells: Vec<usize>,
    cell_size: Vec<f64>,
    min: Vec<f64>,
    periodic: Vec<bool>,
    /// `cell_start[c]..cell_start[c + 1]` indexes `sorted` for cell `c`.
    pub cell_start: Vec<u32>,
    /// Particle indices ordered by cell.
    pub sorted: Vec<u32>,
    /// Cell of each particle.
    pub cell_of: Vec<u32>,
}

impl<const D: usize> CellGrid<D> {
    /// An empty grid for `domain` with cells of edge at least `radius`.
    pub fn new(domain: &Domain<D>, radius: f64) -> Self {
        assert!(radius > 0.0, "interaction radius must be positive");
        let mut g = Self::default();
        for a in 0..D {
            let l = domain.max[a] - domain.min[a];
            let n = if domain.periodic[a] {
                (l / radius).floor()
            } else {
                (l / radius).ceil()
            };
            let n = (n as usize).max(1);
            g.n_cells.push(n);
            g.cell_size.push(if domain.periodic[a] {
                l / n as f64
            } else {
                radius.max(l / n as f64)
            });
            g.min.push(domain.min[a]);
            g.periodic.push(domain.periodic[a]);
        }
        g
    }

    /// True when this grid was made for the same box and radius.
    pub fn matches(&self, domain: &Domain<D>, radius: f64) -> bool {
        let other = Self::new(domain, radius);
        self.n_cells == other.n_cells
            && self.cell_size == other.cell_size
            && self.min == other.min
            && self.periodic == other.periodic
    }

    /// Total number of cells.
    pub fn len(&self) -> usize {
        self.n_cells.iter().product()
    }

    /// True if the grid has no cells (never, once built).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Integer cell coordinates of a position.
    #[inline]
    pub fn coords(&self, x: &Vector<D>) -> [usize; D] {
        let mut c = [0usize; D];
        for a in 0..D {
            let t = ((x[a] - self.min[a]) / self.cell_size[a]).floor();
            let n = self.n_cells[a] as i64;
            let k = t as i64;
            c[a] = if self.periodic[a] {
                k.rem_euclid(n)
            } else {
                k.clamp(0, n - 1)
            } as usize;
        }
        c
    }

    /// Linear index of cell coordinates.
    #[inline]
    pub fn linear(&self, c: &[usize; D]) -> usize {
        let mut idx = 0;
        for a in (0..D).rev() {
            idx = idx * self.n_cells[a] + c[a];
        }
        idx
    }

    /// Cell coordinates of a linear index (the inverse of [`CellGrid::linear`]).
    pub fn coords_of(&self, mut idx: usize) -> [usize; D] {
        let mut c = [0usize; D];
        for (ca, &n) in c.iter_mut().zip(&self.n_cells) {
            *ca = idx % n;
            idx /= n;
        }
        c
    }

    /// Cell (linear index) of a position.
    #[inline]
    pub fn cell(&self, x: &Vector<D>) -> usize {
        self.linear(&self.coords(x))
    }

    /// Calls `f` with each distinct cell of the `3^D` stencil around cell coordinates `c`.
    pub fn for_each_stencil_cell(&self, c: &[usize; D], mut f: impl FnMut(usize)) {
        // Per axis: the distinct neighbouring coordinates (1 to 3 of them).
        let mut axis: [([usize; 3], usize); D] = [([0; 3], 0); D];
        for a in 0..D {
            let n = self.n_cells[a] as i64;
            let (list, len) = &mut axis[a];
            for d in -1i64..=1 {
                let k = c[a] as i64 + d;
                let k = if self.periodic[a] {
                    k.rem_euclid(n)
                } else if k < 0 || k >= n {
                    continue;
                } else {
                    k
                } as usize;
                if !list[..*len].contains(&k) {
                    list[*len] = k;
                    *len += 1;
                }
            }
        }
        let mut idx = [0usize; D];
        loop {
            let mut cc = [0usize; D];
            for a in 0..D {
                cc[a] = axis[a].0[idx[a]];
            }
            f(self.linear(&cc));
            // odometer increment
            let mut a = 0;
            loop {
                if a == D {
                    return;
                }
                idx[a] += 1;
                if idx[a] < axis[a].1 {
                    break;
                }
                idx[a] = 0;
                a += 1;
            }
        }
    }

    /// Sorts the particles at `x` into cells (counting sort; stable, so deterministic).
    pub fn bin(&mut self, x: &[Vector<D>]) {
        let nc = self.len();
        let cell_of: Vec<u32> = x.iter().map(|p| self.cell(p) as u32).collect();
        self.cell_of = cell_of;
        self.cell_start.clear();
        self.cell_start.resize(nc + 1, 0);
        for &c in &self.cell_of {
            self.cell_start[c as usize + 1] += 1;
        }
        for c in 0..nc {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        let mut next = self.cell_start.clone();
        self.sorted.clear();
        self.sorted.resize(x.len(), 0);
        for (i, &c) in self.cell_of.iter().enumerate() {
            let slot = &mut next[c as usize];
            self.sorted[*slot as usize] = i as u32;
            *slot += 1;
        }
    }

    /// Particles in cell `c` (after [`CellGrid::bin`]).
    #[inline]
    pub fn particles_in(&self, c: usize) -> &[u32] {
        &self.sorted[self.cell_start[c] as usize..self.cell_start[c + 1] as usize]
    }
}
