#pragma once
/// \file
/// Running the shipped Python scripts (report figures, rover renders) as child processes, in
/// one place for `moshape report` and `moshape render`: spawning with a PATH lookup, waiting
/// through EINTR, keeping what the script wrote on stderr (its error message), and naming the
/// interpreter that has Debian's matplotlib.

#include <filesystem>
#include <string>
#include <vector>

namespace moshape {

/// How a child process ended and everything it wrote on stderr.
struct ProcessResult {
  bool exited = false;                                    ///< false: killed by the signal in `code`
  int code = 0;                                           ///< the exit status, or the signal
  std::string errors;                                     ///< its stderr
  bool succeeded() const { return exited && code == 0; }  ///< exited with status 0
};

/// Runs `args` (args[0] looked up on PATH) and waits for it. Its stderr is captured; its stdout
/// is appended to `stdout_file` when one is given, else shared with this process. Throws Error
/// naming args[0] when it cannot be started or waited for.
ProcessResult run_process(std::vector<std::string> args,
                          const std::filesystem::path& stdout_file = {});

/// The last line of `text` with more than white space in it ("" when there is none).
std::string last_line_of(const std::string& text);

/// The last non-empty line of a failed script's stderr (the scripts word their failures so, and
/// a traceback or argparse error ends with the line that matters), or how it ended when it said
/// nothing; prefixed with "<script>: " unless it already is.
std::string script_failure(const std::string& script, const ProcessResult& result);

/// The interpreter for the scripts: /usr/bin/python3 (Debian's matplotlib belongs to the system
/// interpreter, which may not be first on PATH) when it exists, else python3 from PATH.
std::string script_interpreter();

}  // namespace moshape
