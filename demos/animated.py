"""A course-style animated program: a floor grid, a spinning teapot on a timer,
the camera turned with the arrow keys (port of the course's Yard.cpp style).

Headless: FIXEDGL_FRAMES=10 FIXEDGL_OUTPUT=frame_%03d.png python demos/animated.py
"""
import math

from fixedgl import *

theta = 0.0          # teapot spin, degrees
cam_angle = 0.0      # camera angle about y, degrees
cam_height = 6.0


def initialize():
    glClearColor(0.9, 0.95, 1.0, 1.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1, 1, 1, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 40)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_NORMALIZE)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, 1.0, 1.0, 200.0)


def draw_floor():
    glDisable(GL_LIGHTING)
    glColor3f(0.3, 0.3, 0.3)
    glBegin(GL_LINES)
    for i in range(-20, 21, 2):
        glVertex3f(-20, 0, i)
        glVertex3f(20, 0, i)
        glVertex3f(i, 0, -20)
        glVertex3f(i, 0, 20)
    glEnd()
    glEnable(GL_LIGHTING)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    a = math.radians(cam_angle)
    gluLookAt(20 * math.sin(a), cam_height, 20 * math.cos(a), 0, 1, 0, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, [10, 20, 10, 1])
    draw_floor()
    glPushMatrix()
    glTranslatef(0, 1.5, 0)
    glRotatef(theta, 0, 1, 0)
    glColor3f(0.9, 0.5, 0.1)
    glutSolidTeapot(2.0)
    glPopMatrix()
    glutSwapBuffers()


def timer(value):
    global theta
    theta = (theta + 5) % 360
    glutPostRedisplay()
    glutTimerFunc(50, timer, value + 1)


def special(key, x, y):
    global cam_angle, cam_height
    if key == GLUT_KEY_LEFT:
        cam_angle -= 5
    elif key == GLUT_KEY_RIGHT:
        cam_angle += 5
    elif key == GLUT_KEY_UP:
        cam_height += 1
    elif key == GLUT_KEY_DOWN:
        cam_height -= 1
    glutPostRedisplay()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(600, 600)
    glutCreateWindow("Animated")
    initialize()
    glutDisplayFunc(display)
    glutSpecialFunc(special)
    glutTimerFunc(50, timer, 0)
    glutMainLoop()


if __name__ == "__main__":
    main()
