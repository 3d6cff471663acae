"""Planar shadows from the shadow matrix, in two passes (port of the course's Shadow.cpp).

Pass 1 draws the lit object; pass 2 multiplies the modelview by the matrix that
projects onto the floor plane y = 0 from the light, and draws the object again,
dark and unlit. The shadow matrix is singular: lighting must never produce NaN.
"""
from fixedgl import *

angle = 20.0
light = [-10.0, 14.0, 10.0, 1.0]


def initialize():
    glClearColor(0.6, 0.7, 1.0, 1.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_NORMALIZE)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, 1.0, 1.0, 100.0)


def floor():
    glColor3f(0.3, 0.8, 0.3)
    glNormal3f(0, 1, 0)
    glBegin(GL_QUADS)
    for i in range(-10, 10):
        for j in range(-10, 10):
            glVertex3f(i, 0, j)
            glVertex3f(i, 0, j + 1)
            glVertex3f(i + 1, 0, j + 1)
            glVertex3f(i + 1, 0, j)
    glEnd()


def shadow_matrix():
    lx, ly, lz = light[0], light[1], light[2]
    # Projects onto y = 0 from the point light, column major.
    return [ly, 0, 0, 0,
            -lx, 0, -lz, -1,
            0, 0, ly, 0,
            0, 0, 0, ly]


def object():
    glPushMatrix()
    glTranslatef(0, 2.5, 0)
    glRotatef(angle, 0, 1, 0)
    glutSolidTeapot(2.0)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 10, 18, 0, 1, 0, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, light)
    floor()

    glEnable(GL_LIGHTING)
    glColor3f(0.9, 0.2, 0.2)
    object()

    glDisable(GL_LIGHTING)
    glPushMatrix()
    glTranslatef(0, 0.01, 0)
    glMultMatrixf(shadow_matrix())
    glColor3f(0.15, 0.15, 0.15)
    object()
    glPopMatrix()
    glEnable(GL_LIGHTING)
    glFlush()


def special(key, x, y):
    global angle
    if key == GLUT_KEY_LEFT:
        angle -= 5
    elif key == GLUT_KEY_RIGHT:
        angle += 5
    glutPostRedisplay()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(600, 600)
    glutCreateWindow("Planar shadow")
    initialize()
    glutDisplayFunc(display)
    glutSpecialFunc(special)
    glutMainLoop()


if __name__ == "__main__":
    main()
