//! The single-rotation cases of `Rotation.__mul__`, `inv`, `as_quat`, `as_matrix`,
//! `as_rotvec`, `apply` and `slerp`, and of `Quaternion.__mul__` and `conj`, as C
//! methods of the Python classes, for the single-operand calls of control loops.
//!
//! #5 asks for `R1 * R2` and `R.inv()` in at most 0.5 µs and a quaternion product in
//! at most 1 µs. Written in Python, each costs a Python frame for the method, a call
//! into the extension and the extension's argument parsing (about 0.7 µs here) before
//! any arithmetic. So `_install_method` puts a *method descriptor* in the class (what
//! `list.append` is: `PyDescr_NewMethod` of a `PyMethodDef`, in the stable ABI). The
//! interpreter calls it directly with `self`, from the `*` operator's slot or from a
//! method call, with no frame and no argument tuple (`METH_FASTCALL | METH_KEYWORDS`).
//!
//! Each method takes its common case, operands of exactly the class holding one row
//! each (inline, or a `(4,)` float32 or float64 array), no options, straight to the
//! batch kernel the general path uses on one row, so the result is the same bit for
//! bit (`tests/test_fast_paths.py`). Results that are rotations keep their row inline
//! ([`crate::holder`]): no NumPy array is made until Python code reads it. Everything
//! else (batches, options and keywords, mixed dtypes, subclasses, foreign operands and
//! their `NotImplemented`, bad input and its messages) goes, unchanged, to the Python
//! method registered as the fallback, which keeps every error message in one place.
//!
//! Measured with `timeit` here (before -> after): `R1 * R2` 1.15 -> 0.23 µs, `R.inv()`
//! 0.81 -> 0.14, `Quaternion` `p * q` 1.12 -> 0.21, `as_quat()` 0.55 -> 0.28,
//! `as_rotvec()` 0.73 -> 0.35, `slerp(b, 0.3)` 1.35 -> 0.39. The storage's `_quat`
//! is a getset descriptor, which 3.11 does not specialize as it does a `__slots__`
//! member: a read from Python costs 0.05 µs where it cost 0.02.

use crate::holder::{fresh_array, has_out, one_array, single_row, with_row, Row, Vals};
use crate::marshal::Float;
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

/// The arguments of a vectorcall method: positional `args[..nargs]`, then the values of
/// the keywords named in `kwnames` (a tuple, or null).
struct Call {
    args: *const *mut ffi::PyObject,
    nargs: usize,
    kwnames: *mut ffi::PyObject,
}

impl Call {
    /// No keywords (the only calls the fast paths take).
    fn no_keywords(&self) -> bool {
        // SAFETY: a non-null `kwnames` is a tuple (the vectorcall protocol).
        self.kwnames.is_null() || unsafe { ffi::PyTuple_Size(self.kwnames) } == 0
    }

    /// Positional argument `i < nargs`, borrowed.
    fn arg<'py>(&self, py: Python<'py>, i: usize) -> Bound<'py, PyAny> {
        // SAFETY: `i < nargs`, and the caller keeps the arguments alive for the call.
        unsafe { Bound::from_borrowed_ptr(py, *self.args.add(i)) }
    }

    /// `fallback(slf, *args, **kwargs)`: the Python implementation, for every call the
    /// method does not take itself.
    fn fallback<'py>(&self, py: Python<'py>, fallback: &Py<PyAny>, slf: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        use pyo3::types::{PyDict, PyTuple};
        let pos: Vec<_> = std::iter::once(slf).chain((0..self.nargs).map(|i| self.arg(py, i))).collect();
        let args = PyTuple::new(py, pos)?;
        if self.no_keywords() {
            return fallback.bind(py).call1(args);
        }
        // SAFETY: `kwnames` is a tuple of strings, and its values follow the positionals.
        let names = unsafe { Bound::from_borrowed_ptr(py, self.kwnames) }.cast_into::<PyTuple>()?;
        let kw = PyDict::new(py);
        for (j, k) in names.iter().enumerate() {
            kw.set_item(k, self.arg(py, self.nargs + j))?;
        }
        fallback.bind(py).call(args, Some(&kw))
    }
}

/// The body of a vectorcall method `which`: its fast path, or the fallback.
type Body = for<'py> fn(Python<'py>, &Installed, Bound<'py, PyAny>, &Call) -> PyResult<Bound<'py, PyAny>>;

/// One fast-call method: `slf`, the vectorcall arguments, and the body of `cell`'s method.
unsafe fn fast_call(
    slf: *mut ffi::PyObject,
    args: *const *mut ffi::PyObject,
    nargs: ffi::Py_ssize_t,
    kwnames: *mut ffi::PyObject,
    cell: &'static PyOnceLock<Installed>,
    body: Body,
) -> *mut ffi::PyObject {
    trampoline(|py| {
        // SAFETY: the interpreter hands us a borrowed `self` and its argument vector.
        let a = unsafe { Bound::from_borrowed_ptr(py, slf) };
        let call = Call { args, nargs: nargs.max(0) as usize, kwnames };
        body(py, installed(py, cell)?, a, &call)
    })
}

macro_rules! fast_method {
    ($name:ident, $cell:ident, $body:expr) => {
        static $cell: PyOnceLock<Installed> = PyOnceLock::new();
        unsafe extern "C" fn $name(
            slf: *mut ffi::PyObject,
            args: *const *mut ffi::PyObject,
            nargs: ffi::Py_ssize_t,
            kwnames: *mut ffi::PyObject,
        ) -> *mut ffi::PyObject {
            // SAFETY: called by the interpreter as a METH_FASTCALL | METH_KEYWORDS method.
            unsafe { fast_call(slf, args, nargs, kwnames, &$cell, $body) }
        }
    };
}

/// `e` on one row, in the row's own float type `[$t]`.
macro_rules! on_row {
    ($row:expr, |$q:ident: [$t:ident]| $e:expr) => {
        match $row {
            Row::F32($q) => {
                type $t = f32;
                $e
            }
            Row::F64($q) => {
                type $t = f64;
                $e
            }
        }
    };
}

/// A batch kernel run on one row: `k(&[a], out)`, returning `out[0]`.
fn one<T: Float, const I: usize, const O: usize>(k: impl FnOnce(&[[T; I]], &mut [[T; O]]), a: [T; I]) -> [T; O] {
    let mut o = [[T::zero(); O]];
    k(&[a], &mut o);
    o[0]
}

/// A two-operand batch kernel run on one row each.
fn one2<T: Float, const A: usize, const B: usize, const O: usize>(
    k: impl FnOnce(&[[T; A]], &[[T; B]], &mut [[T; O]]),
    a: [T; A],
    b: [T; B],
) -> [T; O] {
    one(|a, o| k(a, &[b], o), a)
}

/// Both rows in the same float type, as `[$t]`: `Some(e)`, else `None`.
macro_rules! on_pair {
    ($a:expr, $b:expr, |$x:ident, $y:ident: [$t:ident]| $e:expr) => {
        match ($a, $b) {
            (Vals::F32($x), Vals::F32($y)) => {
                type $t = f32;
                Some($e)
            }
            (Vals::F64($x), Vals::F64($y)) => {
                type $t = f64;
                Some($e)
            }
            _ => None,
        }
    };
}

/// The single rows of `a` and `b`, when both are exactly the installed class and hold one.
fn rows(py: Python<'_>, inst: &Installed, a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> Option<(Row, Row)> {
    let (cls, nd) = (inst.cls.bind(py), inst.ndarray.bind(py));
    Some((single_row(cls, nd, a)?, single_row(cls, nd, b)?))
}

/// The row of `a` for a call with no arguments: the only call the readers take themselves.
fn plain_row(py: Python<'_>, inst: &Installed, a: &Bound<'_, PyAny>, call: &Call) -> Option<Row> {
    if call.nargs == 0 && call.no_keywords() {
        single_row(inst.cls.bind(py), inst.ndarray.bind(py), a)
    } else {
        None
    }
}

/// The product `a * b` of two single operands by the batch kernel `k`, as a new
/// instance; else the fallback.
macro_rules! product {
    ($k:ident) => {
        |py, inst, a, call| {
            if call.nargs == 1 && call.no_keywords() {
                let b = call.arg(py, 0);
                if let Some(r) = rows(py, inst, &a, &b).and_then(|(x, y)| on_pair!(x, y, |x, y: [T]| Row::from(one2($k::<T>, x, y)))) {
                    return with_row(inst.cls.bind(py), r);
                }
            }
            call.fallback(py, &inst.fallback, a)
        }
    };
}

use rotkit::batch::quat::{conj_wxyz, mul_wxyz};
use rotkit::batch::so3::{compose, inverse, to_matrix, to_rotvec};

// `R1 * R2` and `p * q`.
fast_method!(rotation_mul, ROTATION_MUL, product!(compose));
fast_method!(quaternion_mul, QUATERNION_MUL, product!(mul_wxyz));

// `R.inv()` and `Q.conj()`: a new instance.
// A rotation with a `_quat_out` (float32 from_quat) takes the Python methods, which
// carry it.
fast_method!(rotation_inv, ROTATION_INV, |py, inst, a, call| match plain_row(py, inst, &a, call).filter(|_| !has_out(&a)) {
    Some(r) => with_row(inst.cls.bind(py), on_row!(r, |q: [T]| Row::from(one(inverse::<T>, q)))),
    None => call.fallback(py, &inst.fallback, a),
});
fast_method!(quaternion_conj, QUATERNION_CONJ, |py, inst, a, call| match plain_row(py, inst, &a, call) {
    Some(r) => with_row(inst.cls.bind(py), on_row!(r, |q: [T]| Row::from(one(conj_wxyz::<T>, q)))),
    None => call.fallback(py, &inst.fallback, a),
});

// `R.as_quat()` (a copy of the row), `R.as_matrix()` (3, 3) and `R.as_rotvec()`.
fast_method!(rotation_as_quat, ROTATION_AS_QUAT, |py, inst, a, call| match plain_row(py, inst, &a, call).filter(|_| !has_out(&a)) {
    Some(r) => Ok(on_row!(r, |q: [T]| fresh_array::<T, 4>(py, q))),
    None => call.fallback(py, &inst.fallback, a),
});
fast_method!(rotation_as_matrix, ROTATION_AS_MATRIX, |py, inst, a, call| match plain_row(py, inst, &a, call) {
    Some(r) => Ok(on_row!(r, |q: [T]| fresh_array::<T, 9>(py, one(to_matrix::<T>, q)))),
    None => call.fallback(py, &inst.fallback, a),
});
fast_method!(rotation_as_rotvec, ROTATION_AS_ROTVEC, |py, inst, a, call| match plain_row(py, inst, &a, call) {
    Some(r) => Ok(on_row!(r, |q: [T]| fresh_array::<T, 3>(py, one(to_rotvec::<T>, q)))),
    None => call.fallback(py, &inst.fallback, a),
});

// `R.apply(v)`: one rotation, one `(3,)` vector of the same dtype. A vector the kernel
// rejects (not finite) goes to the Python path, which raises its documented error.
fast_method!(rotation_apply, ROTATION_APPLY, |py, inst, a, call| {
    if call.nargs == 1 && call.no_keywords() {
        let nd = inst.ndarray.bind(py);
        if let (Some(r), Some(v)) = (single_row(inst.cls.bind(py), nd, &a), one_array::<3>(nd, &call.arg(py, 0))) {
            let turned = on_pair!(r, v, |q, v: [T]| {
                let mut ok = false;
                let w = one2(|q, v, o| ok = rotkit::batch::so3::apply(q, v, false, o).is_ok(), q, v);
                ok.then(|| fresh_array::<T, 3>(py, w))
            });
            if let Some(w) = turned.flatten() {
                return Ok(w);
            }
        }
    }
    call.fallback(py, &inst.fallback, a)
});

// `R.slerp(other, t)`: two single rotations of the same dtype and a finite Python float.
fast_method!(rotation_slerp, ROTATION_SLERP, |py, inst, a, call| {
    if call.nargs == 2 && call.no_keywords() {
        let (b, t) = (call.arg(py, 0), call.arg(py, 1));
        if let (Some((x, y)), Ok(t)) = (rows(py, inst, &a, &b), t.cast_exact::<pyo3::types::PyFloat>()) {
            let t = t.value();
            let r = on_pair!(x, y, |x, y: [T]| Row::from(one2(|x, y, o| rotkit::batch::so3::slerp(x, y, &[t as T], o), x, y)));
            if let Some(r) = r.filter(|_| t.is_finite()) {
                return with_row(inst.cls.bind(py), r);
            }
        }
    }
    call.fallback(py, &inst.fallback, a)
});

/// Installs the C method `which` as the method `name` of `cls` (a subclass of a
/// storage base), falling back on `fallback(self, ...)`, the Python implementation, for
/// every call it does not take itself. `signature` is the text signature, as
/// `($self, other, /)`; the docstring is the fallback's. A method may be installed
/// under several names of the same class (aliases).
#[pyfunction]
fn _install_method(
    py: Python<'_>,
    cls: &Bound<'_, PyType>,
    name: &str,
    which: &str,
    fallback: Py<PyAny>,
    ndarray: Py<PyType>,
    signature: &str,
) -> PyResult<()> {
    let (cell, meth): (&'static PyOnceLock<Installed>, ffi::PyCFunctionFastWithKeywords) = match which {
        "rotation_mul" => (&ROTATION_MUL, rotation_mul),
        "rotation_inv" => (&ROTATION_INV, rotation_inv),
        "quaternion_mul" => (&QUATERNION_MUL, quaternion_mul),
        "rotation_as_quat" => (&ROTATION_AS_QUAT, rotation_as_quat),
        "rotation_as_matrix" => (&ROTATION_AS_MATRIX, rotation_as_matrix),
        "rotation_as_rotvec" => (&ROTATION_AS_ROTVEC, rotation_as_rotvec),
        "rotation_apply" => (&ROTATION_APPLY, rotation_apply),
        "rotation_slerp" => (&ROTATION_SLERP, rotation_slerp),
        "quaternion_conj" => (&QUATERNION_CONJ, quaternion_conj),
        _ => return Err(pyo3::exceptions::PyValueError::new_err(format!("which: unknown method {which:?}"))),
    };
    if !crate::holder::is_holder(cls) {
        return Err(pyo3::exceptions::PyTypeError::new_err("cls must subclass _RotationBase or _QuaternionBase"));
    }
    if let Some(done) = cell.get(py) {
        if !done.cls.bind(py).is(cls) {
            return Err(pyo3::exceptions::PyRuntimeError::new_err(format!("{which} is already installed in another class")));
        }
    }
    let doc: Option<String> = fallback.bind(py).getattr("__doc__")?.extract()?;
    let c =
        |s: String| std::ffi::CString::new(s).map_err(|_| pyo3::exceptions::PyValueError::new_err("name, signature and doc: no NUL bytes"));
    // The doc starts with the name and the signature: `__text_signature__`.
    let (cname, cdoc) = (c(name.to_string())?, c(format!("{name}{signature}\n--\n\n{}", doc.unwrap_or_default()))?);
    // The definition must outlive the descriptor, which the class keeps for the life of
    // the process: leaked once per method.
    let def = Box::leak(Box::new(ffi::PyMethodDef {
        ml_name: cname.into_raw(),
        ml_meth: ffi::PyMethodDefPointer { PyCFunctionFastWithKeywords: meth },
        ml_flags: ffi::METH_FASTCALL | ffi::METH_KEYWORDS,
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
