# runtime: targets are added here by the work that fills this directory.
add_subdirectory(io)
add_subdirectory(draw)
add_subdirectory(progress)
