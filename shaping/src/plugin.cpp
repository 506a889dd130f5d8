#include <moshape/shaping/plugin.hpp>

#include <dlfcn.h>

#include <moshape/core/errors.hpp>

namespace moshape {

void load_shaping_plugin(const std::string& path, ShaperRegistry& registry) {
  // RTLD_LOCAL keeps one plug-in's symbols from resolving another's.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw Error("plugin '" + path + "': cannot be loaded: " + (why ? why : "unknown reason"));
  }
  using Entry = const ShapingPluginInfo* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, shaping_plugin_entry));
  if (entry == nullptr) {
    dlclose(handle);
    throw Error("plugin '" + path + "': has no '" + std::string(shaping_plugin_entry) +
                "' entry point; define the rules' registration with MOSHAPE_SHAPING_PLUGIN");
  }
  const ShapingPluginInfo* info = entry();
  if (info == nullptr || info->abi_version != MOSHAPE_ABI_VERSION) {
    const std::string built = info ? std::string(info->moshape_version) + " (ABI " +
                                         std::to_string(info->abi_version) + ")"
                                   : "an unknown version";
    dlclose(handle);
    throw Error("plugin '" + path + "': built against moshape " + built +
                ", incompatible with this moshape " + MOSHAPE_VERSION_STRING + " (ABI " +
                std::to_string(MOSHAPE_ABI_VERSION) + "); rebuild it against this version");
  }
  info->register_rules(registry);  // the handle stays open: the rules' code lives in it
}

}  // namespace moshape
