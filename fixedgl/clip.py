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
