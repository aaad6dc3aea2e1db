//! The pair list: the non-zeros of the interaction matrix `I` in CSR form (the row of pair
//! `k` is the `i` with `offsets[i] <= k < offsets[i + 1]`; [`PairList::iter`] gives the COO
//! pairs `(i, j)` without storing the rows).

/// Pairs sorted by row then column; row `i` (the particle whose sum its pairs contribute
/// to) holds `cols[offsets[i]..offsets[i + 1]]`.
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct PairList {
    /// Column index of each pair (the neighbour).
    pub cols: Vec<u32>,
    /// CSR offsets, `n + 1` entries.
    pub offsets: Vec<u32>,
}

impl PairList {
    /// Number of particles (rows).
    pub fn n_rows(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    /// Number of pairs.
    pub fn len(&self) -> usize {
        self.cols.len()
    }

    /// True when there is no pair.
    pub fn is_empty(&self) -> bool {
        self.cols.is_empty()
    }

    /// Neighbours of particle `i`.
    #[inline(always)]
    pub fn row(&self, i: usize) -> &[u32] {
        &self.cols[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    /// Builds the list from per-row neighbour lists (each sorted ascending).
    pub fn from_rows<R: AsRef<[u32]>>(rows: &[R]) -> Self {
        let mut list = PairList::default();
        list.offsets.reserve(rows.len() + 1);
        list.offsets.push(0);
        for r in rows {
            let r = r.as_ref();
            list.cols.extend_from_slice(r);
            list.offsets.push(list.cols.len() as u32);
        }
        list
    }

    /// Iterates over all pairs `(i, j)`.
    pub fn iter(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.n_rows()).flat_map(move |i| self.row(i).iter().map(move |&j| (i, j as usize)))
    }
}
