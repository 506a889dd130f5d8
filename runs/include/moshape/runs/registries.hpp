#pragma once
/// \file
/// Everything a run can name, in one place: shaping rules, algorithms and problems, each in its
/// registry (shaping/registry.hpp, algorithms/registry.hpp, problems/registry.hpp), and the
/// plug-ins that add to all three. A plug-in is a shared library built against an installed
/// moshape package that defines one registration function and names it with MOSHAPE_PLUGIN:
///
///   void register_mine(moshape::Registries& registries) {
///     registries.algorithms.add({...});
///     registries.problems.add({...});
///     registries.shapers.add({...});
///   }
///   MOSHAPE_PLUGIN(register_mine)
///
/// load_plugin() checks its build like a shaping plug-in's (the same ABI fields, refused by
/// name), registers into scratch registries and merges only when everything registered without a
/// clash, so a failure leaves the registries unchanged. Plug-ins written for shaping rules alone
/// (MOSHAPE_SHAPING_PLUGIN, shaping/plugin.hpp) load through it too. Code in the same process (a
/// test, the Python package) adds to a Registries directly, no shared library needed.

#include <cstddef>
#include <string>
#include <vector>

#include <moshape/algorithms/registry.hpp>
#include <moshape/problems/registry.hpp>
#include <moshape/shaping/plugin.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {

/// The registries a run resolves its names in.
struct Registries {
  ShaperRegistry shapers;                   ///< shaping rules (`moshape shapers`)
  AlgorithmRegistry algorithms;             ///< algorithms (`moshape algorithms`)
  ProblemRegistry problems;                 ///< problems (`moshape problems`)
  std::vector<std::string> loaded_plugins;  ///< canonical paths load_plugin() has added
};

/// The built-in problems: zdt1..zdt6, dtlz1..dtlz7 and the rover domain.
ProblemRegistry builtin_problem_registry();
/// Registries holding moshape's built-in rules, algorithms and problems.
Registries builtin_registries();

/// What a plug-in records: the size of this struct (read first, so another layout is refused
/// before any other field is read), its build as a shaping plug-in records it (the same fields,
/// checked the same way; `build.register_rules` is unused), and its registration function.
struct PluginInfo {
  std::size_t size;                          ///< sizeof(PluginInfo) in the plug-in
  ShapingPluginInfo build;                   ///< the ABI fields of the plug-in's build
  void (*register_components)(Registries&);  ///< the plug-in's registration function
};

/// The symbol every MOSHAPE_PLUGIN plug-in exports.
inline constexpr const char* plugin_entry = "moshape_plugin_info";

/// Loads the plug-in at `path` into `registries` (see the top of this file); a path loaded
/// before is skipped. A library with only a shaping plug-in's entry point adds its rules to
/// `registries.shapers`. Throws Error naming the path when the file cannot be loaded, has
/// neither entry point, was built with another binary interface (naming the field and both
/// values), or its registration fails or clashes with a name already registered (naming the
/// component). Not safe to call concurrently on one Registries.
void load_plugin(const std::string& path, Registries& registries);

}  // namespace moshape

/// Defines the plug-in's entry point for `register_function` (see the top of this file).
#define MOSHAPE_PLUGIN(register_function)                                                    \
  extern "C" __attribute__((visibility("default"))) const moshape::PluginInfo*               \
  moshape_plugin_info() {                                                                    \
    static const moshape::PluginInfo info = {                                                \
        sizeof(moshape::PluginInfo), MOSHAPE_PLUGIN_INFO(MOSHAPE_PLUGIN_BUILT_ABI, nullptr), \
        &register_function};                                                                 \
    return &info;                                                                            \
  }
