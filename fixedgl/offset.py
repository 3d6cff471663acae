"""Polygon offset of GL_LINE and GL_POINT polygons (GL_POLYGON_OFFSET_LINE / _POINT),
as Mesa's draw module applies it (draw_pipe_offset.c) before it breaks triangles into
edges or points: per triangle, in window coordinates and float32,
  e = v0 - v2, f = v1 - v2, det = ex * fy - ey * fx (the cull stage's),
  dzdx = |(ey * fz - ez * fy) / det|, dzdy = |(ez * fx - ex * fz) / det|,
  offset = float(units * mrd * 2) + max(dzdx, dzdy) * factor,
with mrd = 1 / (2^24 - 1) for the 24-bit depth buffer (util_get_depth_format_mrd); each
of the triangle's vertices gets z = saturate(z + offset). The renderer draws copies
of the vertices with that window z (a_zwin), one set per triangle.

Mesa decides whether to offset once per draw, by the first triangle's face (offset_first_tri);
that is followed where both faces have the same mode; mixed modes with a line or point
offset on raise (check_drawable).
"""
import numpy as np

from .enums import GL

f32 = np.float32
OFFSET_LINE, OFFSET_POINT = GL["GL_POLYGON_OFFSET_LINE"], GL["GL_POLYGON_OFFSET_POINT"]
_LINE, _POINT = GL["GL_LINE"], GL["GL_POINT"]
MRD = 1.0 / 16777215.0


def wanted(state, mode):
    """Whether triangles drawn in this polygon mode are offset."""
    return (mode == _LINE and state.caps[OFFSET_LINE]) or (mode == _POINT and state.caps[OFFSET_POINT])


def window_z(state, clip):
    """Window z as Mesa's viewport transform computes it (float32)."""
    n, f = state.frag.depth_range
    with np.errstate(all="ignore"):
        return clip[:, 2] * (f32(1) / clip[:, 3]) * f32((f - n) / 2) + f32((n + f) / 2)


def triangle_offsets(state, x, y, z, tris):
    """Per triangle (indices into x, y, z: window coordinates), the z offset."""
    factor, units = state.frag.offset
    a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
    with np.errstate(all="ignore"):
        ex, ey, ez = x[a] - x[c], y[a] - y[c], z[a] - z[c]
        fx, fy, fz = x[b] - x[c], y[b] - y[c], z[b] - z[c]
        det = ex * fy - ey * fx
        inv = f32(1) / det
        dzdx = np.abs((ey * fz - ez * fy) * inv)
        dzdy = np.abs((ez * fx - ex * fz) * inv)
        mult = np.where(dzdx > dzdy, dzdx, dzdy) * f32(factor)     # C's MAX2: NaN picks the second
        return f32(units * MRD * 2) + mult


def saturate(v):
    """Mesa's SATURATE; a NaN z (a zero-area triangle's offset) is kept by it, and
    llvmpipe's depth stage then takes it as 0."""
    v = np.clip(v, f32(0), f32(1)).astype(f32)
    v[np.isnan(v)] = 0
    return v
