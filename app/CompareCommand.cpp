// pencil compare OURS REF [--tolerance T] [--floor F] [--report FILE.json] [--heatmap FILE.png]
// Exit status: 0 every pixel within the allowance, 1 some are not, 2 bad input.
#include "CommandLine.h"

#include "pencil/compare/AtomicFile.h"
#include "pencil/compare/ComparisonReport.h"
#include "pencil/compare/Heatmap.h"
#include "pencil/compare/ImageComparison.h"
#include "pencil/compare/ImageIO.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace pencil::app {

namespace {

const char* kCompareUsage =
    "usage: pencil compare OURS REF [--tolerance T] [--floor F] [--report FILE.json] [--heatmap FILE.png]";

// A non-negative linear value; "1e-3" and "0.001" alike.
double linearValue(const std::string& s, const std::string& option) {
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end || !std::isfinite(v) || v < 0)
        throw UsageError{"option " + option + " needs a non-negative number, got '" + s + "'"};
    return v;
}

} // namespace

int compareCommand(std::vector<std::string> args) {
    ComparisonOptions options;
    if (auto v = takeValue(args, "--tolerance")) options.tolerance = linearValue(*v, "--tolerance");
    if (auto v = takeValue(args, "--floor")) options.floor = linearValue(*v, "--floor");
    auto report = takeValue(args, "--report");
    auto heatmap = takeValue(args, "--heatmap");
    bool quiet = takeFlag(args, "--quiet");
    std::vector<std::string> files;
    for (const auto& a : args) {
        if (a.size() > 1 && a[0] == '-') throw UsageError{"unknown option '" + a + "'\n" + kCompareUsage};
        files.push_back(a);
    }
    if (files.size() != 2) throw UsageError{kCompareUsage};

    checkOutputs({{files[0], "the image compared"}, {files[1], "the reference"}},
                 {{report.value_or(""), "--report"}, {heatmap.value_or(""), "--heatmap"}});
    ComparisonNames names{files[0], files[1], ""};
    try {
        LinearImage ours = readImage(files[0]);
        LinearImage ref = readImage(files[1]);
        names.refEncoding = encodingName(ref);
        ComparisonResult result = compareImages(ours, ref, options);
        if (!quiet) std::cout << comparisonTable(result, options, names);
        if (report) writeTextFileAtomically(*report, comparisonJson(result, options, names));
        if (heatmap) writePng(*heatmap, differenceHeatmap(ours, ref, options), 8, false);
        return result.passed() ? 0 : 1;
    } catch (const ImageError& e) {
        std::cerr << "pencil compare: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        // Anything else a library throws (a filesystem error, say) is still bad input, not a crash.
        std::cerr << "pencil compare: " << e.what() << "\n";
        return 2;
    }
}

} // namespace pencil::app
