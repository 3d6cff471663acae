"""batch.indices for many groups (alternating strips and fans: each block a group of its
own) builds each mode's element indices at once and puts them back in order: the same
array as building them group by group."""
import numpy as np
from hypothesis import given, settings, strategies as st

from fixedgl import batch

_MODES = [batch.POINTS, batch.LINES, batch.LINE_STRIP, batch.LINE_LOOP, batch.TRIANGLES, batch.TRIANGLE_STRIP,
          batch.TRIANGLE_FAN, batch.POLYGON, batch.QUADS, batch.QUAD_STRIP, batch.LINES_ADJ, batch.LINE_STRIP_ADJ,
          batch.TRIANGLES_ADJ, batch.TRIANGLE_STRIP_ADJ]


def _one_by_one(groups, flats):
    return np.concatenate([batch.element_indices(m, s, c, f) for (m, s, c), f in zip(groups, flats)])


@st.composite
def segments(draw):
    """Groups of one drawing class (as batch.assemble makes them), each of 1 to 3 runs."""
    cls = draw(st.sampled_from([0, 1, 2]))
    modes = [m for m in _MODES if batch.CLASS[m] == cls]
    groups, flats, at = [], [], 0
    for _ in range(draw(st.integers(batch.MANY_GROUPS, 40))):
        mode = draw(st.sampled_from(modes))
        per = batch._INDEPENDENT.get(mode, 1)
        starts, counts = [], []
        for _ in range(draw(st.integers(1, 3))):
            c = batch._MINIMUM[mode] + per * draw(st.integers(0, 5))
            at += draw(st.integers(0, 3))
            starts.append(at)
            counts.append(c)
            at += c
        groups.append((mode, starts, counts))
        flats.append(draw(st.booleans()))
    return groups, flats


@settings(max_examples=300, deadline=None)
@given(segments(), st.sampled_from(["list", True, False]))
def test_many_groups_as_one_by_one(seg, flat):
    groups, flats = seg
    flats = flats if flat == "list" else [flat] * len(groups)
    ours = batch.indices(groups, flats if flat == "list" else flat)
    ref = _one_by_one(groups, flats)
    assert ours.dtype == ref.dtype and ours.shape == ref.shape and (ours == ref).all()


def test_per_quad_split_one_by_one():
    """A group split per quad (an array: renderer.clipped_quads) takes the group-by-group path."""
    groups = [(batch.QUADS, [8 * k], [8]) for k in range(batch.MANY_GROUPS)]
    flats = [np.array([k & 1, 0], bool) for k in range(batch.MANY_GROUPS)]
    assert batch._interleaved(groups, flats) is None
    assert (batch.indices(groups, flats) == _one_by_one(groups, flats)).all()


def test_strips_and_fans():
    groups = [(batch.TRIANGLE_STRIP if k & 1 else batch.TRIANGLE_FAN, [4 * k], [4]) for k in range(1000)]
    ours = batch.indices(groups)
    assert ours.shape == (2000, 3) and (ours == _one_by_one(groups, [False] * 1000)).all()
