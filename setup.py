"""The optional compiled accelerator (fixedgl/_accel.c); everything else is in pyproject.toml.

Without a C compiler the build skips it (optional=True) and fixedgl runs its pure-Python
forms, which give the same results."""
import sys

from setuptools import Extension, setup

# float32 as Mesa's C: no fused multiply-add, no fast-math reassociation
FLAGS = [] if sys.platform == "win32" else ["-O2", "-ffp-contract=off", "-fno-fast-math"]

setup(ext_modules=[Extension("fixedgl._accel", ["fixedgl/_accel.c"], extra_compile_args=FLAGS, optional=True)])
