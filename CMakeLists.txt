cmake_minimum_required(VERSION 3.25)
project(gustwb VERSION 0.1.0 DESCRIPTION "Time-domain gust response workbench" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GUSTWB_WERROR "Treat compiler warnings as errors" OFF)
option(GUSTWB_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(GUSTWB_BUILD_TESTS "Build the tests and benchmarks" ON)

include(GNUInstallDirs)

# One layout for the build tree and the install tree, so that the core finds its plugins
# relative to its own location in both: bin/gustwb, lib/libgustwb_core.so, lib/gustwb/plugins/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(GUSTWB_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/gustwb/plugins)
set(GUSTWB_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/gustwb/plugins)

add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt and friends need not set errno (nothing reads it): without this GCC keeps a scalar
# fallback call in every square root and cannot vectorise the flux loops. Results unchanged.
add_compile_options(-fno-math-errno)
# Floating-point operations may be computed where a branch would not have needed them (nothing
# traps on them: no fenv, no signal handler): without this GCC keeps Harten's entropy fix, whose
# division it sinks into a branch, out of if-conversion, and the Roe batch loop stays scalar.
# Each operation is still IEEE's, in the same order: results are bitwise unchanged.
add_compile_options(-fno-trapping-math)
if(GUSTWB_WERROR)
  add_compile_options(-Werror)
endif()
if(GUSTWB_NATIVE)
  add_compile_options(-march=native)
  # GCC 12 warns inside its own AVX-512 intrinsics (_mm256_undefined_pd, GCC bug 105593) when
  # Eigen's AVX-512 kernels are inlined, as in the modal plugin's FullPivLU: a false positive
  # only an AVX-512 machine's native build sees. The portable build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Threads over a rank's blocks (core/parallel/block_threads.hpp): GCC's libgomp.
find_package(OpenMP REQUIRED COMPONENTS CXX)
# MPI over blocks (core/parallel/ranks.hpp; Debian's Open MPI, which VTK's targets name too).
find_package(MPI REQUIRED COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  IOXML IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  RenderingContext2D RenderingContextOpenGL2 ChartsCore ViewsContext2D
  InteractionStyle FiltersCore FiltersGeometry)

include(core/cmake/gustwb_add_plugin.cmake)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(render)

if(GUSTWB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
