#include "frontends/cli/convert_command.h"

#include "formats/io/ascii_case.h"
#include "formats/load_error.h"
#include "formats/stl/stl_writer.h"
#include "formats/vrml/vrml_writer.h"
#include "frontends/cli/cli.h"
#include "frontends/viewer/load_model.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>

namespace facet {

std::optional<OutputFormat> parseOutputFormat(const std::string& name) {
    if (name == "stl-binary") return OutputFormat::StlBinary;
    if (name == "stl-ascii") return OutputFormat::StlAscii;
    if (name == "vrml2") return OutputFormat::Vrml2;
    return std::nullopt;
}

std::string outputFormatName(OutputFormat format) {
    switch (format) {
    case OutputFormat::StlBinary:
        return "stl-binary";
    case OutputFormat::StlAscii:
        return "stl-ascii";
    case OutputFormat::Vrml2:
        return "vrml2";
    }
    return "stl-binary";
}

CLI::App* addConvertCommand(CLI::App& app, ConvertCommandLine& line) {
    CLI::App* cmd =
        app.add_subcommand("convert", "Write a model as binary or ASCII STL, or as compact VRML97");
    cmd->add_option("input", line.input, "The model to read (STL, VRML 1.0, VRML97, gzip)")
        ->required();
    cmd->add_option("output", line.output,
                    "The file to write (.stl: binary STL, .wrl/.vrml: VRML97, unless --format)")
        ->required();
    cmd->add_option("--format", line.format,
                    "stl-binary, stl-ascii or vrml2 (default: by extension)")
        ->check(CLI::Validator(
            [](std::string& v) -> std::string {
                if (parseOutputFormat(v)) return {};
                return "'" + v + "' is not one of: stl-binary, stl-ascii, vrml2";
            },
            "", ""));
    cmd->add_option("--crease-angle", line.creaseAngle,
                    "STL input: edges whose facets differ by less than DEG degrees are smoothed")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 180.0f));
    cmd->add_flag("--no-inline", line.noInline, "Do not read Inline / WWWInline files");
    cmd->add_flag("--no-color", line.noColor,
                  "Binary STL: write no facet colours (default: VisCAM colours when the model "
                  "has colours)");
    cmd->add_flag("--embed-textures", line.embedTextures,
                  "VRML97: write every texture's pixels into the file (PixelTexture), so that it "
                  "stands alone (default: ImageTexture urls to the original image files, "
                  "relative to the output's directory)");
    addVerboseFlag(*cmd, line.verbose);
    return cmd;
}

ConvertRequest makeConvertRequest(const ConvertCommandLine& line) {
    ConvertRequest r;
    r.input = line.input;
    r.output = line.output;
    r.allowInline = !line.noInline;
    r.creaseAngle = line.creaseAngle;
    r.facetColors = !line.noColor;
    r.embedTextures = line.embedTextures;
    r.verbose = line.verbose;
    if (!line.format.empty()) {
        r.format = *parseOutputFormat(line.format);
        return r;
    }
    std::string ext = asciiLowercase(std::filesystem::path(line.output).extension().string());
    if (ext == ".stl")
        r.format = OutputFormat::StlBinary;
    else if (ext == ".wrl" || ext == ".vrml")
        r.format = OutputFormat::Vrml2;
    else
        throw CLI::ValidationError("--format", "cannot tell the output format from '" +
                                                   line.output + "': use .stl, .wrl or --format");
    return r;
}

int runConvert(const ConvertRequest& request, std::ostream& out, std::ostream& err) {
    Scene scene;
    try {
        ModelOptions options;
        options.stl.creaseAngleDegrees = request.creaseAngle;
        options.vrml.allowInline = request.allowInline;
        scene = loadModel(request.input, options);
    } catch (const std::exception& e) {
        err << errorNamingFile(request.input, e) << "\n";
        return 1;
    }
    printWarnings(scene.warnings, request.verbose, err);
    try {
        if (request.format == OutputFormat::Vrml2) {
            writeVrmlFile(request.output, scene, request.embedTextures);
        } else {
            if (!scene.lines.empty())
                err << request.input << ": note: " << scene.lines.size()
                    << " line/point sets left out (STL has only triangles)\n";
            const auto textured =
                std::count_if(scene.shapes.begin(), scene.shapes.end(),
                              [](const Shape& s) { return s.texture.has_value(); });
            if (textured > 0)
                err << request.input << ": note: the textures of " << textured
                    << " shape(s) left out (STL has no textures)\n";
            writeStlFile(request.output, scene,
                         request.format == OutputFormat::StlAscii ? StlEncoding::Ascii
                                                                  : StlEncoding::Binary,
                         request.facetColors);
        }
    } catch (const std::exception& e) {
        err << errorNamingFile(request.output, e) << "\n";
        return 1;
    }
    out << "wrote " << request.output << " (" << outputFormatName(request.format) << ", "
        << scene.triangleCount() << " triangles)\n";
    return 0;
}

} // namespace facet
