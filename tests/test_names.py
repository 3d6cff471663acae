"""Every name of PyOpenGL's OpenGL.GL for GL 1.0 to 2.1, OpenGL.GLU and OpenGL.GLUT exists
in fixedgl.GL, fixedgl.GLU and fixedgl.GLUT, and each entry point fixedgl does not implement
raises fixedgl.NotSupported naming its feature."""
import fnmatch
import importlib
import os
import sys
import types
from pathlib import Path

import pytest

import fixedgl
from fixedgl import GL, GLU, GLUT

ROOT = Path(__file__).resolve().parent.parent
VERSIONS = ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5", "2_0", "2_1")

# Families other branches implement, in parallel with this one; skipped here until they
# land (each branch then deletes its line, and the test covers its names).
OTHER_BRANCHES: set = set()
# PyOpenGL's namespaces also hold its own submodules; they are no GL names
MODULES = (types.ModuleType,)


def _owned_elsewhere(name):
    return any(fnmatch.fnmatchcase(name, p) for p in OTHER_BRANCHES)


@pytest.fixture(scope="module")
def pyopengl():
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    pytest.importorskip("OpenGL")
    from OpenGL import GLU as PGLU, GLUT as PGLUT
    gl = set()
    for v in VERSIONS:
        m = importlib.import_module(f"OpenGL.GL.VERSION.GL_{v}")
        gl |= {n for n in dir(m) if n.startswith(("gl", "GL_")) and not isinstance(getattr(m, n), MODULES)}
    glu = {n for n in dir(PGLU) if n.startswith(("glu", "GLU_")) and not isinstance(getattr(PGLU, n), MODULES)}
    glut = {n for n in dir(PGLUT) if n.startswith(("glut", "GLUT_"))
            and not isinstance(getattr(PGLUT, n), MODULES)}
    # PyOpenGL's type names and its own helpers, not GL's
    gl -= {"GL_CHAR", "GL_VOID_P", "glget"}
    glut -= {"GLUT_GUARD_CALLBACKS"}   # PyOpenGL's switch for its callback wrappers
    return {GL: gl, GLU: glu, GLUT: glut}


@pytest.mark.parametrize("module", [GL, GLU, GLUT], ids=["GL", "GLU", "GLUT"])
def test_every_pyopengl_name_exists(pyopengl, module):
    names = pyopengl[module]
    missing = sorted(n for n in names if not hasattr(module, n) and not _owned_elsewhere(n))
    assert not missing, f"{len(missing)} missing: {missing}"
    exported = set(module.__all__)
    assert not sorted(n for n in names if hasattr(module, n) and n not in exported)


def test_other_branches_names_are_not_defined_here(pyopengl):
    """Until those branches land, this one defines none of their entry points (no stubs)."""
    ours = sorted(n for mod, names in pyopengl.items() for n in names
                  if _owned_elsewhere(n) and not n.startswith(("GL_", "GLU_", "GLUT_")) and hasattr(mod, n))
    assert not ours, ours


def _generator():
    sys.path.insert(0, str(ROOT / "scripts"))
    try:
        import generate_api
    finally:
        sys.path.pop(0)
    return generate_api


def _stubs():
    gen = _generator()
    mods = {"GL.py": GL, "GLU.py": GLU, "GLUT.py": GLUT}
    return [(mods[f], name, feature) for f, specs in gen.NOT_SUPPORTED.items()
            for feature, names in specs for p in names.split() for name in gen.expand(p)]


@pytest.mark.parametrize("module,name,feature", _stubs(), ids=lambda x: x if isinstance(x, str) and x[:2] in ("gl",) else "")
def test_stub_raises_naming_the_feature(module, name, feature):
    fn = getattr(module, name)
    with pytest.raises(fixedgl.NotSupported) as e:
        fn(0, 0, 0)
    assert str(e.value) == f"{name}: {feature} is not supported by fixedgl"
    assert isinstance(e.value, fixedgl.Error)


def test_no_stub_hides_an_implementation():
    """A name is either implemented by hand or a generated stub, never both."""
    gen = _generator()
    seen = set()
    for f, specs in gen.NOT_SUPPORTED.items():
        text = (ROOT / "fixedgl" / f).read_text()
        for _, names in specs:
            for p in names.split():
                for name in gen.expand(p):
                    assert text.count(f"def {name}(") == 1, name
                    assert name not in seen, name
                    seen.add(name)
                    assert not _owned_elsewhere(name), name
