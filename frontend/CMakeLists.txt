# vboxc_frontend: SourceManager, Lexer, Parser, AST, Diagnostics, Checker (docs/language.md).
# The checker calls the runtime's own rules (time step, RANGE, the LOAD reader), so it links
# their object libraries; linking an object library adds its objects, not those it links.
# The source list is shared with the fuzz target, which compiles it again with clang-19.
set(VBOXC_FRONTEND_SOURCES
  SourceManager.cpp
  Diagnostic.cpp
  TextDiagnosticRenderer.cpp
  JsonDiagnosticRenderer.cpp
  Spelling.cpp
  Lexer.cpp
  Parser.cpp
  AstDump.cpp
  Checker.cpp
  CheckRange.cpp
  CheckTimeStep.cpp
)
list(TRANSFORM VBOXC_FRONTEND_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
set(VBOXC_FRONTEND_SOURCES "${VBOXC_FRONTEND_SOURCES}" CACHE INTERNAL "front-end sources")

add_library(vboxc_frontend STATIC ${VBOXC_FRONTEND_SOURCES})
target_include_directories(vboxc_frontend PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vboxc_frontend PUBLIC vboxrt_stability vboxrt_generate vboxrt_select vboxrt_io)
target_compile_options(vboxc_frontend PRIVATE -Wall -Wextra)
