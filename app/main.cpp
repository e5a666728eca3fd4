// pencil: POV-Ray-compatible scene tools. Subcommands: parse, reference (render and compare follow).
#include "CommandLine.h"

#include <iostream>
#include <string>
#include <vector>

namespace pencil::app {
int parseCommand(std::vector<std::string> args);
int referenceCommand(std::vector<std::string> args);
int renderCommand(std::vector<std::string> args);
int assembleCommand(std::vector<std::string> args);
int compareCommand(std::vector<std::string> args);
}

namespace {
const char* kUsage =
    "usage: pencil COMMAND [options]\n"
    "commands:\n"
    "  parse SCENE [--json] [-I DIR] [-D NAME=VALUE] [--skip-unsupported] [--max-iterations N]\n"
    "        read a POV-Ray 3.7 scene; print a summary, or the scene as JSON\n"
    "  render SCENE -o OUT.png|OUT.exr [-W W] [-H H] [--mode pencil|exact] [--tolerance T]\n"
    "         [--error-map FILE.png] [--threads N] [--bits 16] [--linear] [-I DIR] [-D NAME=VALUE]\n"
    "         [--stats] [--stats-json FILE] [--quiet]\n"
    "        render SCENE as POV-Ray 3.7 does: by pencils with a predicted error per pixel of at most T\n"
    "        8-bit steps (default 0.5; EXR stores it as error.R/G/B), or one exact ray per pixel;\n"
    "        +KFI/+KFF/+KI/+KF animate, --region X0,Y0,X1,Y1 or +SC/+SR/+EC/+ER render a part\n"
    "  assemble OUT PART...\n"
    "        add up parts rendered with --region into the whole image\n"
    "  reference SCENE -o REF.png [-W W] [-H H] [--bits 8|16] [--linear] [-I DIR] [-D NAME=VALUE]\n"
    "        render SCENE with the real POV-Ray 3.7, deterministically (cached)\n"
    "  compare OURS REF [--tolerance T] [--floor F] [--report FILE.json] [--heatmap FILE.png]\n"
    "        compare an image with a reference in linear light; exit 0: every pixel within, 1: not, 2: bad input\n";
}

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
        std::cout << kUsage;
        return args.empty() ? 2 : 0;
    }
    std::string command = args[0];
    args.erase(args.begin());
    // `pencil COMMAND --help` shows the same summary.
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") {
            std::cout << kUsage;
            return 0;
        }
    try {
        if (command == "parse") return pencil::app::parseCommand(args);
        if (command == "reference") return pencil::app::referenceCommand(args);
        if (command == "render") return pencil::app::renderCommand(args);
        if (command == "assemble") return pencil::app::assembleCommand(args);
        if (command == "compare") return pencil::app::compareCommand(args);
        std::cerr << "pencil: unknown command '" << command << "'\n" << kUsage;
        return 2;
    } catch (const pencil::app::UsageError& e) {
        std::cerr << "pencil " << command << ": " << e.message << "\n";
        return 2;
    } catch (const pencil::ParseError& e) {
        std::cerr << e.what();
        return 2;
    } catch (const std::bad_alloc&) {
        std::cerr << "pencil: out of memory\n";
        return 2;
    } catch (const std::exception& e) {
        // Anything else (an image that cannot be written, a file system error) is reported,
        // never a crash.
        std::cerr << "pencil " << command << ": " << e.what() << "\n";
        return 2;
    }
}
