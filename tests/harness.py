"""The differential harness: one scene, two backends, compared.

A scene is a function `scene(gl)` written against GL/GLU/GLUT names, looked up
on `gl`. It runs on fixedgl in this process and on Mesa's own fixed function
through PyOpenGL in a worker process (EGL pbuffer, or freeglut under Xvfb for
scenes that need GLUT shapes). Each backend returns the frame, the GL error
raised or reported by each call, and the values the scene's glGet calls returned.
"""
import importlib
import multiprocessing as mp
import os

import numpy as np

import fixedgl

SIZE = (128, 128)


# Calls whose results are logged and compared (glGetError's too, as an int).
LOGGED = ("glGet", "gluProject", "gluUnProject", "glIsEnabled", "gluBuild", "gluScaleImage", "glReadPixels",
          "glAreTexturesResident")


class Recorder:
    """Wraps a GL namespace: logs each call's GL error and each query's result."""

    def __init__(self, modules, error_type):
        self._modules = modules
        self._error_type = error_type
        self.log = []
        self.inside = False

    def __getattr__(self, name):
        for m in self._modules:
            if hasattr(m, name):
                v = getattr(m, name)
                break
        else:
            raise AttributeError(name)
        if not callable(v):
            return v

        def call(*args):
            try:
                result = v(*args)
            except self._error_type as e:
                self.log.append((name, int(e.err)))
                result = None
            if name == "glBegin":
                self.inside = True
            elif name == "glEnd":
                self.inside = False
            if name.startswith(LOGGED) and name != "glGetError":
                self.log.append((name, _plain(result)))
            elif name == "glGetError":
                self.log.append((name, int(result)))
            return result
        return call


def _plain(v):
    if v is None:
        return None
    if isinstance(v, bytes):
        return v
    return np.array(v, dtype=np.float64)


def _read_frame(gl, w, h):
    px = gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(px, np.uint8).reshape(h, w, 4).copy()


def _run(scene, gl, w, h):
    gl.glViewport(0, 0, w, h)
    gl.log.clear()
    scene(gl)
    gl.glFinish()
    log = list(gl.log)
    return _read_frame(gl, w, h), log


# ---- fixedgl ------------------------------------------------------------------

_ctx = None


def run_fixedgl(scene, size=SIZE):
    global _ctx
    from fixedgl import GL, GLU, GLUT, context
    if _ctx is None:
        _ctx = context.create_headless(*size)
    _ctx.reset(*size)
    gl = Recorder([GL, GLU, GLUT], fixedgl.GLError)
    return _run(scene, gl, *size)


# ---- Mesa through PyOpenGL, in a worker process ---------------------------------

def _egl_context(w, h):
    import ctypes
    from OpenGL import EGL
    d = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    EGL.eglInitialize(d, None, None)
    attrs = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8,
             EGL.EGL_BLUE_SIZE, 8, EGL.EGL_ALPHA_SIZE, 8, EGL.EGL_DEPTH_SIZE, 24,
             EGL.EGL_STENCIL_SIZE, 8, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_NONE]
    cfg, n = EGL.EGLConfig(), EGL.EGLint()
    EGL.eglChooseConfig(d, (EGL.EGLint * len(attrs))(*attrs), ctypes.pointer(cfg), 1, ctypes.pointer(n))
    surf = EGL.eglCreatePbufferSurface(d, cfg, (EGL.EGLint * 5)(EGL.EGL_WIDTH, w, EGL.EGL_HEIGHT, h, EGL.EGL_NONE))
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    ctx = EGL.eglCreateContext(d, cfg, EGL.EGL_NO_CONTEXT, None)
    EGL.eglMakeCurrent(d, surf, surf, ctx)

    def done():
        EGL.eglMakeCurrent(d, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
        EGL.eglDestroyContext(d, ctx)
        EGL.eglDestroySurface(d, surf)
    return done


def _glut_context(w, h, state={}):
    from OpenGL import GLUT
    if not state:
        GLUT.glutInit([b"reference"])
        GLUT.glutInitDisplayMode(GLUT.GLUT_DOUBLE | GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH | GLUT.GLUT_STENCIL)
        state["init"] = True
    GLUT.glutInitWindowSize(w, h)
    GLUT.glutInitWindowPosition(0, 0)
    win = GLUT.glutCreateWindow(b"reference")
    from OpenGL import GL
    GL.glDrawBuffer(GL.GL_BACK)
    GL.glReadBuffer(GL.GL_BACK)
    return lambda: GLUT.glutDestroyWindow(win)


def _worker(conn, kind):
    if kind == "egl":
        os.environ["PYOPENGL_PLATFORM"] = "egl"
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    else:
        os.environ["PYOPENGL_PLATFORM"] = "glx"
    import OpenGL.error
    from OpenGL import GL, GLU, GLUT
    make = _egl_context if kind == "egl" else _glut_context
    while True:
        req = conn.recv()
        if req is None:
            return
        module, name, kwargs, (w, h) = req
        try:
            scene = getattr(importlib.import_module(module), name)
            if kwargs:
                scene = _bound(scene, kwargs)
            done = make(w, h)
            try:
                gl = Recorder([GL, GLU, GLUT], OpenGL.error.GLError)
                conn.send(("ok", _run(scene, gl, w, h)))
            finally:
                done()
        except Exception:  # report, keep serving
            import traceback
            conn.send(("error", traceback.format_exc()))


def _bound(scene, kwargs):
    return lambda gl: scene(gl, **kwargs)


class Reference:
    """A worker process rendering scenes with PyOpenGL on Mesa's compatibility profile."""

    def __init__(self, kind="egl"):
        ctx = mp.get_context("spawn")
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker, args=(child, kind), daemon=True)
        self.proc.start()

    def run(self, scene, size=SIZE, **kwargs):
        self.conn.send((scene.__module__, scene.__name__, kwargs, size))
        status, value = self.conn.recv()
        if status != "ok":
            raise RuntimeError("reference backend failed:\n" + value)
        return value

    def close(self):
        try:
            self.conn.send(None)
        except (BrokenPipeError, OSError):
            pass
        self.proc.join(5)


# ---- scene pieces ---------------------------------------------------------------

def perspective_view(gl, eye, fovy, far, clear):
    """Clear colour and depth, depth test on, gluPerspective and a gluLookAt at the origin."""
    gl.glClearColor(*clear, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(fovy, 1.0, 1.0, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


# ---- comparison ------------------------------------------------------------------

def pixel_report(a, b):
    """Worst-channel difference per pixel: (fraction within 1 level, count beyond 2, max)."""
    d = np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)
    return float((d <= 1).mean()), int((d > 2).sum()), int(d.max())


def assert_images_match(ours, ref, within1=0.999, beyond2=0):
    frac, far, worst = pixel_report(ours, ref)
    assert frac >= within1 and far <= beyond2, (
        f"{frac:.5f} of pixels within 1 level (need {within1}), {far} beyond 2 "
        f"(allowed {beyond2}), worst {worst}")


def assert_logs_match(ours, ref, atol=1e-6):
    assert [n for n, _ in ours] == [n for n, _ in ref], (ours, ref)
    for (name, a), (_, b) in zip(ours, ref):
        if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
            assert a is not None and b is not None, (name, a, b)
            assert np.shape(a) == np.shape(b), (name, a, b)
            scale = max(1.0, float(np.abs(b[np.isfinite(b)]).max(initial=0)))
            assert np.allclose(a, b, rtol=2e-7 * 4, atol=atol * scale, equal_nan=True), (name, a, b)
        else:
            assert a == b, (name, a, b)


def compare(reference, scene, size=SIZE, beyond2=0, **kwargs):
    """Run a scene on both backends; assert images, error codes and queries agree."""
    ref_img, ref_log = reference.run(scene, size, **kwargs)
    ours_img, ours_log = run_fixedgl(_bound(scene, kwargs) if kwargs else scene, size)
    assert_logs_match(ours_log, ref_log)
    assert_images_match(ours_img, ref_img, beyond2=beyond2)
    return ours_img, ref_img
