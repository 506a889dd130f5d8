#pragma once
/// \file
/// Shaping rules as run-time plug-ins. A plug-in is a shared library built against an installed
/// moshape package; it defines one registration function and names it with
/// MOSHAPE_SHAPING_PLUGIN:
///
///   void register_my_rules(moshape::ShaperRegistry& registry) { registry.add({...}); }
///   MOSHAPE_SHAPING_PLUGIN(register_my_rules)
///
/// load_shaping_plugin() opens it, refuses it when it was built against an incompatible moshape
/// or with another C++ or Eigen binary interface, and adds its rules to a registry only when all
/// of them registered. A plug-in links the shared moshape libraries of the host (never a copy of
/// its own), so one registry, one allocator and one Eigen cross the boundary. A loaded plug-in
/// stays loaded for the process's life, because the shapers it creates run its code.

#include <cstddef>
#include <optional>
#include <string>

#include <moshape/core/version.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {

/// What a plug-in records about the build it came from; MOSHAPE_SHAPING_PLUGIN fills it in.
/// `size` comes first and is read first, so a plug-in with another layout of this struct (an
/// older or newer moshape) is refused before any other field is read. Every other field must
/// equal the host's value, or the plug-in is refused naming the field and both values.
struct ShapingPluginInfo {
  std::size_t size;     ///< sizeof(ShapingPluginInfo) in the plug-in
  int abi_version;      ///< MOSHAPE_ABI_VERSION
  int gxx_abi_version;  ///< __GXX_ABI_VERSION (the C++ ABI of the compiler)
  int cxx11_abi;        ///< _GLIBCXX_USE_CXX11_ABI (std::string's layout); -1 if not libstdc++
  int eigen_version;    ///< EIGEN_WORLD_VERSION * 10000 + EIGEN_MAJOR_VERSION * 100 + minor
  int eigen_max_align_bytes;    ///< EIGEN_MAX_ALIGN_BYTES (how Eigen allocates and frees matrices)
  const char* moshape_version;  ///< MOSHAPE_VERSION_STRING
  void (*register_rules)(ShaperRegistry&);  ///< the plug-in's registration function
};

/// The symbol every plug-in exports.
inline constexpr const char* shaping_plugin_entry = "moshape_shaping_plugin_info";

/// Loads the plug-in at `path` and adds its rules to `registry`: they are registered into a
/// scratch registry first and merged only when every registration succeeded and no name clashes
/// with a rule already in `registry`, so a failure leaves `registry` unchanged. A rule equal to
/// the one `registry` already holds (the same plug-in loaded again) is skipped, so loading a
/// plug-in twice is harmless. Throws Error naming the path when the file cannot be loaded, lacks
/// the entry point, was built with another binary interface (naming the field, the plug-in's
/// value and the host's) or its registration fails or clashes (naming the rule). Not safe to call
/// concurrently on one registry.
void load_shaping_plugin(const std::string& path, ShaperRegistry& registry);

namespace detail {
/// The first field of a plug-in's recorded build (`info`, read from the library at `path`) that
/// differs from this moshape's, worded as load_shaping_plugin() refuses it; nullopt when every
/// field matches. Only `size` is read before it is known to match. Shared by every loader.
std::optional<std::string> plugin_abi_mismatch(const std::string& path,
                                               const ShapingPluginInfo& info);
/// Whether `candidate` is `existing` registered again (the same plug-in loaded twice): the same
/// declaration and the same factory function.
bool same_shaping_rule(const ShapingRule& existing, const ShapingRule& candidate);
}  // namespace detail

}  // namespace moshape

#ifndef MOSHAPE_PLUGIN_BUILT_ABI
/// The ABI a plug-in records; tests override it to build a deliberately incompatible plug-in.
#define MOSHAPE_PLUGIN_BUILT_ABI MOSHAPE_ABI_VERSION
#endif

// The binary-interface values of the translation unit that expands it (the plug-in's, or the
// host library's in plugin.cpp): macros, not a function, so each side records its own build.
#if defined(_GLIBCXX_USE_CXX11_ABI)
/// _GLIBCXX_USE_CXX11_ABI of the translation unit, -1 without libstdc++.
#define MOSHAPE_PLUGIN_CXX11_ABI _GLIBCXX_USE_CXX11_ABI
#else
#define MOSHAPE_PLUGIN_CXX11_ABI (-1)
#endif
/// The ShapingPluginInfo of the translation unit that expands it, recording `abi`.
#define MOSHAPE_PLUGIN_INFO(abi, register_function)                                         \
  moshape::ShapingPluginInfo {                                                              \
    sizeof(moshape::ShapingPluginInfo), (abi), __GXX_ABI_VERSION, MOSHAPE_PLUGIN_CXX11_ABI, \
        EIGEN_WORLD_VERSION * 10000 + EIGEN_MAJOR_VERSION * 100 + EIGEN_MINOR_VERSION,      \
        EIGEN_MAX_ALIGN_BYTES, MOSHAPE_VERSION_STRING, (register_function)                  \
  }

/// Defines the plug-in's entry point for `register_function` (see the top of this file).
#define MOSHAPE_SHAPING_PLUGIN(register_function)                                     \
  extern "C" __attribute__((visibility("default"))) const moshape::ShapingPluginInfo* \
  moshape_shaping_plugin_info() {                                                     \
    static const moshape::ShapingPluginInfo info =                                    \
        MOSHAPE_PLUGIN_INFO(MOSHAPE_PLUGIN_BUILT_ABI, &register_function);            \
    return &info;                                                                     \
  }
