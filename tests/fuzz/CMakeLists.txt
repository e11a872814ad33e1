# Fuzz targets (libFuzzer, clang from Debian) for the readers of outside input: the workflow
# loader's YAML layer, the Plot3D grid reader and its boundary file's, the mode-file reader, the Nastran one
# and the gust table's. A project of its own,
# built with clang, -fsanitize=fuzzer,address,undefined, from the readers' sources (they depend
# on nothing else of the core). .ci/fuzz builds it and runs each target for a bounded time on
# its seed corpus (corpus/<target>/: the shipped files and small generated ones).
#
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   build-fuzz/fuzz_plot3d -max_total_time=30 tests/fuzz/corpus/plot3d
cmake_minimum_required(VERSION 3.25)
project(gustwb_fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)

set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(sanitize -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
function(fuzz_target name)
  add_executable(${name} ${ARGN} ${root}/core/base/error.cpp)
  target_include_directories(${name} PRIVATE ${root}/core ${root}/core/include
                                             ${root}/plugins/structure/modal
                                             ${root}/plugins/gust/gust_file)
  target_compile_options(${name} PRIVATE -g -O1 ${sanitize})
  target_link_options(${name} PRIVATE ${sanitize})
  target_link_libraries(${name} PRIVATE Eigen3::Eigen fmt::fmt yaml-cpp)
endfunction()

fuzz_target(fuzz_yaml fuzz_yaml.cpp ${root}/core/io/yaml_tree.cpp)
fuzz_target(fuzz_plot3d fuzz_plot3d.cpp ${root}/core/io/plot3d.cpp)
fuzz_target(fuzz_mode_file fuzz_mode_file.cpp ${root}/plugins/structure/modal/mode_file.cpp)
fuzz_target(fuzz_nastran fuzz_nastran.cpp ${root}/plugins/structure/modal/nastran_modes.cpp)
fuzz_target(fuzz_plot3d_boundaries fuzz_plot3d_boundaries.cpp ${root}/core/io/plot3d_boundaries.cpp
            ${root}/core/mesh/face_patch.cpp)
fuzz_target(fuzz_gust_table fuzz_gust_table.cpp ${root}/plugins/gust/gust_file/gust_table.cpp)
