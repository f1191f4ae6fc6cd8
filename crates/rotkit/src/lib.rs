//! # rotkit
//!
//! Rotations for robotics: unit complex numbers for 2D, quaternions for 3D.
//!
//! Conventions, stated once here and in `docs/conventions.md`:
//!
//! * Quaternions use the Hamilton product (`ij = k`). [`Quaternion`] stores
//!   its components as `w, x, y, z`; every array boundary names its order
//!   (`from_wxyz`, `to_xyzw`, the `_xyzw` batch kernels, ...).
//! * Rotations are active: rotating a vector turns the vector, not the frame.
//!   `q v q*` turns `v` by the rotation `q`.
//! * Angles are radians.
//! * Everything is generic over `f32` and `f64` through [`Real`].
//!
//! ```
//! use rotkit::Quaternion;
//! let p = Quaternion::new(1.0, 2.0, 3.0, 4.0);
//! let q = Quaternion::new(0.0, 5.0, 6.0, 0.0);
//! assert_eq!((p * q).to_wxyz(), [-28.0, -19.0, 26.0, -3.0]);
//! ```

pub mod batch;
pub mod error;
pub mod euler;
pub mod linalg;
pub mod quaternion;
pub mod scalar;
pub mod so2;
pub mod so3;

pub use error::{Error, Result};
pub use euler::EulerSeq;
pub use quaternion::Quaternion;
pub use scalar::Real;
pub use so2::UnitComplex;
pub use so3::UnitQuaternion;
