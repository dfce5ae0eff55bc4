# Facet: STL and VRML viewer on a CPU reimplementation of the OpenGL 1.x fixed pipeline.
cmake_minimum_required(VERSION 3.25)
project(facet VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FACET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FACET_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(FACET_MESA "Build the Mesa (OSMesa) reference tests and benchmarks" ON)
option(FACET_BENCH "Build the Google Benchmark binaries" ON)
# The build targets the machine it runs on: results do not depend on it (no FMA contraction, no
# approximate reciprocals), only speed does. Set FACET_ARCH=x86-64 for a portable binary.
set(FACET_ARCH "native" CACHE STRING "Value for -march")

# Warnings are errors; floating point is IEEE without contraction so every build gives the
# same pixels (docs/ARCHITECTURE.md, "Floating point").
add_library(facet_options INTERFACE)
target_compile_options(facet_options INTERFACE
  -Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor -Wcast-align
  -ffp-contract=off -fno-fast-math -march=${FACET_ARCH}
  # 8-lane vectors cross no library boundary, so the ABI note about them is noise.
  -Wno-psabi)
if(FACET_SANITIZE)
  target_compile_options(facet_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_link_options(facet_options INTERFACE -fsanitize=address,undefined)
endif()
if(FACET_FUZZ)
  # Coverage instrumentation and sanitizers for every library; the fuzz targets add the
  # libFuzzer runtime themselves (tests/fuzz).
  target_compile_options(facet_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-omit-frame-pointer)
  target_link_options(facet_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GIF 5 REQUIRED) # giflib (libgif-dev): --turntable's animated GIFs
find_package(PkgConfig REQUIRED)

# Header-only dependencies from Debian packages (see README "Dependencies").
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_path(FASTFLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
# Dear ImGui (libimgui-dev, a static library with its platform back ends): the window's menus,
# drawn by Facet's rasteriser (frontends/viewer/ui_draw.h).
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY NAMES libimgui.a imgui REQUIRED)

add_subdirectory(raster)
add_subdirectory(formats)
add_subdirectory(frontends)

enable_testing()
add_subdirectory(tests)
if(FACET_BENCH AND NOT FACET_SANITIZE AND NOT FACET_FUZZ)
  add_subdirectory(bench)
endif()
