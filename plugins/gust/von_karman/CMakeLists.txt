gustwb_add_plugin(gust von_karman SOURCES von_karman.cpp spectral_synthesis.cpp)
target_include_directories(gustwb_gust_von_karman PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
