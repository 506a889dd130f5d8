#pragma once
// Where the commands find the drawing scripts moshape ships (render-rover.py,
// report-figures.py): beside the running binary first — <binary's folder>/../share/moshape,
// which is where `cmake --install` puts them relative to bin/ and where the build tree copies
// them relative to its programs — then in the source tree the binary was built from.

#include <string>
#include <vector>

namespace moshape::cli {

// The script's path, or "" when neither place has it.
std::string shipped_script(const std::string& name);
// The places shipped_script() looks, in order, for messages.
std::vector<std::string> script_locations(const std::string& name);

}  // namespace moshape::cli
