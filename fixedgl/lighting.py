"""Lighting state: lights, materials, light model, colour material (placeholder: lighting off)."""


class Lighting:
    def __init__(self, state):
        self.state = state

    def key(self):
        """The part of the shader key that lighting decides (None: lighting off)."""
        return None

    def uniforms(self, prog):
        pass

    def color_material_changed(self):
        pass

    def get(self, pname):
        return None


def glsl(key):
    """(declarations, vertex-stage body, #defines) for a lighting key."""
    return "", "", []
