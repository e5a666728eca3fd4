// pencil assemble OUT PART... : puts an image together from parts rendered separately with
// --region / +SR +ER +SC +EC (each part is the full size, zero outside its region). Parts are
// disjoint, so adding them is exact and the result is bit-identical to a whole render.
#include "CommandLine.h"

#include "pencil/compare/ImageIO.h"

#include <filesystem>
#include <iostream>

namespace pencil::app {

int assembleCommand(std::vector<std::string> args) {
    bool quiet = takeFlag(args, "--quiet");
    if (args.size() < 2) throw UsageError{"usage: pencil assemble OUT.png|OUT.exr PART... (parts from --region renders)"};
    std::string output = args[0];
    std::vector<NamedPath> parts;
    for (std::size_t i = 1; i < args.size(); ++i) parts.push_back({args[i], "part " + std::to_string(i)});
    checkOutputs(parts, {{output, "the assembled image"}});
    LinearImage sum;
    std::vector<float> error;
    for (std::size_t i = 1; i < args.size(); ++i) {
        LinearImage part = readImage(args[i]);
        if (i == 1) {
            sum = part;
            continue;
        }
        if (part.width != sum.width || part.height != sum.height)
            throw UsageError{"'" + args[i] + "' is " + std::to_string(part.width) + "x" + std::to_string(part.height) +
                             ", the first part " + std::to_string(sum.width) + "x" + std::to_string(sum.height)};
        for (std::size_t k = 0; k < sum.rgb.size(); ++k) sum.rgb[k] += part.rgb[k];
        if (!sum.error.empty() && part.error.size() == sum.error.size())
            for (std::size_t k = 0; k < sum.error.size(); ++k) sum.error[k] += part.error[k];
    }
    std::string ext = std::filesystem::path(output).extension().string();
    if (ext == ".exr") writeExr(output, sum);
    else if (ext == ".png") writePng(output, sum, sum.bits == 16 ? 16 : 8, !sum.srgb);
    else throw UsageError{"cannot tell the image format of '" + output + "': use a .png or .exr name"};
    if (!quiet) std::cerr << "pencil assemble: " << output << " from " << args.size() - 1 << " parts\n";
    return 0;
}

} // namespace pencil::app
