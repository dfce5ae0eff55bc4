// frontends/cli/cli11_fwd.h: the CLI11 names the frontends/cli headers mention, declared only.
//
// - Why: <CLI/CLI.hpp> (CLI11 2.1, header-only) defines a dozen global validator objects and
//   their constructors in every translation unit that includes it; that costs seconds per file
//   in a release build and about forty under ASan+UBSan. So the headers of frontends/cli/ name
//   CLI11's types through these declarations, and only the .cpp files that register or parse
//   options include <CLI/CLI.hpp>. Tests reach the parser through tests/support/parse_args.h.
// - Every CLI11 error derives from std::runtime_error (CLI::Error), so a caller without the
//   full header still catches them as std::exception and reads what().
#pragma once

namespace CLI {
class App;
class Option;
class Validator;
class ParseError;
} // namespace CLI
