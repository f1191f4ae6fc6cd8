//! `Rotation.__mul__`, `Rotation.inv` and `Quaternion.__mul__` as C methods of the
//! Python classes, for the single-operand calls of control loops.
//!
//! #5 asks for `R1 * R2` and `R.inv()` in at most 0.5 µs and a quaternion product in
//! at most 1 µs. Written in Python, each costs a Python frame for the method, a call
//! into the extension and the extension's argument parsing (about 0.7 µs here) before
//! any arithmetic. So `_install_method` puts a *method descriptor* in the class (what
//! `list.append` is: `PyDescr_NewMethod` of a `PyMethodDef`, in the stable ABI). The
//! interpreter calls it directly with `self`, from the `*` operator's slot or from a
//! method call, with no frame and no argument tuple.
//!
//! Each method takes its common case, two operands of exactly the class holding one
//! row each (inline, or a `(4,)` float32 or float64 array), straight to the batch
//! kernel the general path uses on one row, so the result is the same bit for bit
//! (`tests/test_fast_paths.py`). The result keeps its row inline ([`crate::holder`]):
//! no NumPy array is made until Python code reads it. Measured with `timeit` here:
//! `R1 * R2` 1.15 -> 0.47 µs as a method descriptor, 0.23 µs with the inline row;
//! `R.inv()` 0.81 -> 0.14 µs; `Quaternion` `p * q` 1.12 -> 0.21 µs.
//! Everything else (batches, mixed dtypes, subclasses, foreign operands and their
//! `NotImplemented`) goes, unchanged, to the Python implementation registered with the
//! method, which keeps every error message in one place.

use crate::holder::{single_row, with_row, Row};
use pyo3::ffi;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;

/// The class a method was installed in, and the Python implementation it falls back on.
struct Installed {
    cls: Py<PyType>,
    fallback: Py<PyAny>,
    ndarray: Py<PyType>,
}

static ROTATION_MUL: PyOnceLock<Installed> = PyOnceLock::new();
static ROTATION_INV: PyOnceLock<Installed> = PyOnceLock::new();
static QUATERNION_MUL: PyOnceLock<Installed> = PyOnceLock::new();

/// Runs a method body with the GIL held (the interpreter called us), turning an error
/// into a raised exception and a panic into `PanicException`: nothing unwinds into C.
fn trampoline(body: impl FnOnce(Python<'_>) -> PyResult<Bound<'_, PyAny>>) -> *mut ffi::PyObject {
    // SAFETY: only ever called from a C method the interpreter invokes, so the calling
    // thread is attached to the interpreter.
    let py = unsafe { Python::assume_attached() };
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| body(py))) {
        Ok(Ok(v)) => v.into_ptr(),
        Ok(Err(e)) => {
            e.restore(py);
            std::ptr::null_mut()
        }
        Err(payload) => {
            let msg = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic in rotkit".into());
            pyo3::panic::PanicException::new_err(msg).restore(py);
            std::ptr::null_mut()
        }
    }
}

fn installed<'a>(py: Python<'_>, cell: &'a PyOnceLock<Installed>) -> PyResult<&'a Installed> {
    cell.get(py).ok_or_else(|| pyo3::exceptions::PyRuntimeError::new_err("rotkit: method called before it was installed"))
}

/// A batch kernel of two row slices into a third.
type Binary<T> = fn(&[[T; 4]], &[[T; 4]], &mut [[T; 4]]);

/// `f32k` or `f64k` on one row pair of the same dtype; `None` when the dtypes differ.
fn pair(
    a: Row,
    b: Row,
    f32k: Binary<f32>,
    f64k: Binary<f64>,
) -> Option<Row> {
    match (a, b) {
        (Row::F32(a), Row::F32(b)) => {
            let mut o = [[0.0f32; 4]];
            f32k(&[a], &[b], &mut o);
            Some(Row::F32(o[0]))
        }
        (Row::F64(a), Row::F64(b)) => {
            let mut o = [[0.0f64; 4]];
            f64k(&[a], &[b], &mut o);
            Some(Row::F64(o[0]))
        }
        _ => None,
    }
}

/// The single rows of `a` and `b`, when both are exactly the installed class and hold one.
fn rows(py: Python<'_>, inst: &Installed, a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> Option<(Row, Row)> {
    let (cls, nd) = (inst.cls.bind(py), inst.ndarray.bind(py));
    Some((single_row(cls, nd, a)?, single_row(cls, nd, b)?))
}

unsafe extern "C" fn rotation_mul(slf: *mut ffi::PyObject, other: *mut ffi::PyObject) -> *mut ffi::PyObject {
    trampoline(|py| {
        // SAFETY: the interpreter hands us borrowed references to live objects.
        let (a, b) = unsafe { (Bound::from_borrowed_ptr(py, slf), Bound::from_borrowed_ptr(py, other)) };
        let inst = installed(py, &ROTATION_MUL)?;
        if let Some((qa, qb)) = rows(py, inst, &a, &b) {
            use rotkit::batch::so3::compose;
            if let Some(r) = pair(qa, qb, compose::<f32>, compose::<f64>) {
                return with_row(inst.cls.bind(py), r);
            }
        }
        inst.fallback.bind(py).call1((a, b))
    })
}

unsafe extern "C" fn rotation_inv(slf: *mut ffi::PyObject, _unused: *mut ffi::PyObject) -> *mut ffi::PyObject {
    trampoline(|py| {
        // SAFETY: as in `rotation_mul`.
        let a = unsafe { Bound::from_borrowed_ptr(py, slf) };
        let inst = installed(py, &ROTATION_INV)?;
        use rotkit::batch::so3::inverse;
        let r = match single_row(inst.cls.bind(py), inst.ndarray.bind(py), &a) {
            Some(Row::F32(q)) => {
                let mut o = [[0.0f32; 4]];
                inverse(&[q], &mut o);
                Row::F32(o[0])
            }
            Some(Row::F64(q)) => {
                let mut o = [[0.0f64; 4]];
                inverse(&[q], &mut o);
                Row::F64(o[0])
            }
            None => return inst.fallback.bind(py).call1((a,)),
        };
        with_row(inst.cls.bind(py), r)
    })
}

unsafe extern "C" fn quaternion_mul(slf: *mut ffi::PyObject, other: *mut ffi::PyObject) -> *mut ffi::PyObject {
    trampoline(|py| {
        // SAFETY: as in `rotation_mul`.
        let (a, b) = unsafe { (Bound::from_borrowed_ptr(py, slf), Bound::from_borrowed_ptr(py, other)) };
        let inst = installed(py, &QUATERNION_MUL)?;
        if let Some((qa, qb)) = rows(py, inst, &a, &b) {
            use rotkit::batch::quat::mul_wxyz;
            if let Some(r) = pair(qa, qb, mul_wxyz::<f32>, mul_wxyz::<f64>) {
                return with_row(inst.cls.bind(py), r);
            }
        }
        inst.fallback.bind(py).call1((a, b))
    })
}

/// Installs `which` (`"rotation_mul"`, `"rotation_inv"` or `"quaternion_mul"`) as the
/// method `name` of `cls`, falling back on `fallback(self[, other])` for every case it
/// does not take itself (once per method: a second call raises).
#[pyfunction]
fn _install_method(py: Python<'_>, cls: &Bound<'_, PyType>, name: &str, which: &str, fallback: Py<PyAny>, ndarray: Py<PyType>) -> PyResult<()> {
    let (cell, meth, flags, doc): (_, ffi::PyCFunction, _, &str) = match which {
        "rotation_mul" => (
            &ROTATION_MUL,
            rotation_mul,
            ffi::METH_O,
            "($self, other, /)\n--\n\nComposition: ``(p * q).apply(v) == p.apply(q.apply(v))``.",
        ),
        "rotation_inv" => (&ROTATION_INV, rotation_inv, ffi::METH_NOARGS, "($self, /)\n--\n\nThe inverse rotations."),
        "quaternion_mul" => (
            &QUATERNION_MUL,
            quaternion_mul,
            ffi::METH_O,
            "($self, other, /)\n--\n\nThe Hamilton product ``self * other`` (or a real scalar multiple), broadcasting.",
        ),
        _ => return Err(pyo3::exceptions::PyValueError::new_err(format!("which: unknown method {which:?}"))),
    };
    if !crate::holder::is_holder(cls) {
        return Err(pyo3::exceptions::PyTypeError::new_err("cls must subclass _RotationBase or _QuaternionBase"));
    }
    if cell.get(py).is_some() {
        return Err(pyo3::exceptions::PyRuntimeError::new_err(format!("{which} is already installed")));
    }
    let c = |s: String| std::ffi::CString::new(s).map_err(|_| pyo3::exceptions::PyValueError::new_err("name: no NUL bytes"));
    // The doc starts with the name and the signature: `__text_signature__`.
    let (cname, cdoc) = (c(name.to_string())?, c(format!("{name}{doc}"))?);
    // The definition must outlive the descriptor, which the class keeps for the life of
    // the process: leaked once per method.
    let def = Box::leak(Box::new(ffi::PyMethodDef {
        ml_name: cname.into_raw(),
        ml_meth: ffi::PyMethodDefPointer { PyCFunction: meth },
        ml_flags: flags,
        ml_doc: cdoc.into_raw(),
    }));
    // SAFETY: `cls` is a live type and `def` a valid definition that is never freed.
    let descr = unsafe { Bound::from_owned_ptr_or_err(py, ffi::PyDescr_NewMethod(cls.as_type_ptr(), def))? };
    let _ = cell.set(py, Installed { cls: cls.clone().unbind(), fallback, ndarray });
    cls.setattr(name, descr)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_install_method, m)?)
}
