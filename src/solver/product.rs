//! The product `w = K x + D y` of a step in one pass over `[x; y]`, four rows at a time, in
//! the factorised order ([`StiffDamp`]), in the widest vectors of the processor.

use faer::traits::pulp::{Arch, Simd, WithSimd};

use super::band::Csr;

/// The rows of `[K | D]` in a new order, for `w = K x + D y` in one pass over `[x; y]`
/// (both in that order, y after x), four rows at a time.
///
/// Row r holds the entries of row `perm[r]` of K (columns `pos[j]`) and then those of D
/// (columns `n + pos[j]`), each in the original column order, and sums them in the order of
/// [`Csr::mul_add`]: per part, four partial sums over blocks of four entries combined as
/// `(s0 + s1) + (s2 + s3)`, then the remaining entries one by one; `w = (0 + s_K) + s_D`.
/// The four rows of a group share one shape (the most blocks and remaining entries of any of
/// them), the shorter rows padded with zero entries, which add `0 x` and change no sum (but
/// for the sign of a zero); so each step of the sums runs on the four rows at once.
#[derive(Debug, Clone)]
pub struct StiffDamp {
    arch: Arch,
    n: usize,
    /// Per group of four rows: first slot, then blocks and remaining entries of K, of D.
    groups: Vec<[u32; 5]>,
    /// Per slot of four rows (one entry of each): their columns and values.
    col: Vec<[u32; 4]>,
    val: Vec<[f64; 4]>,
    /// The slots of D's entries: (slot, row in the group, original row, original column).
    d_entries: Vec<(u32, u8, u32, u32)>,
}

impl StiffDamp {
    /// From K and D (n x n) and the ordering `perm[new] = old`, `pos[old] = new`; `None` if
    /// the indices do not fit 32 bits.
    pub fn new(k: &Csr, d: &Csr, perm: &[usize], pos: &[usize]) -> Option<Self> {
        let n = perm.len();
        let idx = |v: usize| u32::try_from(v).ok();
        idx(2 * n)?;
        let mut out = Self {
            arch: Arch::new(),
            n,
            groups: Vec::with_capacity(n.div_ceil(4)),
            col: Vec::new(),
            val: Vec::new(),
            d_entries: Vec::with_capacity(d.val.len()),
        };
        let len = |a: &Csr, r: usize| perm.get(r).map_or(0, |&i| a.row_ptr[i + 1] - a.row_ptr[i]);
        for g in (0..n).step_by(4) {
            let shape = |a: &Csr| {
                let lens = (g..g + 4).map(|r| len(a, r));
                let blocks = lens.clone().map(|l| l / 4).max().unwrap_or(0);
                (blocks, lens.map(|l| l % 4).max().unwrap_or(0))
            };
            let (kb, kt) = shape(k);
            let (db, dt) = shape(d);
            let first = out.col.len();
            out.groups
                .push([idx(first)?, idx(kb)?, idx(kt)?, idx(db)?, idx(dt)?]);
            let slots = 4 * kb + kt + 4 * db + dt;
            out.col.resize(first + slots, [0; 4]);
            out.val.resize(first + slots, [0.0; 4]);
            for q in 0..4 {
                let Some(&i) = perm.get(g + q) else { break };
                // K's slots, then D's.
                let mut base = first;
                for (a, shift, blocks, tail) in [(k, 0, kb, kt), (d, n, db, dt)] {
                    let entries = a.row_ptr[i]..a.row_ptr[i + 1];
                    let whole = entries.len() / 4 * 4;
                    for (e, at) in entries.enumerate() {
                        // Entry e of the row: block e / 4, lane e % 4; or remaining e - whole.
                        let slot = if e < whole {
                            base + (e / 4) * 4 + e % 4
                        } else {
                            base + 4 * blocks + e - whole
                        };
                        out.col[slot][q] = idx(shift + pos[a.col[at]])?;
                        out.val[slot][q] = a.val[at];
                        if shift != 0 {
                            out.d_entries
                                .push((idx(slot)?, q as u8, idx(i)?, idx(a.col[at])?));
                        }
                    }
                    base += 4 * blocks + tail;
                }
            }
        }
        Some(out)
    }

    /// The length of the vector `[x; y]` [`Self::apply`] takes: 2n rounded up to a power of
    /// two (the entries past 2n are not read).
    pub fn input_len(&self) -> usize {
        (2 * self.n).next_power_of_two()
    }

    /// Refill D's values, `d(i, j)` at the original indices.
    pub fn refill_d(&mut self, d: impl Fn(usize, usize) -> f64) {
        for &(slot, q, i, j) in &self.d_entries {
            self.val[slot as usize][q as usize] = d(i as usize, j as usize);
        }
    }

    /// `w[r] = (0 + (K x)[r]) + (D y)[r]` for `xy = [x; y]` ([`Self::input_len`] entries),
    /// every row r < n.
    pub fn apply(&self, xy: &[f64], w: &mut [f64]) {
        self.arch.dispatch(Apply { a: self, xy, w });
    }

    #[inline(always)]
    fn apply_groups(&self, xy: &[f64], w: &mut [f64]) {
        let mask = self.input_len() - 1;
        let x = &xy[..=mask];
        let n = self.n.min(w.len());
        for (g, &[first, kb, kt, db, dt]) in self.groups.iter().enumerate() {
            let first = first as usize;
            let (kb, kt, db, dt) = (kb as usize, kt as usize, db as usize, dt as usize);
            let mid = first + 4 * kb + kt;
            let end = mid + 4 * db + dt;
            let sk = group_sum(&self.col[first..mid], &self.val[first..mid], kb, x, mask);
            let sd = group_sum(&self.col[mid..end], &self.val[mid..end], db, x, mask);
            for (q, wr) in w[4 * g..n.min(4 * g + 4)].iter_mut().enumerate() {
                *wr = (0.0 + sk[q]) + sd[q];
            }
        }
    }
}

/// The sums of one part of a group of four rows over its slots: `blocks` blocks of four
/// slots, then the remaining slots (see [`StiffDamp`]); `x` has `mask + 1` entries.
#[inline(always)]
fn group_sum(
    cols: &[[u32; 4]],
    vals: &[[f64; 4]],
    blocks: usize,
    x: &[f64],
    mask: usize,
) -> [f64; 4] {
    let x = &x[..=mask];
    let gather = |c: &[u32; 4]| c.map(|c| x[c as usize & mask]);
    let split = (4 * blocks).min(cols.len()).min(vals.len());
    let mut acc = [[0.0; 4]; 4];
    for (c4, v4) in cols[..split]
        .chunks_exact(4)
        .zip(vals[..split].chunks_exact(4))
    {
        for ((acc, c), v) in acc.iter_mut().zip(c4).zip(v4) {
            let xs = gather(c);
            for q in 0..4 {
                acc[q] += v[q] * xs[q];
            }
        }
    }
    let mut s = [0.0; 4];
    for q in 0..4 {
        s[q] = (acc[0][q] + acc[1][q]) + (acc[2][q] + acc[3][q]);
    }
    for (c, v) in cols[split..].iter().zip(&vals[split..]) {
        let xs = gather(c);
        for q in 0..4 {
            s[q] += v[q] * xs[q];
        }
    }
    s
}

/// [`StiffDamp::apply`] as an operation for the widest vectors the processor has.
struct Apply<'a> {
    a: &'a StiffDamp,
    xy: &'a [f64],
    w: &'a mut [f64],
}

impl WithSimd for Apply<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) {
        self.a.apply_groups(self.xy, self.w);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::tests::{bits, rng};

    /// `[K | D][x; y]` four rows at a time, in a new order, gives the bits of `K x + D y` with
    /// the plain products, for rows of every length from empty to past two blocks.
    #[test]
    fn stiff_damp_matches_the_plain_products_bit_for_bit() {
        let mut state = 0x2545_f491_4f6c_dd1d;
        for n in [1, 3, 4, 13, 27] {
            let keep = |salt: u64| {
                let mut st = salt;
                let pattern: Vec<bool> = (0..n * n).map(|_| rng(&mut st) > 0.3).collect();
                move |i: usize, j: usize| pattern[i * n + j]
            };
            let values: Vec<f64> = (0..2 * n * n).map(|_| rng(&mut state)).collect();
            let k = Csr::from_fn(n, n, keep(7 + n as u64), |i, j| values[i * n + j]);
            let d = Csr::from_fn(n, n, keep(11 + n as u64), |i, j| values[n * n + i * n + j]);
            // A scrambled order.
            let perm: Vec<usize> = (0..n).map(|i| (i * 7 + 3) % n).collect();
            let mut pos = vec![0; n];
            for (new, &old) in perm.iter().enumerate() {
                pos[old] = new;
            }
            let x: Vec<f64> = (0..n).map(|_| rng(&mut state)).collect();
            let y: Vec<f64> = (0..n).map(|_| rng(&mut state)).collect();
            let mut want = vec![0.0; n];
            k.mul_add(&x, 1.0, &mut want);
            d.mul_add(&y, 1.0, &mut want);
            let kd = StiffDamp::new(&k, &d, &perm, &pos).unwrap();
            let mut xy = vec![0.0; kd.input_len()];
            for (new, &old) in perm.iter().enumerate() {
                xy[new] = x[old];
                xy[n + new] = y[old];
            }
            let mut got = vec![0.0; n];
            kd.apply(&xy, &mut got);
            let back: Vec<f64> = (0..n).map(|i| got[pos[i]]).collect();
            assert_eq!(bits(&back), bits(&want), "n {n}");
            // Refilled D: the same as a product with the new D.
            let mut kd2 = kd.clone();
            kd2.refill_d(|i, j| 2.0 * values[n * n + i * n + j]);
            let d2 = Csr::from_fn(n, n, keep(11 + n as u64), |i, j| {
                2.0 * values[n * n + i * n + j]
            });
            let mut want2 = vec![0.0; n];
            k.mul_add(&x, 1.0, &mut want2);
            d2.mul_add(&y, 1.0, &mut want2);
            kd2.apply(&xy, &mut got);
            let back: Vec<f64> = (0..n).map(|i| got[pos[i]]).collect();
            assert_eq!(bits(&back), bits(&want2), "n {n}, refilled");
        }
    }
}
