gustwb_add_plugin(gust gust_file SOURCES gust_file.cpp gust_table.cpp)
