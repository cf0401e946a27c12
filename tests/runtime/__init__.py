"""Runtime tests: real GL on Mesa llvmpipe (EGL, headless), real files, real windows (Xvfb)."""
