//! The algebraic form `1 + 2i + 3j + 4k`.

use super::Quaternion;
use crate::Real;
use core::fmt;

impl<T: Real> fmt::Display for Quaternion<T> {
    /// `w + xi + yj + zk`, negative parts written with `-` (`1 - 2i + 3j - 4k`).
    /// A precision (`{:.3}`) applies to every component.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let part = |f: &mut fmt::Formatter<'_>, v: T| match f.precision() {
            Some(p) => write!(f, "{:.*}", p, v),
            None => write!(f, "{}", v),
        };
        part(f, self.w)?;
        for (v, unit) in [(self.x, 'i'), (self.y, 'j'), (self.z, 'k')] {
            // The sign bit decides, so -0.0 prints as "- 0i" like numpy prints -0.
            if v.is_sign_negative() && !v.is_nan() {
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
