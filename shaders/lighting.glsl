// Per-vertex lighting, as Mesa's ffvertex_prog.c builds it (OpenGL 2.1, 2.14.1).
// fixedgl/programs.py assembles the sections below: "declarations" and
// "vertex_inputs" once, then "transform", "begin", one "light" per light in the
// key (with LI, LP, LS, LA defined for it), and "end". Per-pixel lighting (an
// option) runs "transform" then "pixel_out" per vertex, and "pixel_in", "begin",
// the lights and "end" per fragment. Every operation mirrors the ARB instruction Mesa emits, in
// the same order, so llvmpipe rounds the same way (MAD is a*b + c, RSQ takes
// |x|, LIT as prog_to_nir). Material and product sources are macros:
//   M_<term>_<side>  the material colour (uniform, vertex colour or per-vertex material)
//   P_<term>_<side>  the light i * material product (CPU-computed uniform or in-shader)
//   SCENE_VAR_<side> 1 when the scene colour must be computed per vertex

//--- declarations
uniform vec4 u_lm[12];      // 0,1 scene colour f/b; 2 model ambient; 3-6 front amb, dif, spe, emi; 7-10 back; 11 shininess f, b
uniform vec4 u_lt[104];     // 13 per light: position, spot (dir, cos), attenuation (k0, k1, k2, exponent),
                            // half vector, front products amb, dif, spe, back products, light amb, dif, spe
uniform vec3 u_nm[3];       // rows of the normal matrix (inverse transpose of the modelview)
uniform float u_nscale;     // GL_RESCALE_NORMAL factor
#ifdef EYE_POSITION
uniform vec4 u_mv[4];       // modelview columns
#endif
#define L(k) u_lt[LI * 13 + (k)]

// ARB LIT: (1, max(d.x, 0), d.x > 0 ? max(d.y, 0)^clamp(d.w, -128, 128) : 0).
vec3 lit(vec4 d) {
    float s = d.x <= 0.0 ? 0.0 : pow(max(d.y, 0.0), max(min(d.w, 128.0), -128.0));
    return vec3(1.0, max(d.x, 0.0), s);
}

// Mesa's lit for shininess 0 without attenuation: specular 1 wherever n.L > 0.
vec3 lit0(float d) {
    return vec3(max(0.0, d), max(0.0, d), 0.0 < d ? 1.0 : 0.0);
}

//--- vertex_inputs
#ifdef VERTEX_MATERIAL      // glMaterial between glBegin and glEnd
layout(location = 4) in vec4 a_m0;
layout(location = 5) in vec4 a_m1;
layout(location = 6) in vec4 a_m2;
layout(location = 7) in vec4 a_m3;
layout(location = 8) in vec4 a_m4;
layout(location = 9) in vec4 a_m5;
layout(location = 10) in vec4 a_m6;
layout(location = 11) in vec4 a_m7;
layout(location = 12) in vec4 a_m8;
#endif

//--- transform
#ifdef EYE_POSITION
    vec4 eye = u_mv[0] * a_pos.x + u_mv[1] * a_pos.y + u_mv[2] * a_pos.z + u_mv[3] * a_pos.w;
#endif
    vec3 n = vec3(dot(a_normal, u_nm[0]), dot(a_normal, u_nm[1]), dot(a_normal, u_nm[2]));
#if defined(NORMALIZE)
    n = n * inversesqrt(abs(dot(n, n)));
#elif defined(RESCALE)
    n = n * u_nscale;
#endif

//--- pixel_out
#ifdef EYE_POSITION
    v_eye = eye;
#endif
    v_n = n;
    v_nlen = length(n);

//--- pixel_in
    // the interpolated normal, at the interpolated length of the vertices' normals
    vec4 v_front, v_back, v_front2, v_back2;
#ifdef EYE_POSITION
    vec4 eye = v_eye;
#endif
    float n_len2 = dot(v_n, v_n);
    vec3 n = n_len2 > 0.0 ? v_n * (v_nlen * inversesqrt(n_len2)) : v_n;

//--- begin
#ifdef LOCAL_VIEWER
    vec3 eye_hat = eye.xyz * inversesqrt(abs(dot(eye.xyz, eye.xyz)));
#endif
#if SCENE_VAR_F
    vec3 cf = u_lm[2].xyz * M_AMB_F.xyz + M_EMI_F.xyz;
    float af = M_DIF_F.w;
#else
    vec3 cf = u_lm[0].xyz;
    float af = u_lm[0].w;
#endif
#ifdef SEPARATE_SPECULAR
    vec3 sf = vec3(0.0);
#define SPEC_F sf
#else
#define SPEC_F cf
#endif
#ifdef TWO_SIDE
#if SCENE_VAR_B
    vec3 cb = u_lm[2].xyz * M_AMB_B.xyz + M_EMI_B.xyz;
    float ab = M_DIF_B.w;
#else
    vec3 cb = u_lm[1].xyz;
    float ab = u_lm[1].w;
#endif
#ifdef SEPARATE_SPECULAR
    vec3 sb = vec3(0.0);
#define SPEC_B sb
#else
#define SPEC_B cb
#endif
#endif

//--- light
    {
#ifdef LIGHT_FLAGS
        // One program for all lights (specialize off): LP, LS and LA are 1, and the
        // light's kind (L(3).w: 1 positional, 2 spot, 4 attenuated) selects the
        // specialised code's values: exactly those, as att = 1 and lt.x = 1 change nothing.
        bool lpos = mod(L(3).w, 2.0) == 1.0, lspot = mod(L(3).w, 4.0) >= 2.0, latt = L(3).w >= 4.0;
#endif
#if LP
        vec3 VP = L(0).xyz - eye.xyz;
        float dist = inversesqrt(abs(dot(VP, VP)));
        VP = VP * dist;
#ifdef LIGHT_FLAGS
        VP = lpos ? VP : L(0).xyz;
#endif
#else
        vec3 VP = L(0).xyz;
#endif
#if LS || LA
        float att;
#endif
#if LS
        float spot = dot(-VP, L(1).xyz);
        att = (L(1).w < spot ? 1.0 : 0.0) * pow(abs(spot), L(2).w);
#ifdef LIGHT_FLAGS
        att = lspot ? att : 1.0;
#endif
#endif
#if LA
        float d = 1.0 / dist;
        float k = 1.0 / dot(L(2).xyz, vec3(dist * d, d, d * d));
#ifdef LIGHT_FLAGS
        k = latt ? k : 1.0;
#endif
#if LS
        att = k * att;
#else
        att = k;
#endif
#endif
        float nl = dot(n, VP);
#ifndef SHININESS_ZERO
#if defined(LOCAL_VIEWER)
        vec3 H = VP - eye_hat;
        H = H * inversesqrt(abs(dot(H, H)));
#elif LP
        vec3 H = VP + vec3(0.0, 0.0, 1.0);
        H = H * inversesqrt(abs(dot(H, H)));
#ifdef LIGHT_FLAGS
        H = lpos ? H : L(3).xyz;
#endif
#else
        vec3 H = L(3).xyz;
#endif
        float nh = dot(n, H);
#endif
#if LS || LA
#ifdef SHININESS_ZERO
        vec3 lt = lit(vec4(nl)) * att;
#ifdef LIGHT_FLAGS
        lt = lspot || latt ? lt : vec3(1.0, lit0(nl).yz);
#endif
#else
        vec3 lt = lit(vec4(nl, nh, 0.0, M_SHI_F)) * att;
#endif
        cf = lt.x * P_AMB_F + cf;
#else
#ifdef SHININESS_ZERO
        vec3 lt = lit0(nl);
#else
        vec3 lt = lit(vec4(nl, nh, 0.0, M_SHI_F));
#endif
        cf = P_AMB_F + cf;
#endif
        cf = lt.y * P_DIF_F + cf;
        SPEC_F = lt.z * P_SPE_F + SPEC_F;
#ifdef TWO_SIDE
        // The back face: -n, the back material.
#if LS || LA
#ifdef SHININESS_ZERO
        lt = lit(vec4(-nl)) * att;
#ifdef LIGHT_FLAGS
        lt = lspot || latt ? lt : vec3(1.0, lit0(-nl).yz);
#endif
#else
        lt = lit(vec4(-nl, -nh, 0.0, M_SHI_B)) * att;
#endif
        cb = lt.x * P_AMB_B + cb;
#else
#ifdef SHININESS_ZERO
        lt = lit0(-nl);
#else
        lt = lit(vec4(-nl, -nh, 0.0, M_SHI_B));
#endif
        cb = P_AMB_B + cb;
#endif
        cb = lt.y * P_DIF_B + cb;
        SPEC_B = lt.z * P_SPE_B + SPEC_B;
#endif
    }

//--- end
    v_front = clamp(vec4(cf, af), 0.0, 1.0);
#ifdef SEPARATE_SPECULAR
    v_front2 = clamp(vec4(sf, 1.0), 0.0, 1.0);
#endif
#ifdef TWO_SIDE
    v_back = clamp(vec4(cb, ab), 0.0, 1.0);
#ifdef SEPARATE_SPECULAR
    v_back2 = clamp(vec4(sb, 1.0), 0.0, 1.0);
#endif
#endif
