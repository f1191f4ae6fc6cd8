//! The storage of `Rotation` and `Quaternion`: compiled base classes, `_RotationBase`
//! and `_QuaternionBase`, whose instances hold either an array `(..., 4)` or, for a
//! single rotation made here, its four numbers inline.
//!
//! Why: a NumPy array costs about 0.2 µs to create and free on this machine, which is
//! most of #5's 0.5 µs budget for `R1 * R2`. A product of two single rotations
//! ([`crate::methods`]) stores its row inline and makes no array; the array appears
//! the first time Python code reads `_quat` (`_q`), and from then on it is the value
//! (Python code may write into it). Code in `python/rotkit` reads and writes
//! `self._quat` as before: the attribute is a descriptor of the base class.
//!
//! The types are made with `PyType_FromSpec` (stable ABI): garbage-collected (the held
//! array is traversed and cleared), subclassable, no constructor of their own (the
//! Python subclasses' `__init__` fills them).

use crate::marshal::Float;
use numpy::PyArrayMethods;
use pyo3::ffi;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;
use std::ffi::{c_int, c_void};

/// An instance's layout after the object header.
#[repr(C)]
struct Holder {
    ob_base: ffi::PyObject,
    /// The array, or null while the value is inline (or unset).
    arr: *mut ffi::PyObject,
    /// One row, when `arr` is null and `kind` is [`F32`] or [`F64`]; float32 values
    /// are kept widened (exactly).
    row: [f64; 4],
    kind: u32,
    /// What `as_quat` returns in place of the stored quaternions, when they differ
    /// (`_quat_out`, an array of the same shape), or null. Set by `from_quat` for
    /// float32 quaternions it stores as given (`so3_from_quat`).
    out: *mut ffi::PyObject,
}

const EMPTY: u32 = 0;
const F64: u32 = 1;
const F32: u32 = 2;

/// One row of `K` numbers of either float type: a stored rotation (`K = 4`), or a
/// vector handed to a single-operand method.
#[derive(Clone, Copy)]
pub enum Vals<const K: usize> {
    F32([f32; K]),
    F64([f64; K]),
}
/// One stored row: what the single-operand methods compute with.
pub type Row = Vals<4>;

impl<const K: usize> From<[f32; K]> for Vals<K> {
    fn from(v: [f32; K]) -> Self {
        Vals::F32(v)
    }
}
impl<const K: usize> From<[f64; K]> for Vals<K> {
    fn from(v: [f64; K]) -> Self {
        Vals::F64(v)
    }
}

static ROTATION_BASE: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static QUATERNION_BASE: PyOnceLock<Py<PyType>> = PyOnceLock::new();

unsafe fn holder(obj: *mut ffi::PyObject) -> *mut Holder {
    obj.cast()
}

/// The array of an instance whose value is inline, made from the row. Only reached
/// from [`get`] with the GIL held.
fn materialize(py: Python<'_>, row: [f64; 4], kind: u32) -> Bound<'_, PyAny> {
    if kind == F32 {
        fresh_array::<f32, 4>(py, row.map(|x| x as f32))
    } else {
        fresh_array::<f64, 4>(py, row)
    }
}

unsafe extern "C" fn get(obj: *mut ffi::PyObject, name: *mut c_void) -> *mut ffi::PyObject {
    // SAFETY: the interpreter calls getters with the GIL held, on an instance of the
    // type (the descriptor checks it), whose layout is `Holder`.
    let py = unsafe { Python::assume_attached() };
    // SAFETY: as above, `obj` is an instance whose layout is `Holder`.
    let h = unsafe { holder(obj) };
    // SAFETY: `h` points at the live `Holder` of `obj`, and the GIL is held.
    unsafe {
        if !(*h).arr.is_null() {
            ffi::Py_INCREF((*h).arr);
            return (*h).arr;
        }
        if (*h).kind == EMPTY {
            let name = std::ffi::CStr::from_ptr(name.cast()).to_string_lossy();
            pyo3::exceptions::PyAttributeError::new_err(name.into_owned()).restore(py);
            return std::ptr::null_mut();
        }
    }
    // SAFETY: `h` is the live `Holder` of `obj` (above); its row is of its kind.
    let made = std::panic::catch_unwind(|| unsafe { materialize(py, (*h).row, (*h).kind) }.unbind());
    let Ok(a) = made else {
        pyo3::panic::PanicException::new_err("rotkit: could not make the array of a rotation").restore(py);
        return std::ptr::null_mut();
    };
    // SAFETY: `h` is the live `Holder` of `obj`; the GIL is held.
    unsafe {
        // Creating the array can run the garbage collector and so other Python code,
        // which may have made the array meanwhile: keep the first.
        if (*h).arr.is_null() {
            (*h).arr = a.clone_ref(py).into_ptr();
            (*h).kind = EMPTY;
            a.into_ptr()
        } else {
            ffi::Py_INCREF((*h).arr);
            (*h).arr
        }
    }
}

unsafe extern "C" fn set(obj: *mut ffi::PyObject, value: *mut ffi::PyObject, _name: *mut c_void) -> c_int {
    // SAFETY: as in `get`; `value` is a borrowed reference or null (delete).
    unsafe {
        let h = holder(obj);
        let old = (*h).arr;
        if !value.is_null() {
            ffi::Py_INCREF(value);
        }
        (*h).arr = value;
        (*h).kind = EMPTY;
        if !old.is_null() {
            ffi::Py_DECREF(old);
        }
    }
    0
}

unsafe extern "C" fn get_out(obj: *mut ffi::PyObject, _name: *mut c_void) -> *mut ffi::PyObject {
    // SAFETY: as in `get`.
    unsafe {
        let out = (*holder(obj)).out;
        let r = if out.is_null() { ffi::Py_None() } else { out };
        ffi::Py_INCREF(r);
        r
    }
}

unsafe extern "C" fn set_out(obj: *mut ffi::PyObject, value: *mut ffi::PyObject, _name: *mut c_void) -> c_int {
    // SAFETY: as in `set`; None (or a delete) stores null.
    unsafe {
        let h = holder(obj);
        let old = (*h).out;
        let new = if value.is_null() || value == ffi::Py_None() { std::ptr::null_mut() } else { value };
        if !new.is_null() {
            ffi::Py_INCREF(new);
        }
        (*h).out = new;
        if !old.is_null() {
            ffi::Py_DECREF(old);
        }
    }
    0
}

/// Whether `obj` (an instance of a subclass of a base) has a `_quat_out`.
pub fn has_out(obj: &Bound<'_, PyAny>) -> bool {
    // SAFETY: callers pass instances whose type they checked is a subclass of a base,
    // so the layout starts with `Holder`; read with the GIL held.
    unsafe { !(*holder(obj.as_ptr())).out.is_null() }
}

/// Sets `_quat_out` of a fresh instance made by [`with_array`].
pub fn set_out_array(obj: &Bound<'_, PyAny>, value: Bound<'_, PyAny>) {
    // SAFETY: as in `has_out`; the field of a fresh instance is null, and the store
    // takes over `value`'s reference.
    unsafe {
        let h = holder(obj.as_ptr());
        debug_assert!((*h).out.is_null());
        (*h).out = value.into_ptr();
    }
}

unsafe extern "C" fn traverse(obj: *mut ffi::PyObject, visit: ffi::visitproc, arg: *mut c_void) -> c_int {
    // SAFETY: the collector calls this on live instances. A heap type's instances
    // visit their type too.
    unsafe {
        let h = holder(obj);
        if !(*h).arr.is_null() {
            let r = visit((*h).arr, arg);
            if r != 0 {
                return r;
            }
        }
        if !(*h).out.is_null() {
            let r = visit((*h).out, arg);
            if r != 0 {
                return r;
            }
        }
        visit(ffi::Py_TYPE(obj).cast(), arg)
    }
}

unsafe extern "C" fn clear(obj: *mut ffi::PyObject) -> c_int {
    // SAFETY: a live instance; the field is nulled before the reference is dropped.
    unsafe {
        let h = holder(obj);
        let (old, out) = ((*h).arr, (*h).out);
        (*h).arr = std::ptr::null_mut();
        (*h).out = std::ptr::null_mut();
        (*h).kind = EMPTY;
        if !old.is_null() {
            ffi::Py_DECREF(old);
        }
        if !out.is_null() {
            ffi::Py_DECREF(out);
        }
    }
    0
}

unsafe extern "C" fn dealloc(obj: *mut ffi::PyObject) {
    // SAFETY: the standard deallocator of a garbage-collected heap type: untrack, drop
    // the references, free with the type's `tp_free`, then release the type (which a
    // heap base type's instances own; `subtype_dealloc` leaves that to the base).
    unsafe {
        let tp = ffi::Py_TYPE(obj);
        ffi::PyObject_GC_UnTrack(obj.cast());
        clear(obj);
        let free = ffi::PyType_GetSlot(tp, ffi::Py_tp_free);
        let free: ffi::freefunc = std::mem::transmute(free);
        free(obj.cast());
        ffi::Py_DECREF(tp.cast());
    }
}

/// Makes the base class `name` whose attribute `attr` is the value, with `_quat_out`
/// when `with_out` (the rotation base).
fn make_type(
    py: Python<'_>,
    name: &'static std::ffi::CStr,
    attr: &'static std::ffi::CStr,
    doc: &'static std::ffi::CStr,
    with_out: bool,
) -> PyResult<Py<PyType>> {
    let end = ffi::PyGetSetDef { name: std::ptr::null(), get: None, set: None, doc: std::ptr::null(), closure: std::ptr::null_mut() };
    let out = ffi::PyGetSetDef {
        name: c"_quat_out".as_ptr(),
        get: Some(get_out),
        set: Some(set_out),
        doc: c"What as_quat returns in place of the stored quaternions, or None.".as_ptr(),
        closure: std::ptr::null_mut(),
    };
    let getset = Box::leak(Box::new([
        ffi::PyGetSetDef {
            name: attr.as_ptr(),
            get: Some(get),
            set: Some(set),
            doc: c"The stored quaternions, an array (..., 4).".as_ptr(),
            closure: attr.as_ptr() as *mut c_void,
        },
        if with_out { out } else { end },
        end,
    ]));
    let slots = Box::leak(Box::new([
        ffi::PyType_Slot { slot: ffi::Py_tp_dealloc, pfunc: dealloc as *mut c_void },
        ffi::PyType_Slot { slot: ffi::Py_tp_traverse, pfunc: traverse as *mut c_void },
        ffi::PyType_Slot { slot: ffi::Py_tp_clear, pfunc: clear as *mut c_void },
        ffi::PyType_Slot { slot: ffi::Py_tp_getset, pfunc: getset.as_mut_ptr().cast() },
        ffi::PyType_Slot { slot: ffi::Py_tp_doc, pfunc: doc.as_ptr() as *mut c_void },
        ffi::PyType_Slot { slot: 0, pfunc: std::ptr::null_mut() },
    ]));
    let spec = Box::leak(Box::new(ffi::PyType_Spec {
        name: name.as_ptr(),
        basicsize: std::mem::size_of::<Holder>() as c_int,
        itemsize: 0,
        flags: (ffi::Py_TPFLAGS_DEFAULT | ffi::Py_TPFLAGS_BASETYPE | ffi::Py_TPFLAGS_HAVE_GC) as _,
        slots: slots.as_mut_ptr(),
    }));
    // SAFETY: a complete spec whose parts live for the rest of the process.
    let t = unsafe { Bound::from_owned_ptr_or_err(py, ffi::PyType_FromSpec(spec))? };
    Ok(t.cast_into::<PyType>()?.unbind())
}

fn base_of(py: Python<'_>, cls: &Bound<'_, PyType>) -> Option<*mut ffi::PyTypeObject> {
    [&ROTATION_BASE, &QUATERNION_BASE].into_iter().filter_map(|c| c.get(py)).map(|t| t.bind(py).as_type_ptr()).find(|&b| {
        // SAFETY: both are live type objects.
        unsafe { ffi::PyType_IsSubtype(cls.as_type_ptr(), b) != 0 }
    })
}

/// A new, empty instance of `cls` (a subclass of one of the bases), as
/// `object.__new__(cls)`: `PyType_GenericAlloc` zeroes the fields and tracks it.
fn alloc<'py>(cls: &Bound<'py, PyType>) -> PyResult<Bound<'py, PyAny>> {
    if base_of(cls.py(), cls).is_none() {
        return Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "cls must be a subclass of rotkit's storage classes, got {}",
            cls.name()?
        )));
    }
    // SAFETY: `cls` is a live type object; a null return carries the Python error.
    unsafe { Bound::from_owned_ptr_or_err(cls.py(), ffi::PyType_GenericAlloc(cls.as_type_ptr(), 0)) }
}

/// A new instance of `cls` holding the array `value`.
pub fn with_array<'py>(cls: &Bound<'py, PyType>, value: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let obj = alloc(cls)?;
    // SAFETY: a fresh instance of a subclass of a base, so its layout starts with
    // `Holder`, and its field is null: the store takes over `value`'s reference.
    unsafe { (*holder(obj.as_ptr())).arr = value.into_ptr() };
    Ok(obj)
}

/// A new instance of `cls` holding one row inline.
pub fn with_row<'py>(cls: &Bound<'py, PyType>, row: Row) -> PyResult<Bound<'py, PyAny>> {
    let obj = alloc(cls)?;
    let (r, kind) = match row {
        Row::F32(r) => (r.map(f64::from), F32),
        Row::F64(r) => (r, F64),
    };
    // SAFETY: as in `with_array`.
    unsafe {
        let h = holder(obj.as_ptr());
        (*h).row = r;
        (*h).kind = kind;
    }
    Ok(obj)
}

/// The single row `obj` holds, when it is exactly of type `cls` (a subclass of a
/// base) and holds one row: inline, or as exactly a `numpy.ndarray` of shape `(4,)`,
/// native float32 or float64, C-contiguous and aligned. `None` for anything else.
///
/// An array is read through its fields rather than rust-numpy's checked casts, which
/// look up NumPy's type and compare dtypes by casting rules (most of a single
/// product's cost).
pub fn single_row(cls: &Bound<'_, PyType>, ndarray: &Bound<'_, PyType>, obj: &Bound<'_, PyAny>) -> Option<Row> {
    if !obj.get_type().is(cls) {
        return None;
    }
    // SAFETY: `cls` was made a subclass of a base by `_install_method`'s check, so the
    // instance's layout starts with `Holder`; read with the GIL held.
    let (arr, row, kind) = unsafe {
        let h = holder(obj.as_ptr());
        ((*h).arr, (*h).row, (*h).kind)
    };
    if arr.is_null() {
        return match kind {
            F64 => Some(Row::F64(row)),
            F32 => Some(Row::F32(row.map(|x| x as f32))),
            _ => None,
        };
    }
    // SAFETY: a live reference held by `obj`, borrowed while `obj` is alive.
    one_array::<4>(ndarray, &unsafe { Bound::from_borrowed_ptr(obj.py(), arr) })
}

/// The `K` numbers of `a` when it is exactly a `numpy.ndarray` of shape `(K,)`, native
/// float32 or float64, C-contiguous and aligned; `None` otherwise.
///
/// Read through the array's fields rather than rust-numpy's checked casts, which look
/// up NumPy's type and compare dtypes by casting rules (most of a single product's cost).
pub fn one_array<const K: usize>(ndarray: &Bound<'_, PyType>, a: &Bound<'_, PyAny>) -> Option<Vals<K>> {
    use numpy::npyffi::{NPY_ARRAY_ALIGNED, NPY_ARRAY_C_CONTIGUOUS, NPY_TYPES};
    use numpy::{PyArrayDescrMethods, PyUntypedArray, PyUntypedArrayMethods};
    if !a.get_type().is(ndarray) {
        return None;
    }
    // SAFETY: `a` is exactly a numpy.ndarray (checked above).
    let a = unsafe { a.cast_unchecked::<PyUntypedArray>() };
    // SAFETY: a live array object; its fields are read with the GIL held.
    let flags = unsafe { (*a.as_array_ptr()).fields.flags };
    let want = NPY_ARRAY_C_CONTIGUOUS | NPY_ARRAY_ALIGNED;
    if a.ndim() != 1 || a.shape()[0] != K || flags & want != want {
        return None;
    }
    let dt = a.dtype();
    if dt.is_native_byteorder() != Some(true) {
        return None;
    }
    // SAFETY: K contiguous, aligned elements of the type `type_num` names, copied at
    // once with the GIL held, so nothing writes them meanwhile.
    let data = unsafe { (*a.as_array_ptr()).fields.data };
    let num = dt.num();
    if num == NPY_TYPES::NPY_FLOAT as i32 {
        // SAFETY: `data` holds K float32 elements (the dtype just checked).
        let v = unsafe { *data.cast::<[f32; K]>() };
        return Some(Vals::F32(v));
    }
    if num == NPY_TYPES::NPY_DOUBLE as i32 {
        // SAFETY: `data` holds K float64 elements (the dtype just checked).
        let v = unsafe { *data.cast::<[f64; K]>() };
        return Some(Vals::F64(v));
    }
    None
}

/// A fresh array holding `row`: shape `(K,)`, or `(3, 3)` for `K = 9` (a matrix).
pub fn fresh_array<'py, T: Float, const K: usize>(py: Python<'py>, row: [T; K]) -> Bound<'py, PyAny> {
    use numpy::PyArrayDyn;
    let shape: &[usize] = if K == 9 { &[3, 3] } else { &[K] };
    // SAFETY: a fresh C-contiguous array of K elements, filled entirely before it is exposed.
    let out = unsafe { PyArrayDyn::<T>::new(py, shape, false) };
    // SAFETY: the array was made a line above and is not yet visible to Python.
    unsafe { out.as_slice_mut() }.expect("a fresh array is contiguous").copy_from_slice(&row);
    out.into_any()
}

/// Whether `cls` is a subclass of one of the bases.
pub fn is_holder(cls: &Bound<'_, PyType>) -> bool {
    base_of(cls.py(), cls).is_some()
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    let r = make_type(
        py,
        c"rotkit._rotkit._RotationBase",
        c"_quat",
        c"Storage of rotkit.Rotation: its quaternions (x, y, z, w), an array or one row inline.",
        true,
    )?;
    let q = make_type(
        py,
        c"rotkit._rotkit._QuaternionBase",
        c"_q",
        c"Storage of rotkit.Quaternion: its quaternions (w, x, y, z), an array or one row inline.",
        false,
    )?;
    m.add("_RotationBase", r.bind(py))?;
    m.add("_QuaternionBase", q.bind(py))?;
    let _ = ROTATION_BASE.set(py, r);
    let _ = QUATERNION_BASE.set(py, q);
    Ok(())
}
