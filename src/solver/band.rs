//! Sparse and banded kernels for the integrator: a reverse Cuthill-McKee ordering, compressed
//! sparse rows, and an LU factorisation of a banded matrix without pivoting.
//!
//! No pivoting is safe here: the effective matrix `c0 M + (1 + alpha)(c1 (C + Omega G) + K)`
//! has a positive definite symmetric part (M, C, K) and a skew part (the gyroscopic G) that is
//! small against `c0 M`, and Gaussian elimination without pivoting is stable for such matrices
//! (Golub, Van Loan, "Matrix Computations", 4th ed., section 4.4). A pivot that is not positive
//! relative to the diagonal still makes the factorisation fail rather than return garbage, and
//! the error ([`PivotError`]) names it.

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

/// A pivot of the elimination that is not finite or not positive relative to its diagonal
/// entry: its index (in the order the matrix was given), its value and the diagonal entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PivotError {
    pub index: usize,
    pub value: f64,
    pub diagonal: f64,
}

/// LU factors of a banded matrix with half-bandwidth `b`, stored by columns of the unit lower
/// and the upper factor.
#[derive(Debug, Clone)]
pub struct BandLu {
    n: usize,
    b: usize,
    /// Row-major band workspace (row i holds columns i - b ..= i + b).
    work: Vec<f64>,
    diag: Vec<f64>,
    lower: Vec<f64>,
    lower_start: Vec<usize>,
    upper: Vec<f64>,
    upper_start: Vec<usize>,
    inv_diag: Vec<f64>,
}

impl BandLu {
    /// Factor the matrix with entries `a(i, j)` (zero outside the band). An error names the
    /// first pivot that is not positive enough to trust elimination without pivoting.
    pub fn factor(n: usize, b: usize, a: impl Fn(usize, usize) -> f64) -> Result<Self, PivotError> {
        // Column k of L holds rows k + 1 ..= min(n - 1, k + b); column k of U rows
        // max(0, k - b) .. k. Column storage makes both substitutions axpy updates, which
        // vectorise (a row-wise dot product is a reduction the compiler may not reorder).
        let (mut lower_start, mut upper_start) =
            (Vec::with_capacity(n + 1), Vec::with_capacity(n + 1));
        let (mut nl, mut nu) = (0, 0);
        for k in 0..n {
            lower_start.push(nl);
            upper_start.push(nu);
            nl += (k + b + 1).min(n) - (k + 1);
            nu += k - k.saturating_sub(b);
        }
        lower_start.push(nl);
        upper_start.push(nu);
        let mut lu = Self {
            n,
            b,
            work: vec![0.0; n * (2 * b + 1)],
            diag: vec![0.0; n],
            lower: vec![0.0; nl],
            lower_start,
            upper: vec![0.0; nu],
            upper_start,
            inv_diag: vec![0.0; n],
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
        for k in 0..n {
            for (p, i) in (self.lower_start[k]..).zip(k + 1..(k + b + 1).min(n)) {
                self.lower[p] = data[i * w + k + b - i];
            }
            for (p, i) in (self.upper_start[k]..).zip(k.saturating_sub(b)..k) {
                self.upper[p] = data[i * w + k + b - i];
            }
            self.inv_diag[k] = 1.0 / data[k * w + b];
        }
        Ok(())
    }

    /// Solve `A x = r` in place.
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let n = self.n;
        for k in 0..n {
            let l = &self.lower[self.lower_start[k]..self.lower_start[k + 1]];
            let (head, tail) = x.split_at_mut(k + 1);
            let xk = head[k];
            for (xi, lik) in tail.iter_mut().zip(l) {
                *xi -= lik * xk;
            }
        }
        for k in (0..n).rev() {
            let u = &self.upper[self.upper_start[k]..self.upper_start[k + 1]];
            x[k] *= self.inv_diag[k];
            let xk = x[k];
            let k0 = k - u.len();
            for (xi, uik) in x[k0..k].iter_mut().zip(u) {
                *xi -= uik * xk;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn csr_product() {
        let a = Csr::from_fn(3, 4, |i, j| (i + j) % 2 == 0, |i, j| (i * 4 + j) as f64);
        let mut y = vec![1.0; 3];
        a.mul_add(&[1.0, 2.0, 3.0, 4.0], 2.0, &mut y);
        // Row 0: cols 0, 2 -> 0*1 + 2*3 = 6; row 1: cols 1, 3 -> 5*2 + 7*4 = 38; row 2: 8 + 30 = 38.
        assert_eq!(y, vec![13.0, 77.0, 77.0]);
    }
}
