// Per-fragment terms of the fixed-function program (fixedgl/fragment.py's key):
// user clip planes, the fog coordinate and factor, the alpha test. programs.py
// splices each section below at its marker line in ff.vert / ff.frag, only for a
// key that has the term (a scene without them compiles the same source as before).

//--- vert_declarations
#ifdef CLIP_PLANES
uniform vec4 u_clip[8];     // user clip planes in clip space (Mesa's _ClipUserPlane)
#endif
#ifdef FOG
out float v_fog;            // the fog coordinate (gl_FogFragCoord)
#ifdef FOG_COORD_SRC
uniform float u_fog_coord;  // the current glFogCoord
#else
uniform vec4 u_mv_rows[4];  // modelview rows: the eye position, as Mesa's DP4s
#endif
#endif
#ifdef SMOOTH
uniform vec4 u_viewport;    // as stored (y down): smooth.py's quads are built in that window space
in vec2 a_aa_off;           // the corner's window position (y down)
in vec4 a_aa;               // Mesa's coverage varying
out vec4 v_aa;
#endif
#ifdef LINE_STIPPLE_SEGMENTS
uniform vec4 u_viewport;    // as stored (y down)
in vec4 a_win;              // a stipple sub-line's vertex: window x, y (y down), NDC z, 1/w
#endif
#ifdef WINDOW_Z
uniform vec2 u_depth_range;
in float a_zwin;            // the vertex's window z, polygon offset applied (offset.py)
#endif
//--- vert_clip
    // gl_ClipDistance[i] = dot(plane_i, clip position), for each enabled plane
CLIP_DISTANCES
//--- vert_stipple_segments
    {
        vec2 st_half = 0.5 * u_viewport.zw;
        gl_Position = vec4((a_win.xy - (u_viewport.xy + st_half)) / vec2(st_half.x, -st_half.y), a_win.z, 1.0)
                      * (1.0 / a_win.w);
    }
//--- vert_window_z
    gl_Position.z = u_depth_range.y == u_depth_range.x ? 0.0
        : (a_zwin - (u_depth_range.x + u_depth_range.y) * 0.5) / ((u_depth_range.y - u_depth_range.x) * 0.5)
          * gl_Position.w;
//--- vert_smooth
    {   // the quad's corner, its window position (y down) made on the CPU as Mesa's stage makes it
        vec2 aa_half = 0.5 * u_viewport.zw;
        gl_Position.xy = (a_aa_off - (u_viewport.xy + aa_half)) / vec2(aa_half.x, -aa_half.y) * gl_Position.w;
        v_aa = a_aa;
    }
//--- vert_fog
#ifdef FOG_COORD_SRC
    v_fog = abs(u_fog_coord);
#elif FOG_DISTANCE == 1
    // radial: |eye position|
    vec3 fog_eye = vec3(dot(a_pos, u_mv_rows[0]), dot(a_pos, u_mv_rows[1]), dot(a_pos, u_mv_rows[2]));
    v_fog = sqrt(dot(fog_eye, fog_eye));
#elif FOG_DISTANCE == 2
    v_fog = dot(a_pos, u_mv_rows[2]);
#else
    v_fog = abs(dot(a_pos, u_mv_rows[2]));
#endif
//--- frag_declarations
#ifdef FOG
in float v_fog;
uniform vec4 u_fog;         // -1/(end-start), end/(end-start), density/ln 2, density/sqrt(ln 2)
uniform vec4 u_fog_color;
#endif
#ifdef SMOOTH
in vec4 v_aa;
#endif
#ifdef POLYGON_STIPPLE
uniform uint u_pstipple[32];    // rows from the window's bottom, leftmost pixel in bit 31
uniform int u_pstipple_h;       // the framebuffer's height when stored top row first, else 0
#endif
#ifdef ALPHA_FUNC
uniform float u_alpha_ref;  // times 255, rounded: compared with the 8-bit alpha
#endif
//--- frag_main
#ifdef POLYGON_STIPPLE
    {   // the pattern by window position, y from the window's bottom
        ivec2 ps = ivec2(gl_FragCoord.xy);
        int ps_y = u_pstipple_h > 0 ? u_pstipple_h - 1 - ps.y : ps.y;
        if (((u_pstipple[ps_y & 31] >> uint(31 - (ps.x & 31))) & 1u) == 0u) discard;
    }
#endif
#ifdef FOG
    // Mesa's fog lowering: the factor from the interpolated coordinate, saturated,
    // then lerp from the fog colour (rgb only)
#if FOG == 1
    float fog_f = clamp(v_fog * u_fog.x + u_fog.y, 0.0, 1.0);
#elif FOG == 2
    float fog_f = clamp(exp2(-(v_fog * u_fog.z)), 0.0, 1.0);
#else
    float fog_t = v_fog * u_fog.w;
    float fog_f = clamp(exp2(-(fog_t * fog_t)), 0.0, 1.0);
#endif
    c.rgb = mix(u_fog_color.rgb, c.rgb, fog_f);
#endif
#ifdef SMOOTH
#if SMOOTH == 1
    // Mesa's aaline lowering: the coverage across times the coverage along
    c.a = c.a * (clamp(v_aa.y - abs(v_aa.x), 0.0, 1.0) * min(clamp(v_aa.w - abs(v_aa.z), 0.0, 1.0), v_aa.w * 2.0 - 1.0));
#elif SMOOTH == 2
    // Mesa's aapoint lowering: the squared distance in the unit square
    float aa_d = v_aa.x * v_aa.x + v_aa.y * v_aa.y;
    if (v_aa.w < aa_d) discard;
    c.a = c.a * (v_aa.z >= aa_d ? (1.0 / (v_aa.w - v_aa.z)) * (v_aa.w - aa_d) : v_aa.w);
#endif
#endif
#ifdef ALPHA_FUNC
    if (!(ALPHA_FUNC)) discard;
#endif
