gustwb_add_plugin(gust von_karman SOURCES von_karman.cpp spectral_synthesis.cpp)
