#include "frontends/cli/cli.h"

#include "frontends/cli/convert_command.h"
#include "frontends/cli/info_command.h"
#include "frontends/cli/render_command.h"

#include <CLI/CLI.hpp>

namespace facet {

int runFacetCommandLine(const std::vector<std::string>& args, std::ostream& out,
                        std::ostream& err) {
    CLI::App app{kFacetDescription, "facet"};
    RenderCommandLine renderLine;
    CLI::App* render = addRenderCommand(app, renderLine);
    InfoCommandLine infoLine;
    CLI::App* info = addInfoCommand(app, infoLine);
    ConvertCommandLine convertLine;
    CLI::App* convert = addConvertCommand(app, convertLine);

    RenderRequest renderRequest;
    ConvertRequest convertRequest;
    std::optional<int> parseError = parseFacetCommandLine(app, args, out, err, [&] {
        if (render->parsed()) renderRequest = makeRenderRequest(renderLine);
        if (convert->parsed()) convertRequest = makeConvertRequest(convertLine);
    });
    if (parseError) return *parseError;
    if (render->parsed()) return runRender(renderRequest, out, err);
    if (info->parsed()) return runInfo(infoLine, out, err);
    if (convert->parsed()) return runConvert(convertRequest, out, err);
    return 2;
}

} // namespace facet
