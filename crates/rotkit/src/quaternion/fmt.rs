//! The algebraic form `1 + 2i + 3j + 4k`.

use super::Quaternion;
use crate::Real;
use core::fmt;
#[cfg(not(feature = "std"))]
#[allow(unused_imports)]
use num_traits::Float as _;

/// One component. `-0` prints as `0`. Without a precision, magnitudes below 1e-4
/// or from 1e16 up use an exponent (`2.220446049250313e-16`), as Python's `repr`
/// does, instead of a long run of zeros. With a precision the digits are fixed.
fn part<T: Real>(f: &mut fmt::Formatter<'_>, v: T) -> fmt::Result {
    let v = if v == T::zero() { T::zero() } else { v };
    let a = v.abs();
    match f.precision() {
        Some(p) => write!(f, "{:.*}", p, v),
        None if a != T::zero() && a.is_finite() && (a < T::c(1e-4) || a >= T::c(1e16)) => write!(f, "{:e}", v),
        None => write!(f, "{}", v),
    }
}

/// Whether `v` prints as negative: a sign is shown only for digits that survive rounding.
fn negative<T: Real>(f: &fmt::Formatter<'_>, v: T) -> bool {
    match f.precision() {
        Some(p) => v < -T::c(0.5 * 10f64.powi(-(p.min(300) as i32))),
        None => v < T::zero(),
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
    /// assert_eq!(format!("{:.3}", Quaternion::new(1.0, -1e-17, 2e-16, 0.0)), "1.000 + 0.000i + 0.000j + 0.000k");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        part(f, self.w)?;
        for (v, unit) in [(self.x, 'i'), (self.y, 'j'), (self.z, 'k')] {
            if negative(f, v) {
                f.write_str(" - ")?;
                part(f, -v)?;
            } else {
                f.write_str(" + ")?;
                // A negative value that rounds to zero prints as +0.
                part(f, if v < T::zero() { T::zero() } else { v })?;
            }
            write!(f, "{unit}")?;
        }
        Ok(())
    }
}
