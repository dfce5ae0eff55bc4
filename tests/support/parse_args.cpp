#include "tests/support/parse_args.h"

#include <CLI/CLI.hpp>

namespace facet::test {
namespace {

// CLI::App::parse(std::vector) takes the arguments in reverse order, the subcommand last.
std::vector<std::string> reversedWithCommand(const std::vector<std::string>& args,
                                             const char* command) {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    reversed.push_back(command);
    return reversed;
}

} // namespace

RenderRequest parseRenderArgs(const std::vector<std::string>& args) {
    CLI::App app{"facet"};
    RenderCommandLine line;
    addRenderCommand(app, line);
    app.parse(reversedWithCommand(args, "render"));
    return makeRenderRequest(line);
}

ConvertRequest parseConvertArgs(const std::vector<std::string>& args) {
    CLI::App app{"facet"};
    ConvertCommandLine line;
    addConvertCommand(app, line);
    app.parse(reversedWithCommand(args, "convert"));
    return makeConvertRequest(line);
}

CheckRequest parseCheckArgs(const std::vector<std::string>& args) {
    CLI::App app{"facet"};
    CheckCommandLine line;
    addCheckCommand(app, line);
    app.parse(reversedWithCommand(args, "check"));
    return makeCheckRequest(line);
}

} // namespace facet::test
