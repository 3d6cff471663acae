"""Data files: the Newell teapot's patches."""
