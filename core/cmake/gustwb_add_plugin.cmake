# gustwb_add_plugin(KIND NAME SOURCES ... [LIBRARIES ...])
#
# Builds one plugin as a MODULE library libgustwb_<kind>_<name>.so with the flags every plugin
# needs (C++20 and the include folders from gustwb::core, hidden visibility, no undefined
# symbols), into the plugin folder, and installs it. The same function serves gustwb's own
# tree and a plugin built elsewhere against an installed gustwb (find_package(gustwb)):
#
#   build folder   GUSTWB_PLUGIN_OUTPUT_DIR, or <build>/gustwb/plugins outside gustwb's tree
#   install folder GUSTWB_PLUGIN_INSTALL_DIR, or <libdir>/gustwb/plugins under the prefix: the
#                  folder an installed gustwb searches when both share a prefix (otherwise add
#                  it to GUSTWB_PLUGIN_PATH)
#
# Beside the library it writes lib<target>.example, the path of the example.yaml next to the
# sources (the plugin's section of a workflow): the contract suite builds the plugin from it.
# Inside gustwb's tree it also records "<kind>/<name>" for the discovery test, which fails when
# a built plugin is not found by the loader.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(gustwb_add_plugin KIND NAME)
  cmake_parse_arguments(PLUGIN "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(allowed_kinds flux turbulence structure gust)
  if(NOT KIND IN_LIST allowed_kinds)
    message(FATAL_ERROR "gustwb_add_plugin: kind '${KIND}' is not one of: ${allowed_kinds}")
  endif()
  if(NOT PLUGIN_SOURCES)
    message(FATAL_ERROR "gustwb_add_plugin(${KIND} ${NAME}): no SOURCES given")
  endif()
  set(output_dir "${GUSTWB_PLUGIN_OUTPUT_DIR}")
  if(NOT output_dir)
    set(output_dir "${CMAKE_BINARY_DIR}/gustwb/plugins")
  endif()
  set(install_dir "${GUSTWB_PLUGIN_INSTALL_DIR}")
  if(NOT install_dir)
    set(install_dir "${CMAKE_INSTALL_LIBDIR}/gustwb/plugins")
  endif()

  set(target gustwb_${KIND}_${NAME})
  add_library(${target} MODULE ${PLUGIN_SOURCES})
  target_link_libraries(${target} PRIVATE gustwb::core ${PLUGIN_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME ${target}
    LIBRARY_OUTPUT_DIRECTORY ${output_dir}
    CXX_EXTENSIONS OFF
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    INSTALL_RPATH "$ORIGIN/../..")
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  install(TARGETS ${target} LIBRARY DESTINATION ${install_dir})

  set(example "${CMAKE_CURRENT_SOURCE_DIR}/example.yaml")
  if(EXISTS "${example}")
    file(CONFIGURE OUTPUT "${output_dir}/lib${target}.example" CONTENT "${example}\n")
  endif()
  set_property(GLOBAL APPEND PROPERTY GUSTWB_PLUGINS "${KIND}/${NAME}")
  set_property(GLOBAL APPEND PROPERTY GUSTWB_PLUGIN_TARGETS ${target})
endfunction()
