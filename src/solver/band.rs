//! Sparse and banded kernels for the integrator: a reverse Cuthill-McKee ordering, compressed
//! sparse rows, and an LU factorisation of a banded matrix without pivoting.
//!
//! No pivoting is safe here: the effective matrix `c0 M + (1 + alpha)(c1 (C + Omega G) + K)`
//! has a positive definite symmetric part (M, C, K) and a skew part (the gyroscopic G) that is
//! small against `c0 M`, and Gaussian elimination without pivoting is stable for such matrices
//! (Golub, Van Loan, "Matrix Computations", 4th ed., section 4.4). A pivot that is not positive
//! relative to the diagonal still makes the factorisation fail rather than return garbage, and
//! the error ([`PivotError`]) names it.

use faer::traits::pulp::{Arch, Simd, WithSimd};

/// Reverse Cuthill-McKee ordering of a symmetric pattern: `perm[new] = old`.
pub fn reverse_cuthill_mckee(adj: &[Vec<usize>]) -> Vec<usize> {
    let n = adj.len();
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        // Start each component at a node of least degree.
        let Some(start) = (0..n).filter(|&i| !seen[i]).min_by_key(|&i| adj[i].len()) else {
            break;
        };
        seen[start] = true;
        let mut head = order.len();
        order.push(start);
        while head < order.len() {
            let v = order[head];
            head += 1;
            let mut next: Vec<usize> = adj[v].iter().copied().filter(|&w| !seen[w]).collect();
            next.sort_by_key(|&w| adj[w].len());
            for w in next {
                seen[w] = true;
                order.push(w);
            }
        }
    }
    order.reverse();
    order
}

/// Compressed sparse rows.
#[derive(Debug, Clone)]
pub struct Csr {
    pub row_ptr: Vec<usize>,
    pub col: Vec<usize>,
    pub val: Vec<f64>,
}

impl Csr {
    /// The pattern of the entries where `keep(i, j)`, values from `value(i, j)`.
    pub fn from_fn(
        n: usize,
        m: usize,
        keep: impl Fn(usize, usize) -> bool,
        value: impl Fn(usize, usize) -> f64,
    ) -> Self {
        let mut row_ptr = Vec::with_capacity(n + 1);
        let mut col = Vec::new();
        let mut val = Vec::new();
        row_ptr.push(0);
        for i in 0..n {
            for j in 0..m {
                if keep(i, j) {
                    col.push(j);
                    val.push(value(i, j));
                }
            }
            row_ptr.push(col.len());
        }
        Self { row_ptr, col, val }
    }

    /// Refill the values on the same pattern.
    pub fn refill(&mut self, value: impl Fn(usize, usize) -> f64) {
        for i in 0..self.row_ptr.len() - 1 {
            for k in self.row_ptr[i]..self.row_ptr[i + 1] {
                self.val[k] = value(i, self.col[k]);
            }
        }
    }

    /// `y += scale * A x`.
    pub fn mul_add(&self, x: &[f64], scale: f64, y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate() {
            let (a, b) = (self.row_ptr[i], self.row_ptr[i + 1]);
            let (cols, vals) = (&self.col[a..b], &self.val[a..b]);
            let mut acc = [0.0; 4];
            let chunks = cols.len() / 4;
            for k in 0..chunks {
                for l in 0..4 {
                    acc[l] += vals[4 * k + l] * x[cols[4 * k + l]];
                }
            }
            let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
            for k in 4 * chunks..cols.len() {
                s += vals[k] * x[cols[k]];
            }
            *yi += scale * s;
        }
    }
}

impl Csr {
    /// The same matrix with rows and columns renumbered, `perm[new] = old`, `pos[old] = new`;
    /// each row keeps its entries in the original column order (the same sums, bit for bit).
    pub fn permuted(&self, perm: &[usize], pos: &[usize]) -> Self {
        let mut row_ptr = Vec::with_capacity(perm.len() + 1);
        let mut col = Vec::with_capacity(self.col.len());
        let mut val = Vec::with_capacity(self.val.len());
        row_ptr.push(0);
        for &i in perm {
            for e in self.row_ptr[i]..self.row_ptr[i + 1] {
                col.push(pos[self.col[e]]);
                val.push(self.val[e]);
            }
            row_ptr.push(col.len());
        }
        Self { row_ptr, col, val }
    }
}

/// A pivot of the elimination that is not finite or not positive relative to its diagonal
/// entry: its index (in the order the matrix was given), its value and the diagonal entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PivotError {
    pub index: usize,
    pub value: f64,
    pub diagonal: f64,
}

/// LU factors of a banded matrix with half-bandwidth `b`, stored by columns of the unit lower
/// and the upper factor, each column padded to `s = w + 4` entries (`w` is b rounded up to a
/// multiple of 4; the entries beyond the band are zero), so that the substitutions run over
/// whole vectors of rows.
#[derive(Debug, Clone)]
pub struct BandLu {
    /// The vector instructions of this processor.
    arch: Arch,
    n: usize,
    b: usize,
    w: usize,
    /// Row-major band workspace (row i holds columns i - b ..= i + b).
    work: Vec<f64>,
    diag: Vec<f64>,
    /// Column k of L: entry `o - 1` is row `k + o`, o = 1 ..= s.
    lower: Vec<f64>,
    /// Column k of U: entry t is row `k - s + t`, t = 0 .. s (ascending rows).
    upper: Vec<f64>,
    inv_diag: Vec<f64>,
    /// Per block of four columns of the sweeps, the rows past its own that it updates (a
    /// multiple of 4, at most w, covering every nonzero entry): block j of the forward sweep
    /// is columns 4 j ..= 4 j + 3, of the backward sweep n - 1 - 4 j down to n - 4 - 4 j.
    forward: Vec<usize>,
    backward: Vec<usize>,
}

impl BandLu {
    /// Factor the matrix with entries `a(i, j)` (zero outside the band). An error names the
    /// first pivot that is not positive enough to trust elimination without pivoting.
    pub fn factor(n: usize, b: usize, a: impl Fn(usize, usize) -> f64) -> Result<Self, PivotError> {
        // Column storage makes both substitutions axpy updates, which vectorise (a row-wise
        // dot product is a reduction the compiler may not reorder).
        let w = b.div_ceil(4) * 4;
        let mut lu = Self {
            arch: Arch::new(),
            n,
            b,
            w,
            work: vec![0.0; n * (2 * b + 1)],
            diag: vec![0.0; n],
            lower: vec![0.0; n * (w + 4)],
            upper: vec![0.0; n * (w + 4)],
            inv_diag: vec![0.0; n],
            forward: vec![0; n / 4],
            backward: vec![0; n / 4],
        };
        lu.refactor(a)?;
        Ok(lu)
    }

    /// The order n of the matrix.
    pub fn order(&self) -> usize {
        self.n
    }

    /// The half-bandwidth b.
    pub fn bandwidth(&self) -> usize {
        self.b
    }

    /// The vector instructions the solves use.
    pub fn arch(&self) -> Arch {
        self.arch
    }

    /// The padding on either side of the vector [`Self::solve_padded`] takes.
    pub fn padding(&self) -> usize {
        self.w + 4
    }

    /// Factor a new matrix of the same size and band in place, without allocating. On an
    /// error the factors are unusable until a refactorisation succeeds.
    pub fn refactor(&mut self, a: impl Fn(usize, usize) -> f64) -> Result<(), PivotError> {
        let (n, b) = (self.n, self.b);
        let w = 2 * b + 1;
        let data = &mut self.work;
        for i in 0..n {
            for o in 0..w {
                data[i * w + o] = 0.0;
            }
            for j in i.saturating_sub(b)..(i + b + 1).min(n) {
                data[i * w + j + b - i] = a(i, j);
            }
            self.diag[i] = data[i * w + b];
        }
        for k in 0..n {
            let pivot = data[k * w + b];
            if !(pivot.is_finite() && pivot > 1e-12 * self.diag[k].abs()) {
                return Err(PivotError {
                    index: k,
                    value: pivot,
                    diagonal: self.diag[k],
                });
            }
            for i in k + 1..(k + b + 1).min(n) {
                let ik = i * w + k + b - i;
                let l = data[ik] / pivot;
                if l == 0.0 {
                    continue;
                }
                data[ik] = l;
                for j in k + 1..(k + b + 1).min(n) {
                    data[i * w + j + b - i] -= l * data[k * w + j + b - k];
                }
            }
        }
        let s = self.w + 4;
        self.lower.fill(0.0);
        self.upper.fill(0.0);
        for k in 0..n {
            for i in k + 1..(k + b + 1).min(n) {
                self.lower[k * s + i - k - 1] = data[i * w + k + b - i];
            }
            for i in k.saturating_sub(b)..k {
                self.upper[k * s + s + i - k] = data[i * w + k + b - i];
            }
            self.inv_diag[k] = 1.0 / data[k * w + b];
        }
        // How far each column's nonzeros reach from the diagonal, and so each block's rows.
        let reach_l = |k: usize| {
            let col = &self.lower[k * s..(k + 1) * s];
            col.iter().rposition(|v| *v != 0.0).map_or(0, |i| i + 1)
        };
        let reach_u = |k: usize| {
            let col = &self.upper[k * s..(k + 1) * s];
            col.iter().position(|v| *v != 0.0).map_or(0, |t| s - t)
        };
        for j in 0..n / 4 {
            // Column 4 j + i reaches row 4 j + i + reach: rows past 4 j + 3.
            let past = (0..4).map(|i| (i + reach_l(4 * j + i)).saturating_sub(3));
            self.forward[j] = (past.max().unwrap_or(0).div_ceil(4) * 4).min(self.w);
            // Column hi - i (hi = n - 1 - 4 j) reaches row hi - i - reach: rows before hi - 3.
            let hi = n - 1 - 4 * j;
            let before = (0..4).map(|i| (i + reach_u(hi - i)).saturating_sub(3));
            self.backward[j] = (before.max().unwrap_or(0).div_ceil(4) * 4).min(self.w);
        }
        Ok(())
    }

    /// Solve `A x = r` in place (x has n entries).
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let (n, b, s) = (self.n, self.b, self.w + 4);
        for k in 0..n {
            let xk = x[k];
            let top = (k + b + 1).min(n);
            let l = &self.lower[k * s..k * s + top - k - 1];
            for (xi, lik) in x[k + 1..top].iter_mut().zip(l) {
                *xi -= lik * xk;
            }
        }
        for k in (0..n).rev() {
            x[k] *= self.inv_diag[k];
            let xk = x[k];
            let k0 = k.saturating_sub(b);
            let u = &self.upper[k * s + s + k0 - k..k * s + s];
            for (xi, uik) in x[k0..k].iter_mut().zip(u) {
                *xi -= uik * xk;
            }
        }
    }

    /// Solve `A x = r` in place for x held in `xp[p..p + n]`, `p = `[`Self::padding`], with
    /// `xp.len() >= n + 2 p` (what the padding holds on return is unspecified). The same
    /// operations per entry, in the same order, as [`Self::solve_in_place`], four columns at
    /// a time over the rows the factors reach (rounded up to whole vectors), in the widest
    /// vectors of the processor: the zero entries so included subtract `0 x_k`, which leaves
    /// every entry as it was (but for the sign of a zero), and those left out did the same.
    pub fn solve_padded(&self, xp: &mut [f64]) {
        self.arch.dispatch(Sweeps { lu: self, x: xp });
    }

    /// The two sweeps of [`Self::solve_padded`] in the vector width of `simd`.
    #[inline(always)]
    fn sweeps<S: Simd>(&self, simd: S, xp: &mut [f64], w: usize) {
        let n = self.n;
        let s = w + 4;
        let (p, lower, upper) = (s, &self.lower[..n * s], &self.upper[..n * s]);
        let x = &mut xp[..n + 2 * p];
        if w == 0 {
            // Diagonal.
            for (x, d) in x[p..p + n].iter_mut().zip(&self.inv_diag) {
                *x *= d;
            }
            return;
        }
        // Forward with L, four columns k ..= k + 3 at a time: their rows k + 1 ..= k + 3 in
        // scalars, then rows k + 4 ..= k + 3 + len from all four, column k first. Blocks of
        // four rows keep every vector load on the rows one store of the block before wrote.
        let mut k = 0;
        for &len in &self.forward[..n / 4] {
            let col = |i: usize| &lower[(k + i) * s..(k + i + 1) * s];
            let (l0, l1, l2, l3) = (col(0), col(1), col(2), col(3));
            let x0 = x[p + k];
            let x1 = x[p + k + 1] - l0[0] * x0;
            let x2 = (x[p + k + 2] - l0[1] * x0) - l1[0] * x1;
            let x3 = ((x[p + k + 3] - l0[2] * x0) - l1[1] * x1) - l2[0] * x2;
            x[p + k + 1] = x1;
            x[p + k + 2] = x2;
            x[p + k + 3] = x3;
            let rows = &mut x[p + k + 4..p + k + 4 + len];
            let a = [
                &l0[3..3 + len],
                &l1[2..2 + len],
                &l2[1..1 + len],
                &l3[..len],
            ];
            four_columns(simd, rows, a, [x0, x1, x2, x3]);
            k += 4;
        }
        // The last columns one by one.
        for c in k..n {
            let xc = x[p + c];
            let top = (c + self.b + 1).min(n);
            for (xi, l) in x[p + c + 1..p + top].iter_mut().zip(&lower[c * s..]) {
                *xi -= l * xc;
            }
        }
        // Backward with U, four columns hi down to lo = hi - 3 at a time: their rows in
        // scalars, then rows lo - len ..= lo - 1 from all four, column hi first.
        let mut k = n;
        for &len in &self.backward[..n / 4] {
            let (hi, lo) = (k - 1, k - 4);
            let col = |c: usize| &upper[c * s..(c + 1) * s];
            let (ua, ub, uc, ud) = (col(hi), col(hi - 1), col(hi - 2), col(lo));
            let inv = &self.inv_diag[lo..=hi];
            // Entry t of column c is row c - s + t: row hi - i of column hi - j at s - i + j.
            let xa = x[p + hi] * inv[3];
            let xb = (x[p + hi - 1] - ua[s - 1] * xa) * inv[2];
            let xc = ((x[p + hi - 2] - ua[s - 2] * xa) - ub[s - 1] * xb) * inv[1];
            let xd = (((x[p + lo] - ua[s - 3] * xa) - ub[s - 2] * xb) - uc[s - 1] * xc) * inv[0];
            x[p + hi] = xa;
            x[p + hi - 1] = xb;
            x[p + hi - 2] = xc;
            x[p + lo] = xd;
            let rows = &mut x[p + lo - len..p + lo];
            let a = [
                &ua[s - 3 - len..s - 3],
                &ub[s - 2 - len..s - 2],
                &uc[s - 1 - len..s - 1],
                &ud[s - len..s],
            ];
            four_columns(simd, rows, a, [xa, xb, xc, xd]);
            k -= 4;
        }
        // The first columns one by one.
        for c in (0..k).rev() {
            x[p + c] *= self.inv_diag[c];
            let xc = x[p + c];
            let c0 = c.saturating_sub(self.b);
            let u = &upper[c * s + s + c0 - c..c * s + s];
            for (xi, u) in x[p + c0..p + c].iter_mut().zip(u) {
                *xi -= u * xc;
            }
        }
    }
}

/// The sweeps of one solve as an operation for the widest vectors the processor has.
struct Sweeps<'a> {
    lu: &'a BandLu,
    x: &'a mut [f64],
}

impl WithSimd for Sweeps<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) {
        // A copy for each common padded bandwidth, so that the compiler unrolls the
        // fixed-length row updates.
        macro_rules! widths {
            ($($w:literal)*) => {
                match self.lu.w {
                    $($w => self.lu.sweeps(simd, self.x, $w),)*
                    w => self.lu.sweeps(simd, self.x, w),
                }
            };
        }
        widths!(4 8 12 16 20 24 28 32)
    }
}

/// `r = (((r - a0 x0) - a1 x1) - a2 x2) - a3 x3`, entry by entry (each a as long as r):
/// separate products and differences, never fused, so that every vector width gives the
/// same bits.
#[inline(always)]
fn four_columns<S: Simd>(simd: S, r: &mut [f64], a: [&[f64]; 4], x: [f64; 4]) {
    let (rv, rt) = S::as_mut_simd_f64s(r);
    let av = a.map(|a| S::as_simd_f64s(a));
    let xv = x.map(|x| simd.splat_f64s(x));
    let cols = av[0].0.iter().zip(av[1].0).zip(av[2].0.iter().zip(av[3].0));
    for (r, ((a0, a1), (a2, a3))) in rv.iter_mut().zip(cols) {
        let t = simd.sub_f64s(*r, simd.mul_f64s(*a0, xv[0]));
        let t = simd.sub_f64s(t, simd.mul_f64s(*a1, xv[1]));
        let t = simd.sub_f64s(t, simd.mul_f64s(*a2, xv[2]));
        *r = simd.sub_f64s(t, simd.mul_f64s(*a3, xv[3]));
    }
    let tails = av[0].1.iter().zip(av[1].1).zip(av[2].1.iter().zip(av[3].1));
    for (r, ((a0, a1), (a2, a3))) in rt.iter_mut().zip(tails) {
        *r = (((*r - a0 * x[0]) - a1 * x[1]) - a2 * x[2]) - a3 * x[3];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::tests::{bits, rng};

    #[test]
    fn band_lu_solves_a_banded_system() {
        let n = 30;
        let b = 3;
        let a = |i: usize, j: usize| {
            let d = i.abs_diff(j);
            if d > b {
                0.0
            } else if d == 0 {
                10.0 + i as f64 * 0.1
            } else if j > i {
                1.0 / (d as f64) + 0.3
            } else {
                1.0 / (d as f64) - 0.3
            }
        };
        let lu = BandLu::factor(n, b, a).unwrap();
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut r: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| a(i, j) * x_true[j]).sum())
            .collect();
        lu.solve_in_place(&mut r);
        for (x, t) in r.iter().zip(&x_true) {
            assert!((x - t).abs() < 1e-13);
        }
    }

    #[test]
    fn band_lu_names_the_failing_pivot() {
        // Rows 0 and 1 are equal in their band: the second pivot vanishes.
        let a = |i: usize, j: usize| match (i, j) {
            (0 | 1, 0 | 1) => 2.0,
            (2, 2) => 1.0,
            (1, 2) | (2, 1) => 0.5,
            _ => 0.0,
        };
        let e = BandLu::factor(3, 1, a).unwrap_err();
        assert_eq!(e.index, 1);
        assert_eq!(e.value, 0.0);
        assert_eq!(e.diagonal, 2.0);
        let mut lu = BandLu::factor(3, 1, |i, j| if i == j { 1.0 } else { 0.0 }).unwrap();
        let e = lu
            .refactor(|i, j| if i == j && i != 2 { 1.0 } else { 0.0 })
            .unwrap_err();
        assert_eq!((e.index, e.value), (2, 0.0));
    }

    #[test]
    fn rcm_reduces_the_bandwidth_of_a_scrambled_chain() {
        // A chain 0-1-2-...-19 numbered in a scrambled order has bandwidth 1 after RCM.
        let n = 20;
        let label: Vec<usize> = (0..n).map(|i| (i * 7) % n).collect();
        let mut adj = vec![Vec::new(); n];
        for i in 0..n - 1 {
            adj[label[i]].push(label[i + 1]);
            adj[label[i + 1]].push(label[i]);
        }
        let perm = reverse_cuthill_mckee(&adj);
        let mut pos = vec![0; n];
        for (new, &old) in perm.iter().enumerate() {
            pos[old] = new;
        }
        let bw = (0..n)
            .flat_map(|i| adj[i].iter().map(move |&j| (i, j)))
            .map(|(i, j)| pos[i].abs_diff(pos[j]))
            .max()
            .unwrap();
        assert_eq!(bw, 1);
    }

    /// The padded two-column sweeps give the bits of the plain substitutions, for even and
    /// odd orders, no band, narrow and padded bands and a full (dense) one.
    #[test]
    fn padded_solve_matches_the_plain_one_bit_for_bit() {
        let mut state = 0x9e37_79b9_7f4a_7c15;
        for (n, b) in [
            (1, 0),
            (2, 1),
            (7, 0),
            (9, 2),
            (30, 3),
            (31, 4),
            (40, 18),
            (41, 7),
        ]
        .into_iter()
        .chain([(12, 11), (33, 32), (50, 49)])
        {
            let vals: Vec<f64> = (0..n * n).map(|_| rng(&mut state)).collect();
            // A varying envelope inside the band: rows and columns that stop short of it.
            let reach: Vec<usize> = (0..n).map(|i| (i * 5 + n) % (b + 1)).collect();
            let a = |i: usize, j: usize| {
                if i.abs_diff(j) > b || i.abs_diff(j) > reach[i.min(j)].max(1) {
                    0.0
                } else if i == j {
                    4.0 + n as f64 + vals[i * n + j]
                } else {
                    vals[i * n + j]
                }
            };
            let lu = BandLu::factor(n, b, a).unwrap();
            let r: Vec<f64> = (0..n).map(|_| rng(&mut state)).collect();
            let mut plain = r.clone();
            lu.solve_in_place(&mut plain);
            let p = lu.padding();
            let mut padded = vec![0.0; n + 2 * p];
            padded[p..p + n].copy_from_slice(&r);
            lu.solve_padded(&mut padded);
            assert_eq!(bits(&padded[p..p + n]), bits(&plain), "n {n}, b {b}");
            // And it solves: A x = r.
            for (i, ri) in r.iter().enumerate() {
                let ax: f64 = (0..n).map(|j| a(i, j) * plain[j]).sum();
                assert!((ax - ri).abs() < 1e-12, "n {n}, b {b}, row {i}");
            }
        }
    }

    #[test]
    fn csr_product() {
        let a = Csr::from_fn(3, 4, |i, j| (i + j) % 2 == 0, |i, j| (i * 4 + j) as f64);
        let mut y = vec![1.0; 3];
        a.mul_add(&[1.0, 2.0, 3.0, 4.0], 2.0, &mut y);
        // Row 0: cols 0, 2 -> 0*1 + 2*3 = 6; row 1: cols 1, 3 -> 5*2 + 7*4 = 38; row 2: 8 + 30 = 38.
        assert_eq!(y, vec![13.0, 77.0, 77.0]);
    }
}
