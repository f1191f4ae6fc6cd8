//! Bindings of `rotkit::batch::so3`: 3D rotations as `[x, y, z, w]` rows.

use crate::errors::{kernel_error, value_error};
use crate::marshal::{
    binary, broadcast_len, input, is_f32, output, output_given, rotation, rows, rows_mut, run, try_unary, unary, Float, In,
};
use crate::quat::float_fn;
use numpy::{PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyType;
use rotkit::batch::so3 as k;
use rotkit::EulerSeq;

fn compose<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 4, 4, 4>(py, ("self", a), ("other", b), k::compose)
}
fn inverse<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 4>(py, "quat", a, k::inverse)
}
fn from_matrix<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    try_unary::<T, 9, 4>(py, "matrix", a, k::from_matrix)
}
fn from_rotvec<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    try_unary::<T, 3, 4>(py, "rotvec", a, k::from_rotvec)
}
fn to_rotvec<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 3>(py, "quat", a, k::to_rotvec)
}
fn from_mrp<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    try_unary::<T, 3, 4>(py, "mrp", a, k::from_mrp)
}
fn to_mrp<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 3>(py, "quat", a, k::to_mrp)
}
fn magnitude<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    unary::<T, 4, 1>(py, "quat", a, |i, o| k::magnitude(i, o.as_flattened_mut()))
}
fn angle_to<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 4, 4, 1>(py, ("self", a), ("other", b), |a, b, o| k::angle_to(a, b, o.as_flattened_mut()))
}
fn powf<'py, T: Float>(py: Python<'py>, a: &Bound<'py, PyAny>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    binary::<T, 4, 1, 4>(py, ("self", a), ("t", t), |q, t, o| k::powf(q, t.as_flattened(), o))
}

/// [`float_fn`] with a trailing `cls=None`: the result as a new `cls` instance
/// ([`rotation`]) when given, for the single-rotation shortcuts of `Rotation`.
macro_rules! rotation_fn {
    ($name:ident, $imp:ident, ($($arg:ident),*)) => {
        #[pyfunction]
        #[pyo3(signature = ($($arg),*, cls=None))]
        pub(crate) fn $name<'py>(py: Python<'py>, $($arg: &Bound<'py, PyAny>),*, cls: Option<&Bound<'py, PyType>>) -> PyResult<Bound<'py, PyAny>> {
            let first = [$($arg),*][0];
            let r = if is_f32(first) { $imp::<f32>(py, $($arg),*)?.into_any() } else { $imp::<f64>(py, $($arg),*)?.into_any() };
            rotation(cls, r)
        }
    };
}

rotation_fn!(so3_compose, compose, (a, b));
rotation_fn!(so3_inverse, inverse, (q));
rotation_fn!(so3_from_matrix, from_matrix, (m));
rotation_fn!(so3_from_rotvec, from_rotvec, (v));
float_fn!(so3_to_rotvec, to_rotvec, (q));
float_fn!(so3_from_mrp, from_mrp, (p));
float_fn!(so3_to_mrp, to_mrp, (q));
float_fn!(so3_magnitude, magnitude, (q));
float_fn!(so3_angle_to, angle_to, (a, b));
float_fn!(so3_powf, powf, (q, t));

macro_rules! dispatch {
    ($probe:expr, $imp:ident($($a:expr),*)) => {
        Ok(if is_f32($probe) { $imp::<f32>($($a),*)?.into_any() } else { $imp::<f64>($($a),*)?.into_any() })
    };
}

/// Normalizes `(n, 4)` quaternions into rotations stored `[x, y, z, w]`.
///
/// Given `cls`, returns the `cls` instance. float32 quaternions that are unit to
/// rounding are stored as given (`batch::so3::from_quat`); where that differs from the
/// normalized value, the instance also keeps the normalized quaternions as its
/// `_quat_out`, which `as_quat` returns (scipy's value: `q/|q|` in f64, rounded).
/// Without `cls`, only the stored array (float64 callers, which never keep).
#[pyfunction]
#[pyo3(signature = (q, scalar_first, cls=None))]
pub(crate) fn so3_from_quat<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    scalar_first: bool,
    cls: Option<&Bound<'py, PyType>>,
) -> PyResult<Bound<'py, PyAny>> {
    if !is_f32(q) {
        let stored = try_unary::<f64, 4, 4>(py, "quat", q, |i, o| k::from_quat(i, scalar_first, o))?;
        return rotation(cls, stored.into_any());
    }
    // float32: the stored rows and, in the same call, the normalized ones (into a Rust
    // buffer, which becomes the `_quat_out` array without a copy only if they differ).
    let mut normalized: Vec<[f32; 4]> = Vec::new();
    let mut differs = false;
    let stored = try_unary::<f32, 4, 4>(py, "quat", q, |i, o| {
        // Zeroed by the allocator (calloc): the pages are cleared as they are first written.
        let mut buf = vec![[0.0f32; 4]; i.len()];
        differs = k::from_quat_and_normalized(i, scalar_first, o, &mut buf)?;
        normalized = buf;
        Ok(())
    })?
    .into_any();
    let Some(cls) = cls else { return Ok(stored) };
    let obj = rotation(Some(cls), stored.clone())?;
    if differs {
        use numpy::{IntoPyArray, PyUntypedArrayMethods};
        let shape = stored.cast::<numpy::PyArrayDyn<f32>>()?.shape().to_vec();
        let out = normalized.into_flattened().into_pyarray(py).reshape(shape)?;
        crate::store::set_out_array(&obj, out.into_any())?;
    }
    Ok(obj)
}

/// The stored quaternions, optionally canonical and/or scalar first.
#[pyfunction]
fn so3_to_quat<'py>(py: Python<'py>, q: &Bound<'py, PyAny>, canonical: bool, scalar_first: bool) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float>(py: Python<'py>, q: &Bound<'py, PyAny>, c: bool, sf: bool) -> PyResult<Bound<'py, PyAny>> {
        unary::<T, 4, 4>(py, "quat", q, |i, o| k::to_quat(i, c, sf, o))
    }
    dispatch!(q, imp(py, q, canonical, scalar_first))
}

/// Rotates `(m, 3)` vectors (or one `(3,)`) by `(n, 4)` rotations (n, m equal or 1),
/// into `out` if given.
#[pyfunction]
#[pyo3(signature = (q, v, inverse, out=None))]
fn so3_apply<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    inverse: bool,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float>(
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        inv: bool,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        // A single `(3,)` vector is named without an index in errors (the kernels'
        // index is the vector's, 0 for one vector turned by many rotations).
        let Some(out) = out else {
            let single = v.cast::<numpy::PyUntypedArray>().is_ok_and(|a| a.ndim() == 1);
            let mut res = Ok(());
            let arr = binary::<T, 4, 3, 3>(py, ("rotations", q), ("vectors", v), |q, v, o| res = k::apply(q, v, inv, o))?;
            res.map_err(|e| kernel_error("vectors", single, e))?;
            return Ok(arr.into_any());
        };
        let qa = input::<T>("rotations", q, 4)?;
        let va = In::<T>::new("vectors", v, 3)?;
        let vb = va.borrow("vectors")?;
        let x = rows::<T, 4>(&qa);
        let y = vb.as_slice().expect("contiguity was checked in In::new").as_chunks::<3>().0;
        let n = broadcast_len(("rotations", "vectors"), x.len(), y.len())?;
        let mut w = output_given::<T>("out", out, n, 3)?;
        let o = rows_mut::<T, 3>(&mut w);
        // Nothing may be written into `out=` for bad input: check before the kernel.
        k::check_vectors(y).map_err(|e| kernel_error("vectors", va.single, e))?;
        run(py, n, || k::apply(x, y, inv, o)).map_err(|e| kernel_error("vectors", va.single, e))?;
        Ok(out.clone())
    }
    if is_f32(q) {
        imp::<f32>(py, q, v, inverse, out)
    } else {
        imp::<f64>(py, q, v, inverse, out)
    }
}

/// `(n, 9)` row-major rotation matrices, into `out` if given.
#[pyfunction]
#[pyo3(signature = (q, out=None))]
fn so3_to_matrix<'py>(py: Python<'py>, q: &Bound<'py, PyAny>, out: Option<&Bound<'py, PyAny>>) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float>(py: Python<'py>, q: &Bound<'py, PyAny>, out: Option<&Bound<'py, PyAny>>) -> PyResult<Bound<'py, PyAny>> {
        let Some(out) = out else {
            return Ok(unary::<T, 4, 9>(py, "quat", q, k::to_matrix)?.into_any());
        };
        let qa = input::<T>("quat", q, 4)?;
        let x = rows::<T, 4>(&qa);
        let mut w = output_given::<T>("out", out, x.len(), 9)?;
        let o = rows_mut::<T, 9>(&mut w);
        run(py, x.len(), || k::to_matrix(x, o));
        Ok(out.clone())
    }
    if is_f32(q) {
        imp::<f32>(py, q, out)
    } else {
        imp::<f64>(py, q, out)
    }
}

fn parse_seq(seq: &str) -> PyResult<EulerSeq> {
    EulerSeq::parse(seq).map_err(|e| match e {
        rotkit::Error::BadSequence(s) => crate::errors::sequence_error(s, seq),
        e => value_error("seq", None, e),
    })
}

/// Checks an Euler sequence; raises `SequenceError` naming `seq` if it is not one.
#[pyfunction]
fn euler_check(seq: &str) -> PyResult<(usize, bool)> {
    let s = parse_seq(seq)?;
    Ok((s.len(), s.is_intrinsic()))
}

/// From `(n, len(seq))` Euler angles in radians.
#[pyfunction]
#[pyo3(signature = (seq, angles, cls=None))]
pub(crate) fn so3_from_euler<'py>(
    py: Python<'py>,
    seq: &str,
    angles: &Bound<'py, PyAny>,
    cls: Option<&Bound<'py, PyType>>,
) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float>(py: Python<'py>, s: EulerSeq, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let f = |i: &[T], o: &mut [[T; 4]]| k::from_euler(&s, i, o);
        match s.len() {
            1 => try_unary::<T, 1, 4>(py, "angles", a, |i, o| f(i.as_flattened(), o)),
            2 => try_unary::<T, 2, 4>(py, "angles", a, |i, o| f(i.as_flattened(), o)),
            _ => try_unary::<T, 3, 4>(py, "angles", a, |i, o| f(i.as_flattened(), o)),
        }
    }
    let s = parse_seq(seq)?;
    let r: PyResult<Bound<'py, PyAny>> = dispatch!(angles, imp(py, s, angles));
    rotation(cls, r?)
}

/// To `(n, 3)` Euler angles in radians, and whether any rotation was at gimbal lock.
#[pyfunction]
fn so3_to_euler<'py>(py: Python<'py>, seq: &str, q: &Bound<'py, PyAny>) -> PyResult<(Bound<'py, PyAny>, bool)> {
    fn imp<'py, T: Float>(py: Python<'py>, s: EulerSeq, q: &Bound<'py, PyAny>) -> PyResult<(Bound<'py, PyAny>, bool)> {
        if s.len() != 3 {
            // The core's message for a short sequence, without touching the data.
            return Err(value_error("seq", None, k::to_euler::<T>(&s, &[], &mut []).unwrap_err()));
        }
        let mut locked = false;
        let out = try_unary::<T, 4, 3>(py, "quat", q, |x, o| {
            locked = k::to_euler(&s, x, o).map_err(|e| (0, e))?;
            Ok(())
        })?;
        Ok((out.into_any(), locked))
    }
    let s = parse_seq(seq)?;
    if is_f32(q) {
        imp::<f32>(py, s, q)
    } else {
        imp::<f64>(py, s, q)
    }
}

/// From Davenport angles: `axes` `(m, 9)` (three unit axes per row, m = 1 or n), angles `(n, 3)`.
#[pyfunction]
fn so3_from_davenport<'py>(
    py: Python<'py>,
    axes: &Bound<'py, PyAny>,
    intrinsic: bool,
    angles: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float>(py: Python<'py>, axes: &Bound<'py, PyAny>, i: bool, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        binary::<T, 9, 3, 4>(py, ("axes", axes), ("angles", a), |ax, an, o| {
            let ax: &[[[T; 3]; 3]] = as_axes(ax);
            k::from_davenport(ax, i, an, o)
        })
    }
    dispatch!(angles, imp(py, axes, intrinsic, angles))
}

/// To Davenport angles, and whether any rotation was at gimbal lock.
#[pyfunction]
fn so3_to_davenport<'py>(
    py: Python<'py>,
    axes: &Bound<'py, PyAny>,
    intrinsic: bool,
    q: &Bound<'py, PyAny>,
) -> PyResult<(Bound<'py, PyAny>, bool)> {
    fn imp<'py, T: Float>(
        py: Python<'py>,
        axes: &Bound<'py, PyAny>,
        i: bool,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<(Bound<'py, PyAny>, bool)> {
        let aa = input::<T>("axes", axes, 9)?;
        let qa = input::<T>("quat", q, 4)?;
        let (ax, x) = (rows::<T, 9>(&aa), rows::<T, 4>(&qa));
        let n = broadcast_len(("axes", "rotations"), ax.len(), x.len())?;
        let out = output::<T>(py, n, 3);
        let locked = {
            let mut w = out.readwrite();
            let o = rows_mut::<T, 3>(&mut w);
            run(py, n, || k::to_davenport(as_axes(ax), i, x, o))
        };
        Ok((out.into_any(), locked))
    }
    if is_f32(q) {
        imp::<f32>(py, axes, intrinsic, q)
    } else {
        imp::<f64>(py, axes, intrinsic, q)
    }
}

/// `(m, 3 n)` Davenport axes (`n` = 1 to 3 per row) normalized, checked and completed to
/// three per row: `(m, 9)`.
#[pyfunction]
fn so3_davenport_axes<'py>(py: Python<'py>, axes: &Bound<'py, PyAny>, n: usize) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float, const K: usize, const N: usize>(py: Python<'py>, axes: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        try_unary::<T, K, 9>(py, "axes", axes, |i, o| {
            let ax: &[[[T; 3]; N]] = i.as_flattened().as_chunks::<3>().0.as_chunks::<N>().0;
            let out: &mut [[[T; 3]; 3]] = o.as_flattened_mut().as_chunks_mut::<3>().0.as_chunks_mut::<3>().0;
            k::davenport_axes(ax, out)
        })
    }
    macro_rules! by_n {
        ($t:ty) => {
            match n {
                1 => imp::<$t, 3, 1>(py, axes),
                2 => imp::<$t, 6, 2>(py, axes),
                3 => imp::<$t, 9, 3>(py, axes),
                _ => Err(crate::errors::new_err(crate::errors::Class::Sequence, format!("Expected up to 3 axes, got {n}"))),
            }
        };
    }
    if is_f32(axes) {
        by_n!(f32)
    } else {
        by_n!(f64)
    }
}

/// `[T; 9]` rows as three `[T; 3]` axes: the same bytes, reinterpreted by safe chunking.
fn as_axes<T: Float>(ax: &[[T; 9]]) -> &[[[T; 3]; 3]] {
    // [[T; 3]; 3] has the size and alignment of [T; 9]; as_chunks on the flattened
    // slice twice gives the same view without unsafe code.
    let flat = ax.as_flattened();
    let (v, _) = flat.as_chunks::<3>();
    v.as_chunks::<3>().0
}

/// Slerp from `a` to `b` at `t`; each of length 1 or n.
#[pyfunction]
fn so3_slerp<'py>(
    py: Python<'py>,
    a: &Bound<'py, PyAny>,
    b: &Bound<'py, PyAny>,
    t: &Bound<'py, PyAny>,
    normalized_linear: bool,
) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: Float>(
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
        t: &Bound<'py, PyAny>,
        nl: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (aa, ba, ta) = (input::<T>("self", a, 4)?, input::<T>("other", b, 4)?, input::<T>("t", t, 1)?);
        let (x, y, tt) = (rows::<T, 4>(&aa), rows::<T, 4>(&ba), rows::<T, 1>(&ta).as_flattened());
        let n = broadcast_len(("self", "other"), x.len(), y.len())?;
        let n = broadcast_len(("rotations", "t"), n, tt.len())?;
        let out = output::<T>(py, n, 4);
        {
            let mut w = out.readwrite();
            let o = rows_mut::<T, 4>(&mut w);
            run(py, n, || if nl { k::nlerp(x, y, tt, o) } else { k::slerp(x, y, tt, o) });
        }
        Ok(out.into_any())
    }
    dispatch!(a, imp(py, a, b, t, normalized_linear))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(so3_compose, m)?)?;
    m.add_function(wrap_pyfunction!(so3_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(so3_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(so3_from_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(so3_to_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(so3_from_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(so3_to_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(so3_magnitude, m)?)?;
    m.add_function(wrap_pyfunction!(so3_angle_to, m)?)?;
    m.add_function(wrap_pyfunction!(so3_powf, m)?)?;
    m.add_function(wrap_pyfunction!(so3_from_quat, m)?)?;
    m.add_function(wrap_pyfunction!(so3_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(so3_apply, m)?)?;
    m.add_function(wrap_pyfunction!(so3_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(euler_check, m)?)?;
    m.add_function(wrap_pyfunction!(so3_from_euler, m)?)?;
    m.add_function(wrap_pyfunction!(so3_to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(so3_from_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(so3_to_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(so3_davenport_axes, m)?)?;
    m.add_function(wrap_pyfunction!(so3_slerp, m)?)?;
    Ok(())
}

// ------------------------------------------------------------------ constructors, the common call

/// Whether `a` is exactly a `numpy.ndarray` of float32 or float64, of one or two
/// dimensions, the last of length `k`: what the constructors below take.
fn plain_rows(a: &Bound<'_, PyAny>, k: usize) -> bool {
    use numpy::PyUntypedArrayMethods;
    let Some(u) = crate::store::exact_array(a) else { return false };
    let shape = u.shape();
    matches!(shape.len(), 1 | 2) && shape.last() == Some(&k) && (is_f32(a) || a.cast::<numpy::PyArrayDyn<f64>>().is_ok())
}

/// `Rotation.from_quat(q, scalar_first=...)` for a float array `(4,)` or `(n, 4)` and
/// a bool: [`so3_from_quat`], the call the method's general path makes after its
/// checks; None for any other arguments.
#[pyfunction]
fn rotation_from_quat1<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    scalar_first: &Bound<'py, PyAny>,
    cls: &Bound<'py, PyType>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    match scalar_first.cast_exact::<pyo3::types::PyBool>() {
        Ok(sf) if plain_rows(q, 4) => so3_from_quat(py, q, sf.is_true(), Some(cls)).map(Some),
        _ => Ok(None),
    }
}

/// `Rotation.from_rotvec(v)` (radians) for a float array `(3,)` or `(n, 3)`; else None.
#[pyfunction]
fn rotation_from_rotvec1<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
    degrees: &Bound<'py, PyAny>,
    cls: &Bound<'py, PyType>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    if degrees.is(pyo3::types::PyBool::new(py, false)) && plain_rows(v, 3) {
        return so3_from_rotvec(py, v, Some(cls)).map(Some);
    }
    Ok(None)
}

/// `Rotation.from_euler(seq, angles)` (radians) for a str and a float array `(k,)` or
/// `(n, k)`, `k` the letters of `seq`; else None.
#[pyfunction]
fn rotation_from_euler1<'py>(
    py: Python<'py>,
    seq: &Bound<'py, PyAny>,
    angles: &Bound<'py, PyAny>,
    degrees: &Bound<'py, PyAny>,
    cls: &Bound<'py, PyType>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Ok(s) = seq.cast_exact::<pyo3::types::PyString>() else { return Ok(None) };
    let s = s.to_str()?;
    if degrees.is(pyo3::types::PyBool::new(py, false)) && plain_rows(angles, s.chars().count()) {
        return so3_from_euler(py, s, angles, Some(cls)).map(Some);
    }
    Ok(None)
}

/// `Rotation.from_matrix(m)` for one C-contiguous float `(3, 3)` array: the kernel on
/// its row, the rotation held inline; else None.
#[pyfunction]
fn rotation_from_matrix1<'py>(py: Python<'py>, m: &Bound<'py, PyAny>, cls: &Bound<'py, PyType>) -> PyResult<Option<Bound<'py, PyAny>>> {
    use numpy::{PyArray2, PyUntypedArrayMethods};
    fn one<'py, T: Float>(py: Python<'py>, m: &Bound<'py, PyArray2<T>>) -> PyResult<Bound<'py, PyAny>> {
        let row: [T; 9] = m.to_vec().ok().and_then(|v| v.try_into().ok()).expect("a C-contiguous (3, 3) array has 9 entries");
        let mut out = [[T::zero(); 4]];
        k::from_matrix(&[row], &mut out).map_err(|e| crate::errors::kernel_error("matrix", true, e))?;
        Ok(numpy::PyArray1::from_slice(py, &out[0]).into_any())
    }
    let Some(u) = crate::store::exact_array(m) else { return Ok(None) };
    if u.shape() != [3, 3] || !u.is_c_contiguous() {
        return Ok(None);
    }
    let q = if let Ok(a) = m.cast::<PyArray2<f64>>() {
        one(py, a)?
    } else if let Ok(a) = m.cast::<PyArray2<f32>>() {
        one(py, a)?
    } else {
        return Ok(None);
    };
    rotation(Some(cls), q).map(Some)
}

/// Registers the constructors of the common call.
pub fn register_constructors(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(rotation_from_quat1, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_from_rotvec1, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_from_euler1, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_from_matrix1, m)?)?;
    Ok(())
}
