"""bandlimit: a compiler that antialiases procedural GLSL shaders by band-limiting them."""

__version__ = "0.1.0"
