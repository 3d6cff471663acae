"""Selection and feedback (glRenderMode, glSelectBuffer, the name stack, glFeedbackBuffer,
glPassThrough), as Mesa 22's gallium path computes them.

In GL_SELECT and GL_FEEDBACK mode a flushed batch is not drawn: its primitives go
through a CPU copy of Mesa's draw module (st_cb_feedback.c, draw_pipe_clip.c):
- positions: clip = P * MV * v, summed x to w in float32 (as the renderer's programs);
  window x = cx * (1 / cw) * (w / 2) + (x + w / 2), y computed y-down then flipped back
  (Mesa's window-system framebuffer), z = cz * (1 / cw) * 0.5 + 0.5;
- primitives decomposed with the provoking vertex last (quads along v1-v3), clipped
  against the six planes of the view volume as draw_pipe_clip does (points are dropped
  whole; lines cut at t0/t1; polygons by Sutherland-Hodgman, emitted as a fan ending at
  the polygon's first vertex), then culled by the window-space determinant;
- selection: each emitted vertex's window z updates the hit's min and max; a hit
  record writes them times 2^32 - 1 in float, cast as x86 casts (1.0 wraps to 0);
- feedback: a GL_POLYGON_TOKEN with 3 vertices per emitted triangle, a GL_LINE_TOKEN
  per line (never GL_LINE_RESET_TOKEN, as Mesa 22), a GL_POINT_TOKEN per point.
Not drawn here (they raise fixedgl.Error): feedback colours with lighting on, and
feedback with a polygon mode other than GL_FILL.
"""
import numpy as np

from . import batch
from . import matrices as mx
from . import programs
from .enums import GL
from .errors import Error

f32 = np.float32
RENDER, SELECT, FEEDBACK = GL["GL_RENDER"], GL["GL_SELECT"], GL["GL_FEEDBACK"]
MAX_NAME_STACK_DEPTH = 64
E_ENUM, E_VALUE, E_OP = GL["GL_INVALID_ENUM"], GL["GL_INVALID_VALUE"], GL["GL_INVALID_OPERATION"]
E_OVER, E_UNDER = GL["GL_STACK_OVERFLOW"], GL["GL_STACK_UNDERFLOW"]
# feedback types: (has z, has w, has colour, has texture)
TYPES = {GL["GL_2D"]: (0, 0, 0, 0), GL["GL_3D"]: (1, 0, 0, 0), GL["GL_3D_COLOR"]: (1, 0, 1, 0),
         GL["GL_3D_COLOR_TEXTURE"]: (1, 0, 1, 1), GL["GL_4D_COLOR_TEXTURE"]: (1, 1, 1, 1)}
POINT_TOKEN, LINE_TOKEN, POLYGON_TOKEN = GL["GL_POINT_TOKEN"], GL["GL_LINE_TOKEN"], GL["GL_POLYGON_TOKEN"]
LINE_RESET_TOKEN, PASS_THROUGH_TOKEN = GL["GL_LINE_RESET_TOKEN"], GL["GL_PASS_THROUGH_TOKEN"]
ZSCALE = f32(4294967295.0)


class Selection:
    """A context's render mode, selection and feedback state (Mesa's ctx->Select and
    ctx->Feedback)."""

    def __init__(self):
        self.mode = RENDER
        self.sel_buffer, self.sel_size, self.sel_count = None, 0, 0
        self.hits, self.hit_flag = 0, False
        self.hit_min, self.hit_max = f32(1), f32(0)
        self.names = []
        self.fb_buffer, self.fb_size, self.fb_count, self.fb_type = None, 0, 0, GL["GL_2D"]

    # ---- selection ------------------------------------------------------------

    def select_buffer(self, size, buffer):
        if size < 0:
            return E_VALUE
        if self.mode == SELECT:
            return E_OP
        self.sel_buffer, self.sel_size, self.sel_count = buffer, int(size), 0
        self.hit_flag, self.hit_min, self.hit_max = False, f32(1), f32(0)

    def _record(self, value):
        if self.sel_count < self.sel_size:
            self.sel_buffer[self.sel_count] = value
        self.sel_count += 1

    def hit(self, z):
        self.hit_flag = True
        z = f32(z)
        if z < self.hit_min:
            self.hit_min = z
        if z > self.hit_max:
            self.hit_max = z

    def write_hit(self):
        with np.errstate(all="ignore"):
            zmin = int(np.trunc(np.float64(ZSCALE * self.hit_min))) & 0xFFFFFFFF
            zmax = int(np.trunc(np.float64(ZSCALE * self.hit_max))) & 0xFFFFFFFF
        self._record(len(self.names))
        self._record(zmin)
        self._record(zmax)
        for n in self.names:
            self._record(n)
        self.hits += 1
        self.hit_flag, self.hit_min, self.hit_max = False, f32(1), f32(-1)

    def init_names(self):
        if self.mode == SELECT and self.hit_flag:
            self.write_hit()
        self.names = []
        self.hit_flag, self.hit_min, self.hit_max = False, f32(1), f32(0)

    def load_name(self, name):
        if self.mode != SELECT:
            return None
        if not self.names:
            return E_OP
        if self.hit_flag:
            self.write_hit()
        self.names[-1] = int(name) & 0xFFFFFFFF

    def push_name(self, name):
        if self.mode != SELECT:
            return None
        if self.hit_flag:
            self.write_hit()
        if len(self.names) >= MAX_NAME_STACK_DEPTH:
            return E_OVER
        self.names.append(int(name) & 0xFFFFFFFF)

    def pop_name(self):
        if self.mode != SELECT:
            return None
        if self.hit_flag:
            self.write_hit()
        if not self.names:
            return E_UNDER
        self.names.pop()

    # ---- feedback -------------------------------------------------------------

    def feedback_buffer(self, size, type_, buffer):
        if self.mode == FEEDBACK:
            return E_OP
        if size < 0:
            return E_VALUE
        if type_ not in TYPES:
            return E_ENUM
        self.fb_type, self.fb_size, self.fb_buffer, self.fb_count = type_, int(size), buffer, 0

    def token(self, value):
        if self.fb_count < self.fb_size:
            self.fb_buffer[self.fb_count] = value
        self.fb_count += 1

    def pass_through(self, token):
        if self.mode == FEEDBACK:
            self.token(PASS_THROUGH_TOKEN)
            self.token(f32(token))

    # ---- glRenderMode ----------------------------------------------------------

    def render_mode(self, mode):
        """(result, error) as Mesa's _mesa_RenderMode."""
        err = None
        if self.mode == RENDER:
            result = 0
        elif self.mode == SELECT:
            if self.hit_flag:
                self.write_hit()
            result = -1 if self.sel_count > self.sel_size else self.hits
            self.sel_count = self.hits = 0
            self.names = []
        else:
            result = -1 if self.fb_count > self.fb_size else self.fb_count
            self.fb_count = 0
        if mode == SELECT:
            if self.sel_size == 0:
                err = E_OP
        elif mode == FEEDBACK:
            if self.fb_size == 0:
                err = E_OP
        elif mode != RENDER:
            return 0, E_ENUM
        self.mode = mode
        return result, err

    # ---- primitives --------------------------------------------------------------

    def consume(self, state, pos, attrs, runs, color=None):
        """Send a batch's primitives through the selection or feedback pipeline.
        color: the colour of every vertex (meshes drawn with the current colour)."""
        if not runs:
            return
        fb = self.mode == FEEDBACK
        has_z, has_w, has_color, has_tex = TYPES[self.fb_type]
        if fb and state.polygon_mode != [GL["GL_FILL"], GL["GL_FILL"]]:
            raise Error("fixedgl does not do feedback of polygons in GL_POINT or GL_LINE polygon "
                        "mode (glPolygonMode)")
        if fb and has_color and state.caps[GL["GL_LIGHTING"]]:
            raise Error("fixedgl does not compute lit colours for feedback (GL_3D_COLOR and "
                        "above with GL_LIGHTING on)")
        mvp = mx.mul(state.projection, state.modelview).astype(np.float32)
        p = pos.astype(np.float32)
        with np.errstate(all="ignore"):
            clip = mvp[:, 0] * p[:, 0:1] + mvp[:, 1] * p[:, 1:2] + mvp[:, 2] * p[:, 2:3] + mvp[:, 3] * p[:, 3:4]
        x, y, cw = clip[:, 0], clip[:, 1], clip[:, 3]
        z = clip[:, 2]
        mask = np.zeros(len(p), np.int64)
        with np.errstate(invalid="ignore"):
            for bit, v in enumerate((-x + cw, x + cw, -y + cw, y + cw, z + cw, -z + cw)):
                mask |= np.where(v >= 0, 0, 1 << bit)
        if fb and has_color:
            col = np.clip(attrs[:, 0:4], 0, 1).astype(np.float32) if color is None else \
                np.broadcast_to(np.clip(np.asarray(color, np.float32), 0, 1), (len(p), 4))
        else:
            col = np.zeros((len(p), 4), np.float32)
        tex = attrs[:, 7:11].astype(np.float32)
        # Mesa's fixed function applies the texture matrix only to a unit that samples a
        # texture (ctx->Texture._TexMatEnabled); otherwise the texcoord passes as given
        if fb and has_tex and programs.texture_key(state) is not None:
            tm = state.stacks[GL["GL_TEXTURE"]].top.astype(np.float32)
            if not np.array_equal(tm, np.eye(4, dtype=np.float32)):
                with np.errstate(all="ignore"):
                    tex = tm[:, 0] * tex[:, 0:1] + tm[:, 1] * tex[:, 1:2] + tm[:, 2] * tex[:, 2:3] + tm[:, 3] * tex[:, 3:4]
        # vertex data: clip position (4), colour (4), texcoord (4)
        data = np.concatenate([clip, col, tex], 1).astype(np.float32)
        vp = self._viewport(state)
        flat = state.shade_model == GL["GL_FLAT"]
        cull = state.caps[GL["GL_CULL_FACE"]]
        pipe = _Pipe(self, state, data, mask, vp, flat, cull, fb)
        for mode, start, count in runs:
            cls = batch.CLASS[mode]
            idx = batch.element_indices(mode, [start], [count], flat=True)
            if cls == 0:
                for i in idx.tolist():
                    pipe.point(i)
            elif cls == 1:
                for k, (a, b) in enumerate(idx.tolist()):
                    pipe.line(a, b, first=k == 0 or mode == batch.LINES)
            else:
                for a, b, c in idx.tolist():
                    pipe.tri(a, b, c)

    def _viewport(self, state):
        vx, vy, vw, vh = state.viewport
        hw, hh = f32(0.5) * f32(vw), f32(0.5) * f32(vh)
        height = f32(state.renderer.height if state.renderer is not None and state.renderer.height
                     else vh)
        ty = height - (hh + f32(vy))
        return (hw, -hh, f32(0.5)), (hw + f32(vx), ty, f32(0.5)), height


class _Pipe:
    """One batch's trip through Mesa's clip, cull and select / feedback stages."""

    def __init__(self, sel, state, data, mask, vp, flat, cull, fb):
        self.sel, self.data, self.mask, self.flat, self.cull, self.fb = sel, data, mask, flat, cull, fb
        self.scale, self.trans, self.height = vp
        self.front_ccw = state.front_face == GL["GL_CCW"]
        self.cull_face = state.cull_face

    def win(self, v):
        """Window coordinates (y down, as the draw module) of vertex data v."""
        c = v[0:4]
        with np.errstate(all="ignore"):
            oow = f32(1) / c[3]
            return (c[0] * oow * self.scale[0] + self.trans[0], c[1] * oow * self.scale[1] + self.trans[1],
                    c[2] * oow * self.scale[2] + self.trans[2], oow)

    def interp(self, t, out, inn):
        """LINTERP(t, out, in) = out + t * (in - out), for every attribute."""
        with np.errstate(all="ignore"):
            return out + f32(t) * (inn - out)

    # ---- stages ------------------------------------------------------------------

    def point(self, i):
        if self.mask[i]:
            return
        v = self.data[i]
        self.emit_point(v)

    def line(self, a, b, first):
        ma, mb = int(self.mask[a]), int(self.mask[b])
        va, vb = self.data[a], self.data[b]
        if not (ma | mb):
            return self.emit_line(va, vb, first)
        if ma & mb:
            return
        t0 = t1 = f32(0)
        cm = ma | mb
        for plane in range(6):
            if not cm & (1 << plane):
                continue
            dp0, dp1 = _dist(va, plane), _dist(vb, plane)
            if not (np.isfinite(dp0) and np.isfinite(dp1)):
                return
            if dp1 < 0:
                t1 = max(t1, dp1 / (dp1 - dp0))
            if dp0 < 0:
                t0 = max(t0, dp0 / (dp0 - dp1))
            if t0 + t1 >= 1:
                return
        n0 = self.interp(t0, va, vb) if ma else va
        n1 = self.interp(t1, vb, va) if mb else vb
        if self.flat:           # copy_flat: the provoking (last) vertex's colour
            if ma:
                n0 = n0.copy()
                n0[4:8] = vb[4:8]
            if mb:
                n1 = n1.copy()
                n1[4:8] = vb[4:8]
        self.emit_line(n0, n1, first)

    def tri(self, a, b, c):
        m = [int(self.mask[i]) for i in (a, b, c)]
        verts = [self.data[a], self.data[b], self.data[c]]
        if not (m[0] | m[1] | m[2]):
            return self.cull_tri(*verts)
        if m[0] & m[1] & m[2]:
            return
        clipmask = m[0] | m[1] | m[2]
        inlist = list(verts)
        for plane in range(6):
            if not clipmask & (1 << plane):
                continue
            if len(inlist) < 3:
                break
            out = []
            prev = inlist[0]
            dp_prev = _dist(prev, plane)
            if not np.isfinite(dp_prev):
                return
            ring = inlist[1:] + inlist[:1]
            for vert in ring:
                dp = _dist(vert, plane)
                if not np.isfinite(dp):
                    return
                if dp_prev >= 0:
                    out.append(prev)
                    different = dp < 0
                else:
                    different = not dp < 0
                if different:
                    denom = dp - dp_prev
                    if dp < 0:
                        if -dp < dp_prev:
                            nv = self.interp(dp / denom, vert, prev)
                        else:
                            nv = self.interp(-dp_prev / denom, prev, vert)
                    else:
                        if -dp_prev < dp:
                            nv = self.interp(-dp_prev / denom, prev, vert)
                        else:
                            nv = self.interp(dp / denom, vert, prev)
                    out.append(nv)
                prev, dp_prev = vert, dp
            inlist = out
        if len(inlist) < 3:
            return
        if self.flat and inlist[0] is not verts[2]:
            inlist[0] = inlist[0].copy()
            inlist[0][4:8] = verts[2][4:8]
        for i in range(2, len(inlist)):
            self.cull_tri(inlist[i - 1], inlist[i], inlist[0])

    def cull_tri(self, v0, v1, v2):
        w0, w1, w2 = self.win(v0), self.win(v1), self.win(v2)
        if self.cull:
            with np.errstate(all="ignore"):
                ex, ey = w0[0] - w2[0], w0[1] - w2[1]
                fx, fy = w1[0] - w2[0], w1[1] - w2[1]
                det = ex * fy - ey * fx
            if not det != 0:
                return
            ccw = det < 0               # y down: a negative determinant is counter-clockwise
            front = ccw == self.front_ccw
            face = GL["GL_FRONT"] if front else GL["GL_BACK"]
            if self.cull_face == GL["GL_FRONT_AND_BACK"] or face == self.cull_face:
                return
        self.emit_tri((v0, w0), (v1, w1), (v2, w2))

    # ---- the last stage --------------------------------------------------------------

    def emit_point(self, v):
        w = self.win(v)
        if not self.fb:
            return self.sel.hit(w[2])
        self.sel.token(POINT_TOKEN)
        self.vertex(v, w)

    def emit_line(self, va, vb, first):
        wa, wb = self.win(va), self.win(vb)
        if not self.fb:
            self.sel.hit(wa[2])
            self.sel.hit(wb[2])
            return
        # Mesa's feedback stage writes GL_LINE_RESET_TOKEN only after a stipple reset
        # that its draw pipeline never sends it
        self.sel.token(LINE_TOKEN)
        self.vertex(va, wa)
        self.vertex(vb, wb)

    def emit_tri(self, *vw):
        if not self.fb:
            for _, w in vw:
                self.sel.hit(w[2])
            return
        self.sel.token(POLYGON_TOKEN)
        self.sel.token(3)
        for v, w in vw:
            self.vertex(v, w)

    def vertex(self, v, w):
        """_mesa_feedback_vertex: window x, y (flipped back up), z, 1 / (1 / w), colour, texcoord."""
        sel = self.sel
        has_z, has_w, has_color, has_tex = TYPES[sel.fb_type]
        sel.token(w[0])
        sel.token(self.height - w[1])
        if has_z:
            sel.token(w[2])
        if has_w:
            with np.errstate(all="ignore"):
                sel.token(f32(1) / w[3])
        if has_color:
            for c in v[4:8]:
                sel.token(c)
        if has_tex:
            for c in v[8:12]:
                sel.token(c)


def _dist(v, plane):
    """dot4 of the clip position with plane `plane` (Mesa's order: right, left, top,
    bottom, near, far)."""
    x, y, z, w = v[0], v[1], v[2], v[3]
    with np.errstate(all="ignore"):
        return (-x + w, x + w, -y + w, y + w, z + w, -z + w)[plane]


# ---- PyOpenGL's return values ------------------------------------------------------------

class GLSelectRecord:
    """A hit as PyOpenGL's OpenGL.GL.selection.GLSelectRecord: near and far as floats in
    [0, 1] (the record's values / (2^32 - 1)), names as ints."""
    DISTANCE_DIVISOR = float(2 ** 32 - 1)
    __slots__ = ("near", "far", "names")

    def __init__(self, near, far, names):
        self.near = near / self.DISTANCE_DIVISOR
        self.far = far / self.DISTANCE_DIVISOR
        self.names = names

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        return getattr(self, key)

    def __repr__(self):
        return f"GLSelectRecord(near={self.near!r}, far={self.far!r}, names={self.names!r})"


def select_records(buffer, total):
    out, i, n = [], 0, len(buffer)
    for _ in range(total):
        if i + 2 >= n:
            break
        count = int(buffer[i])
        out.append(GLSelectRecord(int(buffer[i + 1]), int(buffer[i + 2]),
                                  [int(v) for v in buffer[i + 3:i + 3 + count]]))
        i += 3 + count
    return out


class Vertex:
    """A feedback vertex as PyOpenGL's OpenGL.GL.feedback.Vertex."""
    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture


def parse_feedback(buffer, count, type_):
    """PyOpenGL's parseFeedback: tuples of (token, Vertex...) and pass-through values."""
    has_z, has_w, has_color, has_tex = TYPES[type_]
    size = 2 + has_z + has_w

    def vertex(i):
        v = buffer[i:i + size]
        i += size
        c = t = None
        if has_color:
            c = buffer[i:i + 4]
            i += 4
        if has_tex:
            t = buffer[i:i + 4]
            i += 4
        return Vertex(v, c, t), i
    out, i = [], 0
    while i < count:
        token = int(buffer[i])
        i += 1
        if token in (POINT_TOKEN, GL["GL_BITMAP_TOKEN"], GL["GL_DRAW_PIXEL_TOKEN"], GL["GL_COPY_PIXEL_TOKEN"]):
            v, i = vertex(i)
            out.append((token, v))
        elif token in (LINE_TOKEN, LINE_RESET_TOKEN):
            a, i = vertex(i)
            b, i = vertex(i)
            out.append((token, a, b))
        elif token == PASS_THROUGH_TOKEN:
            out.append((token, buffer[i]))
            i += 1
        elif token == POLYGON_TOKEN:
            n = int(buffer[i])
            i += 1
            item = [token]
            for _ in range(n):
                v, i = vertex(i)
                item.append(v)
            out.append(tuple(item))
        else:
            raise ValueError(f"Unrecognised token {token!r} in feedback stream")
    return out
