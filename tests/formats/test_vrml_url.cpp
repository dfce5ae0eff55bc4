// tests/formats/test_vrml_url.cpp: url -> local path (formats/vrml/vrml_url.h): relative and
// absolute paths, file: urls, other schemes refused, fragments, backslashes, DOS drives; the
// regular-file rule of readUrlFile.
#include "formats/load_error.h"
#include "formats/vrml/vrml_url.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace facet::vrml {
namespace {

TEST(VrmlUrl, PathsAndFileUrls) {
    EXPECT_EQ(localUrlPath("a.png", "/base").path, "/base/a.png");
    EXPECT_EQ(localUrlPath("sub/a.png#frag", "/base").path, "/base/sub/a.png");
    EXPECT_EQ(localUrlPath("/abs/a.png", "/base").path, "/abs/a.png");
    EXPECT_EQ(localUrlPath("tex\\a.png", "/base").path, "/base/tex/a.png");
    EXPECT_EQ(localUrlPath("file:///abs/my%20a.png", "/base").path, "/abs/my a.png");
    EXPECT_EQ(localUrlPath("FILE://localhost/abs/a.png", "/base").path, "/abs/a.png");
    EXPECT_EQ(localUrlPath("file:rel.png", "/base").path, "/base/rel.png");
    EXPECT_EQ(localUrlPath("C:/textures/a.png", "/base").path, "/base/C:/textures/a.png");
    EXPECT_EQ(localUrlPath("%41.png", "/base").path, "/base/%41.png"); // not a url: literal
}

TEST(VrmlUrl, NoNetworkAndNoEmptyUrls) {
    for (const char* url : {"http://example.com/a.png", "https://x/y.wrl", "ftp://h/a.png",
                            "urn:web3d:media:textures/a.png"}) {
        LocalUrlPath p = localUrlPath(url, "/base");
        EXPECT_TRUE(p.path.empty()) << url;
        EXPECT_EQ(p.reason, "not fetched: Facet reads local files only") << url;
    }
    EXPECT_EQ(localUrlPath("file://otherhost/a.png", "/base").reason,
              "not fetched: a file on another host");
    EXPECT_EQ(localUrlPath("", "/base").reason, "empty url");
    EXPECT_EQ(localUrlPath("#view", "/base").reason, "empty url");
}

TEST(VrmlUrl, ReadUrlFileTakesRegularFilesOnly) {
    const std::string dir = std::filesystem::temp_directory_path().string();
    try {
        readUrlFile(dir, 1000);
        ADD_FAILURE() << "a directory was read";
    } catch (const LoadError& e) {
        EXPECT_EQ(e.message(), "no such regular file") << e.what();
    }
    EXPECT_THROW(readUrlFile("/dev/null", 1000), LoadError);
}

} // namespace
} // namespace facet::vrml
