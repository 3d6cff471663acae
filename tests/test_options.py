"""fixedgl.hint and the FIXEDGL_* option variables."""
import pytest

import fixedgl
from fixedgl import options


@pytest.fixture
def restore():
    saved = dict(options.current)
    yield
    options.current.clear()
    options.current.update(saved)


def test_defaults_are_exact():
    assert {name: default for name, (default, _, _) in options.OPTIONS.items()} == {
        "lighting": "vertex", "specialize": True, "batching": True, "instancing": True, "accel": True,
        "frustum": True}


def test_hint_sets_and_returns_old_values(restore):
    calls = []
    options.listeners.append(lambda: calls.append(1))
    try:
        old = fixedgl.hint(lighting="pixel", batching=False)
        assert old == {"lighting": "vertex", "batching": True}
        assert options.current["lighting"] == "pixel" and options.current["batching"] is False
        assert calls == [1]
        fixedgl.hint(**old)
        assert options.current["lighting"] == "vertex" and options.current["batching"] is True
        fixedgl.hint(lighting="vertex")     # unchanged: no listener call
        assert calls == [1, 1]
    finally:
        options.listeners.pop()


@pytest.mark.parametrize("bad", [dict(lighting="phong"), dict(batching=1), dict(instancing="maybe"),
                                 dict(nosuch=True)])
def test_hint_refuses_bad_values(restore, bad):
    before = dict(options.current)
    with pytest.raises(fixedgl.Error, match=list(bad)[0]):
        fixedgl.hint(**bad)
    assert options.current == before


def test_environment(restore):
    options.from_environment({"FIXEDGL_LIGHTING": "pixel", "FIXEDGL_INSTANCING": "off", "FIXEDGL_BATCHING": ""})
    assert options.current["lighting"] == "pixel"
    assert options.current["instancing"] is False and options.current["batching"] is True
    with pytest.raises(fixedgl.Error, match="FIXEDGL_SPECIALIZE"):
        options.from_environment({"FIXEDGL_SPECIALIZE": "sometimes"})
