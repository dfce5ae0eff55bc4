#include "formats/stl/stl.h"

#include "formats/io/file_io.h"
#include "formats/load_error.h"
#include "formats/mesh_build.h"
#include "formats/position_welder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <fast_float/fast_float.h>
#include <optional>
#include <string_view>
#include <system_error>
#include <thread>

// Format notes (the sources the decisions rest on)
// - Binary STL: 80-byte header, uint32 facet count, then per facet 12 little-endian floats
//   (normal, vertex 1, 2, 3) and a uint16 "attribute byte count": 50 bytes a facet.
// - ASCII STL: "solid NAME" { "facet normal N N N" "outer loop" 3 x "vertex X Y Z" "endloop"
//   "endfacet" } "endsolid [NAME]", tokens separated by any whitespace. Keywords are matched
//   case-insensitively (admesh writes upper case); a file may hold several solids.
// - Colour in the attribute word: there are two incompatible conventions (Wikipedia, "STL
//   (file format)", section "Colour in binary STL", and the VisCAM/Materialise notes posted to
//   the rp-ml list in 2003):
//     VisCAM / SolidView: bit 15 = 1: the facet has a colour; bits 10-14 red, 5-9 green,
//       0-4 blue (msb VRRRRRGGGGGBBBBB lsb).
//     Materialise Magics: bit 15 = 0: the facet has its own colour, 1: use the part colour;
//       bits 0-4 red, 5-9 green, 10-14 blue (msb PBBBBBGGGGGRRRRR lsb). The part colour is
//       "COLOR=" followed by 4 bytes R, G, B, A anywhere in the 80-byte header; ",MATERIAL="
//       followed by 3 x RGBA (diffuse, specular, ambient) may follow, and the material is
//       preferred over the colour.
//   5-bit channels are scaled to 8 bits as round(c * 255 / 31).

namespace facet {

namespace {

// Colour of facets that have none when others do (VisCAM files, or Magics files without a
// part colour): GL's default diffuse 0.8 (OpenGL 1.5 spec, table 6.9), so such facets look
// the way an uncoloured STL looks in this viewer.
constexpr glm::u8vec4 kNeutralColor{204, 204, 204, 255};

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kBinaryPrefix = 84;
constexpr std::size_t kFacetBytes = 50;
constexpr std::uint64_t kMaxFacets = 0xFFFFFFF0u / 3; // 32-bit indices

bool isSpace(unsigned char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

unsigned char lower(unsigned char c) {
    return (c >= 'A' && c <= 'Z') ? c + 32 : c;
}

std::uint32_t readU32(const unsigned char* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}

std::uint16_t readU16(const unsigned char* p) {
    return std::uint16_t(p[0] | p[1] << 8);
}

// 1-based line and column (in bytes) of a byte offset; "\n", "\r\n" and a lone "\r" end lines.
SourcePlace textPlace(std::string_view text, std::size_t offset) {
    std::uint64_t line = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) {
            ++line;
            lineStart = i + 1;
        }
    }
    return SourcePlace{line, std::uint64_t(offset - lineStart + 1), std::nullopt};
}

SourcePlace bytePlace(std::uint64_t offset) {
    return SourcePlace{std::nullopt, std::nullopt, offset};
}

// ---------------------------------------------------------------------------------------------
// ASCII

struct AsciiParser {
    std::string_view text;
    const std::string& name;
    std::size_t pos = 0;

    [[noreturn]] void fail(std::size_t at, const std::string& message) const {
        throw LoadError(name, textPlace(text, at), message);
    }

    void skipSpace() {
        while (pos < text.size() && isSpace(static_cast<unsigned char>(text[pos]))) ++pos;
    }

    void skipLine() {
        while (pos < text.size() && text[pos] != '\n' && text[pos] != '\r') ++pos;
    }

    bool atEnd() const { return pos >= text.size(); }

    // The token at pos for messages: up to 24 bytes, non-printable bytes as '?'.
    std::string found() const {
        if (atEnd()) return "end of file";
        std::string token;
        for (std::size_t i = pos;
             i < text.size() && !isSpace(static_cast<unsigned char>(text[i])) && token.size() < 24;
             ++i) {
            unsigned char c = static_cast<unsigned char>(text[i]);
            token += (c >= 0x20 && c < 0x7f) ? char(c) : '?';
        }
        return "'" + token + "'";
    }

    // Skips whitespace, then consumes `keyword` (lower case) if it is the next whole token.
    bool accept(std::string_view keyword) {
        skipSpace();
        if (text.size() - pos < keyword.size()) return false;
        for (std::size_t i = 0; i < keyword.size(); ++i)
            if (lower(static_cast<unsigned char>(text[pos + i])) != keyword[i]) return false;
        std::size_t after = pos + keyword.size();
        if (after < text.size() && !isSpace(static_cast<unsigned char>(text[after]))) return false;
        pos = after;
        return true;
    }

    void expect(std::string_view keyword) {
        if (!accept(keyword))
            fail(pos, "expected '" + std::string(keyword) + "', found " + found());
    }

    // One number; `finite` false means NaN or infinity (the caller decides what that means).
    float number(bool& finite, std::size_t& start) {
        skipSpace();
        start = pos;
        const char* first = text.data() + pos;
        const char* last = text.data() + text.size();
        if (first < last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
        float value = 0.0f;
        auto result = fast_float::from_chars(first, last, value);
        bool endsToken = result.ptr == last || isSpace(static_cast<unsigned char>(*result.ptr));
        if (result.ptr == first || !endsToken ||
            (result.ec != std::errc() && result.ec != std::errc::result_out_of_range))
            fail(start, "expected a number, found " + found());
        pos = static_cast<std::size_t>(result.ptr - text.data());
        // Out of range parses as +-inf (too big) or 0 (too small); fast_float reports both.
        finite = std::isfinite(value);
        return value;
    }
};

// One facet's numbers as the grammar reads them: the file normal (0 when not finite) and the
// three corners in file order.
struct AsciiFacet {
    glm::vec3 normal;
    bool normalFinite;
    std::size_t normalStart; // offset of the first non-finite normal number
    glm::vec3 corners[3];
};

// The ASCII grammar from parser.pos to the end of the text: inSolid false before a "solid"
// line, true at the top of a solid's facet loop (the place a facet or "endsolid" may start).
// onFacet(const AsciiFacet&) takes each facet in file order; facetCount counts them (the
// kMaxFacets check). stopAt(pos) is asked at the top of every facet loop turn with pos at the
// next token; true ends the parse there, returning false. Returns true at the end of the text.
template <class OnFacet, class StopAt>
bool parseAsciiFacets(AsciiParser& parser, bool inSolid, std::size_t& facetCount, OnFacet&& onFacet,
                      StopAt&& stopAt) {
    for (;;) {
        if (!inSolid) {
            parser.expect("solid");
            parser.skipLine(); // the name: anything up to the end of the line
        }
        inSolid = false;
        for (;;) {
            parser.skipSpace();
            if (stopAt(parser.pos)) return false;
            if (parser.accept("endsolid")) {
                parser.skipLine();
                break;
            }
            if (!parser.accept("facet"))
                parser.fail(parser.pos, "expected 'facet' or 'endsolid', found " + parser.found());
            if (facetCount >= kMaxFacets)
                parser.fail(parser.pos,
                            "too many facets (more than " + std::to_string(kMaxFacets) + ")");
            parser.expect("normal");
            AsciiFacet facet;
            facet.normalFinite = true;
            facet.normalStart = 0;
            for (int i = 0; i < 3; ++i) {
                bool finite = true;
                std::size_t at = 0;
                facet.normal[i] = parser.number(finite, at);
                if (!finite && facet.normalFinite) {
                    facet.normalFinite = false;
                    facet.normalStart = at;
                }
            }
            if (!facet.normalFinite) facet.normal = glm::vec3(0.0f);
            parser.expect("outer");
            parser.expect("loop");
            for (glm::vec3& p : facet.corners) {
                parser.expect("vertex");
                for (int i = 0; i < 3; ++i) {
                    bool finite = true;
                    std::size_t at = 0;
                    p[i] = parser.number(finite, at);
                    if (!finite) parser.fail(at, "vertex coordinate is NaN or infinite");
                }
            }
            parser.expect("endloop");
            parser.expect("endfacet");
            ++facetCount;
            onFacet(facet);
        }
        parser.skipSpace();
        if (parser.atEnd()) return true;
        if (!parser.accept("solid"))
            parser.fail(parser.pos, "expected 'solid' or end of file, found " + parser.found());
        parser.pos -= 5; // let the loop head consume it
    }
}

// Files from this size are parsed on two threads (below that a thread costs more than it
// saves).
constexpr std::size_t kParallelAsciiBytes = 1u << 20;

// Offset of the first "facet" token (any case, whitespace on both sides) at or after `from`,
// or npos.
std::size_t nextFacetToken(std::string_view text, std::size_t from) {
    for (std::size_t i = std::max<std::size_t>(from, 1); i + 6 <= text.size(); ++i) {
        if (lower(static_cast<unsigned char>(text[i])) != 'f' ||
            !isSpace(static_cast<unsigned char>(text[i - 1])))
            continue;
        bool match = true;
        for (std::size_t k = 1; k < 5 && match; ++k)
            match = lower(static_cast<unsigned char>(text[i + k])) == "facet"[k];
        if (match && isSpace(static_cast<unsigned char>(text[i + 5]))) return i;
    }
    return std::string_view::npos;
}

// The second part of a big file, parsed on its own thread from a "facet" token onwards as if
// the sequential parse had just arrived there. Used only if the sequential parse does arrive
// there at the top of a facet loop (readAscii checks), and only if it reached the end of the
// text without an error: otherwise readAscii parses that part itself, so every error and its
// place are the sequential parse's.
struct AsciiTail {
    std::size_t start = 0;
    bool ok = false;
    std::size_t facets = 0;
    // Welded on its own: positions in the order they first appear in this part, indices into
    // them (readAscii renumbers them into the whole file's welder).
    PositionWelder welder;
    std::vector<std::uint32_t> indices;
    std::vector<glm::vec3> hints;
    std::size_t badNormals = 0;
    std::size_t firstBadNormal = 0;
};

void parseAsciiTail(std::string_view text, const std::string& name, AsciiTail& tail) {
    try {
        AsciiParser parser{text, name, tail.start};
        const std::size_t estimate = (text.size() - tail.start) / 256 + 1; // as readAscii
        tail.welder = PositionWelder(estimate);
        reserveHuge(tail.indices, 6 * estimate);
        reserveHuge(tail.hints, 2 * estimate);
        parseAsciiFacets(
            parser, true, tail.facets,
            [&](const AsciiFacet& f) {
                if (!f.normalFinite && tail.badNormals++ == 0) tail.firstBadNormal = f.normalStart;
                for (const glm::vec3& p : f.corners) tail.indices.push_back(tail.welder.add(p));
                tail.hints.push_back(f.normal);
            },
            [](std::size_t) { return false; });
        tail.ok = true;
    } catch (const std::exception&) {
        tail.ok = false; // the sequential parse meets the same input and reports it
    }
}

// Big files: the text from a "facet" token near the middle is parsed and welded on a second
// thread while this one parses and welds the part before it; then the second part's positions,
// in their order of first appearance there, are added to this welder, which numbers the new
// ones exactly as welding corner by corner would, and its indices are renumbered. Same
// positions, indices, normals and warnings as one thread, bit for bit: the second part is
// used only when the sequential parse reaches its start at the top of a facet loop (a "facet"
// word inside a solid's name line is not such a place) and it parsed to the end without an
// error; else this thread parses on from there as it always did.
// The facets as stored (welded positions, corner indices, the file's normals, warnings).
StlFacets parseAscii(std::string_view text, const std::string& name, std::size_t start) {
    AsciiParser parser{text, name, start};
    // Typical files spend 200-260 bytes a facet; the welder grows if this is short. The arrays
    // are reserved for twice that (address space only: pages are touched as they fill), so
    // they are not copied when a file is denser.
    std::size_t estimatedFacets = text.size() / 256 + 1;
    PositionWelder welder(estimatedFacets);
    StlFacets facets;
    facets.format = "stl-ascii";
    std::vector<std::uint32_t>& indices = facets.indices;
    std::vector<glm::vec3>& hints = facets.normals;
    reserveHuge(indices, 6 * estimatedFacets);
    reserveHuge(hints, 2 * estimatedFacets);
    std::size_t badNormals = 0;
    std::size_t firstBadNormal = 0;
    auto onFacet = [&](const AsciiFacet& f) {
        if (!f.normalFinite && badNormals++ == 0) firstBadNormal = f.normalStart;
        for (const glm::vec3& p : f.corners) indices.push_back(welder.add(p));
        hints.push_back(f.normal);
    };
    std::size_t facetCount = 0;

    AsciiTail tail;
    std::jthread tailThread;
    if (text.size() >= kParallelAsciiBytes && std::thread::hardware_concurrency() >= 2) {
        tail.start = nextFacetToken(text, start + (text.size() - start) / 2);
        if (tail.start != std::string_view::npos) {
            try {
                tailThread = std::jthread([&] { parseAsciiTail(text, name, tail); });
            } catch (const std::system_error&) {
            }
        }
    }
    // The tail thread writes only `tail`, declared before it: it is joined before `tail` goes,
    // also when this parse throws.
    bool done = false;
    bool inSolid = false;
    if (tailThread.joinable()) {
        done = parseAsciiFacets(parser, false, facetCount, onFacet,
                                [&](std::size_t pos) { return pos == tail.start; });
        tailThread.join();
        if (!done) {
            inSolid = true; // stopped at the top of a facet loop, at tail.start
            if (tail.ok && facetCount + tail.facets <= kMaxFacets) {
                if (tail.badNormals > 0 && badNormals == 0) firstBadNormal = tail.firstBadNormal;
                badNormals += tail.badNormals;
                std::vector<std::uint32_t> renumber;
                reserveHuge(renumber, tail.welder.positions.size());
                for (const glm::vec3& p : tail.welder.positions) renumber.push_back(welder.add(p));
                for (std::uint32_t i : tail.indices) indices.push_back(renumber[i]);
                hints.insert(hints.end(), tail.hints.begin(), tail.hints.end());
                done = true;
            }
        }
    }
    if (!done)
        parseAsciiFacets(parser, inSolid, facetCount, onFacet, [](std::size_t) { return false; });

    if (badNormals > 0)
        facets.warnings.push_back(formatSourceMessage(
            name, textPlace(text, firstBadNormal), "warning",
            std::to_string(badNormals) +
                " facet normal(s) NaN or infinite: recomputed from the vertices"));
    facets.positions = std::move(welder.positions);
    return facets;
}

Scene readAscii(std::string_view text, const std::string& name, std::size_t start,
                const StlOptions& options) {
    StlFacets facets = parseAscii(text, name, start);
    Scene scene;
    scene.format = facets.format;
    scene.warnings = std::move(facets.warnings);
    MeshBuildInput input;
    input.positions = facets.positions;
    input.indices = facets.indices;
    input.faceNormals = facets.normals;
    input.creaseAngleDegrees = options.creaseAngleDegrees;
    scene.meshes.push_back(buildDisplayMesh(input));
    scene.shapes.push_back(Shape{});
    return scene;
}

// ---------------------------------------------------------------------------------------------
// Binary

glm::u8vec4 expand555(unsigned r, unsigned g, unsigned b) {
    auto scale = [](unsigned c) { return std::uint8_t((c * 255 + 15) / 31); };
    return {scale(r), scale(g), scale(b), 255};
}

// Position of `key` in the 80-byte header with at least `payload` bytes after it, or npos.
std::size_t findInHeader(const unsigned char* header, std::string_view key, std::size_t payload) {
    std::string_view h(reinterpret_cast<const char*>(header), kHeaderBytes);
    std::size_t at = h.find(key);
    if (at == std::string_view::npos || at + key.size() + payload > kHeaderBytes)
        return std::string_view::npos;
    return at;
}

// The facet count of the header, checked against the file's size and the 32-bit index limit.
std::size_t binaryFacetCount(const unsigned char* data, std::size_t size, const std::string& name) {
    const std::uint64_t count = readU32(data + kHeaderBytes);
    const std::uint64_t needed = kBinaryPrefix + kFacetBytes * count;
    if (needed > size)
        throw LoadError(name, bytePlace(kHeaderBytes),
                        "binary STL facet count " + std::to_string(count) + " needs " +
                            std::to_string(needed) + " bytes but the file has " +
                            std::to_string(size) + " (truncated, or not an STL file)");
    if (count > kMaxFacets)
        throw LoadError(name, bytePlace(kHeaderBytes),
                        "too many facets (" + std::to_string(count) + ", at most " +
                            std::to_string(kMaxFacets) + ")");
    return static_cast<std::size_t>(count);
}

glm::vec3 facetVertex(const unsigned char* facetData, std::size_t f, int k) {
    glm::vec3 p;
    std::memcpy(&p, facetData + kFacetBytes * f + 12 + 12 * k, 12);
    return PositionWelder::canonical(p);
}

// Facet f's stored normal; false (and 0) when a component is NaN or infinite.
bool facetFileNormal(const unsigned char* facetData, std::size_t f, glm::vec3& normal) {
    std::memcpy(&normal, facetData + kFacetBytes * f, 12);
    if (std::isfinite(normal.x) && std::isfinite(normal.y) && std::isfinite(normal.z)) return true;
    normal = glm::vec3(0.0f);
    return false;
}

// Every facet's corners welded into `welder` (3 indices per facet into `indices`, sized by the
// caller); anyBit15: some attribute word has bit 15 set. A NaN or infinite coordinate throws
// LoadError.
void weldBinary(const unsigned char* facetData, std::size_t facets, const std::string& name,
                PositionWelder& welder, std::vector<std::uint32_t>& indices, bool& anyBit15) {
    // Welding in blocks: validate and hash a block's vertices (prefetching their table slots),
    // then add them, so the table's cache misses overlap (PositionWelder::prefetch).
    constexpr std::size_t kBlockFacets = 16;
    glm::vec3 blockPoints[3 * kBlockFacets];
    std::uint64_t blockHashes[3 * kBlockFacets];
    for (std::size_t blockBegin = 0; blockBegin < facets; blockBegin += kBlockFacets) {
        const std::size_t blockEnd = std::min(facets, blockBegin + kBlockFacets);
        for (std::size_t f = blockBegin; f < blockEnd; ++f) {
            const unsigned char* facet = facetData + kFacetBytes * f;
            std::array<std::uint32_t, 9> bits;
            std::memcpy(bits.data(), facet + 12, 36);
            std::uint32_t infOrNan = 0;
            for (int i = 0; i < 9; ++i) infOrNan |= ((bits[i] & 0x7F800000u) == 0x7F800000u) << i;
            if (infOrNan) {
                int i = std::countr_zero(infOrNan) + 3;
                throw LoadError(name, bytePlace(kBinaryPrefix + kFacetBytes * f + 4 * i),
                                "facet " + std::to_string(f) +
                                    ": vertex coordinate is NaN or infinite");
            }
            for (int k = 0; k < 3; ++k) {
                const std::size_t j = 3 * (f - blockBegin) + k;
                blockPoints[j] = facetVertex(facetData, f, k);
                blockHashes[j] = PositionWelder::hash(blockPoints[j]);
                welder.prefetch(blockHashes[j]);
            }
            anyBit15 |= (readU16(facet + 48) & 0x8000u) != 0;
        }
        for (std::size_t j = 0; j < 3 * (blockEnd - blockBegin); ++j)
            indices[3 * blockBegin + j] = welder.addHashed(blockPoints[j], blockHashes[j]);
    }
}

// The warnings every binary read gives: bytes after the last facet, non-finite normals.
void binaryWarnings(std::size_t size, std::size_t facets, std::size_t badNormals,
                    std::size_t firstBadNormal, const std::string& name,
                    std::vector<std::string>& warnings) {
    const std::size_t needed = kBinaryPrefix + kFacetBytes * facets;
    if (size > needed)
        warnings.push_back(formatSourceMessage(name, bytePlace(needed), "warning",
                                               std::to_string(size - needed) +
                                                   " byte(s) after the last facet ignored"));
    if (badNormals > 0)
        warnings.push_back(formatSourceMessage(
            name, bytePlace(firstBadNormal), "warning",
            std::to_string(badNormals) +
                " facet normal(s) NaN or infinite: recomputed from the vertices"));
}

StlFacets readBinaryFacets(const unsigned char* data, std::size_t size, const std::string& name) {
    const std::size_t facets = binaryFacetCount(data, size, name);
    const unsigned char* const facetData = data + kBinaryPrefix;
    StlFacets result;
    result.format = "stl-binary";
    PositionWelder welder(facets);
    reserveHuge(result.indices, 3 * facets);
    result.indices.resize(3 * facets);
    bool anyBit15 = false;
    weldBinary(facetData, facets, name, welder, result.indices, anyBit15);
    reserveHuge(result.normals, facets);
    result.normals.resize(facets);
    std::size_t badNormals = 0;
    std::size_t firstBadNormal = 0;
    for (std::size_t f = 0; f < facets; ++f)
        if (!facetFileNormal(facetData, f, result.normals[f]) && badNormals++ == 0)
            firstBadNormal = kBinaryPrefix + kFacetBytes * f;
    binaryWarnings(size, facets, badNormals, firstBadNormal, name, result.warnings);
    result.positions = std::move(welder.positions);
    return result;
}

Scene readBinary(const unsigned char* data, std::size_t size, const std::string& name,
                 const StlOptions& options) {
    // The count fits the file size, so these allocations are bounded by it.
    const std::size_t facets = binaryFacetCount(data, size, name);
    const unsigned char* const facetData = data + kBinaryPrefix;

    // Face normals need only the facet's own bytes, not the welded indices, so they are
    // computed on a second thread while this one welds (the two take about as long). Every
    // facet is computed by exactly one thread in the same way: the result does not depend on
    // the thread count. Corners are canonical() like welded positions, so the normals are
    // the ones buildDisplayMesh would compute from those (bit for bit).
    std::vector<glm::vec3> geometric, shading;
    reserveHuge(geometric, facets);
    reserveHuge(shading, facets);
    geometric.resize(facets);
    shading.resize(facets);
    // Corner weights too, when smoothing will use them.
    const bool smooth = options.creaseAngleDegrees > 0.0f;
    std::vector<float> weights;
    if (smooth) {
        reserveHuge(weights, 3 * facets);
        weights.resize(3 * facets);
    }
    std::size_t badNormals = 0;
    std::size_t firstBadNormal = 0;
    auto faceNormals = [&] {
        for (std::size_t f = 0; f < facets; ++f) {
            glm::vec3 hint;
            if (!facetFileNormal(facetData, f, hint) && badNormals++ == 0)
                firstBadNormal = kBinaryPrefix + kFacetBytes * f;
            const glm::vec3 a = facetVertex(facetData, f, 0), b = facetVertex(facetData, f, 1),
                            c = facetVertex(facetData, f, 2);
            FaceNormal n = computeFaceNormal(a, b, c, hint);
            geometric[f] = n.geometric;
            shading[f] = n.shading;
            if (smooth) {
                weights[3 * f] = cornerWeight(a, b, c);
                weights[3 * f + 1] = cornerWeight(b, c, a);
                weights[3 * f + 2] = cornerWeight(c, a, b);
            }
        }
    };
    // Declared after everything faceNormals writes: if welding throws (NaN coordinate), the
    // jthread joins before those vectors are destroyed. Small files: one thread is cheaper.
    // No thread to be had: this thread computes them after welding instead.
    std::jthread normalsThread;
    if (facets >= 20000) {
        try {
            normalsThread = std::jthread(faceNormals);
        } catch (const std::system_error&) {
        }
    }

    PositionWelder welder(facets);
    std::vector<std::uint32_t> indices;
    reserveHuge(indices, 3 * facets);
    indices.resize(3 * facets);
    bool anyBit15 = false;

    weldBinary(facetData, facets, name, welder, indices, anyBit15);
    if (normalsThread.joinable())
        normalsThread.join();
    else
        faceNormals();

    Scene scene;
    scene.format = "stl-binary";
    binaryWarnings(size, facets, badNormals, firstBadNormal, name, scene.warnings);

    // Colour convention.
    const std::size_t colorAt = findInHeader(data, "COLOR=", 4);
    StlColorMode mode = options.colorMode;
    if (mode == StlColorMode::Auto)
        mode = colorAt != std::string_view::npos ? StlColorMode::Magics
               : anyBit15                        ? StlColorMode::VisCam
                                                 : StlColorMode::Off;
    // Read from the file's bytes again rather than kept: an array of them would be 2 MB of
    // fresh memory per 1M facets, touched in 4 KiB pages.
    auto attributeOf = [&](std::size_t f) { return readU16(facetData + kFacetBytes * f + 48); };
    std::vector<glm::u8vec4> colors;
    if (mode == StlColorMode::Magics) {
        bool haveDefault = false;
        glm::u8vec4 defaultColor = kNeutralColor;
        if (colorAt != std::string_view::npos) {
            const unsigned char* c = data + colorAt + 6;
            defaultColor = {c[0], c[1], c[2], c[3]};
            haveDefault = true;
        }
        const std::size_t materialAt = findInHeader(data, "MATERIAL=", 12);
        if (materialAt != std::string_view::npos) {
            const unsigned char* m = data + materialAt + 9;
            auto rgba = [](const unsigned char* c) {
                return glm::vec4(c[0], c[1], c[2], c[3]) / 255.0f;
            };
            SceneMaterial material;
            material.name = "magics";
            material.diffuse = rgba(m);
            material.specular = rgba(m + 4);
            material.ambient = rgba(m + 8);
            scene.materials.push_back(material);
            defaultColor = {m[0], m[1], m[2], m[3]}; // material is preferred over colour
            haveDefault = true;
        }
        bool anyOwn = false;
        for (std::size_t f = 0; f < facets; ++f) anyOwn |= (attributeOf(f) & 0x8000u) == 0;
        if (haveDefault || anyOwn) {
            colors.resize(facets);
            for (std::size_t f = 0; f < facets; ++f) {
                unsigned a = attributeOf(f);
                colors[f] = (a & 0x8000u) ? defaultColor
                                          : expand555(a & 31u, (a >> 5) & 31u, (a >> 10) & 31u);
            }
        }
    } else if (mode == StlColorMode::VisCam && anyBit15) {
        colors.resize(facets);
        for (std::size_t f = 0; f < facets; ++f) {
            unsigned a = attributeOf(f);
            colors[f] =
                (a & 0x8000u) ? expand555((a >> 10) & 31u, (a >> 5) & 31u, a & 31u) : kNeutralColor;
        }
    }

    MeshBuildInput input;
    input.positions = welder.positions;
    input.indices = indices;
    input.geometricFaceNormals = geometric;
    input.shadingFaceNormals = shading;
    input.cornerWeights = weights;
    input.faceColors = colors;
    input.creaseAngleDegrees = options.creaseAngleDegrees;
    scene.meshes.push_back(buildDisplayMesh(input));
    Shape shape;
    if (!scene.materials.empty()) shape.material = 0;
    scene.shapes.push_back(shape);
    return scene;
}

// ---------------------------------------------------------------------------------------------
// Detection

// Offset just past a UTF-8 byte order mark and whitespace.
std::size_t textStart(std::string_view text) {
    std::size_t pos = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    while (pos < text.size() && isSpace(static_cast<unsigned char>(text[pos]))) ++pos;
    return pos;
}

bool keywordAt(std::string_view text, std::size_t pos, std::string_view keyword) {
    if (text.size() - pos < keyword.size()) return false;
    for (std::size_t i = 0; i < keyword.size(); ++i)
        if (lower(static_cast<unsigned char>(text[pos + i])) != keyword[i]) return false;
    std::size_t after = pos + keyword.size();
    return after == text.size() || isSpace(static_cast<unsigned char>(text[after]));
}

// After "solid NAME", is the next token "facet" or "endsolid", as in any ASCII file?
bool secondLineIsAscii(std::string_view text, std::size_t solidAt) {
    std::size_t pos = solidAt + 5;
    while (pos < text.size() && text[pos] != '\n' && text[pos] != '\r') ++pos;
    while (pos < text.size() && isSpace(static_cast<unsigned char>(text[pos]))) ++pos;
    return keywordAt(text, pos, "facet") || keywordAt(text, pos, "endsolid");
}

// The rule: a file is read as ASCII when, after an optional UTF-8 BOM and whitespace, it
// starts with the word "solid", its first 84 bytes hold no NUL byte (binary files with fewer
// than 2^24 facets always have one in the count at bytes 80-83), and either the token after
// the "solid" line is "facet" or "endsolid", or the size is not that of a binary file
// (84 + 50 * count) and the first 4096 bytes hold no NUL. Everything else is binary, where the
// count must fit the size; extra bytes after the last facet are ignored with a warning.
// Returns the offset where ASCII text starts, or nullopt for binary; throws for a file that
// is neither.
std::optional<std::size_t> asciiStart(std::span<const std::byte> data, const std::string& name) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    const std::size_t size = data.size();
    std::string_view text(reinterpret_cast<const char*>(bytes), size);
    if (size == 0) throw LoadError(name, bytePlace(0), "empty file (0 bytes)");

    const std::size_t start = textStart(text);
    const bool startsSolid = keywordAt(text, start, "solid");
    const bool headHasNul = std::memchr(bytes, 0, std::min(size, kBinaryPrefix)) != nullptr;
    const bool binarySizeExact =
        size >= kBinaryPrefix &&
        kBinaryPrefix + kFacetBytes * std::uint64_t(readU32(bytes + kHeaderBytes)) == size;

    // ASCII text never holds a NUL; binary facets nearly always do (0.0f, small counts).
    auto earlyNul = [&] { return std::memchr(bytes, 0, std::min<std::size_t>(size, 4096)); };
    if (startsSolid && !headHasNul &&
        (secondLineIsAscii(text, start) || (!binarySizeExact && !earlyNul())))
        return start;
    if (size < kBinaryPrefix)
        throw LoadError(name, bytePlace(0),
                        "not an STL file: not ASCII STL (no 'solid' followed by text at the "
                        "start) and too short for binary STL (" +
                            std::to_string(size) + " bytes, the header alone is 84)");
    return std::nullopt;
}

} // namespace

Scene readStl(std::span<const std::byte> data, const std::string& name, const StlOptions& options) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    if (std::optional<std::size_t> start = asciiStart(data, name))
        return readAscii(std::string_view(reinterpret_cast<const char*>(bytes), data.size()), name,
                         *start, options);
    return readBinary(bytes, data.size(), name, options);
}

StlFacets readStlFacets(std::span<const std::byte> data, const std::string& name) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    if (std::optional<std::size_t> start = asciiStart(data, name))
        return parseAscii(std::string_view(reinterpret_cast<const char*>(bytes), data.size()), name,
                          *start);
    return readBinaryFacets(bytes, data.size(), name);
}

Scene readStlFile(const std::string& path, const StlOptions& options) {
    FileBytes file = readWholeFile(path);
    return readStl(file.bytes(), path, options);
}

} // namespace facet
