// Study specs: reading, grid expansion, resolution, and the resolved study.yaml.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/core/paths.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>
#include <moshape/core/version.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/studies/study.hpp>

#include <moshape/runs/yaml_settings.hpp>
#include "study_detail.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> spec_keys = {
    "name",  "problems", "algorithms", "shaping",   "refine",           "budget",
    "seeds", "baseline", "plugins",    "log_every", "checkpoint_every", "settings"};
const std::vector<std::string> resolved_keys = {"moshape_version", "name",           "seeds",
                                                "baseline",        "baseline_given", "log_every",
                                                "plugins",         "configurations"};

std::size_t line_of(const YAML::Node& node) {
  return node.Mark().line + 1;
}

std::string scalar(const YAML::Node& node, const std::string& source, const std::string& key) {
  if (!node.IsScalar()) {
    throw ParseError(source, line_of(node), "key '" + key + "': expected a single value");
  }
  return node.Scalar();
}

// `map[key]`, which must be there (a const node's missing key is an unusable zombie node).
YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& source) {
  const YAML::Node value = map[key];
  if (!value) throw ParseError(source, line_of(map), "missing key '" + key + "'");
  return value;
}

std::uint64_t unsigned_number(const std::string& text, const YAML::Node& node,
                              const std::string& source, const std::string& key) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) {
    throw ParseError(source, line_of(node), invalid_text("", key, text, "a non-negative integer"));
  }
  return value;
}

// The keys of a map, each checked against `allowed`.
void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                const std::string& source, const std::string& where) {
  if (!map.IsMap()) throw ParseError(source, line_of(map), where + ": expected a map (key: value)");
  std::set<std::string> seen;
  for (const auto& entry : map) {
    const std::string key = detail::yaml_key(entry.first, source);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      throw ParseError(source, line_of(entry.first),
                       where + ": unknown key '" + key + "'; expected one of: " + join(allowed));
    }
    if (!seen.insert(key).second) {
      throw ParseError(source, line_of(entry.first), where + ": key '" + key + "' is given twice");
    }
  }
}

std::vector<std::uint64_t> parse_seeds(const YAML::Node& node, const std::string& source) {
  std::vector<std::uint64_t> seeds;
  if (node.IsScalar()) {
    const std::string text = node.Scalar();
    const auto dots = text.find("..");
    if (dots == std::string::npos) {
      seeds.push_back(unsigned_number(trim(text), node, source, "seeds"));
    } else {
      const std::uint64_t first =
          unsigned_number(trim(text.substr(0, dots)), node, source, "seeds");
      const std::uint64_t last =
          unsigned_number(trim(text.substr(dots + 2)), node, source, "seeds");
      if (last < first || last - first >= 1000000) {
        throw ParseError(source, line_of(node),
                         invalid_text("", "seeds", text,
                                      "a range first..last with first <= last and at most "
                                      "1000000 seeds"));
      }
      for (std::uint64_t seed = first; seed <= last; ++seed)
        seeds.push_back(seed);
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& item : node)
      seeds.push_back(unsigned_number(scalar(item, source, "seeds"), item, source, "seeds"));
  } else {
    throw ParseError(source, line_of(node),
                     "key 'seeds': expected a range such as 1..30 or a list");
  }
  std::set<std::uint64_t> distinct(seeds.begin(), seeds.end());
  if (seeds.empty() || distinct.size() != seeds.size()) {
    throw ParseError(source, line_of(node), "key 'seeds': expected distinct seeds, at least one");
  }
  return seeds;
}

std::vector<std::string> string_list(const YAML::Node& node, const std::string& source,
                                     const std::string& key) {
  std::vector<std::string> items;
  if (node.IsScalar()) return {node.Scalar()};
  if (!node.IsSequence())
    throw ParseError(source, line_of(node), "key '" + key + "': expected a list");
  for (const YAML::Node& item : node)
    items.push_back(item.IsNull() ? std::string() : scalar(item, source, key));
  return items;
}

// Display names of shaping variants (`{name: ..., shaping: ...}` items), by spec.
using ShapingNames = std::map<std::string, std::string>;

// One named item of a `shaping:` list: exactly one spec (no grid), recorded in `names`.
std::string named_shaping(const YAML::Node& item, const std::string& source, ShapingNames& names) {
  check_keys(item, {"name", "shaping"}, source, "shaping variant");
  const std::string name = trim(scalar(required(item, "name", source), source, "name"));
  const std::string spec = trim(scalar(required(item, "shaping", source), source, "shaping"));
  if (name.empty()) {
    throw ParseError(source, line_of(item),
                     "shaping variant: name = '' is invalid; expected a name");
  }
  std::vector<std::string> expanded;
  try {
    expanded = detail::expand_grid(spec);
  } catch (const InvalidArgument& error) {
    throw ParseError(source, line_of(item), error.what());
  }
  if (expanded.size() != 1) {
    throw ParseError(source, line_of(item),
                     "shaping variant '" + name + "': shaping = '" + spec + "' is invalid; " +
                         "expected one spec for one name (it expands to " +
                         std::to_string(expanded.size()) + " variants)");
  }
  const auto [at, added] = names.emplace(expanded.front(), name);
  if (!added && at->second != name) {
    throw ParseError(source, line_of(item),
                     "shaping variant '" + name + "': '" + expanded.front() +
                         "' is already named '" + at->second + "'; expected one name per spec");
  }
  return expanded.front();
}

// A `shaping:` list (a spec or a list of specs and `{name:, shaping:}` items), each grid
// expanded; names go to `names`.
std::vector<std::string> shaping_list(const YAML::Node& node, const std::string& source,
                                      ShapingNames& names) {
  std::vector<std::string> variants;
  const auto add = [&](const YAML::Node& item) {
    if (item.IsMap()) {
      variants.push_back(named_shaping(item, source, names));
      return;
    }
    const std::string spec = item.IsNull() ? std::string() : scalar(item, source, "shaping");
    try {
      for (const std::string& variant : detail::expand_grid(spec))
        variants.push_back(variant);
    } catch (const InvalidArgument& error) {
      throw ParseError(source, line_of(item), error.what());
    }
  };
  if (node.IsSequence()) {
    for (const YAML::Node& item : node)
      add(item);
  } else if (node.IsScalar() || node.IsMap()) {
    add(node);
  } else {
    throw ParseError(source, line_of(node), "key 'shaping': expected a list");
  }
  if (variants.empty())
    throw ParseError(source, line_of(node),
                     "key 'shaping': expected a list of shaping specs, at least one");
  return variants;
}

std::string relative_to_file(const std::string& path, const std::string& file) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(file).parent_path() / path).lexically_normal().string();
}

// One entry of `problems:` or `algorithms:`: its label, its run settings and the shaping
// variants it names (an algorithm's replace the study's list; a problem's keep only those).
struct Entry {
  std::string label;
  YAML::Node settings;  // a map without `name` and `shaping`
  std::size_t line = 0;
  std::vector<std::string> shaping;  // grid-expanded; empty: the entry names none
  std::size_t shaping_line = 0;
};

// `spec_key`: the setting a plain string item stands for (algorithms: "algorithm"), or empty
// when every item must be a map.
std::vector<Entry> entries(const YAML::Node& list, const std::string& source,
                           const std::string& key, ShapingNames& names,
                           const std::string& spec_key = "") {
  if (!list.IsSequence() || list.size() == 0) {
    throw ParseError(source, line_of(list), "key '" + key + "': expected a non-empty list of maps");
  }
  std::vector<Entry> found;
  for (const YAML::Node& item : list) {
    if (item.IsScalar() && !spec_key.empty()) {
      Entry entry;
      entry.line = line_of(item);
      entry.settings = YAML::Node(YAML::NodeType::Map);
      entry.settings[spec_key] = item;
      found.push_back(std::move(entry));
      continue;
    }
    if (!item.IsMap()) {
      throw ParseError(
          source, line_of(item),
          key + (spec_key.empty() ? ": expected a map of settings"
                                  : ": expected a " + spec_key + " spec or a map of settings"));
    }
    Entry entry;
    entry.line = line_of(item);
    entry.settings = YAML::Node(YAML::NodeType::Map);
    std::set<std::string> seen;
    for (const auto& pair : item) {
      const std::string name = detail::yaml_key(pair.first, source);
      if (!seen.insert(name).second) {
        throw ParseError(source, line_of(pair.first), key + ": key '" + name + "' is given twice");
      }
      if (name == "name") {
        entry.label = scalar(pair.second, source, "name");
      } else if (name == "shaping") {
        entry.shaping = shaping_list(pair.second, source, names);
        entry.shaping_line = line_of(pair.second);
      } else {
        entry.settings[pair.first] = pair.second;
      }
    }
    found.push_back(std::move(entry));
  }
  return found;
}

void apply_map(RunConfig& config, const YAML::Node& map, const std::string& source) {
  for (const auto& pair : map)
    detail::apply_run_setting(config, detail::yaml_key(pair.first, source), pair.second, source);
}

std::string setting(const YAML::Node& map, const std::string& key) {
  for (const auto& pair : map) {
    if (pair.first.IsScalar() && pair.first.Scalar() == key && pair.second.IsScalar()) {
      return pair.second.Scalar();
    }
  }
  return "";
}

std::string problem_label(const Entry& entry) {
  if (!entry.label.empty()) return entry.label;
  const std::string scenario = setting(entry.settings, "scenario");
  if (!scenario.empty()) return fs::path(scenario).stem().string();
  std::string label = setting(entry.settings, "problem");
  if (label.empty()) label = RunConfig{}.problem;
  const std::string objectives = setting(entry.settings, "objectives");
  if (!objectives.empty() && objectives != "0") label += "-m" + objectives;
  return label;
}

// An algorithm entry whose spec holds a grid ("nsga2:survival=[crowding,pruning-crowding]")
// becomes one entry per value, labelled by its spec (after its `name:`, when it has one).
std::vector<Entry> expand_algorithm_grids(const std::vector<Entry>& list,
                                          const std::string& source) {
  std::vector<Entry> expanded;
  for (const Entry& entry : list) {
    const std::string spec = setting(entry.settings, "algorithm");
    std::vector<std::string> specs;
    try {
      specs = detail::expand_grid(spec);
    } catch (const InvalidArgument& error) {
      throw ParseError(source, entry.line, error.what());
    }
    if (specs.size() <= 1) {
      expanded.push_back(entry);
      continue;
    }
    for (const std::string& one : specs) {
      Entry copy = entry;
      copy.settings = YAML::Clone(entry.settings);
      copy.settings["algorithm"] = one;
      copy.label = entry.label.empty() ? one : entry.label + " " + one;
      expanded.push_back(std::move(copy));
    }
  }
  return expanded;
}

// The keys of `map` (settings a study entry gives explicitly).
void collect_keys(const YAML::Node& map, std::vector<std::string>& keys) {
  for (const auto& pair : map) {
    if (pair.first.IsScalar()) keys.push_back(pair.first.Scalar());
  }
}

template <class Label>
void check_unique(const std::vector<Entry>& list, Label label, const std::string& source,
                  const std::string& key) {
  std::set<std::string> seen;
  for (const Entry& entry : list) {
    if (!seen.insert(label(entry)).second) {
      throw ParseError(
          source, entry.line,
          key + ": two entries are labelled '" + label(entry) + "'; give each a distinct `name:`");
    }
  }
}

}  // namespace

namespace detail {

std::vector<std::string> expand_grid(const std::string& spec) {
  const auto open = spec.find('[');
  if (open == std::string::npos) return {trim(spec)};
  const auto close = spec.find(']', open);
  if (close == std::string::npos) {
    throw InvalidArgument("spec '" + spec +
                          "': '[' without ']'; expected a grid such as "
                          "beta=[0,0.05,0.1]");
  }
  std::vector<std::string> values;
  std::stringstream list(spec.substr(open + 1, close - open - 1));
  std::string value;
  while (std::getline(list, value, ','))
    values.push_back(trim(value));
  if (values.empty() ||
      std::any_of(values.begin(), values.end(), [](const std::string& v) { return v.empty(); })) {
    throw InvalidArgument("spec '" + spec +
                          "': empty value in a grid; expected values "
                          "separated by commas, e.g. beta=[0,0.05,0.1]");
  }
  std::vector<std::string> expanded;
  for (const std::string& item : values) {
    for (std::string rest : expand_grid(spec.substr(close + 1)))
      expanded.push_back(trim(spec.substr(0, open) + item + rest));
  }
  return expanded;
}

void write_study_yaml(std::ostream& out, const Study& study,
                      const std::map<std::string, std::string>& scenario_copies) {
  YAML::Emitter yaml;
  yaml << YAML::Comment(
      "moshape study, resolved: every configuration with all its settings. `moshape study "
      "study.yaml --out DIR` reruns it anywhere");
  yaml << YAML::BeginMap;
  yaml << YAML::Key << "moshape_version" << YAML::Value << version_string;
  yaml << YAML::Key << "name" << YAML::Value << study.name;
  std::vector<std::string> seeds;
  for (std::uint64_t seed : study.seeds)
    seeds.push_back(std::to_string(seed));
  yaml << YAML::Key << "seeds" << YAML::Value << YAML::Flow << seeds;
  yaml << YAML::Key << "baseline" << YAML::Value << study.baseline;
  if (!study.baseline_given) yaml << YAML::Key << "baseline_given" << YAML::Value << false;
  yaml << YAML::Key << "log_every" << YAML::Value << study.log_every;
  yaml << YAML::Key << "plugins" << YAML::Value << YAML::Flow << study.plugins;
  yaml << YAML::Key << "configurations" << YAML::Value << YAML::BeginSeq;
  for (const StudyConfiguration& c : study.configurations) {
    RunConfig recorded = c.settings;
    if (!recorded.scenario.empty()) recorded.scenario = scenario_copies.at(recorded.scenario);
    yaml << YAML::BeginMap;
    yaml << YAML::Key << "id" << YAML::Value << c.id;
    yaml << YAML::Key << "problem" << YAML::Value << c.problem;
    yaml << YAML::Key << "algorithm" << YAML::Value << c.algorithm;
    yaml << YAML::Key << "variant" << YAML::Value << c.variant;
    yaml << YAML::Key << "settings" << YAML::Value << YAML::BeginMap;
    for (const RunField& field : run_fields()) {
      if (field.legacy) continue;  // the algorithm spec holds it
      yaml << YAML::Key << field.key << YAML::Value;
      if (field.list) {
        yaml << YAML::Flow << field.get(recorded);
      } else {
        yaml << field.get(recorded)[0];
      }
    }
    yaml << YAML::EndMap << YAML::EndMap;
  }
  yaml << YAML::EndSeq << YAML::EndMap;
  out << yaml.c_str() << '\n';
}

}  // namespace detail

std::string config_identity(const RunConfig& settings) {
  RunConfig without_seed = settings;
  without_seed.seed = 0;
  return run_identity(without_seed);
}

const StudyConfiguration& Study::configuration(const std::string& id) const {
  for (const StudyConfiguration& c : configurations) {
    if (c.id == id) return c;
  }
  throw InvalidArgument("study '" + name + "' has no configuration '" + id + "'");
}

namespace {

// A configuration's label as the grid gives it: the algorithm's prefix, the shaping variant's
// given name (empty: a default one) and the refinement's suffix.
struct PendingLabel {
  std::string prefix, name, suffix;
};

// Completes every configuration's label, the shaping variants without `name:` named by
// short_shaping_names(); refuses two configurations of one problem with one label.
void name_variants(std::vector<StudyConfiguration>& configurations,
                   const std::vector<PendingLabel>& labels, const ShapingNames& names,
                   const std::string& path) {
  std::vector<std::string> unnamed, taken;
  for (const auto& [spec, name] : names)
    taken.push_back(name);
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    const std::string& spec = configurations[i].shaping;
    if (labels[i].name.empty() && std::find(unnamed.begin(), unnamed.end(), spec) == unnamed.end())
      unnamed.push_back(spec);
  }
  const std::vector<std::string> short_names = short_shaping_names(unnamed, taken);
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    StudyConfiguration& c = configurations[i];
    std::string shaping = labels[i].name;
    if (shaping.empty()) {
      shaping = short_names[static_cast<std::size_t>(
          std::find(unnamed.begin(), unnamed.end(), c.shaping) - unnamed.begin())];
    }
    c.variant = labels[i].prefix + shaping + labels[i].suffix;
    for (std::size_t j = 0; j < i; ++j) {
      if (configurations[j].problem == c.problem && configurations[j].variant == c.variant) {
        throw InvalidArgument(path + ": configuration " + c.problem + " / " + c.variant +
                              ": two different configurations have this variant name; "
                              "expected one name per variant");
      }
    }
  }
}

Study read_loaded_spec(const YAML::Node& root, const std::string& path, Registries& registries,
                       std::vector<ResolvedRun>& resolved_runs) {
  check_keys(root, spec_keys, path, "study spec");
  Study study;
  study.name = root["name"] ? scalar(root["name"], path, "name") : fs::path(path).stem().string();
  if (root["plugins"]) {
    // Absolute, as study.hpp promises: study.yaml finds them from anywhere.
    for (const std::string& plugin : string_list(root["plugins"], path, "plugins"))
      study.plugins.push_back(
          fs::absolute(relative_to_file(plugin, path)).lexically_normal().string());
  }
  RunConfig plugin_holder;
  plugin_holder.plugins = study.plugins;
  load_run_plugins(plugin_holder, registries);

  if (!root["problems"]) throw ParseError(path, 1, "study spec: missing key 'problems'");
  ShapingNames names;
  const std::vector<Entry> problems = entries(root["problems"], path, "problems", names, "problem");
  check_unique(problems, problem_label, path, "problems");
  std::vector<Entry> algorithms;
  if (root["algorithms"]) {
    algorithms = expand_algorithm_grids(
        entries(root["algorithms"], path, "algorithms", names, "algorithm"), path);
  } else {
    algorithms.push_back(Entry{"", YAML::Node(YAML::NodeType::Map), 1, {}, 0});
  }
  auto algorithm_label = [](const Entry& e) {
    if (!e.label.empty()) return e.label;
    const std::string name = setting(e.settings, "algorithm");
    return name.empty() ? RunConfig{}.algorithm : name;
  };
  check_unique(algorithms, algorithm_label, path, "algorithms");

  const std::vector<std::string> shaping = root["shaping"]
                                               ? shaping_list(root["shaping"], path, names)
                                               : std::vector<std::string>{"none"};
  std::vector<std::string> refine = {""};
  if (root["refine"]) {
    refine.clear();
    for (const std::string& spec : string_list(root["refine"], path, "refine")) {
      for (const std::string& variant : detail::expand_grid(spec))
        refine.push_back(variant == "none" ? std::string() : variant);
    }
  }
  YAML::Node budget;
  if (root["budget"]) {
    budget = root["budget"];
    check_keys(budget, {"generations", "evaluations"}, path, "budget");
  }
  study.seeds = root["seeds"] ? parse_seeds(root["seeds"], path) : std::vector<std::uint64_t>{1};
  if (root["log_every"]) {
    study.log_every = unsigned_number(scalar(root["log_every"], path, "log_every"),
                                      root["log_every"], path, "log_every");
    if (study.log_every == 0) {
      throw ParseError(path, line_of(root["log_every"]),
                       "log_every = 0 is invalid; expected >= 1 (1 = every generation)");
    }
  }
  const YAML::Node settings = root["settings"];
  if (settings) {
    check_keys(settings, run_field_keys(), path, "settings");
    if (settings["shaping"]) {
      throw ParseError(path, line_of(settings["shaping"]),
                       "settings: key 'shaping' is invalid here; expected the study's `shaping:` "
                       "list, or `shaping:` in an algorithm or problem entry");
    }
  }
  // A problem's list must name variants that run somewhere: a misspelt one would run nothing.
  for (const Entry& problem : problems) {
    for (const std::string& variant : problem.shaping) {
      const bool somewhere =
          std::any_of(algorithms.begin(), algorithms.end(), [&](const Entry& algorithm) {
            const std::vector<std::string>& offered =
                algorithm.shaping.empty() ? shaping : algorithm.shaping;
            return std::find(offered.begin(), offered.end(), variant) != offered.end();
          });
      if (!somewhere) {
        throw ParseError(
            path, problem.shaping_line,
            invalid_text("", "problem " + problem_label(problem) + ": shaping", variant,
                         "variants the study's or an algorithm's `shaping:` names"));
      }
    }
  }
  const YAML::Node checkpoint_every = root["checkpoint_every"];

  std::set<std::string> ids;
  std::vector<PendingLabel> labels;  // one per configuration
  for (const Entry& problem : problems) {
    for (const Entry& algorithm : algorithms) {
      for (const std::string& shaping_spec :
           algorithm.shaping.empty() ? shaping : algorithm.shaping) {
        if (!problem.shaping.empty() && std::find(problem.shaping.begin(), problem.shaping.end(),
                                                  shaping_spec) == problem.shaping.end()) {
          continue;  // the problem keeps only the variants it names
        }
        for (const std::string& refine_spec : refine) {
          // A scenario (given by the problem or for all) starts from the paper's Table 1.
          const std::string scenario = !setting(problem.settings, "scenario").empty()
                                           ? setting(problem.settings, "scenario")
                                           : (settings ? setting(settings, "scenario") : "");
          RunConfig config = scenario.empty() ? RunConfig{} : RunConfig::rover_defaults("");
          if (checkpoint_every) {
            detail::apply_run_setting(config, "checkpoint_every", checkpoint_every, path);
          }
          if (settings) apply_map(config, settings, path);
          apply_map(config, problem.settings, path);
          apply_map(config, algorithm.settings, path);
          config.scenario = relative_to_file(config.scenario, path);
          if (budget) {
            const bool generations = static_cast<bool>(budget["generations"]);
            if (generations)
              detail::apply_run_setting(config, "generations", budget["generations"], path);
            if (budget["evaluations"]) {
              detail::apply_run_setting(config, "evaluations", budget["evaluations"], path);
              if (!generations) config.generations = 0;
            }
          }
          config.shaping = shaping_spec;
          config.refine = refine_spec;
          config.plugins = study.plugins;
          config.seed = study.seeds.front();
          StudyConfiguration c;
          c.problem = problem_label(problem);
          c.algorithm = algorithm_label(algorithm);
          std::vector<std::string> given;
          if (settings) collect_keys(settings, given);
          collect_keys(problem.settings, given);
          collect_keys(algorithm.settings, given);
          if (const std::string clash = spec_setting_conflict(config, given); !clash.empty()) {
            throw ParseError(path, algorithm.line,
                             "configuration " + c.problem + " / " + c.algorithm + ": " + clash);
          }
          ResolvedRun resolved;
          try {
            resolved = resolve_run(config, registries);
            c.settings = resolved.config;
          } catch (const Error& error) {
            throw InvalidArgument(
                path + ": configuration " + c.problem + " / " + c.algorithm + " / " + shaping_spec +
                (refine_spec.empty() ? "" : " / " + refine_spec) + ": " + error.what());
          }
          c.settings.seed = 0;
          c.shaping = c.settings.shaping;
          c.refine = c.settings.refine;
          const auto named = names.find(shaping_spec);
          // The label is completed below, once every variant's spec is known.
          labels.push_back(
              {algorithms.size() > 1 ? c.algorithm + " " : "",
               named == names.end() ? std::string() : named->second,
               refine.size() > 1 ? " + " + (refine_spec.empty() ? "no refine" : refine_spec) : ""});
          c.id = detail::config_identity(c.settings, resolved.scenario_digest);
          if (!ids.insert(c.id).second) {
            throw InvalidArgument(path + ": configuration " + c.problem + " / " + c.algorithm +
                                  " / " + shaping_spec + " is the same as an earlier one (id " +
                                  c.id + "); expected distinct variants");
          }
          study.configurations.push_back(std::move(c));
          resolved_runs.push_back(std::move(resolved));
        }
      }
    }
  }
  name_variants(study.configurations, labels, names, path);
  std::vector<std::string> variants;
  for (const StudyConfiguration& c : study.configurations) {
    if (std::find(variants.begin(), variants.end(), c.variant) == variants.end())
      variants.push_back(c.variant);
  }
  if (root["baseline"]) {
    const std::string wanted = trim(scalar(root["baseline"], path, "baseline"));
    try {
      study.baseline = variant_label_of(study, wanted, registries.shapers, "baseline");
    } catch (const InvalidArgument& error) {
      throw ParseError(path, line_of(root["baseline"]), error.what());
    }
  } else {
    study.baseline = variants.front();
    study.baseline_given = false;
  }
  return study;
}

Study read_resolved(const YAML::Node& root, const std::string& path) {
  check_keys(root, resolved_keys, path, "study.yaml");
  Study study;
  study.name = scalar(required(root, "name", path), path, "name");
  study.seeds = parse_seeds(required(root, "seeds", path), path);
  study.baseline = root["baseline"] ? scalar(root["baseline"], path, "baseline") : "";
  if (root["baseline_given"]) {
    const std::string given = scalar(root["baseline_given"], path, "baseline_given");
    if (given != "true" && given != "false") {
      throw ParseError(path, line_of(root["baseline_given"]),
                       invalid_text("", "baseline_given", given, "true or false"));
    }
    study.baseline_given = given == "true";
  }
  const YAML::Node log_every = required(root, "log_every", path);
  study.log_every =
      unsigned_number(scalar(log_every, path, "log_every"), log_every, path, "log_every");
  if (root["moshape_version"]) {
    study.moshape_version = scalar(root["moshape_version"], path, "moshape_version");
  }
  if (root["plugins"]) {
    for (const std::string& plugin : string_list(root["plugins"], path, "plugins"))
      study.plugins.push_back(relative_to_file(plugin, path));
  }
  const YAML::Node list = root["configurations"];
  if (!list || !list.IsSequence()) {
    throw ParseError(path, 1, "key 'configurations': expected a list");
  }
  for (const YAML::Node& item : list) {
    check_keys(item, {"id", "problem", "algorithm", "variant", "settings"}, path, "configuration");
    StudyConfiguration c;
    c.problem = scalar(required(item, "problem", path), path, "problem");
    c.algorithm = scalar(required(item, "algorithm", path), path, "algorithm");
    c.variant = scalar(required(item, "variant", path), path, "variant");
    const std::string recorded_id = scalar(required(item, "id", path), path, "id");
    const YAML::Node settings = required(item, "settings", path);
    check_keys(settings, run_field_keys(), path, "settings");
    apply_map(c.settings, settings, path);
    c.settings.scenario = relative_to_file(c.settings.scenario, path);
    for (std::string& plugin : c.settings.plugins)
      plugin = relative_to_file(plugin, path);
    c.shaping = c.settings.shaping;
    c.refine = c.settings.refine;
    // A deleted copy of a scenario is trusted by its recorded id (run_study writes it anew).
    const bool scenario_missing = !c.settings.scenario.empty() && !fs::exists(c.settings.scenario);
    c.id = scenario_missing ? recorded_id : config_identity(c.settings);
    if (c.id != recorded_id) {
      throw ParseError(path, line_of(item),
                       "configuration " + c.problem + " / " + c.variant + ": id " + recorded_id +
                           " does not match its settings (" + c.id +
                           "); the file or a scenario it names was edited");
    }
    study.configurations.push_back(std::move(c));
  }
  return study;
}

YAML::Node load(const std::string& path) {
  refuse_directory(path, "a study spec file (YAML), or a study directory's study.yaml");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InvalidArgument(path + ": cannot open file for reading");
  } catch (const YAML::Exception& error) {
    throw ParseError(path, error.mark.line + 1, "not valid YAML: " + error.msg);
  }
}

}  // namespace

namespace detail {

std::string config_identity(const RunConfig& settings, const std::string& scenario_digest) {
  RunConfig without_seed = settings;
  without_seed.seed = 0;
  return run_identity(without_seed, scenario_digest);
}

Study read_study_spec(const std::string& path, Registries& registry,
                      std::vector<ResolvedRun>& resolved) {
  resolved.clear();
  const YAML::Node root = load(path);
  if (!root.IsMap()) throw ParseError(path, 1, "expected a study spec (a map of keys)");
  if (root["configurations"]) {
    Study study = read_resolved(root, path);
    RunConfig plugin_holder;
    plugin_holder.plugins = study.plugins;
    load_run_plugins(plugin_holder, registry);
    for (const StudyConfiguration& c : study.configurations) {
      RunConfig check = c.settings;
      check.seed = study.seeds.front();
      resolved.push_back(resolve_run(check, registry));
    }
    return study;
  }
  return read_loaded_spec(root, path, registry, resolved);
}

}  // namespace detail

std::vector<std::string> short_shaping_names(const std::vector<std::string>& canonical_specs,
                                             const std::vector<std::string>& taken) {
  std::vector<ParsedSpec> specs;
  std::vector<std::string> rules;
  for (const std::string& spec : canonical_specs) {
    specs.push_back(parse_spec(spec, "shaping spec"));
    if (std::find(rules.begin(), rules.end(), specs.back().name) == rules.end())
      rules.push_back(specs.back().name);
  }
  const auto value_of = [](const ParsedSpec& spec, const std::string& key) {
    for (const auto& [k, v] : spec.parameters)
      if (k == key) return v;
    return std::string("\x1f");  // absent: unlike any written value
  };
  static const std::map<std::string, std::string> greek = {
      {"alpha", "α"}, {"beta", "β"},  {"gamma", "γ"}, {"lambda", "λ"},
      {"rho", "ρ"},   {"sigma", "σ"}, {"tau", "τ"},   {"epsilon", "ε"}};
  std::vector<std::string> labels;
  for (const ParsedSpec& spec : specs) {
    std::vector<std::string> varying;
    std::size_t siblings = 0;
    for (const ParsedSpec& other : specs) {
      if (other.name != spec.name) continue;
      ++siblings;
      for (const auto& [key, value] : spec.parameters) {
        if (value_of(other, key) != value &&
            std::find(varying.begin(), varying.end(), key) == varying.end())
          varying.push_back(key);
      }
    }
    std::string label = rules.size() > 1 || siblings == 1 ? spec.name : std::string();
    std::string parameters;
    for (const auto& [key, value] : spec.parameters) {
      if (std::find(varying.begin(), varying.end(), key) == varying.end()) continue;
      const auto letter = greek.find(key);
      parameters += (parameters.empty() ? "" : ", ") +
                    (letter == greek.end() ? key : letter->second) + " = " + value;
    }
    if (!parameters.empty()) label += (label.empty() ? "" : " ") + parameters;
    labels.push_back(label);
  }
  // Equal labels (specs differing only in what they leave out) fall back to the specs.
  std::vector<std::string> names = labels;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const bool clash = labels[i].empty() ||
                       std::count(labels.begin(), labels.end(), labels[i]) > 1 ||
                       std::find(taken.begin(), taken.end(), labels[i]) != taken.end();
    if (clash) names[i] = canonical_specs[i];
  }
  return names;
}

std::string variant_label_of(const Study& study, const std::string& wanted,
                             const ShaperRegistry& shapers, const std::string& key) {
  std::vector<std::string> labels;
  for (const StudyConfiguration& c : study.configurations) {
    if (std::find(labels.begin(), labels.end(), c.variant) == labels.end())
      labels.push_back(c.variant);
  }
  if (std::find(labels.begin(), labels.end(), wanted) != labels.end()) return wanted;
  std::string canonical = wanted;
  try {
    canonical = shapers.parse(wanted).canonical_spec();
  } catch (const Error&) {
    // Not a spec of a known rule: it can only have been meant as a label.
  }
  std::vector<std::string> running;
  for (const StudyConfiguration& c : study.configurations) {
    if ((c.shaping == canonical || c.shaping == wanted) &&
        std::find(running.begin(), running.end(), c.variant) == running.end())
      running.push_back(c.variant);
  }
  if (running.size() == 1) return running.front();
  if (running.size() > 1) {
    throw InvalidArgument(invalid_text(
        "", key, wanted, "one variant's label; that shaping spec runs in " + join(running)));
  }
  throw InvalidArgument(invalid_text("", key, wanted, "one of the variants: " + join(labels)));
}

Study read_study_spec(const std::string& path, Registries& registries) {
  std::vector<ResolvedRun> resolved;
  return detail::read_study_spec(path, registries, resolved);
}

Study read_study_spec(const std::string& path, ShaperRegistry& registry) {
  Registries registries = builtin_registries();
  registries.shapers = registry;
  std::vector<ResolvedRun> resolved;
  Study study = detail::read_study_spec(path, registries, resolved);
  registry = registries.shapers;
  return study;
}

Study read_study(const std::string& directory) {
  refuse_file(directory, "a study directory (made by `moshape study SPEC --out DIR`)");
  const std::string path = (fs::path(directory) / "study.yaml").string();
  const YAML::Node root = load(path);
  if (!root.IsMap()) throw ParseError(path, 1, "expected a resolved study (a map of keys)");
  return read_resolved(root, path);
}

std::string trial_path(const std::string& config, std::uint64_t seed) {
  return "trials/" + config + "/seed-" + std::to_string(seed);
}

}  // namespace moshape
