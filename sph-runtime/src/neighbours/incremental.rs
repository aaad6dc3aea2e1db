//! The paper's §5 procedural update of the interaction matrix, with the missing last step.
//!
//! # What is kept
//!
//! The particles are binned into a [`CellGrid`] of cells of edge at least the cut-off radius `R`
//! (the paper's bins have edge `2h`). Two sets are kept between steps:
//!
//! - the bin membership `B_c`: the particles whose bin is `c`, each list sorted;
//! - the candidate set `C` (the paper's interaction matrix `I`): all pairs `(i, j)`, `i != j`,
//!   whose bins lie within the `3^D` stencil of each other, stored as one sorted vector `C_i`
//!   per particle. The stencil relation is symmetric, so `j ∈ C_i` exactly when `i ∈ C_j`.
//!
//! Since every pair closer than `R` has bins in each other's stencil, `C` holds every
//! interacting pair; the pair list is `C` filtered by `|dx_ij|^2 < R^2` (minimum image).
//!
//! # The update
//!
//! A full build (bin sort, one stencil scan per particle) is done on the first call, when the
//! particle count changes, and when the domain changes (compared field by field, periodic flags
//! included). Otherwise:
//!
//! 1. recompute every particle's bin and collect `M`, the particles whose bin changed;
//! 2. *remove* their rows and columns: for `i ∈ M`, delete `i` from `C_j` for every unchanged
//!    `j ∈ C_i`, then empty `C_i`;
//! 3. move each `i ∈ M` from its old bin list to its new one;
//! 4. *insert* the new interactions: for `i ∈ M`, scan the stencil of its new bin; every `j != i`
//!    found there goes into `C_i`, and, when `j` is unchanged, `i` goes into `C_j` at its sorted
//!    place. When `j` also changed bin, `i` reaches `C_j` while `j`'s own stencil is scanned
//!    (after step 3 `i` sits in a bin of that stencil, by symmetry), so no pair is inserted twice;
//!    finally `C_i` is sorted.
//!
//! Pairs between two unchanged particles are untouched: their bins, hence their stencil
//! relation, did not change. After step 4, `C` is exactly the set a full build would give.
//!
//! The paper (§5) describes steps 1–3 ("find the particles whose bin changed, remove their rows
//! and columns") and stops before saying how the new interactions are added; step 4 is how this
//! module finishes it, using the bin membership of step 3 so that only the stencil of each moved
//! particle is searched, never the whole set.
//!
//! # Cost per step
//!
//! With `N` particles, `|M|` of them changing bin and `k` candidates per particle (about
//! `3^D` times the particles per bin):
//!
//! - `O(N)` to recompute the bins (one floor per axis per particle) and find `M`;
//! - `O(|M| k (log k + k))` for steps 2–4: each moved particle touches the `k` rows of its old
//!   and new candidates, with a binary search and an in-place shift of at most `k` indices each;
//! - `O(N k)` to filter the candidates by distance into the sorted [`PairList`], which is the
//!   same order of work as the distance tests of a rebuild and is done in parallel.
//!
//! There is no `O(N^2)` term and no bin sort of all particles after the first build. The result
//! does not depend on the thread count: every `C_i` is sorted and the rows are emitted in order.
//! [`IncrementalBins::last_changed`] and [`IncrementalBins::n_candidates`] report `|M|` and
//! `|C|`, for the fraction of particles that change bin per step.

use super::filter::push_within;
use super::row_chunks::RowChunks;
use super::{CellGrid, NeighbourSearch, PairList};
use crate::domain::Domain;
use crate::pair_pass::{for_each_particle, Execution};
use crate::vector::Vector;

/// Fills `pairs` with the candidates `row(i)` (each sorted ascending) of particles `0..n` that
/// lie within `radius` of `x_i`, in row order, through the buffers `chunks`.
pub(crate) fn emit_within<'a, const D: usize, F>(
    n: usize,
    row: F,
    x: &[Vector<D>],
    domain: &Domain<D>,
    radius: f64,
    chunks: &mut RowChunks,
    pairs: &mut PairList,
) where
    F: Fn(usize) -> &'a [u32] + Sync,
{
    let r2 = radius * radius;
    chunks.fill(n, pairs, |i, cols| {
        let xi = &x[i];
        push_within(cols, row(i), |j| {
            domain.delta(xi, &x[j as usize]).norm_squared() < r2
        });
    });
}

/// Inserts `v` into the sorted vector `row` (it must not be there yet).
#[inline]
fn insert_sorted(row: &mut Vec<u32>, v: u32) {
    match row.binary_search(&v) {
        Ok(_) => debug_assert!(false, "{v} already present"),
        Err(p) => row.insert(p, v),
    }
}

/// Removes `v` from the sorted vector `row` (it must be there).
#[inline]
fn remove_sorted(row: &mut Vec<u32>, v: u32) {
    match row.binary_search(&v) {
        Ok(p) => {
            row.remove(p);
        }
        Err(_) => debug_assert!(false, "{v} missing"),
    }
}

/// The paper's §5 incremental update of the interaction list (see the module documentation).
#[derive(Clone, Debug)]
pub struct IncrementalBins<const D: usize> {
    radius: f64,
    /// The domain the grid was built for; `None` before the first update.
    domain: Option<Domain<D>>,
    grid: CellGrid<D>,
    /// Bin of each particle.
    cell_of: Vec<u32>,
    /// Particles of each bin, sorted.
    members: Vec<Vec<u32>>,
    /// Candidate neighbours of each particle (the rows of `I`), sorted.
    candidates: Vec<Vec<u32>>,
    /// Scratch: new bin of each particle.
    new_cell: Vec<u32>,
    /// Scratch: particles that changed bin in the current update, ascending.
    changed: Vec<u32>,
    /// Scratch: `changed` as a mask.
    is_changed: Vec<bool>,
    last_changed: usize,
    n_candidates: usize,
    /// The buffers the pair list is written through.
    chunks: RowChunks,
    full_builds: usize,
    updates: usize,
}

impl<const D: usize> IncrementalBins<D> {
    /// A search for interaction radius `radius`.
    pub fn new(radius: f64) -> Self {
        assert!(radius > 0.0, "interaction radius must be positive");
        Self {
            radius,
            domain: None,
            grid: CellGrid::default(),
            cell_of: Vec::new(),
            members: Vec::new(),
            candidates: Vec::new(),
            new_cell: Vec::new(),
            changed: Vec::new(),
            is_changed: Vec::new(),
            last_changed: 0,
            n_candidates: 0,
            chunks: RowChunks::default(),
            full_builds: 0,
            updates: 0,
        }
    }

    /// The same search with its rows found on `exec` (parallel unless told otherwise); the
    /// list is the same either way.
    pub fn with_execution(mut self, exec: Execution) -> Self {
        self.chunks.exec = exec;
        self
    }

    /// Particles whose bin changed in the last update (all of them after a full build).
    pub fn last_changed(&self) -> usize {
        self.last_changed
    }

    /// Number of candidate pairs `(i, j)` (both directions counted), i.e. non-zeros of `I`.
    pub fn n_candidates(&self) -> usize {
        self.n_candidates
    }

    /// Number of full builds done so far (first call, particle count or domain change).
    pub fn full_builds(&self) -> usize {
        self.full_builds
    }

    /// Number of updates done so far.
    pub fn updates(&self) -> usize {
        self.updates
    }

    /// Bin sort and one stencil scan per particle.
    fn full_build(&mut self, x: &[Vector<D>], domain: &Domain<D>) {
        let n = x.len();
        self.grid = CellGrid::new(domain, self.radius);
        self.domain = Some(domain.clone());
        let grid = &self.grid;
        let exec = self.chunks.exec;
        self.cell_of = vec![0; n];
        for_each_particle(exec, 0..n, &mut self.cell_of, |i, c| {
            *c = grid.cell(&x[i]) as u32;
        });
        self.members = vec![Vec::new(); grid.len()];
        for (i, &c) in self.cell_of.iter().enumerate() {
            self.members[c as usize].push(i as u32);
        }
        let members = &self.members;
        self.candidates = vec![Vec::new(); n];
        for_each_particle(exec, 0..n, &mut self.candidates, |i, row| {
            grid.for_each_stencil_cell(&grid.coords(&x[i]), |c| {
                row.extend(members[c].iter().copied().filter(|&j| j as usize != i));
            });
            row.sort_unstable();
        });
        self.is_changed = vec![false; n];
        self.last_changed = n;
        self.full_builds += 1;
    }

    /// Steps 1–4 of the module documentation.
    fn incremental(&mut self, x: &[Vector<D>]) {
        let Self {
            grid,
            cell_of,
            members,
            candidates,
            new_cell,
            changed,
            is_changed,
            chunks,
            ..
        } = self;
        // 1. New bins; the particles whose bin changed.
        new_cell.resize(x.len(), 0);
        for_each_particle(chunks.exec, 0..x.len(), new_cell, |i, c| {
            *c = grid.cell(&x[i]) as u32;
        });
        changed.clear();
        changed
            .extend((0..x.len() as u32).filter(|&i| new_cell[i as usize] != cell_of[i as usize]));
        for &i in changed.iter() {
            is_changed[i as usize] = true;
        }
        // 2. Remove their rows and columns.
        for &i in changed.iter() {
            let mut row = std::mem::take(&mut candidates[i as usize]);
            for &j in &row {
                if !is_changed[j as usize] {
                    remove_sorted(&mut candidates[j as usize], i);
                }
            }
            row.clear();
            candidates[i as usize] = row;
        }
        // 3. Move them between bins.
        for &i in changed.iter() {
            let (old, new) = (cell_of[i as usize], new_cell[i as usize]);
            remove_sorted(&mut members[old as usize], i);
            insert_sorted(&mut members[new as usize], i);
            cell_of[i as usize] = new;
        }
        // 4. Insert their new interactions, both directions.
        for &i in changed.iter() {
            let mut row = std::mem::take(&mut candidates[i as usize]);
            grid.for_each_stencil_cell(&grid.coords(&x[i as usize]), |c| {
                for &j in &members[c] {
                    if j != i {
                        row.push(j);
                        if !is_changed[j as usize] {
                            insert_sorted(&mut candidates[j as usize], i);
                        }
                    }
                }
            });
            row.sort_unstable();
            candidates[i as usize] = row;
        }
        for &i in changed.iter() {
            is_changed[i as usize] = false;
        }
        self.last_changed = self.changed.len();
    }
}

impl<const D: usize> NeighbourSearch<D> for IncrementalBins<D> {
    fn update(&mut self, x: &[Vector<D>], domain: &Domain<D>, pairs: &mut PairList) {
        let same_domain = self.domain.as_ref() == Some(domain);
        if same_domain && self.cell_of.len() == x.len() {
            self.incremental(x);
        } else {
            self.full_build(x, domain);
        }
        let candidates = &self.candidates;
        self.n_candidates = candidates.iter().map(Vec::len).sum();
        emit_within(
            x.len(),
            |i| candidates[i].as_slice(),
            x,
            domain,
            self.radius,
            &mut self.chunks,
            pairs,
        );
        self.updates += 1;
    }
    fn radius(&self) -> f64 {
        self.radius
    }
    fn name(&self) -> &'static str {
        "incremental bins"
    }
    fn memory_parts(&self, m: &mut crate::memory_use::MemoryUse) {
        use crate::memory_use::{nested_bytes, HeapBytes};
        let bins = self.grid.heap_bytes()
            + self.cell_of.heap_bytes()
            + nested_bytes(&self.members)
            + self.new_cell.heap_bytes()
            + self.changed.heap_bytes()
            + self.is_changed.heap_bytes();
        m.push("search bins", bins, false);
        m.push(
            "incremental candidates",
            nested_bytes(&self.candidates),
            true,
        );
        m.push("search row buffers", self.chunks.heap_bytes(), true);
    }
    fn renumbered(&mut self) {
        // Bins of another length: the next update is a full build.
        self.cell_of.clear();
    }
}
