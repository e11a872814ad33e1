gustwb_add_plugin(gust cs25_discrete SOURCES cs25_discrete.cpp)
