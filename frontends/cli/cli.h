// frontends/cli/cli.h: the whole `facet` command line (render, info, convert), for main() and for
// tests that run the program in-process.
//
// Contract: runFacetCommandLine(args) parses `facet ARGS...` (args without the program name),
// validates and runs the one subcommand; it returns the exit code (0 ok, 1 bad input, 2 bad
// command line; --help 0) and writes only to `out` and `err`. Not thread-safe (CLI11 state is
// per call, but the commands print as they go).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace facet {

int runFacetCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

} // namespace facet
