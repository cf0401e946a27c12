"""Jinja templates of the vertex and fragment shaders, and the shared GLSL helpers."""
