"""GLUT entry points with freeglut's names, over the loop in glut.py."""
from .enums import GLUT as _ENUMS

globals().update(_ENUMS)

__all__ = [n for n in globals() if n.startswith(("glut", "GLUT_"))]
