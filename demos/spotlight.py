"""Spotlights on a subdivided floor (port of the course's Spotlight.cpp).

Per-vertex lighting: a spotlight on one large quad stays invisible; the floor is
subdivided so the cone shows. Key 's' cycles through cutoff 8 and 15 degrees with
exponents 2, 50 and 100; key 'f' toggles the subdivided floor and one large quad;
key 'p' toggles fixedgl's per-pixel lighting, which shows the spot on the one quad too.
"""
from fixedgl import *

VARIANTS = [(15.0, 2.0), (15.0, 50.0), (15.0, 100.0), (8.0, 2.0), (8.0, 50.0), (8.0, 100.0)]
variant = 0
subdivided = True


def initialize():
    white = [1.0, 1.0, 1.0, 1.0]
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white)
    glLightfv(GL_LIGHT0, GL_SPECULAR, white)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1.0])
    glEnable(GL_COLOR_MATERIAL)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, 1.0, 1.0, 100.0)


def floor():
    glColor3f(0.8, 0.8, 0.8)
    glNormal3f(0.0, 1.0, 0.0)
    n = 100 if subdivided else 1
    step = 40.0 / n
    glBegin(GL_QUADS)
    for i in range(n):
        x = -20.0 + i * step
        for j in range(n):
            z = -20.0 + j * step
            glVertex3f(x, 0.0, z)
            glVertex3f(x, 0.0, z + step)
            glVertex3f(x + step, 0.0, z + step)
            glVertex3f(x + step, 0.0, z)
    glEnd()


def display():
    cutoff, exponent = VARIANTS[variant]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 12.0, 18.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 10.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, [0.0, -1.0, 0.0])
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff)
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent)
    floor()
    glFlush()


def keyboard(key, x, y):
    global variant, subdivided
    if key == b"s":
        variant = (variant + 1) % len(VARIANTS)
    elif key == b"f":
        subdivided = not subdivided
    elif key == b"p":       # a fixedgl option (fixedgl.hint), not GL
        import fixedgl
        fixedgl.hint(lighting="vertex" if fixedgl.options.current["lighting"] == "pixel" else "pixel")
    glutPostRedisplay()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(600, 600)
    glutCreateWindow("Spotlight")
    initialize()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
