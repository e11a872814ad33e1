gustwb_add_plugin(gust cs25_discrete SOURCES cs25_discrete.cpp)
target_include_directories(gustwb_gust_cs25_discrete PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
