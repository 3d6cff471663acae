"""Shininess from 0 to 128 on a row of spheres (port of the course's Shininess.cpp)."""
from fixedgl import *

SHININESS = [0.0, 5.0, 20.0, 50.0, 128.0]


def initialize():
    white = [1.0, 1.0, 1.0, 1.0]
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_SPECULAR, white)
    glMaterialfv(GL_FRONT, GL_SPECULAR, white)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.1, 0.3, 0.8, 1.0])
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-6.0, 6.0, -6.0, 6.0, -10.0, 10.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [-5.0, 5.0, 10.0, 1.0])
    for i, s in enumerate(SHININESS):
        glMaterialf(GL_FRONT, GL_SHININESS, s)
        glPushMatrix()
        glTranslatef(-4.8 + 2.4 * i, 0.0, 0.0)
        glutSolidSphere(1.0, 36, 18)
        glPopMatrix()
    glFlush()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(750, 300)
    glutCreateWindow("Shininess")
    initialize()
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
