"""Colour material: glColor sets the ambient and diffuse material (port of ColorMaterial.cpp).

Key 'c' toggles GL_COLOR_MATERIAL: with it off, lighting ignores glColor and every
object takes the material set by glMaterial.
"""
from fixedgl import *

color_material = True


def initialize():
    glClearColor(0.2, 0.2, 0.2, 1.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 50.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 3, 12, 0, 0, 0, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, [5.0, 5.0, 5.0, 0.0])
    if color_material:
        glEnable(GL_COLOR_MATERIAL)
    else:
        glDisable(GL_COLOR_MATERIAL)
    glColor3f(1.0, 0.0, 0.0)
    glPushMatrix()
    glTranslatef(-2.5, 0, 0)
    glutSolidSphere(1.2, 30, 15)
    glPopMatrix()
    glColor3f(0.0, 1.0, 0.0)
    glutSolidCube(1.8)
    glColor3f(0.0, 0.3, 1.0)
    glPushMatrix()
    glTranslatef(2.5, 0, 0)
    glRotatef(-90, 1, 0, 0)
    glutSolidCone(1.0, 2.0, 24, 6)
    glPopMatrix()
    glFlush()


def keyboard(key, x, y):
    global color_material
    if key == b"c":
        color_material = not color_material
    glutPostRedisplay()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(600, 600)
    glutCreateWindow("Colour material")
    initialize()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
