"""The few GL entry points moderngl does not wrap, loaded from the current context."""
import ctypes

_T = {"e": ctypes.c_uint, "i": ctypes.c_int, "f": ctypes.c_float, "d": ctypes.c_double,
      "b": ctypes.c_ubyte, "p": ctypes.c_void_p, "Q": ctypes.c_uint64}

_SIGNATURES = {
    "glEnable": "e", "glDisable": "e", "glViewport": "iiii", "glScissor": "iiii",
    "glDepthFunc": "e", "glDepthMask": "b", "glCullFace": "e", "glFrontFace": "e",
    "glLineWidth": "f", "glPointSize": "f", "glClearColor": "ffff", "glClearDepth": "d",
    "glClearStencil": "i", "glClear": "e", "glColorMask": "bbbb",
    "glReadPixels": "iiiieep", "glBindFramebuffer": "ei", "glFlush": "", "glPixelStorei": "ei",
    "glBlitFramebuffer": "iiiiiiiiee",
    # the sub-draws of a retained draw (cull.py): program and vertex array bound as moderngl binds them
    "glUseProgram": "e", "glBindVertexArray": "e", "glMultiDrawElements": "epepi",
    # per-fragment state (fragment.py)
    "glBlendFuncSeparate": "eeee", "glBlendEquationSeparate": "ee", "glBlendColor": "ffff",
    "glStencilFuncSeparate": "eeie", "glStencilOpSeparate": "eeee", "glStencilMaskSeparate": "ee",
    "glPolygonOffset": "ff", "glDepthRange": "dd", "glLogicOp": "e",
    # whether llvmpipe has rasterized a flushed part (instancing.py); after ":" the result's type
    "glFenceSync": "ee:p", "glClientWaitSync": "peQ:e", "glDeleteSync": "p",
}
_OPTIONAL = {"glClipControl": "ee",     # GL 4.5 / ARB_clip_control; absent on macOS
             "glDrawElementsInstancedBaseInstance": "eiepie"}      # GL 4.2 / ARB_base_instance


class RawGL:
    def __init__(self, load, optional=()):
        """optional: the names of _OPTIONAL the context supports (others stay None)."""
        for name, sig in list(_SIGNATURES.items()) + list(_OPTIONAL.items()):
            addr = load(name) if name in _SIGNATURES or name in optional else None
            if not addr:
                if name in _SIGNATURES:
                    raise RuntimeError(f"GL entry point {name} is missing")
                setattr(self, name[2:], None)
                continue
            args, _, result = sig.partition(":")
            setattr(self, name[2:], ctypes.CFUNCTYPE(_T[result] if result else None, *(_T[c] for c in args))(addr))
