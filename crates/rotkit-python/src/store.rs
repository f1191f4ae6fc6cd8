//! The storage of `Rotation` and `Quaternion`: two `#[pyclass]` base classes,
//! `_RotationBase` and `_QuaternionBase`, whose instances hold an array `(..., 4)` or,
//! for a single value made here, its four numbers inline.
//!
//! Why inline: a NumPy array costs about 0.2 µs to create and free, most of the 0.5 µs
//! budget of `R1 * R2`. A product of two single rotations stores its row and makes no
//! array; the array appears the first time Python code reads `_quat` (or `_q`), and is
//! then kept next to the row, read-only, so that the row stays the value. Python code
//! in `python/rotkit` reads and writes `self._quat` as an attribute (a property here);
//! an array it sets is the value from then on.
//!
//! The single-value functions at the end (`rotation_mul1`, ...) are what the façade's
//! methods call first: given one rotation (one quaternion) each, they return the
//! result, computed by the same batch kernel on one row; for anything else they
//! return `None` and the method goes on to its general path. One method, one
//! docstring, in `python/rotkit`.

use crate::marshal::Float;
use numpy::{PyArray1, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::gc::PyVisit;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyTuple, PyType};
use pyo3::PyClass;
use pyo3::{intern, PyTraverseError};

/// One row of `K` numbers of either float type: a stored value (`K = 4`), or a vector
/// handed to a single-value method.
#[derive(Clone, Copy)]
pub enum Vals<const K: usize> {
    F32([f32; K]),
    F64([f64; K]),
}
/// One stored row.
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

/// What an instance holds.
enum Held {
    /// Nothing yet (made by `__new__`, before `__init__` or `__setstate__`).
    Empty,
    /// One row, and the read-only array made from it once Python asked for one.
    Row(Row, Option<Py<PyAny>>),
    /// An array `(..., 4)` set by Python code: the value.
    Array(Py<PyAny>),
}

impl Held {
    /// The array, made from the row (read-only) the first time.
    fn array(&mut self, py: Python<'_>, name: &str) -> PyResult<Py<PyAny>> {
        match self {
            Held::Empty => Err(pyo3::exceptions::PyAttributeError::new_err(name.to_string())),
            Held::Array(a) => Ok(a.clone_ref(py)),
            Held::Row(_, Some(a)) => Ok(a.clone_ref(py)),
            Held::Row(r, made) => {
                let a = match *r {
                    Vals::F32(v) => fresh_array::<f32, 4>(py, v),
                    Vals::F64(v) => fresh_array::<f64, 4>(py, v),
                };
                let a = read_only(a)?.unbind();
                *made = Some(a.clone_ref(py));
                Ok(a)
            }
        }
    }

    /// The single row, when there is one: inline, or an array set by Python that is
    /// exactly a NumPy array of shape `(4,)`, float32 or float64.
    fn row(&self, py: Python<'_>) -> Option<Row> {
        match self {
            Held::Row(r, _) => Some(*r),
            Held::Array(a) => one_array::<4>(a.bind(py)),
            Held::Empty => None,
        }
    }

    fn set(&mut self, value: Option<Py<PyAny>>) {
        *self = match value {
            Some(a) => Held::Array(a),
            None => Held::Empty,
        };
    }

    fn traverse(&self, visit: &PyVisit<'_>) -> Result<(), PyTraverseError> {
        match self {
            Held::Array(a) | Held::Row(_, Some(a)) => visit.call(a),
            _ => Ok(()),
        }
    }
}

/// `a` with NumPy's `writeable` flag cleared (`a.flags.writeable = False`).
fn read_only(a: Bound<'_, PyAny>) -> PyResult<Bound<'_, PyAny>> {
    a.getattr(intern!(a.py(), "flags"))?.setattr(intern!(a.py(), "writeable"), false)?;
    Ok(a)
}

/// The storage of `rotkit.Rotation`: its quaternions (x, y, z, w), an array or one row
/// inline, and what `as_quat` returns in their place when they differ (`_quat_out`).
#[pyclass(subclass, module = "rotkit._rotkit", name = "_RotationBase")]
pub struct RotationBase {
    held: Held,
    /// Set by `from_quat` for float32 quaternions it stores as given (`so3_from_quat`).
    out: Option<Py<PyAny>>,
}

/// The storage of `rotkit.Quaternion`: its quaternions (w, x, y, z), an array or one
/// row inline.
#[pyclass(subclass, module = "rotkit._rotkit", name = "_QuaternionBase")]
pub struct QuaternionBase {
    held: Held,
}

#[pymethods]
impl RotationBase {
    /// An empty instance; the subclass's `__init__` (or `__setstate__`) fills it.
    #[new]
    #[pyo3(signature = (*_args, **_kwargs))]
    fn new(_args: &Bound<'_, PyTuple>, _kwargs: Option<&Bound<'_, PyDict>>) -> Self {
        RotationBase { held: Held::Empty, out: None }
    }

    /// The stored quaternions, an array (..., 4), x, y, z, w.
    #[getter(_quat)]
    fn get_quat(&mut self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        self.held.array(py, "_quat")
    }

    #[setter(_quat)]
    fn set_quat(&mut self, value: Option<Py<PyAny>>) {
        self.held.set(value);
    }

    /// What `as_quat` returns in place of the stored quaternions, or None.
    #[getter(_quat_out)]
    fn get_out(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.out.as_ref().map(|o| o.clone_ref(py))
    }

    #[setter(_quat_out)]
    fn set_out(&mut self, py: Python<'_>, value: Option<Py<PyAny>>) {
        self.out = value.filter(|v| !v.is_none(py));
    }

    fn __traverse__(&self, visit: PyVisit<'_>) -> Result<(), PyTraverseError> {
        self.held.traverse(&visit)?;
        if let Some(o) = &self.out {
            visit.call(o)?;
        }
        Ok(())
    }

    fn __clear__(&mut self) {
        self.held = Held::Empty;
        self.out = None;
    }
}

#[pymethods]
impl QuaternionBase {
    /// An empty instance; the subclass's `__init__` (or unpickling) fills it.
    #[new]
    #[pyo3(signature = (*_args, **_kwargs))]
    fn new(_args: &Bound<'_, PyTuple>, _kwargs: Option<&Bound<'_, PyDict>>) -> Self {
        QuaternionBase { held: Held::Empty }
    }

    /// The stored quaternions, an array (..., 4), w, x, y, z.
    #[getter(_q)]
    fn get_q(&mut self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        self.held.array(py, "_q")
    }

    #[setter(_q)]
    fn set_q(&mut self, value: Option<Py<PyAny>>) {
        self.held.set(value);
    }

    fn __traverse__(&self, visit: PyVisit<'_>) -> Result<(), PyTraverseError> {
        self.held.traverse(&visit)
    }

    fn __clear__(&mut self) {
        self.held = Held::Empty;
    }
}

/// Sets the `_quat_out` of a rotation made by [`rotation_of`].
pub fn set_out_array(obj: &Bound<'_, PyAny>, value: Bound<'_, PyAny>) -> PyResult<()> {
    obj.cast::<RotationBase>()?.borrow_mut().out = Some(value.unbind());
    Ok(())
}

/// `cls.__new__(cls)`: an empty instance of `cls`, which must subclass one of the bases.
///
/// Through the type's `tp_new` slot (PyO3's constructor of the base, which subclasses
/// inherit) rather than by looking up and calling `__new__`: the lookup, the bound
/// method and the checks of `tp_new_wrapper` took 0.15 µs of the 0.30 µs of a single
/// product in the extension, measured; the slot call takes 0.05.
fn blank<'py>(cls: &Bound<'py, PyType>) -> PyResult<Bound<'py, PyAny>> {
    let py = cls.py();
    let args = PyTuple::empty(py);
    // SAFETY: `PyType_GetSlot` reads the slot of a live type object (the GIL is held);
    // every type has `tp_new` set or null, and a non-null one has the `newfunc`
    // signature, called here as `type.__call__` would, with a tuple of arguments and
    // no keywords. The result is a new reference or null with an exception set.
    unsafe {
        let slot = pyo3::ffi::PyType_GetSlot(cls.as_type_ptr(), pyo3::ffi::Py_tp_new);
        if slot.is_null() {
            return Err(pyo3::exceptions::PyTypeError::new_err("cls has no __new__"));
        }
        let new: pyo3::ffi::newfunc = std::mem::transmute(slot);
        Bound::from_owned_ptr_or_err(py, new(cls.as_type_ptr(), args.as_ptr(), std::ptr::null_mut()))
    }
}

/// `a` as an array when it is exactly a `numpy.ndarray`, not a subclass (whose
/// indexing or arithmetic may differ): what the single-value paths read.
pub fn exact_array<'a, 'py>(a: &'a Bound<'py, PyAny>) -> Option<&'a Bound<'py, PyUntypedArray>> {
    if !a.get_type().is(a.py().get_type::<PyUntypedArray>()) {
        return None;
    }
    a.cast::<PyUntypedArray>().ok()
}

/// The `K` numbers of `a` when it is exactly a `numpy.ndarray` (not a subclass) of
/// shape `(K,)`, float32 or float64; `None` otherwise.
pub fn one_array<const K: usize>(a: &Bound<'_, PyAny>) -> Option<Vals<K>> {
    // A copy (`to_vec`, contiguous arrays only) rather than a borrow: rust-numpy's borrow
    // tracking would cost more than the rest of a single product.
    fn read<T: Float, const K: usize>(a: &Bound<'_, PyAny>) -> Option<[T; K]> {
        a.cast::<PyArray1<T>>().ok()?.to_vec().ok()?.try_into().ok()
    }
    if exact_array(a)?.ndim() != 1 {
        return None;
    }
    read::<f64, K>(a).map(Vals::F64).or_else(|| read::<f32, K>(a).map(Vals::F32))
}

/// A fresh array holding `row`: shape `(K,)`, or `(3, 3)` for `K = 9` (a matrix).
pub fn fresh_array<'py, T: Float, const K: usize>(py: Python<'py>, row: [T; K]) -> Bound<'py, PyAny> {
    let a = PyArray1::from_slice(py, &row);
    if K == 9 {
        a.reshape([3, 3]).expect("9 numbers make a (3, 3) matrix").into_any()
    } else {
        a.into_any()
    }
}

// ------------------------------------------------------------------ single values

/// The row of a rotation holding one, and whether it has a `_quat_out`.
fn rotation_row(obj: &Bound<'_, PyAny>) -> Option<(Row, bool)> {
    let s = obj.cast::<RotationBase>().ok()?.try_borrow().ok()?;
    Some((s.held.row(obj.py())?, s.out.is_some()))
}

/// The row of a quaternion holding one.
fn quaternion_row(obj: &Bound<'_, PyAny>) -> Option<Row> {
    obj.cast::<QuaternionBase>().ok()?.try_borrow().ok()?.held.row(obj.py())
}

/// A new instance of `cls`, a subclass of the storage class `S`, holding `held`.
fn holding<'py, S>(cls: &Bound<'py, PyType>, held: Held) -> PyResult<Bound<'py, PyAny>>
where
    S: PyClass<Frozen = pyo3::pyclass::boolean_struct::False> + Holds,
{
    let obj = blank(cls)?;
    *obj.cast::<S>()?.borrow_mut().held_mut() = held;
    Ok(obj)
}

/// The storage classes: each holds a [`Held`].
trait Holds {
    fn held_mut(&mut self) -> &mut Held;
}
impl Holds for RotationBase {
    fn held_mut(&mut self) -> &mut Held {
        &mut self.held
    }
}
impl Holds for QuaternionBase {
    fn held_mut(&mut self) -> &mut Held {
        &mut self.held
    }
}

/// What a new instance holds for `value`, an array the caller has just made (so no one
/// else holds it): its row inline when it is one row, else the array.
fn held_of(value: Bound<'_, PyAny>) -> Held {
    match one_array::<4>(&value) {
        Some(r) => Held::Row(r, None),
        None => Held::Array(value.unbind()),
    }
}

/// A new rotation of class `cls` holding `value` ([`held_of`]).
pub fn rotation_of<'py>(cls: &Bound<'py, PyType>, value: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    holding::<RotationBase>(cls, held_of(value))
}

/// [`rotation_of`] for quaternions.
pub fn quaternion_of<'py>(cls: &Bound<'py, PyType>, value: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    holding::<QuaternionBase>(cls, held_of(value))
}

/// Runs a batch kernel on one row.
fn one<T: Float, const I: usize, const O: usize>(k: impl FnOnce(&[[T; I]], &mut [[T; O]]), a: [T; I]) -> [T; O] {
    let mut o = [[T::zero(); O]];
    k(&[a], &mut o);
    o[0]
}

/// Runs a batch kernel of two operands on one row each.
fn one2<T: Float, const A: usize, const B: usize, const O: usize>(
    k: impl FnOnce(&[[T; A]], &[[T; B]], &mut [[T; O]]),
    a: [T; A],
    b: [T; B],
) -> [T; O] {
    one(|a, o| k(a, &[b], o), a)
}

/// `$e` with `$q` the numbers of a row and `$t` their type.
macro_rules! on_row {
    ($row:expr, |$q:ident: [$t:ident]| $e:expr) => {
        match $row {
            Vals::F32($q) => {
                type $t = f32;
                $e
            }
            Vals::F64($q) => {
                type $t = f64;
                $e
            }
        }
    };
}

/// `Some($e)` for two rows of the same type, else `None` (mixed types promote on the
/// general path).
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

use rotkit::batch::quat::{conj_wxyz, mul_wxyz};
use rotkit::batch::so3;

/// `a * b` for one rotation each: the composition, a new `cls` (the class results
/// take: `Rotation`, also for subclasses, as scipy), inline; else None.
#[pyfunction]
fn rotation_mul1<'py>(a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>, cls: &Bound<'py, PyType>) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some((x, _)), Some((y, _))) = (rotation_row(a), rotation_row(b)) else { return Ok(None) };
    on_pair!(x, y, |x, y: [T]| Row::from(one2(so3::compose::<T>, x, y)))
        .map(|r| holding::<RotationBase>(cls, Held::Row(r, None)))
        .transpose()
}

/// `a.inv()` for one rotation without a `_quat_out`, a new `cls`; else None.
#[pyfunction]
fn rotation_inv1<'py>(a: &Bound<'py, PyAny>, cls: &Bound<'py, PyType>) -> PyResult<Option<Bound<'py, PyAny>>> {
    match rotation_row(a) {
        Some((r, false)) => {
            holding::<RotationBase>(cls, Held::Row(on_row!(r, |q: [T]| Row::from(one(so3::inverse::<T>, q))), None)).map(Some)
        }
        _ => Ok(None),
    }
}

/// `a.as_quat(canonical, scalar_first=...)` for one rotation without a `_quat_out`; else None.
#[pyfunction]
fn rotation_as_quat1<'py>(
    a: &Bound<'py, PyAny>,
    canonical: &Bound<'py, PyAny>,
    scalar_first: &Bound<'py, PyAny>,
) -> Option<Bound<'py, PyAny>> {
    let py = a.py();
    let (canonical, scalar_first) = (canonical.cast_exact::<PyBool>().ok()?.is_true(), scalar_first.cast_exact::<PyBool>().ok()?.is_true());
    match rotation_row(a)? {
        (r, false) => Some(on_row!(r, |q: [T]| fresh_array::<T, 4>(py, one(|i, o| so3::to_quat::<T>(i, canonical, scalar_first, o), q)))),
        _ => None,
    }
}

/// `a.as_matrix()` for one rotation: a (3, 3) array; else None.
#[pyfunction]
fn rotation_as_matrix1<'py>(a: &Bound<'py, PyAny>) -> Option<Bound<'py, PyAny>> {
    let (r, _) = rotation_row(a)?;
    Some(on_row!(r, |q: [T]| fresh_array::<T, 9>(a.py(), one(so3::to_matrix::<T>, q))))
}

/// `a.as_rotvec()` (radians) for one rotation; else None.
#[pyfunction]
fn rotation_as_rotvec1<'py>(a: &Bound<'py, PyAny>) -> Option<Bound<'py, PyAny>> {
    let (r, _) = rotation_row(a)?;
    Some(on_row!(r, |q: [T]| fresh_array::<T, 3>(a.py(), one(so3::to_rotvec::<T>, q))))
}

/// `a.apply(v, inverse)` for one rotation and one finite `(3,)` vector of its dtype;
/// else None (the general path raises the documented error for a bad vector).
#[pyfunction]
fn rotation_apply1<'py>(a: &Bound<'py, PyAny>, v: &Bound<'py, PyAny>, inverse: bool) -> Option<Bound<'py, PyAny>> {
    let ((r, _), v) = (rotation_row(a)?, one_array::<3>(v)?);
    on_pair!(r, v, |q, v: [T]| {
        let mut ok = false;
        let w = one2(|q, v, o| ok = so3::apply(q, v, inverse, o).is_ok(), q, v);
        ok.then(|| fresh_array::<T, 3>(a.py(), w))
    })
    .flatten()
}

/// `a.slerp(b, t)` for one rotation each of the same dtype and a finite Python float; else None.
#[pyfunction]
fn rotation_slerp1<'py>(
    a: &Bound<'py, PyAny>,
    b: &Bound<'py, PyAny>,
    t: &Bound<'py, PyAny>,
    cls: &Bound<'py, PyType>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some((x, _)), Some((y, _)), Ok(t)) = (rotation_row(a), rotation_row(b), t.cast_exact::<PyFloat>()) else { return Ok(None) };
    let t = t.value();
    if !t.is_finite() {
        return Ok(None);
    }
    on_pair!(x, y, |x, y: [T]| Row::from(one2(|x, y, o| so3::slerp(x, y, &[t as T], o), x, y)))
        .map(|r| holding::<RotationBase>(cls, Held::Row(r, None)))
        .transpose()
}

/// `p * q` for one quaternion each: the Hamilton product, inline; else None.
#[pyfunction]
fn quaternion_mul1<'py>(a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>, cls: &Bound<'py, PyType>) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(x), Some(y)) = (quaternion_row(a), quaternion_row(b)) else { return Ok(None) };
    on_pair!(x, y, |x, y: [T]| Row::from(one2(mul_wxyz::<T>, x, y))).map(|r| holding::<QuaternionBase>(cls, Held::Row(r, None))).transpose()
}

/// `q.conj()` for one quaternion, inline; else None.
#[pyfunction]
fn quaternion_conj1<'py>(a: &Bound<'py, PyAny>, cls: &Bound<'py, PyType>) -> PyResult<Option<Bound<'py, PyAny>>> {
    match quaternion_row(a) {
        Some(r) => holding::<QuaternionBase>(cls, Held::Row(on_row!(r, |q: [T]| Row::from(one(conj_wxyz::<T>, q))), None)).map(Some),
        None => Ok(None),
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<RotationBase>()?;
    m.add_class::<QuaternionBase>()?;
    m.add_function(wrap_pyfunction!(rotation_mul1, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_inv1, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_as_quat1, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_as_matrix1, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_as_rotvec1, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_apply1, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_slerp1, m)?)?;
    m.add_function(wrap_pyfunction!(quaternion_mul1, m)?)?;
    m.add_function(wrap_pyfunction!(quaternion_conj1, m)?)?;
    Ok(())
}
