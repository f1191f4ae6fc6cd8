"""Issue 17, item 8: printing a Quaternion as NumPy prints, its components as numbers.

Expected strings come from the closed-form values of the quaternions and NumPy's
documented print options (``precision`` digits after the point, trailing zeros dropped
in ``floatmode='maxprec'``; scientific below 1e-4 and from 1e8 unless ``suppress``;
``threshold``/``edgeitems`` summarization)."""

import math

import numpy as np
import pytest
import rotkit as rk

Q = rk.Quaternion

# NumPy's defaults: other tests (the docs tutorial's) change the global print options.
DEFAULTS = dict(precision=8, threshold=1000, edgeitems=3, linewidth=75, suppress=False, nanstr="nan", infstr="inf",
                floatmode="maxprec", sign="-", legacy=False)


@pytest.fixture(autouse=True)
def numpy_default_printoptions():
    with np.printoptions(**DEFAULTS):
        yield


def test_str_of_a_square_rounds_away_the_last_bits():
    # (1 + 2i + 3j + 4k)² = (1 − 29) + 2·1·(2i + 3j + 4k): exactly -28 + 4i + 6j + 8k.
    assert str(Q(1, 2, 3, 4) ** 2) == "-28 + 4i + 6j + 8k"
    # The same with the rounding made explicit (4.000000000000005 is 4 + 5 ulps).
    assert str(Q(-28, 4.000000000000005, 6.000000000000007, 8.00000000000001)) == "-28 + 4i + 6j + 8k"


def test_str_follows_the_precision_of_the_print_options():
    q = Q(1 / 3, -2 / 3, 0.5, 1)
    assert str(q) == "0.33333333 - 0.66666667i + 0.5j + 1k"
    with np.printoptions(precision=3):
        assert str(q) == "0.333 - 0.667i + 0.5j + 1k"
    # The context is left: back to the defaults.
    assert str(q) == "0.33333333 - 0.66666667i + 0.5j + 1k"


def test_str_follows_set_printoptions():
    np.set_printoptions(precision=2)  # undone by the fixture's context
    assert str(Q(math.pi, math.e, -math.sqrt(2), 0)) == "3.14 + 2.72i - 1.41j + 0k"


@pytest.mark.parametrize(
    "mode, want",
    [
        ("maxprec", "0.333 - 0.667i + 0.5j + 1k"),
        ("fixed", "0.333 - 0.667i + 0.500j + 1.000k"),
        ("maxprec_equal", "0.333 - 0.667i + 0.500j + 1.000k"),
        ("unique", "0.3333333333333333 - 0.6666666666666666i + 0.5j + 1k"),
    ],
)
def test_str_follows_the_floatmode(mode, want):
    with np.printoptions(precision=3, floatmode=mode):
        assert str(Q(1 / 3, -2 / 3, 0.5, 1)) == want


def test_maxprec_equal_pads_to_the_longest_component():
    with np.printoptions(floatmode="maxprec_equal"):
        assert str(Q(1, 2, 0.5, 0.25)) == "1.00 + 2.00i + 0.50j + 0.25k"
        assert str(Q(1, 2, 3, 4)) == "1 + 2i + 3j + 4k"


def test_tiny_and_huge_components_use_an_exponent_unless_suppressed():
    q = Q(1, 1e-20, -2.220446049250313e-16, 1e9)
    assert str(q) == "1 + 1e-20i - 2.22044605e-16j + 1e+09k"
    with np.printoptions(suppress=True):
        # A negative component that rounds to zero shows no minus sign.
        assert str(q) == "1 + 0i + 0j + 1000000000k"
    assert str(Q(0, 1e-4, 9.9999e7, 1e8)) == "0 + 0.0001i + 99999000j + 1e+08k"


def test_a_negative_scalar_part_and_negative_zero():
    assert str(Q(-0.5, 0, 0, 1)) == "-0.5 + 0i + 0j + 1k"
    assert str(Q(-0.0, -0.0, 0.0, -0.0)) == "0 + 0i + 0j + 0k"
    with np.printoptions(suppress=True):
        assert str(Q(-1e-12, 1, 1, 1)) == "0 + 1i + 1j + 1k"


def test_float32_components_print_their_own_shortest_digits():
    # float32(0.1) is 0.100000001490116…, float32(1/3) is 0.333333343267…
    q = Q(np.float32(0.1), np.float32(1 / 3), np.float32(0.5), np.float32(2))
    assert q.dtype == np.float32
    assert str(q) == "0.1 + 0.33333334i + 0.5j + 2k"


def test_nan_and_inf_use_the_print_options_names():
    q = Q(np.nan, -np.inf, np.inf, 1)
    assert str(q) == "nan - infi + infj + 1k"
    with np.printoptions(nanstr="NaN", infstr="Inf"):
        assert str(q) == "NaN - Infi + Infj + 1k"


def _element(k: int) -> str:
    """The k-th row of arange(4n).reshape(n, 4) as a quaternion: 4k + (4k+1)i + (4k+2)j + (4k+3)k."""
    return f"{4 * k} + {4 * k + 1}i + {4 * k + 2}j + {4 * k + 3}k"


def test_a_small_batch_prints_on_one_line():
    q = Q.from_wxyz(np.arange(8.0).reshape(2, 4))
    assert str(q) == f"[{_element(0)}, {_element(1)}]"


def test_a_batch_of_a_thousand_is_summarized():
    q = Q.from_wxyz(np.arange(4000.0).reshape(1000, 4))
    head = [_element(k) for k in (0, 1, 2)]
    tail = [_element(k) for k in (997, 998, 999)]
    want = "[" + ",\n ".join(head + ["..."] + tail) + "]"
    assert str(q) == want
    assert len(str(q)) < 200


def test_summarization_follows_threshold_and_edgeitems():
    q = Q.from_wxyz(np.arange(4000.0).reshape(1000, 4))
    with np.printoptions(threshold=4000):  # 4000 components: not more than the threshold
        s = str(q)
        assert "..." not in s
        assert s.count("k") == 1000
        assert s.splitlines()[500] == " " + _element(500) + ","
    with np.printoptions(edgeitems=1):  # short enough for one line
        assert str(q) == f"[{_element(0)}, ..., {_element(999)}]"


def test_a_small_batch_is_not_summarized_under_a_small_threshold_only_if_short():
    # 3 quaternions are 12 components: more than threshold=10, but not more than 2 * edgeitems.
    q = Q.from_wxyz(np.arange(12.0).reshape(3, 4))
    with np.printoptions(threshold=10, edgeitems=1):
        assert str(q) == f"[{_element(0)}, ..., {_element(2)}]"
    with np.printoptions(threshold=10, edgeitems=2):
        assert str(q) == f"[{_element(0)}, {_element(1)}, {_element(2)}]"


def test_a_two_dimensional_batch_nests_and_summarizes_each_axis():
    q = Q.from_wxyz(np.arange(40 * 30 * 4, dtype=float).reshape(40, 30, 4))
    with np.printoptions(linewidth=1000):
        lines = str(q).splitlines()
    # 3 + 3 rows of the first axis and the "..." between them, each row one line.
    assert len(lines) == 7
    assert lines[3] == " ...,"
    first = ", ".join([_element(k) for k in (0, 1, 2)] + ["..."] + [_element(k) for k in (27, 28, 29)])
    assert lines[0] == "[[" + first + "],"
    last = ", ".join([_element(39 * 30 + k) for k in (0, 1, 2)] + ["..."] + [_element(39 * 30 + k) for k in (27, 28, 29)])
    assert lines[-1] == " [" + last + "]]"


def test_a_row_longer_than_linewidth_puts_one_quaternion_a_line():
    q = Q.from_wxyz(np.arange(16.0).reshape(2, 2, 4))
    row0 = f"[{_element(0)}, {_element(1)}]"  # 38 characters, after "[" and before ","
    row1 = f"[{_element(2)}, {_element(3)}]"  # 42 characters, after " " and before "]"
    with np.printoptions(linewidth=44):
        assert str(q) == f"[{row0},\n {row1}]"
    with np.printoptions(linewidth=43):
        assert str(q) == f"[{row0},\n [{_element(2)},\n  {_element(3)}]]"
    with np.printoptions(linewidth=30):
        assert str(q) == f"[[{_element(0)},\n  {_element(1)}],\n [{_element(2)},\n  {_element(3)}]]"


def test_a_three_dimensional_batch_separates_blocks_by_a_blank_line():
    q = Q.from_wxyz(np.arange(2 * 1 * 1 * 4, dtype=float).reshape(2, 1, 1, 4))
    assert str(q) == f"[[[{_element(0)}]],\n\n [[{_element(1)}]]]"


def test_format_writes_exact_digits_whatever_the_print_options():
    q = Q(1 / 3, 0, 0, 4.000000000000005)
    with np.printoptions(precision=2):
        assert q.format() == "0.3333333333333333 + 0i + 0j + 4.000000000000005k"
        assert q.format(3) == "0.333 + 0.000i + 0.000j + 4.000k"


def test_repr_of_one_quaternion_is_exact():
    q = Q(1 / 3, 0, 0, 4.000000000000005)
    assert repr(q) == "Quaternion(0.3333333333333333, 0.0, 0.0, 4.000000000000005)"


def test_components_of_one_quaternion_are_python_floats():
    q = Q(1, 2, 3, 4)
    for c, want in zip((q.w, q.x, q.y, q.z, q.scalar), (1.0, 2.0, 3.0, 4.0, 1.0)):
        assert type(c) is float and c == want
    q32 = Q(np.float32(0.1), 0, 0, 0)
    assert type(q32.w) is float and q32.w == float(np.float32(0.1))


def test_components_of_a_batch_are_arrays():
    q = Q.from_wxyz(np.arange(24.0).reshape(2, 3, 4))
    for c, k in zip((q.w, q.x, q.y, q.z, q.scalar), (0, 1, 2, 3, 0)):
        assert isinstance(c, np.ndarray) and c.shape == (2, 3)
        np.testing.assert_array_equal(c, np.arange(24.0).reshape(2, 3, 4)[..., k])
    assert q.vector.shape == (2, 3, 3)


def test_abs_is_the_norm():
    a = abs(Q(1, 2, 3, 4))
    assert type(a) is float
    assert a == pytest.approx(math.sqrt(30), rel=1e-15)
    # No overflow: |3e200 + 4e200 i| = 5e200.
    assert abs(Q(3e200, 4e200, 0, 0)) == pytest.approx(5e200, rel=1e-15)
    b = abs(Q.from_wxyz([[3.0, 4.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0], [0.0, 0.0, 0.0, 0.0]]))
    assert isinstance(b, np.ndarray) and b.shape == (3,)
    np.testing.assert_allclose(b, [5.0, 2.0, 0.0], rtol=1e-15)
