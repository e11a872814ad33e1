gustwb_add_plugin(structure modal SOURCES modal.cpp mode_file.cpp nastran_modes.cpp
                  ../shared/surface_spline.cpp)
target_include_directories(gustwb_structure_modal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
