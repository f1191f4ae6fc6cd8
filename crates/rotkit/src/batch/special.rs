//! The kernels' own `atan2` over slices, on the selected backend: for measuring its
//! error against mpmath (`tests/test_vmath.py`) and its speed. Not needed to use rotkit.

use super::chunks_at;
use super::dispatch::{self, Arg, Kernel};
use crate::lanes::{atan2, atan2_minus_half_pi, atan2_nonneg, Lane};
use crate::Error;

/// Which `atan2` a call computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Atan2 {
    /// [`crate::lanes::atan2`].
    Signed,
    /// `atan2` for `y ≥ 0`, without the sign handling (the proper Euler middle angle).
    NonNegative,
    /// [`crate::lanes::atan2_minus_half_pi`] (`y ≥ 0`; the Tait–Bryan middle angle).
    LessHalfPi,
}

struct Kern<const K: u8>;

impl<const K: u8> Kernel<1, 1, 0, 1> for Kern<K> {
    #[inline(always)]
    fn eval<L: Lane>(&self, y: [L; 1], x: [L; 1], _: [L; 0]) -> ([L; 1], L::Mask) {
        let r = match K {
            0 => atan2(y[0], x[0]),
            1 => atan2_nonneg(y[0], x[0]),
            _ => atan2_minus_half_pi(y[0], x[0]),
        };
        ([r], y[0].none())
    }
}

/// `out[i] = atan2(y[i], x[i])` in the variant `which`.
///
/// # Errors
/// The first `i` outside the domain (`max(|x|, |y|)` zero or in [2⁻¹⁰²², 1e300]), or with
/// `y[i] < 0` or NaN for the `y ≥ 0` variants ([`Error::Domain`]), before anything is
/// written. `y = −0` is taken as `+0` there.
pub fn atan2_slice(y: &[f64], x: &[f64], which: Atan2, out: &mut [f64]) -> core::result::Result<(), (usize, Error)> {
    assert!(y.len() == out.len() && x.len() == out.len(), "atan2_slice: lengths differ");
    if which != Atan2::Signed {
        if let Some(i) = y.iter().position(|y| y.is_nan() || *y < 0.0) {
            return Err((i, Error::Domain { what: "y >= 0" }));
        }
    }
    let outside = |(y, x): (&f64, &f64)| {
        let m = y.abs().max(x.abs());
        !(m == 0.0 || (f64::MIN_POSITIVE..=1e300).contains(&m))
    };
    if let Some(i) = y.iter().zip(x).position(outside) {
        return Err((i, Error::Domain { what: "max(|y|, |x|) zero or in [2^-1022, 1e300]" }));
    }
    let (y, x) = (y.as_chunks::<1>().0, x.as_chunks::<1>().0);
    let out = out.as_chunks_mut::<1>().0;
    chunks_at(out, |o, s| {
        let (a, b) = (Arg::Each(y).at(s, o.len()), Arg::Each(x).at(s, o.len()));
        let c = Arg::All([]);
        match which {
            Atan2::Signed => dispatch::run(&Kern::<0>, a, b, c, o),
            Atan2::NonNegative => dispatch::run(&Kern::<1>, a, b, c, o),
            Atan2::LessHalfPi => dispatch::run(&Kern::<2>, a, b, c, o),
        };
    });
    Ok(())
}
