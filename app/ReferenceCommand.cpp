// pencil reference SCENE -o REF.png [-W W] [-H H] [--bits 8|16] [--linear] [-I DIR] [-D NAME=VALUE]
//                  [--no-cache] [--cache-dir DIR]
#include "CommandLine.h"

#include "pencil/compare/Reference.h"
#include "pencil/parser/Parser.h"

#include <fstream>
#include <iostream>
#include <sstream>

namespace pencil::app {

int referenceCommand(std::vector<std::string> args) {
    ParseOptions parse;
    takeParseOptions(args, parse);
    ReferenceOptions ref;
    ref.includeDirs = parse.includeDirs;
    ref.declares = parse.declares;
    std::string output, scene;
    if (auto v = takeValue(args, "-o")) output = *v;
    if (auto v = takeValue(args, "-W")) ref.width = parseSize(*v, "-W", 65535);
    if (auto v = takeValue(args, "-H")) ref.height = parseSize(*v, "-H", 65535);
    if (auto v = takeValue(args, "--bits")) ref.bits = parseSize(*v, "--bits", 65535);
    if (auto v = takeValue(args, "--cache-dir")) ref.cacheDir = *v;
    ref.linear = takeFlag(args, "--linear");
    ref.useCache = !takeFlag(args, "--no-cache");
    bool quiet = takeFlag(args, "--quiet");
    for (const auto& a : args) {
        if (a.rfind("+O", 0) == 0 && a.size() > 2) output = a.substr(2);
        else if (a.rfind("+I", 0) == 0 && a.size() > 2) scene = a.substr(2);
        else if (a.rfind("+W", 0) == 0 && a.size() > 2) ref.width = parseSize(a.substr(2), "+W", 65535);
        else if (a.rfind("+H", 0) == 0 && a.size() > 2) ref.height = parseSize(a.substr(2), "+H", 65535);
        else if (!a.empty() && a[0] != '-' && a[0] != '+' && scene.empty()) scene = a;
        else throw UsageError{"unexpected argument '" + a + "'"};
    }
    if (scene.empty() || output.empty())
        throw UsageError{"usage: pencil reference SCENE -o REF.png [-W W] [-H H] [--bits 8|16] [--linear] "
                         "[-I DIR] [-D NAME=VALUE] [--no-cache] [--cache-dir DIR]"};
    if (ref.bits != 8 && ref.bits != 16) throw UsageError{"--bits must be 8 or 16"};
    checkOutputs({{scene, "the scene"}}, {{output, "the reference"}});

    // The files the scene reads decide the cache key; pencil's own parser knows them. A scene
    // with features pencil does not parse still gets a reference, keyed by the scene alone.
    std::vector<std::string> inputs;
    auto [headerWidth, headerHeight] = sceneHeaderSize(scene);
    try {
        std::ostringstream sink;
        ParseOptions tolerant = parse;
        tolerant.skipUnsupported = true;
        tolerant.messages = &sink;
        inputs = parseScene(scene, tolerant).filesRead;
    } catch (const ParseError&) {
        inputs = {scene};
    }
    if (ref.width == 0) ref.width = headerWidth;
    if (ref.height == 0) ref.height = headerHeight;

    try {
        ReferenceResult r = renderReference(scene, output, ref, inputs);
        if (!quiet) {
            if (r.fromCache) std::cerr << "pencil reference: " << output << " (cached)\n";
            else std::cerr << "pencil reference: " << output << " in " << r.seconds << " s: " << r.povrayCommand << "\n";
        }
    } catch (const ReferenceError& e) {
        std::cerr << "pencil reference: " << e.message << "\n";
        return 2;
    }
    return 0;
}

} // namespace pencil::app
