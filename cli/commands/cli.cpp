#include <moshape/cli/cli.hpp>

#include <map>

#include "catalogue.hpp"

namespace moshape::cli {

int run_cli(const std::vector<std::string>& args, Streams streams) {
  static const std::map<std::string, CommandFunction> commands = {
      {"hv", run_hv},
      {"entropy", run_entropy},
      {"generate", run_generate},
      {"run", run_run},
      {"shapers", run_shapers},
      {"algorithms", run_algorithms},
      {"problems", run_problems},
      {"render", run_render},
      {"study", run_study},
      {"report", run_report},
  };
  return run_front(args, streams,
                   [&](const std::string& name, const std::vector<std::string>& rest) {
                     return run_guarded(name, commands.at(name), rest, streams);
                   });
}

}  // namespace moshape::cli
