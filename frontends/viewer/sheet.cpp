#include "frontends/viewer/sheet.h"

#include "frontends/viewer/caption.h"

namespace facet {

namespace {

// glClear of colour and depth under a scissor box on the cell (4.1.2, 4.2.3).
void clearCell(Renderer& renderer, Framebuffer& fb, const CellRect& cell, glm::vec3 color) {
    PipelineState state;
    state.scissor = Scissor{true, cell.x, cell.y, cell.width, cell.height};
    renderer.clear(fb, kClearColor | kClearDepth, ClearValues{glm::vec4(color, 1.0f), 1.0f}, state);
}

} // namespace

ViewSettings sheetCellSettings(const ViewSettings& settings) {
    ViewSettings cell = settings;
    cell.standardView = settings.standardView.value_or(ViewName::Front);
    cell.viewpoint.reset();
    return cell;
}

glm::vec3 sheetBackground(const ViewSettings& settings) {
    return settings.background.value_or(kDefaultBackground);
}

void clearSheet(Renderer& renderer, Framebuffer& fb, const ViewSettings& settings) {
    renderer.clear(fb, kClearColor | kClearDepth, glm::vec4(sheetBackground(settings), 1.0f), 1.0f);
    renderer.finish();
}

void drawModelCell(Renderer& renderer, const Scene& scene, const ViewSettings& settings,
                   const CellRect& cell, const std::string& caption, FrameResources& resources,
                   Framebuffer& fb, const Camera* camera) {
    const CellLayout layout = cellLayout(cell);
    renderFrameInCell(renderer, scene, settings, layout.picture, resources, fb, camera);
    const glm::vec3 background = glm::vec3(drawSettings(scene, settings, nullptr).background);
    clearCell(renderer, fb, layout.caption, background);
    drawText(renderer, fb, captionText(layout, caption), contrastingColor(background));
    renderer.finish();
}

void drawMessageCell(Renderer& renderer, Framebuffer& fb, const CellRect& cell,
                     const std::string& caption, const std::string& message, glm::vec3 background) {
    const CellLayout layout = cellLayout(cell);
    clearCell(renderer, fb, cell, background);
    const glm::vec3 ink = contrastingColor(background);
    drawText(renderer, fb, messageText(layout, message), ink);
    drawText(renderer, fb, captionText(layout, caption), ink);
    renderer.finish();
}

std::string captionName(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string messageForCell(const std::string& message, const std::string& path) {
    if (path.empty()) return message;
    const std::string name = captionName(path);
    std::string out;
    std::size_t from = 0;
    for (std::size_t at; (at = message.find(path, from)) != std::string::npos;
         from = at + path.size())
        out += message.substr(from, at - from) + name;
    return out + message.substr(from);
}

} // namespace facet
