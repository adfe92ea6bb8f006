# Unit tests, one subdirectory per area (frontend, runtime, ir, codegen, io).
add_subdirectory(runtime)
