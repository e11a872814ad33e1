gustwb_add_plugin(gust indicial_step SOURCES indicial_step.cpp)
