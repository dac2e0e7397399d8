cmake_minimum_required(VERSION 3.22)
project(sketchmimic VERSION 0.1.0 LANGUAGES C CXX)

option(SKETCHMIMIC_BUILD_EDITOR "Build the ImGui editor (needs GLFW, OpenGL, OSMesa)" ON)
option(SKETCHMIMIC_BUILD_TESTS "Build the tests" ON)
option(SKETCHMIMIC_BUILD_BENCH "Build the benchmarks (needs Google Benchmark, KDL)" ON)
option(SKETCHMIMIC_FUZZ "Build libFuzzer targets (clang; the readers get coverage instrumentation)" OFF)
set(SKETCHMIMIC_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread")
option(SKETCHMIMIC_PCH "Precompile the heavy library headers (Eigen, JSON, CLI11, GoogleTest) per target" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release keeps our own assert()s (cheap, and they guard invariants); Eigen's
# internal bounds checks are switched off for speed.
set(CMAKE_CXX_FLAGS_RELEASE "-O3")
add_compile_definitions($<$<CONFIG:Release>:EIGEN_NO_DEBUG>)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # pch_defines,time_macros: lets ccache cache translation units that use a
  # precompiled header (see SKETCHMIMIC_PCH).
  set(CMAKE_C_COMPILER_LAUNCHER /usr/bin/env CCACHE_SLOPPINESS=pch_defines,time_macros ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER /usr/bin/env CCACHE_SLOPPINESS=pch_defines,time_macros ${CCACHE_PROGRAM})
endif()

# Parsing Eigen, nlohmann/json and CLI11 is about a quarter of each translation
# unit's compile time; a per-target precompiled header pays it once.
set(SKETCHMIMIC_PCH_COMMON <algorithm> <cmath> <functional> <map> <memory> <optional> <string> <vector>
    <Eigen/Core> <Eigen/Geometry>)
function(sketchmimic_pch target)
  if(SKETCHMIMIC_PCH)
    target_precompile_headers(${target} PRIVATE ${SKETCHMIMIC_PCH_COMMON} ${ARGN})
  endif()
endfunction()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(SKETCHMIMIC_SANITIZE)
  add_compile_options(-fsanitize=${SKETCHMIMIC_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SKETCHMIMIC_SANITIZE})
endif()
if(SKETCHMIMIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SKETCHMIMIC_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
find_package(urdfdom REQUIRED)
find_package(console_bridge QUIET)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(mujoco REQUIRED)  # sim/: replay in a physics simulator
find_package(LAPACK REQUIRED)  # stage 1 and 2's banded solves
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 QUIET)
find_package(Threads REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)

# ---------------------------------------------------------------------------
# Core library: no UI dependency anywhere under src/.
file(GLOB_RECURSE SKETCHMIMIC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER SKETCHMIMIC_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
list(FILTER SKETCHMIMIC_CORE_SOURCES EXCLUDE REGEX "_plugin\\.cpp$")
add_library(sketchmimic_core STATIC ${SKETCHMIMIC_CORE_SOURCES})
target_include_directories(sketchmimic_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_include_directories(sketchmimic_core SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(sketchmimic_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE PkgConfig::TINYXML2 ${urdfdom_LIBRARIES} console_bridge ${QHULL_R_LIBRARY}
          nlohmann_json::nlohmann_json PkgConfig::STB yaml-cpp LAPACK::LAPACK ${CMAKE_DL_LIBS})
target_compile_options(sketchmimic_core PRIVATE -Wall -Wextra -Wno-unused-parameter -Werror=return-type)
target_compile_definitions(sketchmimic_core PUBLIC SKETCHMIMIC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
sketchmimic_pch(sketchmimic_core <nlohmann/json.hpp>)
if(SKETCHMIMIC_FUZZ)
  # Coverage feedback for libFuzzer where the readers are, and only there: on every
  # comparison of the whole core it slows the sanitizer test suite down tenfold.
  file(GLOB SKETCHMIMIC_READER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/io/*.cpp
       ${CMAKE_SOURCE_DIR}/src/sketch/*.cpp)
  list(FILTER SKETCHMIMIC_READER_SOURCES EXCLUDE REGEX "_plugin\\.cpp$")  # modules: no libFuzzer runtime to call
  set_source_files_properties(${SKETCHMIMIC_READER_SOURCES} PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link
                              SKIP_PRECOMPILE_HEADERS ON)
endif()

# Plug-in modules (src/core/plugin.hpp): assimp, FCL, Ipopt, libsndfile and MuJoCo are loaded on
# first use, from libsketchmimic_NAME.so beside the programs, so that a
# command that needs none of them does not load them. A module uses only the
# core's header-only types: the Release build links it with --no-undefined.
function(sketchmimic_plugin name source)
  add_library(sketchmimic_${name} MODULE ${source})
  set_target_properties(sketchmimic_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(sketchmimic_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(sketchmimic_${name} PRIVATE Eigen3::Eigen ${ARGN})
  target_compile_options(sketchmimic_${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  if(NOT SKETCHMIMIC_SANITIZE AND NOT SKETCHMIMIC_FUZZ)
    target_link_options(sketchmimic_${name} PRIVATE -Wl,--no-undefined)
  endif()
  add_dependencies(sketchmimic_core sketchmimic_${name})
endfunction()
sketchmimic_plugin(assimp src/io/assimp_plugin.cpp assimp::assimp)
sketchmimic_plugin(fcl src/collision/fcl_plugin.cpp fcl)
sketchmimic_plugin(ipopt src/optim/ipopt_plugin.cpp PkgConfig::IPOPT)
sketchmimic_plugin(sndfile src/io/sndfile_plugin.cpp PkgConfig::SNDFILE)
sketchmimic_plugin(mujoco src/sim/mujoco_plugin.cpp mujoco::mujoco)

# Headless command-line tool.
file(GLOB SKETCHMIMIC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(sketchmimic ${SKETCHMIMIC_CLI_SOURCES})
target_link_libraries(sketchmimic PRIVATE sketchmimic_core)
target_compile_options(sketchmimic PRIVATE -Wall -Wextra -Wno-unused-parameter)
sketchmimic_pch(sketchmimic <CLI/CLI.hpp>)

# The editor's state without GL or ImGui, ui/state/ (document, undo, the background solve
# and robot loading, the result's display samples, autosave): tested alone, also under
# ThreadSanitizer. ui/CMakeLists.txt builds the GL and ImGui frame around it.
file(GLOB SKETCHMIMIC_EDITOR_STATE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/ui/state/*.cpp)
add_library(sketchmimic_editor_state STATIC ${SKETCHMIMIC_EDITOR_STATE_SOURCES})
target_include_directories(sketchmimic_editor_state PUBLIC ${CMAKE_SOURCE_DIR}/ui)
target_link_libraries(sketchmimic_editor_state PUBLIC sketchmimic_core)
target_compile_options(sketchmimic_editor_state PRIVATE -Wall -Wextra -Wno-unused-parameter -Werror=return-type)

# The paper's experiments, as their own program (needs only the core).
add_subdirectory(bench/paper)

if(SKETCHMIMIC_BUILD_EDITOR)
  add_subdirectory(ui)
endif()

if(SKETCHMIMIC_BUILD_TESTS OR SKETCHMIMIC_BUILD_BENCH)
  add_subdirectory(bench/reference)
endif()

if(SKETCHMIMIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SKETCHMIMIC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
