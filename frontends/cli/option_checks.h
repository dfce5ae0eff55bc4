// frontends/cli/option_checks.h: the one home of the checks every option file of frontends/cli/
// shares: CLI11 validators for text and numbers, and whether an option was given.
//
// Contract
// - textCheck(ok, what): passes the text when ok(text); otherwise CLI11 reports, naming the
//   option, "'TEXT' is not WHAT" (exit 2).
// - finiteNumberIn(lo, hi, openLow, openHigh): the text is one number as a float holds it (no
//   trailing text, no nan or inf, nothing beyond float's range: the option targets are floats)
//   in [lo, hi], either end open as asked; the message is "'TEXT' is not a number in [lo, hi]"
//   (round brackets for open ends). finiteNumber(): any such number, "'TEXT' is not a finite
//   number".
// - optionGiven(option): the option is registered (not null) and was given at least once.
// - Validators are values; thread-safe. CLI11 is only declared here (frontends/cli/cli11_fwd.h).
#pragma once

#include "frontends/cli/cli11_fwd.h"

#include <functional>
#include <string>

namespace facet {

CLI::Validator textCheck(std::function<bool(const std::string&)> ok, std::string what);
CLI::Validator finiteNumberIn(float lo, float hi, bool openLow, bool openHigh);
CLI::Validator finiteNumber();
bool optionGiven(const CLI::Option* option);

} // namespace facet
