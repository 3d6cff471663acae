"""A teapot through evaluators, as the Red Book era drew it (SGI GLUT's teapot): the
ten Newell bicubic patches (rim, body, lid, bottom, handle, spout) each given to
glMap2f and drawn with glEvalMesh2, lit by GL_AUTO_NORMAL; the body patches turned to
the four quadrants, the handle and spout mirrored; rows are taken last to first so
that du x dv, the normal, points out. Keys: `w` wireframe, `+`/`-` grid. A PyOpenGL program: replace
`OpenGL` by `fixedgl` in the imports to run it on fixedgl."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

# The Newell teapot: 10 patches of 16 control point indices, 129 control points.
PATCHES = [
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],
    [12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27],
    [24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39],
    [40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51],
    [48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63],
    [64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36],
    [73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88],
    [85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100],
    [101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116],
    [113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128],
]
CONTROL_POINTS = [
    (1.4, 0.0, 2.4), (1.4, -0.784, 2.4), (0.784, -1.4, 2.4), (0.0, -1.4, 2.4), (1.3375, 0.0,
    2.53125), (1.3375, -0.749, 2.53125), (0.749, -1.3375, 2.53125), (0.0, -1.3375, 2.53125),
    (1.4375, 0.0, 2.53125), (1.4375, -0.805, 2.53125), (0.805, -1.4375, 2.53125), (0.0, -1.4375,
    2.53125), (1.5, 0.0, 2.4), (1.5, -0.84, 2.4), (0.84, -1.5, 2.4), (0.0, -1.5, 2.4), (1.75,
    0.0, 1.875), (1.75, -0.98, 1.875), (0.98, -1.75, 1.875), (0.0, -1.75, 1.875), (2.0, 0.0,
    1.35), (2.0, -1.12, 1.35), (1.12, -2.0, 1.35), (0.0, -2.0, 1.35), (2.0, 0.0, 0.9), (2.0,
    -1.12, 0.9), (1.12, -2.0, 0.9), (0.0, -2.0, 0.9), (2.0, 0.0, 0.45), (2.0, -1.12, 0.45),
    (1.12, -2.0, 0.45), (0.0, -2.0, 0.45), (1.5, 0.0, 0.225), (1.5, -0.84, 0.225), (0.84, -1.5,
    0.225), (0.0, -1.5, 0.225), (1.5, 0.0, 0.15), (1.5, -0.84, 0.15), (0.84, -1.5, 0.15), (0.0,
    -1.5, 0.15), (0.0, 0.0, 3.15), (0.0, -0.002, 3.15), (0.002, 0.0, 3.15), (0.8, 0.0, 3.15),
    (0.8, -0.45, 3.15), (0.45, -0.8, 3.15), (0.0, -0.8, 3.15), (0.0, 0.0, 2.85), (0.2, 0.0,
    2.7), (0.2, -0.112, 2.7), (0.112, -0.2, 2.7), (0.0, -0.2, 2.7), (0.4, 0.0, 2.55), (0.4,
    -0.224, 2.55), (0.224, -0.4, 2.55), (0.0, -0.4, 2.55), (1.3, 0.0, 2.55), (1.3, -0.728,
    2.55), (0.728, -1.3, 2.55), (0.0, -1.3, 2.55), (1.3, 0.0, 2.4), (1.3, -0.728, 2.4), (0.728,
    -1.3, 2.4), (0.0, -1.3, 2.4), (0.0, 0.0, 0.0), (0.0, -1.425, 0.0), (0.798, -1.425, 0.0),
    (1.425, -0.798, 0.0), (1.425, 0.0, 0.0), (0.0, -1.5, 0.075), (0.84, -1.5, 0.075), (1.5,
    -0.84, 0.075), (1.5, 0.0, 0.075), (-1.6, 0.0, 2.025), (-1.6, -0.3, 2.025), (-1.5, -0.3,
    2.25), (-1.5, 0.0, 2.25), (-2.3, 0.0, 2.025), (-2.3, -0.3, 2.025), (-2.5, -0.3, 2.25),
    (-2.5, 0.0, 2.25), (-2.7, 0.0, 2.025), (-2.7, -0.3, 2.025), (-3.0, -0.3, 2.25), (-3.0, 0.0,
    2.25), (-2.7, 0.0, 1.8), (-2.7, -0.3, 1.8), (-3.0, -0.3, 1.8), (-3.0, 0.0, 1.8), (-2.7, 0.0,
    1.575), (-2.7, -0.3, 1.575), (-3.0, -0.3, 1.35), (-3.0, 0.0, 1.35), (-2.5, 0.0, 1.125),
    (-2.5, -0.3, 1.125), (-2.65, -0.3, 0.9375), (-2.65, 0.0, 0.9375), (-2.0, 0.0, 0.9), (-2.0,
    -0.3, 0.9), (-1.9, -0.3, 0.6), (-1.9, 0.0, 0.6), (1.7, 0.0, 1.425), (1.7, -0.66, 1.425),
    (1.7, -0.66, 0.6), (1.7, 0.0, 0.6), (2.6, 0.0, 1.425), (2.6, -0.66, 1.425), (3.1, -0.66,
    0.825), (3.1, 0.0, 0.825), (2.3, 0.0, 2.1), (2.3, -0.25, 2.1), (2.4, -0.25, 2.025), (2.4,
    0.0, 2.025), (2.7, 0.0, 2.4), (2.7, -0.25, 2.4), (3.3, -0.25, 2.4), (3.3, 0.0, 2.4), (2.8,
    0.0, 2.475), (2.8, -0.25, 2.475), (3.525, -0.25, 2.49375), (3.525, 0.0, 2.49375), (2.9, 0.0,
    2.475), (2.9, -0.15, 2.475), (3.45, -0.15, 2.5125), (3.45, 0.0, 2.5125), (2.8, 0.0, 2.4),
    (2.8, -0.15, 2.4), (3.2, -0.15, 2.4), (3.2, 0.0, 2.4),
]

grid = 10
wire = False
angle = 30.0


def patch_copies(index):
    """The control nets [4][4][3] of patch `index` and of its turned or mirrored copies."""
    p = [[list(CONTROL_POINTS[PATCHES[index][i * 4 + j]]) for j in range(4)] for i in range(3, -1, -1)]
    if index < 6:
        turns = [lambda x, y: (-y, x), lambda x, y: (-x, -y), lambda x, y: (y, -x)]
        return [p] + [[[[*turn(x, y), z] for x, y, z in row] for row in p] for turn in turns]
    return [p, [[[x, -y, z] for x, y, z in row] for row in p[::-1]]]


def teapot(scale):
    glPushMatrix()
    glRotatef(270.0, 1.0, 0.0, 0.0)
    glScalef(0.5 * scale, 0.5 * scale, 0.5 * scale)
    glTranslatef(0.0, 0.0, -1.5)
    for index in range(len(PATCHES)):
        for net in patch_copies(index):
            glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, net)
            glEvalMesh2(GL_LINE if wire else GL_FILL, 0, grid, 0, grid)
    glPopMatrix()


def init():
    glClearColor(0.1, 0.1, 0.2, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_MAP2_VERTEX_3)
    glMapGrid2f(grid, 0.0, 1.0, grid, 0.0, 1.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [2.0, 4.0, 3.0, 0.0])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.2, 0.15, 0.05, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.6, 0.2, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.9, 0.9, 0.8, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(angle, 0.0, 1.0, 0.0)
    teapot(1.6)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-4.0, 4.0, -4.0 * h / w, 4.0 * h / w, -10.0, 10.0)
    else:
        glOrtho(-4.0 * w / h, 4.0 * w / h, -4.0, 4.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(20.0, 1.0, 0.0, 0.0)


def keyboard(key, x, y):
    global wire, grid
    if key == b"w":
        wire = not wire
    elif key in (b"+", b"-"):
        grid = max(1, grid + (1 if key == b"+" else -1))
        glMapGrid2f(grid, 0.0, 1.0, grid, 0.0, 1.0)
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(500, 500)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"teapot (evaluators)")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
