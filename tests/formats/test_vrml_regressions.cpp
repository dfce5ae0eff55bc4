// Inputs that once crashed a reader (found by the fuzzers), kept as tests: each must read or fail
// with a LoadError, never crash. Run under ASan in the sanitizer stage of scripts/test.sh.
#include "formats/load_error.h"
#include "formats/model_file.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace facet {
namespace {

TEST(VrmlRegressions, EveryFileReadsOrFailsCleanly) {
    const std::filesystem::path dir =
        std::filesystem::path(FACET_TEST_DATA_DIR) / "vrml" / "regressions";
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++files;
        try {
            Scene scene = readModelFile(entry.path().string());
            for (const Mesh& mesh : scene.meshes) checkMesh(mesh);
        } catch (const LoadError& e) {
            EXPECT_NE(std::string(e.what()).find(entry.path().filename().string()),
                      std::string::npos)
                << e.what();
        }
    }
    EXPECT_GE(files, 1);
}

} // namespace
} // namespace facet
