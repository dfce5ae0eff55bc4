// tests/support/parse_args.h: a `facet` subcommand's arguments parsed as the CLI parses them,
// for tests that check what the options put into a request.
//
// - parseRenderArgs({"m.stl", "-o", "x.png", ...}) registers the `render` subcommand on a fresh
//   CLI11 app (frontends/cli/render_command.h addRenderCommand), parses `render ARGS...` and
//   returns makeRenderRequest()'s request; parseConvertArgs() and parseCheckArgs() likewise for
//   `convert` and `check`.
// - A bad command line throws what the CLI would report: a CLI11 error (CLI::ParseError, a
//   std::runtime_error) whose what() names the option. The exit code and the printed message
//   are tested through runFacetCommandLine() instead (tests/support/test_files.h runCapturing).
// - Only this file's .cpp includes <CLI/CLI.hpp> (why: frontends/cli/cli11_fwd.h).
#pragma once

#include "frontends/cli/check_command.h"
#include "frontends/cli/convert_command.h"
#include "frontends/cli/render_command.h"

#include <string>
#include <vector>

namespace facet::test {

RenderRequest parseRenderArgs(const std::vector<std::string>& args);
ConvertRequest parseConvertArgs(const std::vector<std::string>& args);
CheckRequest parseCheckArgs(const std::vector<std::string>& args);

} // namespace facet::test
