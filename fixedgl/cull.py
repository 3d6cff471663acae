"""Retained triangles against the view volume, so llvmpipe does less for the same pixels.

llvmpipe's draw module shades every vertex a draw uses, and sends each piece of a draw
(a vsplit segment, about 1000 indices) through its per-triangle pipeline when any vertex
in it needs clipping, where a piece with none goes straight to triangle setup. A floor
seen from above has triangles off screen everywhere along its rows, so all of it takes
the slow path, for Mesa's fixed function as for the same draws here.

For geometry kept in GPU buffers (lists, arrays, a batch drawn again), the triangles of
a draw are grouped in blocks of BLOCK consecutive ones with their bounding boxes. Under
each MVP a block wholly outside one plane of the view volume is left out (clipping
would remove all of it), and the rest is drawn as the sub-draws of one
glMultiDrawElements: runs of blocks that cannot need clipping apart from runs that may.
The triangles drawn keep their order, and a triangle that needs no clipping is set up
from the same vertices on either path, so the pixels are the same
(tests/test_cull.py). `fixedgl.hint(frustum=False)` leaves no triangle out.
"""
import numpy as np

BLOCK = 32              # triangles per block
MIN_TRIANGLES = 512     # smaller draws are drawn whole
# a plane's margin, relative to the sizes of the terms summed: far above float32 rounding
_MARGIN = 1e-5
_LARGE = 1e30           # clip coordinates beyond this may overflow float32: never left out


# the six planes of the view volume as rows of P x MV: s * clip[axis] - clip[w] > 0 outside
_AXES = np.array([0, 0, 1, 1, 2, 2])
_SIGNS = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])


class Blocks:
    """The blocks of one draw's triangle indices (3 per triangle) into positions (n, 4)
    whose w is 1; `runs(mvp)` gives what to draw under an MVP."""

    def __init__(self, pos, idx):
        idx = np.asarray(idx).reshape(-1)
        self.count = len(idx)
        n = self.blocks = -(-len(idx) // (3 * BLOCK))
        padded = np.concatenate([idx, np.repeat(idx[-1:], n * 3 * BLOCK - len(idx))])
        p = np.ascontiguousarray(pos[:, :3], np.float32)[padded].reshape(n, 3 * BLOCK, 3)
        lo, hi = p.min(1).astype(np.float64), p.max(1).astype(np.float64)
        with np.errstate(invalid="ignore", over="ignore"):
            self.centre = np.concatenate([(lo + hi) * 0.5, np.ones((n, 1))], 1)     # (n, 4)
            self.extent = (hi - lo) * 0.5                                            # (n, 3)
            # the largest |x|, |y|, |z| (and w) of any vertex: the rounding margin's scale
            self.size = np.r_[np.maximum(np.abs(lo), np.abs(hi)).max(0), 1.0]
            lo, hi = lo.min(0, keepdims=True), hi.max(0, keepdims=True)
            self.whole = (np.concatenate([(lo + hi) * 0.5, [[1.0]]], 1), (hi - lo) * 0.5)   # all of it
        self.kept = None        # (MVP tuple, runs) of the last call
        self.left_out = 0       # blocks left out at the last call (tests read it)

    def runs(self, mvp):
        """None to draw all indices in one draw, else (byte offsets, counts) of the runs to
        draw (pointer-sized and int32 arrays; none when every block is outside)."""
        if self.kept is not None and self.kept[0] == mvp.t:
            return self.kept[1]
        m = mvp.array.astype(np.float64)
        planes = _SIGNS[:, None] * m[_AXES] - m[3]          # (6, 4)
        # the GPU's float32 sums round by the size of the terms of both rows summed
        terms = np.abs(m) @ self.size
        eps = _MARGIN * (terms[_AXES] + terms[3])
        far = not terms.max() < _LARGE
        drop, inside = _classify(*self.whole, planes, eps, far)     # all of it first: mostly in view
        if inside[0] or drop[0]:
            self.left_out = self.blocks if drop[0] else 0
            out = None if inside[0] else (np.zeros(0, np.intp), np.zeros(0, np.int32))
            self.kept = (mvp.t, out)
            return out
        drop, inside = _classify(self.centre, self.extent, planes, eps, far)
        self.left_out = int(drop.sum())
        if not drop.any() and (inside.all() or not inside.any()):
            out = None
        else:
            kind = np.where(drop, 0, np.where(inside, 1, 2)).astype(np.int8)
            edges = np.flatnonzero(np.diff(kind)) + 1
            starts, ends = np.r_[0, edges], np.r_[edges, self.blocks]
            keep = kind[starts] != 0
            starts, ends = starts[keep] * 3 * BLOCK, np.minimum(ends[keep] * 3 * BLOCK, self.count)
            out = (starts.astype(np.intp) * 4, (ends - starts).astype(np.int32))
        self.kept = (mvp.t, out)
        return out


def _classify(centre, extent, planes, eps, far):
    """Per box: (wholly outside one plane, inside all planes), both beyond the margin eps;
    far: coordinates that may overflow float32, never left out."""
    with np.errstate(invalid="ignore", over="ignore"):
        mid = centre @ planes.T                             # (n, 6): at the box's centre
        reach = extent @ np.abs(planes[:, :3]).T            # how far it varies over the box
        drop = np.zeros(len(mid), bool) if far else (mid - reach > eps).any(1)
        return drop, (mid + reach < -eps).all(1)


def blocks(pos, idx):
    """Blocks for a draw of triangle indices into GPU positions, or None where they do
    not apply: a small draw, or positions with w other than 1."""
    if np.size(idx) < 3 * MIN_TRIANGLES or not (pos[:, 3] == 1.0).all():
        return None
    return Blocks(pos, idx)
