"""The fixed-function GLSL sources (shipped as the package fixedgl.shaders)."""
