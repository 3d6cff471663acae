/* fixedgl's compiled accelerator: the hot matrix calls and glVertex in one C call each.

   Each entry point takes a fast path only when it can do exactly what its Python form
   (GL.py, GLU.py) does: plain float or small int arguments, a plain State bound (bind),
   outside glBegin/glEnd, no GL error pending, the matrix a tuple of 16 floats. Anything
   else calls the Python form (the fallback given to `entry`), which checks arguments,
   sets errors and records display lists.

   Arithmetic is float32 as Mesa's m_matrix.c and libGLU do it (gluPerspective in
   double): every C float operation rounds once, as fastmat.py rounds each double result
   to float32, so both give the same bits. Built with -ffp-contract=off (no fused
   multiply-add) and without -ffast-math; sin and cos are called through pointers so the
   compiler cannot merge them into sincos. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <float.h>
#include <math.h>
#include <string.h>

#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0
#error "float expressions must be evaluated in float (SSE or NEON, not x87)"
#endif

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static float (*volatile p_sinf)(float) = sinf;
static float (*volatile p_cosf)(float) = cosf;
static double (*volatile p_sin)(double) = sin;      /* math.sin and math.cos, not sincos */
static double (*volatile p_cos)(double) = cos;

/* ---- float32 matrix arithmetic (M[row, col] at 4 row + col, as fastmat) ---------------- */

static int affine(const float *m)
{
    return m[12] == 0.0f && m[13] == 0.0f && m[14] == 0.0f && m[15] == 1.0f;
}

static void mul4(const float *a, const float *b, float *r)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            r[4 * i + j] = a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j]
                + a[4 * i + 3] * b[12 + j];
}

/* Mesa's matmul34 where both are affine, else matmul4 (fastmat.mul). */
static void mul(const float *a, const float *b, float *r)
{
    if (!(affine(a) && affine(b))) {
        mul4(a, b, r);
        return;
    }
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 4; j++)
            r[4 * i + j] = a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j];
        r[4 * i + 3] = r[4 * i + 3] + a[4 * i + 3];
    }
    r[12] = r[13] = r[14] = 0.0f;
    r[15] = 1.0f;
}

static void translated(const float *m, float x, float y, float z, float *r)
{
    memcpy(r, m, 16 * sizeof(float));
    for (int i = 0; i < 4; i++)
        r[4 * i + 3] = m[4 * i] * x + m[4 * i + 1] * y + m[4 * i + 2] * z + m[4 * i + 3];
}

static void scaled(const float *m, float x, float y, float z, float *r)
{
    for (int i = 0; i < 4; i++) {
        r[4 * i] = m[4 * i] * x;
        r[4 * i + 1] = m[4 * i + 1] * y;
        r[4 * i + 2] = m[4 * i + 2] * z;
        r[4 * i + 3] = m[4 * i + 3];
    }
}

static const float IDENT[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

/* m times Mesa's rotation; 0 where Mesa leaves m unchanged (fastmat.rotated). */
static int rotated(const float *m, float angle, float x, float y, float z, float *r)
{
    float s, c, R[16];
    if (angle == 0.0f)
        return 0;
    float a = (float)((double)angle * M_PI / 180.0);
    if (isfinite(a)) {
        s = p_sinf(a);
        c = p_cosf(a);
    } else {
        s = c = NAN;
    }
    memcpy(R, IDENT, sizeof R);
    if (x == 0.0f && y == 0.0f && z != 0.0f) {
        if (z < 0.0f)
            s = -s;
        R[0] = c; R[1] = -s; R[4] = s; R[5] = c;
    } else if (x == 0.0f && z == 0.0f && y != 0.0f) {
        if (y < 0.0f)
            s = -s;
        R[0] = c; R[2] = s; R[8] = -s; R[10] = c;
    } else if (y == 0.0f && z == 0.0f && x != 0.0f) {
        if (x < 0.0f)
            s = -s;
        R[5] = c; R[6] = -s; R[9] = s; R[10] = c;
    } else {
        float mag = (float)sqrt((double)(x * x + y * y + z * z));
        if (mag <= 1.0e-4)      /* NaN goes on, as in Mesa */
            return 0;
        x /= mag; y /= mag; z /= mag;
        float one_c = 1.0f - c;
        float xs = x * s, ys = y * s, zs = z * s;
        float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
        R[0] = one_c * xx + c;  R[1] = one_c * xy - zs; R[2] = one_c * zx + ys;
        R[4] = one_c * xy + zs; R[5] = one_c * yy + c;  R[6] = one_c * yz - xs;
        R[8] = one_c * zx - ys; R[9] = one_c * yz + xs; R[10] = one_c * zz + c;
    }
    mul(m, R, r);
    return 1;
}

static void normalize3(float *v)
{
    float r = (float)sqrt((double)(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    if (r == 0.0f)
        return;
    v[0] /= r; v[1] /= r; v[2] /= r;
}

static void cross3(const float *a, const float *b, float *r)
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

/* libGLU's gluLookAt matrix (float arithmetic), before its translation. */
static void look_at(const double *v, float *m)
{
    float f[3], up[3], s[3], u[3];
    for (int i = 0; i < 3; i++) {
        f[i] = (float)v[3 + i] - (float)v[i];
        up[i] = (float)v[6 + i];
    }
    normalize3(f);
    cross3(f, up, s);
    normalize3(s);
    cross3(s, f, u);
    float out[16] = {s[0], s[1], s[2], 0, u[0], u[1], u[2], 0, -f[0], -f[1], -f[2], 0, 0, 0, 0, 1};
    memcpy(m, out, sizeof out);
}

/* libGLU's gluPerspective matrix (double arithmetic); 0 where it returns early. */
static int perspective(double fovy, double aspect, double znear, double zfar, float *m)
{
    double radians = fovy / 2 * M_PI / 180;
    double dz = zfar - znear;
    double sine = p_sin(radians);
    if (dz == 0 || sine == 0 || aspect == 0)
        return 0;
    double cot = p_cos(radians) / sine;
    memset(m, 0, 16 * sizeof(float));
    m[0] = (float)(cot / aspect);
    m[5] = (float)cot;
    m[10] = (float)(-(zfar + znear) / dz);
    m[11] = (float)(-2 * znear * zfar / dz);
    m[14] = -1.0f;
    return 1;
}

/* ---- Python values -------------------------------------------------------------------- */

/* A plain float, or an int small enough that every product fastmat forms stays exact. */
static int number(PyObject *o, double *out)
{
    if (PyFloat_CheckExact(o)) {
        *out = PyFloat_AS_DOUBLE(o);
        return 1;
    }
    if (PyLong_CheckExact(o)) {
        int overflow;
        long v = PyLong_AsLongAndOverflow(o, &overflow);
        if (overflow || v > (1L << 24) || v < -(1L << 24))
            return 0;
        *out = (double)v;
        return 1;
    }
    return 0;
}

static int numbers(PyObject *const *args, Py_ssize_t n, double *out)
{
    for (Py_ssize_t i = 0; i < n; i++)
        if (!number(args[i], &out[i]))
            return 0;
    return 1;
}

/* A tuple of 16 floats (a matrix of fastmat). */
static int matrix_of(PyObject *t, float *m)
{
    if (!PyTuple_CheckExact(t) || PyTuple_GET_SIZE(t) != 16)
        return 0;
    for (int i = 0; i < 16; i++) {
        PyObject *v = PyTuple_GET_ITEM(t, i);
        if (!PyFloat_CheckExact(v))
            return 0;
        m[i] = (float)PyFloat_AS_DOUBLE(v);
    }
    return 1;
}

/* 16 numbers in column-major order (glLoadMatrixf's list or tuple), as a matrix. */
static int column_major(PyObject *seq, float *m)
{
    if (!(PyList_CheckExact(seq) || PyTuple_CheckExact(seq)) || PySequence_Fast_GET_SIZE(seq) != 16)
        return 0;
    PyObject **items = PySequence_Fast_ITEMS(seq);
    for (int i = 0; i < 16; i++) {
        double v;
        if (!number(items[i], &v))
            return 0;
        m[4 * (i & 3) + (i >> 2)] = (float)v;
    }
    return 1;
}

static PyObject *zero_f, *one_f;

/* The matrix as a tuple, reusing old's float objects where the value is the same. */
static PyObject *tuple_of(const float *m, PyObject *old)
{
    PyObject *t = PyTuple_New(16);
    if (!t)
        return NULL;
    for (int i = 0; i < 16; i++) {
        PyObject *v = NULL;
        if (old) {
            PyObject *o = PyTuple_GET_ITEM(old, i);
            float f = (float)PyFloat_AS_DOUBLE(o);
            if (memcmp(&f, &m[i], sizeof f) == 0)
                v = o;
        }
        if (!v) {
            static const float pz = 0.0f, one = 1.0f;
            if (memcmp(&m[i], &pz, sizeof pz) == 0)
                v = zero_f;
            else if (memcmp(&m[i], &one, sizeof one) == 0)
                v = one_f;
        }
        if (v) {
            Py_INCREF(v);
        } else if (!(v = PyFloat_FromDouble(m[i]))) {
            Py_DECREF(t);
            return NULL;
        }
        PyTuple_SET_ITEM(t, i, v);
    }
    if (PyObject_GC_IsTracked(t))       /* 16 floats: in no cycle (see untracked) */
        PyObject_GC_UnTrack(t);
    return t;
}

/* ---- the bound State ------------------------------------------------------------------ */

static PyObject *g_state;       /* the State the fast paths may change, or NULL */
static PyObject *g_sdict;       /* its __dict__ */
static PyObject *g_rdict;       /* its recorder's __dict__ */
static PyObject *g_vertices;    /* the recorder's vertex bytearray (float32 x, y, z, w), or NULL */
static PyObject *g_texcoords;   /* its flat texcoord list (first vertex, s, t, r, q per entry), or NULL */
static PyObject *g_identity;    /* fastmat.IDENTITY */
static unsigned long long g_hits;   /* calls that took a fast path (tests read it: hits()) */
static PyObject *s_rec, *s_mode, *s_runs, *s_error, *s_stack, *s_items, *s_depth, *s_set_top;
static PyObject *s_stacks, *s_light, *s_position, *s_mat, *s_change;
static PyObject *s_problem, *s_C, *s_raster, *s_held, *s_cache, *s_key, *s_clip, *s_ps, *s_ms, *s_cs, *s_limit;

/* What a fast path works on: the current stack's items and top. */
typedef struct {
    PyObject *items;            /* new reference */
    PyObject *top;              /* borrowed from items */
    Py_ssize_t n;               /* len(items) */
    int batch;                  /* the recorder holds closed runs (State._set_top may keep the batch) */
    float m[16];
} Cur;

/* stack.items (a new reference) or NULL with no error set. A MatrixStack's list is made
   once and never replaced, so the last few are kept by stack (strong references). */
static PyObject *k_modelview, *k_projection;    /* the stacks' keys */
static PyObject *cached_stack[4], *cached_items[4];
static int cached_next;

static PyObject *stack_items(PyObject *stack)
{
    for (int i = 0; i < 4; i++)
        if (cached_stack[i] == stack) {
            Py_INCREF(cached_items[i]);
            return cached_items[i];
        }
    PyObject *items = PyObject_GetAttr(stack, s_items);
    if (!items || !PyList_CheckExact(items)) {
        Py_XDECREF(items);
        PyErr_Clear();
        return NULL;
    }
    int i = cached_next++ & 3;
    Py_INCREF(stack);
    Py_XSETREF(cached_stack[i], stack);
    Py_INCREF(items);
    Py_XSETREF(cached_items[i], items);
    return items;
}

/* 1 where a plain State is bound, outside glBegin/glEnd, with no error pending. */
static int plain(void)
{
    if (!g_state)
        return 0;
    PyObject *mode = PyDict_GetItemWithError(g_rdict, s_mode);
    if (mode != Py_None)
        return 0;
    PyObject *err = PyDict_GetItemWithError(g_sdict, s_error);
    return err && PyLong_CheckExact(err) && PyLong_AsLong(err) == 0;
}

/* 1 where the fast path may run (c filled, c->m only where parse is set), 0 where the
   Python form must. */
static int stack_top(Cur *c, int parse)
{
    if (!plain())
        return 0;
    PyObject *runs = PyDict_GetItemWithError(g_rdict, s_runs);
    PyObject *stack = PyDict_GetItemWithError(g_sdict, s_stack);
    if (!runs || !PyList_CheckExact(runs) || !stack)
        return 0;
    PyObject *items = stack_items(stack);
    if (!items)
        return 0;
    if (PyList_GET_SIZE(items) < 1 ||
            (parse && !matrix_of(PyList_GET_ITEM(items, PyList_GET_SIZE(items) - 1), c->m))) {
        Py_DECREF(items);
        return 0;
    }
    c->items = items;
    c->n = PyList_GET_SIZE(items);
    c->top = PyList_GET_ITEM(items, c->n - 1);
    c->batch = PyList_GET_SIZE(runs) > 0;
    g_hits++;
    return 1;
}

static int current(Cur *c)
{
    return stack_top(c, 1);
}

static int batch_change(Cur *c, PyObject *t);

/* Replace the top by t (stolen): directly, or through State._set_top while a batch is
   recorded (it keeps the batch or draws it first). */
static PyObject *set_top(Cur *c, PyObject *t)
{
    PyObject *items = c->items;
    if (!t) {
        Py_DECREF(items);
        return NULL;
    }
    if (!c->batch) {
        PyList_SET_ITEM(items, c->n - 1, t);
        Py_DECREF(c->top);
        Py_DECREF(items);
        Py_RETURN_NONE;
    }
    int done = batch_change(c, t);     /* the batch goes on, in C (the small-batch section) */
    Py_DECREF(items);
    if (done) {
        Py_DECREF(t);
        if (done < 0)
            return NULL;
        Py_RETURN_NONE;
    }
    PyObject *r = PyObject_CallMethodOneArg(g_state, s_set_top, t);
    Py_DECREF(t);
    if (!r)
        return NULL;
    Py_DECREF(r);
    Py_RETURN_NONE;     /* outside glBegin, _set_top sets no error */
}

static PyObject *set_matrix(Cur *c, const float *m)
{
    return set_top(c, tuple_of(m, c->top));
}

#define FALLBACK() PyObject_Vectorcall(self, args, nargs, kwnames)
#define ENTRY_ARGS PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames

/* ---- entry points (self: the Python form) --------------------------------------------- */

/* glTranslate and glScale: the top replaced by op(top, x, y, z). */
static PyObject *xyz(ENTRY_ARGS, void (*op)(const float *, float, float, float, float *))
{
    double v[3];
    float r[16];
    Cur c;
    if (kwnames || nargs != 3 || !numbers(args, 3, v) || !current(&c))
        return FALLBACK();
    op(c.m, (float)v[0], (float)v[1], (float)v[2], r);
    return set_matrix(&c, r);
}

static PyObject *e_translate(ENTRY_ARGS) { return xyz(self, args, nargs, kwnames, translated); }
static PyObject *e_scale(ENTRY_ARGS) { return xyz(self, args, nargs, kwnames, scaled); }

static PyObject *e_rotate(ENTRY_ARGS)
{
    double v[4];
    float r[16];
    Cur c;
    if (kwnames || nargs != 4 || !numbers(args, 4, v) || !current(&c))
        return FALLBACK();
    if (!rotated(c.m, (float)v[0], (float)v[1], (float)v[2], (float)v[3], r)) {
        Py_DECREF(c.items);
        Py_RETURN_NONE;
    }
    return set_matrix(&c, r);
}

static PyObject *e_load_identity(ENTRY_ARGS)
{
    Cur c;
    if (kwnames || nargs != 0 || !g_identity || !stack_top(&c, 0))
        return FALLBACK();
    Py_INCREF(g_identity);
    return set_top(&c, g_identity);
}

static PyObject *e_load_matrix(ENTRY_ARGS)
{
    float m[16];
    Cur c;
    if (kwnames || nargs != 1 || !column_major(args[0], m) || !stack_top(&c, 0))
        return FALLBACK();
    return set_top(&c, tuple_of(m, NULL));
}

static PyObject *e_mult_matrix(ENTRY_ARGS)
{
    float m[16], r[16];
    Cur c;
    if (kwnames || nargs != 1 || !column_major(args[0], m) || !current(&c))
        return FALLBACK();
    mul4(c.m, m, r);
    return set_matrix(&c, r);
}

static PyObject *e_push_matrix(ENTRY_ARGS)
{
    Cur c;
    if (kwnames || nargs != 0 || !stack_top(&c, 0))
        return FALLBACK();
    PyObject *stack = PyDict_GetItemWithError(g_sdict, s_stack);
    PyObject *depth = stack ? PyObject_GetAttr(stack, s_depth) : NULL;
    long d = depth && PyLong_CheckExact(depth) ? PyLong_AsLong(depth) : -1;
    Py_XDECREF(depth);
    PyErr_Clear();
    if (c.n >= d) {         /* overflow (or no depth): the Python form sets the error */
        Py_DECREF(c.items);
        return FALLBACK();
    }
    int e = PyList_Append(c.items, c.top);
    Py_DECREF(c.items);
    if (e < 0)
        return NULL;
    Py_RETURN_NONE;
}

static PyObject *e_pop_matrix(ENTRY_ARGS)
{
    Cur c;
    if (kwnames || nargs != 0 || !stack_top(&c, 0))
        return FALLBACK();
    if (c.n <= 1) {
        Py_DECREF(c.items);     /* underflow: the Python form */
        return FALLBACK();
    }
    if (c.batch && PyList_GET_ITEM(c.items, c.n - 2) != c.top) {
        int done = batch_change(&c, NULL);     /* the batch goes on, or the Python form */
        Py_DECREF(c.items);
        if (done < 0)
            return NULL;
        if (!done)
            return FALLBACK();
        Py_RETURN_NONE;
    }
    int e = PyList_SetSlice(c.items, c.n - 1, c.n, NULL);
    Py_DECREF(c.items);
    if (e < 0)
        return NULL;
    Py_RETURN_NONE;
}

static PyObject *e_look_at(ENTRY_ARGS)
{
    double v[9];
    float m[16], r[16], t[16];
    Cur c;
    if (kwnames || nargs != 9 || !numbers(args, 9, v) || !current(&c))
        return FALLBACK();
    if (c.batch) {          /* two changes of the top in one batch: the Python form */
        Py_DECREF(c.items);
        return FALLBACK();
    }
    look_at(v, m);
    mul4(c.m, m, r);
    translated(r, (float)-v[0], (float)-v[1], (float)-v[2], t);
    return set_matrix(&c, t);
}

static PyObject *e_perspective(ENTRY_ARGS)
{
    double v[4];
    float m[16], r[16];
    Cur c;
    /* math.sin raises for an infinite angle: the Python form */
    if (kwnames || nargs != 4 || !numbers(args, 4, v) || !isfinite(v[0]) || !current(&c))
        return FALLBACK();
    if (!perspective(v[0], v[1], v[2], v[3], m)) {
        Py_DECREF(c.items);
        Py_RETURN_NONE;
    }
    mul4(c.m, m, r);
    return set_matrix(&c, r);
}

/* ---- lighting: where the call changes nothing (lighting.py's Lighting) ----------------- */

#define LIGHT0 0x4000
#define NLIGHTS 8
#define GL_POSITION 0x1203
#define GL_SHININESS 0x1601
#define GL_FRONT 0x0404
#define GL_BACK 0x0405
#define GL_FRONT_AND_BACK 0x0408
#define GL_MODELVIEW 0x1700
#define GL_PROJECTION_MODE 0x1701

/* state.light's float32 array `name` of the given shape, C-contiguous, or 0. */
static int light_array(PyObject *light, PyObject *name, Py_buffer *b, int ndim, const Py_ssize_t *shape)
{
    PyObject *a = PyObject_GetAttr(light, name);
    if (!a) {
        PyErr_Clear();
        return 0;
    }
    int ok = PyObject_GetBuffer(a, b, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) == 0;
    Py_DECREF(a);
    if (!ok) {
        PyErr_Clear();
        return 0;
    }
    ok = b->ndim == ndim && b->itemsize == 4 && b->format && strcmp(b->format, "f") == 0;
    for (int i = 0; ok && i < ndim; i++)
        ok = b->shape[i] == shape[i];
    if (!ok)
        PyBuffer_Release(b);
    return ok;
}

static int small_int(PyObject *o, long *v)
{
    int overflow;
    if (!PyLong_CheckExact(o))
        return 0;
    *v = PyLong_AsLongAndOverflow(o, &overflow);
    return !overflow;
}

/* glLightfv(light, GL_POSITION, 4 numbers): the eye-space position computed here as
   Lighting.set_light computes it (TRANSFORM_POINT in float32); Lighting._change stores it. */
/* The top of stacks[mode] (borrowed), or NULL. */
static PyObject *stack_top_of(PyObject *stacks, long mode)
{
    PyObject *key = mode == GL_MODELVIEW ? k_modelview : mode == GL_PROJECTION_MODE ? k_projection : NULL;
    PyObject *stack = key && PyDict_CheckExact(stacks) ? PyDict_GetItemWithError(stacks, key) : NULL;
    PyObject *items = stack ? stack_items(stack) : NULL;
    PyObject *top = items && PyList_GET_SIZE(items) >= 1 ?
        PyList_GET_ITEM(items, PyList_GET_SIZE(items) - 1) : NULL;
    Py_XDECREF(items);      /* the stack's list keeps top */
    return top;
}

static PyObject *e_light_fv(ENTRY_ARGS)
{
    long light, pname;
    double v[4];
    float m[16], p[4];
    Py_buffer b;
    static const Py_ssize_t shape[2] = {NLIGHTS, 4};
    if (kwnames || nargs != 3 || !small_int(args[0], &light) || !small_int(args[1], &pname) ||
            pname != GL_POSITION || light < LIGHT0 || light >= LIGHT0 + NLIGHTS ||
            !(PyList_CheckExact(args[2]) || PyTuple_CheckExact(args[2])) ||
            PySequence_Fast_GET_SIZE(args[2]) != 4 || !numbers(PySequence_Fast_ITEMS(args[2]), 4, v) || !plain())
        return FALLBACK();
    PyObject *stacks = PyDict_GetItemWithError(g_sdict, s_stacks);
    PyObject *light_obj = PyDict_GetItemWithError(g_sdict, s_light);
    PyObject *top = stacks ? stack_top_of(stacks, GL_MODELVIEW) : NULL;
    int ok = top && matrix_of(top, m) && light_obj;
    PyErr_Clear();
    if (!ok || !light_array(light_obj, s_position, &b, 2, shape))
        return FALLBACK();
    float x = (float)v[0], y = (float)v[1], z = (float)v[2], w = (float)v[3];
    for (int r = 0; r < 4; r++)
        p[r] = m[4 * r] * x + m[4 * r + 1] * y + m[4 * r + 2] * z + m[4 * r + 3] * w;
    const float *t = (const float *)b.buf + 4 * (light - LIGHT0);
    int same = t[0] == p[0] && t[1] == p[1] && t[2] == p[2] && t[3] == p[3];
    PyBuffer_Release(&b);
    g_hits++;
    if (same)
        Py_RETURN_NONE;
    PyObject *target = NULL, *value = NULL, *r = NULL, *pos = PyObject_GetAttr(light_obj, s_position);
    if (pos)
        target = PySequence_GetItem(pos, light - LIGHT0);
    if (target)
        value = Py_BuildValue("(dddd)", (double)p[0], (double)p[1], (double)p[2], (double)p[3]);
    if (value)
        r = PyObject_CallMethodObjArgs(light_obj, s_change, target, value, NULL);
    Py_XDECREF(pos);
    Py_XDECREF(target);
    Py_XDECREF(value);
    if (!r)
        return NULL;
    Py_DECREF(r);       /* outside glBegin, _change sets no error */
    Py_RETURN_NONE;
}

/* glMaterialf(face, GL_SHININESS, x) with x what the faces hold: nothing to do (as
   Lighting.set_material's first test); any other call is the Python form's. */
static PyObject *e_material_f(ENTRY_ARGS)
{
    long face, pname;
    double x;
    Py_buffer b;
    static const Py_ssize_t shape[3] = {2, 5, 4};
    if (kwnames || nargs != 3 || !small_int(args[0], &face) || !small_int(args[1], &pname) ||
            pname != GL_SHININESS || !number(args[2], &x) || !plain())
        return FALLBACK();
    float f = (float)x;
    int first = face == GL_BACK ? 1 : 0, last = face == GL_FRONT ? 0 : 1;
    PyObject *light_obj = PyDict_GetItemWithError(g_sdict, s_light);
    if (!(face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK) || !(f >= 0.0f && f <= 128.0f) ||
            !light_obj || !light_array(light_obj, s_mat, &b, 3, shape))
        return FALLBACK();
    int same = 1;
    for (int i = first; i <= last; i++) {
        const float *t = (const float *)b.buf + 20 * i + 16;      /* mat[face, SHI] */
        same = same && t[0] == f && t[1] == 0.0f && t[2] == 0.0f && t[3] == 0.0f;
    }
    PyBuffer_Release(&b);
    if (!same)
        return FALLBACK();
    g_hits++;
    Py_RETURN_NONE;
}

/* glVertex: x, y, z, w as float32 onto the recorder's bytearray, as GL.py's
   `_vertex_extend(VERTEX.pack(x, y, z, w))` (struct's "=4f": the C cast of the double,
   native order). Any argument not an exact float or int, an int beyond a double, or a
   finite value beyond float32 (struct raises) takes the Python form: bad_vertex. */
static PyObject *vertex(ENTRY_ARGS, Py_ssize_t n)
{
    PyObject *V = g_vertices;
    float f[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    if (!V || kwnames || nargs != n)
        return FALLBACK();
    for (Py_ssize_t i = 0; i < n; i++) {
        PyObject *a = args[i];
        double d;
        if (PyFloat_CheckExact(a))
            d = PyFloat_AS_DOUBLE(a);
        else if (PyLong_CheckExact(a)) {
            d = PyLong_AsDouble(a);
            if (d == -1.0 && PyErr_Occurred()) {
                PyErr_Clear();
                return FALLBACK();
            }
        } else
            return FALLBACK();
        f[i] = (float)d;
        if (isinf(f[i]) && !isinf(d))
            return FALLBACK();
    }
    Py_ssize_t len = PyByteArray_GET_SIZE(V);
    if (PyByteArray_Resize(V, len + (Py_ssize_t)sizeof f) < 0)
        return NULL;
    memcpy(PyByteArray_AS_STRING(V) + len, f, sizeof f);
    Py_RETURN_NONE;
}

/* glTexCoord2f/2d: (first vertex, s, t, 0.0, 1.0) onto the recorder's flat list, as
   GL.py's `_texcoord_extend((len(_vertices) >> 4, s, t, 0.0, 1.0))`, the same objects;
   anything but two exact floats or ints takes the Python form. */
static PyObject *e_texcoord2(ENTRY_ARGS)
{
    PyObject *T = g_texcoords, *V = g_vertices;
    if (!T || !V || kwnames || nargs != 2)
        return FALLBACK();
    for (Py_ssize_t i = 0; i < 2; i++)
        if (!PyFloat_CheckExact(args[i]) && !PyLong_CheckExact(args[i]))
            return FALLBACK();
    PyObject *first = PyLong_FromSsize_t(PyByteArray_GET_SIZE(V) >> 4);
    if (!first)
        return NULL;
    PyObject *entry[5] = {first, args[0], args[1], zero_f, one_f};
    for (int i = 0; i < 5; i++)
        if (PyList_Append(T, entry[i]) < 0) {
            Py_DECREF(first);
            return NULL;
        }
    Py_DECREF(first);
    Py_RETURN_NONE;
}

static PyObject *e_vertex2(ENTRY_ARGS) { return vertex(self, args, nargs, kwnames, 2); }
static PyObject *e_vertex3(ENTRY_ARGS) { return vertex(self, args, nargs, kwnames, 3); }
static PyObject *e_vertex4(ENTRY_ARGS) { return vertex(self, args, nargs, kwnames, 4); }

/* ==== small batches: glBegin, glEnd, glColor3f, a matrix change inside a batch ========== */
/* What batch.Recorder.begin / end, GL.py's glColor3f and stream.set_top / pop do, for
   the common case only: every value read is checked first (exact ints, lists, tuples)
   and anything else (a vertex outside glBegin, a block Mesa drops, an incomplete
   element, a format grown inside a block, a batch at BATCH_LIMIT, a colour list about
   to be compacted) calls the Python form before anything is changed. */

static PyObject *g_colors;      /* the recorder's colour list (rec.C), bound with its vertices */
static PyObject *g_fresh;       /* batch._Fresh */
static PyObject *g_stream;      /* stream.py's module dict (ENABLED) */
static PyObject *g_options;     /* options.current (batching) */
static PyObject *g_gl, *g_statemod;     /* GL.py's module dict (_STREAM_MAX), state.py's (BATCH_LIMIT) */
static PyObject *s_n, *s_start, *s_M, *s_fmt, *s_fmt_from, *s_big, *s_at_end, *s_at_begin, *s_wide, *s_compacted;
static PyObject *s_N, *s_T, *s_E, *s_V, *s_breaks, *s_prev, *s_dropping, *s_unchecked, *s_matrix_mode;
static PyObject *s_merge_kept, *s_version, *s_renderer, *s_ENABLED, *s_batching, *s_STREAM_MAX, *s_BATCH_LIMIT;

#define GL_TEXTURE_MODE 0x1702
#define TEX_WIDTH 5     /* batch.TEX */

/* d[key] as a C long where it is an exact int. */
static int dict_long(PyObject *d, PyObject *key, long *out)
{
    PyObject *v = PyDict_GetItemWithError(d, key);
    if (!v || !PyLong_CheckExact(v))
        return 0;
    int overflow;
    *out = PyLong_AsLongAndOverflow(v, &overflow);
    return !overflow && !(*out == -1 && PyErr_Occurred());
}

static PyObject *dict_list(PyObject *d, PyObject *key)
{
    PyObject *v = PyDict_GetItemWithError(d, key);
    return v && PyList_CheckExact(v) ? v : NULL;
}

static int set_long(PyObject *d, PyObject *key, long v)
{
    PyObject *o = PyLong_FromLong(v);
    int e = o ? PyDict_SetItem(d, key, o) : -1;
    Py_XDECREF(o);
    return e;
}

static int item_long(PyObject *o, long *out)
{
    if (!PyLong_CheckExact(o))
        return 0;
    int overflow;
    *out = PyLong_AsLongAndOverflow(o, &overflow);
    return !overflow && !(*out == -1 && PyErr_Occurred());
}

/* batch._INDEPENDENT (vertices an element; 0 for the connected modes) and _MINIMUM; 0 for
   what glBegin takes no fast path for. */
static int mode_sizes(long mode, long *per, long *minimum)
{
    static const long PER[14] = {1, 2, 0, 0, 3, 0, 0, 4, 0, 0, 4, 0, 6, 0};
    static const long MIN[14] = {1, 2, 2, 2, 3, 3, 3, 4, 4, 3, 4, 4, 6, 6};
    if (mode < 0 || mode > 13)
        return 0;
    *per = PER[mode];
    *minimum = MIN[mode];
    return 1;
}

/* The recorder's entry counts of C, N, T, E (Recorder._lengths), or 0. */
static int stream_lengths(long *lens)
{
    PyObject *C = dict_list(g_rdict, s_C), *N = dict_list(g_rdict, s_N), *T = dict_list(g_rdict, s_T);
    PyObject *E = dict_list(g_rdict, s_E), *done = dict_list(g_rdict, s_compacted);
    long c0, c1;
    if (!C || !N || !T || !E || !done || PyList_GET_SIZE(done) != 2 || !item_long(PyList_GET_ITEM(done, 0), &c0) ||
            !item_long(PyList_GET_ITEM(done, 1), &c1))
        return 0;
    lens[0] = c0 + (long)PyList_GET_SIZE(C);
    lens[1] = c1 + (long)PyList_GET_SIZE(N);
    lens[2] = (long)(PyList_GET_SIZE(T) / TEX_WIDTH);
    lens[3] = (long)PyList_GET_SIZE(E);
    return 1;
}

/* A tuple of 4 exact ints into v. */
static int four_longs(PyObject *t, long *v)
{
    if (!t || !PyTuple_CheckExact(t) || PyTuple_GET_SIZE(t) != 4)
        return 0;
    for (int i = 0; i < 4; i++)
        if (!item_long(PyTuple_GET_ITEM(t, i), &v[i]))
            return 0;
    return 1;
}

/* o (a new reference, or NULL), no longer tracked by the garbage collector: what this
   section makes holds only numbers and tuples of numbers, so it is in no cycle, and the
   collector then need not walk the hundreds of thousands of entries a batch holds. */
static PyObject *untracked(PyObject *o)
{
    if (o && PyObject_GC_IsTracked(o))
        PyObject_GC_UnTrack(o);
    return o;
}

/* The tuple of the 4 counts v, with the items of old (4 ints) where they are the same. */
static PyObject *four_tuple(const long *v, const long *was, PyObject *old)
{
    PyObject *t = PyTuple_New(4);
    for (int i = 0; t && i < 4; i++) {
        PyObject *o = v[i] == was[i] ? Py_NewRef(PyTuple_GET_ITEM(old, i)) : PyLong_FromLong(v[i]);
        if (!o)
            Py_CLEAR(t);
        else
            PyTuple_SET_ITEM(t, i, o);
    }
    return untracked(t);
}

/* The last entry of a C or N list: a tuple of (first vertex, value, ...), or NULL. */
static PyObject *last_entry(PyObject *list)
{
    Py_ssize_t k = list ? PyList_GET_SIZE(list) : 0;
    PyObject *e = k ? PyList_GET_ITEM(list, k - 1) : NULL;
    return e && PyTuple_CheckExact(e) && PyTuple_GET_SIZE(e) >= 2 ? e : NULL;
}

/* Recorder._refresh(streams) with the format fmt. */
static int refresh(long streams, long fmt)
{
    long skip = fmt | ~streams;
    PyObject *lists[2] = {dict_list(g_rdict, s_C), dict_list(g_rdict, s_N)};
    for (int k = 0; k < 2; k++) {
        PyObject *last = last_entry(lists[k]);
        if (skip >> k & 1 || !last || Py_TYPE(PyTuple_GET_ITEM(last, 1)) == (PyTypeObject *)g_fresh)
            continue;
        PyObject *v = untracked(PyObject_CallOneArg(g_fresh, PyTuple_GET_ITEM(last, 1)));
        if (!v) {
            if (PyErr_ExceptionMatches(PyExc_TypeError) || PyErr_ExceptionMatches(PyExc_ValueError) ||
                    PyErr_ExceptionMatches(PyExc_OverflowError)) {
                PyErr_Clear();
                continue;
            }
            return -1;
        }
        Py_ssize_t size = PyTuple_GET_SIZE(last);
        PyObject *t = PyTuple_New(size);
        if (!t) {
            Py_DECREF(v);
            return -1;
        }
        for (Py_ssize_t i = 0; i < size; i++) {
            PyObject *o = i == 1 ? v : PyTuple_GET_ITEM(last, i);
            if (i != 1)
                Py_INCREF(o);
            PyTuple_SET_ITEM(t, i, o);
        }
        if (PyList_SetItem(lists[k], PyList_GET_SIZE(lists[k]) - 1, untracked(t)) < 0)
            return -1;
    }
    return 0;
}

/* The Python form, any lookup's error cleared. */
static PyObject *python_form(ENTRY_ARGS)
{
    PyErr_Clear();
    return FALLBACK();
}

static PyObject *e_begin(ENTRY_ARGS)
{
    long mode, per, minimum, n, fmt, fmt_from, big, lens[4], ends[4];
    /* (a GL error pending does not matter: glBegin's Python form does not look) */
    if (kwnames || nargs != 1 || !g_fresh || !item_long(args[0], &mode) || !mode_sizes(mode, &per, &minimum) ||
            !g_state || PyDict_GetItemWithError(g_rdict, s_mode) != Py_None)
        goto python;
    PyObject *V = PyDict_GetItemWithError(g_rdict, s_V), *M = dict_list(g_rdict, s_M);
    PyObject *wide = PyDict_GetItemWithError(g_rdict, s_wide), *breaks = dict_list(g_rdict, s_breaks);
    PyObject *at_end = PyDict_GetItemWithError(g_rdict, s_at_end), *n_obj = PyDict_GetItemWithError(g_rdict, s_n);
    if (!V || V != g_vertices || !M || !breaks || !wide || !PyTuple_CheckExact(wide) || PyTuple_GET_SIZE(wide) != 2 ||
            !PyList_CheckExact(PyTuple_GET_ITEM(wide, 0)) || !PyList_CheckExact(PyTuple_GET_ITEM(wide, 1)) ||
            !n_obj || !item_long(n_obj, &n) || !dict_long(g_rdict, s_fmt, &fmt) ||
            !dict_long(g_rdict, s_fmt_from, &fmt_from) || !dict_long(g_rdict, s_big, &big) ||
            !four_longs(at_end, ends) || !stream_lengths(lens) || (PyByteArray_GET_SIZE(V) >> 4) > n)
        goto python;
    const long fmt0 = fmt, fmt_from0 = fmt_from, big0 = big;
    long stale = 0;
    Py_ssize_t m = PyList_GET_SIZE(M);
    if (m) {
        PyObject *e = PyList_GET_ITEM(M, m - 1);
        long first;
        if (!PyTuple_CheckExact(e) || PyTuple_GET_SIZE(e) < 1 || !item_long(PyTuple_GET_ITEM(e, 0), &first))
            goto python;
        if (first == n && fmt_from != n) {     /* new matrices: Mesa's format starts over */
            fmt = big = 0;
            fmt_from = n;
            stale = 3;
        }
    }
    PyObject *w0 = PyTuple_GET_ITEM(wide, 0), *w2 = PyTuple_GET_ITEM(wide, 1);
    int has0 = PyList_GET_SIZE(w0) > 0, has2 = PyList_GET_SIZE(w2) > 0;
    int between = has0 || has2;
    for (int k = 0; k < 4; k++)
        between |= lens[k] != ends[k];
    if (between) {              /* Recorder._between */
        long given = 0;
        for (int k = 0; k < 4; k++)
            if (lens[k] > ends[k])
                given |= 1L << k;
        if (n > fmt_from) {
            long grown = given & ~fmt, w = 0;
            if (has0 || has2)
                w = ((has0 ? 1 : 0) | (has2 ? 4 : 0)) & (fmt | grown);
            if (grown || (w & fmt & ~big)) {
                PyObject *at = PyLong_FromLong(n);
                int e = at ? PyList_Append(breaks, at) : -1;
                Py_XDECREF(at);
                if (e < 0)
                    return NULL;
                if (grown && n - fmt_from > 8)
                    fmt = big = w = grown = 0;
                fmt |= grown;
                fmt_from = n;
            }
            big |= w;
        }
        if ((has0 && PyList_SetSlice(w0, 0, PY_SSIZE_T_MAX, NULL) < 0) ||
                (has2 && PyList_SetSlice(w2, 0, PY_SSIZE_T_MAX, NULL) < 0))
            return NULL;
        stale |= given;
    }
    PyObject *at_begin = between ? four_tuple(lens, ends, at_end) : Py_NewRef(at_end);
    if (!at_begin || PyDict_SetItem(g_rdict, s_at_begin, at_begin) < 0) {
        Py_XDECREF(at_begin);
        return NULL;
    }
    Py_DECREF(at_begin);
    if (PyDict_SetItem(g_sdict, s_unchecked, Py_True) < 0 || PyDict_SetItem(g_rdict, s_mode, args[0]) < 0 ||
            PyDict_SetItem(g_rdict, s_start, n_obj) < 0 || (fmt != fmt0 && set_long(g_rdict, s_fmt, fmt) < 0) ||
            (fmt_from != fmt_from0 && (fmt_from == n ? PyDict_SetItem(g_rdict, s_fmt_from, n_obj)
                                                     : set_long(g_rdict, s_fmt_from, fmt_from)) < 0) ||
            (big != big0 && set_long(g_rdict, s_big, big) < 0))
        return NULL;
    if ((stale & ~fmt) && refresh(stale, fmt) < 0)
        return NULL;
    g_hits++;
    Py_RETURN_NONE;
python:
    return python_form(self, args, nargs, kwnames);
}

static PyObject *e_end(ENTRY_ARGS)
{
    long mode, per, minimum, start, fmt_from, err, lens[4], begun[4];
    PyObject *mode_obj = g_state ? PyDict_GetItemWithError(g_rdict, s_mode) : NULL;
    PyObject *start_obj = g_state ? PyDict_GetItemWithError(g_rdict, s_start) : NULL;
    PyObject *from_obj = g_state ? PyDict_GetItemWithError(g_rdict, s_fmt_from) : NULL;
    if (kwnames || nargs != 0 || !mode_obj || !item_long(mode_obj, &mode) || !mode_sizes(mode, &per, &minimum) ||
            !dict_long(g_sdict, s_error, &err) || err || !start_obj || !item_long(start_obj, &start) ||
            !from_obj || !item_long(from_obj, &fmt_from))
        goto python;
    PyObject *V = PyDict_GetItemWithError(g_rdict, s_V), *M = dict_list(g_rdict, s_M);
    PyObject *runs = dict_list(g_rdict, s_runs), *wide = PyDict_GetItemWithError(g_rdict, s_wide);
    PyObject *at_begin = PyDict_GetItemWithError(g_rdict, s_at_begin);
    if (!V || V != g_vertices || !M || !runs || !wide || !PyTuple_CheckExact(wide) || PyTuple_GET_SIZE(wide) != 2 ||
            !PyList_CheckExact(PyTuple_GET_ITEM(wide, 0)) || PyList_GET_SIZE(PyTuple_GET_ITEM(wide, 0)) ||
            !PyList_CheckExact(PyTuple_GET_ITEM(wide, 1)) || PyList_GET_SIZE(PyTuple_GET_ITEM(wide, 1)) ||
            PyDict_GetItemWithError(g_rdict, s_dropping) != Py_None || !four_longs(at_begin, begun) ||
            !stream_lengths(lens))
        goto python;
    for (int k = 0; k < 4; k++)
        if (lens[k] != begun[k])        /* given inside the block: _format_flush's cuts */
            goto python;
    long given = (long)(PyByteArray_GET_SIZE(V) >> 4) - start, limit;
    if (given <= 0 || given < minimum || (per && given % per) || !dict_long(g_statemod, s_BATCH_LIMIT, &limit) ||
            start + given >= limit)
        goto python;
    int joined = 0;
    Py_ssize_t m = PyList_GET_SIZE(M), r = PyList_GET_SIZE(runs);
    if (per && r) {
        int new_matrices = 0;
        if (m) {
            PyObject *e = PyList_GET_ITEM(M, m - 1);
            long first;
            if (!PyTuple_CheckExact(e) || PyTuple_GET_SIZE(e) < 1 || !item_long(PyTuple_GET_ITEM(e, 0), &first))
                goto python;
            new_matrices = first == start;
        }
        PyObject *last = PyList_GET_ITEM(runs, r - 1);
        long lm, ls, lc;
        if (!PyList_CheckExact(last) || PyList_GET_SIZE(last) != 3 || !item_long(PyList_GET_ITEM(last, 0), &lm) ||
                !item_long(PyList_GET_ITEM(last, 1), &ls) || !item_long(PyList_GET_ITEM(last, 2), &lc))
            goto python;
        if (!new_matrices && lm == mode && ls + lc == start) {
            PyObject *c = PyLong_FromLong(lc + given);
            if (!c || PyList_SetItem(last, 2, c) < 0)
                return NULL;
            joined = 1;
        }
    }
    if (!joined) {
        PyObject *count = PyLong_FromLong(given), *run = count ? PyList_New(3) : NULL;
        if (run) {
            PyList_SET_ITEM(run, 0, Py_NewRef(mode_obj));
            PyList_SET_ITEM(run, 1, Py_NewRef(start_obj));
            PyList_SET_ITEM(run, 2, count);
        } else
            Py_XDECREF(count);
        int e = run ? PyList_Append(runs, untracked(run)) : -1;
        Py_XDECREF(run);
        if (e < 0)
            return NULL;
    }
    PyObject *prev = untracked(PyTuple_Pack(2, from_obj, mode_obj));
    if (!prev || PyDict_SetItem(g_rdict, s_prev, prev) < 0) {
        Py_XDECREF(prev);
        return NULL;
    }
    Py_DECREF(prev);
    if (PyDict_SetItem(g_rdict, s_at_end, at_begin) < 0 || PyDict_SetItem(g_rdict, s_mode, Py_None) < 0 ||
            set_long(g_rdict, s_n, start + given) < 0 || PyDict_SetItem(g_sdict, s_unchecked, Py_False) < 0)
        return NULL;
    g_hits++;
    Py_RETURN_NONE;
python:
    return python_form(self, args, nargs, kwnames);
}

/* GL.py's glColor3f: (first vertex, r, g, b, 1.0) onto the colour list unless the last
   entry holds those values (a batch._Fresh value is unequal to all). */
static PyObject *e_color3(ENTRY_ARGS)
{
    PyObject *C = g_colors, *V = g_vertices;
    long most;
    if (!C || !V || !g_fresh || kwnames || nargs != 3 || !dict_long(g_gl, s_STREAM_MAX, &most)) {
        PyErr_Clear();
        return FALLBACK();
    }
    PyObject *last = last_entry(C);
    if (!last || PyTuple_GET_SIZE(last) != 5)
        return FALLBACK();
    int same = 1;
    for (int i = 0; i < 4; i++) {
        PyObject *a = i < 3 ? args[i] : one_f, *c = PyTuple_GET_ITEM(last, i + 1);
        if (!PyFloat_CheckExact(a))
            return FALLBACK();
        if (Py_TYPE(c) == (PyTypeObject *)g_fresh)
            same = 0;
        else if (!PyFloat_CheckExact(c))
            return FALLBACK();
        else if (same && PyFloat_AS_DOUBLE(c) != PyFloat_AS_DOUBLE(a))
            same = 0;
    }
    if (same)
        Py_RETURN_NONE;
    if (PyList_GET_SIZE(C) + 1 > most)      /* the Python form compacts */
        return FALLBACK();
    PyObject *first = PyLong_FromSsize_t(PyByteArray_GET_SIZE(V) >> 4);
    PyObject *e = first ? untracked(PyTuple_Pack(5, first, args[0], args[1], args[2], one_f)) : NULL;
    Py_XDECREF(first);
    int r = e ? PyList_Append(C, e) : -1;
    Py_XDECREF(e);
    if (r < 0)
        return NULL;
    Py_RETURN_NONE;
}

/* stream.mergeable's kept answer: 1 where the batch goes on across a matrix change, 0 where
   the Python form decides (it computes the answer, or draws the batch first). */
static int batch_goes_on(long *mode)
{
    long mm;
    if (!g_stream || !g_options || !dict_long(g_sdict, s_matrix_mode, &mm) ||
            (mm != GL_MODELVIEW && mm != GL_PROJECTION_MODE))
        return 0;
    *mode = mm;
    PyObject *kept = PyDict_GetItemWithError(g_sdict, s_merge_kept);
    PyObject *version = PyDict_GetItemWithError(g_sdict, s_version);
    PyObject *renderer = PyDict_GetItemWithError(g_sdict, s_renderer);
    PyObject *enabled = PyDict_GetItemWithError(g_stream, s_ENABLED);
    PyObject *batching = PyDict_GetItemWithError(g_options, s_batching);
    if (!kept || !PyTuple_CheckExact(kept) || PyTuple_GET_SIZE(kept) != 5 || !version || !renderer || !enabled ||
            !batching || PyTuple_GET_ITEM(kept, 4) != Py_True)
        return 0;
    PyObject *none = renderer == Py_None ? Py_True : Py_False;
    PyObject *now[4] = {version, enabled, batching, none};
    for (int i = 0; i < 4; i++)
        if (PyObject_RichCompareBool(PyTuple_GET_ITEM(kept, i), now[i], Py_EQ) != 1) {
            PyErr_Clear();
            return 0;
        }
    return 1;
}

/* (n, projection, modelview): top, that of the current stack (of matrix mode mm), and
   the other stack's top now; or NULL. */
static PyObject *mark_entry(PyObject *n, long mm, PyObject *top)
{
    PyObject *stacks = PyDict_GetItemWithError(g_sdict, s_stacks);
    PyObject *stack = stacks && PyDict_CheckExact(stacks) ?
        PyDict_GetItemWithError(stacks, mm == GL_MODELVIEW ? k_projection : k_modelview) : NULL;
    PyObject *items = stack ? stack_items(stack) : NULL;
    PyObject *other = items && PyList_GET_SIZE(items) >= 1 ?
        PyList_GET_ITEM(items, PyList_GET_SIZE(items) - 1) : NULL;
    PyObject *e = other ? untracked(mm == GL_MODELVIEW ? PyTuple_Pack(3, n, other, top)
                                                        : PyTuple_Pack(3, n, top, other)) : NULL;
    Py_XDECREF(items);
    return e;
}

/* stream.set_top (t borrowed; NULL: stream.pop) where batch_goes_on: the first entry of M
   where it has none, the change, then stream._mark. Returns 1 done, 0 for the Python form
   (nothing changed), -1 on an error. */
static int batch_change(Cur *c, PyObject *t)
{
    long n, mm;
    PyObject *M = dict_list(g_rdict, s_M), *first = NULL, *n_obj = PyDict_GetItemWithError(g_rdict, s_n);
    if (!M || !n_obj || !item_long(n_obj, &n) || !batch_goes_on(&mm))
        goto python;
    Py_ssize_t m = PyList_GET_SIZE(M);
    long at = -1;
    if (m) {
        PyObject *e = PyList_GET_ITEM(M, m - 1);
        if (!PyTuple_CheckExact(e) || PyTuple_GET_SIZE(e) != 3 || !item_long(PyTuple_GET_ITEM(e, 0), &at))
            goto python;
    } else {
        PyObject *zero = PyLong_FromLong(0);
        first = zero ? mark_entry(zero, mm, c->top) : NULL;
        Py_XDECREF(zero);
        if (!first)
            goto python;
    }
    if (first) {
        int e = PyList_Append(M, first);
        Py_DECREF(first);
        if (e < 0)
            return -1;
        at = 0;
        m = 1;
    }
    if (t) {
        Py_INCREF(t);
        if (PyList_SetItem(c->items, c->n - 1, t) < 0)
            return -1;
    } else if (PyList_SetSlice(c->items, c->n - 1, c->n, NULL) < 0)
        return -1;
    PyObject *entry = mark_entry(n_obj, mm, PyList_GET_ITEM(c->items, PyList_GET_SIZE(c->items) - 1));
    if (!entry)
        return -1;
    if (at == n)
        return PyList_SetItem(M, m - 1, entry) < 0 ? -1 : 1;
    int e = PyList_Append(M, entry);
    Py_DECREF(entry);
    return e < 0 ? -1 : 1;
python:
    PyErr_Clear();
    return 0;
}

/* Module function: what the entry points above need from the Python side. */
static PyObject *m_recorder(PyObject *mod, PyObject *args)
{
    PyObject *fresh, *stream, *options, *gl, *statemod;
    if (!PyArg_ParseTuple(args, "OO!O!O!O!:recorder", &fresh, &PyDict_Type, &stream, &PyDict_Type, &options,
                          &PyDict_Type, &gl, &PyDict_Type, &statemod))
        return NULL;
    if (!PyType_Check(fresh)) {
        PyErr_SetString(PyExc_TypeError, "recorder: batch._Fresh, a type");
        return NULL;
    }
    Py_INCREF(fresh);
    Py_INCREF(stream);
    Py_INCREF(options);
    Py_INCREF(gl);
    Py_INCREF(statemod);
    Py_XSETREF(g_fresh, fresh);
    Py_XSETREF(g_stream, stream);
    Py_XSETREF(g_options, options);
    Py_XSETREF(g_gl, gl);
    Py_XSETREF(g_statemod, statemod);
    Py_RETURN_NONE;
}

static int recorder_names(void)
{
    const char *names[] = {"n", "start", "M", "fmt", "fmt_from", "big", "at_end", "at_begin", "wide", "compacted",
                           "N", "T", "E", "V", "breaks", "prev", "dropping", "unchecked", "matrix_mode",
                           "merge_kept", "version", "renderer", "ENABLED", "batching", "_STREAM_MAX",
                           "BATCH_LIMIT"};
    PyObject **slots[] = {&s_n, &s_start, &s_M, &s_fmt, &s_fmt_from, &s_big, &s_at_end, &s_at_begin, &s_wide,
                          &s_compacted, &s_N, &s_T, &s_E, &s_V, &s_breaks, &s_prev, &s_dropping, &s_unchecked,
                          &s_matrix_mode, &s_merge_kept, &s_version, &s_renderer, &s_ENABLED, &s_batching,
                          &s_STREAM_MAX, &s_BATCH_LIMIT};
    for (int i = 0; i < (int)(sizeof names / sizeof names[0]); i++)
        if (!(*slots[i] = PyUnicode_InternFromString(names[i])))
            return -1;
    return (k_modelview = PyLong_FromLong(GL_MODELVIEW)) && (k_projection = PyLong_FromLong(GL_PROJECTION_MODE))
        ? 0 : -1;
}

/* ==== end of the small-batch section ==================================================== */

/* instancing.box_inside_py(fastmat.mul(p, m), box) for box a tuple of 8: 1, 0, or -1
   with an error set (an item no number). */
#define BOX_MARGIN 1e-5
#define BOX_TINY 1e-30
#define BOX_HUGE 1e37

static int box_inside(const float *x, const float *y, PyObject *bo)
{
    float r[16];
    double t[16], lo[4], hi[4], reach[4];
    mul(x, y, r);
    for (int i = 0; i < 16; i++) {
        t[i] = r[i];
        if (!(fabs(t[i]) < BOX_HUGE))
            return 0;
    }
    for (int i = 0; i < 8; i++) {
        double v = PyFloat_AsDouble(PyTuple_GET_ITEM(bo, i));
        if (v == -1.0 && PyErr_Occurred())
            return -1;
        if (!(fabs(v) < BOX_HUGE))
            return 0;
        (i < 4 ? lo : hi)[i & 3] = v;
    }
    for (int j = 0; j < 4; j++) {
        double a = fabs(lo[j]), b = fabs(hi[j]);
        reach[j] = b > a ? b : a;
    }
    for (int row = 0; row < 12; row += 4)
        for (int k = 0; k < 2; k++) {
            double sign = k ? -1.0 : 1.0, least = 0.0, size = 0.0;
            for (int j = 0; j < 4; j++) {
                double w = t[12 + j], c = t[row + j], f = w - sign * c, a = f * lo[j], b = f * hi[j];
                least += a < b ? a : b;
                size += (fabs(w) + fabs(c)) * reach[j];
            }
            if (!(size < BOX_HUGE && least > BOX_MARGIN * size + BOX_TINY))
                return 0;
        }
    return 1;
}

/* ---- held mesh draws (instancing.py) ------------------------------------------------ */

/* The fields of the last Held asked about, kept with a strong reference to it: a Held's
   key, clip and lists are set once, in its __init__ (instancing.py); its limit changes. */
static struct { PyObject *obj, *key, *ps, *ms, *cs; int clip; } hc;

static int held_fields(PyObject *held)
{
    if (hc.obj == held)
        return 1;
    PyObject *key = PyObject_GetAttr(held, s_key), *clip = PyObject_GetAttr(held, s_clip);
    PyObject *ps = PyObject_GetAttr(held, s_ps), *ms = PyObject_GetAttr(held, s_ms);
    PyObject *cs = PyObject_GetAttr(held, s_cs);
    int ok = key && ps && ms && cs && PyList_CheckExact(ps) && PyList_CheckExact(ms) && PyList_CheckExact(cs) &&
        (clip == Py_True || clip == Py_False);
    if (ok) {
        Py_INCREF(held);
        Py_XSETREF(hc.obj, held);
        Py_XSETREF(hc.key, key);
        Py_XSETREF(hc.ps, ps);
        Py_XSETREF(hc.ms, ms);
        Py_XSETREF(hc.cs, cs);
        key = ps = ms = cs = NULL;
        hc.clip = clip == Py_True;
    }
    Py_XDECREF(key);
    Py_XDECREF(ps);
    Py_XDECREF(ms);
    Py_XDECREF(cs);
    Py_XDECREF(clip);
    PyErr_Clear();
    return ok;
}

/* Where a mesh draw may join the held group (hc then describes it): nothing recorded, no
   glBitmap cached, a group held. Sets *stacks and *colors (borrowed). */
static int may_hold(PyObject **stacks, PyObject **colors)
{
    if (!g_state)
        return 0;
    PyObject *mode = PyDict_GetItemWithError(g_rdict, s_mode);
    PyObject *runs = PyDict_GetItemWithError(g_rdict, s_runs);
    PyObject *problem = PyDict_GetItemWithError(g_rdict, s_problem);
    PyObject *C = PyDict_GetItemWithError(g_rdict, s_C);
    PyObject *raster = PyDict_GetItemWithError(g_sdict, s_raster);
    PyObject *held = PyDict_GetItemWithError(g_sdict, s_held);
    PyObject *st = PyDict_GetItemWithError(g_sdict, s_stacks);
    if (mode != Py_None || !runs || !PyList_CheckExact(runs) || PyList_GET_SIZE(runs) || problem != Py_None ||
            !C || !PyList_CheckExact(C) || !PyList_GET_SIZE(C) || !raster || !held || held == Py_None || !st) {
        PyErr_Clear();
        return 0;
    }
    PyObject *cache = PyObject_GetAttr(raster, s_cache);
    Py_XDECREF(cache);
    if (cache != Py_None || !held_fields(held)) {
        PyErr_Clear();
        return 0;
    }
    *stacks = st;
    *colors = C;
    return 1;
}

/* instancing.Held.add below the group's limit (past it the Python form draws the part),
   for a group without the clip test or (inside) a draw that passed it: 1 joined, 0 for
   the Python form, -1 on an error. */
static int hold_add(PyObject *stacks, PyObject *colors, int inside)
{
    PyObject *limit = PyObject_GetAttr(hc.obj, s_limit);
    long lim = limit && PyLong_CheckExact(limit) ? PyLong_AsLong(limit) : -1;
    Py_XDECREF(limit);
    if ((hc.clip && !inside) || PyList_GET_SIZE(hc.ms) >= lim) {
        PyErr_Clear();
        return 0;
    }
    PyObject *p = stack_top_of(stacks, GL_PROJECTION_MODE), *m = stack_top_of(stacks, GL_MODELVIEW);
    if (!p || !m) {
        PyErr_Clear();
        return 0;
    }
    if (PyList_Append(hc.ps, p) < 0 || PyList_Append(hc.ms, m) < 0 ||
            PyList_Append(hc.cs, PyList_GET_ITEM(colors, PyList_GET_SIZE(colors) - 1)) < 0)
        return -1;
    return 1;
}

/* State.draw_mesh's first case in one call: the mesh `key` joins the held group where
   nothing but the matrices and colour changed since. True where it joined; False: the
   Python form draws it. */
static PyObject *m_hold(PyObject *mod, PyObject *key)
{
    PyObject *stacks, *colors;
    if (!may_hold(&stacks, &colors))
        Py_RETURN_FALSE;
    int same = hc.key == key ? 1 : PyObject_RichCompareBool(hc.key, key, Py_EQ);
    int r = same == 1 ? hold_add(stacks, colors, 0) : 0;
    if (r < 0)
        return NULL;
    PyErr_Clear();
    return PyBool_FromLong(r);
}

/* GLUT's solids of numeric parameters (GLUT.py's _draw_shape): the held group takes the
   draw where its key is (name, the parameters as floats). */
static const char *SHAPE_NAMES[] = {"glutSolidCube", "glutWireCube", "glutSolidSphere", "glutWireSphere",
                                    "glutSolidCone", "glutWireCone", "glutSolidTorus", "glutWireTorus",
                                    "glutSolidCylinder", "glutWireCylinder"};
static const int SHAPE_ARGS[] = {1, 1, 3, 3, 4, 4, 4, 4, 4, 4};
static PyObject *shape_names[10];

static PyObject *shape(ENTRY_ARGS, int i)
{
    int n = SHAPE_ARGS[i];
    double v[4];
    PyObject *stacks, *colors;
    if (kwnames || nargs != n || !numbers(args, n, v) || !may_hold(&stacks, &colors))
        return FALLBACK();
    PyObject *key = hc.key, *name;
    if (!PyTuple_CheckExact(key) || PyTuple_GET_SIZE(key) != n + 1)
        return FALLBACK();
    name = PyTuple_GET_ITEM(key, 0);
    if (name != shape_names[i] && !(PyUnicode_CheckExact(name) && PyUnicode_Compare(name, shape_names[i]) == 0))
        return FALLBACK();
    for (int j = 0; j < n; j++) {
        PyObject *k = PyTuple_GET_ITEM(key, j + 1);
        if (!PyFloat_CheckExact(k) || PyFloat_AS_DOUBLE(k) != v[j])
            return FALLBACK();
    }
    int r = hold_add(stacks, colors, 0);
    if (r < 0)
        return NULL;
    if (!r)
        return FALLBACK();
    g_hits++;
    Py_RETURN_NONE;
}

#define SHAPE(i, fname) static PyObject *e_##fname(ENTRY_ARGS) { return shape(self, args, nargs, kwnames, i); }
SHAPE(0, glutSolidCube) SHAPE(1, glutWireCube) SHAPE(2, glutSolidSphere) SHAPE(3, glutWireSphere)
SHAPE(4, glutSolidCone) SHAPE(5, glutWireCone) SHAPE(6, glutSolidTorus) SHAPE(7, glutWireTorus)
SHAPE(8, glutSolidCylinder) SHAPE(9, glutWireCylinder)

/* GLU's quadrics (GLU.py's _draw_quadric): the held group takes the draw where its key is
   the one _draw_quadric makes, the mesh is inside the clip volume where the group tests
   that, and the normal and texcoord libGLU leaves current (the key's GLU._left_current
   entry) are current already. Anything else calls the Python form. */
static const char *QUADRIC_NAMES[] = {"gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk"};
static const int QUADRIC_ARGS[] = {3, 5, 4, 6};
static PyObject *quadric_names[4];
static PyObject *g_left_current;        /* GLU._left_current (quadrics()) */
static PyObject *g_glu_none, *g_glu_flat;
static PyObject *s_draw_style, *s_normals, *s_orientation, *s_texture, *s_geo, *s_bounds, *s_N_list, *s_T_list;

/* 1 where the n floats of items (borrowed) are exactly those of v (all plain floats). */
static int floats_are(PyObject *const *items, Py_ssize_t n, const double *v)
{
    for (Py_ssize_t j = 0; j < n; j++) {
        double d;
        if (!PyFloat_CheckExact(items[j]))
            return 0;
        d = PyFloat_AS_DOUBLE(items[j]);
        if (memcmp(&d, &v[j], sizeof d) != 0)
            return 0;
    }
    return 1;
}

/* 1 where libGLU leaves no value (None), or one whose bits (bytes of doubles) are cur's. */
static int current_already(PyObject *value, PyObject *bits, const double *cur, size_t size)
{
    if (value == Py_None)
        return 1;
    return PyBytes_CheckExact(bits) && (size_t)PyBytes_GET_SIZE(bits) == size &&
        memcmp(PyBytes_AS_STRING(bits), cur, size) == 0;
}

/* The key item equal (==) to the quadric's attribute. */
static int attr_is(PyObject *quad, PyObject *name, PyObject *item)
{
    PyObject *a = PyObject_GetAttr(quad, name);
    int r = a ? PyObject_RichCompareBool(a, item, Py_EQ) : -1;
    Py_XDECREF(a);
    return r == 1;
}

static PyObject *quadric(ENTRY_ARGS, int i)
{
    int n = QUADRIC_ARGS[i];
    double v[6];
    PyObject *stacks, *colors;
    if (kwnames || nargs != n + 1 || !g_left_current || !numbers(args + 1, n, v) || !may_hold(&stacks, &colors))
        return FALLBACK();
    PyObject *key = hc.key, *quad = args[0];
    if (!PyTuple_CheckExact(key) || PyTuple_GET_SIZE(key) != 8)
        return FALLBACK();
    PyObject *const *k = PySequence_Fast_ITEMS(key);
    if (k[0] != quadric_names[i] && !(PyUnicode_CheckExact(k[0]) && PyUnicode_Compare(k[0], quadric_names[i]) == 0))
        return FALLBACK();
    PyErr_Clear();
    if (!attr_is(quad, s_draw_style, k[1]) || !attr_is(quad, s_normals, k[2]) ||
            !attr_is(quad, s_orientation, k[3]) || !attr_is(quad, s_texture, k[4]) ||
            !PyTuple_CheckExact(k[5]) || PyTuple_GET_SIZE(k[5]) != n)
        goto python;
    if (!floats_are(PySequence_Fast_ITEMS(k[5]), n, v))      /* float(param) as the key holds it */
        goto python;
    /* the current normal (rec.N's last entry) and texcoords (rec.T's last four) */
    PyObject *N = PyDict_GetItemWithError(g_rdict, s_N_list), *T = PyDict_GetItemWithError(g_rdict, s_T_list);
    if (!N || !PyList_CheckExact(N) || !PyList_GET_SIZE(N) || !T || !PyList_CheckExact(T) || PyList_GET_SIZE(T) < 4)
        goto python;
    PyObject *ne = PyList_GET_ITEM(N, PyList_GET_SIZE(N) - 1);
    if (!PyTuple_CheckExact(ne) || PyTuple_GET_SIZE(ne) != 4)
        goto python;
    double normal[3], tex[4];
    for (int j = 0; j < 3; j++) {
        PyObject *c = PyTuple_GET_ITEM(ne, j + 1);
        if (!PyFloat_CheckExact(c))
            goto python;
        normal[j] = PyFloat_AS_DOUBLE(c);
    }
    for (int j = 0; j < 4; j++) {
        PyObject *c = PyList_GET_ITEM(T, PyList_GET_SIZE(T) - 4 + j);
        if (!PyFloat_CheckExact(c))
            goto python;
        tex[j] = PyFloat_AS_DOUBLE(c);
    }
    /* the key's normal: the current one without normals (or a GLU_FLAT sphere's), else None */
    int none = PyObject_RichCompareBool(k[2], g_glu_none, Py_EQ) == 1;
    int inherit = i == 0 && PyObject_RichCompareBool(k[2], g_glu_flat, Py_EQ) == 1;
    PyErr_Clear();
    if (none || inherit) {
        if (!PyTuple_CheckExact(k[6]) || PyTuple_GET_SIZE(k[6]) != 3 ||
                !floats_are(PySequence_Fast_ITEMS(k[6]), 3, normal))
            goto python;
    } else if (k[6] != Py_None) {
        goto python;
    }
    /* the key's texcoords: the current ones for a quadric without texture, else None */
    if (k[4] == Py_False) {
        if (!PyTuple_CheckExact(k[7]) || PyTuple_GET_SIZE(k[7]) != 4 ||
                !floats_are(PySequence_Fast_ITEMS(k[7]), 4, tex))
            goto python;
    } else if (k[4] != Py_True || k[7] != Py_None) {
        goto python;
    }
    /* what libGLU leaves current (last), current already: nothing to set */
    PyObject *last = PyDict_GetItemWithError(g_left_current, key);
    if (!last || !PyTuple_CheckExact(last) || PyTuple_GET_SIZE(last) != 4 ||
            !current_already(PyTuple_GET_ITEM(last, 0), PyTuple_GET_ITEM(last, 2), normal, sizeof normal) ||
            !current_already(PyTuple_GET_ITEM(last, 1), PyTuple_GET_ITEM(last, 3), tex, sizeof tex))
        goto python;
    /* the clip test (instancing.inside) */
    int inside = 0;
    if (hc.clip) {
        PyObject *geo = PyObject_GetAttr(hc.obj, s_geo);
        PyObject *box = geo ? PyObject_GetAttr(geo, s_bounds) : NULL;
        Py_XDECREF(geo);
        PyObject *p = stack_top_of(stacks, GL_PROJECTION_MODE), *m = stack_top_of(stacks, GL_MODELVIEW);
        float pf[16], mf[16];
        int ok = box && PyTuple_CheckExact(box) && PyTuple_GET_SIZE(box) == 8 && p && m && matrix_of(p, pf) &&
            matrix_of(m, mf);
        inside = ok ? box_inside(pf, mf, box) : 0;
        Py_XDECREF(box);
        if (inside != 1)
            goto python;
    }
    int r = hold_add(stacks, colors, inside);
    if (r < 0)
        return NULL;
    if (!r)
        goto python;
    g_hits++;
    Py_RETURN_NONE;
python:
    PyErr_Clear();
    return FALLBACK();
}

#define QUADRIC(i, fname) static PyObject *e_##fname(ENTRY_ARGS) { return quadric(self, args, nargs, kwnames, i); }
QUADRIC(0, gluSphere) QUADRIC(1, gluCylinder) QUADRIC(2, gluDisk) QUADRIC(3, gluPartialDisk)

static PyObject *m_quadrics(PyObject *mod, PyObject *args)
{
    PyObject *left, *none, *flat;
    if (!PyArg_ParseTuple(args, "O!OO:quadrics", &PyDict_Type, &left, &none, &flat))
        return NULL;
    Py_INCREF(left);
    Py_XSETREF(g_left_current, left);
    Py_INCREF(none);
    Py_XSETREF(g_glu_none, none);
    Py_INCREF(flat);
    Py_XSETREF(g_glu_flat, flat);
    Py_RETURN_NONE;
}

#define E(name, fn, sig) {name, (PyCFunction)(void (*)(void))fn, METH_FASTCALL | METH_KEYWORDS, \
                          name sig "\n--\n\n" name " (compiled; falls back to the Python form)"}
#define VERTEX(n, sig) E("glVertex" #n "d", e_vertex##n, sig), E("glVertex" #n "f", e_vertex##n, sig), \
                       E("glVertex" #n "i", e_vertex##n, sig), E("glVertex" #n "s", e_vertex##n, sig)

static PyMethodDef ENTRIES[] = {
    E("glTranslatef", e_translate, "(x, y, z)"), E("glTranslated", e_translate, "(x, y, z)"),
    E("glScalef", e_scale, "(x, y, z)"), E("glScaled", e_scale, "(x, y, z)"),
    E("glRotatef", e_rotate, "(angle, x, y, z)"), E("glRotated", e_rotate, "(angle, x, y, z)"),
    E("glLoadIdentity", e_load_identity, "()"),
    E("glLoadMatrixf", e_load_matrix, "(m)"), E("glMultMatrixf", e_mult_matrix, "(m)"),
    E("glPushMatrix", e_push_matrix, "()"), E("glPopMatrix", e_pop_matrix, "()"),
    E("gluLookAt", e_look_at, "(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ)"),
    E("gluPerspective", e_perspective, "(fovy, aspect, zNear, zFar)"),
    E("glLightfv", e_light_fv, "(light, pname, params)"), E("glMaterialf", e_material_f, "(face, pname, param)"),
    VERTEX(2, "(x, y)"), VERTEX(3, "(x, y, z)"), VERTEX(4, "(x, y, z, w)"),
    E("glTexCoord2f", e_texcoord2, "(s, t)"), E("glTexCoord2d", e_texcoord2, "(s, t)"),
    E("glBegin", e_begin, "(mode)"), E("glEnd", e_end, "()"), E("glColor3f", e_color3, "(red, green, blue)"),
    E("glutSolidCube", e_glutSolidCube, "(size)"), E("glutWireCube", e_glutWireCube, "(size)"),
    E("glutSolidSphere", e_glutSolidSphere, "(radius, slices, stacks)"),
    E("glutWireSphere", e_glutWireSphere, "(radius, slices, stacks)"),
    E("glutSolidCone", e_glutSolidCone, "(base, height, slices, stacks)"),
    E("glutWireCone", e_glutWireCone, "(base, height, slices, stacks)"),
    E("glutSolidTorus", e_glutSolidTorus, "(innerRadius, outerRadius, sides, rings)"),
    E("glutWireTorus", e_glutWireTorus, "(innerRadius, outerRadius, sides, rings)"),
    E("gluSphere", e_gluSphere, "(quad, radius, slices, stacks)"),
    E("gluCylinder", e_gluCylinder, "(quad, base, top, height, slices, stacks)"),
    E("gluDisk", e_gluDisk, "(quad, inner, outer, slices, loops)"),
    E("gluPartialDisk", e_gluPartialDisk, "(quad, inner, outer, slices, loops, start, sweep)"),
    E("glutSolidCylinder", e_glutSolidCylinder, "(radius, height, slices, stacks)"),
    E("glutWireCylinder", e_glutWireCylinder, "(radius, height, slices, stacks)"),
    {NULL, NULL, 0, NULL}
};

/* ---- module functions ----------------------------------------------------------------- */

static PyObject *m_entry(PyObject *mod, PyObject *args)
{
    const char *name;
    PyObject *fallback;
    if (!PyArg_ParseTuple(args, "sO:entry", &name, &fallback))
        return NULL;
    for (PyMethodDef *d = ENTRIES; d->ml_name; d++)
        if (strcmp(d->ml_name, name) == 0) {
            PyObject *modname = PyModule_GetNameObject(mod);
            PyObject *fn = modname ? PyCFunction_NewEx(d, fallback, modname) : NULL;
            Py_XDECREF(modname);
            return fn;
        }
    PyErr_Format(PyExc_KeyError, "no compiled entry point %s", name);
    return NULL;
}

static PyObject *m_names(PyObject *mod, PyObject *unused)
{
    PyObject *out = PyList_New(0);
    for (PyMethodDef *d = ENTRIES; out && d->ml_name; d++) {
        PyObject *s = PyUnicode_FromString(d->ml_name);
        if (!s || PyList_Append(out, s) < 0) {
            Py_XDECREF(s);
            Py_CLEAR(out);
            break;
        }
        Py_DECREF(s);
    }
    return out;
}

static PyObject *m_hits(PyObject *mod, PyObject *unused)
{
    return PyLong_FromUnsignedLongLong(g_hits);
}

static PyObject *m_bound(PyObject *mod, PyObject *unused)
{
    PyObject *s = g_state ? g_state : Py_None;
    Py_INCREF(s);
    return s;
}

static PyObject *instance_dict(PyObject *o)
{
    PyObject *d = PyObject_GetAttrString(o, "__dict__");
    if (d && !PyDict_CheckExact(d)) {
        Py_DECREF(d);
        PyErr_SetString(PyExc_TypeError, "bind: an object without a plain __dict__");
        return NULL;
    }
    return d;
}

static PyObject *m_bind(PyObject *mod, PyObject *args)
{
    PyObject *state, *vertices, *identity, *texcoords = Py_None, *colors = Py_None, *sdict = NULL, *rdict = NULL;
    if (!PyArg_ParseTuple(args, "OOO|OO:bind", &state, &vertices, &identity, &texcoords, &colors))
        return NULL;
    if (state != Py_None) {
        PyObject *rec;
        if (!(sdict = instance_dict(state)))
            return NULL;
        if (!(rec = PyObject_GetAttr(state, s_rec))) {
            Py_DECREF(sdict);
            return NULL;
        }
        rdict = instance_dict(rec);
        Py_DECREF(rec);
        if (!rdict) {
            Py_DECREF(sdict);
            return NULL;
        }
        Py_INCREF(state);
    }
    Py_XSETREF(g_state, state == Py_None ? NULL : state);
    Py_XSETREF(g_sdict, sdict);
    Py_XSETREF(g_rdict, rdict);
    PyObject *V = PyByteArray_CheckExact(vertices) ? vertices : NULL;
    Py_XINCREF(V);
    Py_XSETREF(g_vertices, V);
    PyObject *T = V && PyList_CheckExact(texcoords) ? texcoords : NULL;
    Py_XINCREF(T);
    Py_XSETREF(g_texcoords, T);
    PyObject *C = V && PyList_CheckExact(colors) ? colors : NULL;
    Py_XINCREF(C);
    Py_XSETREF(g_colors, C);
    Py_INCREF(identity);
    Py_XSETREF(g_identity, identity);
    Py_RETURN_NONE;
}

/* The arithmetic on its own, for tests/test_accel.py (fastmat's names and arguments). */
static int matrix_arg(PyObject *o, float *m)
{
    if (!matrix_of(o, m)) {
        PyErr_SetString(PyExc_TypeError, "a matrix is a tuple of 16 floats");
        return 0;
    }
    return 1;
}

static PyObject *m_mul(PyObject *mod, PyObject *args)
{
    PyObject *a, *b;
    int general = 0;
    float x[16], y[16], r[16];
    if (!PyArg_ParseTuple(args, "OO|p:mul", &a, &b, &general) || !matrix_arg(a, x) || !matrix_arg(b, y))
        return NULL;
    (general ? mul4 : mul)(x, y, r);
    return tuple_of(r, NULL);
}

static PyObject *m_transform(PyObject *mod, PyObject *args)
{
    const char *what;
    PyObject *mo;
    double a = 0, x, y, z;
    float m[16], r[16];
    if (!PyArg_ParseTuple(args, "sOddd|d:transform", &what, &mo, &x, &y, &z, &a) || !matrix_arg(mo, m))
        return NULL;
    if (what[0] == 't')
        translated(m, (float)x, (float)y, (float)z, r);
    else if (what[0] == 's')
        scaled(m, (float)x, (float)y, (float)z, r);
    else if (!rotated(m, (float)a, (float)x, (float)y, (float)z, r))
        memcpy(r, m, sizeof r);
    return tuple_of(r, NULL);
}

static PyObject *m_glu(PyObject *mod, PyObject *args)
{
    const char *what;
    double v[9] = {0};
    float m[16];
    if (!PyArg_ParseTuple(args, "sdddd|ddddd:glu", &what, &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6],
                          &v[7], &v[8]))
        return NULL;
    if (what[0] == 'l')
        look_at(v, m);
    else if (!perspective(v[0], v[1], v[2], v[3], m))
        Py_RETURN_NONE;
    return tuple_of(m, NULL);
}

/* instancing.box_inside_py(fastmat.mul(p, m), box), operation for operation in double:
   whether the box (x, y, z, w lows, then highs) is inside the clip volume under p m. */
static PyObject *m_box_inside(PyObject *mod, PyObject *args)
{
    PyObject *po, *mo, *bo;
    float x[16], y[16];
    if (!PyArg_ParseTuple(args, "OOO:box_inside", &po, &mo, &bo) || !matrix_arg(po, x) || !matrix_arg(mo, y))
        return NULL;
    if (!PyTuple_CheckExact(bo) || PyTuple_GET_SIZE(bo) != 8) {
        PyErr_SetString(PyExc_TypeError, "a box is a tuple of 8 floats");
        return NULL;
    }
    int r = box_inside(x, y, bo);
    return r < 0 ? NULL : PyBool_FromLong(r);
}

/* A colour entry's value as native struct.pack('f') stores it (a float or small int;
   beyond float32's range infinite), or 0 where the Python form must take it. */
static int color_value(PyObject *o, float *out)
{
    double v;
    if (PyFloat_Check(o))
        v = PyFloat_AS_DOUBLE(o);
    else if (!number(o, &v))
        return 0;
    *out = (float)v;
    return 1;
}

/* The rows of instancing.normal_matrices for one affine modelview, and its rescale factor. */
static void normal_rows(const float *mf, float *rows, float *scale)
{
    double a = mf[0], b = mf[1], c = mf[2], d = mf[4], e = mf[5], f = mf[6], g = mf[8], h = mf[9], i = mf[10];
    double A = e * i - f * h, B = f * g - d * i, C = d * h - e * g;
    double det = a * A + b * B + c * C, r = 1.0 / det;
    double inv[9] = {A * r, (c * h - b * i) * r, (b * f - c * e) * r, B * r, (a * i - c * g) * r,
                     (c * d - a * f) * r, C * r, (b * g - a * h) * r, (a * e - b * d) * r};
    int bad = !(fabs(det) >= 1e-25) || !isfinite(det);
    for (int k = 0; k < 9; k++)
        bad |= !isfinite(inv[k]);
    if (bad)
        for (int k = 0; k < 9; k++)
            inv[k] = k % 4 == 0 ? 1.0 : 0.0;
    static const int order[9] = {0, 3, 6, 1, 4, 7, 2, 5, 8};
    for (int k = 0; k < 9; k++) {
        float v = (float)inv[order[k]];
        rows[k] = v > FLT_MAX ? FLT_MAX : v < -FLT_MAX ? -FLT_MAX : v;
    }
    double sq[3];
    for (int k = 0; k < 3; k++) {
        double v = (float)inv[6 + k];
        sq[k] = (float)(v * v);
    }
    float sum = (float)((double)(float)(sq[0] + sq[1]) + sq[2]);
    double root = (float)sqrt((double)sum);
    float sc = (float)(1.0 / root);
    *scale = (double)sum >= 1e-12 && isfinite(sc) ? sc : 1.0f;
}

/* instancing.instance_data_py's data as bytes (46 float32 per draw), or None where the
   Python form must make it (a projective modelview, a value of another type). */
static PyObject *m_instance_data(PyObject *mod, PyObject *args)
{
    PyObject *ps, *ms, *cs;
    if (!PyArg_ParseTuple(args, "O!O!O!:instance_data", &PyList_Type, &ps, &PyList_Type, &ms, &PyList_Type, &cs))
        return NULL;
    Py_ssize_t k = PyList_GET_SIZE(ms);
    if (PyList_GET_SIZE(ps) != k || PyList_GET_SIZE(cs) != k)
        Py_RETURN_NONE;
    PyObject *out = PyBytes_FromStringAndSize(NULL, k * 46 * (Py_ssize_t)sizeof(float));
    if (!out)
        return NULL;
    float *o = (float *)PyBytes_AS_STRING(out);
    for (Py_ssize_t n = 0; n < k; n++, o += 46) {
        float p[16], m[16], t[16];
        PyObject *c = PyList_GET_ITEM(cs, n);
        if (!matrix_of(PyList_GET_ITEM(ps, n), p) || !matrix_of(PyList_GET_ITEM(ms, n), m) || !affine(m) ||
                !PyTuple_Check(c) || PyTuple_GET_SIZE(c) != 5)
            goto python;
        for (int j = 0; j < 4; j++)
            if (!color_value(PyTuple_GET_ITEM(c, j + 1), &o[16 + j]))
                goto python;
        mul(p, m, t);
        for (int row = 0; row < 4; row++)
            for (int col = 0; col < 4; col++) {
                o[4 * col + row] = t[4 * row + col];
                o[30 + 4 * col + row] = m[4 * row + col];
            }
        float rows[9];
        normal_rows(m, rows, &o[23]);
        memcpy(&o[20], rows, 3 * sizeof(float));
        memcpy(&o[24], rows + 3, 6 * sizeof(float));
    }
    return out;
python:
    Py_DECREF(out);
    Py_RETURN_NONE;
}

static int append_to(PyObject *o, PyObject *name, PyObject *v)
{
    PyObject *list = PyObject_GetAttr(o, name);
    int e = list && PyList_CheckExact(list) ? PyList_Append(list, v) : -1;
    Py_XDECREF(list);
    return e;
}


static PyMethodDef METHODS[] = {
    {"entry", m_entry, METH_VARARGS, "entry(name, fallback): the compiled entry point, calling fallback "
                                     "(its Python form) where it cannot take the fast path"},
    {"names", m_names, METH_NOARGS, "names(): the entry points compiled here"},
    {"hits", m_hits, METH_NOARGS, "hits(): how many calls took a fast path (glVertex not counted)"},
    {"bound", m_bound, METH_NOARGS, "bound(): the State the fast paths change, or None"},
    {"bind", m_bind, METH_VARARGS, "bind(state or None, vertex bytearray or None, identity[, texcoord list, "
                                   "colour list]): what the entry points work on (None: every call takes the "
                                   "Python form)"},
    {"mul", m_mul, METH_VARARGS, "mul(a, b, general=False): fastmat.mul (general: mul4)"},
    {"transform", m_transform, METH_VARARGS, "transform(kind, m, x, y, z[, angle]): 'translate', 'scale', "
                                             "'rotate' as fastmat's"},
    {"box_inside", m_box_inside, METH_VARARGS, "box_inside(p, m, box): instancing.box_inside_py(fastmat.mul(p, m), "
                                               "box)"},
    {"instance_data", m_instance_data, METH_VARARGS, "instance_data(ps, ms, cs): instancing.instance_data_py's "
                                                     "bytes, or None where the Python form must make them"},
    {"quadrics", m_quadrics, METH_VARARGS, "quadrics(GLU._left_current, GLU_NONE, GLU_FLAT): what the GLU "
                                           "quadric entry points read"},
    {"hold", m_hold, METH_O, "hold(key): State.draw_mesh's held case (instancing.Held.add) in C; False where "
                             "the Python form must draw"},
    {"recorder", m_recorder, METH_VARARGS, "recorder(batch._Fresh, and the dicts of stream, options.current, GL and "
                                           "state): what glBegin, glEnd and glColor3f read"},
    {"glu", m_glu, METH_VARARGS, "glu('look_at', 9 values) or glu('perspective', 4): fastmat's matrices"},
    {NULL, NULL, 0, NULL}
};

static struct PyModuleDef MODULE = {PyModuleDef_HEAD_INIT, "_accel", "fixedgl's compiled accelerator", -1,
                                    METHODS, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__accel(void)
{
    const char *names[] = {"rec", "mode", "runs", "error", "stack", "items", "depth", "_set_top", "stacks",
                           "light", "position", "mat", "_change", "problem", "C", "raster", "held", "cache",
                           "key", "clip", "ps", "ms", "cs", "limit"};
    PyObject **slots[] = {&s_rec, &s_mode, &s_runs, &s_error, &s_stack, &s_items, &s_depth, &s_set_top,
                          &s_stacks, &s_light, &s_position, &s_mat, &s_change, &s_problem, &s_C, &s_raster,
                          &s_held, &s_cache, &s_key, &s_clip, &s_ps, &s_ms, &s_cs, &s_limit};
    for (int i = 0; i < (int)(sizeof names / sizeof names[0]); i++)
        if (!(*slots[i] = PyUnicode_InternFromString(names[i])))
            return NULL;
    if (recorder_names() < 0)
        return NULL;
    if (!(zero_f = PyFloat_FromDouble(0.0)) || !(one_f = PyFloat_FromDouble(1.0)))
        return NULL;
    for (int i = 0; i < (int)(sizeof SHAPE_NAMES / sizeof SHAPE_NAMES[0]); i++)
        if (!(shape_names[i] = PyUnicode_InternFromString(SHAPE_NAMES[i])))
            return NULL;
    for (int i = 0; i < 4; i++)
        if (!(quadric_names[i] = PyUnicode_InternFromString(QUADRIC_NAMES[i])))
            return NULL;
    const char *qnames[] = {"draw_style", "normals", "orientation", "texture", "geo", "bounds", "N", "T"};
    PyObject **qslots[] = {&s_draw_style, &s_normals, &s_orientation, &s_texture, &s_geo, &s_bounds, &s_N_list,
                           &s_T_list};
    for (int i = 0; i < 8; i++)
        if (!(*qslots[i] = PyUnicode_InternFromString(qnames[i])))
            return NULL;
    return PyModule_Create(&MODULE);
}
