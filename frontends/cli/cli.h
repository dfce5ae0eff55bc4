// frontends/cli/cli.h: the whole `facet` command line (render, view, info, convert), for main() and
// for tests that run the program in-process, and what the subcommands share.
//
// Contract
// - runFacetCommandLine(args) parses `facet ARGS...` (args without the program name), validates
//   and runs the one subcommand; it returns the exit code (0 ok, 1 bad input, 2 bad command
//   line; --help 0) and writes only to `out` and `err`. It is what main() calls, the only entry
//   point.
// - parseFacetCommandLine() is its parsing step, for a caller that wants a subcommand's request
//   without running it (the Mesa comparison builds its reference from the same request).
// - Errors are printed the way compilers print them: "FILE: error: WHAT" (errorNamingFile).
// - Not thread-safe (CLI11 state is per call, but the commands print as they go).
#pragma once

#include "frontends/cli/cli11_fwd.h"

#include <exception>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace facet {

int runFacetCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

struct ViewRequest; // frontends/cli/view_command.h

// The same, with `facet view` run by runView: the window (frontends/window/view_window.h
// runView), which frontends/cli does not link. Without it (the overload above: a build without
// SDL2, the in-process tests) the view command parses and validates as usual, then says the
// window is not built in and returns 1.
int runFacetCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                        int (*runView)(const ViewRequest&, std::ostream&, std::ostream&));

// The `facet` application's description, for the CLI::App the subcommands are added to.
inline constexpr const char* kFacetDescription =
    "facet: STL and VRML models on a CPU OpenGL 1.x pipeline";

// Parses `facet ARGS...` (args without the program name) into `app`, which holds the
// subcommands and needs exactly one of them, then calls makeRequests (the parsed options to
// requests; it may throw CLI::ParseError too). nullopt when both went well, else the exit code
// of parseErrorExitCode.
std::optional<int> parseFacetCommandLine(CLI::App& app, const std::vector<std::string>& args,
                                         std::ostream& out, std::ostream& err,
                                         const std::function<void()>& makeRequests);

// CLI11's message for a parse error on `err` (help text on `out`); returns 0 for --help,
// 2 for every real error.
int parseErrorExitCode(const CLI::App& app, const CLI::ParseError& error, std::ostream& out,
                       std::ostream& err);

// e.what() for the user: "PATH: error: WHAT" unless the message names `path` already (every
// LoadError does). For the subcommands' error lines.
std::string errorNamingFile(const std::string& path, const std::exception& e);

// The --verbose flag every subcommand that reads a model has.
CLI::Option* addVerboseFlag(CLI::App& command, bool& verbose);

// A model's warnings on `err`, one line each: grouped by message (frontends/viewer/
// warning_summary.h), or every one with `verbose`.
void printWarnings(const std::vector<std::string>& warnings, bool verbose, std::ostream& err);

} // namespace facet
