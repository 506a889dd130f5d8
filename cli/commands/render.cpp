// moshape render: a picture of a rover scenario (walls, POIs with their radius, starts) and,
// optionally, the paths of a run's front members, drawn by scripts/render-rover.py (matplotlib).

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <ostream>

#include <moshape/core/errors.hpp>
#include <moshape/problems/rover/rover.hpp>

#include "options.hpp"

extern char** environ;

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

namespace fs = std::filesystem;

// The installed copy first, then the source tree's (a build that was not installed).
fs::path render_script() {
  for (const fs::path& candidate :
       {fs::path(MOSHAPE_INSTALLED_RENDER_SCRIPT), fs::path(MOSHAPE_SOURCE_RENDER_SCRIPT)}) {
    if (fs::exists(candidate)) return candidate;
  }
  throw Error("cannot find render-rover.py (looked at " +
              std::string(MOSHAPE_INSTALLED_RENDER_SCRIPT) + " and " +
              MOSHAPE_SOURCE_RENDER_SCRIPT + ")");
}

// Debian's matplotlib belongs to the system interpreter, which may not be first on PATH.
std::string python() {
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

int run_process(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& arg : args)
    argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    throw Error("cannot start " + args[0]);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int run_render(const std::vector<std::string>& args, Streams streams) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>(), "rover scenario YAML (required)")(
      "run", po::value<std::string>(), "a run directory whose trajectories.csv to draw")(
      "members", po::value<std::string>(), "comma-separated front members to draw (default all)")(
      "title", po::value<std::string>(), "picture title (default: the scenario's name)")(
      "out", po::value<std::string>(), "PNG file to write (required)")(
      "input", po::value<std::vector<std::string>>(), "(no positional arguments)");
  const ParsedOptions parsed = parse_options(args, options, "input");
  if (parsed.help) {
    print_help(streams.out, "moshape render --scenario FILE [--run DIR] --out PNG",
               "Renders a rover scenario (walls, POIs with observation radius, start positions)\n"
               "and, with --run, the paths of the run's front members, as a PNG.",
               options);
    return 0;
  }
  const po::variables_map& values = parsed.values;
  if (values.count("input")) throw Error("render takes no positional arguments (see --help)");
  if (!values.count("scenario")) throw Error("missing --scenario FILE");
  if (!values.count("out")) throw Error("missing --out PNG");
  const rover::RoverScenario scenario =
      rover::load_rover_scenario(values["scenario"].as<std::string>());
  std::vector<std::string> command = {python(), render_script().string()};
  const fs::path geometry =
      fs::temp_directory_path() / ("moshape-geometry-" + std::to_string(getpid()) + ".json");
  std::ofstream(geometry) << rover::scenario_geometry_json(scenario);
  command.push_back(geometry.string());
  if (values.count("run")) {
    const fs::path trajectories = fs::path(values["run"].as<std::string>()) / "trajectories.csv";
    if (!fs::exists(trajectories)) {
      fs::remove(geometry);
      throw Error("--run: " + trajectories.string() + " does not exist (is it a rover run?)");
    }
    command.insert(command.end(), {"--trajectories", trajectories.string()});
  }
  if (values.count("members"))
    command.insert(command.end(), {"--members", values["members"].as<std::string>()});
  if (values.count("title"))
    command.insert(command.end(), {"--title", values["title"].as<std::string>()});
  command.insert(command.end(), {"--out", values["out"].as<std::string>()});
  const int status = run_process(command);
  fs::remove(geometry);
  if (status != 0)
    throw Error("render-rover.py failed (exit status " + std::to_string(status) + ")");
  streams.out << "wrote " << values["out"].as<std::string>() << '\n';
  return 0;
}

}  // namespace moshape::cli
