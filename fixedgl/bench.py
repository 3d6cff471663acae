"""Benchmark scenes, run on PyOpenGL (Mesa's own fixed function, in a worker process)
and on fixedgl (headless) in one run; prints the median frame time of each and the
speed-up (PyOpenGL's time / fixedgl's).

    python -m fixedgl.bench [--frames N] [--scene NAME ...] [--size WxH] [--no-error-checking]

A scene is `scene(gl, frame)` drawing one frame with the GL/GLU/GLUT names found on
`gl` (a namespace of one backend's functions), as a display callback would. A frame's
time includes glFinish and reading one pixel back, so the GPU's work counts. Both
backends run with their error checking as users get it (on), unless told otherwise.
PyOpenGL draws on an EGL pbuffer, or in a freeglut window (DISPLAY, e.g. Xvfb) for
scenes that need GLUT shapes. Add scenes to SCENES.
"""
import argparse
import ctypes
import math
import multiprocessing as mp
import os
import statistics
import sys
import time
import timeit
import types

WARMUP = 3
LIGHT_COLORS = [(1.0, 1.0, 1.0), (1.0, 0.3, 0.3), (0.3, 1.0, 0.3), (0.3, 0.3, 1.0),
                (0.8, 0.8, 0.2), (0.2, 0.8, 0.8), (0.8, 0.2, 0.8), (0.5, 0.5, 0.5)]


# ---- scenes ------------------------------------------------------------------------------

def _camera(gl, eye=(0.0, 6.0, 14.0), fovy=45.0, near=0.5, far=100.0):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(fovy, 1.0, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def floor(gl, frame, n=120):
    """The course floor: n x n GL_QUADS in immediate mode, a glColor3f per quad and a
    glNormal3f + glVertex3f per vertex, lighting off."""
    _floor_view(gl, frame)
    _floor_quads(gl, n)


def _floor_view(gl, frame):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _camera(gl)
    gl.glRotatef(0.5 * frame, 0.0, 1.0, 0.0)


def _floor_quads(gl, n):
    glBegin, glEnd, glColor3f, glNormal3f, glVertex3f = (
        gl.glBegin, gl.glEnd, gl.glColor3f, gl.glNormal3f, gl.glVertex3f)
    s = 20.0 / n
    glBegin(gl.GL_QUADS)
    for i in range(n):
        x = -10.0 + i * s
        for j in range(n):
            z = -10.0 + j * s
            if (i + j) & 1:
                glColor3f(0.9, 0.9, 0.9)
            else:
                glColor3f(0.2, 0.3, 0.5)
            glNormal3f(0.0, 1.0, 0.0)
            glVertex3f(x, 0.0, z)
            glNormal3f(0.0, 1.0, 0.0)
            glVertex3f(x, 0.0, z + s)
            glNormal3f(0.0, 1.0, 0.0)
            glVertex3f(x + s, 0.0, z + s)
            glNormal3f(0.0, 1.0, 0.0)
            glVertex3f(x + s, 0.0, z)
    glEnd()


FLOOR_LIST = 1


def floorlist(gl, frame, n=120):
    """The floor compiled once into a display list (at the first frame), replayed."""
    if not gl.glIsList(FLOOR_LIST):
        gl.glNewList(FLOOR_LIST, gl.GL_COMPILE)
        _floor_quads(gl, n)
        gl.glEndList()
    _floor_view(gl, frame)
    gl.glCallList(FLOOR_LIST)


_floor_arrays = {}      # id(gl) -> (vertices, colours, normals) of the floor, float32


def floorarrays(gl, frame, n=120):
    """The floor's geometry from client arrays (numpy, built once): glDrawArrays(GL_QUADS)."""
    arrays = _floor_arrays.get(id(gl))
    if arrays is None:
        import numpy as np
        s = 20.0 / n
        i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
        x, z = (-10.0 + i * s).ravel(), (-10.0 + j * s).ravel()
        y = np.zeros_like(x)
        v = np.stack([np.stack([x, y, z], 1), np.stack([x, y, z + s], 1), np.stack([x + s, y, z + s], 1),
                      np.stack([x + s, y, z], 1)], 1).reshape(-1, 3)
        c = np.where(((i + j) & 1).ravel()[:, None], (0.9, 0.9, 0.9), (0.2, 0.3, 0.5))
        arrays = _floor_arrays[id(gl)] = (np.ascontiguousarray(v, np.float32),
                                          np.ascontiguousarray(np.repeat(c, 4, 0), np.float32),
                                          np.tile(np.array([[0.0, 1.0, 0.0]], np.float32), (len(v), 1)))
    v, c, nrm = arrays
    _floor_view(gl, frame)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, v)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, c)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)


def _lights(gl, frame, lights):
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(lights):
        light = gl.GL_LIGHT0 + i
        gl.glEnable(light)
        a = 0.8 * i + 0.05 * frame
        gl.glLightfv(light, gl.GL_POSITION, (5.0 * math.cos(a), 3.0, 5.0 * math.sin(a), 1.0))
        gl.glLightfv(light, gl.GL_DIFFUSE, LIGHT_COLORS[i] + (1.0,))
        gl.glLightfv(light, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, 0.05)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)


def _lit_mesh(gl, frame, lights, n=90):
    """A rippled height field of n x n cells as GL_TRIANGLE_STRIPs in immediate mode,
    a glNormal3f + glVertex3f per vertex, under `lights` positional lights."""
    glBegin, glEnd, glNormal3f, glVertex3f = gl.glBegin, gl.glEnd, gl.glNormal3f, gl.glVertex3f
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _camera(gl, (0.0, 7.0, 11.0))
    _lights(gl, frame, lights)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.6, 0.7, 0.9, 1.0))
    s = 16.0 / n
    rows = []
    for i in range(n + 1):
        x = -8.0 + i * s
        row = []
        for j in range(n + 1):
            z = -8.0 + j * s
            y = 0.4 * math.sin(x) * math.cos(z)
            nx, nz = -0.4 * math.cos(x) * math.cos(z), 0.4 * math.sin(x) * math.sin(z)
            row.append((x, y, z, nx, nz))
        rows.append(row)
    for i in range(n):
        glBegin(gl.GL_TRIANGLE_STRIP)
        for a, b in zip(rows[i], rows[i + 1]):
            glNormal3f(a[3], 1.0, a[4])
            glVertex3f(a[0], a[1], a[2])
            glNormal3f(b[3], 1.0, b[4])
            glVertex3f(b[0], b[1], b[2])
        glEnd()


def lit1(gl, frame):
    _lit_mesh(gl, frame, 1)


def lit8(gl, frame):
    _lit_mesh(gl, frame, 8)


def _lit_spheres(gl, frame, lights, slices=64, stacks=48):
    """16 finely tessellated spheres (gluSphere 64 x 48) under `lights` positional lights
    with attenuation and a local viewer: the vertex stage's lighting dominates."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _camera(gl, (0.0, 2.0, 12.0), near=1.0, far=50.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    _lights(gl, frame, lights)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    q = gl.gluNewQuadric()
    for k in range(16):
        gl.glPushMatrix()
        gl.glTranslatef(-4.5 + 3.0 * (k % 4), -3.0 + 2.0 * (k // 4), 0.0)
        gl.glColor3f(0.3 + 0.04 * k, 0.5, 0.9 - 0.04 * k)
        gl.gluSphere(q, 0.9, slices, stacks)
        gl.glPopMatrix()
    gl.gluDeleteQuadric(q)


def lights1(gl, frame):
    _lit_spheres(gl, frame, 1)


def lights8(gl, frame):
    _lit_spheres(gl, frame, 8)


def spotquad(gl, frame, n=1):
    """demos/spotlight.py's floor as one quad (n x n quads): per-vertex lighting misses
    the spot, which lights none of the corners; per-pixel lighting shows it."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    _camera(gl, (0.0, 12.0, 18.0), 60.0, 1.0)
    a = 0.05 * frame
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0 * math.cos(a), 10.0, 2.0 * math.sin(a), 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, -1.0, 0.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 15.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 2.0)
    gl.glColor3f(0.8, 0.8, 0.8)
    gl.glNormal3f(0.0, 1.0, 0.0)
    s = 40.0 / n
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        for j in range(n):
            x, z = -20.0 + i * s, -20.0 + j * s
            for dx, dz in ((0, 0), (0, 1), (1, 1), (1, 0)):
                gl.glVertex3f(x + dx * s, 0.0, z + dz * s)
    gl.glEnd()


def teapots(gl, frame):
    """64 lit glutSolidTeapots, 8 x 8, one light."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _camera(gl, (0.0, 9.0, 16.0))
    _lights(gl, frame, 1)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    for k in range(64):
        gl.glPushMatrix()
        gl.glTranslatef(-7.0 + 2.0 * (k % 8), 0.0, -7.0 + 2.0 * (k // 8))
        gl.glRotatef(3.0 * frame + 11.0 * k, 0.0, 1.0, 0.0)
        gl.glColor3f(0.4 + 0.008 * k, 0.6, 0.9 - 0.008 * k)
        gl.glutSolidTeapot(0.7)
        gl.glPopMatrix()


def humanoids(gl, frame):
    """36 humanoids of 7 parts, each part glPushMatrix, glTranslatef, glRotatef,
    glColor3f, glScalef, glutSolidCube, glPopMatrix; lit, colour material."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _camera(gl, (0.0, 8.0, 18.0))
    _lights(gl, frame, 1)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    parts = [(0.0, 1.5, 0.0, 1.0, 1.4, 0.6), (0.0, 2.6, 0.0, 0.6, 0.6, 0.6), (-0.7, 1.6, 0.0, 0.3, 1.2, 0.3),
             (0.7, 1.6, 0.0, 0.3, 1.2, 0.3), (-0.3, 0.4, 0.0, 0.35, 1.2, 0.35), (0.3, 0.4, 0.0, 0.35, 1.2, 0.35),
             (0.0, 0.9, 0.0, 0.9, 0.2, 0.5)]
    for k in range(36):
        gl.glPushMatrix()
        gl.glTranslatef(-7.5 + 3.0 * (k % 6), 0.0, -7.5 + 3.0 * (k // 6))
        for j, (x, y, z, sx, sy, sz) in enumerate(parts):
            gl.glPushMatrix()
            gl.glTranslatef(x, y, z)
            gl.glRotatef(5.0 * frame + 10.0 * j, 0.0, 1.0, 0.0)
            gl.glColor3f(0.3 + 0.1 * j, 0.5, 0.9 - 0.02 * k)
            gl.glScalef(sx, sy, sz)
            gl.glutSolidCube(1.0)
            gl.glPopMatrix()
        gl.glPopMatrix()


def _small_batches(gl, frame, n):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _camera(gl, (0.0, 0.0, 30.0))
    side = int(math.sqrt(n))
    d = 20.0 / side
    for k in range(n):
        gl.glPushMatrix()
        gl.glTranslatef(-10.0 + d * (k % side), -10.0 + d * (k // side), 0.0)
        gl.glColor3f(0.2 + 0.6 * ((k * 7) % 10) / 10.0, 0.5, 0.8)
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex3f(0.0, 0.0, 0.0)
        gl.glVertex3f(0.8 * d, 0.0, 0.0)
        gl.glVertex3f(0.8 * d, 0.8 * d, 0.0)
        gl.glVertex3f(0.0, 0.8 * d, 0.0)
        gl.glEnd()
        gl.glPopMatrix()


def smallbatches(gl, frame):
    """2000 quads, each its own glBegin/glEnd under its own glTranslatef."""
    _small_batches(gl, frame, 2000)


def smallbatches100k(gl, frame):
    """100,000 quads, each its own glBegin/glEnd under its own glTranslatef."""
    _small_batches(gl, frame, 100_000)


def stripfan(gl, frame, n=2000, cols=45, step=0.45, size=0.4):
    """Alternating GL_TRIANGLE_STRIP and GL_TRIANGLE_FAN batches, no matrix change."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _camera(gl, (0.0, 0.0, 30.0))
    for k in range(n):
        x, y = -10.0 + step * (k % cols), -10.0 + step * (k // cols)
        gl.glBegin(gl.GL_TRIANGLE_STRIP if k & 1 else gl.GL_TRIANGLE_FAN)
        gl.glVertex3f(x, y, 0.0)
        gl.glVertex3f(x + size, y, 0.0)
        gl.glVertex3f(x + size, y + size, 0.0)
        gl.glVertex3f(x, y + size, 0.0)
        gl.glEnd()


def stripfan100k(gl, frame):
    """100,000 alternating strips and fans, a 317-wide grid over the same square."""
    step = 20.0 / 317
    stripfan(gl, frame, 100_000, 317, step, 0.8 * step)


def _tess_contours(teeth=64, holes=6):
    gear = []
    for k in range(4 * teeth):
        r = 9.0 if (k // 2) % 2 else 7.5
        a = 2 * math.pi * k / (4 * teeth)
        gear.append((r * math.cos(a), r * math.sin(a), 0.0))
    out = [gear]
    for h in range(holes):      # clockwise holes
        cx, cy = 4.5 * math.cos(2 * math.pi * h / holes), 4.5 * math.sin(2 * math.pi * h / holes)
        out.append([(cx + math.cos(-2 * math.pi * i / 16), cy + math.sin(-2 * math.pi * i / 16), 0.0)
                    for i in range(16)])
    star = [(2.5 * math.cos(4 * math.pi * i / 9), 2.5 * math.sin(4 * math.pi * i / 9), 0.0) for i in range(9)]
    return out, [star]


_TESS = _tess_contours()


def tess(gl, frame):
    """The GLU tessellator each frame: a 64-tooth gear (256 vertices) with six 16-vertex
    holes, and a self-intersecting 9-point star (COMBINE callbacks), drawn with glBegin /
    glVertex3d from its callbacks. The same vertex tuples every frame, as a program
    keeps its polygon (fixedgl replays its trace: fixedgl.tess.TRACES)."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _camera(gl, (0.0, 0.0, 30.0))
    t = gl.gluNewTess()
    vertex = gl.glVertex3d
    gl.gluTessCallback(t, gl.GLU_TESS_BEGIN, gl.glBegin)
    gl.gluTessCallback(t, gl.GLU_TESS_VERTEX, lambda v: vertex(*v))
    gl.gluTessCallback(t, gl.GLU_TESS_END, gl.glEnd)
    gl.gluTessCallback(t, gl.GLU_TESS_COMBINE, lambda c, d, w: (c[0], c[1], c[2]))
    gl.gluTessProperty(t, gl.GLU_TESS_WINDING_RULE, gl.GLU_TESS_WINDING_NONZERO)
    for polygon in _TESS:
        gl.gluTessBeginPolygon(t, None)
        for contour in polygon:
            gl.gluTessBeginContour(t)
            for p in contour:
                gl.gluTessVertex(t, p, p)
            gl.gluTessEndContour(t)
        gl.gluTessEndPolygon(t)
    gl.gluDeleteTess(t)


_floor_textures = {}     # id(gl) -> texture name of the texfloor checker


def texfloor(gl, frame, n=120):
    """The course floor textured: n x n GL_QUADS in immediate mode, a glTexCoord2f +
    glVertex3f per vertex, an 8 x 8 RGB checker with GL_MODULATE and GL_LINEAR."""
    glBegin, glEnd, glTexCoord2f, glVertex3f = gl.glBegin, gl.glEnd, gl.glTexCoord2f, gl.glVertex3f
    tex = _floor_textures.get(id(gl))
    if tex is None or not gl.glIsTexture(tex):
        tex = _floor_textures[id(gl)] = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        img = bytes(v for i in range(8) for j in range(8) for v in ((230, 230, 230) if (i + j) & 1 else (50, 80, 130)))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _camera(gl)
    gl.glRotatef(0.5 * frame, 0.0, 1.0, 0.0)
    gl.glColor3f(0.9, 0.8, 0.7)
    s = 20.0 / n
    t = 1.0 / 8
    glBegin(gl.GL_QUADS)
    for i in range(n):
        x = -10.0 + i * s
        for j in range(n):
            z = -10.0 + j * s
            glTexCoord2f(i * t, j * t)
            glVertex3f(x, 0.0, z)
            glTexCoord2f(i * t, j * t + t)
            glVertex3f(x, 0.0, z + s)
            glTexCoord2f(i * t + t, j * t + t)
            glVertex3f(x + s, 0.0, z + s)
            glTexCoord2f(i * t + t, j * t)
            glVertex3f(x + s, 0.0, z)
    glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)


def animated(gl, frame):
    """The course-style animated program of demos/animated.py as a scene: a GL_LINES grid
    floor unlit, a lit colour-material teapot turning 5 degrees a frame."""
    gl.glClearColor(0.9, 0.95, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(45.0, 1.0, 1.0, 200.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(0.0, 6.0, 20.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (10.0, 20.0, 10.0, 1.0))
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(0.3, 0.3, 0.3)
    gl.glBegin(gl.GL_LINES)
    for i in range(-20, 21, 2):
        gl.glVertex3f(-20.0, 0.0, float(i))
        gl.glVertex3f(20.0, 0.0, float(i))
        gl.glVertex3f(float(i), 0.0, -20.0)
        gl.glVertex3f(float(i), 0.0, 20.0)
    gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 1.5, 0.0)
    gl.glRotatef((5.0 * frame) % 360.0, 0.0, 1.0, 0.0)
    gl.glColor3f(0.9, 0.5, 0.1)
    gl.glutSolidTeapot(2.0)
    gl.glPopMatrix()


# name -> (scene, needs GLUT, lit)
def nurbs(gl, frame):
    """16 lit NURBS surfaces (the Red Book's surface.c hill, GLU_SAMPLING_TOLERANCE 10),
    each sampled and drawn by GLU at every frame."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glEnable(gl.GL_NORMALIZE)
    _camera(gl, (0.0, 9.0, 16.0))
    _lights(gl, frame, 1)
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, 10.0)
    knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    net = [[[0.5 * (u - 1.5), 0.5 * (v - 1.5), 0.75 if u in (1, 2) and v in (1, 2) else -0.75]
            for v in range(4)] for u in range(4)]
    for k in range(16):
        gl.glPushMatrix()
        gl.glTranslatef(-6.0 + 4.0 * (k % 4), 0.0, -6.0 + 4.0 * (k // 4))
        gl.glRotatef(-90.0 + 2.0 * frame, 1.0, 0.0, 0.0)
        gl.gluBeginSurface(nurb)
        gl.gluNurbsSurface(nurb, knots, knots, net, gl.GL_MAP2_VERTEX_3)
        gl.gluEndSurface(nurb)
        gl.glPopMatrix()
    gl.gluDeleteNurbsRenderer(nurb)


SCENES = {
    "floor": (floor, False, False),
    "texfloor": (texfloor, False, False),
    "floorlist": (floorlist, False, False),
    "floorarrays": (floorarrays, False, False),
    "lit1": (lit1, False, True),
    "lit8": (lit8, False, True),
    "lights1": (lights1, False, True),
    "lights8": (lights8, False, True),
    "teapots": (teapots, True, True),
    "humanoids": (humanoids, True, False),
    "smallbatches": (smallbatches, False, False),
    "smallbatches100k": (smallbatches100k, False, False),
    "stripfan": (stripfan, False, False),
    "stripfan100k": (stripfan100k, False, False),
    "tess": (tess, False, False),
    "animated": (animated, True, True),
    "spotquad": (spotquad, False, True),
    "nurbs": (nurbs, False, True),
}

# The scenes whose meshes refine: the same frame finely tessellated, per-vertex lighting
# sampled at about every pixel (the "true" image the report measures per-pixel lighting by).
FINE = {
    "lights1": lambda gl, frame: _lit_spheres(gl, frame, 1, 256, 192),
    "lights8": lambda gl, frame: _lit_spheres(gl, frame, 8, 256, 192),
    "spotquad": lambda gl, frame: spotquad(gl, frame, 200),
}

_IDENT = (1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0)


def _calls(gl):
    """The per-call table: (name, function of no arguments), each on the given backend."""
    q = gl.gluNewQuadric()
    return [
        ("glRotatef", lambda: gl.glRotatef(30.0, 0.0, 1.0, 0.0)),
        ("gluLookAt (glLoadIdentity)", lambda: (gl.glLoadIdentity(),
                                               gl.gluLookAt(0.0, 6.0, 14.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0))),
        ("glTranslatef", lambda: gl.glTranslatef(0.001, 0.0, 0.0)),
        ("glutSolidCube", lambda: gl.glutSolidCube(1.0)),
        ("glScalef", lambda: gl.glScalef(1.0, 1.0, 1.0)),
        ("glPushMatrix+glPopMatrix", lambda: (gl.glPushMatrix(), gl.glPopMatrix())),
        ("glLightfv(GL_POSITION)", lambda: gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))),
        ("glutSolidSphere", lambda: gl.glutSolidSphere(1.0, 16, 16)),
        ("glMultMatrixf", lambda: gl.glMultMatrixf(_IDENT)),
        ("glRotated", lambda: gl.glRotated(30.0, 0.0, 1.0, 0.0)),
        ("glScaled", lambda: gl.glScaled(1.0, 1.0, 1.0)),
        ("glTranslated", lambda: gl.glTranslated(0.001, 0.0, 0.0)),
        ("glLoadMatrixf", lambda: gl.glLoadMatrixf(_IDENT)),
        ("glMaterialf", lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40.0)),
        ("glNormal3f", lambda: gl.glNormal3f(0.0, 1.0, 0.0)),
        ("gluPerspective (glLoadIdentity)", lambda: (gl.glLoadIdentity(), gl.gluPerspective(45.0, 1.0, 0.5, 100.0))),
        ("gluCylinder", lambda: gl.gluCylinder(q, 1.0, 1.0, 1.0, 16, 4)),
        ("glutSolidTorus", lambda: gl.glutSolidTorus(0.3, 1.0, 16, 16)),
    ]


def _time_calls(gl, n=20_000):
    """Seconds per call of each of _calls (best of 3 x n, each with the glFinish that draws
    what they left), in a lit scene with depth test, drawn into 4 x 4 pixels: the calls'
    cost, what they set the GL doing included, without the rasterization of 20,000
    shapes piled on one another."""
    gl.glViewport(0, 0, 4, 4)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    _camera(gl)
    out = {}
    for name, fn in _calls(gl):
        gl.glPushMatrix()
        best = float("inf")
        for _ in range(3):
            t = time.perf_counter()
            for _ in range(n):
                fn()
            gl.glFinish()
            best = min(best, time.perf_counter() - t)
        out[name] = best / n
        gl.glPopMatrix()
    return out


def _time_frames(scene, gl, frames, cpu=None):
    """Median seconds per frame, after WARMUP frames (compiles, caches meshes); cpu: a
    list given the process's CPU seconds per frame (all threads: llvmpipe's too)."""
    times = []
    for f in range(-WARMUP, frames):
        if f == 0:
            c = time.process_time()
        t = time.perf_counter()
        scene(gl, max(f, 0))
        gl.glFinish()
        gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        if f >= 0:
            times.append(time.perf_counter() - t)
    if cpu is not None:
        cpu.append((time.process_time() - c) / frames)
    return statistics.median(times)


def _timed(names, gl, frames):
    """{scene: median seconds per frame}, and "_cpu": {scene: CPU seconds per frame}."""
    result, cpu = {}, {}
    for n in names:
        c = []
        result[n] = _time_frames(SCENES[n][0], gl, frames, c)
        cpu[n] = c[0]
    result["_cpu"] = cpu
    return result


def _namespace(*modules):
    return types.SimpleNamespace(**{n: getattr(m, n) for m in modules for n in dir(m)
                                    if n.startswith(("gl", "GL"))})


def _empty(x, y, z):
    pass


def _vertex_cost(gl, n=200_000):
    """Seconds per glVertex3f between glBegin/glEnd, and per call of an empty function."""
    glVertex3f = gl.glVertex3f

    def vertices():
        for _ in range(n):
            glVertex3f(1.0, 2.0, 3.0)

    def empties():
        for _ in range(n):
            _empty(1.0, 2.0, 3.0)

    best_v = best_e = float("inf")
    for _ in range(5):
        gl.glBegin(gl.GL_POINTS)
        best_v = min(best_v, timeit.timeit(vertices, number=1))
        gl.glEnd()
        gl.glFinish()
        best_e = min(best_e, timeit.timeit(empties, number=1))
    return best_v / n, best_e / n


# ---- PyOpenGL on Mesa, in a worker process --------------------------------------------------

def _egl_pbuffer(w, h):
    """A compatibility-profile context on an EGL pbuffer, made through libEGL with ctypes
    (PyOpenGL's own EGL module cannot be imported with its error checking off)."""
    egl = ctypes.CDLL("libEGL.so.1")
    vp = ctypes.c_void_p
    u = ctypes.c_uint
    for name, res, args in [("eglGetDisplay", vp, [vp]), ("eglInitialize", u, [vp, vp, vp]),
                            ("eglChooseConfig", u, [vp, vp, vp, ctypes.c_int, vp]),
                            ("eglCreatePbufferSurface", vp, [vp, vp, vp]), ("eglBindAPI", u, [u]),
                            ("eglCreateContext", vp, [vp, vp, vp, vp]), ("eglMakeCurrent", u, [vp] * 4)]:
        f = getattr(egl, name)
        f.restype, f.argtypes = res, args
    d = egl.eglGetDisplay(None)
    egl.eglInitialize(d, None, None)
    attrs = (ctypes.c_int * 15)(0x3033, 0x1, 0x3024, 8, 0x3023, 8, 0x3022, 8, 0x3021, 8, 0x3025, 24,
                                0x3040, 0x8, 0x3038)    # pbuffer, RGBA8, depth 24, OpenGL
    cfg, n = vp(), ctypes.c_int()
    if not egl.eglChooseConfig(d, attrs, ctypes.byref(cfg), 1, ctypes.byref(n)) or not n.value:
        raise RuntimeError("no EGL config for a pbuffer")
    surf = egl.eglCreatePbufferSurface(d, cfg, (ctypes.c_int * 5)(0x3057, w, 0x3056, h, 0x3038))
    egl.eglBindAPI(0x30A2)
    ctx = egl.eglCreateContext(d, cfg, None, None)
    if not egl.eglMakeCurrent(d, surf, surf, ctx):
        raise RuntimeError("eglMakeCurrent failed")


def _glut_window(w, h):
    from OpenGL import GLUT
    GLUT.glutInit([b"bench"])
    GLUT.glutInitDisplayMode(GLUT.GLUT_SINGLE | GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH)
    GLUT.glutInitWindowSize(w, h)
    GLUT.glutCreateWindow(b"fixedgl bench")


def _pyopengl_worker(kind, names, frames, size, checking, out):
    try:
        os.environ["PYOPENGL_PLATFORM"] = "egl" if kind == "egl" else "glx"
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        import OpenGL
        OpenGL.ERROR_CHECKING = checking
        from OpenGL import GL, GLU, GLUT
        if kind == "egl":
            _egl_pbuffer(*size)
        else:
            _glut_window(*size)
        gl = _namespace(GL, GLU, GLUT)
        gl.glViewport(0, 0, *size)
        result = _timed([n for n in names if n != "_calls"], gl, frames)
        if "_calls" in names:
            result["_calls"] = _time_calls(gl)
        result["_vertex"] = _vertex_cost(gl)
        result["_renderer"] = GL.glGetString(GL.GL_RENDERER).decode()
        out.put(result)
    except Exception as e:      # reported by the parent
        out.put({"_error": f"{type(e).__name__}: {e}"})


def run_pyopengl(kind, names, frames, size, checking=True):
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    p = ctx.Process(target=_pyopengl_worker, args=(kind, names, frames, size, checking, q), daemon=True)
    p.start()
    result = q.get()
    p.join(10)
    if "_error" in result:
        raise RuntimeError(f"PyOpenGL ({kind}) failed: {result['_error']}")
    return result


# ---- fixedgl ----------------------------------------------------------------------------------

def run_fixedgl(names, frames, size, checking=True, specialize=True):
    import fixedgl
    from fixedgl import GL, GLU, GLUT, context, current
    saved = fixedgl.ERROR_CHECKING, fixedgl.hint(specialize=specialize)
    fixedgl.ERROR_CHECKING = checking
    try:
        ctx = current.context() or context.create_headless(*size)
        gl = _namespace(GL, GLU, GLUT)
        result = {"_cpu": {}}
        for n in names:
            ctx.reset(*size)
            if n == "_calls":
                result[n] = _time_calls(gl)
            else:
                one = _timed([n], gl, frames)
                result[n], result["_cpu"][n] = one[n], one["_cpu"][n]
        ctx.reset(*size)
        result["_vertex"] = _vertex_cost(gl)
        result["_renderer"] = ctx.mgl.info.get("GL_RENDERER", "?")
        return result
    finally:
        fixedgl.ERROR_CHECKING = saved[0]
        fixedgl.hint(**saved[1])


# ---- the floor: the same geometry through raw moderngl -----------------------------------------

RAW = {"floorarrays": "floorlist"}      # scenes drawn as another scene's floor


def run_raw(names, frames, size):
    """Seconds per frame of the raw-moderngl floor (report.py's, in a worker process) of
    each scene that has one."""
    from . import report
    floors = {n: RAW.get(n, n) for n in names if RAW.get(n, n) in report.FLOOR_SCENES}
    if not floors:
        return {}
    result = report.run_floor([("scene", f, frames) for f in dict.fromkeys(floors.values())], size)
    return {n: result[("scene", f)][0] for n, f in floors.items()}


# ---- command line -------------------------------------------------------------------------------

def _size(text):
    w, _, h = text.lower().partition("x")
    return int(w), int(h or w)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m fixedgl.bench", description=__doc__.splitlines()[0])
    ap.add_argument("--scene", action="append", choices=list(SCENES) + ["vertex"],
                    help="a scene to run (repeatable; default: all)")
    ap.add_argument("--frames", type=int, default=20, help="timed frames per scene (after %d warm-up)" % WARMUP)
    ap.add_argument("--size", type=_size, default=(512, 512), help="framebuffer size, WxH")
    ap.add_argument("--no-error-checking", action="store_true",
                    help="run both with error checking off (OpenGL.ERROR_CHECKING / fixedgl.ERROR_CHECKING)")
    ap.add_argument("--no-raw", action="store_true", help="leave out the raw-moderngl floor of each scene")
    ap.add_argument("--calls", action="store_true",
                    help="only the per-call table (microseconds per call, both backends, one run)")
    ap.add_argument("--rounds", type=int, default=1,
                    help="runs of each backend, in turn; the fastest of each scene (or call, with --calls) is kept")
    ap.add_argument("--report", metavar="DIR", default=None,
                    help="write the speed-against-error report (report.md, report.csv, charts) into DIR")
    ap.add_argument("--quick", action="store_true", help="with --report: a short run (fewer frames, smaller sizes)")
    ap.add_argument("--max-vertices", type=float, default=None, help="with --report: the largest vertex count")
    ap.add_argument("--max-calls", type=float, default=None, help="with --report: the largest draw-call count")
    a = ap.parse_args(argv)
    if a.report:
        from .report import main_report
        return main_report(a)
    if a.calls:
        return _main_calls(a)
    checking = not a.no_error_checking
    wanted = a.scene or list(SCENES) + ["vertex"]
    names = [n for n in wanted if n in SCENES]
    try:
        import OpenGL  # noqa: F401
    except ImportError:
        print("the benchmark compares with PyOpenGL, a test dependency: pip install -e .[test]")
        return 2

    glut_names = [n for n in names if SCENES[n][1]]
    if glut_names and not os.environ.get("DISPLAY"):
        for n in glut_names:
            print(f"{n}: skipped, PyOpenGL's freeglut needs an X display (e.g. Xvfb :99 & DISPLAY=:99)")
            names.remove(n)
        glut_names = []
    egl_names = [n for n in names if not SCENES[n][1]]

    from .freeglut.frames import Progress
    progress = Progress(after=0.0)
    ref, ours = None, None
    for r in range(max(1, a.rounds)):      # in turn, so both see the same load; the fastest of each kept
        of = f" (round {r + 1} of {a.rounds})" if a.rounds > 1 else ""
        progress.update(f"bench: PyOpenGL, {len(egl_names)} scenes on EGL{of}")
        one = run_pyopengl("egl", egl_names, a.frames, a.size, checking)
        if glut_names:
            progress.update(f"bench: PyOpenGL, {len(glut_names)} scenes in freeglut{of}")
            glut = run_pyopengl("glut", glut_names, a.frames, a.size, checking)
            one.update({k: v for k, v in glut.items() if not k.startswith("_")})
            one["_cpu"].update(glut["_cpu"])
        ref = _fastest(ref, one, names)
        progress.update(f"bench: fixedgl, {len(names)} scenes{of}")
        ours = _fastest(ours, run_fixedgl(names, a.frames, a.size, checking), names)
    lit = [n for n in names if SCENES[n][2]]
    generic = special = {}
    if lit:     # the gain column: generic (all 8 lights) and specialized programs in turn, the best of each
        generic = run_fixedgl(lit, a.frames, a.size, checking, specialize=False)
        special = _fastest(dict(ours, _cpu=dict(ours["_cpu"])), run_fixedgl(lit, a.frames, a.size, checking), lit)
        generic = _fastest(generic, run_fixedgl(lit, a.frames, a.size, checking, specialize=False), lit)

    raw = {}
    if not a.no_raw:
        progress.update("bench: raw moderngl")
        raw = run_raw(names, a.frames, a.size)
    progress.close()
    print(f"PyOpenGL on {ref['_renderer']}; fixedgl on {ours['_renderer']}; {a.size[0]}x{a.size[1]}, "
          f"median of {a.frames} frames{f', the fastest of {a.rounds} rounds' if a.rounds > 1 else ''}, "
          f"error checking {'on' if checking else 'off'}")
    print(f"{'scene':10} {'PyOpenGL ms':>12} {'fixedgl ms':>11} {'speed-up':>9}   {'CPU ms':>13} {'':>6}"
          f"   {'raw ms':>7} {'/ raw':>6}   {'all 8 lights ms':>15} {'gain':>5}")
    for n in names:
        line = f"{n:10} {ref[n] * 1e3:12.2f} {ours[n] * 1e3:11.2f} {ref[n] / ours[n]:8.2f}x"
        rc, oc = ref["_cpu"][n], ours["_cpu"][n]
        line += f"   {rc * 1e3:6.2f} {oc * 1e3:6.2f} {rc / oc:5.2f}x"
        line += f"   {raw[n] * 1e3:7.2f} {ours[n] / raw[n]:5.2f}x" if n in raw else f"   {'-':>7} {'-':>6}"
        if n in generic:
            line += f"   {generic[n] * 1e3:15.2f} {generic[n] / special[n]:4.2f}x"
        print(line)
    if "vertex" in wanted:
        for who, r in (("fixedgl", ours), ("PyOpenGL", ref)):
            v, e = r["_vertex"]
            print(f"glVertex3f ({who}): {v * 1e9:.0f} ns, {v / e:.2f} x an empty Python call ({e * 1e9:.0f} ns)")
    print("CPU ms = the process's CPU time per frame, PyOpenGL's and fixedgl's, llvmpipe's threads included (less "
          "swayed by a busy machine than the frame time), and their ratio")
    print("speed-up = PyOpenGL's frame time / fixedgl's; raw = the same geometry through raw moderngl (buffers "
          "uploaded once, indexed, instanced, one hand-written shader); / raw = fixedgl's time / raw's; gain = the "
          "all-8-lights program's (specialize off) time / the specialized one's")
    return 0


def _fastest(kept, result, names):
    """kept with each scene's time (and its CPU time) replaced by result's where faster."""
    if kept is None:
        return result
    for n in names:
        if result[n] < kept[n]:
            kept[n], kept["_cpu"][n] = result[n], result["_cpu"][n]
    return kept


def _main_calls(a):
    checking = not a.no_error_checking
    kind = "glut" if os.environ.get("DISPLAY") else "egl"
    names = ["_calls"]
    ref, ours = {}, {}
    for _ in range(max(1, a.rounds)):       # in turn, so both see the same load
        for kept, r in ((ref, run_pyopengl(kind, names, a.frames, a.size, checking)["_calls"]),
                        (ours, run_fixedgl(names, a.frames, a.size, checking)["_calls"])):
            for name, t in r.items():
                kept[name] = min(t, kept.get(name, t))
    rounds = f", the fastest of {a.rounds} rounds" if a.rounds > 1 else ""
    print(f"per call, best of 3 x 20,000{rounds}; error checking {'on' if checking else 'off'}; "
          f"PyOpenGL through {kind}")
    print(f"{'call':34} {'PyOpenGL us':>12} {'fixedgl us':>11} {'ratio':>7}")
    for name in ours:
        if name in ref:
            print(f"{name:34} {ref[name] * 1e6:12.2f} {ours[name] * 1e6:11.2f} {ours[name] / ref[name]:6.2f}x")
    print("ratio = fixedgl's time / PyOpenGL's (below 1: fixedgl is faster)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
