"""The moderngl runtime: headless context, meshes, material binding, scenes."""
