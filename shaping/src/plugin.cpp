#include <moshape/shaping/plugin.hpp>

#include <dlfcn.h>

#include <exception>
#include <filesystem>
#include <optional>
#include <vector>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

void ignore_rules(ShaperRegistry&) {}

// This library's own build, recorded the way a plug-in records its build.
const ShapingPluginInfo host_info = MOSHAPE_PLUGIN_INFO(MOSHAPE_ABI_VERSION, &ignore_rules);

std::string who(const std::string& path) {
  return "plugin '" + path + "': ";
}

}  // namespace

namespace detail {

std::optional<std::string> plugin_abi_mismatch(const std::string& path,
                                               const ShapingPluginInfo& info) {
  // Only `size` may be read before it is known to match: another layout has other fields.
  if (info.size != host_info.size) {
    return who(path) + "ShapingPluginInfo size = " + std::to_string(info.size) +
           " differs from this moshape's " + std::to_string(host_info.size) +
           ": built against another moshape version; rebuild it against this one";
  }
  struct Field {
    const char* name;
    int plugin;
    int host;
  };
  const Field fields[] = {
      {"MOSHAPE_ABI_VERSION", info.abi_version, host_info.abi_version},
      {"__GXX_ABI_VERSION", info.gxx_abi_version, host_info.gxx_abi_version},
      {"_GLIBCXX_USE_CXX11_ABI", info.cxx11_abi, host_info.cxx11_abi},
      {"Eigen version (world * 10000 + major * 100 + minor)", info.eigen_version,
       host_info.eigen_version},
      {"EIGEN_MAX_ALIGN_BYTES", info.eigen_max_align_bytes, host_info.eigen_max_align_bytes},
  };
  for (const Field& field : fields) {
    if (field.plugin == field.host) continue;
    const std::string built = info.moshape_version ? info.moshape_version : "an unknown version";
    return who(path) + "built with " + field.name + " = " + std::to_string(field.plugin) +
           " (moshape " + built + "), this moshape " + MOSHAPE_VERSION_STRING + " with " +
           std::to_string(field.host) +
           "; incompatible: rebuild it against this moshape with the same compiler and Eigen "
           "settings";
  }
  return std::nullopt;
}

}  // namespace detail

namespace {

bool same_parameter(const ParameterSpec& a, const ParameterSpec& b) {
  return a.name == b.name && a.kind == b.kind && a.default_value == b.default_value &&
         a.help == b.help && a.minimum == b.minimum && a.maximum == b.maximum &&
         a.choices == b.choices;
}

}  // namespace

// The maker's type is local to the plug-in that defined it.
bool detail::same_shaping_rule(const ShapingRule& existing, const ShapingRule& candidate) {
  if (existing.summary != candidate.summary ||
      existing.parameters.size() != candidate.parameters.size() ||
      existing.make.target_type() != candidate.make.target_type()) {
    return false;
  }
  using Maker = std::unique_ptr<Shaper> (*)(const ShaperParameters&);
  const Maker* a = existing.make.target<Maker>();
  const Maker* b = candidate.make.target<Maker>();
  if ((a == nullptr) != (b == nullptr) || (a != nullptr && *a != *b)) return false;
  for (std::size_t i = 0; i < existing.parameters.size(); ++i) {
    if (!same_parameter(existing.parameters[i], candidate.parameters[i])) return false;
  }
  return true;
}

namespace {

// The rules of `scratch` that `registry` lacks; throws when one clashes with another rule there.
std::vector<std::string> rules_to_merge(const std::string& path, const ShaperRegistry& scratch,
                                        const ShaperRegistry& registry) {
  std::vector<std::string> missing;
  for (const std::string& name : scratch.names()) {
    if (!registry.contains(name)) {
      missing.push_back(name);
    } else if (!detail::same_shaping_rule(registry.rule(name), scratch.rule(name))) {
      throw Error(who(path) + "rule '" + name +
                  "' clashes with a rule of that name already registered; none of the "
                  "plug-in's rules were added");
    }
  }
  return missing;
}

}  // namespace

void load_shaping_plugin(const std::string& path, ShaperRegistry& registry) {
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
  using Entry = const ShapingPluginInfo* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, shaping_plugin_entry));
  if (entry == nullptr) {
    dlclose(handle);
    throw Error(who(path) + "has no '" + std::string(shaping_plugin_entry) +
                "' entry point; define the rules' registration with MOSHAPE_SHAPING_PLUGIN");
  }
  const ShapingPluginInfo* info = entry();
  std::optional<std::string> refusal;
  if (info == nullptr) {
    refusal = who(path) + "its entry point returned no ShapingPluginInfo";
  } else if (!(refusal = detail::plugin_abi_mismatch(path, *info)) &&
             info->register_rules == nullptr) {
    refusal = who(path) + "its ShapingPluginInfo has no registration function";
  }
  if (refusal) {
    dlclose(handle);
    throw Error(*refusal);
  }

  // From here on the handle stays open (the rules' code lives in it, and so may an exception's).
  std::vector<std::string> names;
  ShaperRegistry scratch;
  std::string failure;
  try {
    info->register_rules(scratch);
    names = rules_to_merge(path, scratch, registry);
  } catch (const Error& error) {
    if (std::string(error.what()).rfind(who(path), 0) == 0) throw;  // a clash, already worded
    failure = error.what();
  } catch (const std::exception& error) {
    failure = error.what();
  } catch (...) {
    failure = "an exception that is not a std::exception";
  }
  if (!failure.empty()) {
    throw Error(who(path) + "registering its rules failed: " + failure +
                "; none of the plug-in's rules were added");
  }
  for (const std::string& name : names)
    registry.add(scratch.rule(name));
}

}  // namespace moshape
