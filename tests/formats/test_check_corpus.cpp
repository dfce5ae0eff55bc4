// tests/formats/test_check_corpus.cpp: formats/check/ on every model of shared/corpus, and its
// counts against admesh's (Debian package admesh 0.98, scripts/setup.sh installs it) where both
// report the same quantity.
//
// admesh is run as `admesh --exact --normal-values FILE`:
// - --exact: only edges whose vertices are bit-identical match, as formats/check matches them
//   (welded by exact position). Without it admesh would also join "nearby" edges (its default
//   tolerance is the shortest edge; -n), closing seams that the file leaves open and that
//   `facet check` reports as open edges.
// - --normal-values: admesh's volume is sum(area * dot(stored normal, corner)) / 3 with the
//   file's normals, so a file with wrong or non-unit normals (numpystl_bwb: 4416 of 4464
//   normals 90 degrees off) gets a wrong volume; -v recomputes them from the vertex order
//   first, which is what formats/check's divergence-theorem volume uses.
// Compared: facets (admesh "Number of facets", original); open edges: admesh counts, per facet,
// edges left unmatched after pairing the facets of each edge two by two, so its total (1 x the
// facets with 1 disconnected edge + 2 x with 2 + 3 x with 3) is our open edges plus one for
// each non-manifold edge with an odd number of facets (assimp_3dsmax: 16 edges of 3 facets,
// none open: admesh says 16 disconnected); degenerate facets: admesh removes the facets with
// a repeated vertex (after exact matching) and counts those, ours are PartReport::
// repeatedVertexFacets (our DegenerateFacets also counts collinear facets, which admesh keeps);
// volume, where ours has one (closed and consistently oriented): admesh prints "%f" (6
// decimals) from float arithmetic, so |ours - admesh| <= 5e-7 + 1e-5 |admesh|.
#include "formats/check/edge_map.h"
#include "formats/check/mesh_check.h"
#include "formats/check/stored_facets.h"
#include "formats/model_file.h"
#include "formats/scene_view.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace facet {
namespace {

const std::string kCorpus = FACET_CORPUS_DIR;

std::vector<std::string> corpusFiles(bool stlOnly) {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
        const std::string name = entry.path().filename().string();
        if (name == "MANIFEST.tsv" || name == "README.md") continue;
        std::string ext = entry.path().extension().string();
        for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (!stlOnly || ext == ".stl") files.push_back(name);
    }
    std::sort(files.begin(), files.end());
    return files;
}

struct AdmeshResult {
    bool read = false;
    std::uint64_t facets = 0, disconnectedEdges = 0, degenerate = 0;
    double volume = 0;
};

bool haveAdmesh() {
    return std::system("admesh --version > /dev/null 2>&1") == 0;
}

// The counts of `admesh --exact --normal-values FILE` (admesh writes nothing but its report).
AdmeshResult admesh(const std::string& path) {
    AdmeshResult r;
    const std::string command = "admesh --exact --normal-values '" + path + "' 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char line[512];
    std::uint64_t a = 0, b = 0;
    double v = 0;
    while (std::fgets(line, sizeof line, pipe)) {
        const std::string text = line;
        auto after = [&](const char* key) {
            const std::size_t at = text.find(key);
            return at == std::string::npos ? nullptr : line + at + std::strlen(key);
        };
        if (const char* p = after("Number of facets                 :");
            p && std::sscanf(p, "%llu %llu", reinterpret_cast<unsigned long long*>(&a),
                             reinterpret_cast<unsigned long long*>(&b)) == 2) {
            r.facets = a;
            r.read = true;
        }
        for (int k = 1; k <= 3; ++k) {
            const std::string key =
                "Facets with " + std::to_string(k) + " disconnected edge" + (k > 1 ? "s" : " ");
            if (const char* p = after(key.c_str())) {
                const char* colon = std::strchr(p, ':');
                if (colon &&
                    std::sscanf(colon + 1, "%llu", reinterpret_cast<unsigned long long*>(&a)) == 1)
                    r.disconnectedEdges += std::uint64_t(k) * a;
            }
        }
        if (const char* p = after("Degenerate facets     :");
            p && std::sscanf(p, "%llu", reinterpret_cast<unsigned long long*>(&a)) == 1)
            r.degenerate = a;
        if (const char* p = after("Volume   :"); p && std::sscanf(p, "%lf", &v) == 1) r.volume = v;
    }
    const int status = pclose(pipe);
    r.read = r.read && status == 0;
    return r;
}

// Files admesh 0.98 cannot read, and why (its ASCII reader sizes the file from its line count
// and wants exactly one solid).
const std::map<std::string, std::string> kAdmeshUnreadable = {
    {"assimp_triangle_ascii.stl", "\"The input is an empty file\" (one facet)"},
    {"assimp_triangle_empty_solid_ascii.stl", "\"The input is an empty file\" (one facet)"},
    {"assimp_triangle_two_solids_ascii.stl", "two solids"},
    {"trimesh_empty_blender_binary.stl", "no facets"},
    {"trimesh_multibody_crlf_ascii.stl", "several solids"},
    {"trimesh_two_objects_mixed_case_ascii.stl", "two solids"},
};

TEST(CheckCorpus, CountsAgreeWithAdmesh) {
    if (!haveAdmesh()) GTEST_SKIP() << "admesh is not installed (scripts/setup.sh installs it)";
    std::size_t compared = 0, volumes = 0;
    for (const std::string& name : corpusFiles(true)) {
        SCOPED_TRACE(name);
        const std::string path = kCorpus + "/" + name;
        const AdmeshResult theirs = admesh(path);
        if (kAdmeshUnreadable.count(name)) {
            EXPECT_FALSE(theirs.read) << "admesh reads it now: compare it";
            continue;
        }
        ASSERT_TRUE(theirs.read) << "admesh failed on it";
        const StoredFacets stored = readStoredFacetsFile(path);
        ASSERT_EQ(stored.parts.size(), 1u);
        const FacetPart& part = stored.parts[0];
        const PartReport ours = checkFacetPart(part);
        EXPECT_EQ(ours.facets, theirs.facets);
        EXPECT_EQ(ours.repeatedVertexFacets, theirs.degenerate);
        // Open edges plus one per non-manifold edge with an odd number of facets.
        std::vector<std::uint8_t> repeated(part.facetCount(), 0);
        for (std::size_t f = 0; f < part.facetCount(); ++f)
            repeated[f] = part.indices[3 * f] == part.indices[3 * f + 1] ||
                          part.indices[3 * f + 1] == part.indices[3 * f + 2] ||
                          part.indices[3 * f + 2] == part.indices[3 * f];
        const EdgeMap edges = buildEdgeMap(part.indices, part.positions.size(), repeated);
        std::uint64_t oddNonManifold = 0;
        for (std::size_t e = 0; e < edges.edgeCount(); ++e)
            oddNonManifold += edges.sideCount(e) > 2 && edges.sideCount(e) % 2 == 1;
        EXPECT_EQ(ours[Rule::OpenEdges].count + oddNonManifold, theirs.disconnectedEdges);
        if (ours.volume) {
            EXPECT_NEAR(*ours.volume, theirs.volume, 5e-7 + 1e-5 * std::abs(theirs.volume));
            ++volumes;
        }
        ++compared;
    }
    // 13 STL files of the corpus are compared, 8 of them closed and consistent.
    EXPECT_EQ(compared, 13u);
    EXPECT_EQ(volumes, 8u);
}

// Every model of the corpus that the viewer reads is checked too, with the facets it draws:
// STL's facets in file order, VRML's triangles per drawn shape.
TEST(CheckCorpus, EveryModelChecksWithTheFacetsTheViewerDraws) {
    std::size_t checked = 0;
    for (const std::string& name : corpusFiles(false)) {
        SCOPED_TRACE(name);
        const std::string path = kCorpus + "/" + name;
        std::optional<Scene> scene;
        try {
            scene = readModelFile(path);
        } catch (const std::exception&) {
            EXPECT_ANY_THROW(readStoredFacetsFile(path)); // the same reader refuses it
            continue;
        }
        const StoredFacets stored = readStoredFacetsFile(path);
        EXPECT_EQ(stored.format, scene->format);
        std::uint64_t facets = 0;
        for (const FacetPart& part : stored.parts) {
            const PartReport report = checkFacetPart(part);
            EXPECT_EQ(report.facets, part.facetCount());
            facets += report.facets;
        }
        std::uint64_t drawn = 0;
        for (const Shape& shape : scene->shapes)
            if (drawnWithoutViewer(*scene, shape))
                drawn += scene->meshes[shape.mesh].triangleCount();
        EXPECT_EQ(facets, drawn);
        ++checked;
    }
    EXPECT_GE(checked, 35u);
}

} // namespace
} // namespace facet
