//! The algebraic form `1 + 2i + 3j + 4k`.

use super::Quaternion;
use crate::Real;
use core::fmt;

/// One component: `-0` prints as `0`; magnitudes below 1e-4 or from 1e16 up use
/// an exponent (`2.220446049250313e-16`), as Python's `repr` does, instead of a
/// long run of zeros.
fn part<T: Real>(f: &mut fmt::Formatter<'_>, v: T) -> fmt::Result {
    let v = if v == T::zero() { T::zero() } else { v };
    let a = v.abs();
    let sci = a != T::zero() && a.is_finite() && (a < T::c(1e-4) || a >= T::c(1e16));
    match (f.precision(), sci) {
        (Some(p), true) => write!(f, "{:.*e}", p, v),
        (Some(p), false) => write!(f, "{:.*}", p, v),
        (None, true) => write!(f, "{:e}", v),
        (None, false) => write!(f, "{}", v),
    }
}

impl<T: Real> fmt::Display for Quaternion<T> {
    /// `w + xi + yj + zk`, negative parts written with `-` (`1 - 2i + 3j - 4k`).
    /// A precision (`{:.3}`) applies to every component.
    ///
    /// ```
    /// use rotkit::Quaternion;
    /// assert_eq!(Quaternion::new(1.0, -2.0, 3.0, -4.0).to_string(), "1 - 2i + 3j - 4k");
    /// assert_eq!(Quaternion::new(-0.0, 0.0, 1e-20, 0.5).to_string(), "0 + 0i + 1e-20j + 0.5k");
    /// assert_eq!(format!("{:.2}", Quaternion::new(0.5, -0.125, 0.0, -0.0)), "0.50 - 0.12i + 0.00j + 0.00k");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        part(f, self.w)?;
        for (v, unit) in [(self.x, 'i'), (self.y, 'j'), (self.z, 'k')] {
            if v < T::zero() {
                f.write_str(" - ")?;
                part(f, -v)?;
            } else {
                f.write_str(" + ")?;
                part(f, v)?;
            }
            write!(f, "{unit}")?;
        }
        Ok(())
    }
}
