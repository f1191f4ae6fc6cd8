//! Small dense linear algebra the rotation algorithms need: a symmetric eigensolver.
#![allow(clippy::needless_range_loop)] // Jacobi's rotations read clearest with the indices of the book

use crate::Real;

/// Eigen-decomposition of a symmetric `N×N` matrix by the cyclic Jacobi method
/// (Golub & Van Loan, *Matrix Computations*, 4th ed., §8.5). Returns eigenvalues in
/// ascending order and the matching unit eigenvectors as the *columns* of the second
/// result. Jacobi is slow for big matrices but, for 3×3 and 4×4, it is short,
/// branch-light and accurate to a few ulps of the largest eigenvalue.
pub fn sym_eig<T: Real, const N: usize>(m: &[[T; N]; N]) -> ([T; N], [[T; N]; N]) {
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
    // Sort ascending, carrying the vectors.
    let mut idx: [usize; N] = core::array::from_fn(|i| i);
    // Insertion sort (stable; `sort_by` needs an allocator): N is 3 or 4.
    for i in 1..N {
        let mut j = i;
        while j > 0 && a[idx[j]][idx[j]] < a[idx[j - 1]][idx[j - 1]] {
            idx.swap(j, j - 1);
            j -= 1;
        }
    }
    let vals = core::array::from_fn(|i| a[idx[i]][idx[i]]);
    let mut vecs = [[T::zero(); N]; N];
    for (r, row) in vecs.iter_mut().enumerate() {
        for (c, val) in row.iter_mut().enumerate() {
            *val = v[r][idx[c]];
        }
    }
    (vals, vecs)
}
