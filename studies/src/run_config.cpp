#include <moshape/studies/run_config.hpp>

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
#include <moshape/algorithms/spea2.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>
#include <moshape/core/version.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/problems/synthetic.hpp>

#include "run_domain.hpp"
#include "yaml_settings.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;

bool one_of(const std::string& value, const std::vector<std::string>& allowed) {
  return std::find(allowed.begin(), allowed.end(), value) != allowed.end();
}

const std::vector<std::string> algorithms = {"nsga2", "spea2"};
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

std::vector<RunField> make_fields() {
  std::vector<RunField> fields;
  fields.push_back(text_field("scenario",
                              "rover scenario YAML (moshape's or the paper authors' format); "
                              "rover runs default to the paper's Table 1: population 75, 10000 "
                              "generations, policy mutation 0.75/0.5, no crossover, and also "
                              "write trajectories.csv",
                              &RunConfig::scenario));
  fields.push_back(text_field("problem",
                              "zdt1, zdt2, zdt3, zdt4, zdt6, dtlz1 ... dtlz7 (without --scenario)",
                              &RunConfig::problem));
  fields.push_back(
      count_field("objectives", "objectives of a DTLZ problem (0 = 3)", &RunConfig::objectives));
  fields.push_back(count_field("variables", "decision variables (0 = the problem's standard count)",
                               &RunConfig::variables));
  fields.push_back(text_field("algorithm", "nsga2 or spea2", &RunConfig::algorithm));
  fields.push_back(count_field("population", "population size (offspring per generation)",
                               &RunConfig::population));
  fields.push_back(
      count_field("archive", "SPEA2 archive size (0 = population)", &RunConfig::archive));
  {
    RunField f;
    f.key = "survival";
    f.help =
        "NSGA-II's truncation of the last front: crowding (Deb et al. 2002, at once) or "
        "pruning-crowding (Kukkonen and Deb 2006: the least crowded one at a time)";
    f.get = [](const RunConfig& c) {
      return std::vector<std::string>{nsga2_survival_name(c.survival)};
    };
    f.set = [](RunConfig& c, const std::vector<std::string>& items, const std::string& name) {
      const std::string& text = single(items, name);
      const std::optional<Nsga2Survival> survival = nsga2_survival_from_name(text);
      if (!survival) {
        throw InvalidArgument(
            invalid_text("", name, text, "one of: " + join(nsga2_survival_names())));
      }
      c.survival = *survival;
    };
    fields.push_back(std::move(f));
  }
  {
    RunField f;
    f.key = "duplicates";
    f.help =
        "NSGA-II's members whose objective vector equals an earlier member's: keep (ranked like "
        "any member, Deb et al. 2002) or last (ranked after every distinct member of the merged "
        "population)";
    f.get = [](const RunConfig& c) {
      return std::vector<std::string>{nsga2_duplicates_name(c.duplicates)};
    };
    f.set = [](RunConfig& c, const std::vector<std::string>& items, const std::string& name) {
      const std::string& text = single(items, name);
      const std::optional<Nsga2Duplicates> duplicates = nsga2_duplicates_from_name(text);
      if (!duplicates) {
        throw InvalidArgument(
            invalid_text("", name, text, "one of: " + join(nsga2_duplicates_names())));
      }
      c.duplicates = *duplicates;
    };
    fields.push_back(std::move(f));
  }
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

// Settings added after runs were recorded: a run.yaml that moshape wrote may lack them (they
// then keep their defaults), and at their defaults they are left out of run_identity(), so the
// runs and studies made before them keep their identities.
bool added_later(const std::string& key) {
  return key == "duplicates";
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
  const std::vector<std::string> problems = synthetic_problem_names();
  std::string lower = problem;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  if (scenario.empty() && !one_of(lower, problems)) {
    return "problem = '" + problem + "' is unknown; expected one of: " + join(problems);
  }
  if (!one_of(algorithm, algorithms)) {
    return "algorithm = '" + algorithm + "' is unknown; expected one of: " + join(algorithms);
  }
  if (algorithm != "nsga2" && survival != Nsga2Survival::crowding) {
    return "survival = '" + nsga2_survival_name(survival) + "' is an nsga2 setting; expected " +
           "survival = 'crowding' (the default) with algorithm = '" + algorithm + "'";
  }
  if (algorithm != "nsga2" && duplicates != Nsga2Duplicates::keep) {
    return "duplicates = '" + nsga2_duplicates_name(duplicates) + "' is an nsga2 setting; " +
           "expected duplicates = 'keep' (the default) with algorithm = '" + algorithm + "'";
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
    yaml << YAML::Key << field.key << YAML::Value;
    if (field.list) {
      yaml << YAML::Flow << field.get(config);
    } else {
      yaml << field.get(config)[0];
    }
  }
  yaml << YAML::EndMap;
  out << yaml.c_str() << '\n';
}

RunConfig read_run_config(const std::string& path) {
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
    for (const std::string& key : run_field_keys()) {
      if (!given.count(key) && !added_later(key)) missing.push_back(key);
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

std::string run_identity(const RunConfig& config, const std::string& scenario_digest) {
  std::string canonical;
  for (const RunField& field : run_fields()) {
    if (!field.identity) continue;
    std::vector<std::string> items = field.get(config);
    if (added_later(field.key) && items == field.get(RunConfig{})) continue;
    // The scenario counts by its content, not by where it lies.
    if (field.key == "scenario" && !config.scenario.empty()) items = {scenario_digest};
    canonical += field.key + "=";
    for (const std::string& item : items)
      canonical += std::to_string(item.size()) + ":" + item + ";";
    canonical += "\n";
  }
  return uuid_hex(canonical).substr(0, 16);
}

Problem make_run_problem(const RunConfig& config) {
  const std::string text =
      config.scenario.empty() ? std::string() : detail::read_text_file(config.scenario);
  return detail::run_domain_of(config).make_problem(config, text);
}

namespace {

VariationSettings variation_of(const RunConfig& config, const Problem& problem) {
  VariationSettings variation;
  if (config.crossover == "none") {
    variation.crossover = nullptr;
  } else if (config.crossover == "sbx-per-agent") {
    const std::vector<IndexRange> blocks = detail::run_domain_of(config).agent_blocks(problem);
    if (blocks.empty()) {
      throw InvalidArgument(
          "crossover = 'sbx-per-agent' needs a multi-agent problem (a rover "
          "scenario, --scenario)");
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

std::unique_ptr<Algorithm> make_run_algorithm(const RunConfig& config, const Problem& problem) {
  config.validate();
  std::optional<RefinementSettings> refinement;
  if (!config.refine.empty()) {
    RefinementSettings settings = parse_refinement_spec(config.refine);
    if (settings.every > 0) refinement = settings;  // every = 0: refined after the run
  }
  if (config.algorithm == "spea2") {
    Spea2Settings settings;
    settings.population = config.population;
    settings.archive = config.archive;
    settings.threads = config.threads;
    settings.variation = variation_of(config, problem);
    settings.refinement = refinement;
    return std::make_unique<Spea2>(settings);
  }
  Nsga2Settings settings;
  settings.population = config.population;
  settings.threads = config.threads;
  settings.variation = variation_of(config, problem);
  settings.refinement = refinement;
  settings.survival = config.survival;
  settings.duplicates = config.duplicates;
  return std::make_unique<Nsga2>(settings);
}

}  // namespace moshape
