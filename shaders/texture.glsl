// Texturing, spliced into ff.frag by programs.py when a texture unit is enabled.
// fixedgl/textures.py writes each unit's sampling and its GL_TEXTURE_ENV_MODE formula
// (GL 1.3 tables 3.22 and 3.23 for the unit's base format) after this header; the
// formula takes the incoming colour c and the swizzled texel t and writes c.
