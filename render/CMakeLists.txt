# libgustwb_render: VTK files of the flow fields, off-screen images and plots (PNG). It depends
# on the core only; the gustwb executable hands it the run's output (coupling/coupled_run.hpp).

add_library(gustwb_render SHARED
  headless_display.cpp
  png_output.cpp
  line_plot.cpp
  history_plots.cpp
  section_plots.cpp
  sweep_plots.cpp
  spectra_plots.cpp
  convergence_plots.cpp
  friction_plots.cpp
  field_snapshot.cpp
  field_series.cpp
  scene.cpp
  colour_maps.cpp
  field_images.cpp
  mode_images.cpp
  run_renderer.cpp)
add_library(gustwb::render ALIAS gustwb_render)
target_include_directories(gustwb_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gustwb_render PUBLIC gustwb::core_internal PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS gustwb_render MODULES ${VTK_LIBRARIES})
set_target_properties(gustwb_render PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  INSTALL_RPATH "$ORIGIN")
target_link_options(gustwb_render PRIVATE -Wl,--no-undefined)
install(TARGETS gustwb_render LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
