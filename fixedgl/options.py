"""Options that trade speed for accuracy, or switch a speed-up off to measure it:
`fixedgl.hint(lighting="pixel")`, or FIXEDGL_LIGHTING=pixel in the environment.

The defaults are exact (Mesa's pixels). Modules read `options.current[name]`; a module
that caches what an option decides registers a function in `listeners`.
"""
import os

from .errors import Error

# name -> (default, allowed values, environment variable)
OPTIONS = {
    "lighting": ("vertex", ("vertex", "pixel"), "FIXEDGL_LIGHTING"),      # per-vertex (Mesa) or per-pixel
    "specialize": (True, (True, False), "FIXEDGL_SPECIALIZE"),            # programs generated per state key
    "batching": (True, (True, False), "FIXEDGL_BATCHING"),                # merge draws that share state
    "instancing": (True, (True, False), "FIXEDGL_INSTANCING"),            # repeated meshes as one draw
    "accel": (True, (True, False), "FIXEDGL_ACCEL"),                      # the compiled entry points (_accel.c)
    "frustum": (True, (True, False), "FIXEDGL_FRUSTUM"),                  # retained triangles off screen left out (cull.py)
}

current = {name: default for name, (default, _, _) in OPTIONS.items()}
listeners = []   # functions of no arguments, called after an option changes

_WORDS = {"1": True, "on": True, "true": True, "yes": True, "0": False, "off": False, "false": False, "no": False}


def _value(name, value, source):
    allowed = OPTIONS[name][1]
    if isinstance(value, str) and allowed[0] is True:
        value = _WORDS.get(value.strip().lower(), value)
    if value not in allowed or (allowed[0] is True and not isinstance(value, bool)):
        raise Error(f"{source}: {name} must be one of {', '.join(repr(a) for a in allowed)}, not {value!r}")
    return value


def hint(**options):
    """Set options by name; returns their previous values (so `hint(**old)` restores them)."""
    for name in options:
        if name not in OPTIONS:
            raise Error(f"fixedgl.hint: no option {name!r} (options: {', '.join(OPTIONS)})")
    new = {name: _value(name, value, "fixedgl.hint") for name, value in options.items()}
    old = {name: current[name] for name in new}
    current.update(new)
    if new != old:
        for listener in listeners:
            listener()
    return old


def from_environment(environ=os.environ):
    """Apply FIXEDGL_LIGHTING and the others, where set."""
    for name, (_, _, variable) in OPTIONS.items():
        if environ.get(variable, "") != "":
            current[name] = _value(name, environ[variable], variable)


from_environment()
