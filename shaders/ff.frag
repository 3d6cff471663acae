// Fixed-function fragment stage: picks the face's colour (computed here for
// per-pixel lighting, at the PIXEL_LIGHTING marker).
#ifndef PIXEL_LIGHTING
SHADE in vec4 v_front;
#ifdef TWO_SIDE
SHADE in vec4 v_back;
#endif
#ifdef SEPARATE_SPECULAR
SHADE in vec4 v_front2;
#ifdef TWO_SIDE
SHADE in vec4 v_back2;
#endif
#endif
#endif
uniform bool u_back;        // lines and points drawn for back-facing polygons

//@TEXTURE_DECLARATIONS
out vec4 frag;
//@FRAGMENT_DECLARATIONS
//@PIXEL_LIGHTING_DECLARATIONS

void main() {
//@PIXEL_LIGHTING
#ifdef TWO_SIDE
    bool back = u_back || !gl_FrontFacing;
    vec4 c = back ? v_back : v_front;
#else
    vec4 c = v_front;
#endif
//@TEXTURE
#ifdef SEPARATE_SPECULAR
#ifdef TWO_SIDE
    c.rgb += (back ? v_back2 : v_front2).rgb;
#else
    c.rgb += v_front2.rgb;
#endif
    c = clamp(c, 0.0, 1.0);
#endif
//@FRAGMENT_MAIN
    frag = c;
}
