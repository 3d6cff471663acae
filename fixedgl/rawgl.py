"""The few GL entry points moderngl does not wrap, loaded from the current context."""
import ctypes

_T = {"e": ctypes.c_uint, "i": ctypes.c_int, "f": ctypes.c_float, "d": ctypes.c_double,
      "b": ctypes.c_ubyte, "p": ctypes.c_void_p}

_SIGNATURES = {
    "glEnable": "e", "glDisable": "e", "glViewport": "iiii", "glScissor": "iiii",
    "glDepthFunc": "e", "glDepthMask": "b", "glCullFace": "e", "glFrontFace": "e",
    "glLineWidth": "f", "glPointSize": "f", "glClearColor": "ffff", "glClearDepth": "d",
    "glClearStencil": "i", "glClear": "e", "glColorMask": "bbbb", "glPolygonMode": "ee",
    "glReadPixels": "iiiieep", "glPixelStorei": "ei", "glBindFramebuffer": "ei",
    "glFlush": "", "glFinish": "", "glProvokingVertex": "e",
}


class RawGL:
    def __init__(self, load):
        for name, sig in _SIGNATURES.items():
            addr = load(name)
            if not addr:
                raise RuntimeError(f"GL entry point {name} is missing")
            fn = ctypes.CFUNCTYPE(None, *(_T[c] for c in sig))(addr)
            setattr(self, name[2:], fn)
