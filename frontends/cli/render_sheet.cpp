#include "frontends/cli/render_sheet.h"

#include "frontends/cli/cli.h"
#include "frontends/cli/progress.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/framebuffer_image.h"
#include "frontends/viewer/sheet.h"
#include "frontends/viewer/tiling.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <ostream>
#include <string>

namespace facet {

int runSheet(const RenderRequest& request, std::ostream& out, std::ostream& err) {
    const int count = static_cast<int>(request.models.size());
    const TileGrid grid = request.tile->automatic
                              ? *autoTileGrid(count, request.width, request.height)
                              : request.tile->grid;
    const std::vector<CellRect> cells = tileCells(grid, request.width, request.height);
    const ViewSettings settings = sheetCellSettings(request.view);

    ProgressLine progress;
    Renderer renderer(request.threads);
    Framebuffer fb;
    fb.resize(request.width, request.height);
    clearSheet(renderer, fb, settings);
    int failed = 0;
    for (int i = 0; i < count; ++i) {
        const std::string& model = request.models[std::size_t(i)];
        const std::string name = captionName(model);
        const std::string counter =
            " (" + std::to_string(i + 1) + "/" + std::to_string(count) + ")";
        const CellRect& cell = cells[std::size_t(i)];
        progress.show("loading " + name + counter + " ...", true);
        std::string error;
        std::optional<Scene> scene = loadRenderModel(model, request, progress, err, error);
        if (scene) {
            printWarnings(scene->warnings, request.verbose, err);
            printEmptySceneWarning(*scene, model, err);
            printLightingNotes(*scene, model, err);
            try {
                progress.show("rendering " + name + counter + " ...", true);
                FrameResources resources = prepareFrameResources(*scene);
                drawModelCell(renderer, *scene, settings, cell, name, resources, fb);
                progress.clear();
                continue;
            } catch (const std::exception& e) {
                progress.clear();
                error = model + ": error: rendering failed: " + e.what();
                err << error << "\n";
            }
        }
        ++failed;
        drawMessageCell(renderer, fb, cell, name, messageForCell(error, model),
                        sheetBackground(settings));
    }

    try {
        writePng(request.output, framebufferRows(fb));
    } catch (const std::exception& e) {
        err << e.what() << "\n";
        return 1;
    }
    out << "wrote " << request.output << " (" << fb.width << "x" << fb.height << ", " << count
        << (count == 1 ? " model in " : " models in ") << grid.columns << "x" << grid.rows
        << " cells";
    if (failed > 0) out << ", " << failed << " failed";
    out << ")\n";
    return failed > 0 ? 1 : 0;
}

} // namespace facet
