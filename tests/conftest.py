import os

import pytest

from tests.harness import Reference


@pytest.fixture(scope="session")
def reference():
    """Mesa's fixed function through PyOpenGL on an EGL pbuffer."""
    ref = Reference("egl")
    yield ref
    ref.close()


@pytest.fixture(scope="session")
def glut_reference():
    """Mesa through PyOpenGL and real freeglut (needs a display: Xvfb in CI)."""
    if not os.environ.get("DISPLAY"):
        pytest.skip("freeglut reference needs an X display (run under Xvfb)")
    ref = Reference("glut")
    yield ref
    ref.close()


@pytest.fixture
def fresh_glut(monkeypatch):
    """GLUT started over, headless, with no FIXEDGL_* variable of the environment."""
    from fixedgl import freeglut
    for name in freeglut.init._ENV.values():
        monkeypatch.delenv(name, raising=False)
    freeglut.reset()
    freeglut.configure(headless=True)
    yield
    freeglut.reset()
