#pragma once
// Helpers: parse scene text in memory and capture what #debug printed.
#include "pencil/parser/Parser.h"

#include <sstream>
#include <string>

namespace pencil::test {

struct Parsed {
    Scene scene;
    std::string output; // #debug text and warnings
};

inline Parsed parseText(const std::string& text, ParseOptions options = {}) {
    std::ostringstream out;
    options.messages = &out;
    Parsed p{parseSceneText("#version 3.7;\n" + text, "test.pov", options), {}};
    p.output = out.str();
    return p;
}

// Everything #debug printed, without warnings.
inline std::string debugOutput(const std::string& text, ParseOptions options = {}) {
    std::string all = parseText(text, options).output;
    std::istringstream in(all);
    std::string line, kept;
    int skip = 0; // a warning is followed by its source line and caret
    while (std::getline(in, line)) {
        if (line.find(": warning: ") != std::string::npos) {
            skip = 2;
            continue;
        }
        if (skip > 0 && line.rfind("    ", 0) == 0) {
            --skip;
            continue;
        }
        skip = 0;
        kept += line + "\n";
    }
    return kept;
}

inline double evalFloat(const std::string& expr) {
    std::string out = debugOutput("#debug str(" + expr + ", 0, 15)\n");
    return std::stod(out);
}

// The error message parsing `text` produces ("" when it parses).
inline std::string errorOf(const std::string& text, ParseOptions options = {}) {
    std::ostringstream out;
    options.messages = &out;
    try {
        parseSceneText(text, "test.pov", options);
    } catch (const ParseError& e) {
        return e.what();
    }
    return "";
}

} // namespace pencil::test
