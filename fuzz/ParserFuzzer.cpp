// libFuzzer target: one input is one scene file, parsed the way `pencil parse --json` parses it
// (the parser's own thread with its large stack, the standard include folder searched, the JSON
// written), except that #fopen cannot write. Bad input must end in a ParseError; any other exception, a crash, a sanitizer
// report, a hang or a runaway allocation is a finding.
#include "pencil/parser/Parser.h"
#include "pencil/parser/SceneJson.h"

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <streambuf>
#include <string>

namespace {

// Swallows #debug text and warnings, still formatting them.
class DiscardBuffer : public std::streambuf {
protected:
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static DiscardBuffer discard;
    static std::ostream sink(&discard);

    pencil::ParseOptions options;
    options.messages = &sink;
    // Unsupported features are skipped, so the rest of a distribution scene is parsed too.
    options.skipUnsupported = true;
    // Limits far below the defaults keep each input within the fuzzer's time and memory
    // (-timeout, -rss_limit_mb); reaching one is a located error like any other.
    options.maxIterations = 20'000;
    options.maxArrayElements = 20'000;
    options.maxStringLength = 64u << 10;
    options.maxObjects = 20'000;
    options.maxMacroDepth = 200;
    options.maxIncludeDepth = 16;
    options.maxFileBytes = 1u << 20;
    // #fopen may read, but never write: the fuzzer's inputs must not touch the file system.
    options.fileWrites = false;

    std::string text(reinterpret_cast<const char*>(data), size);
    try {
        pencil::Scene scene = pencil::parseSceneText(text, "fuzz.pov", options);
        pencil::writeSceneJson(sink, scene);
    } catch (const pencil::ParseError& e) {
        // The message must be complete: located, with its text.
        if (e.message().empty() || std::string(e.what()).find("error: ") == std::string::npos) __builtin_trap();
    }
    return 0;
}
