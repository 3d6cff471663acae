"""Resolving a multisampled framebuffer as Mesa resolves its multisampled windows.

Mesa (llvmpipe) reads a multisampled window back, and shows it, as its sample 0 (the
standard 4x pattern's (0.375, 0.125) from the top-left corner of the pixel), not the
average of the samples: the colour is drawn into a multisample texture, and resolving
copies sample 0 of each pixel with a full-screen triangle. Depth and stencil resolve
by a blit (GL_NEAREST), as Mesa's glReadPixels of them.
"""
VERTEX = """#version 330
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
"""
FRAGMENT = """#version 330
uniform sampler2DMS colour;
out vec4 frag;
void main() {
    frag = texelFetch(colour, ivec2(gl_FragCoord.xy), 0);
}
"""


class SampleZero:
    """The resolve pass of one moderngl context."""

    def __init__(self, mgl):
        self.program = mgl.program(vertex_shader=VERTEX, fragment_shader=FRAGMENT)
        self.vao = mgl.vertex_array(self.program, [])

    def resolve(self, gl, texture, target, width, height):
        """Copy sample 0 of `texture` into the framebuffer `target` (the caller's raster
        state is set again afterwards: Context.rebind)."""
        for cap in ("GL_SCISSOR_TEST", "GL_DEPTH_TEST", "GL_BLEND", "GL_CULL_FACE", "GL_STENCIL_TEST",
                    "GL_COLOR_LOGIC_OP", "GL_MULTISAMPLE"):
            gl.Disable(_GL[cap])
        for i in range(8):
            gl.Disable(_GL["GL_CLIP_PLANE0"] + i)
        gl.ColorMask(1, 1, 1, 1)
        target.use()
        gl.Viewport(0, 0, width, height)
        texture.use(0)
        self.program["colour"] = 0
        self.vao.render(vertices=3)


from .enums import GL as _GL  # noqa: E402
