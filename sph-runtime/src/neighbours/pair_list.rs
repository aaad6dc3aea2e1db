//! The pair list: the non-zeros of the interaction matrix `I` in COO and CSR form.

/// Pairs `(rows[k], cols[k])` sorted by row then column; row `i` holds
/// `cols[offsets[i]..offsets[i + 1]]`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct PairList {
    /// Row index of each pair (the particle whose sum the pair contributes to).
    pub rows: Vec<u32>,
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
        for (i, r) in rows.iter().enumerate() {
            let r = r.as_ref();
            list.cols.extend_from_slice(r);
            list.rows.extend(std::iter::repeat_n(i as u32, r.len()));
            list.offsets.push(list.cols.len() as u32);
        }
        list
    }

    /// Recomputes `rows` from `offsets` (after `cols` and `offsets` were filled directly).
    pub fn fill_rows_from_offsets(&mut self) {
        self.rows.clear();
        self.rows.reserve(self.cols.len());
        for i in 0..self.n_rows() {
            let n = (self.offsets[i + 1] - self.offsets[i]) as usize;
            self.rows.extend(std::iter::repeat_n(i as u32, n));
        }
    }

    /// Iterates over all pairs `(i, j)`.
    pub fn iter(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.rows
            .iter()
            .zip(&self.cols)
            .map(|(&i, &j)| (i as usize, j as usize))
    }
}
