# bench_check: times `vboxc --check` on a generated 100,000-line script (docs/diagnostics.md).
# A benchmark, run by hand: cmake --build build --target bench_check
add_custom_target(bench_check
  COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_100k.py" "$<TARGET_FILE:vboxc>" --lines 100000 --repeat 5
  COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_100k.py" "$<TARGET_FILE:vboxc>" --lines 100000 --repeat 3 --shape many-groups
  COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_100k.py" "$<TARGET_FILE:vboxc>" --lines 100000 --repeat 3 --shape late-materials
  DEPENDS vboxc
  USES_TERMINAL)
