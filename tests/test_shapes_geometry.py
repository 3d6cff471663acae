"""Geometry of the GLUT shapes and GLU quadrics (fixedgl.shapes), no GL context.

The golden digests were taken from the vertex stream real freeglut 3.4.0 and
Mesa libGLU 9.0.2 submit to GL (captured by interposing glBegin/glVertex*/
glDrawElements...); test_live_stream_matches_freeglut_and_glu redoes that capture
when a display, a C compiler and the libraries are at hand.
"""
import ctypes.util
import hashlib
import itertools
import json
import os
import platform
import shutil
import subprocess
import sys

import numpy as np
import pytest

from fixedgl import shapes as S


# -- helpers ------------------------------------------------------------------

def triangles(prims):
    """(a, b, c, summed vertex normals) per triangle, in GL's winding rules."""
    out = []
    for mode, p, n, _ in prims:
        k = len(p)
        if mode == S.GL_TRIANGLES:
            idx = [(i, i + 1, i + 2) for i in range(0, k - 2, 3)]
        elif mode == S.GL_TRIANGLE_STRIP:
            idx = [(i, i + 1, i + 2) if i % 2 == 0 else (i + 1, i, i + 2) for i in range(k - 2)]
        elif mode == S.GL_TRIANGLE_FAN:
            idx = [(0, i, i + 1) for i in range(1, k - 1)]
        elif mode == S.GL_QUAD_STRIP:
            idx = [t for i in range(0, k - 3, 2) for t in ((i, i + 1, i + 3), (i, i + 3, i + 2))]
        else:
            continue
        for a, b, c in idx:
            out.append((p[a], p[b], p[c], None if n is None else n[a] + n[b] + n[c]))
    return out


def winding(prims, outward=None):
    """Counts of (ccw, cw) non-degenerate triangles against the stored normals,
    or against outward(centroid) when given."""
    ccw = cw = 0
    for a, b, c, n in triangles(prims):
        g = np.cross(b - a, c - a)
        if np.linalg.norm(g) < 1e-7:
            continue
        ref = outward((a + b + c) / 3) if outward else n
        d = float(np.dot(g, ref))
        ccw, cw = ccw + (d > 0), cw + (d < 0)
    return ccw, cw


def allpos(prims):
    return np.concatenate([p[1] for p in prims])


def allnrm(prims):
    return np.concatenate([p[2] for p in prims])


def digest(prims):
    h = hashlib.sha256()
    for m, p, n, t in prims:
        h.update(np.int32(m).tobytes())
        h.update(np.ascontiguousarray(p, "<f4").tobytes())
        h.update(b"N" if n is None else np.ascontiguousarray(n, "<f4").tobytes())
        h.update(b"T" if t is None else np.ascontiguousarray(t, "<f4").tobytes())
    return h.hexdigest()[:16]


def check_contract(prims):
    assert isinstance(prims, list) and prims
    for mode, p, n, t in prims:
        assert mode in range(10)
        assert p.dtype == np.float32 and p.ndim == 2 and p.shape[1] == 3
        assert n is None or (n.dtype == np.float32 and n.shape == p.shape and np.isfinite(n).all())
        assert t is None or (t.dtype == np.float32 and t.shape == (len(p), 2))


def unit(n, tol=1e-5):
    return np.abs(np.linalg.norm(n, axis=1) - 1).max() < tol


# -- teapot -------------------------------------------------------------------

def test_teapot_counts_and_bounds():
    (mode, p, n, t), = S.solid_teapot(1.0)
    assert mode == S.GL_TRIANGLES
    assert len(p) == 3136 * 3
    v, _ = S._teapot_mesh(1.0, 8)
    assert len(v) == 2048 and len(np.unique(p, axis=0)) <= 2048
    assert t is not None and t.min() == 0 and t.max() == 1
    for size in (1.0, 2.0, 0.5):
        q = allpos(S.solid_teapot(size))
        assert np.allclose([q[:, 1].min(), q[:, 1].max()], [-0.7875 * size, 0.7875 * size], atol=1e-6 * size)
        assert np.allclose(q, p * size, atol=1e-6 * size)
    # spout (input patches 8, 9 -> output patches 28..31) points to +x, handle to -x
    patches = v.reshape(32, 64, 3)
    assert patches[28:32, :, 0].min() > 0.8 and patches[28:32, :, 0].max() > 1.7
    assert patches[24:28, :, 0].max() < -0.7 and patches[24:28, :, 0].min() == -1.5
    assert np.abs(patches[:24, :, [0, 2]]).max() == 1.0  # body, lid, rim within radius 1
    assert np.isclose(p[:, 0].max(), 1.7169093) and np.isclose(p[:, 0].min(), -1.5)


def test_teapot_normals_and_clockwise_winding():
    prims = S.solid_teapot(1.0)
    check_contract(prims)
    n = allnrm(prims)
    assert unit(n)
    ccw, cw = winding(prims)  # geometric normal vs stored normal: opposite (clockwise)
    assert cw > 0.98 * (cw + ccw)
    _, nrm = S._teapot_mesh(1.0, 8)
    nrm = nrm.reshape(32, 8, 8, 3)
    assert np.allclose(nrm[12:16, 0], [0, 1, 0])   # lid top (input patch 3, 4 copies)
    assert np.allclose(nrm[20:24, 0], [0, -1, 0])  # bottom centre (input patch 5)
    # normals point away from the teapot's axis on the body (input patches 1, 2)
    v, _ = S._teapot_mesh(1.0, 8)
    v = v.reshape(32, 8, 8, 3)[4:12].reshape(-1, 3)
    radial = np.einsum("ij,ij->i", nrm[4:12].reshape(-1, 3)[:, [0, 2]], v[:, [0, 2]])
    assert (radial > 0).all()


def test_teapot_texcoords_per_patch():
    (_, p, _, t), = S.solid_teapot(1.0)
    first = t[:6]  # first cell: (r,c) = (0,0), (1,0), (1,1), (0,0), (1,1), (0,1)
    g = 1 / np.float32(7)
    assert np.allclose(first, [[0, 0], [g, 0], [g, g], [0, 0], [g, g], [0, g]])


def test_wire_teapot():
    prims = S.wire_teapot(1.0)
    check_contract(prims)
    assert len(prims) == 32 * 10 * 2
    assert all(m == S.GL_LINE_STRIP and len(p) == 10 and t is None for m, p, _, t in prims)
    assert unit(allnrm(prims))
    # the first strip runs along u at v = 0: same vertices as the start of the v-strips
    assert np.array_equal(prims[0][1][0], prims[320][1][0])


def test_teapot_normals_size_keeps_vertices():
    a, = S.solid_teapot(0.4, normals_size=1.0)
    b, = S.solid_teapot(0.4)
    c, = S.solid_teapot(1.0)
    assert np.array_equal(a[1], b[1]) and np.array_equal(a[2], c[2])
    assert np.allclose(a[2], b[2], atol=1e-3)


# -- freeglut solids ------------------------------------------------------------

@pytest.mark.parametrize("size", [1.0, 2.5])
def test_cube(size):
    (mode, p, n, t), = S.solid_cube(size)
    assert mode == S.GL_TRIANGLES and len(p) == 36 and t is None
    assert set(np.unique(p)) == {np.float32(-size / 2), np.float32(size / 2)}
    assert (np.abs(n).sum(1) == 1).all()
    assert np.allclose(np.einsum("ij,ij->i", p, n), size / 2)  # each face on its plane
    assert winding(S.solid_cube(size)) == (12, 0)
    wire = S.wire_cube(size)
    assert [(m, len(q)) for m, q, _, _ in wire] == [(S.GL_LINE_LOOP, 4)] * 6
    assert np.array_equal(wire[0][1], p[[0, 1, 2, 5]])  # face 0: quad 0,1,2,3 -> triangles 012 023


@pytest.mark.parametrize("r,slices,stacks", [(1.0, 16, 16), (0.7, 7, 3), (2.0, 30, 2)])
def test_sphere(r, slices, stacks):
    prims = S.solid_sphere(r, slices, stacks)
    check_contract(prims)
    assert [(m, len(p)) for m, p, _, _ in prims] == [(S.GL_TRIANGLE_STRIP, 2 * (slices + 1))] * stacks
    p, n = allpos(prims), allnrm(prims)
    assert np.allclose(n, p / np.float32(r), atol=1e-6)
    assert unit(n)
    assert np.array_equal(prims[0][1][1], np.float32([0, 0, r]))      # north pole first
    assert np.array_equal(prims[-1][1][0], np.float32([0, 0, -r]))    # south pole
    assert winding(prims, outward=lambda c: c) == (slices * (2 * stacks - 2), 0)
    wire = S.wire_sphere(r, slices, stacks)
    modes = [m for m, *_ in wire]
    assert modes == [S.GL_LINE_STRIP] * slices + [S.GL_LINE_LOOP] * (stacks - 1)
    assert all(len(q) == stacks + 1 for _, q, _, _ in wire[:slices])
    # slice angles run negative: the second vertex of the first ring is at -2pi/slices
    ring = wire[slices][1] if stacks > 1 else None
    if ring is not None:
        assert np.arctan2(ring[1, 1], ring[1, 0]) < 0


def test_sphere_degenerate_params_draw_nothing():
    assert S.solid_sphere(1, 0, 5) == [] and S.solid_sphere(1, 8, 1) == []
    assert S.solid_cone(1, 1, 0, 3) == [] and S.wire_cylinder(1, 1, 8, 0) == []
    assert S.solid_torus(0.2, 1, 1, 8) == [] and S.wire_torus(0.2, 1, 8, 1) == []


def test_cone():
    b, h, slices, stacks = 1.0, 2.0, 16, 4
    prims = S.solid_cone(b, h, slices, stacks)
    check_contract(prims)
    assert len(prims) == stacks + 1
    cap = prims[0]
    assert np.array_equal(cap[2], np.tile(np.float32([0, 0, -1]), (len(cap[2]), 1)))
    assert (cap[1][:, 2] == 0).all()
    side_p, side_n = allpos(prims[1:]), allnrm(prims[1:])
    L = np.hypot(h, b)
    ang = np.arctan2(side_p[:, 1], side_p[:, 0])
    ok = np.hypot(side_p[:, 0], side_p[:, 1]) > 1e-4
    assert np.allclose(side_n[:, 2], b / L)
    assert np.allclose(side_n[ok, :2], np.stack([np.cos(ang[ok]), np.sin(ang[ok])], 1) * h / L, atol=1e-6)
    assert np.isclose(side_p[:, 2].max(), h) and np.isclose(side_p[:, 2].min(), 0)
    assert winding(prims) == (slices * (1 + 2 * stacks) - slices, 0)  # last ring is the apex
    wire = S.wire_cone(b, h, slices, stacks)
    assert wire[0][0] == S.GL_LINES and len(wire[0][1]) == 2 * slices
    assert [m for m, *_ in wire[1:]] == [S.GL_LINE_LOOP] * stacks


def test_cylinder():
    r, h, slices, stacks = 0.5, 1.5, 12, 3
    prims = S.solid_cylinder(r, h, slices, stacks)
    check_contract(prims)
    assert len(prims) == stacks + 2
    assert np.allclose(prims[0][2], [0, 0, -1]) and np.allclose(prims[0][1][:, 2], 0)
    assert np.allclose(prims[-1][2], [0, 0, 1]) and np.allclose(prims[-1][1][:, 2], h)
    side = allnrm(prims[1:-1])
    assert np.allclose(side[:, 2], 0) and unit(side)
    assert winding(prims) == (2 * slices * (stacks + 1), 0)
    wire = S.wire_cylinder(r, h, slices, stacks)
    assert wire[0][0] == S.GL_LINES and [m for m, *_ in wire[1:]] == [S.GL_LINE_LOOP] * (stacks + 1)


def test_torus():
    ri, ro, sides, rings = 0.25, 1.0, 10, 12
    prims = S.solid_torus(ri, ro, sides, rings)
    check_contract(prims)
    assert [(m, len(p)) for m, p, _, _ in prims] == [(S.GL_TRIANGLE_STRIP, 2 * (rings + 1))] * sides
    p, n = allpos(prims), allnrm(prims)
    centre = p.copy()
    centre[:, 2] = 0
    centre *= ro / np.linalg.norm(centre, axis=1, keepdims=True)
    assert np.allclose((p - centre) / ri, n, atol=1e-5)  # around the z axis, unit normals
    assert unit(n)
    assert winding(prims) == (2 * sides * rings, 0)
    wire = S.wire_torus(ri, ro, sides, rings)
    assert [len(q) for _, q, _, _ in wire] == [sides] * rings + [rings] * sides


@pytest.mark.parametrize("name,faces,edges", [
    ("octahedron", 8, 3), ("tetrahedron", 4, 3), ("icosahedron", 20, 3),
    ("dodecahedron", 12, 5), ("rhombic_dodecahedron", 12, 4)])
def test_polyhedra(name, faces, edges):
    solid = getattr(S, "solid_" + name)()
    check_contract(solid)
    (mode, p, n, _), = solid
    assert mode == S.GL_TRIANGLES and len(p) == faces * (edges - 2) * 3
    # freeglut's face normals are flat and along the faces' geometric normals; those
    # of the icosahedron (|n| ~ 0.957) and rhombic dodecahedron (~0.707) are not unit
    g = np.cross(p[1::3] - p[::3], p[2::3] - p[::3])
    cos = np.einsum("ij,ij->i", g, n[::3]) / np.linalg.norm(g, axis=1) / np.linalg.norm(n[::3], axis=1)
    assert cos.min() > 0.9999
    assert unit(n, 1e-4) == (name not in ("icosahedron", "rhombic_dodecahedron"))
    assert winding(solid) == (faces * (edges - 2), 0)
    assert winding(solid, outward=lambda c: c) == (faces * (edges - 2), 0)
    wire = getattr(S, "wire_" + name)()
    assert [(m, len(q)) for m, q, _, _ in wire] == [(S.GL_LINE_LOOP, edges)] * faces


def test_sierpinski_sponge():
    (m, p, n, _), = S.solid_sierpinski_sponge(2, (1.0, 0.0, 0.0), 1.0)
    assert m == S.GL_TRIANGLES and len(p) == 16 * 12
    assert np.allclose(p.mean(0), [1.0, 0, 0], atol=1e-6)
    assert len(S.wire_sierpinski_sponge(1, (0, 0, 0), 1.0)) == 16
    assert S.solid_sierpinski_sponge(-1, (0, 0, 0), 1.0) == []


# -- GLU quadrics ---------------------------------------------------------------

def test_quadric_defaults():
    q = S.Quadric()
    assert (q.draw_style, q.normals, q.orientation, q.texture) == (S.GLU_FILL, S.GLU_SMOOTH, S.GLU_OUTSIDE, False)


def test_glu_sphere_default():
    q = S.Quadric()
    prims = S.glu_sphere(q, 1.0, 32, 16)
    check_contract(prims)
    shape = [(m, len(p)) for m, p, _, _ in prims]
    assert shape == [(S.GL_TRIANGLE_FAN, 34)] * 2 + [(S.GL_QUAD_STRIP, 66)] * 14
    assert all(t is None for *_, t in prims)
    p, n = allpos(prims), allnrm(prims)
    assert np.allclose(n, p, atol=1e-6) and unit(n)
    assert winding(prims, outward=lambda c: c) == (32 * 2 + 14 * 64, 0)
    tex = S.glu_sphere(S.Quadric(texture=True), 1.0, 32, 16)  # no fans when texturing
    assert [(m, len(p)) for m, p, _, _ in tex] == [(S.GL_QUAD_STRIP, 66)] * 16
    t = np.concatenate([x[3] for x in tex])
    assert t.min() == 0 and t.max() == 1


def test_glu_cylinder_default():
    prims = S.glu_cylinder(S.Quadric(), 1.0, 1.0, 2.0, 32, 4)
    check_contract(prims)
    assert [(m, len(p)) for m, p, _, _ in prims] == [(S.GL_QUAD_STRIP, 66)] * 4
    p, n = allpos(prims), allnrm(prims)
    assert np.allclose(n[:, :2], p[:, :2]) and np.allclose(n[:, 2], 0)
    assert np.isclose(p[:, 2].max(), 2) and p[:, 2].min() == 0
    # libGLU puts slice 0 at +y (x = r sin a, y = r cos a) and the low ring first
    assert np.array_equal(prims[0][1][:2], np.float32([[0, 1, 0], [0, 1, 0.5]]))
    assert winding(prims, outward=lambda c: np.array([c[0], c[1], 0])) == (2 * 32 * 4, 0)


def test_glu_disk_default():
    prims = S.glu_disk(S.Quadric(), 0.0, 1.0, 32, 4)
    check_contract(prims)
    assert [(m, len(p)) for m, p, _, _ in prims] == [(S.GL_TRIANGLE_FAN, 34)] + [(S.GL_QUAD_STRIP, 66)] * 3
    assert np.array_equal(np.unique(allnrm(prims), axis=0), np.float32([[0, 0, 1]]))
    assert winding(prims, outward=lambda c: np.array([0, 0, 1.0])) == (32 + 2 * 32 * 3, 0)
    ring = S.glu_disk(S.Quadric(), 0.5, 1.0, 16, 1)
    assert [(m, len(p)) for m, p, _, _ in ring] == [(S.GL_QUAD_STRIP, 34)]


def test_glu_inside_flips_normals_and_winding():
    o, i = S.Quadric(), S.Quadric(orientation=S.GLU_INSIDE)
    a, b = S.glu_sphere(o, 1.0, 12, 6), S.glu_sphere(i, 1.0, 12, 6)
    assert winding(b, outward=lambda c: c) == (0, 12 * 2 + 4 * 24)
    assert np.allclose(np.sort(allnrm(a), 0), np.sort(-allnrm(b), 0))
    a, b = S.glu_cylinder(o, 1.0, 0.5, 1.0, 10, 2), S.glu_cylinder(i, 1.0, 0.5, 1.0, 10, 2)
    na, nb = allnrm(a), allnrm(b)
    assert np.allclose(na[:, :2].reshape(-1, 2, 2)[:, ::-1].reshape(-1, 2), -nb[:, :2])
    assert np.allclose(na[:, 2], nb[:, 2])  # libGLU keeps the z part of a cone's normal
    assert winding(b, outward=lambda c: np.array([c[0], c[1], 0])) == (0, 40)
    d = S.glu_disk(i, 0.0, 1.0, 10, 2)
    assert np.allclose(allnrm(d), [0, 0, -1])
    assert winding(d, outward=lambda c: np.array([0, 0, 1.0])) == (0, 30)


def test_glu_flat_normals():
    prims = S.glu_cylinder(S.Quadric(normals=S.GLU_FLAT), 1.0, 1.0, 1.0, 8, 1)
    n = prims[0][2]
    ang = np.arctan2(n[::2, 0], n[::2, 1])  # x = sin, y = cos
    want = 2 * np.pi * (np.arange(9) % 8 - 0.5) / 8
    assert np.allclose(np.angle(np.exp(1j * (ang - want))), 0, atol=1e-6)  # half a slice back
    sph = S.glu_sphere(S.Quadric(normals=S.GLU_FLAT), 1.0, 8, 4)
    check_contract(sph)  # normals set only every other vertex: the gaps get the current one
    assert unit(allnrm(sph), 1e-5)


@pytest.mark.parametrize("fn,args", [
    (S.glu_sphere, (1.0, 8, 4)), (S.glu_cylinder, (1.0, 0.5, 1.0, 8, 3)),
    (S.glu_disk, (0.2, 1.0, 8, 3)), (S.glu_partial_disk, (0.2, 1.0, 8, 3, 10.0, 100.0))])
def test_glu_none_and_texture_flags(fn, args):
    for style, tex in itertools.product([S.GLU_FILL, S.GLU_LINE, S.GLU_SILHOUETTE, S.GLU_POINT], [False, True]):
        prims = fn(S.Quadric(style, S.GLU_NONE, S.GLU_OUTSIDE, tex), *args)
        check_contract(prims)
        assert all(n is None for _, _, n, _ in prims)
        assert all((t is not None) == tex for *_, t in prims)
        ref = fn(S.Quadric(style, S.GLU_SMOOTH, S.GLU_OUTSIDE, tex), *args)
        assert [len(p) for _, p, _, _ in prims] == [len(p) for _, p, _, _ in ref]


def test_glu_draw_styles_counts():
    slices, stacks = 10, 3
    cyl = lambda st: S.glu_cylinder(S.Quadric(draw_style=st), 1.0, 0.5, 2.0, slices, stacks)
    assert [(m, len(p)) for m, p, _, _ in cyl(S.GLU_POINT)] == [(S.GL_POINTS, slices * (stacks + 1))]
    line = cyl(S.GLU_LINE)
    assert [len(p) for _, p, _, _ in line] == [slices + 1] * (stacks + 1) + [stacks + 1] * slices
    sil = cyl(S.GLU_SILHOUETTE)
    assert [len(p) for _, p, _, _ in sil] == [slices + 1] * 2 + [stacks + 1] * slices
    assert np.allclose(sil[-1][2][:, 2], 0)  # the vertical lines' normal has no z
    sph = S.glu_sphere(S.Quadric(draw_style=S.GLU_LINE), 1.0, slices, stacks)
    assert [len(p) for _, p, _, _ in sph] == [slices + 1] * (stacks - 1) + [stacks + 1] * slices
    assert len(S.glu_sphere(S.Quadric(draw_style=S.GLU_POINT), 1.0, slices, stacks)[0][1]) == slices * (stacks + 1)
    pd = lambda st, sw: S.glu_partial_disk(S.Quadric(draw_style=st), 0.5, 1.0, slices, 2, 0.0, sw)
    assert [len(p) for _, p, _, _ in pd(S.GLU_SILHOUETTE, 90.0)] == [3, 3, slices + 1, slices + 1]
    assert [len(p) for _, p, _, _ in pd(S.GLU_SILHOUETTE, 360.0)] == [slices + 1] * 2
    assert [len(p) for _, p, _, _ in pd(S.GLU_LINE, 90.0)] == [slices + 1] * 3 + [3] * (slices + 1)
    assert [len(p) for _, p, _, _ in pd(S.GLU_LINE, 360.0)] == [slices + 1] * 3 + [3] * slices


def test_glu_partial_disk_angles():
    q = S.Quadric(draw_style=S.GLU_SILHOUETTE)
    a = S.glu_partial_disk(q, 0.5, 1.0, 8, 1, 30.0, -100.0)  # negative sweep: start -70, sweep 100
    first, last = a[0][1][0], a[1][1][0]
    # angles are measured from +y towards +x (x = r sin, y = r cos)
    assert np.isclose(np.degrees(np.arctan2(first[0], first[1])), -70, atol=1e-4)
    assert np.isclose(np.degrees(np.arctan2(last[0], last[1])), 30, atol=1e-4)
    full = S.glu_partial_disk(S.Quadric(), 0.5, 1.0, 8, 1, 0.0, 400.0)  # clamped to 360
    assert np.array_equal(full[0][1][:2], full[0][1][-2:])
    many = S.glu_disk(S.Quadric(), 0.5, 1.0, 1000, 1)  # slices clamp to 239
    assert len(many[0][1]) == 2 * 240


@pytest.mark.parametrize("call", [
    lambda q: S.glu_sphere(q, -1.0, 8, 8), lambda q: S.glu_sphere(q, 1.0, 1, 8),
    lambda q: S.glu_sphere(q, 1.0, 8, 0), lambda q: S.glu_cylinder(q, -1.0, 1.0, 1.0, 8, 2),
    lambda q: S.glu_cylinder(q, 1.0, 1.0, 0.0, 8, 2), lambda q: S.glu_cylinder(q, 1.0, 1.0, -1.0, 8, 2),
    lambda q: S.glu_disk(q, 0.5, 0.2, 8, 2), lambda q: S.glu_disk(q, 0.0, 0.0, 8, 2),
    lambda q: S.glu_disk(q, -0.1, 1.0, 8, 2), lambda q: S.glu_partial_disk(q, 0.0, 1.0, 8, 0, 0.0, 90.0)])
def test_glu_invalid_values_raise(call):
    with pytest.raises(ValueError):
        call(S.Quadric())


def test_glu_degenerate_but_valid():
    assert len(S.glu_cylinder(S.Quadric(), 1.0, 0.5, 0.0, 8, 2)) == 2  # flat annulus
    assert len(S.glu_sphere(S.Quadric(), 0.0, 8, 4)) == 4
    assert len(S.glu_disk(S.Quadric(draw_style=S.GLU_LINE), 0.5, 0.5, 8, 2)) == 1


# -- exactness: digests of the real freeglut 3.4.0 / libGLU 9.0.2 streams ------

FREEGLUT_GOLDEN = {
    "solid_teapot(1.0)": "165a0765c6ffdc30",
    "wire_teapot(1.0)": "aa581141f5daffaf",
    "solid_sphere(1.0, 16, 16)": "7a7ef54cb36f556e",
    "wire_sphere(1.0, 16, 16)": "32f3899d3364f3dd",
    "solid_cone(1.0, 2.0, 16, 8)": "c55e1c0dbb44eb83",
    "wire_cone(1.0, 2.0, 16, 8)": "f66b39e2abc2de4e",
    "solid_cylinder(0.77, 0.33, 31, 7)": "f8fac5f46f22fa9b",
    "wire_cylinder(0.77, 0.33, 31, 7)": "fcf4aec0612df679",
    "solid_torus(0.25, 1.0, 10, 12)": "9f6bc86903726cf4",
    "wire_torus(0.25, 1.0, 10, 12)": "eaf4f44fa6161ecc",
    "solid_cube(2.5,)": "cf878c1a5fc9957c",
    "wire_cube(2.5,)": "c0ea23e913a7d853",
    "solid_octahedron()": "6141a4d1e74e4298",
    "wire_octahedron()": "d18469e1f0026eda",
    "solid_tetrahedron()": "7314308dcd61c223",
    "wire_tetrahedron()": "41a44c7723e7b454",
    "solid_icosahedron()": "b2738499f0e87ccc",
    "wire_icosahedron()": "7ef83b2433ddf272",
    "solid_dodecahedron()": "c0aa06c1345b6c48",
    "wire_dodecahedron()": "0c8456ba8a4dae2b",
    "solid_rhombic_dodecahedron()": "81701632e934bdf7",
    "wire_rhombic_dodecahedron()": "0f8b77b8f1dc86f5",
}

GLU_GOLDEN = {  # (function, (draw_style, normals, orientation, texture), args)
    ("glu_sphere", (100012, 100000, 100020, 0), (1.0, 32, 16)): "4b09ff7db017997a",
    ("glu_sphere", (100012, 100000, 100021, 1), (1.5, 12, 7)): "d9dcb038cfd3c24a",
    ("glu_sphere", (100011, 100001, 100020, 0), (1.0, 10, 5)): "4c53d7ba4e7dbc16",
    ("glu_cylinder", (100012, 100000, 100020, 0), (1.0, 0.5, 2.0, 10, 3)): "ae4175ab1af35e43",
    ("glu_cylinder", (100012, 100001, 100021, 1), (0.0, 1.0, 1.0, 7, 2)): "233bfa1c80c6186e",
    ("glu_cylinder", (100011, 100000, 100020, 1), (1.0, 1.0, 3.0, 12, 4)): "f8ba917081b6124c",
    ("glu_cylinder", (100013, 100000, 100020, 0), (0.5, 0.25, 1.0, 9, 3)): "f55812011af5463d",
    ("glu_cylinder", (100010, 100002, 100020, 1), (0.5, 0.25, 1.0, 9, 3)): "1cfdd391842d2b6b",
    ("glu_disk", (100012, 100000, 100020, 0), (0.0, 1.0, 10, 3)): "4d1df9f0ceb9183f",
    ("glu_disk", (100012, 100002, 100021, 1), (0.25, 1.5, 20, 4)): "4522c2bd750d2795",
    ("glu_partial_disk", (100011, 100000, 100020, 1), (0.5, 1.0, 10, 3, 30.0, -100.0)): "fb2a858b135aeed1",
    ("glu_partial_disk", (100013, 100001, 100020, 0), (0.0, 2.0, 9, 4, 45.0, 270.0)): "e7cf3b28b1764bca",
    ("glu_partial_disk", (100012, 100000, 100020, 1), (0.0, 2.0, 9, 4, 45.0, 270.0)): "80073847960d7800",
}

# sin/cos come from the platform's libm: the digests were taken with glibc's
needs_glibc = pytest.mark.skipif(platform.libc_ver()[0] != "glibc", reason="digests taken with glibc's libm")


@needs_glibc
@pytest.mark.parametrize("call", sorted(FREEGLUT_GOLDEN))
def test_freeglut_bit_exact(call):
    assert digest(eval("S." + call)) == FREEGLUT_GOLDEN[call]


@needs_glibc
@pytest.mark.parametrize("key", sorted(GLU_GOLDEN, key=repr), ids=repr)
def test_glu_bit_exact(key):
    fn, (style, nrm, ori, tex), args = key
    assert digest(getattr(S, fn)(S.Quadric(style, nrm, ori, bool(tex)), *args)) == GLU_GOLDEN[key]


# -- optional: capture the live stream of freeglut and libGLU -------------------

SHIM_C = r"""
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <GL/gl.h>
static FILE *out; static int en_n, en_t;
static const GLfloat *vp, *np_, *tp; static int vs, ns, ts;
void cap_start(const char *p) { out = fopen(p, "wb"); }
void cap_stop(void) { if (out) fclose(out); out = 0; }
static void ev(int t, int n, const float *f) {
    float b[3] = {0, 0, 0}; if (!out) return;
    for (int i = 0; i < n; i++) b[i] = f[i];
    fwrite(&t, 4, 1, out); fwrite(b, 4, 3, out);
}
#define REAL(n, r, a) static r (*real) a; if (!real) real = dlsym(RTLD_NEXT, n);
void glBegin(GLenum m) { REAL("glBegin", void, (GLenum)); float f = m; ev(1, 1, &f); real(m); }
void glEnd(void) { REAL("glEnd", void, (void)); ev(2, 0, 0); real(); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { REAL("glNormal3f", void, (GLfloat, GLfloat, GLfloat)); float f[3] = {x, y, z}; ev(3, 3, f); real(x, y, z); }
void glTexCoord2f(GLfloat s, GLfloat t) { REAL("glTexCoord2f", void, (GLfloat, GLfloat)); float f[2] = {s, t}; ev(4, 2, f); real(s, t); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { REAL("glVertex3f", void, (GLfloat, GLfloat, GLfloat)); float f[3] = {x, y, z}; ev(5, 3, f); real(x, y, z); }
void glEnableClientState(GLenum a) { REAL("glEnableClientState", void, (GLenum)); if (a == GL_NORMAL_ARRAY) en_n = 1; if (a == GL_TEXTURE_COORD_ARRAY) en_t = 1; real(a); }
void glDisableClientState(GLenum a) { REAL("glDisableClientState", void, (GLenum)); if (a == GL_NORMAL_ARRAY) en_n = 0; if (a == GL_TEXTURE_COORD_ARRAY) en_t = 0; real(a); }
void glVertexPointer(GLint s, GLenum t, GLsizei st, const void *p) { REAL("glVertexPointer", void, (GLint, GLenum, GLsizei, const void *)); vp = p; vs = st ? st / 4 : s; real(s, t, st, p); }
void glNormalPointer(GLenum t, GLsizei st, const void *p) { REAL("glNormalPointer", void, (GLenum, GLsizei, const void *)); np_ = p; ns = st ? st / 4 : 3; real(t, st, p); }
void glTexCoordPointer(GLint s, GLenum t, GLsizei st, const void *p) { REAL("glTexCoordPointer", void, (GLint, GLenum, GLsizei, const void *)); tp = p; ts = st ? st / 4 : s; real(s, t, st, p); }
static void one(int k) { if (en_n) ev(3, 3, np_ + k * ns); if (en_t) ev(4, 2, tp + k * ts); ev(5, 3, vp + k * vs); }
void glDrawArrays(GLenum m, GLint f0, GLsizei c) { REAL("glDrawArrays", void, (GLenum, GLint, GLsizei));
    float f = m; ev(1, 1, &f); for (int k = f0; k < f0 + c; k++) one(k); ev(2, 0, 0); real(m, f0, c); }
void glDrawElements(GLenum m, GLsizei c, GLenum t, const void *ix) { REAL("glDrawElements", void, (GLenum, GLsizei, GLenum, const void *));
    float f = m; ev(1, 1, &f);
    for (int k = 0; k < c; k++) one(t == GL_UNSIGNED_SHORT ? ((const GLushort *)ix)[k] : t == GL_UNSIGNED_BYTE ? ((const GLubyte *)ix)[k] : (int)((const GLuint *)ix)[k]);
    ev(2, 0, 0); real(m, c, t, ix); }
"""

CAPTURE_PY = r"""
import ctypes, json, sys
cases, outdir, shim, glut_path, glu_path = json.load(open(sys.argv[1]))
shim, glut, glu = ctypes.CDLL(shim), ctypes.CDLL(glut_path), ctypes.CDLL(glu_path)
argc = ctypes.c_int(1); argv = (ctypes.c_char_p * 1)(b"t")
glut.glutInit(ctypes.byref(argc), argv); glut.glutInitDisplayMode(0x12); glut.glutCreateWindow(b"t")
glu.gluNewQuadric.restype = ctypes.c_void_p
T = {"d": ctypes.c_double, "i": ctypes.c_int, "q": ctypes.c_void_p}
for k, (lib, name, types, args, quad) in enumerate(cases):
    f = getattr(glut if lib == "glut" else glu, name)
    f.argtypes = [T[c] for c in types]
    if quad is not None:
        q = ctypes.c_void_p(glu.gluNewQuadric())
        for setter, v in zip(["DrawStyle", "Normals", "Orientation", "Texture"], quad):
            getattr(glu, "gluQuadric" + setter)(q, ctypes.c_uint(v))
        args = [q] + args
    shim.cap_start(("%s/%d.bin" % (outdir, k)).encode()); f(*args); shim.cap_stop()
"""


def _parse_stream(path):
    raw = np.fromfile(path, dtype=np.dtype([("t", "<i4"), ("f", "<f4", 3)]))
    prims, cur_n, cur_t, any_n, any_t = [], np.full(3, np.nan, np.float32), np.zeros(2, np.float32), False, False
    for t, f in zip(raw["t"], raw["f"]):
        if t == 1:
            mode, P, N, T = int(f[0]), [], [], []
        elif t == 2:
            prims.append((mode, np.float32(P).reshape(-1, 3), np.float32(N).reshape(-1, 3), np.float32(T).reshape(-1, 2)))
        elif t == 3:
            cur_n, any_n = f.copy(), True
        elif t == 4:
            cur_t, any_t = f[:2].copy(), True
        elif t == 5:
            P.append(f.copy()), N.append(cur_n.copy()), T.append(cur_t.copy())
    return prims, any_n, any_t


def _live_cases():
    d, i, q = "d", "i", "q"
    cases = []  # (lib, C name, argtypes, args, quadric, our function, our args)
    for kind in ("Solid", "Wire"):
        k = kind.lower()
        cases += [("glut", f"glut{kind}Teapot", d, [1.0], None, f"{k}_teapot", [1.0])]
        for r, sl, st in [(1.0, 16, 16), (0.7, 7, 3), (1.3, 31, 20)]:
            cases.append(("glut", f"glut{kind}Sphere", d + i + i, [r, sl, st], None, f"{k}_sphere", [r, sl, st]))
        for nm in ("Cone", "Cylinder"):
            for a in [[1.0, 2.0, 16, 8], [0.77, 0.33, 31, 7]]:
                cases.append(("glut", f"glut{kind}{nm}", d + d + i + i, a, None, f"{k}_{nm.lower()}", a))
        for a in [[0.25, 1.0, 10, 12], [0.1, 0.9, 31, 47]]:
            cases.append(("glut", f"glut{kind}Torus", d + d + i + i, a, None, f"{k}_torus", a))
        cases.append(("glut", f"glut{kind}Cube", d, [0.3], None, f"{k}_cube", [0.3]))
    glu_calls = [("gluSphere", "glu_sphere", q + d + i + i, [[1.0, 32, 16], [1.5, 12, 7], [1.0, 5, 1]]),
                 ("gluCylinder", "glu_cylinder", q + d + d + d + i + i, [[1.0, 0.5, 2.0, 10, 3], [0.0, 1.0, 1.0, 7, 2]]),
                 ("gluDisk", "glu_disk", q + d + d + i + i, [[0.0, 1.0, 10, 3], [0.5, 0.5, 8, 2]]),
                 ("gluPartialDisk", "glu_partial_disk", q + d + d + i + i + d + d,
                  [[0.5, 1.0, 10, 3, 30.0, -100.0], [0.0, 2.0, 9, 4, 45.0, 270.0]])]
    for quad in itertools.product([S.GLU_FILL, S.GLU_LINE, S.GLU_SILHOUETTE, S.GLU_POINT],
                                  [S.GLU_SMOOTH, S.GLU_FLAT, S.GLU_NONE], [S.GLU_OUTSIDE, S.GLU_INSIDE], [0, 1]):
        if quad[1] == S.GLU_FLAT and quad[0] in (S.GLU_POINT, S.GLU_SILHOUETTE):
            continue  # libGLU reads uninitialised normal caches there
        for cname, ours, types, arglist in glu_calls:
            for a in arglist:
                cases.append(("glu", cname, types, a, list(quad), ours, a))
    return cases


def test_live_stream_matches_freeglut_and_glu(tmp_path):
    glut_path = ctypes.util.find_library("glut")
    glu_path = ctypes.util.find_library("GLU")
    if not (os.environ.get("DISPLAY") and shutil.which("gcc") and glut_path and glu_path):
        pytest.skip("needs DISPLAY, gcc, freeglut and libGLU")
    shim = tmp_path / "libshim.so"
    (tmp_path / "shim.c").write_text(SHIM_C)
    r = subprocess.run(["gcc", "-O1", "-shared", "-fPIC", "-o", str(shim), str(tmp_path / "shim.c"), "-ldl"],
                       capture_output=True, text=True)
    if r.returncode:
        pytest.skip("cannot build the capture shim: " + r.stderr[-300:])
    cases = _live_cases()
    spec = tmp_path / "cases.json"
    spec.write_text(json.dumps([[list(c[:5]) for c in cases], str(tmp_path), str(shim), glut_path, glu_path]))
    r = subprocess.run([sys.executable, "-c", CAPTURE_PY, str(spec)], capture_output=True, text=True,
                       env=dict(os.environ, LD_PRELOAD=str(shim)), timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    for k, (_, cname, _, args, quad, ours, oargs) in enumerate(cases):
        real, any_n, any_t = _parse_stream(tmp_path / f"{k}.bin")
        fn = getattr(S, ours)
        mine = fn(S.Quadric(*quad[:3], bool(quad[3])), *oargs) if quad else fn(*oargs)
        what = f"{cname}{tuple(args)} {quad}"
        assert [(m, len(p)) for m, p, _, _ in real] == [(m, len(p)) for m, p, _, _ in mine], what
        for (_, p1, n1, t1), (_, p2, n2, t2) in zip(real, mine):
            assert np.array_equal(p1, p2), what
            assert (n2 is not None) == any_n and (t2 is not None) == any_t, what
            if n2 is not None:
                known = ~np.isnan(n1[:, 0])  # NaN: the caller's normal, before the first glNormal
                assert np.array_equal(n1[known], n2[known]), what
            if t2 is not None:
                assert np.array_equal(t1, t2), what
