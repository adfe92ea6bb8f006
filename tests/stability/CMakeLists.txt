# Stability suite helpers: stability_estimate prints the a-priori estimate for a scene given
# on the command line (used by lammps/bisect.py to compare with LAMMPS-measured limits).
add_executable(stability_estimate estimate_scene.cpp)
target_link_libraries(stability_estimate PRIVATE vboxrt_stability)
