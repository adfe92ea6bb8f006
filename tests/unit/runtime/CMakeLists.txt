# Unit tests of the runtime, one subdirectory per area.
add_subdirectory(select)
add_subdirectory(generate)
