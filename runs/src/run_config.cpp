#include <moshape/runs/run_config.hpp>

#include <yaml-cpp/yaml.h>

#include <boost/uuid/name_generator_sha1.hpp>
#include <boost/uuid/uuid_io.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/refinement.hpp>
#include <moshape/algorithms/registry.hpp>
#include <moshape/algorithms/variation.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/paths.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>
#include <moshape/core/version.hpp>
#include <moshape/problems/rover/rover.hpp>

#include <moshape/runs/yaml_settings.hpp>
#include "run_specs.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;

bool one_of(const std::string& value, const std::vector<std::string>& allowed) {
  return std::find(allowed.begin(), allowed.end(), value) != allowed.end();
}

const std::vector<std::string> crossovers = {"sbx", "none", "sbx-per-agent"};
const std::vector<std::string> mutations = {"polynomial", "policy"};

// --- Text conversions of the table: each names the setting as its caller calls it. ---

std::uint64_t unsigned_from(const std::string& text, const std::string& name,
                            std::uint64_t maximum) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || value > maximum) {
    throw InvalidArgument(
        invalid_text("", name, text, "an integer in [0, " + std::to_string(maximum) + "]"));
  }
  return value;
}

double real_from(const std::string& text, const std::string& name) {
  double value = 0.0;
  const char* first = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(first, end, value);
  if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value)) {
    throw InvalidArgument(invalid_text("", name, text, "a finite number"));
  }
  return value;
}

const std::string& single(const std::vector<std::string>& items, const std::string& name) {
  if (items.size() != 1) {
    throw InvalidArgument(name + " has " + std::to_string(items.size()) + " values; expected one");
  }
  return items[0];
}

template <class Field>
RunField count_field(std::string key, std::string help, Field RunConfig::*field,
                     bool identity = true) {
  RunField f;
  f.key = key;
  f.help = std::move(help);
  f.identity = identity;
  f.get = [field](const RunConfig& c) {
    return std::vector<std::string>{std::to_string(c.*field)};
  };
  f.set = [field](RunConfig& c, const std::vector<std::string>& items, const std::string& name) {
    c.*field = static_cast<Field>(
        unsigned_from(single(items, name), name, std::numeric_limits<Field>::max()));
  };
  return f;
}

RunField real_field(std::string key, std::string help, double RunConfig::*field) {
  RunField f;
  f.key = std::move(key);
  f.help = std::move(help);
  f.get = [field](const RunConfig& c) { return std::vector<std::string>{shortest_text(c.*field)}; };
  f.set = [field](RunConfig& c, const std::vector<std::string>& items, const std::string& name) {
    c.*field = real_from(single(items, name), name);
  };
  return f;
}

RunField text_field(std::string key, std::string help, std::string RunConfig::*field) {
  RunField f;
  f.key = std::move(key);
  f.help = std::move(help);
  f.get = [field](const RunConfig& c) { return std::vector<std::string>{c.*field}; };
  f.set = [field](RunConfig& c, const std::vector<std::string>& items, const std::string& name) {
    c.*field = single(items, name);
  };
  return f;
}

// An algorithm parameter that earlier versions kept as a run setting: read into
// algorithm_settings (checked against `accepts` so a file's line is named), never written.
RunField legacy_field(std::string key, std::string help,
                      std::function<bool(const std::string&)> accepts, std::string rule) {
  RunField f;
  f.key = key;
  f.help = std::move(help);
  f.legacy = true;
  f.get = [key](const RunConfig& c) {
    const auto found = c.algorithm_settings.find(key);
    return std::vector<std::string>{found == c.algorithm_settings.end() ? "" : found->second};
  };
  f.set = [key, accepts, rule](RunConfig& c, const std::vector<std::string>& items,
                               const std::string& name) {
    const std::string& text = single(items, name);
    if (!accepts(text)) throw InvalidArgument(invalid_text("", name, text, rule));
    c.algorithm_settings[key] = text;
  };
  return f;
}

std::vector<RunField> make_fields() {
  std::vector<RunField> fields;
  fields.push_back(text_field("scenario",
                              "rover scenario YAML (moshape's or the paper authors' format); "
                              "rover runs default to the paper's Table 1: population 75, 10000 "
                              "generations, policy mutation 0.75/0.5, no crossover, and also "
                              "write trajectories.csv",
                              &RunConfig::scenario));
  fields.push_back(text_field("problem",
                              "problem spec without --scenario: zdt1 ... zdt6, dtlz1 ... dtlz7 or "
                              "a plug-in's, with parameters such as dtlz2:objectives=3 (see "
                              "`moshape problems`)",
                              &RunConfig::problem));
  fields.push_back(
      count_field("objectives", "objectives of a DTLZ problem (0 = 3)", &RunConfig::objectives));
  fields.push_back(count_field("variables", "decision variables (0 = the problem's standard count)",
                               &RunConfig::variables));
  fields.push_back(text_field("algorithm",
                              "algorithm spec: nsga2, spea2 or a plug-in's, with parameters such "
                              "as nsga2:survival=pruning-crowding or spea2:archive=50 (see "
                              "`moshape algorithms`)",
                              &RunConfig::algorithm));
  fields.push_back(count_field("population", "population size (offspring per generation)",
                               &RunConfig::population));
  fields.push_back(legacy_field(
      "archive", "SPEA2 archive size, as spea2:archive= (0 = population)",
      [](const std::string& text) {
        return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos &&
               text.size() < 10;
      },
      "an integer in [0, 999999999]"));
  fields.push_back(legacy_field(
      "survival",
      "NSGA-II's truncation of the last front, as nsga2:survival= (crowding or pruning-crowding)",
      [](const std::string& text) { return nsga2_survival_from_name(text).has_value(); },
      "one of: " + join(nsga2_survival_names())));
  fields.push_back(legacy_field(
      "duplicates",
      "NSGA-II's members whose objective vector equals an earlier member's, as "
      "nsga2:duplicates= (keep or last)",
      [](const std::string& text) { return nsga2_duplicates_from_name(text).has_value(); },
      "one of: " + join(nsga2_duplicates_names())));
  fields.push_back(count_field("generations", "generations after the initial population",
                               &RunConfig::generations));
  fields.push_back(count_field("evaluations",
                               "evaluation budget (0 = none); given alone on the command line it "
                               "replaces the default generation limit",
                               &RunConfig::evaluations));
  fields.push_back(text_field(
      "crossover", "sbx, none, or sbx-per-agent (rover: SBX on each rover's policy as a block)",
      &RunConfig::crossover));
  fields.push_back(real_field("crossover_probability", "SBX: chance a pair is recombined",
                              &RunConfig::crossover_probability));
  fields.push_back(
      real_field("crossover_eta", "SBX distribution index", &RunConfig::crossover_eta));
  fields.push_back(text_field(
      "mutation",
      "polynomial, or policy (the paper's: uniform noise in +-scale with probability rate)",
      &RunConfig::mutation));
  fields.push_back(real_field("mutation_probability",
                              "polynomial: per-variable probability (0 = 1/n)",
                              &RunConfig::mutation_probability));
  fields.push_back(
      real_field("mutation_eta", "polynomial distribution index", &RunConfig::mutation_eta));
  fields.push_back(
      real_field("mutation_rate", "policy: per-parameter probability", &RunConfig::mutation_rate));
  fields.push_back(
      real_field("mutation_scale", "policy: noise half-width", &RunConfig::mutation_scale));
  fields.push_back(text_field(
      "shaping",
      "fitness-shaping rule spec, e.g. entropy-bonus:beta=0.05,k=5 (see `moshape shapers`)",
      &RunConfig::shaping));
  fields.push_back(text_field(
      "refine",
      "NLopt refinement of front members: bobyqa:members=10,budget=200 (after the run) or "
      "bobyqa:every=25,members=5,budget=100 (inside); algorithms bobyqa, sbplx, neldermead, "
      "cobyla or any NLopt LN_*/LD_* name; parameters every, members, budget, rho, step, "
      "objectives=raw|shaped; refinement evaluations count in the budget",
      &RunConfig::refine));
  fields.push_back(text_field("descriptor",
                              "behaviour descriptor an archive algorithm (mome) keys its cells on, "
                              "one the problem offers (`moshape problems`); empty = the first",
                              &RunConfig::descriptor));
  {
    RunField f;
    f.key = "plugins";
    f.flag = "plugin";
    f.help = "shared library adding shaping rules (repeatable)";
    f.list = true;
    // Where a plug-in lies does not change results; the shaping spec names its rule.
    f.identity = false;
    f.get = [](const RunConfig& c) { return c.plugins; };
    f.set = [](RunConfig& c, const std::vector<std::string>& items, const std::string&) {
      c.plugins = items;
    };
    fields.push_back(std::move(f));
  }
  fields.push_back(count_field("seed", "random seed", &RunConfig::seed));
  fields.push_back(count_field("threads",
                               "evaluation threads (0 = all); results do not depend on it",
                               &RunConfig::threads, false));
  fields.push_back(count_field("checkpoint_every",
                               "save the whole run to DIR.checkpoint every N generations (0 = "
                               "only when interrupted); the same command resumes from it; "
                               "results do not depend on it",
                               &RunConfig::checkpoint_every, false));
  {
    RunField f;
    f.key = "reference_point";
    f.flag = "reference";
    f.help = "hypervolume reference point in the problem's sense (default: the problem's)";
    f.list = true;
    f.get = [](const RunConfig& c) {
      std::vector<std::string> texts;
      for (double value : c.reference_point)
        texts.push_back(shortest_text(value));
      return texts;
    };
    f.set = [](RunConfig& c, const std::vector<std::string>& items, const std::string& name) {
      std::vector<double> values;
      for (const std::string& item : items)
        values.push_back(real_from(item, name));
      c.reference_point = std::move(values);
    };
    fields.push_back(std::move(f));
  }
  for (RunField& field : fields) {
    if (field.flag.empty()) {
      field.flag = field.key;
      std::replace(field.flag.begin(), field.flag.end(), '_', '-');
    }
  }
  return fields;
}

// Settings added after runs were recorded: at their defaults they are left out of
// run_identity(), so the runs and studies made before them keep their identities, and a
// run.yaml that moshape wrote before them is complete without them.
// Settings added after identities were first recorded, each with the value that stood for it
// before it existed: at that value it stays out of identities, and files from before may lack it.
const std::map<std::string, std::string>& added_later_defaults() {
  static const std::map<std::string, std::string> defaults = {
      {"duplicates", "keep"}, {"checkpoint_every", "0"}, {"descriptor", ""}};
  return defaults;
}

bool added_later(const std::string& key) {
  return added_later_defaults().count(key) > 0;
}

// The values the legacy settings had when they were settings of every run: an algorithm that
// does not take one stands at this value in the identity (and in files of those versions).
const std::map<std::string, std::string>& legacy_defaults() {
  static const std::map<std::string, std::string> defaults = {
      {"archive", "0"}, {"survival", "crowding"}, {"duplicates", "keep"}};
  return defaults;
}

// run.yaml keys that record the run rather than set it.
constexpr const char* version_key = "moshape_version";
constexpr const char* identity_key = "identity";
constexpr const char* digest_key = "scenario_digest";

std::string scalar_text(const YAML::Node& node, const std::string& source, const std::string& key) {
  if (!node.IsScalar()) {
    throw ParseError(source, node.Mark().line + 1, "key '" + key + "': expected a single value");
  }
  return node.Scalar();
}

// A relative path in a file is relative to that file's folder.
std::string relative_to(const std::string& path, const std::string& file) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return fs::absolute(fs::path(file).parent_path() / path).lexically_normal().string();
}

std::string uuid_hex(const std::string& bytes) {
  // A fixed namespace: the digest is a function of the bytes alone.
  static const boost::uuids::uuid space =
      boost::uuids::name_generator_sha1(boost::uuids::uuid{})("moshape");
  const boost::uuids::uuid id = boost::uuids::name_generator_sha1(space)(bytes);
  std::string text = boost::uuids::to_string(id);
  text.erase(std::remove(text.begin(), text.end(), '-'), text.end());
  return text;
}

}  // namespace

namespace detail {

std::string yaml_key(const YAML::Node& key, const std::string& source) {
  if (!key.IsScalar()) {
    throw ParseError(source, key.Mark().line + 1, "expected a key (a name), got a list or map");
  }
  return key.Scalar();
}

void apply_run_setting(RunConfig& config, const std::string& key, const YAML::Node& value,
                       const std::string& source) {
  const RunField* field = find_run_field(key);
  if (field == nullptr) {
    throw ParseError(
        source, value.Mark().line + 1,
        "key '" + key + "': unknown setting; expected one of: " + join(run_field_keys()));
  }
  std::vector<std::string> items;
  if (field->list) {
    if (!value.IsSequence() && !value.IsNull()) {
      throw ParseError(source, value.Mark().line + 1, "key '" + key + "': expected a list");
    }
    for (const YAML::Node& item : value)
      items.push_back(scalar_text(item, source, key));
  } else {
    items.push_back(scalar_text(value, source, key));
  }
  try {
    field->set(config, items, key);
  } catch (const InvalidArgument& error) {
    throw ParseError(source, value.Mark().line + 1, error.what());
  }
}

}  // namespace detail

const std::vector<RunField>& run_fields() {
  static const std::vector<RunField> fields = make_fields();
  return fields;
}

const RunField* find_run_field(const std::string& key) {
  for (const RunField& field : run_fields()) {
    if (field.key == key) return &field;
  }
  return nullptr;
}

std::vector<std::string> run_field_keys() {
  std::vector<std::string> keys;
  for (const RunField& field : run_fields())
    keys.push_back(field.key);
  return keys;
}

RunConfig RunConfig::rover_defaults(const std::string& scenario) {
  RunConfig config;
  config.scenario = scenario;
  config.problem = "rover";
  config.population = rover::rover_defaults.population;
  config.generations = rover::rover_defaults.generations;
  config.crossover = "none";
  config.mutation = "policy";
  config.mutation_rate = rover::rover_defaults.mutation_rate;
  config.mutation_scale = rover::rover_defaults.mutation_scale;
  return config;
}

std::string RunConfig::validation_error() const {
  // Names are checked against the registries when the run is resolved (plug-ins add to them);
  // here only the grammar of the specs.
  for (const auto& [key, spec] : {std::pair<const char*, const std::string*>{"problem", &problem},
                                  {"algorithm", &algorithm}}) {
    if (!scenario.empty() && std::string(key) == "problem") continue;
    try {
      parse_spec(*spec, std::string(key) + " spec");
    } catch (const InvalidArgument& error) {
      return error.what();
    }
  }
  if (generations == 0 && evaluations == 0) {
    return "generations = 0 and evaluations = 0; expected a limit: generations >= 1 or "
           "evaluations >= 1";
  }
  if (!one_of(crossover, crossovers)) {
    return "crossover = '" + crossover + "' is unknown; expected one of: " + join(crossovers);
  }
  if (!one_of(mutation, mutations)) {
    return "mutation = '" + mutation + "' is unknown; expected one of: " + join(mutations);
  }
  if (mutation_probability < 0 || mutation_probability > 1) {
    return invalid_field("", "mutation_probability", mutation_probability,
                         "a value in [0, 1] (0 = 1/n)");
  }
  if (shaping.empty()) return "shaping is empty; expected a rule spec such as 'none'";
  if (!refine.empty()) {
    try {
      parse_refinement_spec(refine);
    } catch (const InvalidArgument& error) {
      return std::string("refine: ") + error.what();
    }
  }
  for (double value : reference_point) {
    if (!std::isfinite(value)) return "reference_point has a non-finite value; expected numbers";
  }
  return "";
}

void RunConfig::validate() const {
  if (const std::string why = validation_error(); !why.empty()) throw InvalidArgument(why);
}

void write_run_config(std::ostream& out, const RunConfig& config, const RunRecord& record) {
  YAML::Emitter yaml;
  yaml << YAML::Comment("moshape run configuration: `moshape run --config run.yaml` repeats it");
  yaml << YAML::BeginMap;
  if (!record.moshape_version.empty()) {
    yaml << YAML::Key << version_key << YAML::Value << record.moshape_version;
  }
  if (!record.identity.empty()) yaml << YAML::Key << identity_key << YAML::Value << record.identity;
  if (!record.scenario_digest.empty()) {
    yaml << YAML::Key << digest_key << YAML::Value << record.scenario_digest;
  }
  for (const RunField& field : run_fields()) {
    if (field.legacy) continue;  // the algorithm spec holds it
    yaml << YAML::Key << field.key << YAML::Value;
    if (field.list) {
      yaml << YAML::Flow << field.get(config);
    } else {
      yaml << field.get(config)[0];
    }
    // 0 is "the problem's own count"; a scenario fixes both, so say so beside the 0.
    const bool sized_by_scenario = (field.key == "objectives" || field.key == "variables") &&
                                   !config.scenario.empty() && field.get(config)[0] == "0";
    if (sized_by_scenario) yaml << YAML::Comment("fixed by the scenario");
  }
  yaml << YAML::EndMap;
  out << yaml.c_str() << '\n';
}

RunConfig read_run_config(const std::string& path) {
  refuse_directory(path, "a run configuration file (run.yaml)");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InvalidArgument(path + ": cannot open file for reading");
  } catch (const YAML::Exception& error) {
    throw ParseError(path, error.mark.line + 1, "not valid YAML: " + error.msg);
  }
  if (!root.IsMap()) throw ParseError(path, 1, "expected a map of run settings (key: value)");
  RunConfig config;
  std::set<std::string> given;
  bool written_by_moshape = false;
  std::string digest;
  for (const auto& entry : root) {
    const std::string key = detail::yaml_key(entry.first, path);
    if (key == version_key) {
      written_by_moshape = true;
    } else if (key == identity_key) {
      // Recomputed from the settings: an edited file gets the identity of what it now says.
    } else if (key == digest_key) {
      digest = scalar_text(entry.second, path, key);
    } else {
      detail::apply_run_setting(config, key, entry.second, path);
      if (!given.insert(key).second) {
        throw ParseError(path, entry.first.Mark().line + 1, "key '" + key + "' is given twice");
      }
    }
  }
  if (written_by_moshape) {
    std::vector<std::string> missing;
    for (const RunField& field : run_fields()) {
      if (!given.count(field.key) && !field.legacy && !added_later(field.key))
        missing.push_back(field.key);
    }
    if (!missing.empty()) {
      throw ParseError(path, 1,
                       "written by moshape (it has moshape_version) but incomplete: missing " +
                           join(missing) +
                           "; a cut file cannot be repeated (remove moshape_version to use a "
                           "partial configuration written by hand)");
    }
  }
  config.scenario = relative_to(config.scenario, path);
  for (std::string& plugin : config.plugins)
    plugin = relative_to(plugin, path);
  if (!digest.empty() && !config.scenario.empty()) {
    const std::string now = file_digest(config.scenario);
    if (now != digest) {
      throw InvalidArgument(path + ": scenario '" + config.scenario +
                            "' has changed since the run (" + digest_key + " " + digest + ", now " +
                            now + "); expected the file the run used");
    }
  }
  if (const std::string why = config.validation_error(); !why.empty()) {
    throw InvalidArgument(path + ": " + why);
  }
  const std::string clash =
      spec_setting_conflict(config, std::vector<std::string>(given.begin(), given.end()));
  if (!clash.empty()) throw InvalidArgument(path + ": " + clash);
  return config;
}

namespace detail {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidArgument(path + ": cannot open file for reading");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw InvalidArgument(path + ": cannot read file");
  return bytes.str();
}

std::string text_digest(const std::string& bytes) {
  return uuid_hex(bytes);
}

}  // namespace detail

std::string file_digest(const std::string& path) {
  return detail::text_digest(detail::read_text_file(path));
}

std::string run_identity(const RunConfig& config) {
  return run_identity(config, config.scenario.empty() ? "" : file_digest(config.scenario));
}

namespace {

// The algorithm as identities always named it: the spec's name and the parameters that were
// never run settings ("nsga2", "random-search:sigma=0.1"), and the legacy settings' values
// (from the spec, or from algorithm_settings, or the value they had as settings of their own).
struct AlgorithmIdentity {
  std::string spec;
  std::map<std::string, std::string> legacy;
};

AlgorithmIdentity algorithm_identity(const RunConfig& config) {
  AlgorithmIdentity identity;
  identity.legacy = legacy_defaults();
  for (const auto& [key, value] : config.algorithm_settings)
    identity.legacy[key] = value;
  const ParsedSpec parsed = parse_spec(config.algorithm, "algorithm spec");
  identity.spec = parsed.name;
  bool first = true;
  for (const auto& [key, value] : parsed.parameters) {
    if (legacy_defaults().count(key)) {
      identity.legacy[key] = value;
    } else {
      identity.spec += (first ? ":" : ",") + key + "=" + value;
      first = false;
    }
  }
  return identity;
}

}  // namespace

std::string run_identity(const RunConfig& config, const std::string& scenario_digest) {
  const AlgorithmIdentity algorithm = algorithm_identity(config);
  std::string canonical;
  for (const RunField& field : run_fields()) {
    if (!field.identity) continue;
    std::vector<std::string> items = field.get(config);
    if (field.key == "algorithm") items = {algorithm.spec};
    if (field.legacy) items = {algorithm.legacy.at(field.key)};
    if (added_later(field.key) &&
        items == std::vector<std::string>{added_later_defaults().at(field.key)})
      continue;
    // The scenario counts by its content, not by where it lies.
    if (field.key == "scenario" && !config.scenario.empty()) items = {scenario_digest};
    canonical += field.key + "=";
    for (const std::string& item : items)
      canonical += std::to_string(item.size()) + ":" + item + ";";
    canonical += "\n";
  }
  return uuid_hex(canonical).substr(0, 16);
}

const ProblemDomain& run_problem_domain(const RunConfig& config, const ProblemRegistry& problems) {
  if (config.scenario.empty()) {
    return problems.domain(parse_spec(config.problem, "problem spec").name);
  }
  // A scenario is read by the domain the spec names when that domain reads files, else by the
  // rover domain (run.yaml files written by hand may name a scenario and no problem).
  const ParsedSpec parsed = parse_spec(config.problem, "problem spec");
  if (problems.contains(parsed.name) && problems.domain(parsed.name).reads_file) {
    return problems.domain(parsed.name);
  }
  return problems.domain("rover");
}

namespace detail {

bool spec_names_domain(const RunConfig& config, const ProblemRegistry& problems) {
  if (config.scenario.empty()) return true;
  const std::string named = parse_spec(config.problem, "problem spec").name;
  return problems.contains(named) && problems.domain(named).reads_file;
}

void fold_problem_spec(RunConfig& config, const ProblemRegistry& problems) {
  if (!spec_names_domain(config, problems)) return;  // the spec text stays as given
  ParameterValues values = problems.parse(config.problem);
  const ParsedSpec given = parse_spec(config.problem, "problem spec");
  std::vector<std::string> sizes;
  for (const auto& [key, field] :
       {std::pair<const char*, std::size_t RunConfig::*>{"objectives", &RunConfig::objectives},
        {"variables", &RunConfig::variables}}) {
    if (!values.has(key)) continue;
    sizes.push_back(key);
    const std::string wanted = key;
    const bool in_spec = std::any_of(given.parameters.begin(), given.parameters.end(),
                                     [&](const auto& item) { return item.first == wanted; });
    if (in_spec) config.*field = static_cast<std::size_t>(values.integer(key));
  }
  config.problem = values.canonical_spec(sizes);
}

}  // namespace detail

Problem make_run_problem(const RunConfig& given, const ProblemRegistry& problems) {
  RunConfig config = given;
  detail::fold_problem_spec(config, problems);
  const ProblemDomain& domain = run_problem_domain(config, problems);
  const std::string text =
      config.scenario.empty() ? std::string() : detail::read_text_file(config.scenario);
  ParameterValues values =
      problems.parse(detail::spec_names_domain(config, problems) ? config.problem : domain.name);
  // The sizes are run settings of their own, which a spec's `objectives=` was moved into.
  for (const auto& [key, value] :
       {std::pair<const char*, std::size_t>{"objectives", config.objectives},
        {"variables", config.variables}}) {
    if (values.has(key)) {
      if (value != 0) values = values.with(key, std::to_string(value));  // 0: the spec's own
    } else if (value != 0) {
      throw InvalidArgument(invalid_field(
          "", key, value,
          "0: problem '" + domain.name + "' takes no " + std::string(key) + " parameter"));
    }
  }
  return domain.make(ProblemSource{values, config.scenario, text});
}

Problem make_run_problem(const RunConfig& config) {
  return make_run_problem(config, builtin_problem_registry());
}

std::string spec_setting_conflict(const RunConfig& config, const std::vector<std::string>& given) {
  const auto was_given = [&](const std::string& key) {
    return std::find(given.begin(), given.end(), key) != given.end();
  };
  const auto clash = [&](const std::string& kind, const std::string& spec,
                         const std::vector<std::string>& keys) -> std::string {
    ParsedSpec parsed;
    try {
      parsed = parse_spec(spec, kind + " spec");
    } catch (const InvalidArgument&) {
      return "";  // validation names a broken spec
    }
    for (const auto& [key, value] : parsed.parameters) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end() || !was_given(key)) continue;
      const RunField* field = find_run_field(key);
      return kind + " '" + spec + "' and " + key + " = " + field->get(config)[0] + " both set " +
             key + "; give one of them";
    }
    return "";
  };
  if (std::string why = clash("algorithm", config.algorithm, {"population"}); !why.empty())
    return why;
  return clash("problem", config.problem, {"objectives", "variables"});
}

namespace {

VariationSettings variation_of(const RunConfig& config, const Problem& problem,
                               const ProblemDomain& domain) {
  VariationSettings variation;
  if (config.crossover == "none") {
    variation.crossover = nullptr;
  } else if (config.crossover == "sbx-per-agent") {
    const std::vector<IndexRange> blocks =
        domain.agent_blocks ? domain.agent_blocks(problem) : std::vector<IndexRange>{};
    if (blocks.empty()) {
      throw InvalidArgument(
          "crossover = 'sbx-per-agent' needs a multi-agent problem (a rover "
          "scenario, --scenario); problem '" +
          domain.name + "' has no agent blocks");
    }
    variation.crossover = std::make_shared<BlockSbxCrossover>(
        blocks, SbxSettings{config.crossover_probability, config.crossover_eta});
  } else {
    variation.crossover = std::make_shared<SbxCrossover>(
        SbxSettings{config.crossover_probability, config.crossover_eta});
  }
  if (config.mutation == "policy") {
    variation.mutation = std::make_shared<PolicyMutation>(
        PolicyMutationSettings{config.mutation_rate, config.mutation_scale});
  } else {
    PolynomialMutationSettings settings;
    if (config.mutation_probability > 0) settings.probability = config.mutation_probability;
    settings.eta = config.mutation_eta;
    variation.mutation = std::make_shared<PolynomialMutation>(settings);
  }
  return variation;
}

}  // namespace

namespace detail {

AlgorithmContext algorithm_context(const RunConfig& config, const Problem& problem,
                                   const ProblemDomain& domain) {
  AlgorithmContext context;
  context.population = config.population;
  context.threads = config.threads;
  context.objectives = problem.objective_count();
  context.variation = variation_of(config, problem, domain);
  if (!config.refine.empty()) {
    RefinementSettings settings = parse_refinement_spec(config.refine);
    if (settings.every > 0) context.refinement = settings;  // every = 0: refined after the run
  }
  return context;
}

void attach_descriptor(RunConfig& config, AlgorithmContext& context,
                       const AlgorithmRegistry& algorithms, const Problem& problem,
                       const ProblemDomain& domain) {
  const AlgorithmType& type = algorithms.type(parse_spec(config.algorithm, "algorithm spec").name);
  if (!type.uses_descriptor) {
    config.descriptor.clear();
    return;
  }
  const std::vector<BehaviourDescriptor> offered =
      domain.descriptors ? domain.descriptors(problem) : std::vector<BehaviourDescriptor>{};
  if (offered.empty()) {
    throw InvalidArgument("algorithm '" + type.name + "' keys on a behaviour descriptor, but " +
                          "problem '" + domain.name + "' offers none; expected a problem with " +
                          "descriptors (`moshape problems` lists them)");
  }
  std::vector<std::string> names;
  for (const BehaviourDescriptor& d : offered) {
    names.push_back(d.name);
    if (config.descriptor.empty() || d.name == config.descriptor) {
      d.validate();
      context.descriptor = d;
      config.descriptor = d.name;
      return;
    }
  }
  throw InvalidArgument(invalid_text("", "descriptor", config.descriptor,
                                     "one problem '" + domain.name + "' offers: " + join(names)));
}

std::string fold_algorithm_spec(RunConfig& config, const AlgorithmRegistry& algorithms,
                                const AlgorithmContext& context) {
  const ParsedSpec parsed = parse_spec(config.algorithm, "algorithm spec");
  const AlgorithmType& type = algorithms.type(parsed.name);
  std::string spec = parsed.name;
  bool first = true;
  const auto append = [&](const std::string& key, const std::string& value) {
    spec += (first ? ":" : ",") + key + "=" + value;
    first = false;
  };
  for (const auto& [key, value] : parsed.parameters) {
    if (key == "population") {
      config.population = static_cast<std::size_t>(
          unsigned_from(value, "algorithm '" + config.algorithm + "': population",
                        std::numeric_limits<std::size_t>::max()));
      continue;
    }
    if (config.algorithm_settings.count(key)) {
      throw InvalidArgument("algorithm '" + config.algorithm + "' and " + key + " = " +
                            config.algorithm_settings.at(key) + " both set " + key +
                            "; give one of them");
    }
    append(key, value);
  }
  const auto declares = [&](const std::string& key) {
    return std::any_of(type.parameters.begin(), type.parameters.end(),
                       [&](const ParameterSpec& p) { return p.name == key; });
  };
  for (const auto& [key, value] : config.algorithm_settings) {
    if (declares(key)) {
      append(key, value);
    } else if (legacy_defaults().count(key) && legacy_defaults().at(key) != value) {
      throw InvalidArgument(key + " = '" + value + "' is not a parameter of algorithm '" +
                            type.name + "'; expected " + key + " = '" + legacy_defaults().at(key) +
                            "' (the default) with algorithm = '" + type.name + "'");
    }
  }
  config.algorithm_settings.clear();
  AlgorithmContext sized = context;
  sized.population = config.population;
  config.algorithm = algorithms.canonical_spec(spec, sized);
  return config.algorithm;
}

}  // namespace detail

std::unique_ptr<Algorithm> make_run_algorithm(const RunConfig& given, const Problem& problem,
                                              const Registries& registries) {
  given.validate();
  RunConfig config = given;
  const ProblemDomain& domain = run_problem_domain(config, registries.problems);
  AlgorithmContext context = detail::algorithm_context(config, problem, domain);
  detail::fold_algorithm_spec(config, registries.algorithms, context);
  detail::attach_descriptor(config, context, registries.algorithms, problem, domain);
  context.population = config.population;
  return registries.algorithms.make(config.algorithm, context);
}

std::unique_ptr<Algorithm> make_run_algorithm(const RunConfig& config, const Problem& problem) {
  return make_run_algorithm(config, problem, builtin_registries());
}

}  // namespace moshape
