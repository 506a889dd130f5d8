#include <moshape/runs/registries.hpp>

#include <dlfcn.h>

#include <exception>
#include <filesystem>
#include <optional>

#include <moshape/core/errors.hpp>
#include <moshape/core/version.hpp>
#include <moshape/problems/rover/registration.hpp>

namespace moshape {
namespace {

std::string who(const std::string& path) {
  return "plugin '" + path + "': ";
}

// Throws when a name of `scratch` is already in `target`; `kind` words the component.
template <class Registry>
void check_clashes(const std::string& path, const Registry& scratch, const Registry& target,
                   const std::string& kind) {
  for (const std::string& name : scratch.names()) {
    if (target.contains(name)) {
      throw Error(who(path) + kind + " '" + name +
                  "' clashes with one of that name already registered; nothing of the plug-in "
                  "was added");
    }
  }
}

// The shaping rules of `scratch` that `target` lacks; a rule registered again unchanged (the
// same rules reached through two plug-ins' shared code) is skipped, any other clash refused.
std::vector<std::string> new_rules(const std::string& path, const ShaperRegistry& scratch,
                                   const ShaperRegistry& target) {
  std::vector<std::string> names;
  for (const std::string& name : scratch.names()) {
    if (!target.contains(name)) {
      names.push_back(name);
    } else if (!detail::same_shaping_rule(target.rule(name), scratch.rule(name))) {
      throw Error(who(path) + "shaping rule '" + name +
                  "' clashes with one of that name already registered; nothing of the plug-in "
                  "was added");
    }
  }
  return names;
}

}  // namespace

ProblemRegistry builtin_problem_registry() {
  ProblemRegistry registry;
  register_synthetic_problems(registry);
  rover::register_rover_problem(registry);
  return registry;
}

namespace {

// The pagmo2 bridge, when this moshape was built with it, lies beside libmoshape_runs (one
// library directory in the build tree and in an install): its file name for this version.
std::optional<std::string> bundled_pagmo_plugin() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&builtin_problem_registry), &info) == 0 ||
      info.dli_fname == nullptr) {
    return std::nullopt;
  }
  const std::filesystem::path self(info.dli_fname);
  if (self.filename().string().rfind("libmoshape_", 0) != 0) return std::nullopt;  // static
  const std::filesystem::path bridge =
      self.parent_path() / ("libmoshape_pagmo.so." + std::to_string(MOSHAPE_VERSION_MAJOR) + "." +
                            std::to_string(MOSHAPE_VERSION_MINOR));
  std::error_code error;
  if (!std::filesystem::exists(bridge, error)) return std::nullopt;
  return bridge.string();
}

}  // namespace

Registries builtin_registries() {
  Registries registries;
  registries.shapers = builtin_shaper_registry();
  registries.algorithms = builtin_algorithm_registry();
  registries.problems = builtin_problem_registry();
  // pagmo2's algorithms (pagmo-nsga2, ...) come with the optional bridge; runs never links it.
  if (const std::optional<std::string> bridge = bundled_pagmo_plugin()) {
    load_plugin(*bridge, registries);
  }
  return registries;
}

void load_plugin(const std::string& path, Registries& registries) {
  std::error_code ignored;
  const std::string canonical = std::filesystem::weakly_canonical(path, ignored).string();
  for (const std::string& loaded : registries.loaded_plugins) {
    if (loaded == canonical) return;
  }
  // RTLD_LOCAL keeps one plug-in's symbols from resolving another's. A file that exists is
  // opened by its absolute path: dlopen would look a bare name ("librules.so") up in the
  // system's library paths only, never in the current directory.
  std::error_code missing;
  const std::string file = std::filesystem::is_regular_file(path, missing)
                               ? std::filesystem::absolute(path).string()
                               : path;
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw Error(who(path) + "cannot be loaded: " + (why ? why : "unknown reason"));
  }
  using Entry = const PluginInfo* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, plugin_entry));
  if (entry == nullptr) {
    const bool shaping_only = dlsym(handle, shaping_plugin_entry) != nullptr;
    dlclose(handle);
    if (!shaping_only) {
      throw Error(who(path) + "has no '" + std::string(plugin_entry) + "' or '" +
                  shaping_plugin_entry +
                  "' entry point; define its registration with MOSHAPE_PLUGIN");
    }
    load_shaping_plugin(path, registries.shapers);
    registries.loaded_plugins.push_back(canonical);
    return;
  }
  const PluginInfo* info = entry();
  std::optional<std::string> refusal;
  if (info == nullptr) {
    refusal = who(path) + "its entry point returned no PluginInfo";
  } else if (info->size != sizeof(PluginInfo)) {
    refusal = who(path) + "PluginInfo size = " + std::to_string(info->size) +
              " differs from this moshape's " + std::to_string(sizeof(PluginInfo)) +
              ": built against another moshape version; rebuild it against this one";
  } else if (!(refusal = detail::plugin_abi_mismatch(path, info->build)) &&
             info->register_components == nullptr) {
    refusal = who(path) + "its PluginInfo has no registration function";
  }
  if (refusal) {
    dlclose(handle);
    throw Error(*refusal);
  }

  // From here on the handle stays open (the components' code lives in it).
  Registries scratch;
  std::vector<std::string> rules;
  std::string failure;
  try {
    info->register_components(scratch);
    rules = new_rules(path, scratch.shapers, registries.shapers);
    check_clashes(path, scratch.algorithms, registries.algorithms, "algorithm");
    check_clashes(path, scratch.problems, registries.problems, "problem");
  } catch (const Error& error) {
    if (std::string(error.what()).rfind(who(path), 0) == 0) throw;  // a clash, already worded
    failure = error.what();
  } catch (const std::exception& error) {
    failure = error.what();
  } catch (...) {
    failure = "an exception that is not a std::exception";
  }
  if (!failure.empty()) {
    throw Error(who(path) + "registering its components failed: " + failure +
                "; nothing of the plug-in was added");
  }
  for (const std::string& name : rules)
    registries.shapers.add(scratch.shapers.rule(name));
  for (const std::string& name : scratch.algorithms.names())
    registries.algorithms.add(scratch.algorithms.type(name));
  for (const std::string& name : scratch.problems.names())
    registries.problems.add(scratch.problems.domain(name));
  registries.loaded_plugins.push_back(canonical);
}

}  // namespace moshape
