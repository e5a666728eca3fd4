#include "TestScene.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace pencil;
using namespace pencil::test;

TEST_CASE("errors are file:line:column with the source line and a caret", "[errors]") {
    std::string e = errorOf("#version 3.7;\nsphere { <0,0,0>, Radius }\n");
    CHECK(e == "test.pov:2:19: error: undeclared identifier 'Radius'\n"
               "    sphere { <0,0,0>, Radius }\n"
               "                      ^\n");
}

TEST_CASE("did-you-mean for misspelt identifiers and keywords", "[errors]") {
    CHECK(errorOf("#version 3.7;\n#declare MyRadius = 1;\nsphere { 0, MyRadios }\n").find("did you mean 'MyRadius'?") !=
          std::string::npos);
    CHECK(errorOf("#version 3.7;\nsphear { 0, 1 }\n").find("did you mean 'sphere'?") != std::string::npos);
}

TEST_CASE("errors inside an include name the include chain", "[errors]") {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / "pencil-error-test";
    fs::create_directories(dir);
    std::ofstream(dir / "inner.inc") << "#declare A = 1 / 0;\n";
    std::ofstream(dir / "main.pov") << "#version 3.7;\n#include \"inner.inc\"\n";
    std::string msg;
    try {
        parseScene((dir / "main.pov").string());
    } catch (const ParseError& e) {
        msg = e.what();
    }
    std::string inner = (dir / "inner.inc").lexically_normal().string();
    CHECK(msg.find(inner + ":1:16: error: division by zero") == 0);
    CHECK(msg.find("  included from " + (dir / "main.pov").string() + ":2:1") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("a missing include lists the folders searched", "[errors]") {
    ParseOptions o;
    o.includeDirs = {"/nonexistent-dir"};
    std::string e = errorOf("#version 3.7;\n#include \"nope.inc\"\n", o);
    CHECK(e.find("test.pov:2:10: error: cannot find include file \"nope.inc\"") == 0);
    CHECK(e.find("/nonexistent-dir") != std::string::npos);
}

TEST_CASE("runaway loops and recursion stop with a located error", "[errors][limits]") {
    ParseOptions o;
    o.maxIterations = 100;
    CHECK(errorOf("#version 3.7;\n#while (1)\n#end\n", o).find("test.pov:2:1: error: loop exceeded 100 iterations") == 0);
    CHECK(errorOf("#version 3.7;\n#macro R() R() #end\nR()\n").find("nested deeper than") != std::string::npos);
}

TEST_CASE("unclosed constructs", "[errors]") {
    CHECK(errorOf("#version 3.7;\nsphere { 0, 1\n").find("test.pov:3:1: error: expected '}' to close the 'sphere' block opened at test.pov:2:8") == 0);
    CHECK(errorOf("#version 3.7;\n#if (1)\nsphere { 0, 1 }\n").find("test.pov:2:1: error: missing #end") == 0);
    CHECK(errorOf("#version 3.7;\n/* open\n").find("test.pov:2:1: error: unterminated comment") == 0);
}

TEST_CASE("type errors, bad indices and out-of-range numbers", "[errors]") {
    CHECK(errorOf("#version 3.7;\n#declare S = \"a\";\nsphere { 0, S }\n").find("test.pov:3:13: error:") == 0);
    CHECK(errorOf("#version 3.7;\n#declare A = array[2];\n#declare B = A[5];\n").find("out of range") !=
          std::string::npos);
    // POV-Ray caps max_trace_level at 256 (with a warning) and takes anything under 1 as 1.
    CHECK(parseText("#version 3.7;\nglobal_settings { max_trace_level 1000 }\n").scene.settings.maxTraceLevel == 256);
    CHECK(parseText("#version 3.7;\nglobal_settings { max_trace_level -3 }\n").scene.settings.maxTraceLevel == 1);
    CHECK(errorOf("#version 3.7;\n#error \"stop here\"\n").find("test.pov:2:1: error: #error: stop here") == 0);
}

TEST_CASE("binary garbage is an error, not a crash", "[errors]") {
    std::string garbage("#version 3.7;\n\x7f\x45\x4c\x46\x02\x01", 20);
    CHECK(errorOf(garbage).find("test.pov:2:1: error: unexpected byte") == 0);
}

TEST_CASE("some warnings are shown once per scene, and all can be silenced", "[errors][warnings]") {
    std::string two = "sphere { 0, 1 bounded_by { box { -1, 1 } } }\nsphere { x, 1 bounded_by { box { 0, 2 } } }\n";
    std::string out = parseText(two).output;
    std::size_t first = out.find("bounded_by: only its bounding box is used");
    REQUIRE(first != std::string::npos);
    CHECK(out.find("bounded_by: only its bounding box is used", first + 1) == std::string::npos);
    ParseOptions quiet;
    quiet.warnings = false;
    CHECK(parseText(two, quiet).output.empty());
}
