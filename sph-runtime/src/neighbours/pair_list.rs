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

    /// Empties the rows `i` with `!keep[i]` (their columns stay columns of other rows).
    pub fn keep_rows(&mut self, keep: &[bool]) {
        let mut at = 0usize;
        let mut start = self.offsets.first().copied().unwrap_or(0) as usize;
        for (offset, &kept) in self.offsets[1..].iter_mut().zip(keep) {
            let end = *offset as usize;
            if kept {
                self.cols.copy_within(start..end, at);
                at += end - start;
            }
            start = end;
            *offset = at as u32;
        }
        self.cols.truncate(at);
    }

    /// Iterates over all pairs `(i, j)`.
    pub fn iter(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.n_rows()).flat_map(move |i| self.row(i).iter().map(move |&j| (i, j as usize)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keep_rows_empties_the_other_rows_and_keeps_the_order_of_the_kept() {
        let mut list = PairList::from_rows(&[vec![1, 2], vec![0], vec![0, 1], vec![2]]);
        list.keep_rows(&[true, false, true, false]);
        assert_eq!(list.n_rows(), 4);
        assert_eq!(list.row(0), &[1, 2]);
        assert!(list.row(1).is_empty());
        assert_eq!(list.row(2), &[0, 1]);
        assert!(list.row(3).is_empty());
        assert_eq!(list.len(), 4);
    }
}
