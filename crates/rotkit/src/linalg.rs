//! Small dense linear algebra the rotation algorithms need: a symmetric eigensolver.
#![allow(clippy::needless_range_loop)] // Jacobi's rotations read clearest with the indices of the book

use crate::Real;

/// Eigen-decomposition of a symmetric `N×N` matrix by the cyclic Jacobi method
/// (Golub & Van Loan, *Matrix Computations*, 4th ed., §8.5). Returns eigenvalues in
/// ascending order and the matching unit eigenvectors as the *columns* of the second
/// result. Jacobi is slow for big matrices but, for 3×3 and 4×4, it is short,
/// branch-light and accurate to a few ulps of the largest eigenvalue. Equal eigenvalues
/// keep the order Jacobi leaves them in (a stable sort).
pub fn sym_eig<T: Real, const N: usize>(m: &[[T; N]; N]) -> ([T; N], [[T; N]; N]) {
    let (a, v) = jacobi(m);
    // Insertion sort (stable; `sort_by` needs an allocator): N is 3 or 4.
    let mut idx: [usize; N] = core::array::from_fn(|i| i);
    for i in 1..N {
        let mut j = i;
        while j > 0 && a[idx[j]] < a[idx[j - 1]] {
            idx.swap(j, j - 1);
            j -= 1;
        }
    }
    arrange(&a, &v, &idx)
}

/// [`sym_eig`], with equal eigenvalues put in the order LAPACK's `dsteqr` puts them
/// (the solver behind `numpy.linalg.eigh` for small matrices, so scipy's), for scipy's
/// choice among equally good answers (`Rotation.mean` of rotations that have no unique
/// mean):
///
/// - an off-diagonal entry no bigger than `ε·√|aₚₚ|·√|a_qq|` is taken as zero first, as
///   `dsteqr` splits its matrix there (a change within the rounding of the entries);
/// - the sort is `dsteqr`'s selection sort, which swaps the smallest remaining
///   eigenvalue into place and so is not stable.
///
/// So a matrix that is diagonal to rounding, which neither solver turns, gives LAPACK's
/// eigenvector order, ties included. Where LAPACK's reduction to tridiagonal form or its
/// QL iterations act, ties are decided by rounding in either solver and need not agree.
pub fn sym_eig_lapack_ties<T: Real, const N: usize>(m: &[[T; N]; N]) -> ([T; N], [[T; N]; N]) {
    let mut m = *m;
    for p in 0..N {
        for q in (p + 1)..N {
            if m[p][q].abs() <= T::eps() * m[p][p].abs().sqrt() * m[q][q].abs().sqrt() {
                m[p][q] = T::zero();
                m[q][p] = T::zero();
            }
        }
    }
    let (a, v) = jacobi(&m);
    // `d[i]` is always `a[idx[i]]`: the swaps move both.
    let (mut d, mut idx): ([T; N], [usize; N]) = (a, core::array::from_fn(|i| i));
    for i in 0..N.saturating_sub(1) {
        let (mut k, mut p) = (i, d[i]);
        for j in (i + 1)..N {
            if d[j] < p {
                (k, p) = (j, d[j]);
            }
        }
        if k != i {
            d.swap(i, k);
            idx.swap(i, k);
        }
    }
    arrange(&a, &v, &idx)
}

/// The eigenvalues `a[idx[c]]` and the eigenvector columns `v[·][idx[c]]`, for c = 0 … N−1.
fn arrange<T: Real, const N: usize>(a: &[T; N], v: &[[T; N]; N], idx: &[usize; N]) -> ([T; N], [[T; N]; N]) {
    let vals = core::array::from_fn(|i| a[idx[i]]);
    let mut vecs = [[T::zero(); N]; N];
    for (r, row) in vecs.iter_mut().enumerate() {
        for (c, val) in row.iter_mut().enumerate() {
            *val = v[r][idx[c]];
        }
    }
    (vals, vecs)
}

/// The cyclic Jacobi iteration: the eigenvalues on the diagonal in the order the
/// rotations leave them, and the eigenvectors as the columns of the second result.
fn jacobi<T: Real, const N: usize>(m: &[[T; N]; N]) -> ([T; N], [[T; N]; N]) {
    let mut a = *m;
    let mut v = [[T::zero(); N]; N];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = T::one();
    }
    for _sweep in 0..64 {
        let mut off = T::zero();
        let mut scale = T::zero();
        for i in 0..N {
            scale = scale + a[i][i] * a[i][i];
            for j in (i + 1)..N {
                off = off + a[i][j] * a[i][j];
            }
        }
        if off <= T::eps() * T::eps() * scale * T::c(1e-2) || off == T::zero() {
            break;
        }
        for p in 0..N {
            for q in (p + 1)..N {
                if a[p][q] == T::zero() {
                    continue;
                }
                // The rotation that zeroes a[p][q], with t the smaller root for stability.
                let theta = (a[q][q] - a[p][p]) / (T::c(2.0) * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + T::one()).sqrt());
                let t = if theta.is_infinite() { T::zero() } else { t };
                let c = T::one() / (t * t + T::one()).sqrt();
                let s = t * c;
                for k in 0..N {
                    let (akp, akq) = (a[k][p], a[k][q]);
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..N {
                    let (apk, aqk) = (a[p][k], a[q][k]);
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in v.iter_mut() {
                    let (vkp, vkq) = (row[p], row[q]);
                    row[p] = c * vkp - s * vkq;
                    row[q] = s * vkp + c * vkq;
                }
            }
        }
    }
    (core::array::from_fn(|i| a[i][i]), v)
}
