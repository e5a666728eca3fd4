// pencil reference SCENE -o REF.png [-W W] [-H H] [--bits 8|16] [--linear] [-I DIR] [-D NAME=VALUE]
//                  [--no-cache] [--cache-dir DIR]
#include "CommandLine.h"

#include "pencil/compare/Reference.h"
#include "pencil/parser/Parser.h"

#include <fstream>
#include <iostream>
#include <sstream>

namespace pencil::app {

namespace {
int positive(const std::string& s, const std::string& what) {
    char* end = nullptr;
    long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end || v <= 0 || v > 65535) throw UsageError{what + " needs a positive size, got '" + s + "'"};
    return static_cast<int>(v);
}
} // namespace

int referenceCommand(std::vector<std::string> args) {
    ParseOptions parse;
    takeParseOptions(args, parse);
    ReferenceOptions ref;
    ref.includeDirs = parse.includeDirs;
    ref.declares = parse.declares;
    std::string output, scene;
    if (auto v = takeValue(args, "-o")) output = *v;
    if (auto v = takeValue(args, "-W")) ref.width = positive(*v, "-W");
    if (auto v = takeValue(args, "-H")) ref.height = positive(*v, "-H");
    if (auto v = takeValue(args, "--bits")) ref.bits = positive(*v, "--bits");
    if (auto v = takeValue(args, "--cache-dir")) ref.cacheDir = *v;
    ref.linear = takeFlag(args, "--linear");
    ref.useCache = !takeFlag(args, "--no-cache");
    bool quiet = takeFlag(args, "--quiet");
    for (const auto& a : args) {
        if (a.rfind("+O", 0) == 0 && a.size() > 2) output = a.substr(2);
        else if (a.rfind("+I", 0) == 0 && a.size() > 2) scene = a.substr(2);
        else if (a.rfind("+W", 0) == 0 && a.size() > 2) ref.width = positive(a.substr(2), "+W");
        else if (a.rfind("+H", 0) == 0 && a.size() > 2) ref.height = positive(a.substr(2), "+H");
        else if (!a.empty() && a[0] != '-' && a[0] != '+' && scene.empty()) scene = a;
        else throw UsageError{"unexpected argument '" + a + "'"};
    }
    if (scene.empty() || output.empty())
        throw UsageError{"usage: pencil reference SCENE -o REF.png [-W W] [-H H] [--bits 8|16] [--linear] "
                         "[-I DIR] [-D NAME=VALUE] [--no-cache] [--cache-dir DIR]"};
    if (ref.bits != 8 && ref.bits != 16) throw UsageError{"--bits must be 8 or 16"};

    // The files the scene reads decide the cache key; pencil's own parser knows them. A scene
    // with features pencil does not parse still gets a reference, keyed by the scene alone.
    std::vector<std::string> inputs;
    std::ifstream in(scene);
    if (!in) throw UsageError{"cannot read the scene '" + scene + "'"};
    std::ostringstream text;
    text << in.rdbuf();
    auto [hw, hh] = headerImageSize(text.str());
    try {
        std::ostringstream sink;
        ParseOptions tolerant = parse;
        tolerant.skipUnsupported = true;
        tolerant.messages = &sink;
        inputs = parseScene(scene, tolerant).filesRead;
    } catch (const ParseError&) {
        inputs = {scene};
    }
    if (ref.width == 0) ref.width = hw.value_or(320);
    if (ref.height == 0) ref.height = hh.value_or(240);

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
