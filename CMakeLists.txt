# hexgap: robustness-first hex-dominant meshing. AGPL-3.0-or-later (see LICENSE).
cmake_minimum_required(VERSION 3.20)
project(hexgap VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent objects throughout: the static libraries also go into
# the Python module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HEXGAP_TESTS "Build the GoogleTest suite" ON)
option(HEXGAP_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(HEXGAP_PYTHON "Build the Python module (pybind11, for Debian's python3)" ON)

if(HEXGAP_FUZZ)
  # Everything instrumented for libFuzzer's coverage and checked by ASan + UBSan.
  add_compile_options(-fsanitize=address,undefined -fsanitize=fuzzer-no-link -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# ---- dependencies (all Debian 12 packages, see scripts/install-deps.sh) ----
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)   # after CGAL: its module would hide Eigen3::Eigen
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY tet REQUIRED)
add_library(hexgap_tetgen INTERFACE)
target_include_directories(hexgap_tetgen SYSTEM INTERFACE ${TETGEN_INCLUDE_DIR})
target_link_libraries(hexgap_tetgen INTERFACE ${TETGEN_LIBRARY})
target_compile_definitions(hexgap_tetgen INTERFACE TETLIBRARY)

# Warnings for our own targets only.
add_library(hexgap_warnings INTERFACE)
target_compile_options(hexgap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)

add_subdirectory(kernel)
add_subdirectory(robust)
add_subdirectory(tools/io)
add_subdirectory(algorithms)
add_subdirectory(tools)
if(HEXGAP_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install.cmake)

if(HEXGAP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
