# Shaders are validated by glslang at build time (see below, added with the render module).
