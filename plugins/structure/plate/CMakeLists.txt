# The plate's finite elements, a static library of their own so that the verification tests
# (Leissa's plate, the Euler-Bernoulli strip) reach them without the plugin's loader.
find_package(spectra 1.0 REQUIRED CONFIG)
add_library(gustwb_plate_fe STATIC dkt_element.cpp planform.cpp plate_modes.cpp)
set_target_properties(gustwb_plate_fe PROPERTIES POSITION_INDEPENDENT_CODE ON
                                                 CXX_VISIBILITY_PRESET hidden)
target_include_directories(gustwb_plate_fe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gustwb_plate_fe PUBLIC gustwb::core Spectra::Spectra)

gustwb_add_plugin(structure plate SOURCES plate.cpp ../shared/surface_spline.cpp
                  LIBRARIES gustwb_plate_fe)
target_include_directories(gustwb_structure_plate PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
