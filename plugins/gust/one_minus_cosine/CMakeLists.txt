gustwb_add_plugin(gust one_minus_cosine SOURCES one_minus_cosine.cpp)
target_include_directories(gustwb_gust_one_minus_cosine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
