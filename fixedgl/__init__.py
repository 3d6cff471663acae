"""fixedgl: the OpenGL 1.x fixed-function API (immediate mode, matrix stacks,
lighting, GLU and GLUT) on modern OpenGL through moderngl, headless or in a window.

`from fixedgl import *` gives GL, GLU and GLUT, as `#include <GL/freeglut.h>` does.
"""
ERROR_CHECKING = True   # as PyOpenGL's OpenGL.ERROR_CHECKING

from .errors import Error as Error, GLError as GLError, NotSupported as NotSupported  # noqa: E402
from .GL import *  # noqa: E402,F401,F403
from .GLU import *  # noqa: E402,F401,F403
from .GLUT import *  # noqa: E402,F401,F403
from .freeglut.frames import show as show  # noqa: E402
from .options import hint as hint  # noqa: E402
