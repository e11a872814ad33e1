# One folder a plugin, grouped by kind. Each is built by gustwb_add_plugin() and found by the
# core at run time; the contract suite of its kind tests it without a test of its own.
add_subdirectory(flux/roe)
add_subdirectory(flux/hlle)
add_subdirectory(flux/hllew)
add_subdirectory(gust/one_minus_cosine)
add_subdirectory(gust/harmonic)
add_subdirectory(gust/sharp_edged)
add_subdirectory(structure/rigid_plunge)
add_subdirectory(structure/rigid_plunge_pitch)
add_subdirectory(structure/modal)
add_subdirectory(turbulence/laminar)
add_subdirectory(turbulence/baldwin_lomax)
add_subdirectory(structure/plate)
