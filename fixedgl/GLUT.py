"""GLUT entry points with freeglut's names, over the loop in glut.py."""
from .enums import GLUT as _ENUMS

globals().update(_ENUMS)


# ---- shapes: freeglut's solids, built as freeglut builds them and cached in GPU buffers

from . import GL as _gl  # noqa: E402
from . import shapes as _shapes  # noqa: E402


def _shape(name, build):
    def f(*params):
        key = (name,) + tuple(float(p) for p in params)
        _gl._check(_gl._s.draw_mesh(key, lambda: build(*params)), f)
    f.__name__ = f.__qualname__ = name
    return f


_first_teapot = {}


def _teapot(name, build):
    # freeglut computes teapot normals once, at the size of the first teapot drawn.
    def f(size):
        first = _first_teapot.setdefault(name, float(size))
        key = (name, float(size), first)
        _gl._check(_gl._s.draw_mesh(key, lambda: build(size, normals_size=first)), f)
    f.__name__ = f.__qualname__ = name
    return f


for _name, _build in [
    ("glutSolidCube", _shapes.solid_cube), ("glutWireCube", _shapes.wire_cube),
    ("glutSolidSphere", _shapes.solid_sphere), ("glutWireSphere", _shapes.wire_sphere),
    ("glutSolidCone", _shapes.solid_cone), ("glutWireCone", _shapes.wire_cone),
    ("glutSolidTorus", _shapes.solid_torus), ("glutWireTorus", _shapes.wire_torus),
    ("glutSolidCylinder", _shapes.solid_cylinder), ("glutWireCylinder", _shapes.wire_cylinder),
    ("glutSolidOctahedron", _shapes.solid_octahedron), ("glutWireOctahedron", _shapes.wire_octahedron),
    ("glutSolidTetrahedron", _shapes.solid_tetrahedron), ("glutWireTetrahedron", _shapes.wire_tetrahedron),
    ("glutSolidIcosahedron", _shapes.solid_icosahedron), ("glutWireIcosahedron", _shapes.wire_icosahedron),
    ("glutSolidDodecahedron", _shapes.solid_dodecahedron), ("glutWireDodecahedron", _shapes.wire_dodecahedron),
    ("glutSolidRhombicDodecahedron", _shapes.solid_rhombic_dodecahedron),
    ("glutWireRhombicDodecahedron", _shapes.wire_rhombic_dodecahedron),
    ("glutSolidSierpinskiSponge", _shapes.solid_sierpinski_sponge),
    ("glutWireSierpinskiSponge", _shapes.wire_sierpinski_sponge),
]:
    globals()[_name] = _shape(_name, _build)
glutSolidTeapot = _teapot("glutSolidTeapot", _shapes.solid_teapot)
glutWireTeapot = _teapot("glutWireTeapot", _shapes.wire_teapot)


__all__ = [n for n in globals() if n.startswith(("glut", "GLUT_"))]
