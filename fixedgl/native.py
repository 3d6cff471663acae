"""The native GL context current on this thread (made by glfw, pygame, pyglet, Qt, SDL...).

`current()` asks the window-system libraries directly through ctypes, a call of a
microsecond or so: GLX and EGL on Linux (glfw and SDL use GLX on X11, EGL on
Wayland), WGL on Windows, CGL on macOS. It returns (api, handle) or None.
`drawable_size(api)` is the size of the surface the context draws into, where the
window system tells it (GLX, EGL, WGL); None elsewhere.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import sys

_libs: dict = {}


def _lib(name, candidates):
    if name not in _libs:
        lib = None
        for c in candidates:
            try:
                lib = ctypes.CDLL(c)
                break
            except OSError:
                continue
        _libs[name] = lib
    return _libs[name]


def _fn(lib, name, restype, *argtypes):
    f = getattr(lib, name, None)
    if f is not None:
        f.restype, f.argtypes = restype, list(argtypes)
    return f


_apis = None


def _probes():
    """[(api, get-current function)] for this platform, loaded once."""
    global _apis
    if _apis is not None:
        return _apis
    _apis = []
    vp = ctypes.c_void_p
    if sys.platform == "win32":
        gl = _lib("wgl", ["opengl32"])
        f = gl and _fn(gl, "wglGetCurrentContext", vp)
        if f:
            _apis.append(("wgl", f))
    elif sys.platform == "darwin":
        gl = _lib("cgl", ["/System/Library/Frameworks/OpenGL.framework/OpenGL"])
        f = gl and _fn(gl, "CGLGetCurrentContext", vp)
        if f:
            _apis.append(("cgl", f))
    else:
        glx = _lib("glx", ["libGLX.so.0", "libGL.so.1", ctypes.util.find_library("GL") or "libGL.so"])
        f = glx and _fn(glx, "glXGetCurrentContext", vp)
        if f:
            _apis.append(("glx", f))
        egl = _lib("egl", ["libEGL.so.1", ctypes.util.find_library("EGL") or "libEGL.so"])
        f = egl and _fn(egl, "eglGetCurrentContext", vp)
        if f:
            _apis.append(("egl", f))
    return _apis


def current(only=None):
    """(api, handle) of the GL context current on this thread (of API `only`), or None."""
    for api, get in _probes():
        if only is not None and api != only:
            continue
        handle = get()
        if handle:
            return api, handle
    return None


def drawable_size(api):
    """(width, height) of the current context's draw surface, or None if unknown."""
    vp, ci, ui = ctypes.c_void_p, ctypes.c_int, ctypes.c_uint
    if api == "glx":
        glx = _libs["glx"]
        dpy = _fn(glx, "glXGetCurrentDisplay", vp)()
        drawable = _fn(glx, "glXGetCurrentDrawable", ctypes.c_ulong)()
        if not dpy or not drawable:
            return None
        query = _fn(glx, "glXQueryDrawable", None, vp, ctypes.c_ulong, ci, ctypes.POINTER(ui))
        w, h = ui(), ui()
        query(dpy, drawable, 0x801D, ctypes.byref(w))       # GLX_WIDTH
        query(dpy, drawable, 0x801E, ctypes.byref(h))       # GLX_HEIGHT
        return (w.value, h.value) if w.value and h.value else None
    if api == "egl":
        egl = _libs["egl"]
        dpy = _fn(egl, "eglGetCurrentDisplay", vp)()
        surface = _fn(egl, "eglGetCurrentSurface", vp, ci)(0x3059)     # EGL_DRAW
        if not dpy or not surface:
            return None
        query = _fn(egl, "eglQuerySurface", ci, vp, vp, ci, ctypes.POINTER(ci))
        w, h = ci(), ci()
        if not (query(dpy, surface, 0x3057, ctypes.byref(w))          # EGL_WIDTH
                and query(dpy, surface, 0x3056, ctypes.byref(h))):    # EGL_HEIGHT
            return None
        return (w.value, h.value) if w.value > 0 and h.value > 0 else None
    if api == "wgl":
        dc = _fn(_libs["wgl"], "wglGetCurrentDC", vp)()
        user = _lib("user32", ["user32"])
        hwnd = _fn(user, "WindowFromDC", vp, vp)(dc)
        rect = (ci * 4)()
        if hwnd and _fn(user, "GetClientRect", ci, vp, ctypes.c_void_p)(hwnd, rect):
            return rect[2] - rect[0], rect[3] - rect[1]
    return None
