# vboxc: a compiler for VBOX DEM scripts. Targets: vboxc_frontend, vboxc_ir, vboxc_codegen,
# vboxrt (the runtime library generated programs link), and the tools in tools/.
cmake_minimum_required(VERSION 3.25)
project(vboxc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Debian 12 packages only (scripts/setup.sh installs them; docs/dependencies.md says why).
find_package(LLVM 19.1 REQUIRED CONFIG HINTS /usr/lib/llvm-19/lib/cmake/llvm)
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_package(ZLIB REQUIRED)

# Tools from LLVM 19 used by the build (bitcode of the runtime kernels) and the tests.
set(VBOXC_CLANG "${LLVM_TOOLS_BINARY_DIR}/clang++" CACHE FILEPATH "clang 19, for kernel bitcode")
set(VBOXC_FILECHECK "${LLVM_TOOLS_BINARY_DIR}/FileCheck" CACHE FILEPATH "FileCheck")
set(VBOXC_LIT "/usr/lib/llvm-19/build/utils/lit/lit.py" CACHE FILEPATH "lit.py")

option(VBOXC_FUZZ "Build the libFuzzer targets (needs clang-19)" ON)

enable_testing()

add_subdirectory(runtime)
add_subdirectory(frontend)
add_subdirectory(ir)
add_subdirectory(codegen)
add_subdirectory(tools)
add_subdirectory(tests)
add_subdirectory(bench)
