#pragma once
// Shaping rules as run-time plug-ins. A plug-in is a shared library built against an installed
// moshape package; it defines one registration function and names it with
// MOSHAPE_SHAPING_PLUGIN:
//
//   void register_my_rules(moshape::ShaperRegistry& registry) { registry.add({...}); }
//   MOSHAPE_SHAPING_PLUGIN(register_my_rules)
//
// load_shaping_plugin() opens it, refuses it when it was built against an incompatible moshape,
// and lets it add its rules to a registry. A loaded plug-in stays loaded for the process's life,
// because the shapers it creates run its code.

#include <string>

#include <moshape/core/version.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {

struct ShapingPluginInfo {
  int abi_version;              // MOSHAPE_ABI_VERSION the plug-in was compiled with
  const char* moshape_version;  // MOSHAPE_VERSION_STRING the plug-in was compiled with
  void (*register_rules)(ShaperRegistry&);
};

// The symbol every plug-in exports.
inline constexpr const char* shaping_plugin_entry = "moshape_shaping_plugin_info";

// Loads the plug-in at `path` and registers its rules. Throws Error naming the path when the
// file cannot be loaded, lacks the entry point, or was built against another ABI version.
void load_shaping_plugin(const std::string& path, ShaperRegistry& registry);

}  // namespace moshape

// The ABI a plug-in records; tests override it to build a deliberately incompatible plug-in.
#ifndef MOSHAPE_PLUGIN_BUILT_ABI
#define MOSHAPE_PLUGIN_BUILT_ABI MOSHAPE_ABI_VERSION
#endif

#define MOSHAPE_SHAPING_PLUGIN(register_function)                                                  \
  extern "C" __attribute__((visibility("default"))) const moshape::ShapingPluginInfo*              \
  moshape_shaping_plugin_info() {                                                                  \
    static const moshape::ShapingPluginInfo info{MOSHAPE_PLUGIN_BUILT_ABI, MOSHAPE_VERSION_STRING, \
                                                 &register_function};                              \
    return &info;                                                                                  \
  }
