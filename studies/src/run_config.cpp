#include <moshape/studies/run_config.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <ostream>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/refinement.hpp>
#include <moshape/algorithms/spea2.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/problems/synthetic.hpp>

namespace moshape {
namespace {

bool one_of(const std::string& value, const std::vector<std::string>& allowed) {
  return std::find(allowed.begin(), allowed.end(), value) != allowed.end();
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items)
    text += (text.empty() ? "" : ", ") + item;
  return text;
}

const std::vector<std::string> algorithms = {"nsga2", "spea2"};
const std::vector<std::string> crossovers = {"sbx", "none", "sbx-per-agent"};
const std::vector<std::string> mutations = {"polynomial", "policy"};

VariationSettings variation_of(const RunConfig& config, const Problem& problem) {
  VariationSettings variation;
  if (config.crossover == "none") {
    variation.crossover = nullptr;
  } else if (config.crossover == "sbx-per-agent") {
    const auto* rover = problem.extract<rover::RoverProblem>();
    if (rover == nullptr) {
      throw InvalidArgument("crossover = 'sbx-per-agent' needs a rover scenario (--scenario)");
    }
    std::vector<IndexRange> blocks;
    for (const auto& [begin, end] : rover->agent_blocks())
      blocks.push_back({begin, end});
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

// --- YAML reading: one setter per key, each converting and naming what it expected. ---

struct YamlSource {
  std::string path;
  std::string where(const YAML::Node& node, const std::string& key) const {
    return path + ":" + std::to_string(node.Mark().line + 1) + ": key '" + key + "': ";
  }
};

template <class T>
T scalar_as(const YAML::Node& node, const std::string& key, const YamlSource& source,
            const char* expected) {
  if (!node.IsScalar()) throw Error(source.where(node, key) + "expected " + expected);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw Error(source.where(node, key) + "expected " + expected + ", got '" + node.Scalar() + "'");
  }
}

std::size_t count_of(const YAML::Node& node, const std::string& key, const YamlSource& source) {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
    throw Error(source.where(node, key) + "expected a non-negative integer, got '" + text + "'");
  }
  return scalar_as<std::size_t>(node, key, source, "a non-negative integer");
}

using Setter =
    std::function<void(RunConfig&, const YAML::Node&, const std::string&, const YamlSource&)>;

template <class Field>
Setter count_field(Field RunConfig::*field) {
  return [field](RunConfig& c, const YAML::Node& n, const std::string& k, const YamlSource& s) {
    c.*field = count_of(n, k, s);
  };
}
Setter real_field(double RunConfig::*field) {
  return [field](RunConfig& c, const YAML::Node& n, const std::string& k, const YamlSource& s) {
    c.*field = scalar_as<double>(n, k, s, "a number");
  };
}
Setter text_field(std::string RunConfig::*field) {
  return [field](RunConfig& c, const YAML::Node& n, const std::string& k, const YamlSource& s) {
    c.*field = scalar_as<std::string>(n, k, s, "a string");
  };
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"scenario", text_field(&RunConfig::scenario)},
      {"problem", text_field(&RunConfig::problem)},
      {"refine", text_field(&RunConfig::refine)},
      {"objectives", count_field(&RunConfig::objectives)},
      {"variables", count_field(&RunConfig::variables)},
      {"algorithm", text_field(&RunConfig::algorithm)},
      {"population", count_field(&RunConfig::population)},
      {"archive", count_field(&RunConfig::archive)},
      {"survival",
       [](RunConfig& c, const YAML::Node& n, const std::string& k, const YamlSource& s) {
         const std::string name = scalar_as<std::string>(n, k, s, "a string");
         const std::optional<Nsga2Survival> survival = nsga2_survival_from_name(name);
         if (!survival) {
           throw Error(s.where(n, k) + "'" + name +
                       "' is unknown; expected one of: " + join(nsga2_survival_names()));
         }
         c.survival = *survival;
       }},
      {"generations", count_field(&RunConfig::generations)},
      {"evaluations", count_field(&RunConfig::evaluations)},
      {"crossover", text_field(&RunConfig::crossover)},
      {"crossover_probability", real_field(&RunConfig::crossover_probability)},
      {"crossover_eta", real_field(&RunConfig::crossover_eta)},
      {"mutation", text_field(&RunConfig::mutation)},
      {"mutation_probability", real_field(&RunConfig::mutation_probability)},
      {"mutation_eta", real_field(&RunConfig::mutation_eta)},
      {"mutation_rate", real_field(&RunConfig::mutation_rate)},
      {"mutation_scale", real_field(&RunConfig::mutation_scale)},
      {"shaping", text_field(&RunConfig::shaping)},
      {"seed", count_field(&RunConfig::seed)},
      {"threads", count_field(&RunConfig::threads)},
      {"plugins",
       [](RunConfig& c, const YAML::Node& n, const std::string& k, const YamlSource& s) {
         if (!n.IsSequence()) throw Error(s.where(n, k) + "expected a list of plug-in paths");
         c.plugins.clear();
         for (const YAML::Node& item : n)
           c.plugins.push_back(scalar_as<std::string>(item, k, s, "a path"));
       }},
      {"reference_point",
       [](RunConfig& c, const YAML::Node& n, const std::string& k, const YamlSource& s) {
         if (!n.IsSequence()) throw Error(s.where(n, k) + "expected a list of numbers");
         c.reference_point.clear();
         for (const YAML::Node& item : n)
           c.reference_point.push_back(scalar_as<double>(item, k, s, "a number"));
       }},
  };
  return table;
}

// The shortest text that reads back as the same double (0.9, not 0.90000000000000002).
std::string shortest(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::vector<std::string> shortest(const std::vector<double>& values) {
  std::vector<std::string> texts;
  for (double value : values)
    texts.push_back(shortest(value));
  return texts;
}

}  // namespace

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
    return "mutation_probability = " + std::to_string(mutation_probability) +
           " is invalid; expected a value in [0, 1] (0 = 1/n)";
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

void write_run_config(std::ostream& out, const RunConfig& config) {
  YAML::Emitter yaml;
  yaml << YAML::Comment("moshape run configuration: `moshape run --config run.yaml` repeats it");
  yaml << YAML::BeginMap;
  yaml << YAML::Key << "scenario" << YAML::Value << config.scenario;
  yaml << YAML::Key << "problem" << YAML::Value << config.problem;
  yaml << YAML::Key << "objectives" << YAML::Value << config.objectives;
  yaml << YAML::Key << "variables" << YAML::Value << config.variables;
  yaml << YAML::Key << "algorithm" << YAML::Value << config.algorithm;
  yaml << YAML::Key << "population" << YAML::Value << config.population;
  yaml << YAML::Key << "archive" << YAML::Value << config.archive;
  yaml << YAML::Key << "survival" << YAML::Value << nsga2_survival_name(config.survival);
  yaml << YAML::Key << "generations" << YAML::Value << config.generations;
  yaml << YAML::Key << "evaluations" << YAML::Value << config.evaluations;
  yaml << YAML::Key << "crossover" << YAML::Value << config.crossover;
  yaml << YAML::Key << "crossover_probability" << YAML::Value
       << shortest(config.crossover_probability);
  yaml << YAML::Key << "crossover_eta" << YAML::Value << shortest(config.crossover_eta);
  yaml << YAML::Key << "mutation" << YAML::Value << config.mutation;
  yaml << YAML::Key << "mutation_probability" << YAML::Value
       << shortest(config.mutation_probability);
  yaml << YAML::Key << "mutation_eta" << YAML::Value << shortest(config.mutation_eta);
  yaml << YAML::Key << "mutation_rate" << YAML::Value << shortest(config.mutation_rate);
  yaml << YAML::Key << "mutation_scale" << YAML::Value << shortest(config.mutation_scale);
  yaml << YAML::Key << "shaping" << YAML::Value << config.shaping;
  yaml << YAML::Key << "refine" << YAML::Value << config.refine;
  yaml << YAML::Key << "plugins" << YAML::Value << YAML::Flow << config.plugins;
  yaml << YAML::Key << "seed" << YAML::Value << config.seed;
  yaml << YAML::Key << "threads" << YAML::Value << config.threads;
  yaml << YAML::Key << "reference_point" << YAML::Value << YAML::Flow
       << shortest(config.reference_point);
  yaml << YAML::EndMap;
  out << yaml.c_str() << '\n';
}

RunConfig read_run_config(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(path + ": cannot open file for reading");
  } catch (const YAML::Exception& error) {
    throw Error(path + ":" + std::to_string(error.mark.line + 1) +
                ": not valid YAML: " + error.msg);
  }
  if (!root.IsMap()) throw Error(path + ": expected a map of run settings (key: value)");
  const YamlSource source{path};
  RunConfig config;
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    const auto setter = setters().find(key);
    if (setter == setters().end()) {
      std::vector<std::string> known;
      for (const auto& item : setters())
        known.push_back(item.first);
      throw Error(source.where(entry.first, key) +
                  "unknown setting; expected one of: " + join(known));
    }
    setter->second(config, entry.second, key, source);
  }
  if (const std::string why = config.validation_error(); !why.empty()) {
    throw Error(path + ": " + why);
  }
  return config;
}

Problem make_run_problem(const RunConfig& config) {
  if (!config.scenario.empty()) {
    return rover::RoverProblem(rover::load_rover_scenario(config.scenario));
  }
  return make_synthetic_problem(config.problem, {config.objectives, config.variables});
}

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
  return std::make_unique<Nsga2>(settings);
}

}  // namespace moshape
