"""GLUT shapes (freeglut 3.x) and GLU quadrics (Mesa libGLU 9.0) as vertex streams.

Pure numpy.  Every function returns a list of primitives ``(mode, positions,
normals, texcoords)``: the GL primitive enum, float32 (n,3) positions in the order
they reach GL, float32 (n,3) normals or None (no normal submitted: the current
normal applies) and float32 (n,2) texcoords or None.  Submitting each primitive
as one glBegin(mode)..glEnd in immediate mode renders what freeglut / libGLU
render.

Exactness: arithmetic follows the C sources step by step, in float32 where C uses
GLfloat and in float64 where C uses double (both libraries call the double
sin()/cos() on float angles; Python's math.sin is the same libm), so vertices
match the C values bit for bit on the same libm.  Nothing is cached here.

Known, deliberate deviations (the C behaviour is undefined or stateful):
- freeglut's teapot keeps the normals computed at the first size it was drawn
  with; here they are computed at ``normals_size`` (default: the requested size;
  the differences are float rounding only).
- libGLU reads uninitialised normal caches for GLU_FLAT with GLU_POINT /
  GLU_SILHOUETTE, and for the south-pole normal of a smooth gluSphere when
  stacks > slices; those use the GLU_SMOOTH values (resp. 0) here.
- A GLU vertex submitted before any normal in the call (gluSphere with GLU_FLAT:
  the north apex) inherits the caller's current normal: pass it as ``normal``
  (without it, the vertex gets the first normal the call sets).
"""

import functools
import json
import math
from importlib import resources

import numpy as np

from .enums import ENUMS
from .matrices import f32

__all__ = [
    "solid_teapot", "wire_teapot", "solid_cube", "wire_cube",
    "solid_sphere", "wire_sphere", "solid_cone", "wire_cone",
    "solid_torus", "wire_torus", "solid_cylinder", "wire_cylinder",
    "solid_octahedron", "wire_octahedron", "solid_tetrahedron", "wire_tetrahedron",
    "solid_icosahedron", "wire_icosahedron", "solid_dodecahedron", "wire_dodecahedron",
    "solid_rhombic_dodecahedron", "wire_rhombic_dodecahedron",
    "solid_sierpinski_sponge", "wire_sierpinski_sponge",
    "Quadric", "glu_sphere", "glu_cylinder", "glu_disk", "glu_partial_disk",
]

(GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
 GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON) = (ENUMS[n] for n in (
    "GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
    "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"))
(GLU_SMOOTH, GLU_FLAT, GLU_NONE, GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE, GLU_OUTSIDE,
 GLU_INSIDE) = (ENUMS["GLU_" + n] for n in (
    "SMOOTH", "FLAT", "NONE", "POINT", "LINE", "FILL", "SILHOUETTE", "OUTSIDE", "INSIDE"))

_PI = math.pi  # C's PI / M_PI as a double


def _prim(mode, pos, nrm=None, tex=None):
    c = lambda a, k: None if a is None else np.ascontiguousarray(a, dtype=f32).reshape(-1, k)
    return (mode, c(pos, 3), c(nrm, 3), c(tex, 2))


def _dsincos(angles):
    """(double)sin/cos of float32 angles, exactly as libm computes them."""
    a = np.asarray(angles, dtype=f32).astype(np.float64).ravel()
    s = np.fromiter(map(math.sin, a), np.float64, a.size)
    c = np.fromiter(map(math.cos, a), np.float64, a.size)
    return s, c


# ---------------------------------------------------------------------------
# freeglut: shared helpers

def _circle_table(n, half):
    """fghCircleTable: size |n|+1 float tables; negative n runs clockwise."""
    size = abs(n)
    angle = f32(f32(1 if half else 2) * f32(_PI)) / f32(n if n else 1)
    s, c = _dsincos(angle * np.arange(1, size, dtype=f32))  # sin(angle*i), float product
    sint = np.empty(size + 1, f32)
    cost = np.empty(size + 1, f32)
    sint[0], cost[0] = 0.0, 1.0
    sint[1:size], cost[1:size] = s, c
    sint[size], cost[size] = (0.0, -1.0) if half else (0.0, 1.0)
    return sint, cost


def _strips(verts, norms, a, b):
    """One GL_TRIANGLE_STRIP per row: a[k,0],b[k,0],a[k,1],b[k,1],..., closed with column 0."""
    a = np.concatenate([a, a[:, :1]], axis=1)
    b = np.concatenate([b, b[:, :1]], axis=1)
    idx = np.stack([a, b], axis=2).reshape(a.shape[0], -1) & 0xFFFF  # GLushort indices
    return [_prim(GL_TRIANGLE_STRIP, verts[i], norms[i]) for i in idx]


def _indexed_prims(mode, verts, norms, idx_rows):
    return [_prim(mode, verts[i], norms[i]) for i in (np.asarray(idx_rows) & 0xFFFF)]


# ---------------------------------------------------------------------------
# freeglut: sphere, cone, cylinder, torus (fg_geometry.c)

def _sphere_mesh(radius, slices, stacks):
    r = f32(radius)
    s1, c1 = _circle_table(-slices, False)
    s2, c2 = _circle_table(stacks, True)
    x = c1[None, :slices] * s2[1:stacks, None]
    y = s1[None, :slices] * s2[1:stacks, None]
    z = np.broadcast_to(c2[1:stacks, None], x.shape)
    ring = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    verts = np.concatenate([[[0, 0, r]], ring * r, [[0, 0, -r]]]).astype(f32)
    norms = np.concatenate([[[0, 0, 1]], ring, [[0, 0, -1]]]).astype(f32)
    return verts, norms


def _sphere(radius, slices, stacks, wire):
    if slices <= 0 or stacks < 2:
        return []
    v, n = _sphere_mesh(radius, slices, stacks)
    nv, j = len(v), np.arange(slices)
    if wire:
        inner = 1 + j[:, None] + np.arange(stacks - 1)[None, :] * slices
        top, bot = np.zeros((slices, 1), int), np.full((slices, 1), nv - 1)
        loops = 1 + np.arange(stacks - 1)[:, None] * slices + j[None, :]
        return (_indexed_prims(GL_LINE_STRIP, v, n, np.hstack([top, inner, bot]))
                + _indexed_prims(GL_LINE_LOOP, v, n, loops))
    off = 1 + np.arange(stacks - 2)[:, None] * slices + j[None, :]
    a = np.vstack([j[None] + 1, off + slices, np.full((1, slices), nv - 1)])
    b = np.vstack([np.zeros((1, slices), int), off, 1 + (stacks - 2) * slices + j[None]])
    return _strips(v, n, a, b)


def solid_sphere(radius, slices, stacks):
    return _sphere(radius, slices, stacks, False)


def wire_sphere(radius, slices, stacks):
    return _sphere(radius, slices, stacks, True)


def _cone_mesh(base, height, slices, stacks):
    b, h = f32(base), f32(height)
    st = f32(stacks if stacks > 0 else 1)
    zstep, rstep = h / st, b / st
    L = math.sqrt(float(h * h + b * b))  # float sum, double sqrt
    cosn, sinn = f32(float(h) / L), f32(float(b) / L)
    s, c = _circle_table(-slices, False)
    s, c = s[:slices], c[:slices]
    z = np.empty(stacks + 1, f32)
    r = np.empty(stacks + 1, f32)
    z[0], r[0] = 0.0, b
    for i in range(stacks):  # float accumulation as in C
        z[i + 1], r[i + 1] = z[i] + zstep, r[i] - rstep
    zero = np.zeros(slices, f32)
    cap = np.stack([c * b, s * b, zero], -1)
    side = np.stack([c[None] * r[:, None], s[None] * r[:, None],
                     np.broadcast_to(z[:, None], (stacks + 1, slices))], -1).reshape(-1, 3)
    side_n = np.tile(np.stack([c * cosn, s * cosn, np.full(slices, sinn, f32)], -1), (stacks + 1, 1))
    verts = np.concatenate([[[0, 0, 0]], cap, side]).astype(f32)
    norms = np.concatenate([[[0, 0, -1]], np.tile([[0, 0, -1]], (slices, 1)), side_n]).astype(f32)
    return verts, norms


def _cone(base, height, slices, stacks, wire):
    if slices <= 0 or stacks < 1:
        return []
    v, n = _cone_mesh(base, height, slices, stacks)
    j = np.arange(slices)
    if wire:
        lines = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], -1).reshape(1, -1)
        loops = 1 + (np.arange(stacks)[:, None] + 1) * slices + j[None]
        return _indexed_prims(GL_LINES, v, n, lines) + _indexed_prims(GL_LINE_LOOP, v, n, loops)
    off = 1 + (np.arange(stacks)[:, None] + 1) * slices + j[None]
    a = np.vstack([np.zeros((1, slices), int), off])
    b = np.vstack([j[None] + 1, off + slices])
    return _strips(v, n, a, b)


def solid_cone(base, height, slices, stacks):
    return _cone(base, height, slices, stacks, False)


def wire_cone(base, height, slices, stacks):
    return _cone(base, height, slices, stacks, True)


def _cylinder_mesh(radius, height, slices, stacks):
    rad, h = f32(radius), f32(height)
    zstep = h / f32(stacks if stacks > 0 else 1)
    s, c = _circle_table(-slices, False)
    s, c = s[:slices], c[:slices]
    z = np.empty(stacks + 2, f32)
    z[0] = 0.0
    for i in range(stacks + 1):
        z[i + 1] = z[i] + zstep
    zlast = z[stacks + 1] - zstep  # C steps back once: not always == z[stacks]
    ring = lambda zz: np.stack([c * rad, s * rad, np.full(slices, zz, f32)], -1)
    side = np.concatenate([ring(z[i]) for i in range(stacks + 1)])
    flat = lambda nz: np.tile([[0, 0, nz]], (slices, 1))
    side_n = np.tile(np.stack([c, s, np.zeros(slices, f32)], -1), (stacks + 1, 1))
    verts = np.concatenate([[[0, 0, 0]], ring(f32(0)), side, ring(zlast), [[0, 0, h]]]).astype(f32)
    norms = np.concatenate([[[0, 0, -1]], flat(-1), side_n, flat(1), [[0, 0, 1]]]).astype(f32)
    return verts, norms


def _cylinder(radius, height, slices, stacks, wire):
    if slices <= 0 or stacks < 1:
        return []
    v, n = _cylinder_mesh(radius, height, slices, stacks)
    nv, j = len(v), np.arange(slices)
    if wire:
        lines = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], -1).reshape(1, -1)
        loops = 1 + (np.arange(stacks + 1)[:, None] + 1) * slices + j[None]
        return _indexed_prims(GL_LINES, v, n, lines) + _indexed_prims(GL_LINE_LOOP, v, n, loops)
    off = 1 + (np.arange(stacks)[:, None] + 1) * slices + j[None]
    last = 1 + (stacks + 2) * slices + j[None]
    a = np.vstack([np.zeros((1, slices), int), off, last])
    b = np.vstack([j[None] + 1, off + slices, np.full((1, slices), nv - 1)])
    return _strips(v, n, a, b)


def solid_cylinder(radius, height, slices, stacks):
    return _cylinder(radius, height, slices, stacks, False)


def wire_cylinder(radius, height, slices, stacks):
    return _cylinder(radius, height, slices, stacks, True)


def _torus_mesh(inner, outer, sides, rings):
    ir, orad = f32(inner), f32(outer)
    spsi, cpsi = _circle_table(rings, False)
    sphi, cphi = _circle_table(-sides, False)
    spsi, cpsi = spsi[:rings, None], cpsi[:rings, None]
    sphi, cphi = sphi[None, :sides], cphi[None, :sides]
    t = orad + cphi * ir
    shape = (rings, sides)
    verts = np.stack([cpsi * t, spsi * t, np.broadcast_to(sphi * ir, shape)], -1)
    norms = np.stack([cpsi * cphi, spsi * cphi, np.broadcast_to(sphi, shape)], -1)
    return verts.reshape(-1, 3), norms.reshape(-1, 3)  # index ring*sides + side


def _torus(inner, outer, sides, rings, wire):
    if sides < 2 or rings < 2:
        return []
    v, n = _torus_mesh(inner, outer, sides, rings)
    grid = np.arange(rings)[:, None] * sides + np.arange(sides)[None]  # [ring, side]
    if wire:
        return _indexed_prims(GL_LINE_LOOP, v, n, grid) + _indexed_prims(GL_LINE_LOOP, v, n, grid.T)
    a = grid.T  # one strip per side, running over the rings
    ioff = np.ones((sides, 1), int)
    ioff[-1] = -(sides - 1)
    return _strips(v, n, a, a + ioff)


def solid_torus(inner, outer, sides, rings):
    return _torus(inner, outer, sides, rings, False)


def wire_torus(inner, outer, sides, rings):
    return _torus(inner, outer, sides, rings, True)


# ---------------------------------------------------------------------------
# freeglut: polyhedra (fg_geometry.c tables)

_CUBE = dict(
    v=[.5, .5, .5, -.5, .5, .5, -.5, -.5, .5, .5, -.5, .5,
       .5, -.5, -.5, .5, .5, -.5, -.5, .5, -.5, -.5, -.5, -.5],
    n=[0, 0, 1, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0, 0, -1],
    vi=[0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5], edges=4)

_A, _B = 0.61803398875, 1.61803398875
_P, _Q = 0.525731112119, 0.850650808354
_DODECAHEDRON = dict(
    v=[0, _B, _A, -1, 1, 1, -_A, 0, _B, _A, 0, _B, 1, 1, 1, 0, _B, -_A, 1, 1, -1,
       _A, 0, -_B, -_A, 0, -_B, -1, 1, -1, 0, -_B, _A, 1, -1, 1, -1, -1, 1, 0, -_B, -_A,
       -1, -1, -1, 1, -1, -1, _B, -_A, 0, _B, _A, 0, -_B, _A, 0, -_B, -_A, 0],
    n=[0, _P, _Q, 0, _P, -_Q, 0, -_P, _Q, 0, -_P, -_Q, _Q, 0, _P, -_Q, 0, _P,
       _Q, 0, -_P, -_Q, 0, -_P, _P, _Q, 0, _P, -_Q, 0, -_P, _Q, 0, -_P, -_Q, 0],
    vi=[0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15,
        3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9,
        17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12], edges=5)

_ICOSAHEDRON = dict(
    v=[1.0, 0.0, 0.0, 0.447213595500, 0.894427191000, 0.0,
       0.447213595500, 0.276393202252, 0.850650808354, 0.447213595500, -0.723606797748, 0.525731112119,
       0.447213595500, -0.723606797748, -0.525731112119, 0.447213595500, 0.276393202252, -0.850650808354,
       -0.447213595500, -0.894427191000, 0.0, -0.447213595500, -0.276393202252, 0.850650808354,
       -0.447213595500, 0.723606797748, 0.525731112119, -0.447213595500, 0.723606797748, -0.525731112119,
       -0.447213595500, -0.276393202252, -0.850650808354, -1.0, 0.0, 0.0],
    n=[0.760845213037948, 0.470228201835026, 0.341640786498800,
       0.760845213036861, -0.179611190632978, 0.552786404500000,
       0.760845213033849, -0.581234022404097, 0.0,
       0.760845213036861, -0.179611190632978, -0.552786404500000,
       0.760845213037948, 0.470228201835026, -0.341640786498800,
       0.179611190628666, 0.760845213037948, 0.552786404498399,
       0.179611190634277, -0.290617011204044, 0.894427191000000,
       0.179611190633958, -0.940456403667806, 0.0,
       0.179611190634278, -0.290617011204044, -0.894427191000000,
       0.179611190628666, 0.760845213037948, -0.552786404498399,
       -0.179611190633958, 0.940456403667806, 0.0,
       -0.179611190634277, 0.290617011204044, 0.894427191000000,
       -0.179611190628666, -0.760845213037948, 0.552786404498399,
       -0.179611190628666, -0.760845213037948, -0.552786404498399,
       -0.179611190634277, 0.290617011204044, -0.894427191000000,
       -0.760845213036861, 0.179611190632978, -0.552786404500000,
       -0.760845213033849, 0.581234022404097, 0.0,
       -0.760845213036861, 0.179611190632978, 0.552786404500000,
       -0.760845213037948, -0.470228201835026, 0.341640786498800,
       -0.760845213037948, -0.470228201835026, -0.341640786498800],
    vi=[0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5,
        5, 9, 1, 1, 9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9,
        11, 7, 8, 11, 6, 7, 11, 10, 6], edges=3)

_S3 = 0.577350269189
_OCTAHEDRON = dict(
    v=[1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1],
    n=[_S3, _S3, _S3, _S3, _S3, -_S3, _S3, -_S3, _S3, _S3, -_S3, -_S3,
       -_S3, _S3, _S3, -_S3, _S3, -_S3, -_S3, -_S3, _S3, -_S3, -_S3, -_S3],
    vi=[0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4], edges=3)

_R, _H = 0.707106781187, 0.353553390594
_RHOMBIC = dict(
    v=[0, 0, 1, _R, 0, .5, 0, _R, .5, -_R, 0, .5, 0, -_R, .5, _R, _R, 0, -_R, _R, 0,
       -_R, -_R, 0, _R, -_R, 0, _R, 0, -.5, 0, _R, -.5, -_R, 0, -.5, 0, -_R, -.5, 0, 0, -1],
    n=[_H, _H, .5, -_H, _H, .5, -_H, -_H, .5, _H, -_H, .5, 0, 1, 0, -1, 0, 0,
       0, -1, 0, 1, 0, 0, _H, _H, -.5, -_H, _H, -.5, -_H, -_H, -.5, _H, -_H, -.5],
    vi=[0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3,
        7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9],
    edges=4)

_T1, _T2, _T3, _T4 = 0.333333333333, 0.942809041582, 0.471404520791, 0.816496580928
_TETRAHEDRON = dict(
    v=[1, 0, 0, -_T1, _T2, 0, -_T1, -_T3, _T4, -_T1, -_T3, -_T4],
    n=[-1, 0, 0, _T1, -_T2, 0, _T1, _T3, -_T4, _T1, _T3, _T4],
    vi=[1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2], edges=3)

# triangulation of quads / pentagons (freeglut's vert4Decomp / vert5Decomp)
_DECOMP = {4: [0, 1, 2, 0, 2, 3], 5: [0, 1, 2, 0, 2, 4, 4, 2, 3]}


def _face_arrays(shape):
    v = np.array(shape["v"], f32).reshape(-1, 3)
    vi = np.array(shape["vi"])
    return v[vi], np.repeat(np.array(shape["n"], f32).reshape(-1, 3), shape["edges"], axis=0)


def _polyhedron(verts, norms, edges, wire):
    """freeglut draws faces expanded per vertex: one GL_LINE_LOOP per face (wire),
    or GL_TRIANGLES (glDrawArrays, or glDrawElements after triangulating)."""
    nfaces = len(verts) // edges
    if wire:
        return [_prim(GL_LINE_LOOP, verts[k * edges:(k + 1) * edges], norms[k * edges:(k + 1) * edges])
                for k in range(nfaces)]
    if edges != 3:
        idx = (np.arange(nfaces)[:, None] * edges + np.array(_DECOMP[edges])[None]).ravel()
        verts, norms = verts[idx], norms[idx]
    return [_prim(GL_TRIANGLES, verts, norms)]


def _cube(size, wire):
    v, n = _face_arrays(_CUBE)
    s = f32(size)
    if s != f32(1):
        v = v * s
    return _polyhedron(v, n, 4, wire)


def solid_cube(size):
    return _cube(size, False)


def wire_cube(size):
    return _cube(size, True)


def _fixed(shape, wire):
    v, n = _face_arrays(shape)
    return _polyhedron(v, n, shape["edges"], wire)


def solid_dodecahedron():
    return _fixed(_DODECAHEDRON, False)


def wire_dodecahedron():
    return _fixed(_DODECAHEDRON, True)


def solid_icosahedron():
    return _fixed(_ICOSAHEDRON, False)


def wire_icosahedron():
    return _fixed(_ICOSAHEDRON, True)


def solid_octahedron():
    return _fixed(_OCTAHEDRON, False)


def wire_octahedron():
    return _fixed(_OCTAHEDRON, True)


def solid_rhombic_dodecahedron():
    return _fixed(_RHOMBIC, False)


def wire_rhombic_dodecahedron():
    return _fixed(_RHOMBIC, True)


def solid_tetrahedron():
    return _fixed(_TETRAHEDRON, False)


def wire_tetrahedron():
    return _fixed(_TETRAHEDRON, True)


def _sponge(levels, offset, scale, wire):
    if levels < 0:
        return []
    tv = np.array(_TETRAHEDRON["v"], f32).reshape(4, 3)
    offs = np.array(offset, np.float64).reshape(1, 3)  # C keeps offsets in double
    s = f32(scale)
    for _ in range(levels):  # tetrahedron i of each level goes to the corner tv[i]
        s = f32(s / f32(2))
        offs = (offs[:, None, :] + (s * tv)[None].astype(np.float64)).reshape(-1, 3)
    fv, fn = _face_arrays(_TETRAHEDRON)
    verts = (offs.astype(f32)[:, None, :] + s * fv[None]).reshape(-1, 3)
    norms = np.tile(fn, (len(offs), 1))
    return _polyhedron(verts, norms, 3, wire)


def solid_sierpinski_sponge(levels, offset, scale):
    return _sponge(levels, offset, scale, False)


def wire_sierpinski_sponge(levels, offset, scale):
    return _sponge(levels, offset, scale, True)


# ---------------------------------------------------------------------------
# freeglut: teapot (fg_teapot.c)

_TEAPOT_SOLID_N, _TEAPOT_WIRE_N = 8, 10


@functools.lru_cache(maxsize=1)
def _teapot_data():
    """The 10 input patches and 129 control points (constant input data)."""
    d = json.loads(resources.files("fixedgl.data").joinpath("newell_teapot.json").read_text())
    cp = np.array(d["control_points"], f32)
    patches = np.array(d["patches"], np.intp)
    cp.setflags(write=False)
    patches.setflags(write=False)
    return cp, patches


def _bernstein(n):
    """pregenBernstein: cubic Bernstein values and derivatives at x = s/(n-1), float32."""
    x = np.arange(n, dtype=f32) / f32(n - 1)
    ix = f32(1) - x
    ix2, x2 = ix * ix, x * x
    b0 = np.stack([ix * ix2, (f32(3) * x) * ix2, (f32(3) * x2) * ix, x * x2], -1)
    b1 = np.stack([f32(-3) * ix2, f32(3) * ix2 - (f32(6) * x) * ix,
                   (f32(6) * x) * ix - f32(3) * x2, f32(3) * x2], -1)
    return b0, b1


def _teapot_mesh(size, n):
    """Vertices and normals of the 32 patches, freeglut's order (patch, u row, v column)."""
    cpd, patches = _teapot_data()
    s = f32(size)
    # orientation baked into the control points: y up, spout to +x, centred
    pts = np.stack([(cpd[:, 0] * s) / f32(2),
                    ((cpd[:, 2] - f32(1.575)) * s) / f32(2),
                    (-cpd[:, 1] * s) / f32(2)], -1)
    cp = pts[patches].reshape(-1, 4, 4, 3)  # [patch, i(u), j(v), xyz]
    b0, b1 = _bernstein(n)
    z3 = np.zeros((len(cp), 4, n, 3), f32)
    v0, v1 = z3.copy(), z3.copy()  # sums over j, in C's order
    for j in range(4):
        v0 = v0 + b0[None, None, :, j, None] * cp[:, :, None, j, :]
        v1 = v1 + b1[None, None, :, j, None] * cp[:, :, None, j, :]
    z4 = np.zeros((len(cp), n, n, 3), f32)
    verts, tan1, tan2 = z4, z4.copy(), z4.copy()
    for i in range(4):
        verts = verts + b0[None, :, None, i, None] * v0[:, i, None]
        tan1 = tan1 + b0[None, :, None, i, None] * v1[:, i, None]
        tan2 = tan2 + b1[None, :, None, i, None] * v0[:, i, None]
    t1, t2 = np.moveaxis(tan1, -1, 0), np.moveaxis(tan2, -1, 0)
    nrm = np.stack([t1[1] * t2[2] - t1[2] * t2[1],
                    t1[2] * t2[0] - t1[0] * t2[2],
                    t1[0] * t2[1] - t1[1] * t2[0]], -1)
    with np.errstate(invalid="ignore", divide="ignore"):
        ln = np.sqrt(nrm[..., 0] * nrm[..., 0] + nrm[..., 1] * nrm[..., 1] + nrm[..., 2] * nrm[..., 2])
        nrm = nrm / ln[..., None]
    nrm[3, 0] = (0, 1, 0)   # lid top: first row degenerate, forced up
    nrm[5, 0] = (0, -1, 0)  # bottom centre: forced down
    out_v = [c for p in range(len(cp)) for c in _teapot_copies(verts[p], p)]
    out_n = [c for p in range(len(cp)) for c in _teapot_copies(nrm[p], p)]
    return np.concatenate(out_v).reshape(-1, 3), np.concatenate(out_n).reshape(-1, 3)


def _teapot_copies(a, p):
    x, y, z = a[..., 0], a[..., 1], a[..., 2]
    if p < 6:  # rim, body, lid, bottom: rotated to the other three quadrants
        return [a, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1), np.stack([-z, y, x], -1)]
    return [a, np.stack([x, y, -z], -1)[::-1]]  # handle, spout: mirrored, rows reversed


def _teapot_vn(size, n, normals_size):
    v, nrm = _teapot_mesh(size, n)
    if normals_size is not None and f32(normals_size) != f32(size):
        nrm = _teapot_mesh(normals_size, n)[1]
    return v, nrm


def solid_teapot(size, normals_size=None):
    """glutSolidTeapot: one GL_TRIANGLES list, clockwise seen from outside.

    freeglut computes the normals once, at the size of the first solid teapot the
    program draws; pass that size as ``normals_size`` to reproduce it exactly
    (default: ``size``)."""
    n = _TEAPOT_SOLID_N
    v, nrm = _teapot_vn(size, n, normals_size)
    npatch = len(v) // (n * n)
    r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    row1 = (r * n + c).ravel()
    row2 = row1 + n
    cell = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], -1).ravel()
    idx = (np.arange(npatch)[:, None] * (n * n) + cell[None]).ravel()
    g = np.arange(n, dtype=f32) / f32(n - 1)
    tex = np.tile(np.stack(np.meshgrid(g, g, indexing="ij"), -1).reshape(-1, 2), (npatch, 1))
    return [_prim(GL_TRIANGLES, v[idx], nrm[idx], tex[idx])]


def wire_teapot(size, normals_size=None):
    """glutWireTeapot: GL_LINE_STRIPs along u for every patch, then along v
    (``normals_size`` as for solid_teapot, for the first wire teapot drawn)."""
    n = _TEAPOT_WIRE_N
    v, nrm = _teapot_vn(size, n, normals_size)
    grid = np.arange(len(v)).reshape(-1, n, n)  # [patch, u, v]
    rows = np.concatenate([grid.transpose(0, 2, 1).reshape(-1, n), grid.reshape(-1, n)])
    return _indexed_prims(GL_LINE_STRIP, v, nrm, rows)


# ---------------------------------------------------------------------------
# GLU quadrics (libGLU src/libutil/quad.c)

class Quadric:
    """State of a GLUquadric (gluNewQuadric defaults)."""

    def __init__(self, draw_style=GLU_FILL, normals=GLU_SMOOTH, orientation=GLU_OUTSIDE, texture=False):
        self.draw_style = draw_style
        self.normals = normals
        self.orientation = orientation
        self.texture = bool(texture)

    def __repr__(self):
        return (f"Quadric(draw_style={self.draw_style}, normals={self.normals}, "
                f"orientation={self.orientation}, texture={self.texture})")


_CACHE_SIZE = 240


def _glu_mode(q):
    has_n = q.normals in (GLU_SMOOTH, GLU_FLAT)
    return has_n, q.normals == GLU_FLAT, q.orientation == GLU_OUTSIDE, bool(q.texture)


def _resolve_normals(prims, current=None):
    """NaN rows mean "no glNormal before this vertex": give them the current normal
    (the last one set; before the first one, the caller's ``current``, or when not
    given the first one set)."""
    valid = [p[2][~np.isnan(p[2][:, 0])] for p in prims if p[2] is not None]
    valid = [a for a in valid if len(a)]
    if not valid:
        return prims
    cur = valid[0][0] if current is None else np.asarray(current, f32)
    out = []
    for mode, pos, nrm, tex in prims:
        if nrm is not None and len(nrm):
            ok = ~np.isnan(nrm[:, 0])
            last = np.maximum.accumulate(np.where(ok, np.arange(len(nrm)), -1))
            filled = np.where((last >= 0)[:, None], nrm[np.maximum(last, 0)], cur)
            if ok.any():
                cur = nrm[ok][-1]
            nrm = filled.astype(f32)
        out.append((mode, pos, nrm, tex))
    return out


def _xyz(x, y, z):
    x, y, z = np.broadcast_arrays(np.asarray(x, f32), np.asarray(y, f32), np.asarray(z, f32))
    return np.stack([x, y, z], -1).reshape(-1, 3)


def _pairs(a, b):
    """Interleave two (n,k) arrays row by row: a0,b0,a1,b1,..."""
    return np.stack([a, b], 1).reshape(-1, a.shape[-1])


def _tex_s(i, slices):  # 1 - (float) i / slices
    return f32(1) - np.asarray(i, f32) / f32(slices)


def glu_cylinder(q, base, top, height, slices, stacks):
    base, top, height = float(base), float(top), float(height)
    slices, stacks = min(int(slices), _CACHE_SIZE - 1), int(stacks)
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        raise ValueError("GLU_INVALID_VALUE")
    dr = f32(base - top)
    length = f32(math.sqrt(float(dr * dr) + height * height))
    if length == 0.0:
        raise ValueError("GLU_INVALID_VALUE")
    has_n, flat, outside, tex = _glu_mode(q)
    sign = 1.0 if outside else -1.0
    zn = dr / length
    xy = float(f32(height / float(length)))

    i = np.arange(slices)
    sd, cd = _dsincos(f32(2 * _PI * i / slices))
    sin_c, cos_c = np.append(f32(sd), f32(sd[0])), np.append(f32(cd), f32(cd[0]))
    # normals at the vertices (cache2) and of the faces (cache3)
    n2 = np.stack([f32(sign * xy * sd), f32(sign * xy * cd)], -1)
    n2 = np.vstack([n2, n2[:1]])
    s3, c3 = _dsincos(f32(2 * _PI * (i - 0.5) / slices))
    n3 = np.stack([f32(sign * xy * s3), f32(sign * xy * c3)], -1)
    n3 = np.vstack([n3, n3[:1]])
    nring = n3 if flat else n2  # normal per slice on rings (FLAT / SMOOTH)

    j = np.arange(stacks + 1)
    zs = f32(j * height / stacks)
    rs = f32(base - (dr * (j.astype(f32) / f32(stacks))).astype(np.float64))
    ts = j.astype(f32) / f32(stacks)
    ss = _tex_s(np.arange(slices + 1), slices)

    def ring(jj):  # vertices of the ring at stack jj, i = 0..slices
        return _xyz(rs[jj] * sin_c, rs[jj] * cos_c, zs[jj])

    def ring_n():
        return _xyz(nring[:, 0], nring[:, 1], zn) if has_n else None

    def ring_t(jj):
        return _xyz(ss, ts[jj], 0)[:, :2] if tex else None

    prims = []
    style = q.draw_style
    if style == GLU_FILL:
        for jj in range(stacks):
            lo, hi = ring(jj), ring(jj + 1)
            first, second = (lo, hi) if outside else (hi, lo)
            tl, th = ring_t(jj), ring_t(jj + 1)
            t1, t2 = (tl, th) if outside else (th, tl)
            nn = ring_n()
            prims.append(_prim(GL_QUAD_STRIP, _pairs(first, second),
                               None if nn is None else _pairs(nn, nn),
                               None if not tex else _pairs(t1, t2)))
    elif style == GLU_POINT:
        ii = np.repeat(np.arange(slices), stacks + 1)
        jj = np.tile(j, slices)
        pos = _xyz(rs[jj] * sin_c[ii], rs[jj] * cos_c[ii], zs[jj])
        nrm = _xyz(n2[ii, 0], n2[ii, 1], zn) if has_n else None
        tx = np.stack([ss[ii], ts[jj]], -1) if tex else None
        prims.append(_prim(GL_POINTS, pos, nrm, tx))
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        for jj in rings + [0, stacks]:
            prims.append(_prim(GL_LINE_STRIP, ring(jj), ring_n(), ring_t(jj)))
        for ii in range(slices):  # normal set once before each glBegin
            pos = _xyz(rs * sin_c[ii], rs * cos_c[ii], zs)
            nrm = _xyz(np.full(stacks + 1, n2[ii, 0]), n2[ii, 1], 0) if has_n else None
            tx = np.stack([np.full(stacks + 1, ss[ii]), ts], -1) if tex else None
            prims.append(_prim(GL_LINE_STRIP, pos, nrm, tx))
    return prims


def glu_disk(q, inner, outer, slices, loops):
    return glu_partial_disk(q, inner, outer, slices, loops, 0.0, 360.0)


def glu_partial_disk(q, inner, outer, slices, loops, start, sweep):
    inner, outer, start, sweep = float(inner), float(outer), float(start), float(sweep)
    slices, loops = min(int(slices), _CACHE_SIZE - 1), int(loops)
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        raise ValueError("GLU_INVALID_VALUE")
    if sweep < -360.0:
        sweep = 360.0  # sic (libGLU)
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    full = sweep == 360.0
    slices2 = slices if full else slices + 1
    has_n, _, outside, tex = _glu_mode(q)
    dr = f32(outer - inner)

    offset = float(f32(start / 180.0 * _PI))
    i = np.arange(slices + 1)
    s, c = _dsincos(f32(offset + (_PI * sweep / 180.0) * i / slices))
    sin_c, cos_c = f32(s), f32(c)
    if full:
        sin_c[slices], cos_c[slices] = sin_c[0], cos_c[0]

    # one glNormal3f(0, 0, +-1) before everything
    nz = (0.0, 0.0, 1.0 if outside else -1.0)
    j = np.arange(loops + 1)
    rs = f32(outer - (dr * (j.astype(f32) / f32(loops))).astype(np.float64))
    texr = f32(rs.astype(np.float64) / outer / 2)

    def pr(mode, pos, tx):
        nrm = np.tile(np.array(nz, f32), (len(pos), 1)) if has_n else None
        return _prim(mode, pos, nrm, tx if tex else None)

    def tc(tr, ii):  # texLow * sinCache[i] + 0.5, in float then double
        return np.stack([f32((tr * sin_c[ii]).astype(np.float64) + 0.5),
                         f32((tr * cos_c[ii]).astype(np.float64) + 0.5)], -1)

    def circle(jj, order=i):
        return _xyz(rs[jj] * sin_c[order], rs[jj] * cos_c[order], 0), tc(texr[jj], order)

    def radial(ii):
        return _xyz(rs * sin_c[ii], rs * cos_c[ii], 0), tc(texr, np.full(loops + 1, ii))

    prims = []
    style = q.draw_style
    if style == GLU_FILL:
        finish = loops
        if inner == 0.0:
            finish = loops - 1
            r = f32(outer - float(dr * (f32(loops - 1) / f32(loops))))
            tr = f32(float(r) / outer / 2)
            order = i[::-1] if outside else i
            pos = np.vstack([[[0, 0, 0]], _xyz(r * sin_c[order], r * cos_c[order], 0)])
            prims.append(pr(GL_TRIANGLE_FAN, pos, np.vstack([[[0.5, 0.5]], tc(tr, order)])))
        for jj in range(finish):
            (lo, tlo), (hi, thi) = circle(jj), circle(jj + 1)
            if outside:
                prims.append(pr(GL_QUAD_STRIP, _pairs(lo, hi), _pairs(tlo, thi)))
            else:
                prims.append(pr(GL_QUAD_STRIP, _pairs(hi, lo), _pairs(thi, tlo)))
    elif style == GLU_POINT:
        pts = [radial(ii) for ii in range(slices2)]
        prims.append(pr(GL_POINTS, np.vstack([p for p, _ in pts]), np.vstack([t for _, t in pts])))
    elif style == GLU_LINE:
        if inner == outer:
            pos = _xyz(f32(inner * sin_c.astype(np.float64)), f32(inner * cos_c.astype(np.float64)), 0)
            tx = np.stack([f32((sin_c / f32(2)).astype(np.float64) + 0.5),
                           f32((cos_c / f32(2)).astype(np.float64) + 0.5)], -1)
            return [pr(GL_LINE_STRIP, pos, tx)]
        for jj in range(loops + 1):
            prims.append(pr(GL_LINE_STRIP, *circle(jj)))
        for ii in range(slices2):
            prims.append(pr(GL_LINE_STRIP, *radial(ii)))
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for ii in (0, slices):
                prims.append(pr(GL_LINE_STRIP, *radial(ii)))
        for jj in (0, loops):
            prims.append(pr(GL_LINE_STRIP, *circle(jj)))
            if inner == outer:
                break
    return prims


def glu_sphere(q, radius, slices, stacks, normal=None):
    """``normal``: the caller's current normal, which GLU_FLAT's first vertex keeps."""
    radius = float(radius)
    slices, stacks = min(int(slices), _CACHE_SIZE - 1), min(int(stacks), _CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0.0:
        raise ValueError("GLU_INVALID_VALUE")
    has_n, flat, outside, tex = _glu_mode(q)
    sign = f32(1 if outside else -1)

    i = np.arange(slices)
    sd, cd = _dsincos(f32(2 * _PI * i / slices))
    s1a, c1a = np.append(f32(sd), f32(sd[0])), np.append(f32(cd), f32(cd[0]))  # also cache2a
    j = np.arange(stacks + 1)
    sd, cd = _dsincos(f32(_PI * j / stacks))
    s2b, c2b = sign * f32(sd), sign * f32(cd)
    s1b, c1b = f32(radius * sd), f32(radius * cd)
    s1b[0] = s1b[stacks] = 0  # make sure it comes to a point
    sd, cd = _dsincos(f32(2 * _PI * (i - 0.5) / slices))
    s3a, c3a = np.append(f32(sd), f32(sd[0])), np.append(f32(cd), f32(cd[0]))
    sd, cd = _dsincos(f32(_PI * (j - 0.5) / stacks))
    s3b, c3b = sign * f32(sd), sign * f32(cd)
    ss = _tex_s(np.arange(slices + 1), slices)
    tt = f32(1) - j.astype(f32) / f32(stacks)  # 1 - (float) j / stacks

    def tex_rows(ii, jj):
        return np.stack(np.broadcast_arrays(ss[ii], tt[jj]), -1).reshape(-1, 2) if tex else None

    prims = []
    style = q.draw_style
    if style == GLU_FILL:
        nan = np.full((1, 3), np.nan, f32)
        if not tex:
            start, finish = 1, stacks - 1
            for north in (True, False):
                jr = 1 if north else stacks - 1
                st2, zhi = s1b[jr], c1b[jr]
                apex = (0, 0, f32(radius) if north else -f32(radius))
                # north fan runs i = slices..0 outside, the south fan i = 0..slices
                order = np.arange(slices + 1)
                if north == outside:
                    order = order[::-1]
                pos = np.vstack([[apex], _xyz(st2 * s1a[order], st2 * c1a[order], zhi)])
                nrm = None
                if has_n and flat:
                    jf = 1 if north else stacks
                    t3, ct3 = s3b[jf], c3b[jf]
                    if north == outside:  # reversed: face to the left, none at i == slices
                        k = np.minimum(order + 1, slices)
                        rim = _xyz(s3a[k] * t3, c3a[k] * t3, ct3)
                        rim[order == slices] = np.nan
                    else:
                        rim = _xyz(s3a[order] * t3, c3a[order] * t3, ct3)
                    nrm = np.vstack([nan, rim])
                elif has_n:
                    t3, ct3 = s2b[jr], c2b[jr]
                    jp = 0 if north else stacks  # libGLU indexes the slice cache by stacks here
                    sa, ca = (s1a[jp], c1a[jp]) if jp <= slices else (f32(0), f32(0))
                    an = (sa * s2b[jp], ca * s2b[jp], c2b[jp])
                    nrm = np.vstack([[an], _xyz(s1a[order] * t3, c1a[order] * t3, ct3)])
                prims.append(_prim(GL_TRIANGLE_FAN, pos, nrm))
        else:
            start, finish = 0, stacks
        ia = np.arange(slices + 1)
        for jj in range(start, finish):
            lo = _xyz(s1b[jj] * s1a, s1b[jj] * c1a, c1b[jj])
            hi = _xyz(s1b[jj + 1] * s1a, s1b[jj + 1] * c1a, c1b[jj + 1])
            first, second = (hi, lo) if outside else (lo, hi)
            j1, j2 = (jj + 1, jj) if outside else (jj, jj + 1)
            nrm = None
            if has_n and flat:
                n2 = _xyz(s3a * s3b[jj + 1], c3a * s3b[jj + 1], c3b[jj + 1])
                nrm = _pairs(np.full_like(n2, np.nan), n2)
            elif has_n:  # first vertex gets stack j1's normal, second stack j2's
                nrm = _pairs(_xyz(s1a * s2b[j1], c1a * s2b[j1], c2b[j1]),
                             _xyz(s1a * s2b[j2], c1a * s2b[j2], c2b[j2]))
            tx = _pairs(tex_rows(ia, j1), tex_rows(ia, j2)) if tex else None
            prims.append(_prim(GL_QUAD_STRIP, _pairs(first, second), nrm, tx))
    elif style == GLU_POINT:
        jj, ii = np.repeat(j, slices), np.tile(i, stacks + 1)
        pos = _xyz(s1b[jj] * s1a[ii], s1b[jj] * c1a[ii], c1b[jj])
        nrm = _xyz(s1a[ii] * s2b[jj], c1a[ii] * s2b[jj], c2b[jj]) if has_n else None
        prims.append(_prim(GL_POINTS, pos, nrm, tex_rows(ii, jj)))
    elif style in (GLU_LINE, GLU_SILHOUETTE):  # libGLU draws both the same way
        ia = np.arange(slices + 1)
        sa, ca = (s3a, c3a) if flat else (s1a, c1a)
        for jj in range(1, stacks):
            pos = _xyz(s1b[jj] * s1a, s1b[jj] * c1a, c1b[jj])
            nrm = _xyz(sa * s2b[jj], ca * s2b[jj], c2b[jj]) if has_n else None
            prims.append(_prim(GL_LINE_STRIP, pos, nrm, tex_rows(ia, jj)))
        sb, cb = (s3b, c3b) if flat else (s2b, c2b)
        for ii in range(slices):
            pos = _xyz(s1a[ii] * s1b, c1a[ii] * s1b, c1b)
            nrm = _xyz(s1a[ii] * sb, c1a[ii] * sb, cb) if has_n else None
            prims.append(_prim(GL_LINE_STRIP, pos, nrm, tex_rows(ii, j)))
    return _resolve_normals(prims, normal) if has_n and flat else prims
