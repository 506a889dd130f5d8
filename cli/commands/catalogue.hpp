#pragma once
// The front both moshape programs share: the list of commands, usage, --version, and running a
// command with its errors turned into a message and status 1. Two programs, because start-up
// is most of the time `moshape hv` takes on a file of small sets: the `moshape` program links
// only what `hv` needs and runs it itself, and hands every other command, unchanged, to the
// program with all of them (moshape-commands in libexec; see cli/CMakeLists.txt).

#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <moshape/cli/cli.hpp>

namespace moshape::cli {

using CommandFunction = int (*)(const std::vector<std::string>&, Streams);

// Every command's one-line summary, by name (the order of the usage text).
const std::map<std::string, std::string>& command_summaries();

// Usage and --version/help are answered here and an unknown command is refused with the usage
// on err (status 1); a known command goes to `run` with its name and the arguments after it.
int run_front(
    const std::vector<std::string>& args, Streams streams,
    const std::function<int(const std::string& name, const std::vector<std::string>& rest)>& run);

// `command` on `rest`; an exception becomes "moshape <name>: <what>" on err and status 1.
int run_guarded(const std::string& name, CommandFunction command,
                const std::vector<std::string>& rest, Streams streams);

}  // namespace moshape::cli
