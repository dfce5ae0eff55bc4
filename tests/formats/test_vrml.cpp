// tests/formats/test_vrml.cpp: the VRML tokenizer, parser (both versions), the readers'
// node semantics, warnings and errors with their places, DEF/USE sharing, PROTO, Inline,
// gzip and format detection (model_file).
#include "formats/io/gzip.h"
#include "formats/load_error.h"
#include "formats/model_file.h"
#include "formats/vrml/vrml.h"
#include "formats/vrml/vrml_tokenizer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>
#include <zlib.h>

namespace facet {
namespace {

const std::string kData = std::string(FACET_TEST_DATA_DIR) + "/vrml/";

std::span<const std::byte> bytesOf(const std::string& s) {
    return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

Scene read(const std::string& text, const VrmlOptions& options = {}) {
    return readVrml(bytesOf(text), "t.wrl", options);
}

std::string errorOf(const std::string& text) {
    try {
        read(text);
    } catch (const LoadError& e) {
        return e.what();
    }
    return "no error";
}

bool hasWarning(const Scene& s, const std::string& text) {
    for (const std::string& w : s.warnings)
        if (w == text) return true;
    return false;
}

std::string allWarnings(const Scene& s) {
    std::string out;
    for (const std::string& w : s.warnings) out += w + "\n";
    return out;
}

double area(const Mesh& m) {
    double a = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        glm::dvec3 p0(m.positions[m.indices[t]]), p1(m.positions[m.indices[t + 1]]),
            p2(m.positions[m.indices[t + 2]]);
        a += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
    }
    return a;
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

// --- tokenizer --------------------------------------------------------------------------------

TEST(VrmlTokenizer, NumbersInEveryFormCadToolsWrite) {
    vrml::Tokenizer t("1, -1.5 .5 1e-3 1.E+2 +3 0x1F -0 0xFFFFFFFF", vrml::Version::V2);
    const double expected[] = {1, -1.5, 0.5, 1e-3, 100, 3, 31, 0, 4294967295.0};
    for (double e : expected) {
        vrml::Token k = t.next();
        ASSERT_EQ(k.kind, vrml::TokenKind::Number) << k.text;
        EXPECT_TRUE(k.valid) << k.text;
        EXPECT_EQ(k.number, e) << k.text;
    }
    EXPECT_EQ(t.next().kind, vrml::TokenKind::End);
}

// Long runs reserve the rest of their vector from an estimate (bytes to the next ']' at the
// bytes per number so far): a short estimate (a ']' in a comment, short numbers first, longer
// ones after) must still give every number, and the places after the run stay right.
TEST(VrmlTokenizer, LongNumberRunsWhateverTheSizeEstimate) {
    std::string text;
    std::vector<double> expected;
    for (int i = 0; i < 20000; ++i) {
        if (i == 4100) text += "# ] is no end\n";
        if (i < 6000) {
            text += std::to_string(i % 10) + ",";
            expected.push_back(i % 10);
        } else {
            text += std::to_string(i) + ".125 -0.5e-3\n";
            expected.push_back(i + 0.125);
            expected.push_back(-0.5e-3);
        }
    }
    text += " ] word";
    for (int start : {0, 4096}) { // from the first number, and from a vector already full
        vrml::Tokenizer t(text, vrml::Version::V2);
        std::vector<double> out(expected.begin(), expected.begin() + start);
        for (int i = 0; i < start; ++i) t.next();
        EXPECT_GT(t.appendNumbers(out), 0u);
        EXPECT_EQ(out, expected);
        vrml::Token bracket = t.next();
        EXPECT_EQ(bracket.kind, vrml::TokenKind::RBracket);
        EXPECT_EQ(bracket.line, 14002u);
        EXPECT_EQ(bracket.column, 2u);
        EXPECT_EQ(t.next().text, "word");
    }
}

// Runs with 4 MiB and more left to their ']' are scanned on two threads, the second from a
// line start near the middle (vrml_tokenizer.cpp appendNumbers). Whatever stands there, the
// numbers and the place of the token after the run are those of token-by-token scanning.
struct RunScan {
    std::vector<double> numbers;
    vrml::Token after;
    std::string afterText; // a copy: after.text may point into the tokenizer, gone with it
    std::size_t twoThreadRuns = 0;
};
RunScan scanByTokens(const std::string& text) {
    vrml::Tokenizer t(text, vrml::Version::V2);
    RunScan r;
    for (;;) {
        r.after = t.next();
        const bool hex = r.after.text.find_first_of("xX") != std::string_view::npos;
        if (r.after.kind != vrml::TokenKind::Number || !r.after.valid || hex) {
            r.afterText = std::string(r.after.text);
            return r;
        }
        r.numbers.push_back(r.after.number);
    }
}
RunScan scanByRun(const std::string& text) {
    vrml::Tokenizer t(text, vrml::Version::V2);
    RunScan r;
    t.appendNumbers(r.numbers);
    r.after = t.next();
    r.afterText = std::string(r.after.text);
    r.twoThreadRuns = t.twoThreadRuns();
    return r;
}
void expectSameRun(const std::string& text, bool twoThreads = true) {
    const RunScan tokens = scanByTokens(text), run = scanByRun(text);
    EXPECT_EQ(run.twoThreadRuns, twoThreads ? 1u : 0u);
    EXPECT_EQ(run.numbers.size(), tokens.numbers.size());
    EXPECT_TRUE(run.numbers == tokens.numbers);
    EXPECT_EQ(run.after.kind, tokens.after.kind);
    EXPECT_EQ(run.afterText, tokens.afterText);
    EXPECT_EQ(run.after.line, tokens.after.line);
    EXPECT_EQ(run.after.column, tokens.after.column);
}
// About 6 MB: lines of three numbers, every 97th line a comment, every 89th blank, CRLF every
// 13th, a lone CR every 211th, a comment with a ']' (where the split estimate ends) at line
// 190000; `end` inserted before line `endLine`.
std::vector<std::string> bigRunLines() {
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < 200000; ++i) {
        std::string line;
        if (i % 97 == 0) line += "  # 1 2 3, a comment\n";
        if (i == 190000) line += "  # ] is no end\n";
        if (i % 89 == 0) line += "\n";
        line += std::to_string(i) + ".25 -" + std::to_string(i % 1000) + "e-3, " +
                std::to_string(i * 7 % 100003) +
                (i % 211 == 0  ? ",\r"
                 : i % 13 == 0 ? ",\r\n"
                               : ",\n");
        lines.push_back(line);
    }
    return lines;
}
std::string bigRun(std::size_t endLine, const std::string& end) {
    static const std::vector<std::string> lines = bigRunLines();
    std::string text;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i == endLine) text += end;
        text += lines[i];
    }
    return text + " ]";
}
// The line where the second thread starts in bigRun(none): the first line start after the
// middle between the 4097th number and the first ']'.
std::size_t bigRunSplitLine() {
    const std::string text = bigRun(std::size_t(-1), "");
    vrml::Tokenizer t(text, vrml::Version::V2);
    for (int i = 0; i < 4096; ++i) t.next();
    const std::size_t from = t.next().begin;
    const std::size_t middle = from + (text.find(']', from) - from) / 2;
    const std::size_t split = text.find('\n', middle) + 1;
    std::size_t offset = 0, line = 0;
    for (const std::string& l : bigRunLines()) {
        if (offset >= split) break;
        offset += l.size();
        ++line;
    }
    return line;
}

TEST(VrmlTokenizer, BigRunsOnTwoThreadsScanAsTokensDo) {
    expectSameRun(bigRun(std::size_t(-1), ""));                // to the ']'
    expectSameRun(bigRun(150000, "0x1F "));                    // a hex number in the second half
    expectSameRun(bigRun(160000, "word "));                    // a word in the second half
    expectSameRun(bigRun(40000, "\"a string\nover lines\" ")); // ends in the first half
    const std::size_t split = bigRunSplitLine();
    for (std::size_t line = split - 2; line <= split + 2; ++line) { // where the halves meet
        expectSameRun(bigRun(line, "# a comment\n"));
        expectSameRun(bigRun(line, "1.2.3 "));
        expectSameRun(bigRun(line, "\n\r\n 7,\n"));
    }
    expectSameRun(bigRun(2000, "] "), false); // too little left to the ]: one thread
}

TEST(VrmlTokenizer, BadNumberInTheSecondHalfOfABigArrayHasItsPlace) {
    std::string text = "#VRML V2.0 utf8\nShape { geometry PointSet { coord Coordinate { point [\n";
    const std::string run = bigRun(170000, "1 2 3e+ ");
    text += run + " } } }\n";
    const std::size_t at = text.find("3e+ ");
    const std::size_t lineStart = text.find_last_of("\r\n", at) + 1;
    std::size_t line = 1;
    for (std::size_t i = 0; i < lineStart; ++i)
        if (text[i] == '\n' || (text[i] == '\r' && text[i + 1] != '\n')) ++line;
    EXPECT_EQ(errorOf(text), "t.wrl:" + std::to_string(line) + ":" +
                                 std::to_string(at - lineStart + 1) +
                                 ": error: expected a number, got '3e+'");
}

TEST(VrmlTokenizer, MalformedNumberIsFlagged) {
    vrml::Tokenizer t("1.2.3 4x", vrml::Version::V2);
    EXPECT_FALSE(t.next().valid);
    EXPECT_FALSE(t.next().valid);
}

TEST(VrmlTokenizer, StringsCommentsPunctuationAndPlaces) {
    vrml::Tokenizer t(
        "# comment\r\n  \"a\\\"b\\\\c\" { [ ] } # x\n\tFROM-NODE.field_1 \"two\nlines\" X",
        vrml::Version::V2);
    vrml::Token s = t.next();
    EXPECT_EQ(s.kind, vrml::TokenKind::String);
    EXPECT_EQ(std::string(s.text), "a\"b\\c");
    EXPECT_EQ(s.line, 2u);
    EXPECT_EQ(s.column, 3u);
    EXPECT_EQ(t.next().kind, vrml::TokenKind::LBrace);
    EXPECT_EQ(t.next().kind, vrml::TokenKind::LBracket);
    EXPECT_EQ(t.next().kind, vrml::TokenKind::RBracket);
    EXPECT_EQ(t.next().kind, vrml::TokenKind::RBrace);
    vrml::Token id = t.next();
    EXPECT_EQ(std::string(id.text), "FROM-NODE"); // '-' is an IdRestChar
    EXPECT_EQ(id.line, 3u);
    EXPECT_EQ(id.column, 2u);
    EXPECT_EQ(t.next().kind, vrml::TokenKind::Period);
    EXPECT_EQ(std::string(t.next().text), "field_1");
    EXPECT_EQ(std::string(t.next().text), "two\nlines");
    vrml::Token x = t.next();
    EXPECT_EQ(x.line, 4u);
    EXPECT_EQ(x.column, 8u);
}

TEST(VrmlTokenizer, BitMaskPunctuationOnlyInVrml1) {
    vrml::Tokenizer v1("(SIDES|TOP)", vrml::Version::V1);
    EXPECT_EQ(v1.next().kind, vrml::TokenKind::LParen);
    EXPECT_EQ(std::string(v1.next().text), "SIDES");
    EXPECT_EQ(v1.next().kind, vrml::TokenKind::Pipe);
    EXPECT_EQ(std::string(v1.next().text), "TOP");
    EXPECT_EQ(v1.next().kind, vrml::TokenKind::RParen);
    vrml::Tokenizer v2("a|b", vrml::Version::V2);
    EXPECT_EQ(std::string(v2.next().text), "a|b");
}

// --- errors -----------------------------------------------------------------------------------

TEST(VrmlErrors, MissingHeader) {
    EXPECT_EQ(errorOf("Group {}"),
              "t.wrl:1:1: error: expected '#VRML V1.0 ascii', '#VRML V2.0 utf8' or '#Inventor "
              "V2.1 ascii' header, got 'Group {}'");
}

TEST(VrmlErrors, SyntaxErrorNamesLineColumnExpectedAndGot) {
    EXPECT_EQ(errorOf("#VRML V2.0 utf8\nGroup {\n  children [ Shape { } ]\n  ]\n"),
              "t.wrl:4:3: error: expected a field name or '}', got ']'");
    EXPECT_EQ(errorOf("#VRML V2.0 utf8\nTransform { translation 1 2 3\n"),
              "t.wrl:3:1: error: expected '}' to close Transform, got end of file");
    EXPECT_EQ(errorOf("#VRML V2.0 utf8\nShape { geometry Box { size 1 2.x 3 } }"),
              "t.wrl:2:31: error: expected a number, got '2.x'");
    EXPECT_EQ(errorOf("#VRML V2.0 utf8\nShape ["),
              "t.wrl:2:7: error: expected '{' after the node type 'Shape', got '['");
    EXPECT_EQ(errorOf("#VRML V2.0 utf8\nROUTE a.b FROM c.d"),
              "t.wrl:2:11: error: expected 'TO', got 'FROM'");
    EXPECT_EQ(errorOf("#VRML V2.0 utf8\nShape { geometry Text { string \"abc } }"),
              "t.wrl:2:32: error: expected a field value, got 'unterminated string'");
}

TEST(VrmlErrors, NestingDepthIsAnErrorNotAStackOverflow) {
    std::string text = "#VRML V2.0 utf8\n";
    for (int i = 0; i < 100000; ++i) text += "Group { children ";
    std::string e = errorOf(text);
    EXPECT_NE(e.find("error: nesting deeper than 200 levels"), std::string::npos) << e;
    std::string lists = "#VRML V1.0 ascii\nInfo { string ";
    for (int i = 0; i < 100000; ++i) lists += "[";
    e = errorOf(lists);
    EXPECT_NE(e.find("error: expected a value or ']', got '['"), std::string::npos) << e;
}

// --- warnings ---------------------------------------------------------------------------------

TEST(VrmlWarnings, UnknownNodesAndFieldsAreSkippedBySyntax) {
    Scene s = read("#VRML V2.0 utf8\n"
                   "Fancy { a 1 2 3 b [ \"x\" ] c Box { } d TRUE }\n"
                   "Shape { wibble 3 geometry Box { } }\n");
    EXPECT_TRUE(hasWarning(s, "t.wrl:2:1: warning: unknown node type 'Fancy' skipped"))
        << allWarnings(s);
    EXPECT_TRUE(hasWarning(s, "t.wrl:3:9: warning: unknown field 'wibble' of Shape ignored"))
        << allWarnings(s);
    EXPECT_EQ(s.shapes.size(), 1u);
}

TEST(VrmlWarnings, OutOfRangeValuesAreClamped) {
    // KiCad StepUp writes ambientIntensity 2.018.
    Scene s = read("#VRML V2.0 utf8\nShape {\n appearance Appearance { material Material {\n"
                   "  diffuseColor 0.5 0.5 0.5 ambientIntensity 2.018 } }\n geometry Box { } }\n");
    EXPECT_TRUE(hasWarning(s, "t.wrl:4:45: warning: ambientIntensity 2.018 of Material out of "
                              "range [0, 1]: clamped to 1"))
        << allWarnings(s);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].ambient, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
}

TEST(VrmlWarnings, BadIndexDropsOnlyThatFace) {
    Scene s = read("#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n"
                   " coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
                   " coordIndex [ 0 1 2 -1 0 1 7 -1 ] } }\n");
    EXPECT_TRUE(hasWarning(s, "t.wrl:4:13: warning: 1 of 2 face(s) have a coordIndex outside "
                              "the 3 coordinates or a non-finite point: dropped"))
        << allWarnings(s);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].triangleCount(), 1u);
}

TEST(VrmlWarnings, UseOfAnUnknownNameAndBadNormalIndex) {
    Scene s = read("#VRML V2.0 utf8\nGroup { children [ USE Nothing ] }\n"
                   "Shape { geometry IndexedFaceSet {\n"
                   " coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
                   " normal Normal { vector [ 0 0 1 ] } normalIndex -1\n"
                   " coordIndex [ 0 1 2 ] } }\n");
    EXPECT_TRUE(hasWarning(s, "t.wrl:2:20: warning: USE Nothing: no node was DEF'd with that name"))
        << allWarnings(s);
    EXPECT_TRUE(hasWarning(s, "t.wrl:5:49: warning: 3 corner(s) have no valid normal "
                              "(normalIndex or Normal too short): computed ones used there"))
        << allWarnings(s);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].normals[0], glm::vec3(0, 0, 1));
}

// --- VRML97 nodes -------------------------------------------------------------------------------

// IndexedFaceSet welding (vrml_build.cpp faceSetMesh) adds the points first seen in blocks of
// corners: positions still come out in order of first appearance, a position given by two
// points is one vertex, whatever block boundaries fall where.
TEST(Vrml2, FaceSetWeldsPointsInOrderOfFirstAppearance) {
    constexpr int kSide = 20; // 20 x 20 grid, every point given twice (index i and i + 400)
    std::string text = "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { creaseAngle 3.14\n"
                       "coord Coordinate { point [\n";
    for (int copy = 0; copy < 2; ++copy)
        for (int i = 0; i < kSide * kSide; ++i)
            text += std::to_string(i % kSide) + " " + std::to_string(i / kSide) + " 0,\n";
    text += "] }\ncoordIndex [\n";
    std::vector<glm::vec3> firstSeen;
    unsigned seed = 12345;
    auto next = [&] { return seed = seed * 1103515245u + 12345u, (seed >> 16) & 0x7fff; };
    std::vector<int> cells((kSide - 1) * (kSide - 1));
    for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = int(c);
    for (std::size_t c = cells.size(); c > 1; --c) std::swap(cells[c - 1], cells[next() % c]);
    for (int cell : cells) {
        const int x = cell % (kSide - 1), y = cell / (kSide - 1);
        const int a = y * kSide + x, b = a + 1, c = a + kSide + 1, d = a + kSide;
        for (int corner : {a, b, c, -1, a, c, d, -1}) {
            if (corner < 0) {
                text += "-1\n";
                continue;
            }
            const glm::vec3 q(corner % kSide, corner / kSide, 0);
            if (std::find(firstSeen.begin(), firstSeen.end(), q) == firstSeen.end())
                firstSeen.push_back(q);
            text += std::to_string(corner + (next() % 2) * kSide * kSide) + " ";
        }
    }
    text += "] } }\n";
    const Scene s = read(text);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].positions, firstSeen);
    EXPECT_EQ(s.meshes[0].indices.size(), cells.size() * 6);
}

TEST(Vrml2, DefUseSharesTheMesh) {
    Scene s = readVrmlFile(kData + "def_use_v2.wrl");
    EXPECT_EQ(s.format, "vrml2");
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.shapes.size(), 2u);
    EXPECT_EQ(s.shapes[0].mesh, 0u);
    EXPECT_EQ(s.shapes[1].mesh, 0u);
    EXPECT_EQ(s.shapes[0].material, s.shapes[1].material);
    EXPECT_EQ(apply(s.shapes[1].transform, glm::vec3(0)), glm::vec3(5, 0, 0));
    EXPECT_EQ(s.meshes[0].triangleCount(), 2u);
    EXPECT_TRUE(s.shapes[0].solid);
    EXPECT_EQ(s.triangleCount(), 4u);
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
}

TEST(Vrml2, TransformFollowsTheStandardFormula) {
    // P' = T C R SR S -SR -C P with center (1,0,0), rotation 90 deg about z, scale 2 along x.
    Scene s = read("#VRML V2.0 utf8\nTransform { translation 0 0 5 center 1 0 0 "
                   "rotation 0 0 1 1.5707963 scale 2 1 1 children Shape { geometry Box { } } }");
    ASSERT_EQ(s.shapes.size(), 1u);
    glm::vec3 p = apply(s.shapes[0].transform, glm::vec3(2, 0, 0));
    // -C: (1,0,0); S: (2,0,0); R: (0,2,0); C: (1,2,0); T: (1,2,5).
    EXPECT_NEAR(p.x, 1.0f, 1e-6f);
    EXPECT_NEAR(p.y, 2.0f, 1e-6f);
    EXPECT_NEAR(p.z, 5.0f, 1e-6f);
    // scaleOrientation turns the scale axis: scale 2 along x, oriented 90 deg about z = along y.
    Scene o = read("#VRML V2.0 utf8\nTransform { scale 2 1 1 scaleOrientation 0 0 1 1.5707963 "
                   "children Shape { geometry Box { } } }");
    glm::vec3 q = apply(o.shapes[0].transform, glm::vec3(0, 1, 0));
    EXPECT_NEAR(q.x, 0.0f, 1e-6f);
    EXPECT_NEAR(q.y, 2.0f, 1e-6f);
}

TEST(Vrml2, SwitchShowsOnlyTheChosenChild) {
    const std::string head = "#VRML V2.0 utf8\nSwitch { ";
    const std::string tail =
        " choice [ Shape { geometry Box { } } Shape { geometry Sphere { } } ] }";
    EXPECT_EQ(read(head + tail).shapes.size(), 0u); // default -1
    EXPECT_EQ(read(head + "whichChoice 5" + tail).shapes.size(), 0u);
    Scene s = read(head + "whichChoice 1" + tail);
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_GT(s.meshes[0].triangleCount(), 12u); // the sphere, not the box
}

TEST(Vrml2, MaterialInGlTerms) {
    Scene s = read("#VRML V2.0 utf8\nShape { appearance Appearance { material Material { "
                   "diffuseColor 1 0.5 0 ambientIntensity 0.5 specularColor 0.25 0.25 0.25 "
                   "emissiveColor 0 0 1 shininess 0.5 transparency 0.25 } } geometry Box { } }");
    ASSERT_EQ(s.materials.size(), 1u);
    const SceneMaterial& m = s.materials[0];
    EXPECT_EQ(m.diffuse, glm::vec4(1, 0.5f, 0, 0.75f));
    EXPECT_EQ(m.ambient, glm::vec4(0.5f, 0.25f, 0, 1));
    EXPECT_EQ(m.specular, glm::vec4(0.25f, 0.25f, 0.25f, 1));
    EXPECT_EQ(m.emission, glm::vec4(0, 0, 1, 1));
    EXPECT_EQ(m.shininess, 64.0f);
    EXPECT_TRUE(m.lit);
    // No Material: unlit white (ISO/IEC 14772-1 6.3).
    Scene u = read("#VRML V2.0 utf8\nShape { geometry Box { } }");
    ASSERT_EQ(u.materials.size(), 1u);
    EXPECT_FALSE(u.materials[0].lit);
    EXPECT_EQ(u.materials[0].diffuse, glm::vec4(1));
}

TEST(Vrml2, ConcavePolygonIsEarClippedWithPerFaceColour) {
    Scene s = readVrmlFile(kData + "concave_v2.wrl");
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    EXPECT_EQ(m.triangleCount(), 4u);
    EXPECT_NEAR(area(m), 3.0, 1e-6); // a fan from vertex 0 would cover 3.5 (overlap)
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        glm::vec3 n = glm::cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                                 m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]);
        EXPECT_GT(n.z, 0.0f); // counter-clockwise kept
    }
    ASSERT_EQ(m.colors.size(), m.positions.size());
    for (glm::u8vec4 c : m.colors) EXPECT_EQ(c, glm::u8vec4(0, 255, 0, 255));
}

TEST(Vrml2, CcwFalseFlipsAndCreaseAngleSmooths) {
    const std::string cube =
        " coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0, 0 0 1, 1 0 1, 1 1 1, 0 1 1 ] }"
        " coordIndex [ 0 3 2 1 -1 4 5 6 7 -1 0 1 5 4 -1 2 3 7 6 -1 1 2 6 5 -1 3 0 4 7 -1 ] } }";
    Scene flat = read("#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {" + cube);
    EXPECT_EQ(flat.meshes[0].positions.size(), 36u); // creaseAngle 0: flat, nothing shared
    Scene smooth =
        read("#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { creaseAngle 3.14" + cube);
    EXPECT_EQ(smooth.meshes[0].positions.size(), 8u);
    Scene cw =
        read("#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { ccw FALSE solid FALSE" + cube);
    const Mesh& m = cw.meshes[0];
    glm::vec3 n = glm::cross(m.positions[m.indices[1]] - m.positions[m.indices[0]],
                             m.positions[m.indices[2]] - m.positions[m.indices[0]]);
    EXPECT_GT(n.z, 0.0f); // face 0 3 2 1 is clockwise seen from -z; ccw FALSE makes it face +z
    EXPECT_FALSE(cw.shapes[0].solid);
}

TEST(Vrml2, PerVertexColoursSplitVertices) {
    Scene s = read("#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { creaseAngle 3\n"
                   " coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }\n"
                   " color Color { color [ 1 0 0, 0 0 1 ] }\n"
                   " coordIndex [ 0 1 2 -1 0 2 3 -1 ] colorIndex [ 0 0 0 -1 1 1 1 -1 ] } }");
    const Mesh& m = s.meshes[0];
    EXPECT_EQ(m.positions.size(), 6u); // 0 and 2 split: red and blue
    ASSERT_EQ(m.colors.size(), 6u);
}

TEST(Vrml2, PrimitivesLightsViewpointsAndEnvironment) {
    Scene s = readVrmlFile(kData + "primitives_v2.wrl");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.shapes.size(), 4u);
    auto boundsOf = [&](std::size_t i) {
        Bounds b;
        for (glm::vec3 p : s.meshes[s.shapes[i].mesh].positions) b.extend(p);
        return b;
    };
    EXPECT_EQ(boundsOf(0).min, glm::vec3(-1, -2, -3));
    EXPECT_EQ(boundsOf(0).max, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.meshes[s.shapes[0].mesh].triangleCount(), 12u);
    EXPECT_NEAR(boundsOf(1).max.y, 2.0f, 1e-6f);
    EXPECT_NEAR(boundsOf(2).max.y, 1.5f, 1e-6f); // apex
    EXPECT_NEAR(boundsOf(2).min.y, -1.5f, 1e-6f);
    EXPECT_NEAR(boundsOf(2).max.z, 1.5f, 1e-6f);
    EXPECT_EQ(s.meshes[s.shapes[2].mesh].triangleCount(), 64u); // 32 side + 32 bottom
    EXPECT_EQ(s.meshes[s.shapes[3].mesh].triangleCount(), 96u); // 64 side + 32 bottom, no top
    EXPECT_NEAR(boundsOf(3).max.y, 0.5f, 1e-6f);
    for (const Mesh& m : s.meshes) checkMesh(m);
    ASSERT_EQ(s.viewpoints.size(), 1u);
    EXPECT_EQ(s.viewpoints[0].description, "front");
    EXPECT_EQ(s.viewpoints[0].fieldOfView, 0.5f);
    EXPECT_EQ(apply(s.viewpoints[0].cameraToWorld, glm::vec3(0)), glm::vec3(0, 0, 20));
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(s.lights[0].kind, SceneLight::Kind::Directional);
    EXPECT_EQ(s.lights[0].direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(s.lights[0].intensity, 0.5f);
    EXPECT_EQ(s.lights[1].position, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.lights[1].radius, 50.0f);
    EXPECT_EQ(s.lights[2].kind, SceneLight::Kind::Spot);
    EXPECT_EQ(s.lights[2].cutOffAngle, 0.5f);
    ASSERT_TRUE(s.background);
    EXPECT_EQ(*s.background, glm::vec3(0.1f, 0.2f, 0.3f));
    ASSERT_TRUE(s.fog);
    EXPECT_EQ(s.fog->visibilityRange, 100.0f);
    ASSERT_TRUE(s.headlight);
    EXPECT_FALSE(*s.headlight);
}

TEST(Vrml2, ProtoInstancesUseIsAndDefaults) {
    Scene s = readVrmlFile(kData + "proto_v2.wrl");
    ASSERT_EQ(s.shapes.size(), 2u);
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[*s.shapes[0].material].diffuse, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(s.materials[*s.shapes[1].material].diffuse, glm::vec4(0, 0, 1, 1)); // default
    Bounds b0, b1;
    for (glm::vec3 p : s.meshes[s.shapes[0].mesh].positions) b0.extend(p);
    for (glm::vec3 p : s.meshes[s.shapes[1].mesh].positions) b1.extend(p);
    EXPECT_EQ(b0.max, glm::vec3(0.5f)); // default size 1 1 1
    EXPECT_EQ(b1.max, glm::vec3(1.0f)); // size 2 2 2
    EXPECT_TRUE(hasWarning(s, kData +
                                  "proto_v2.wrl:10:1: warning: EXTERNPROTO Missing "
                                  "(missing.wrl#Missing) is not loaded: its instances are skipped"))
        << allWarnings(s);
    EXPECT_EQ(s.warnings.size(), 1u) << allWarnings(s); // ROUTE, TimeSensor: silent
}

TEST(Vrml2, IndexedLineSetAndPointSetAreStored) {
    Scene s =
        read("#VRML V2.0 utf8\nShape { geometry IndexedLineSet {\n"
             " coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] } coordIndex [ 0 1 2 -1 ] } }\n"
             "Shape { geometry PointSet { coord Coordinate { point [ 0 0 0, 1 0 0 ] } } }");
    ASSERT_EQ(s.lines.size(), 2u);
    EXPECT_EQ(s.lines[0].indices.size(), 4u); // 2 segments
    EXPECT_TRUE(s.lines[1].points);
    EXPECT_EQ(s.lines[1].positions.size(), 2u);
    EXPECT_TRUE(s.shapes.empty());
}

TEST(Vrml2, InlineLoadsRelativeFilesAndStopsCycles) {
    auto dir = std::filesystem::temp_directory_path() /
               ("facet_vrml_inline_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "child.wrl") << "#VRML V2.0 utf8\nShape { geometry Box { } }\n";
    std::ofstream(dir / "loop.wrl") << "#VRML V2.0 utf8\nInline { url \"loop.wrl\" }\n"
                                       "Shape { geometry Box { } }\n";
    std::ofstream(dir / "main.wrl") << "#VRML V2.0 utf8\nTransform { translation 1 0 0 children "
                                       "Inline { url [ \"missing.wrl\" \"child.wrl\" ] } }\n";
    Scene s = readVrmlFile((dir / "main.wrl").string());
    ASSERT_EQ(s.shapes.size(), 1u) << allWarnings(s);
    EXPECT_EQ(apply(s.shapes[0].transform, glm::vec3(0)), glm::vec3(1, 0, 0));
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s); // the second url worked
    Scene loop = readVrmlFile((dir / "loop.wrl").string());
    EXPECT_EQ(loop.shapes.size(), 1u);
    ASSERT_EQ(loop.warnings.size(), 1u);
    EXPECT_NE(loop.warnings[0].find("includes itself (cycle)"), std::string::npos)
        << loop.warnings[0];
    VrmlOptions off;
    off.allowInline = false;
    Scene none = readVrmlFile((dir / "main.wrl").string(), off);
    EXPECT_TRUE(none.shapes.empty());
    ASSERT_EQ(none.warnings.size(), 1u);
    EXPECT_NE(none.warnings[0].find("Inline is disabled"), std::string::npos);
    std::filesystem::remove_all(dir);
}

// --- VRML 1.0 -----------------------------------------------------------------------------------

TEST(Vrml1, SeparatorStateBindingsAndTransforms) {
    Scene s = readVrmlFile(kData + "separator_v1.wrl");
    EXPECT_EQ(s.format, "vrml1");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.shapes.size(), 2u);
    const Mesh& faces = s.meshes[s.shapes[0].mesh];
    ASSERT_EQ(faces.colors.size(), faces.positions.size()); // PER_FACE material -> colours
    EXPECT_EQ(faces.colors[faces.indices[0]], glm::u8vec4(255, 0, 0, 255));
    EXPECT_EQ(faces.colors[faces.indices[3]], glm::u8vec4(0, 255, 0, 255));
    EXPECT_TRUE(s.shapes[0].solid);
    // After the Separator: default material again, the Translation applies, Cube 1 x 2 x 3.
    const Shape& cube = s.shapes[1];
    EXPECT_EQ(s.materials[*cube.material].diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
    EXPECT_EQ(apply(cube.transform, glm::vec3(0)), glm::vec3(0, 0, 5));
    Bounds b;
    for (glm::vec3 p : s.meshes[cube.mesh].positions) b.extend(p);
    EXPECT_EQ(b.max, glm::vec3(0.5f, 1.0f, 1.5f));
    EXPECT_TRUE(s.meshes[cube.mesh].colors.empty());
}

TEST(Vrml1, ClockwiseOrderingNormalBindingAndMatrixTransform) {
    Scene s = read("#VRML V1.0 ascii\nSeparator {\n"
                   " MatrixTransform { matrix 1 0 0 0  0 1 0 0  0 0 1 0  7 8 9 1 }\n"
                   " ShapeHints { vertexOrdering CLOCKWISE }\n"
                   " Coordinate3 { point [ 0 0 0, 0 1 0, 1 0 0 ] }\n"
                   " Normal { vector [ 0 0 1, 1 0 0 ] }\n"
                   " NormalBinding { value PER_FACE_INDEXED }\n"
                   " IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] normalIndex [ 1 ] }\n}");
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(apply(s.shapes[0].transform, glm::vec3(0)), glm::vec3(7, 8, 9));
    const Mesh& m = s.meshes[0];
    glm::vec3 n = glm::cross(m.positions[m.indices[1]] - m.positions[m.indices[0]],
                             m.positions[m.indices[2]] - m.positions[m.indices[0]]);
    EXPECT_GT(n.z, 0.0f); // 0 1 2 is clockwise seen from +z; CLOCKWISE makes +z the front
    for (glm::vec3 v : m.normals) EXPECT_EQ(v, glm::vec3(1, 0, 0));
    EXPECT_FALSE(s.shapes[0].solid); // shapeType not SOLID
}

TEST(Vrml1, ConeAndCylinderPartsAndDefUse) {
    Scene s = read("#VRML V1.0 ascii\nSeparator {\n DEF C Cone { parts BOTTOM }\n"
                   " Translation { translation 5 0 0 }\n USE C\n"
                   " Cylinder { parts (SIDES | TOP) }\n}");
    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(s.shapes[0].mesh, s.shapes[1].mesh);
    EXPECT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[s.shapes[0].mesh].triangleCount(), 32u);
    EXPECT_EQ(s.meshes[s.shapes[2].mesh].triangleCount(), 96u);
}

TEST(Vrml1, InventorHeaderReadsAsVrml1) {
    Scene s = readModelFile(kData + "inventor_v1.iv");
    EXPECT_EQ(s.format, "vrml1");
    EXPECT_EQ(s.triangleCount(), 1u);
}

TEST(Vrml1, UnknownNodeWarnsWithPlace) {
    Scene s = read("#VRML V1.0 ascii\nSeparator {\n  Fancy { fields [ SFFloat a ] a 1 }\n"
                   "  Cube { }\n}");
    EXPECT_TRUE(hasWarning(s, "t.wrl:3:3: warning: unknown node type 'Fancy' skipped"))
        << allWarnings(s);
    EXPECT_EQ(s.shapes.size(), 1u);
}

// --- gzip and detection -------------------------------------------------------------------------

std::string gzipOf(const std::string& text) {
    z_stream zs{};
    EXPECT_EQ(deflateInit2(&zs, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
    std::string out(text.size() + 1024, '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
    zs.avail_in = static_cast<uInt>(text.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = static_cast<uInt>(out.size());
    EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    return out;
}

TEST(ModelFile, DetectsByContentAndInflatesGzip) {
    const std::string vrml = "#VRML V2.0 utf8\nShape { geometry Box { } }\n";
    const std::string gz = gzipOf(vrml);
    EXPECT_EQ(detectModelFormat(bytesOf(gz)), ModelFormat::Gzip);
    EXPECT_EQ(detectModelFormat(bytesOf(vrml)), ModelFormat::Vrml2);
    EXPECT_EQ(detectModelFormat(bytesOf("#VRML V1.0 ascii\n")), ModelFormat::Vrml1);
    EXPECT_EQ(detectModelFormat(bytesOf("solid x\n")), ModelFormat::Stl);
    Scene s = readModel(bytesOf(gz), "box.stl"); // the name does not matter
    EXPECT_EQ(s.format, "vrml2");
    EXPECT_EQ(s.triangleCount(), 12u);
    Scene stl = readModelFile(std::string(FACET_TEST_DATA_DIR) + "/stl/cube_ascii.stl");
    EXPECT_EQ(stl.format, "stl-ascii");
    EXPECT_EQ(stl.triangleCount(), 12u);
}

TEST(ModelFile, GzipErrors) {
    const std::string gz = gzipOf(std::string(100000, ' '));
    try {
        gunzip(bytesOf(gz), "big.gz", 1000);
        ADD_FAILURE() << "no error";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("inflated data is larger than 1000 bytes"),
                  std::string::npos)
            << e.what();
    }
    try {
        gunzip(bytesOf(gz.substr(0, gz.size() / 2)), "cut.gz", 1 << 20);
        ADD_FAILURE() << "no error";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace facet
