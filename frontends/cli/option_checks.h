// frontends/cli/option_checks.h: CLI11 validators for numeric options, shared by the option files
// of the view topics (fog, camera, grid, turntable).
//
// Contract
// - finiteNumberIn(lo, hi, openLow, openHigh): the text is one finite number (no trailing text,
//   no nan or inf) in [lo, hi], with either end open as asked; the message CLI11 prints names
//   the option and says "'TEXT' is not a number in [lo, hi]". finiteNumber(): any finite number.
// - Validators are values; thread-safe.
#pragma once

#include <CLI/CLI.hpp>

namespace facet {

CLI::Validator finiteNumberIn(double lo, double hi, bool openLow, bool openHigh);
CLI::Validator finiteNumber();

} // namespace facet
