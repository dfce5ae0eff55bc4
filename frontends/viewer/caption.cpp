#include "frontends/viewer/caption.h"

#include "raster/state.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <stb_easy_font.h>

namespace facet {

namespace {

// stb_easy_font writes 4 vertices of 16 bytes (x, y, z, colour) per rectangle.
struct FontVertex {
    float x, y, z;
    unsigned char color[4];
};
static_assert(sizeof(FontVertex) == 16);

// The most rectangles one glyph of stb_easy_font has is 9 ('#' has fewer); 16 is safe.
constexpr std::size_t kMaxQuadsPerGlyph = 16;

} // namespace

std::string printableText(std::string_view text) {
    std::string out(text);
    for (char& ch : out)
        if (ch != '\n' &&
            (static_cast<unsigned char>(ch) < 32 || static_cast<unsigned char>(ch) > 126))
            ch = '?';
    return out;
}

int textWidth(std::string_view line) {
    std::string copy = printableText(line);
    return stb_easy_font_width(copy.data());
}

std::string withEllipsis(std::string_view line, int maxUnits) {
    for (std::size_t n = line.size() + 1; n-- > 0;) {
        std::string cut = std::string(line.substr(0, n)) + "...";
        if (textWidth(cut) <= maxUnits) return cut;
    }
    return std::string();
}

std::string fitText(std::string_view line, int maxUnits) {
    if (textWidth(line) <= maxUnits) return std::string(line);
    return withEllipsis(line, maxUnits);
}

std::vector<std::string> wrapText(std::string_view text, int maxUnits) {
    std::vector<std::string> lines;
    std::size_t paragraphStart = 0;
    while (paragraphStart <= text.size()) {
        std::size_t paragraphEnd = text.find('\n', paragraphStart);
        if (paragraphEnd == std::string_view::npos) paragraphEnd = text.size();
        std::string_view paragraph = text.substr(paragraphStart, paragraphEnd - paragraphStart);
        std::string line;
        std::size_t i = 0;
        while (i < paragraph.size()) {
            std::size_t wordEnd = paragraph.find(' ', i);
            if (wordEnd == std::string_view::npos) wordEnd = paragraph.size();
            std::string_view word = paragraph.substr(i, wordEnd - i);
            std::string candidate =
                line.empty() ? std::string(word) : line + " " + std::string(word);
            if (textWidth(candidate) <= maxUnits) {
                line = std::move(candidate);
            } else if (!line.empty()) {
                lines.push_back(std::move(line)); // the word starts the next line
                line.clear();
                continue;
            } else { // a word wider than a line: as many characters as fit, at least one
                std::size_t n = 1;
                while (n < word.size() && textWidth(word.substr(0, n + 1)) <= maxUnits) ++n;
                lines.emplace_back(word.substr(0, n));
                i += n;
                continue;
            }
            i = wordEnd + 1;
        }
        if (!line.empty() || paragraph.empty()) lines.push_back(std::move(line));
        paragraphStart = paragraphEnd + 1;
    }
    return lines;
}

CellLayout cellLayout(const CellRect& cell) {
    CellLayout layout;
    layout.scale = std::max(1, std::min(cell.width, cell.height) / 120);
    const int strip = kCaptionUnits * layout.scale;
    layout.picture = cell;
    if (cell.height > 2 * strip) {
        layout.caption = {cell.x, cell.y, cell.width, strip};
        layout.picture.y += strip;
        layout.picture.height -= strip;
    } else {
        layout.caption = {cell.x, cell.y, cell.width, 0};
    }
    return layout;
}

void appendText(TextMesh& mesh, std::string_view line, int left, int top, int scale) {
    std::string text = printableText(line);
    std::vector<FontVertex> vertices(text.size() * kMaxQuadsPerGlyph * 4 + 4);
    const int quads = stb_easy_font_print(0, 0, text.data(), nullptr, vertices.data(),
                                          static_cast<int>(vertices.size() * sizeof(FontVertex)));
    const float s = static_cast<float>(scale);
    for (int q = 0; q < quads; ++q) {
        const auto first = static_cast<std::uint32_t>(mesh.positions.size());
        for (int k = 0; k < 4; ++k) {
            const FontVertex& v = vertices[std::size_t(q * 4 + k)];
            mesh.positions.emplace_back(static_cast<float>(left) + v.x * s,
                                        static_cast<float>(top) - v.y * s, 0.0f);
        }
        for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(first + k);
    }
}

TextMesh captionText(const CellLayout& layout, std::string_view caption) {
    TextMesh mesh;
    const CellRect& strip = layout.caption;
    if (strip.height == 0) return mesh;
    const int s = layout.scale;
    const std::string line = fitText(caption, strip.width / s - 2 * kTextMarginUnits);
    const int left = strip.x + (strip.width - textWidth(line) * s) / 2;
    appendText(mesh, line, left, strip.y + strip.height - kTextMarginUnits * s, s);
    return mesh;
}

TextMesh messageText(const CellLayout& layout, std::string_view message) {
    TextMesh mesh;
    const CellRect& area = layout.picture;
    const int s = layout.scale;
    const int maxUnits = area.width / s - 2 * kTextMarginUnits;
    const int fitting = (area.height / s - kTextMarginUnits) / kFontLineUnits;
    if (maxUnits <= 0 || fitting <= 0) return mesh;
    std::vector<std::string> lines = wrapText(message, maxUnits);
    if (lines.size() > std::size_t(fitting)) {
        lines.resize(std::size_t(fitting));
        lines.back() = withEllipsis(lines.back(), maxUnits);
    }
    const int left = area.x + kTextMarginUnits * s;
    int top = area.y + area.height - kTextMarginUnits * s;
    for (const std::string& line : lines) {
        appendText(mesh, line, left, top, s);
        top -= kFontLineUnits * s;
    }
    return mesh;
}

glm::vec3 contrastingColor(glm::vec3 background) {
    const float luma = 0.299f * background.r + 0.587f * background.g + 0.114f * background.b;
    return luma < 0.5f ? glm::vec3(1.0f) : glm::vec3(0.0f);
}

void drawText(Renderer& renderer, Framebuffer& fb, const TextMesh& mesh, glm::vec3 color) {
    if (mesh.indices.empty()) return;
    PipelineState state;
    state.viewport = Viewport{0, 0, fb.width, fb.height, 0.0f, 1.0f};
    state.projection = glm::ortho(0.0f, static_cast<float>(fb.width), 0.0f,
                                  static_cast<float>(fb.height), -1.0f, 1.0f);
    state.lighting = false;
    state.depthTest = false;
    state.currentColor = glm::vec4(color, 1.0f);
    VertexArrays arrays;
    arrays.positions = mesh.positions;
    renderer.drawTriangles(fb, state, arrays, mesh.indices);
}

} // namespace facet
