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

# The suite through the compiler (docs/stability.md §4): vboxc --check gives each script's
# STABILITY-EXPECT verdict and every scene that is not refused runs (vboxc --run) to its end,
# or, when warned, is stopped by the instability guard; no output holds NaN.
if(TARGET vboxc)
  add_test(NAME stability_suite_compiled
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/runners/run_compiled_suite.py
      --vboxc $<TARGET_FILE:vboxc> --work ${CMAKE_CURRENT_BINARY_DIR}/suite_runs)
  set_tests_properties(stability_suite_compiled PROPERTIES TIMEOUT 900)
  # vboxc --study dt --levels 2 on a tiny scene (docs/accuracy.md): the table holds real numbers.
  add_test(NAME study_dt_tiny
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/runners/check_study.py
      --vboxc $<TARGET_FILE:vboxc> --work ${CMAKE_CURRENT_BINARY_DIR}/study_tiny)
  set_tests_properties(study_dt_tiny PROPERTIES TIMEOUT 300)
  # No damping, no friction: the energy residual is integration error and shrinks with DT.
  add_test(NAME study_dt_residual_converges
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/runners/check_study.py --residual-converges
      --vboxc $<TARGET_FILE:vboxc> --work ${CMAKE_CURRENT_BINARY_DIR}/study_residual)
  set_tests_properties(study_dt_residual_converges PROPERTIES TIMEOUT 300)
endif()
