# Tests: GoogleTest units (tests/unit/<area>/) and the lit + FileCheck suite (tests/lit/),
# both run by ctest so that CI's closing line counts what ran.
include(GoogleTest)
add_subdirectory(unit)

# lit runs the tools in the build tree; the suite is one ctest test.
set(VBOXC_LIT_TOOLS_DIR "${CMAKE_BINARY_DIR}/bin")
configure_file(lit/lit.site.cfg.py.in "${CMAKE_CURRENT_BINARY_DIR}/lit/lit.site.cfg.py" @ONLY)
add_test(NAME lit
  COMMAND python3 "${VBOXC_LIT}" -sv "${CMAKE_CURRENT_BINARY_DIR}/lit")
# Further suites, one folder each (present ones only).
foreach(suite python stability fuzz determinism)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt")
    add_subdirectory(${suite})
  endif()
endforeach()
