"""fastmat's matrix calls on Python floats are bit-identical to matrices.py's float32
numpy code (the path the differential tests against Mesa check), for any float32
matrix and arguments, including zeros of either sign, infinities and NaN."""
import numpy as np
from hypothesis import given, settings, strategies as st

from fixedgl import fastmat as fm
from fixedgl import matrices as mx

f32 = np.float32
floats = st.floats(width=32, allow_nan=True, allow_infinity=True)
nice = st.one_of(st.sampled_from([0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 90.0, -90.0, 45.0, 30.0]),
                 st.floats(-1e3, 1e3, width=32), floats)
angles = st.one_of(st.sampled_from([0.0, 90.0, -90.0, 180.0, 45.0, 13.0, 360.0, 1e30]), nice)


@st.composite
def matrices(draw):
    vals = draw(st.lists(nice, min_size=16, max_size=16))
    if draw(st.booleans()):       # affine (the usual modelview)
        vals[12:16] = draw(st.sampled_from([[0.0, 0.0, 0.0, 1.0], [-0.0, 0.0, -0.0, 1.0]]))
    return np.array(vals, f32).reshape(4, 4)


def same(t, ref):
    a = np.array(t, f32).reshape(4, 4)
    ref = np.asarray(ref, f32)
    # A NaN's sign bit is whichever operand's NaN the arithmetic kept (the compiler's choice,
    # as in CPython's own float ops): NaN matches NaN; every other value matches bit for bit.
    nan = np.isnan(a)
    assert (nan == np.isnan(ref)).all() and a[~nan].tobytes() == ref[~nan].tobytes(), (a, ref)


def _ref_translate(m, x, y, z):
    with np.errstate(all="ignore"):
        return mx.translated(m, x, y, z)


@settings(max_examples=400, deadline=None)
@given(matrices(), nice, nice, nice)
def test_translate(m, x, y, z):
    same(fm.translated(fm.from_array(m), x, y, z), _ref_translate(m, x, y, z))


@settings(max_examples=400, deadline=None)
@given(matrices(), nice, nice, nice)
def test_scale(m, x, y, z):
    with np.errstate(all="ignore"):
        ref = mx.scaled(m, x, y, z)
    same(fm.scaled(fm.from_array(m), x, y, z), ref)


@settings(max_examples=400, deadline=None)
@given(matrices(), matrices())
def test_mul(a, b):
    same(fm.mul(fm.from_array(a), fm.from_array(b)), mx.mul(a, b))


axes = st.one_of(st.sampled_from([(0, 0, 1), (0, 0, -1), (0, 1, 0), (0, -1, 0), (1, 0, 0), (-1, 0, 0),
                                  (0, 0, 2.5), (-0.0, 0.0, 1.0), (1, 1, 0), (1, 2, 3), (0, 0, 0)]),
                 st.tuples(nice, nice, nice))


@settings(max_examples=600, deadline=None)
@given(matrices(), angles, axes)
def test_rotate(m, angle, axis):
    r = mx.rotation(angle, *axis)
    ref = m if r is None else mx.mul(m, r)
    same(fm.rotated(fm.from_array(m), angle, *axis), ref)


def test_column_major():
    m = np.arange(16, dtype=f32).reshape(4, 4)
    assert fm.column_major(fm.from_array(m)) == tuple(m.T.reshape(16).tolist())


@settings(max_examples=200, deadline=None)
@given(matrices(), matrices())
def test_mul_slow_path(a, b):
    """The step-by-step product (taken where a value leaves float32's range) is the same."""
    same(fm._mul_slow(fm.from_array(a), fm.from_array(b)), mx.mul(a, b))


@settings(max_examples=400, deadline=None)
@given(matrices())
def test_normal_matrix(m):
    from fixedgl.lighting import _normal_matrix
    fast = fm.normal_matrix(fm.from_array(m))
    if fast is None:
        return
    ref = _normal_matrix(m)
    assert fast[0] == ref[0] and (fast[1] == ref[1] or fast[1] != fast[1] and ref[1] != ref[1]), (m, fast, ref)


@settings(max_examples=100, deadline=None)
@given(matrices())
def test_column_major_bytes(m):
    assert fm.column_major_bytes(fm.from_array(m)) == np.ascontiguousarray(m.T).tobytes()
