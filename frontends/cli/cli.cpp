#include "frontends/cli/cli.h"

#include "frontends/cli/check_command.h"
#include "frontends/cli/convert_command.h"
#include "frontends/cli/info_command.h"
#include "frontends/cli/render_command.h"
#include "frontends/cli/version.h"
#include "frontends/cli/view_command.h"
#include "frontends/viewer/warning_summary.h"

#include <CLI/CLI.hpp>
#include <ostream>

namespace facet {

int runFacetCommandLine(const std::vector<std::string>& args, std::ostream& out,
                        std::ostream& err) {
    return runFacetCommandLine(args, out, err, nullptr);
}

int runFacetCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                        ViewRunner runView) {
    CLI::App app{kFacetDescription, "facet"};
    app.set_version_flag("--version", versionText(),
                         "Print the version and how this build was made");
    RenderCommandLine renderLine;
    CLI::App* render = addRenderCommand(app, renderLine);
    ViewCommandLine viewLine;
    CLI::App* view = addViewCommand(app, viewLine);
    InfoCommandLine infoLine;
    CLI::App* info = addInfoCommand(app, infoLine);
    ConvertCommandLine convertLine;
    CLI::App* convert = addConvertCommand(app, convertLine);
    CheckCommandLine checkLine;
    CLI::App* check = addCheckCommand(app, checkLine);

    RenderRequest renderRequest;
    ViewRequest viewRequest;
    ConvertRequest convertRequest;
    CheckRequest checkRequest;
    std::optional<int> parseError = parseFacetCommandLine(app, args, out, err, [&] {
        if (render->parsed()) renderRequest = makeRenderRequest(renderLine);
        if (view->parsed()) viewRequest = makeViewRequest(viewLine);
        if (convert->parsed()) convertRequest = makeConvertRequest(convertLine);
        if (check->parsed()) checkRequest = makeCheckRequest(checkLine);
    });
    if (parseError) return *parseError;
    if (render->parsed()) return runRender(renderRequest, out, err);
    if (view->parsed()) {
        if (runView) return runView(viewRequest, out, err);
        err << "facet view: this facet was built without SDL2; the window is not available\n";
        return 1;
    }
    if (info->parsed()) return runInfo(infoLine, out, err);
    if (convert->parsed()) return runConvert(convertRequest, out, err);
    if (check->parsed()) return runCheck(checkRequest, out, err);
    return 2;
}

std::optional<int> parseFacetCommandLine(CLI::App& app, const std::vector<std::string>& args,
                                         std::ostream& out, std::ostream& err,
                                         const std::function<void()>& makeRequests) {
    app.require_subcommand(1);
    try {
        std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 wants them so
        app.parse(reversed);
        makeRequests();
    } catch (const CLI::ParseError& e) {
        return parseErrorExitCode(app, e, out, err);
    }
    return std::nullopt;
}

int parseErrorExitCode(const CLI::App& app, const CLI::ParseError& error, std::ostream& out,
                       std::ostream& err) {
    int code = app.exit(error, out, err);
    return code == 0 ? 0 : 2;
}

std::string errorNamingFile(const std::string& path, const std::exception& e) {
    std::string message = e.what();
    if (message.find(path) == std::string::npos) message = path + ": error: " + message;
    return message;
}

CLI::Option* addVerboseFlag(CLI::App& command, bool& verbose) {
    return command.add_flag("--verbose", verbose,
                            "Print every warning (default: each distinct one once, with its "
                            "count and first place)");
}

void printWarnings(const std::vector<std::string>& warnings, bool verbose, std::ostream& err) {
    for (const std::string& line : summarizeWarnings(warnings, verbose)) err << line << "\n";
}

} // namespace facet
