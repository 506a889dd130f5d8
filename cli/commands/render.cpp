// moshape render: a picture of a rover scenario (walls, POIs with their radius, starts) and,
// optionally, the paths of a run's front members, drawn by scripts/render-rover.py (matplotlib).

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/reports/process.hpp>

#include "options.hpp"
#include "scripts.hpp"

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

namespace fs = std::filesystem;

// Longer titles do not fit the figure (matplotlib fails on a few thousand characters).
constexpr std::size_t max_title_length = 200;

// Beside the binary (installed or built), else in the source tree (scripts.hpp).
fs::path render_script() {
  const std::string found = shipped_script("render-rover.py");
  if (found.empty()) {
    throw Error("cannot find render-rover.py (looked at " +
                join(script_locations("render-rover.py"), " and ") + ")");
  }
  return found;
}

// A file of `text` made by mkstemps in the temporary directory (a fresh name no other user can
// have placed there), removed when this goes out of scope, on every path.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& prefix, const std::string& suffix, const std::string& text) {
    std::string name = (fs::temp_directory_path() / (prefix + "XXXXXX" + suffix)).string();
    const int fd = mkstemps(name.data(), static_cast<int>(suffix.size()));
    if (fd < 0) throw Error(name + ": cannot create temporary file: " + std::strerror(errno));
    path_ = name;
    std::size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = write(fd, text.data() + written, text.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const std::string reason = std::strerror(errno);
        close(fd);
        remove();
        throw Error(name + ": cannot write temporary file: " + reason);
      }
      written += static_cast<std::size_t>(n);
    }
    if (close(fd) != 0) {
      const std::string reason = std::strerror(errno);
      remove();
      throw Error(name + ": cannot write temporary file: " + reason);
    }
  }
  ~TemporaryFile() { remove(); }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return path_; }

 private:
  void remove() {
    if (!path_.empty()) ::unlink(path_.c_str());
    path_.clear();
  }

  std::string path_;
};

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidArgument(path.string() + ": cannot open file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The member column of a trajectories.csv (member,step,rover,x,y), as written.
std::set<std::string> trajectory_members(const fs::path& path) {
  std::ifstream in(path);
  std::set<std::string> members;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    members.insert(line.substr(0, line.find(',')));
  return members;
}

// "0,3,7": front member indices for --members.
bool member_list(const std::string& text) {
  if (text.empty()) return false;
  bool digit_before = false;
  for (const char c : text) {
    if (c == ',') {
      if (!digit_before) return false;
      digit_before = false;
    } else if (c >= '0' && c <= '9') {
      digit_before = true;
    } else {
      return false;
    }
  }
  return digit_before;
}

}  // namespace

int run_render(const std::vector<std::string>& args, Streams streams) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>(), "rover scenario YAML (required)")(
      "run", po::value<std::string>(), "a run directory whose trajectories.csv to draw")(
      "members", po::value<std::string>(), "comma-separated front members to draw (default all)")(
      "title", po::value<std::string>(),
      "picture title, one line of at most 200 characters (default: the scenario's name)")(
      "out", po::value<std::string>(),
      "picture to write (required): .png, .svg or .pdf by its extension, PNG without one")(
      "input", po::value<std::vector<std::string>>(), "(no positional arguments)");
  const ParsedOptions parsed = parse_options(args, options, "input");
  if (parsed.help) {
    print_help(streams.out, "moshape render --scenario FILE [--run DIR] --out FILE",
               "Renders a rover scenario (walls, POIs with observation radius, start positions)\n"
               "and, with --run, the paths of the run's front members, as PNG, SVG or PDF.",
               options);
    return 0;
  }
  const po::variables_map& values = parsed.values;
  if (values.count("input")) throw Error("render takes no positional arguments (see --help)");
  if (!values.count("scenario")) throw Error("missing --scenario FILE");
  if (!values.count("out")) throw Error("missing --out PNG");
  // Everything the script would stumble on is checked here, so its errors are the rare ones.
  const std::string out = values["out"].as<std::string>();
  std::string format = fs::path(out).extension().string();
  std::transform(format.begin(), format.end(), format.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!format.empty() && format != ".png" && format != ".svg" && format != ".pdf") {
    throw InvalidArgument(
        invalid_option("out", out, "a file ending in .png, .svg or .pdf (no extension: PNG)"));
  }
  if (values.count("title")) {
    const std::string& title = values["title"].as<std::string>();
    if (title.size() > max_title_length || title.find('\n') != std::string::npos) {
      throw InvalidArgument(invalid_option(
          "title", title.size() > 60 ? title.substr(0, 57) + "..." : title,
          "one line of at most " + std::to_string(max_title_length) + " characters"));
    }
  }
  const fs::path out_folder = fs::path(out).parent_path();
  if (!out_folder.empty() && !fs::is_directory(out_folder)) {
    throw InvalidArgument(invalid_option(
        "out", out,
        "a picture file in an existing directory ('" + out_folder.string() + "' is not one)"));
  }
  const std::string scenario_path = values["scenario"].as<std::string>();
  const rover::RoverScenario scenario = rover::load_rover_scenario(scenario_path);
  std::vector<std::string> command = {script_interpreter(), render_script().string()};
  if (values.count("run")) {
    const std::string run = values["run"].as<std::string>();
    const fs::path trajectories = fs::path(run) / "trajectories.csv";
    if (!fs::exists(trajectories)) {
      throw InvalidArgument(invalid_option(
          "run", run,
          "the directory of a rover run (" + trajectories.string() + " does not exist)"));
    }
    // The run keeps a copy of its scenario: another scenario would draw paths in the wrong world.
    const fs::path copy = fs::path(run) / "scenario.yaml";
    if (fs::exists(copy) && file_text(copy) != file_text(scenario_path)) {
      throw InvalidArgument(invalid_option(
          "scenario", scenario_path,
          "the scenario of run '" + run + "' (it differs from " + copy.string() + ")"));
    }
    if (values.count("members") && member_list(values["members"].as<std::string>())) {
      const std::set<std::string> members = trajectory_members(trajectories);
      const std::string text = values["members"].as<std::string>();
      std::size_t begin = 0;
      while (begin <= text.size()) {
        const std::size_t end = std::min(text.find(',', begin), text.size());
        const std::string digits = text.substr(begin, end - begin);
        const std::size_t first = std::min(digits.find_first_not_of('0'), digits.size() - 1);
        const std::string member = digits.substr(first);  // "007" is member 7
        if (members.count(member) == 0) {
          throw InvalidArgument(
              invalid_option("members", text,
                             "members of the run's front: " +
                                 join(std::vector<std::string>(members.begin(), members.end()))));
        }
        begin = end + 1;
      }
    }
  }
  if (values.count("members") && !member_list(values["members"].as<std::string>())) {
    throw InvalidArgument(invalid_option("members", values["members"].as<std::string>(),
                                         "comma-separated front member indices, e.g. 0,3,7"));
  }
  const TemporaryFile geometry("moshape-geometry-", ".json",
                               rover::scenario_geometry_json(scenario));
  command.push_back(geometry.path());
  if (values.count("run")) {
    const fs::path trajectories = fs::path(values["run"].as<std::string>()) / "trajectories.csv";
    command.insert(command.end(), {"--trajectories", trajectories.string()});
  }
  if (values.count("members"))
    command.insert(command.end(), {"--members", values["members"].as<std::string>()});
  if (values.count("title"))
    command.insert(command.end(), {"--title", values["title"].as<std::string>()});
  command.insert(command.end(), {"--out", out});
  const ProcessResult drawn = run_process(command);
  if (!drawn.exited || drawn.code != 0)
    throw Error(script_failure(fs::path(command[1]).filename().string(), drawn));
  streams.err << drawn.errors;  // warnings of a script that succeeded
  streams.out << "wrote " << values["out"].as<std::string>() << '\n';
  return 0;
}

}  // namespace moshape::cli
