//! `Rotation.from_quat`, `from_rotvec`, `from_matrix` and `from_euler` as compiled
//! functions, for the single-rotation calls of control loops.
//!
//! On this machine a Python function frame, the argument checks of `rotation.py` and
//! its call into this module cost about 0.8 µs, half of a single `from_quat`. These
//! entry points take the common case (exactly a NumPy float32/float64 array of one or
//! `n` rows, no options) straight to the kernel and hand every other call, unchanged,
//! to the Python implementation registered by `rotation.py` ([`_register_fast`]):
//! lists, other dtypes, `degrees=True`, wrong shapes and their error messages all stay
//! in one place. The fast path calls the same kernels as the Python one with the same
//! arguments, so it gives the same result bit for bit (`tests/test_fast_paths.py`).

use crate::marshal::is_f32;
use numpy::{PyArray2, PyArrayDyn, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyBool, PyDict, PyString, PyTuple, PyType};

/// The class, `numpy.ndarray`, and the Python implementations to fall back on.
struct Registry {
    cls: Py<PyType>,
    ndarray: Py<PyType>,
    from_quat: Py<PyAny>,
    from_rotvec: Py<PyAny>,
    from_matrix: Py<PyAny>,
    from_euler: Py<PyAny>,
}

static REGISTRY: PyOnceLock<Registry> = PyOnceLock::new();

/// Registers `Rotation`, `numpy.ndarray` and the Python constructors the entry points
/// fall back on (once, at import of `rotkit.rotation`; a second call is ignored).
#[pyfunction]
fn _register_fast(
    py: Python<'_>,
    cls: Py<PyType>,
    ndarray: Py<PyType>,
    from_quat: Py<PyAny>,
    from_rotvec: Py<PyAny>,
    from_matrix: Py<PyAny>,
    from_euler: Py<PyAny>,
) {
    let _ = REGISTRY.set(py, Registry { cls, ndarray, from_quat, from_rotvec, from_matrix, from_euler });
}

fn registry(py: Python<'_>) -> PyResult<&Registry> {
    REGISTRY.get(py).ok_or_else(|| pyo3::exceptions::PyRuntimeError::new_err("rotkit.rotation has not registered its constructors"))
}

/// The shape of `a` when it is exactly a `numpy.ndarray` (no subclass) of native
/// float32 or float64, as `as_real` would pass it through unchanged.
fn float_array<'py>(reg: &Registry, a: &Bound<'py, PyAny>) -> Option<Vec<usize>> {
    if !a.get_type().is(reg.ndarray.bind(a.py())) || !(is_f32(a) || a.cast::<PyArrayDyn<f64>>().is_ok()) {
        return None;
    }
    Some(a.cast::<PyUntypedArray>().ok()?.shape().to_vec())
}

/// Whether `a` is such an array of one row `(k,)` or of rows `(n, k)`: what the
/// constructors' single-call shortcut in `rotation.py` takes.
fn float_rows(reg: &Registry, a: &Bound<'_, PyAny>, k: usize) -> bool {
    float_array(reg, a).is_some_and(|s| matches!(s.len(), 1 | 2) && s.last() == Some(&k))
}

/// `Some(v)` when `kwargs` holds at most the one keyword `key`, with a `bool` value
/// `v` (absent: `false`); `None` for anything else (the Python path decides).
fn bool_option(kwargs: Option<&Bound<'_, PyDict>>, key: &str) -> Option<bool> {
    let Some(kw) = kwargs else { return Some(false) };
    match kw.len() {
        0 => Some(false),
        1 => {
            let v = kw.get_item(key).ok()??;
            v.cast::<PyBool>().ok().map(|b| b.is_true())
        }
        _ => None,
    }
}

/// From quaternions, shape ``(..., 4)``: ``x, y, z, w`` (or ``w, x, y, z`` with
/// ``scalar_first=True``), normalized. ValueError on a zero or non-finite one.
#[pyfunction]
#[pyo3(signature = (*args, **kwargs), text_signature = "(quat, *, scalar_first=False)")]
fn _from_quat<'py>(py: Python<'py>, args: &Bound<'py, PyTuple>, kwargs: Option<&Bound<'py, PyDict>>) -> PyResult<Bound<'py, PyAny>> {
    let reg = registry(py)?;
    if args.len() == 1 {
        let q = args.get_item(0)?;
        if let Some(sf) = bool_option(kwargs, "scalar_first").filter(|_| float_rows(reg, &q, 4)) {
            return crate::so3::so3_from_quat(py, &q, sf, Some(reg.cls.bind(py)));
        }
    }
    reg.from_quat.bind(py).call(args, kwargs)
}

/// From rotation vectors (axis × angle), shape ``(..., 3)``.
#[pyfunction]
#[pyo3(signature = (*args, **kwargs), text_signature = "(rotvec, degrees=False)")]
fn _from_rotvec<'py>(py: Python<'py>, args: &Bound<'py, PyTuple>, kwargs: Option<&Bound<'py, PyDict>>) -> PyResult<Bound<'py, PyAny>> {
    let reg = registry(py)?;
    if args.len() == 1 && bool_option(kwargs, "degrees") == Some(false) {
        let v = args.get_item(0)?;
        if float_rows(reg, &v, 3) {
            return crate::so3::so3_from_rotvec(py, &v, Some(reg.cls.bind(py)));
        }
    }
    reg.from_rotvec.bind(py).call(args, kwargs)
}

/// From rotation matrices, shape ``(..., 3, 3)``.
///
/// An orthogonal matrix is read by Shepperd/Markley's method; a non-orthogonal one is
/// first projected to the nearest rotation (the polar factor). A matrix with
/// ``det <= 0`` (reflection or singular) or non-finite entries raises ValueError.
/// ``assume_valid`` is accepted for scipy compatibility and changes nothing: rotkit
/// always checks (it costs little and never gives a wrong answer).
#[pyfunction]
#[pyo3(signature = (*args, **kwargs), text_signature = "(matrix, *, assume_valid=False)")]
fn _from_matrix<'py>(py: Python<'py>, args: &Bound<'py, PyTuple>, kwargs: Option<&Bound<'py, PyDict>>) -> PyResult<Bound<'py, PyAny>> {
    let reg = registry(py)?;
    if args.len() == 1 && bool_option(kwargs, "assume_valid").is_some() {
        let m = args.get_item(0)?;
        if float_array(reg, &m).as_deref() == Some(&[3, 3]) {
            // One matrix: its nine entries in, a (4,) row out (rotation.py's path, less
            // the NumPy reshape to (9,)).
            let q = if is_f32(&m) { one_matrix::<f32>(&m)? } else { one_matrix::<f64>(&m)? };
            return crate::marshal::rotation(Some(reg.cls.bind(py)), q);
        }
    }
    reg.from_matrix.bind(py).call(args, kwargs)
}

/// From Euler angles.
///
/// ``seq``: 1 to 3 letters of ``xyz``, upper case intrinsic (``"ZYX"`` = z-y'-x''),
/// lower case extrinsic. ``angles``: float or array_like, shape
/// ``(..., len(seq))``, radians unless ``degrees``. A scalar is one angle (one axis).
/// As in scipy 1.17, the last axis holds the angles of one rotation, so for one axis
/// N rotations take shape ``(N, 1)``.
#[pyfunction]
#[pyo3(signature = (*args, **kwargs), text_signature = "(seq, angles, degrees=False)")]
fn _from_euler<'py>(py: Python<'py>, args: &Bound<'py, PyTuple>, kwargs: Option<&Bound<'py, PyDict>>) -> PyResult<Bound<'py, PyAny>> {
    let reg = registry(py)?;
    if args.len() == 2 && bool_option(kwargs, "degrees") == Some(false) {
        let (seq, a) = (args.get_item(0)?, args.get_item(1)?);
        if let Ok(s) = seq.cast_exact::<PyString>() {
            let s = s.to_str()?;
            if float_rows(reg, &a, s.chars().count()) {
                return crate::so3::so3_from_euler(py, s, &a, Some(reg.cls.bind(py)));
            }
        }
    }
    reg.from_euler.bind(py).call(args, kwargs)
}

/// The rotation of one `(3, 3)` matrix as a `(4,)` array, through the kernel of
/// `so3_from_matrix` with its error messages.
fn one_matrix<'py, T: crate::marshal::Float>(m: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let py = m.py();
    let a = m.cast::<PyArray2<T>>()?;
    let ro = a.try_readonly().map_err(|_| crate::errors::bad_array("matrix", "an array not being written elsewhere"))?;
    // Row-major entries (`as_slice` alone would also take a Fortran-ordered buffer).
    let row: [T; 9] = match ro.as_slice() {
        Ok(s) if ro.is_c_contiguous() => s.try_into().expect("a (3, 3) array has 9 entries"),
        _ => {
            let v = ro.as_array();
            core::array::from_fn(|i| v[[i / 3, i % 3]])
        }
    };
    let mut out = [[T::zero(); 4]];
    rotkit::batch::so3::from_matrix(&[row], &mut out).map_err(|e| crate::errors::batch_error("matrix", e))?;
    Ok(numpy::PyArray1::from_slice(py, &out[0]).into_any())
}

/// The `(3, 3)` matrix of one stored rotation `q` (`(4,)`, float32 or float64): the
/// single case of `Rotation.as_matrix`, without the NumPy reshape of `(9,)` (a sixth
/// of the call).
#[pyfunction]
fn _matrix1<'py>(py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    fn imp<'py, T: crate::marshal::Float>(py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let a = q.cast::<numpy::PyArray1<T>>()?;
        // SAFETY: read with the GIL held and copied at once; no kernel writes a
        // Rotation's own array with the GIL released (as `marshal::In::rows`).
        let v = unsafe { a.as_array() };
        if v.len() != 4 {
            return Err(crate::errors::bad_array("quat", &format!("a (4,) array, got shape {:?}", v.shape())));
        }
        let mut m = [[T::zero(); 9]];
        rotkit::batch::so3::to_matrix(&[[v[0], v[1], v[2], v[3]]], &mut m);
        Ok(crate::holder::fresh_array::<T, 9>(py, m[0]))
    }
    if is_f32(q) {
        imp::<f32>(py, q)
    } else {
        imp::<f64>(py, q)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_matrix1, m)?)?;
    m.add_function(wrap_pyfunction!(_register_fast, m)?)?;
    m.add_function(wrap_pyfunction!(_from_quat, m)?)?;
    m.add_function(wrap_pyfunction!(_from_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(_from_euler, m)?)?;
    Ok(())
}
