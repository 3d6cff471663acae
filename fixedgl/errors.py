"""fixedgl's exception types."""


class Error(Exception):
    """An environment fault: no GL, no display, a missing driver. The message names the fix."""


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
