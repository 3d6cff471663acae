"""PyOpenGL's own names beside GL's: the ctypes types (OpenGL.raw.GL._types), the array
types (GLfloat_4, ...), and the suffixless aliases and dispatchers of OpenGL.GL
(OpenGL/GL/__init__.py and OpenGL/GL/exceptional.py), so that PyOpenGL programs port
by the import swap.

The scalar types are ctypes' own (GLfloat is a c_float, with the same `_type_`), made
usable as values: float(), int(), comparison and hashing give the value, and a scalar
is a sequence of one, so glMaterialfv(GL_FRONT, GL_SHININESS, GLfloat(50.0)) and
glVertex3f(GLfloat(1), ...) work as in PyOpenGL.
"""
import ctypes

import numpy as np


def _scalar(base, name):
    """A ctypes scalar type usable as a Python number and as a one-value array."""
    def value(self):
        return self.value

    ns = {
        "__slots__": (),
        "__float__": lambda self: float(self.value),
        "__int__": lambda self: int(self.value),
        "__index__": lambda self: int(self.value),
        "__bool__": lambda self: bool(self.value),
        "__eq__": lambda self, other: self.value == (other.value if isinstance(other, ctypes._SimpleCData)
                                                     else other),
        "__hash__": lambda self: hash(self.value),
        "__len__": lambda self: 1,
        "__getitem__": lambda self, i: (self.value,)[i],
        "__iter__": lambda self: iter((self.value,)),
        "__array__": lambda self, dtype=None, copy=None: np.array([self.value], dtype=dtype),
        "__repr__": lambda self: f"{name}({self.value!r})",
    }
    return type(name, (base,), ns)


def _bytes_scalar(base, name):
    return type(name, (base,), {"__slots__": ()})


GLfloat = _scalar(ctypes.c_float, "c_float")
GLdouble = _scalar(ctypes.c_double, "c_double")
GLint = _scalar(ctypes.c_int, "c_int")
GLuint = _scalar(ctypes.c_uint, "c_uint")
GLbyte = _scalar(ctypes.c_byte, "c_byte")
GLubyte = _scalar(ctypes.c_ubyte, "c_ubyte")
GLshort = _scalar(ctypes.c_short, "c_short")
GLushort = _scalar(ctypes.c_ushort, "c_ushort")
GLlong = _scalar(ctypes.c_long, "c_long")
GLulong = _scalar(ctypes.c_ulong, "c_ulong")

# As OpenGL.raw.GL._types names them (the same ctypes type under several names).
GLboolean = GLubyte
GLenum = GLbitfield = GLsizei = GLhandle = GLhandleARB = GLuint
GLclampf = GLfloat
GLclampd = GLdouble
GLclampx = GLfixed = GLint
GLhalfARB = GLhalfNV = GLushort
GLint64 = GLint64EXT = GLintptr = GLintptrARB = GLvdpauSurfaceNV = GLlong
GLuint64 = GLuint64EXT = GLsizeiptr = GLsizeiptrARB = GLulong
GLchar = GLcharARB = _bytes_scalar(ctypes.c_char, "c_char")
GLvoidp = GLeglImageOES = ctypes.c_void_p
GLvoid = None

GLfloat_2, GLfloat_3, GLfloat_4 = GLfloat * 2, GLfloat * 3, GLfloat * 4
GLdouble_2, GLdouble_3, GLdouble_4 = GLdouble * 2, GLdouble * 3, GLdouble * 4
GLubyte_3 = GLubyte * 3
