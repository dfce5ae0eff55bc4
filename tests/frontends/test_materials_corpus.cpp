// The compiled-in material table equals ../shared/docs/MATERIALS.tsv (label: corpus, because
// it reads the shared folder).
#include "frontends/viewer/materials.h"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace facet {
namespace {

glm::vec3 parseRgb(const std::string& field) {
    std::istringstream in(field);
    std::string r, g, b;
    in >> r >> g >> b;
    // strtof gives the same float as the compiler does for the same decimal literal.
    return {std::strtof(r.c_str(), nullptr), std::strtof(g.c_str(), nullptr),
            std::strtof(b.c_str(), nullptr)};
}

TEST(MaterialsCorpus, CompiledTableEqualsMaterialsTsv) {
    std::string path = std::string(FACET_CORPUS_DIR) + "/../docs/MATERIALS.tsv";
    std::ifstream in(path);
    ASSERT_TRUE(in) << "cannot open " << path;
    std::string line;
    std::size_t row = 0;
    bool sawHeader = false;
    auto presets = materialPresets();
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> fields;
        std::istringstream cells(line);
        for (std::string f; std::getline(cells, f, '\t');) fields.push_back(f);
        ASSERT_EQ(fields.size(), 5u) << line;
        if (!sawHeader) {
            EXPECT_EQ(fields[0], "name");
            sawHeader = true;
            continue;
        }
        ASSERT_LT(row, presets.size()) << "the TSV has more rows than the compiled table: " << line;
        const MaterialPreset& p = presets[row];
        EXPECT_EQ(p.name, fields[0]);
        EXPECT_EQ(p.ambient, parseRgb(fields[1])) << fields[0];
        EXPECT_EQ(p.diffuse, parseRgb(fields[2])) << fields[0];
        EXPECT_EQ(p.specular, parseRgb(fields[3])) << fields[0];
        EXPECT_EQ(p.shininess, std::strtof(fields[4].c_str(), nullptr)) << fields[0];
        ++row;
    }
    EXPECT_EQ(row, presets.size()) << "the compiled table has rows the TSV lacks";
}

} // namespace
} // namespace facet
