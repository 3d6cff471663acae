"""A lit yellow teapot under one white light (port of the course's Teapot.cpp).

The light's position is given in one of three places: fixed in the scene (set after
the camera), on the object (set after the object's rotation), or on the camera
(set before gluLookAt). Key 'l' switches between them; the arrow keys turn the
teapot. Run: python demos/teapot.py  (headless: FIXEDGL_OUTPUT=teapot.png)
"""
from fixedgl import *

angle = 30.0
placement = 0            # 0: in the scene, 1: on the object, 2: on the camera
NAMES = ["light fixed in the scene", "light on the object", "light on the camera"]


def initialize():
    grey = [0.2, 0.2, 0.2, 1.0]
    white = [1.0, 1.0, 1.0, 1.0]
    glClearColor(1.0, 1.0, 1.0, 1.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_AMBIENT, grey)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white)
    glLightfv(GL_LIGHT0, GL_SPECULAR, white)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glMaterialfv(GL_FRONT, GL_SPECULAR, white)
    glMaterialf(GL_FRONT, GL_SHININESS, 50)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_NORMALIZE)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-5.0, 5.0, -5.0, 5.0, 10.0, 1000.0)


def display():
    lpos = [5.0, 5.0, 5.0, 1.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    if placement == 2:
        glLightfv(GL_LIGHT0, GL_POSITION, lpos)
    gluLookAt(0, 4, 12, 0, 0, 0, 0, 1, 0)
    if placement == 0:
        glLightfv(GL_LIGHT0, GL_POSITION, lpos)
    glRotatef(angle, 0, 1, 0)
    if placement == 1:
        glLightfv(GL_LIGHT0, GL_POSITION, lpos)
    glColor3f(1.0, 1.0, 0.0)
    glutSolidTeapot(3.0)
    glFlush()


def keyboard(key, x, y):
    global placement
    if key == b"l":
        placement = (placement + 1) % 3
        glutSetWindowTitle("Teapot: " + NAMES[placement])
    glutPostRedisplay()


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
    glutInitWindowPosition(10, 10)
    glutCreateWindow("Teapot: " + NAMES[placement])
    initialize()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutSpecialFunc(special)
    glutMainLoop()


if __name__ == "__main__":
    main()
