//! Small dense kernels for the condensed Newton iteration, on column-major slices: the product
//! of a matrix and a vector or a matrix, the Euclidean norm, and an LU factorisation with
//! partial (row) pivoting with its solve.
//!
//! Their floating-point operations come in a fixed order, the one of the fixed-size matrices of
//! nalgebra 0.35 (`SMatrix`), so that the iteration gives the same bits as one written with
//! those types:
//! - `y = A x`: `y_i = A_i0 x_0`, then `y_i += A_ij x_j` for j = 1, 2, ... (column updates;
//!   IEEE addition commutes, so the operand order within one addition does not matter);
//!   `C = A B` column by column so, skipping the zero entries of B (the same bits but for the
//!   sign of a zero result);
//! - `|x|^2`: for 2, 3 and 4 entries `x0^2 + x1^2`, `(x0^2 + x1^2) + x2^2`,
//!   `(x0^2 + x2^2) + (x1^2 + x3^2)`; otherwise eight partial sums over blocks of eight,
//!   combined as `(s0 + s4) + (s1 + s5) + (s2 + s6) + (s3 + s7)`, then the remaining squares
//!   one by one;
//! - LU: for each column k the pivot is the first entry of largest magnitude on or below the
//!   diagonal (a zero pivot leaves the column as it is), rows are swapped across the whole
//!   matrix, the multipliers are the entries times `1 / pivot`, and the trailing columns are
//!   updated one by one, `a_ij += -(l_ik u_kj)`;
//! - solve: the row swaps in order, forward substitution with the unit lower factor by
//!   columns, back substitution dividing by the diagonal (a zero diagonal fails).
//!
//! The tests pin these bit for bit against nalgebra on random matrices of orders 1 to 20.

/// Run `$f(n)` with n as a constant for the small orders the iteration meets (the contact's
/// five coordinates, the unbalance coupling's three per disc, their union), so that the
/// compiler unrolls that copy of the kernel; the operations and their order are the same in
/// every copy.
macro_rules! sized {
    ($n:expr, $f:expr) => {{
        let mut f = $f;
        match $n {
            1 => f(1),
            2 => f(2),
            3 => f(3),
            4 => f(4),
            5 => f(5),
            6 => f(6),
            7 => f(7),
            8 => f(8),
            9 => f(9),
            10 => f(10),
            11 => f(11),
            12 => f(12),
            13 => f(13),
            14 => f(14),
            15 => f(15),
            16 => f(16),
            17 => f(17),
            18 => f(18),
            19 => f(19),
            20 => f(20),
            n => f(n),
        }
    }};
}

/// `y = A x` for A with `y.len()` rows and `x.len()` columns, column-major.
#[inline]
pub fn gemv(y: &mut [f64], a: &[f64], x: &[f64]) {
    let (rows, cols) = (y.len(), x.len());
    sized!(rows, |r| gemv_sized(y, a, x, r, cols))
}

#[inline(always)]
fn gemv_sized(y: &mut [f64], a: &[f64], x: &[f64], rows: usize, cols: usize) {
    let (y, a, x) = (&mut y[..rows], &a[..rows * cols], &x[..cols]);
    let Some((&x0, rest)) = x.split_first() else {
        y.fill(0.0);
        return;
    };
    for i in 0..rows {
        y[i] = a[i] * x0;
    }
    for (j, &xj) in rest.iter().enumerate() {
        let col = &a[(j + 1) * rows..(j + 2) * rows];
        for i in 0..rows {
            y[i] += col[i] * xj;
        }
    }
}

/// `y_i += x_i t` for the rows of y (x at least as long).
#[inline]
pub fn add_scaled(y: &mut [f64], x: &[f64], t: f64) {
    let rows = y.len();
    sized!(rows, |r| add_scaled_sized(y, x, t, r))
}

#[inline(always)]
fn add_scaled_sized(y: &mut [f64], x: &[f64], t: f64, rows: usize) {
    let (y, x) = (&mut y[..rows], &x[..rows]);
    for i in 0..rows {
        y[i] += x[i] * t;
    }
}

/// `C = A B` for A with `rows` rows and `inner` columns, B with `inner` rows; all column-major,
/// C and B with as many columns as `c.len() / rows`. Column by column in the order of `gemv`,
/// skipping B's zero entries (a skipped term adds a signed zero: the sums are the same but for
/// the sign of a zero), so that a mostly-zero B (an element's block-sparse tangent) costs only
/// its nonzeros. The iteration forms its products over sparse tangent patterns in this order.
pub fn gemm(c: &mut [f64], a: &[f64], rows: usize, inner: usize, b: &[f64]) {
    sized!(rows, |r| gemm_sized(c, a, r, inner, b))
}

#[inline(always)]
fn gemm_sized(c: &mut [f64], a: &[f64], rows: usize, inner: usize, b: &[f64]) {
    if rows == 0 {
        return;
    }
    let cols = c.len() / rows;
    for j in 0..cols {
        let y = &mut c[j * rows..(j + 1) * rows];
        y.fill(0.0);
        for (k, &bk) in b[j * inner..(j + 1) * inner].iter().enumerate() {
            if bk != 0.0 {
                for (yi, ai) in y.iter_mut().zip(&a[k * rows..(k + 1) * rows]) {
                    *yi += ai * bk;
                }
            }
        }
    }
}

/// The Euclidean norm `|x|`.
#[inline]
pub fn norm(x: &[f64]) -> f64 {
    let sq = |v: f64| v * v;
    let s = match *x {
        [a, b] => sq(a) + sq(b),
        [a, b, c] => sq(a) + sq(b) + sq(c),
        [a, b, c, d] => {
            let (mut s0, mut s1) = (sq(a), sq(b));
            s0 += sq(c);
            s1 += sq(d);
            s0 + s1
        }
        _ => {
            let mut acc = [0.0; 8];
            let blocks = x.chunks_exact(8);
            let tail = blocks.remainder();
            for block in blocks {
                for (s, v) in acc.iter_mut().zip(block) {
                    *s += sq(*v);
                }
            }
            let mut res = 0.0;
            for l in 0..4 {
                res += acc[l] + acc[l + 4];
            }
            for v in tail {
                res += sq(*v);
            }
            res
        }
    };
    (0.0 + s).sqrt()
}

/// Factor the n x n column-major matrix `a` in place into `P A = L U` (L unit lower, below
/// the diagonal; U on and above it); `swaps[k]` is the row swapped with row k at step k.
pub fn lu_in_place(a: &mut [f64], n: usize, swaps: &mut [usize]) {
    sized!(n, |n| lu_sized(a, n, swaps))
}

#[inline(always)]
fn lu_sized(a: &mut [f64], n: usize, swaps: &mut [usize]) {
    let (a, swaps) = (&mut a[..n * n], &mut swaps[..n]);
    for k in 0..n {
        // Columns 0..=k, and the trailing ones.
        let (done, rest) = a.split_at_mut((k + 1) * n);
        let col = &done[k * n..];
        let mut piv = k;
        let mut largest = col[k].abs();
        for (r, v) in col.iter().enumerate().skip(k + 1) {
            let v = v.abs();
            if v > largest {
                largest = v;
                piv = r;
            }
        }
        swaps[k] = k;
        let pivot = col[piv];
        if pivot == 0.0 {
            continue;
        }
        if piv != k {
            swaps[k] = piv;
            for c in done.chunks_exact_mut(n) {
                c.swap(k, piv);
            }
        }
        let inv = 1.0 / pivot;
        let l = &mut done[k * n + k + 1..];
        for v in l.iter_mut() {
            *v *= inv;
        }
        let l = &done[k * n + k + 1..];
        for c in rest.chunks_exact_mut(n) {
            if piv != k {
                c.swap(k, piv);
            }
            let u = c[k];
            update(&mut c[k + 1..], l, -u);
        }
    }
}

/// `x_i += f l_i`, in pairs of rows (which the compiler turns into vector operations; each
/// entry gets the same single multiplication and addition).
#[inline(always)]
fn update(x: &mut [f64], l: &[f64], f: f64) {
    let mut xs = x.chunks_exact_mut(2);
    let mut ls = l.chunks_exact(2);
    for (x, l) in (&mut xs).zip(&mut ls) {
        x[0] += f * l[0];
        x[1] += f * l[1];
    }
    for (x, l) in xs.into_remainder().iter_mut().zip(ls.remainder()) {
        *x += f * l;
    }
}

/// The diagonal entry of U that is zero, the first met from the bottom (the solve fails).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroPivot {
    pub index: usize,
}

/// Solve `A x = b` in place with the factors of [`lu_in_place`].
pub fn lu_solve(lu: &[f64], n: usize, swaps: &[usize], b: &mut [f64]) -> Result<(), ZeroPivot> {
    sized!(n, |n| lu_solve_sized(lu, n, swaps, b))
}

#[inline(always)]
fn lu_solve_sized(lu: &[f64], n: usize, swaps: &[usize], b: &mut [f64]) -> Result<(), ZeroPivot> {
    let (lu, swaps, b) = (&lu[..n * n], &swaps[..n], &mut b[..n]);
    for (k, &s) in swaps.iter().enumerate() {
        if s != k {
            b.swap(k, s);
        }
    }
    for k in 0..n.saturating_sub(1) {
        let bk = b[k];
        let col = &lu[k * n..(k + 1) * n];
        for r in k + 1..n {
            b[r] += -bk * col[r];
        }
    }
    for k in (0..n).rev() {
        let d = lu[k * n + k];
        if d == 0.0 {
            return Err(ZeroPivot { index: k });
        }
        let bk = b[k] / d;
        b[k] = bk;
        let col = &lu[k * n..k * n + k];
        for (br, ur) in b[..k].iter_mut().zip(col) {
            *br += -bk * ur;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Const, DimMin, SMatrix, SVector};

    /// xorshift64*: reproducible numbers without a dependency.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            let x = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
            (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        }

        /// Mostly smooth numbers of mixed magnitude, sometimes small integers (ties for the
        /// pivot search, exact cancellations) and zeros.
        fn entry(&mut self) -> f64 {
            let kind = self.next();
            if kind > 0.8 {
                (self.next() * 3.0).round()
            } else if kind > 0.7 {
                0.0
            } else {
                self.next() * 10f64.powf(3.0 * self.next())
            }
        }
    }

    fn bits(x: &[f64]) -> Vec<u64> {
        x.iter().map(|v| v.to_bits()).collect()
    }

    /// Bits with the sign of a zero dropped (`gemm` skips zero terms, which could only flip
    /// it; a zero is added to the Jacobian's entries, where the sign is lost).
    fn unsigned(x: &[f64]) -> Vec<u64> {
        x.iter().map(|v| (v + 0.0).to_bits()).collect()
    }

    fn check<const N: usize>(rng: &mut Rng)
    where
        Const<N>: DimMin<Const<N>, Output = Const<N>>,
    {
        for _ in 0..40 {
            let a = SMatrix::<f64, N, N>::from_fn(|_, _| rng.entry());
            let b = SMatrix::<f64, N, N>::from_fn(|_, _| rng.entry());
            let x = SVector::<f64, N>::from_fn(|_, _| rng.entry());
            let mut y = vec![0.0; N];
            gemv(&mut y, a.as_slice(), x.as_slice());
            assert_eq!(bits(&y), bits((a * x).as_slice()), "A x, order {N}");
            let mut c = vec![0.0; N * N];
            gemm(&mut c, a.as_slice(), N, N, b.as_slice());
            assert_eq!(unsigned(&c), unsigned((a * b).as_slice()), "A B, order {N}");
            assert_eq!(norm(x.as_slice()).to_bits(), x.norm().to_bits(), "|x|, {N}");
            let mut lu = a.as_slice().to_vec();
            let mut swaps = vec![0; N];
            lu_in_place(&mut lu, N, &mut swaps);
            let mut sol = x.as_slice().to_vec();
            let ours = lu_solve(&lu, N, &swaps, &mut sol).ok().map(|()| bits(&sol));
            let theirs = a.lu().solve(&x).map(|s| bits(s.as_slice()));
            assert_eq!(ours, theirs, "LU solve, order {N}");
        }
        // Singular: a zero column fails like nalgebra's solve.
        let mut a = SMatrix::<f64, N, N>::from_fn(|_, _| rng.entry());
        a.column_mut(N / 2).fill(0.0);
        let x = SVector::<f64, N>::from_fn(|_, _| rng.entry());
        let mut lu = a.as_slice().to_vec();
        let mut swaps = vec![0; N];
        lu_in_place(&mut lu, N, &mut swaps);
        let mut sol = x.as_slice().to_vec();
        assert!(lu_solve(&lu, N, &swaps, &mut sol).is_err());
        assert!(a.lu().solve(&x).is_none());
    }

    fn check_rect<const R: usize, const C: usize>(rng: &mut Rng) {
        for _ in 0..20 {
            let a = SMatrix::<f64, R, C>::from_fn(|_, _| rng.entry());
            let x = SVector::<f64, C>::from_fn(|_, _| rng.entry());
            let b = SMatrix::<f64, C, R>::from_fn(|_, _| rng.entry());
            let mut y = vec![0.0; R];
            gemv(&mut y, a.as_slice(), x.as_slice());
            assert_eq!(bits(&y), bits((a * x).as_slice()), "A x, {R} x {C}");
            let mut c = vec![0.0; R * R];
            gemm(&mut c, a.as_slice(), R, C, b.as_slice());
            assert_eq!(unsigned(&c), unsigned((a * b).as_slice()), "A B, {R} x {C}");
        }
    }

    #[test]
    fn kernels_match_nalgebra_bit_for_bit() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        check::<1>(&mut rng);
        check::<2>(&mut rng);
        check::<3>(&mut rng);
        check::<4>(&mut rng);
        check::<5>(&mut rng);
        check::<6>(&mut rng);
        check::<7>(&mut rng);
        check::<8>(&mut rng);
        check::<9>(&mut rng);
        check::<10>(&mut rng);
        check::<11>(&mut rng);
        check::<12>(&mut rng);
        check::<13>(&mut rng);
        check::<14>(&mut rng);
        check::<15>(&mut rng);
        check::<16>(&mut rng);
        check::<17>(&mut rng);
        check::<18>(&mut rng);
        check::<19>(&mut rng);
        check::<20>(&mut rng);
        check_rect::<5, 3>(&mut rng);
        check_rect::<3, 5>(&mut rng);
        check_rect::<8, 5>(&mut rng);
        check_rect::<1, 7>(&mut rng);
        check_rect::<13, 2>(&mut rng);
    }

    #[test]
    fn empty_and_one_column_products() {
        let mut y = [7.0; 3];
        gemv(&mut y, &[], &[]);
        assert_eq!(y, [0.0; 3]);
        assert_eq!(norm(&[]), 0.0);
        let mut lu: [f64; 0] = [];
        lu_in_place(&mut lu, 0, &mut []);
        assert_eq!(lu_solve(&lu, 0, &[], &mut []), Ok(()));
    }
}
