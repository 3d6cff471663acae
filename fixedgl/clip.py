"""Mesa's clip stage for GL_LINE / GL_POINT polygons (draw_pipe_clip.c's do_clip_tri):
a triangle that crosses the view volume becomes a clipped polygon whose edges and
points the unfilled stage draws, new vertices on a frustum plane starting no edge.
A triangle with a NaN or infinite distance to a plane it crosses is dropped whole.
"""
import numpy as np

f32 = np.float32
FAR = 1e6       # |x|, |y| or |z| beyond FAR * |w|: a vertex the GPU's line clipping loses


def outcodes(clip):
    """Each vertex's clip mask over the frustum planes, in Mesa's order (right, left,
    top, bottom, near, far); a NaN coordinate is outside every plane it enters."""
    x, y, z, w = clip[:, 0], clip[:, 1], clip[:, 2], clip[:, 3]
    mask = np.zeros(len(clip), np.int64)
    with np.errstate(invalid="ignore"):
        for bit, d in enumerate((w - x, x + w, w - y, y + w, z + w, w - z)):
            mask |= np.where(d >= 0, 0, 1 << bit)
    return mask


def _dist(v, plane):
    x, y, z, w = v[0], v[1], v[2], v[3]
    return (-x + w, x + w, -y + w, y + w, z + w, -z + w)[plane]


def _lerp(t, a, b):
    return a + f32(t) * (b - a)


def polygon(data, flags, clipmask):
    """Clip one triangle: data (3, 4 + k) float32 rows of clip position and attributes,
    flags (3,) whether edge i (vertex i to i + 1) is drawn, vertex flags included.
    Returns (rows (n, 4 + k), drawn (n,)) of the clipped polygon, or None."""
    rows, edges = list(data), [bool(f) for f in flags]
    with np.errstate(all="ignore"):
        for plane in range(6):
            if not clipmask & (1 << plane) or len(rows) < 3:
                continue
            out_rows, out_edges = [], []
            prev, edge_prev = rows[0], edges[0]
            dp_prev = _dist(prev, plane)
            if not np.isfinite(dp_prev):
                return None
            for vert, edge in zip(rows[1:] + rows[:1], edges[1:] + edges[:1]):
                dp = _dist(vert, plane)
                if not np.isfinite(dp):
                    return None
                if dp_prev >= 0:
                    out_rows.append(prev)
                    out_edges.append(edge_prev)
                if (dp < 0) != (dp_prev < 0):
                    denom = dp - dp_prev
                    # interpolated from the vertex nearer the plane, as Mesa does
                    near_vert = (-dp < dp_prev) if dp < 0 else not (-dp_prev < dp)
                    nv = _lerp(dp / denom, vert, prev) if near_vert else _lerp(-dp_prev / denom, prev, vert)
                    out_rows.append(nv)
                    # going out: the edge along the plane is not drawn; coming in: the cut edge's flag
                    out_edges.append(False if dp < 0 else edge_prev)
                prev, edge_prev, dp_prev = vert, edge, dp
            rows, edges = out_rows, out_edges
    if len(rows) < 3:
        return None
    return np.array(rows, f32), np.array(edges, bool)


def point_order(n):
    """The order the unfilled stage meets a clipped polygon's points (emit_poly's fan)."""
    return [1, 2, 0] if n == 3 else [1, 0] + list(range(2, n))


def clip_polygons(clip, attrs, tris, flags, flat):
    """The clipped polygon (rows, drawn) of each triangle, or None where nothing is left.
    clip (n, 4), attrs (n, k): per vertex; tris (m, 3), flags (m, 3): edge i drawn;
    flat: every row takes the provoking (last) vertex's colour (columns 0:4 of attrs)."""
    m = outcodes(clip)[tris]
    data = np.concatenate([clip, attrs], 1).astype(f32)
    out = []
    for t, f, (m0, m1, m2) in zip(tris, flags, m.tolist()):
        poly = None if m0 & m1 & m2 else polygon(data[t], f, m0 | m1 | m2)
        if poly is not None and flat:
            poly[0][:, 4:8] = data[t[2], 4:8]
        out.append(poly)
    return out


def window_xy(clip, viewport):
    """Window x, y (y down) of clip coordinates (n, 4) in float32, as Mesa's draw module
    computes them: for its vertices and for the clipper's new ones."""
    with np.errstate(all="ignore"):
        inv = f32(1) / clip[:, 3]
        vx, vy, vw, vh = (f32(v) for v in viewport)
        half_w, half_h = vw / f32(2), vh / f32(2)
        return clip[:, 0] * inv * half_w + (vx + half_w), clip[:, 1] * inv * -half_h + (vy + half_h)


def on_plane(clip, tris):
    """Per triangle: a vertex exactly on a frustum plane another vertex is beyond. Mesa's
    clipper then repeats that vertex, and the zero-area fan triangle holding both takes
    the clockwise face's polygon mode (pieces below)."""
    m = outcodes(clip)[tris]
    crossed = m[:, 0] | m[:, 1] | m[:, 2]
    v = clip[tris]
    x, y, z, w = v[..., 0], v[..., 1], v[..., 2], v[..., 3]
    hit = np.zeros(len(tris), bool)
    for bit, d in enumerate((w - x, x + w, w - y, y + w, z + w, w - z)):
        hit |= ((d == 0).any(1)) & (crossed >> bit & 1).astype(bool)
    return hit


def piece_faces(rows, viewport, front_ccw, culled_faces):
    """Per edge or point k of a clipped polygon (its rows' clip coordinates): the face
    (0 front, 1 back) whose polygon mode draws it, or -1 where culled. Each belongs to
    one triangle of emit_poly's fan (k - 1 to k, the first edge and the last as well),
    faced by that triangle's window determinant as draw_pipe_cull.c and
    draw_pipe_unfilled.c face it: zero area is back-facing for culling and clockwise
    for the polygon mode, NaN (a vertex at w = 0) is clockwise for culling and
    counter-clockwise for the polygon mode. Also per item: whether its triangle has an
    area (a finite determinant not 0), so that filling it draws anything."""
    n = len(rows)
    x, y = window_xy(rows[:, :4], viewport)
    faces, solid = np.zeros(n, np.int64), np.zeros(n, bool)
    with np.errstate(all="ignore"):
        for i in range(2, n):
            a, b = i - 1, i
            det = (x[a] - x[0]) * (y[b] - y[0]) - (y[a] - y[0]) * (x[b] - x[0])
            face = 0 if (not det >= 0) == front_ccw else 1
            cull_face = 1 if det == 0 else (0 if (det < 0) == front_ccw else 1)
            items = [a] + ([0] if i == 2 else []) + ([n - 1] if i == n - 1 else [])
            faces[items] = -1 if cull_face in culled_faces else face
            solid[items] = np.isfinite(det) and det != 0
    return faces, solid


def by_piece(tris, flags, faces, back, cut, polys, drawn_mode, viewport, front_ccw, culled_faces):
    """The triangles again, each one the clipper cut (cut[k]) once per face its fan's
    triangles take (piece_faces): with the edges or points of that face where its
    polygon mode draws them (drawn_mode[face]), else (GL_FILL) not cut, to be filled
    whole; not at all where no piece takes a face or the clipper dropped the triangle
    (polys[k] None). Returns (tris, flags, faces, back, cut, polys)."""
    src, out_faces, out_polys = [], [], []
    for k, poly in enumerate(polys):
        if poly is None:
            if cut[k]:
                continue
            src.append(k)
            out_faces.append(faces[k])
            out_polys.append(None)
            continue
        rows, drawn = poly
        pf, solid = piece_faces(rows, viewport, front_ccw, culled_faces)
        for face in (faces[k], 1 - faces[k]):
            keep = drawn & (pf == face) if drawn_mode[face] else solid & (pf == face)
            if keep.any():
                src.append(k)
                out_faces.append(face)
                out_polys.append((rows, keep) if drawn_mode[face] else None)
    src = np.array(src, np.int64)
    cut = np.array([p is not None for p in out_polys], bool)      # filled rows go to the GPU
    return tris[src], flags[src], np.array(out_faces, np.int64), back[src], cut, out_polys
