# Runtime unit tests, one subdirectory per runtime area.
add_subdirectory(stability)
