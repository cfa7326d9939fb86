// Small conveniences on top of wns::service's command line (where every flag
// takes a value) for the recording tools: bare boolean flags and positional
// arguments rewritten into flags before parsing.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace wns::raw {

/// Rewrites argv: a flag in `booleans` followed by nothing or another flag
/// gets the value "true"; positional arguments (not after a flag that takes a
/// value) are given to positional_flags in order. Returns the new argv strings.
std::vector<std::string> normalize_args(int argc, char** argv, const std::set<std::string>& booleans,
                                        const std::vector<std::string>& positional_flags);

/// The char* view parse_command_line takes.
std::vector<char*> as_argv(std::vector<std::string>& args);

/// The IDL text of idl/wns.idl, embedded at build time.
extern const char* const kWnsIdl;

}  // namespace wns::raw
