# bench: targets are added here by the work that fills this directory.
add_subdirectory(compile)
add_subdirectory(check)
