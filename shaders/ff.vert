// Fixed-function vertex stage. The generator prepends #version and #defines
// from the state key, and puts the lighting code at the LIGHTING marker in main().
layout(location = 0) in vec4 a_pos;
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec3 a_normal;
layout(location = 3) in vec4 a_tex;

uniform mat4 u_mvp;
uniform vec4 u_color;       // the current colour, for meshes that carry none
#ifdef LEGACY_POINTS
uniform vec4 u_viewport;    // the viewport; points are drawn in it grown by POINT_MARGIN (a #define)
uniform float u_point_size; // rounded, at least 1
#endif

SHADE out vec4 v_front;
#ifdef TWO_SIDE
SHADE out vec4 v_back;
#endif
#ifdef SEPARATE_SPECULAR
SHADE out vec4 v_front2;
#ifdef TWO_SIDE
SHADE out vec4 v_back2;
#endif
#endif

//@DECLARATIONS
//@TEXTURE_DECLARATIONS
//@FRAGMENT_DECLARATIONS

void main() {
    // As Mesa's fixed-function program: columns of P*MV, summed from x to w.
    gl_Position = u_mvp[0] * a_pos.x + u_mvp[1] * a_pos.y + u_mvp[2] * a_pos.z + u_mvp[3] * a_pos.w;
//@FRAGMENT_CLIP
#ifdef LEGACY_POINTS
    // GL 1.x points: an odd-sized square centred on the pixel holding the
    // vertex, an even-sized one on the nearest pixel corner. The window position
    // is computed as Mesa's viewport transform does, then snapped to llvmpipe's
    // 1/256 subpixel grid (round to nearest even, as lrintf) before choosing.
    // The point is clipped by its vertex (here), not by the moved centre: that is
    // placed in the grown viewport the renderer draws points with.
    bool kept = all(lessThanEqual(abs(gl_Position.xy), vec2(gl_Position.w)));
    vec2 half_vp = 0.5 * u_viewport.zw;
    vec2 win = gl_Position.xy * (1.0 / gl_Position.w) * half_vp + (u_viewport.xy + half_vp);
    win = roundEven(win * 256.0) / 256.0;
    vec2 c = mod(u_point_size, 2.0) == 1.0 ? floor(win) + 0.5 : floor(win + 0.5);
    vec2 origin = u_viewport.xy - POINT_MARGIN, size = u_viewport.zw + 2.0 * POINT_MARGIN;
    gl_Position.xy = kept ? ((c - origin) / size * 2.0 - 1.0) * gl_Position.w : vec2(2.0 * abs(gl_Position.w) + 1.0);
#endif
//@TEXTURE
#ifdef UNIFORM_COLOR
    vec4 color = u_color;
#else
    vec4 color = a_color;
#endif
#ifdef LIGHTING
//@LIGHTING
#else
    v_front = mix(clamp(color, 0.0, 1.0), vec4(1.0), isnan(color));   // NaN clamps to 1, as in Mesa
#endif
//@FRAGMENT_FOG
}
