"""Consecutive glBegin/glEnd blocks of one mode, as Mesa's vbo merges them into one draw
(vbo_merge_draws: same mode, vertices in one buffer). A merged GL_QUADS draw that needs
clipping anywhere goes whole through Mesa's draw pipeline, which splits every smooth
quad along v1-v3 instead of v0-v2: so whether a quad inside the view is merged with a
clipped one changes its pixels. vbo draws what it holds (no merge) when a colour,
normal or texcoord not in its vertex format is given after vertices: the format holds
the attributes given inside blocks since its last flush (batch.Recorder)."""
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.harness import compare, perspective_view

INSIDE = [(-1.0, -1.0, -3.0), (1.0, -0.8, -3.0), (0.9, 1.0, -3.0), (-1.0, 0.8, -3.0)]    # the far wall
CROSSING = [(-3.0, -1.0, 1.0), (-3.0, -1.0, -6.0), (-3.0, 1.0, -6.0), (-3.0, 1.0, 1.0)]  # a side wall
CORNERS = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 1.0)]


def _view(gl, lit):
    """From just before the origin, looking down -z; lit: a light at (0, 0, -1)."""
    perspective_view(gl, (0.0, 0.0, 0.001), 60.0, 30.0, (0.1, 0.1, 0.1))
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, -1.0, 1.0))


def _quad(gl, verts, colors=None):
    gl.glBegin(gl.GL_QUADS)
    for i, v in enumerate(verts):
        if colors:
            gl.glColor3f(*colors[i])
        gl.glVertex3f(*v)
    gl.glEnd()


def room(gl, pre=True, between=True, side_first=True):
    """The lit walls of a room seen from inside: a side wall through the near plane and
    the far wall, each a GL_QUADS block under its own glNormal3f."""
    _view(gl, True)
    walls = [((1.0, 0.0, 0.0), CROSSING), ((0.0, 0.0, 1.0), INSIDE)]
    if not side_first:
        walls.reverse()
    for k, (normal, verts) in enumerate(walls):
        if (pre if k == 0 else between):
            gl.glNormal3f(*normal)
        _quad(gl, verts)


@pytest.mark.parametrize("side_first", [True, False], ids=["side-first", "far-first"])
@pytest.mark.parametrize("between", [True, False], ids=["normal-between", "one-normal"])
@pytest.mark.parametrize("pre", [True, False], ids=["normal-first", "default-normal"])
def test_lit_room_walls(reference, pre, between, side_first):
    compare(reference, room, pre=pre, between=between, side_first=side_first)


def between_blocks(gl, call):
    """An unlit quad with corner colours inside the view, `call` between it and a
    second GL_QUADS block that needs clipping."""
    _view(gl, False)
    _quad(gl, INSIDE, CORNERS)
    if call == "normal":
        gl.glNormal3f(0.0, 1.0, 0.0)
    elif call == "color":
        gl.glColor3f(0.5, 0.5, 0.5)
    elif call == "texcoord":
        gl.glTexCoord2f(0.5, 0.5)
    elif call == "enable":
        gl.glEnable(gl.GL_CULL_FACE)
    gl.glColor3f(0.3, 0.6, 0.9)
    _quad(gl, [(-0.2, -1.5, -2.0), (0.2, -1.5, -2.0), (0.2, -1.5, 0.0), (-0.2, -1.5, 0.0)])


@pytest.mark.parametrize("call", ["none", "normal", "color", "texcoord", "enable"])
def test_calls_between_blocks(reference, call):
    compare(reference, between_blocks, call=call)


def one_block(gl, order, normals):
    """Both walls in one glBegin/glEnd: a normal first given after the side wall's
    vertices makes vbo draw them apart; given before them, it does not."""
    _view(gl, True)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    for wall in order:
        if normals == "each":
            gl.glNormal3f(*((1.0, 0.0, 0.0) if wall == "side" else (0.0, 0.0, 1.0)))
        for v in (CROSSING if wall == "side" else INSIDE):
            gl.glVertex3f(*v)
    gl.glEnd()


@pytest.mark.parametrize("order,normals", [(("side", "far"), "each"), (("side", "far"), "current"),
                                           (("far", "side"), "current"),
                                           (("far", "side"), "each")],
                         ids=["side-far-each", "side-far-current", "far-side-current", "far-side-each"])
def test_walls_in_one_block(reference, order, normals):
    compare(reference, one_block, order=order, normals=normals)


def split_in_block(gl):
    """The current normal, the side wall, then a first glNormal3f inside the block."""
    _view(gl, True)
    gl.glNormal3f(1.0, 0.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    for v in CROSSING:
        gl.glVertex3f(*v)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for v in INSIDE:
        gl.glVertex3f(*v)
    gl.glEnd()


def test_first_normal_inside_a_block_splits_it(reference):
    compare(reference, split_in_block)


def outside_colour(gl, inside):
    """glColor3f before each block, and (inside) the same again inside the first."""
    _view(gl, True)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.9, 0.5, 0.2)
    gl.glBegin(gl.GL_QUADS)
    if inside:
        gl.glColor3f(0.9, 0.5, 0.2)
    for v in INSIDE:
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glColor3f(0.2, 0.5, 0.9)
    _quad(gl, CROSSING)


@pytest.mark.parametrize("inside", [False, True], ids=["outside-only", "repeated-inside"])
def test_colour_before_each_block(reference, inside):
    compare(reference, outside_colour, inside=inside)


def wider_colour(gl):
    _view(gl, False)
    _quad(gl, INSIDE, CORNERS)
    gl.glColor4f(0.5, 0.5, 0.5, 1.0)
    _quad(gl, [(-0.2, -1.5, -2.0), (0.2, -1.5, -2.0), (0.2, -1.5, 0.0), (-0.2, -1.5, 0.0)])


def test_wider_colour_between_blocks(reference):
    compare(reference, wider_colour)


def material_walls(gl, inside, side_first):
    """Each wall under its own glMaterialfv (before its glBegin, or inside it)."""
    _view(gl, True)
    walls = [((1.0, 0.0, 0.0), CROSSING, (0.8, 0.3, 0.3, 1.0)), ((0.0, 0.0, 1.0), INSIDE, (0.3, 0.8, 0.3, 1.0))]
    for normal, verts, diffuse in (walls if side_first else walls[::-1]):
        if not inside:
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, diffuse)
        gl.glNormal3f(*normal)
        gl.glBegin(gl.GL_QUADS)
        if inside:
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, diffuse)
        for v in verts:
            gl.glVertex3f(*v)
        gl.glEnd()


@pytest.mark.parametrize("side_first", [True, False], ids=["side-first", "far-first"])
@pytest.mark.parametrize("inside", [False, True], ids=["before-glBegin", "inside"])
def test_material_per_wall(reference, inside, side_first):
    compare(reference, material_walls, inside=inside, side_first=side_first)


def three_blocks(gl, again):
    """A normal between the first two blocks grows vbo's format (a break); one between
    the last two (again) finds it there: those two merge."""
    _view(gl, False)
    _quad(gl, [(-1.5, -1.4, -4.0), (-0.5, -1.3, -4.0), (-0.6, -0.4, -4.0), (-1.5, -0.5, -4.0)], CORNERS)
    gl.glNormal3f(0.0, 1.0, 0.0)
    _quad(gl, INSIDE, CORNERS)
    if again:
        gl.glNormal3f(1.0, 0.0, 0.0)
    gl.glColor3f(0.3, 0.6, 0.9)
    _quad(gl, [(-0.2, -1.5, -2.0), (0.2, -1.5, -2.0), (0.2, -1.5, 0.0), (-0.2, -1.5, 0.0)])


@pytest.mark.parametrize("again", [True, False], ids=["normal-again", "once"])
def test_format_grown_between_blocks_stays(reference, again):
    compare(reference, three_blocks, again=again)


# ---- generated sequences: GL_QUADS blocks and the calls between them -----------------

_QUADS = {"in1": [(-1.5, -1.4, -4.0), (-0.5, -1.3, -4.0), (-0.6, -0.4, -4.0), (-1.5, -0.5, -4.0)],
          "in2": INSIDE, "cross": [(-0.2, -1.5, -2.0), (0.2, -1.5, -2.0), (0.2, -1.5, 0.0), (-0.2, -1.5, 0.0)],
          "side": CROSSING}
_BLOCK = st.tuples(st.just("quad"), st.sampled_from(sorted(_QUADS)),
                   st.sampled_from(["none", "color", "normal", "tex", "color4", "mixed"]))
_CALL = st.one_of(st.tuples(st.sampled_from(["color", "color4", "color3d"]),
                            st.sampled_from([(0.2, 0.5, 0.3), (0.7, 0.5, 0.3)])),
                  st.tuples(st.just("normal"), st.sampled_from([(0.0, 0.5, 1.0), (0.0, 1.0, 1.0)])),
                  st.tuples(st.sampled_from(["tex", "tex3"]), st.sampled_from([(0.3, 0.1), (0.3, 0.9)])))


def blocks_scene(gl, seq, lit):
    _view(gl, lit)
    if lit:
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    for op in seq:
        if op[0] == "color4":
            gl.glColor4f(*op[1], 1.0)
        elif op[0] == "tex3":
            gl.glTexCoord3f(*op[1], 0.0)
        elif op[0] != "quad":
            {"color": gl.glColor3f, "color3d": gl.glColor3d, "normal": gl.glNormal3f, "tex": gl.glTexCoord2f}[op[0]](*op[1])
        if op[0] != "quad":
            continue
        gl.glBegin(gl.GL_QUADS)
        for i, v in enumerate(_QUADS[op[1]]):
            if op[2] == "color" or op[2] == "mixed" and i != 2:
                gl.glColor3f(*CORNERS[i])
            elif op[2] in ("color4", "mixed"):       # mixed: a 4-component colour at the third vertex
                gl.glColor4f(*CORNERS[i], 1.0)
            elif op[2] == "normal":
                gl.glNormal3f(0.1 * i, 0.5, 1.0)
            elif op[2] == "tex":
                gl.glTexCoord2f(0.1 * i, 0.2)
            gl.glVertex3f(*v)
        gl.glEnd()


@settings(max_examples=120, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(seq=st.lists(st.one_of(_BLOCK, _CALL), min_size=3, max_size=7), lit=st.booleans())
def test_block_sequences(reference, seq, lit):
    compare(reference, blocks_scene, seq=seq, lit=lit)


# ---- breaks in batches compact() packs and in batches drawn in parts -----------------

@settings(max_examples=120, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(seq=st.lists(st.one_of(_BLOCK, _CALL), min_size=3, max_size=7), lit=st.booleans())
def test_block_sequences_compacted(reference, monkeypatch, seq, lit):
    """As test_block_sequences with every colour and normal but the last packed by
    Recorder.compact as it is given: the breaks count entries across the packing."""
    from fixedgl import GL, batch, state
    monkeypatch.setattr(GL, "_STREAM_MAX", 1)
    monkeypatch.setattr(state, "STREAM_MAX", 1)
    calls = []
    real = batch.Recorder.compact
    monkeypatch.setattr(batch.Recorder, "compact", lambda self: calls.append(1) or real(self))
    compare(reference, blocks_scene, seq=seq, lit=lit)
    assert calls or not any(op[0] in ("color", "color4", "color3d", "normal") or
                            op[-1] in ("color", "normal", "color4", "mixed") for op in seq)


def long_then_coloured(gl, quads):
    """`quads` small unlit quads in one block, then a block of corner-coloured quads that
    starts with a glColor (a break: Mesa draws the first block apart) and ends with one
    through the near plane: all the second block's quads are in the clip piece of that
    one, counted from the break."""
    _view(gl, False)
    gl.glBegin(gl.GL_QUADS)
    for i in range(quads):
        x, y = -1.6 + (i % 100) * 0.03, -1.0 + (i // 100) * 0.002
        for dx, dy in ((0, 0), (0.02, 0), (0.02, 0.01), (0, 0.01)):
            gl.glVertex3f(x + dx, y + dy, -3.0)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for i in range(40):
        x = -1.6 + i * 0.08
        for k, (dx, dy) in enumerate(((0, 0), (0.07, 0), (0.07, 0.9), (0, 0.9))):
            gl.glColor3f(*CORNERS[k])
            gl.glVertex3f(x + dx, 0.1 + dy, -3.0)
    for k, v in enumerate(_QUADS["cross"]):
        gl.glColor3f(*CORNERS[k])
        gl.glVertex3f(*v)
    gl.glEnd()


@pytest.mark.parametrize("parts", [False, True], ids=["whole", "in-parts"])
def test_break_starts_the_clip_pieces(reference, monkeypatch, parts):
    from fixedgl import batch, renderer
    calls = []
    if parts:       # parts of 2 x PIECE: the first block is cut; its last piece (counted from the
        #             part) would reach into the second block, which starts a run of its own
        monkeypatch.setattr(renderer, "REUSE_MAX", 1000)
        real = batch.Recorder.parts
        monkeypatch.setattr(batch.Recorder, "parts", lambda *a, **k: calls.append(1) or real(*a, **k))
    compare(reference, long_then_coloured, quads=7160 if parts else 1000)
    assert bool(calls) == parts


@pytest.mark.parametrize("seq", [
    [("quad", "cross", "none"), ("quad", "cross", "color"), ("quad", "in1", "color4")],
    [("quad", "in2", "color"), ("quad", "in1", "mixed"), ("quad", "cross", "none")],
    [("quad", "in2", "color"), ("color3d", (0.2, 0.5, 0.3)), ("quad", "cross", "none")],
    [("quad", "in2", "color4"), ("color", (0.2, 0.5, 0.3)), ("quad", "cross", "color")],
    [("quad", "in2", "tex"), ("tex3", (0.3, 0.1)), ("quad", "cross", "none")],
    [("quad", "in2", "color"), ("tex3", (0.3, 0.1)), ("quad", "cross", "tex")],
], ids=["grows-inside", "mixed-inside", "color3d-between", "narrower-after", "texcoord3-between",
        "texcoord3-then-2"])
def test_attribute_components(reference, seq):
    """glColor3f gives vbo a colour of 3 components, every other glColor (3d, 3ub, 4f...)
    one of 4; glTexCoord3 and 4 are wider than glTexCoord2: a wider attribute after
    vertices draws them first; a narrower one does not."""
    compare(reference, blocks_scene, seq=seq, lit=False)


@pytest.mark.parametrize("blocks", [2, 3], ids=["8-held", "12-held"])
def test_format_starts_over_after_more_than_8(reference, blocks):
    """A colour first given between blocks, with more than 8 vertices held, starts vbo's
    format over (then glBegin flushes it): the colour given inside the next block but
    one, after a block without one, draws that block first."""
    seq = [("quad", "cross", "none")] * blocks + [("color", (0.2, 0.5, 0.3)), ("quad", "cross", "none"),
                                                   ("quad", "in1", "color")]
    compare(reference, blocks_scene, seq=seq, lit=False)
