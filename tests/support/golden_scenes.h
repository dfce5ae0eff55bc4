// tests/support/golden_scenes.h: the one list of golden pictures and the `facet render` command
// line that makes each, shared by the golden tests (tests/frontends) and the portable-pixels
// program (tests/portable/render_scenes.cpp), so that the two cannot drift apart.
//
// Contract
// - goldenScenes(): every tests/golden/NAME.png, once, with its model and render options
//   (resolution included). A unit test checks that the list and tests/golden/ hold the same
//   names.
// - modelPath(scene): the model's absolute path: under the source tree, or under
//   FACET_CORPUS_DIR (../shared/corpus) when scene.inCorpus.
// - renderArguments(scene, out, extra): `render MODEL MORE_MODELS... -o OUT OPTIONS... EXTRA...`,
//   the arguments for runFacetCommandLine (frontends/cli/cli.h) without the program name; the
//   command exits with scene.exitCode (1 only for a sheet with a model that cannot be read,
//   whose picture is written all the same).
// - goldenScene(name): the entry called NAME; throws std::out_of_range for an unknown name.
// - The list is built once and never changes; thread-safe to read.
#pragma once

#include <string>
#include <vector>

namespace facet::test {

struct GoldenScene {
    std::string name;                 // tests/golden/NAME.png
    std::string model;                // relative to the source tree, or to the corpus
    bool inCorpus = false;            // model is under ../shared/corpus (label: corpus)
    std::vector<std::string> options; // after `render MODEL -o OUT`
    // More models after MODEL, under the source tree: a sheet (frontends/cli/render_sheet.h).
    std::vector<std::string> moreModels = {};
    int exitCode = 0;
};

const std::vector<GoldenScene>& goldenScenes();
const GoldenScene& goldenScene(const std::string& name);
std::string modelPath(const GoldenScene& scene);
std::vector<std::string> renderArguments(const GoldenScene& scene, const std::string& out,
                                         const std::vector<std::string>& extra = {});

} // namespace facet::test
