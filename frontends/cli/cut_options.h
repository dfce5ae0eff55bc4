// frontends/cli/cut_options.h: the `facet render` options of cut sections (--cut, --cut-offset,
// --cut-cap, --cut-cap-color, --cut-hatch) into ViewSettings::cut
// (frontends/viewer/cut_settings.h; what they draw: frontends/viewer/cut_sections.h).
//
// Contract
// - addCutOptions() registers the options on the render subcommand, writing into a
//   CutCommandLine; applyCutOptions() checks what CLI11 cannot and fills ViewSettings::cut.
// - Errors: CLI::ValidationError naming the option (exit 2): a --cut value that is none of
//   xy, xz, yz, -xy, -xz, -yz or A,B,C,D, a zero normal (A = B = C = 0), more than
//   kMaxClipPlanes (6) planes, --cut-offset without a named plane, --cut-cap, --cut-cap-color
//   or --cut-hatch without --cut; CLI11 itself refuses a non-number offset and colours
//   outside 0..1.
// - --cut-cap-color and --cut-hatch imply --cut-cap (both are drawn on the cap).
#pragma once

#include "frontends/cli/cli11_fwd.h"
#include "frontends/viewer/view_settings.h"

#include <array>
#include <string>
#include <vector>

namespace facet {

struct CutCommandLine {
    std::vector<std::string> cuts; // one per --cut, in order
    float offset = 0;
    bool cap = false;
    std::array<float, 3> capColor{0, 0, 0};
    bool hatch = false;

    CLI::Option* offsetOption = nullptr;
    CLI::Option* capColorOption = nullptr;
};

void addCutOptions(CLI::App& command, CutCommandLine& line);

// Throws CLI::ValidationError (see above).
void applyCutOptions(const CutCommandLine& line, ViewSettings& settings);

} // namespace facet
