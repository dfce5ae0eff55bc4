// frontends/cli/convert_command.h: `facet convert IN OUT`, a model rewritten as STL or VRML97.
//
// Contract
// - IN is any model formats/model_file.h reads. OUT's format: --format stl-binary | stl-ascii
//   | vrml2, else by OUT's extension (any case): .stl binary STL, .wrl / .vrml VRML97; another
//   extension without --format is a command-line error. Writers: formats/stl/stl_writer.h
//   (transforms baked, lines and points left out: a note says how many) and
//   formats/vrml/vrml_writer.h (visual data only). Binary STL carries the model's colours as
//   VisCAM/SolidView facet colours unless --no-color. VRML97 keeps the textures: ImageTexture
//   urls to the original image files, relative to OUT's directory, unless --embed-textures
//   (every texture's pixels in the file as a PixelTexture: OUT stands alone). STL has no
//   textures: a note says how many textured shapes lost theirs. The file is written to a
//   temporary name and renamed (formats/io/atomic_file.h), so a failed run leaves an existing OUT
//   untouched.
// - stdout: "wrote OUT (FORMAT, N triangles)"; the reader's warnings (grouped, every one with
//   --verbose: frontends/viewer/warning_summary.h) and the notes go to stderr.
// - Exit codes: 0 written, 1 IN unreadable or OUT not writable (the message names the file),
//   2 bad command line.
#pragma once

#include "frontends/cli/cli11_fwd.h"

#include <iosfwd>
#include <optional>
#include <string>

namespace facet {

struct ConvertCommandLine {
    std::string input;
    std::string output;
    std::string format; // empty: by extension
    bool noInline = false;
    float creaseAngle = 60.0f;
    bool noColor = false;
    bool embedTextures = false;
    bool verbose = false;
};

enum class OutputFormat { StlBinary, StlAscii, Vrml2 };

struct ConvertRequest {
    std::string input, output;
    OutputFormat format = OutputFormat::StlBinary;
    bool allowInline = true;
    float creaseAngle = 60.0f;
    bool facetColors = true;    // binary STL: VisCAM facet colours (formats/stl/stl_writer.h)
    bool embedTextures = false; // VRML97: PixelTextures only (formats/vrml/vrml_writer.h)
    bool verbose = false;       // every warning, not grouped
};

CLI::App* addConvertCommand(CLI::App& app, ConvertCommandLine& line);

// "stl-binary" ... ; nullopt for anything else.
std::optional<OutputFormat> parseOutputFormat(const std::string& name);
std::string outputFormatName(OutputFormat format);

// Throws CLI::ValidationError when the output format cannot be told.
ConvertRequest makeConvertRequest(const ConvertCommandLine& line);

int runConvert(const ConvertRequest& request, std::ostream& out, std::ostream& err);

} // namespace facet
