#pragma once
/// \file
/// Reading RunConfig settings out of YAML, for moshape's own readers (run.yaml here, study specs
/// in moshape::studies): both go through the table of run_config.hpp, so they read a setting
/// the same way and word their errors the same way ("source:line: ..."). Not a stable API.

#include <yaml-cpp/yaml.h>

#include <string>

#include <moshape/runs/run_config.hpp>

/// Helpers of moshape's readers (see the top of this file).
namespace moshape::detail {

/// The text of a mapping key; a list or map used as a key is a ParseError naming the line.
std::string yaml_key(const YAML::Node& key, const std::string& source);

/// Sets the run_fields() entry `key` from `value` (a scalar, or a sequence for a list); an
/// unknown key or a bad value is a ParseError naming the source, line, key and rule.
void apply_run_setting(RunConfig& config, const std::string& key, const YAML::Node& value,
                       const std::string& source);

/// The whole content of a file; InvalidArgument naming the path when it cannot be read.
std::string read_text_file(const std::string& path);
/// file_digest() of content already read.
std::string text_digest(const std::string& bytes);

}  // namespace moshape::detail
