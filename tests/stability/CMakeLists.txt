# Stability suite helpers: stability_estimate prints the a-priori estimate for a scene given
# on the command line (used by lammps/bisect.py to compare with LAMMPS-measured limits).
add_executable(stability_estimate estimate_scene.cpp)
target_link_libraries(stability_estimate PRIVATE vboxrt_stability)

# The calibration claim, checked where LAMMPS is installed (scripts/setup.sh installs it):
# each stiff lattice and impact scene is stable at the guaranteed step and diverges at 1.5x
# the critical step (about 2 s of LAMMPS in all; docs/stability.md has the full bisection).
find_program(VBOXC_LMP lmp)
if(VBOXC_LMP)
  add_test(NAME stability_lammps_verify
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/lammps/bisect.py
      --estimator $<TARGET_FILE:stability_estimate>
      --inputs ${CMAKE_CURRENT_BINARY_DIR}/lammps --verify
      --scene linear_stiff --scene linear_stiff_fric --scene linear_mass_ratio
      --scene hertz_tiny --scene hertz_tiny_fric --scene hertz_overlap --scene hertz_impact_200)
endif()
