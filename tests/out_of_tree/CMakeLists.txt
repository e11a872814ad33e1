# A plugin project outside gustwb's tree, as a plugin author writes one: find the installed
# package, then gustwb_add_plugin. The test builds the README's worked example with it
# (plugins/gust/sharp_edged/, its folder used as it is, given as PLUGIN_SOURCE_DIR).
cmake_minimum_required(VERSION 3.25)
project(gustwb_out_of_tree_plugin LANGUAGES CXX)

find_package(gustwb 0.1 REQUIRED)

if(NOT IS_DIRECTORY "${PLUGIN_SOURCE_DIR}")
  message(FATAL_ERROR "PLUGIN_SOURCE_DIR: expected the folder of a plugin's sources, "
                      "found '${PLUGIN_SOURCE_DIR}'")
endif()
add_subdirectory(${PLUGIN_SOURCE_DIR} plugin)
