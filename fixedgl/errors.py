"""fixedgl's exception types."""


class Error(Exception):
    """An environment fault: no GL, no display, a missing driver. The message names the fix."""


class NotSupported(Error):
    """An entry point or capability fixedgl does not implement; the message names the feature."""


def not_supported(name, feature):
    raise NotSupported(f"{name}: {feature} is not supported by fixedgl")


class GLError(Error):
    """A GL call set an error code (raised while fixedgl.ERROR_CHECKING is on).

    Carries `.err` (the GL code) and the failing function's name, as PyOpenGL's GLError.
    """

    def __init__(self, err, baseOperation=None, description=None):
        from .enums import GL_NAMES
        self.err = err
        self.baseOperation = baseOperation
        self.name = getattr(baseOperation, "__name__", baseOperation)
        self.description = description or GL_NAMES.get(err, hex(err))
        self.result = None
        super().__init__(f"GLError(err={err}, baseOperation={self.name}, description={self.description})")


def check(state, e, fn):
    """Raise GLError for the code e that fn set, as PyOpenGL checks glGetError after each
    call while fixedgl.ERROR_CHECKING is on; not between glBegin and glEnd (state.unchecked).
    The raised code is what glGetError would return (the first recorded), and is consumed."""
    import fixedgl
    if e and fixedgl.ERROR_CHECKING and not state.unchecked:
        if state.rec.mode is not None:      # in a primitive a display list left open (see
            return                          # listed): Mesa answers PyOpenGL's glGetError with 0
        e, state.error = state.error or e, 0
        raise GLError(e, fn)


def listed(state, fn):
    """After glCallList(s): where the list left a primitive open, PyOpenGL (which counts
    only its own glBegin and glEnd) still calls glGetError, which Mesa answers there as
    inside glBegin/glEnd: GL_INVALID_OPERATION, kept for the next check (glEnd, or a list
    that ends the primitive)."""
    import fixedgl
    if state.rec.mode is not None and not state.unchecked and fixedgl.ERROR_CHECKING:
        state.get_error()
    check(state, state.error, fn)
