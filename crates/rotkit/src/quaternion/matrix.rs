//! The 4×4 real matrices of left and right multiplication (the notes §8).

use super::Quaternion;
use crate::Real;

/// # Matrix forms
impl<T: Real> Quaternion<T> {
    /// `L(p)`, row-major, with `L(p) · q.wxyz == (p q).wxyz`:
    ///
    /// ```text
    /// [ a -b -c -d ]
    /// [ b  a -d  c ]
    /// [ c  d  a -b ]
    /// [ d -c  b  a ]
    /// ```
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// let l = Quaternion::new(3.0, -7.0, 2.0, -2.0).left_matrix();
    /// let q = [-23.0, 0.0, 24.0, 8.0];
    /// let pq: Vec<f64> = l.iter().map(|r| (0..4).map(|c| r[c] * q[c]).sum()).collect();
    /// assert_eq!(pq, vec![-101.0, 225.0, 82.0, -98.0]);
    /// ```
    pub fn left_matrix(self) -> [[T; 4]; 4] {
        let (a, b, c, d) = (self.w, self.x, self.y, self.z);
        [[a, -b, -c, -d], [b, a, -d, c], [c, d, a, -b], [d, -c, b, a]]
    }

    /// `R(q)`, row-major, with `R(q) · p.wxyz == (p q).wxyz`.
    pub fn right_matrix(self) -> [[T; 4]; 4] {
        let (e, f, g, h) = (self.w, self.x, self.y, self.z);
        [[e, -f, -g, -h], [f, e, h, -g], [g, -h, e, f], [h, g, -f, e]]
    }
}
