// The binary contract between the core and a plugin library.
//
// Bump GUSTWB_PLUGIN_ABI on any change to this file or to an interface in this folder. The
// build tag (compiler, standard library ABI, language standard and a hash of this folder's
// headers) must match the core's exactly: C++ objects cross the boundary, so a plugin must be
// built by the same toolchain against the same headers.
//
// A plugin library ends with:
//
//   static void registerAll(gustwb::PluginRegistrar& r) {
//     r.add<OneMinusCosine>("one_minus_cosine", "Discrete 1-cos gust (Eq. 10)");
//   }
//   GUSTWB_PLUGIN("gustwb-gust-one_minus_cosine", "0.1.0", registerAll)
#pragma once

#include <cstdint>

#include "gustwb/build_tag.hpp"
#include "gustwb/export.hpp"
#include "gustwb/plugin.hpp"

#define GUSTWB_PLUGIN_ABI 8u

#define GUSTWB_STRINGIFY_(x) #x
#define GUSTWB_STRINGIFY(x) GUSTWB_STRINGIFY_(x)

// The compiler that compiles this header, from its own macros (not from the core's build
// configuration): a plugin built by clang against a GCC-built core says "Clang-14" and is refused.
#if defined(__clang__)
#define GUSTWB_BUILD_TAG_TOOLCHAIN "Clang-" GUSTWB_STRINGIFY(__clang_major__)
#elif defined(__GNUC__)
#define GUSTWB_BUILD_TAG_TOOLCHAIN "GNU-" GUSTWB_STRINGIFY(__GNUC__)
#else
#define GUSTWB_BUILD_TAG_TOOLCHAIN "unknown-compiler"
#endif

// Evaluated in the translation unit that builds the descriptor, so a plugin compiled with
// another compiler, standard library ABI or language standard carries a different tag.
#define GUSTWB_BUILD_TAG                                                          \
  GUSTWB_BUILD_TAG_TOOLCHAIN                                                      \
  "|cxx11abi=" GUSTWB_STRINGIFY(_GLIBCXX_USE_CXX11_ABI) "|std=" GUSTWB_STRINGIFY( \
      __cplusplus) "|api=" GUSTWB_BUILD_TAG_API_HASH

extern "C" {
// Plain data; fields are only ever appended (info_size tells how many the plugin knows).
struct GustwbPluginInfo {
  std::uint32_t abi;            // must equal the host's GUSTWB_PLUGIN_ABI (checked first)
  std::uint32_t info_size;      // sizeof(GustwbPluginInfo) as compiled into the plugin
  const char* build_tag;        // GUSTWB_BUILD_TAG, compared verbatim
  const char* library_name;     // "gustwb-gust-classic"
  const char* library_version;  // the plugin's own version, shown, never compared
  void (*register_all)(gustwb::PluginRegistrar&);
};
}

#define GUSTWB_PLUGIN_ENTRY_NAME "gustwb_plugin_info"

#define GUSTWB_PLUGIN(library_name, library_version, register_fn)                   \
  extern "C" GUSTWB_PLUGIN_EXPORT const GustwbPluginInfo* gustwb_plugin_info() {    \
    static const GustwbPluginInfo info{GUSTWB_PLUGIN_ABI, sizeof(GustwbPluginInfo), \
                                       GUSTWB_BUILD_TAG,  library_name,             \
                                       library_version,   register_fn};             \
    return &info;                                                                   \
  }
