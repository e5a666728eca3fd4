// pencil parse SCENE [--json] [-I DIR] [-D NAME=VALUE] [--skip-unsupported] [--max-iterations N]
#include "CommandLine.h"

#include "pencil/parser/SceneJson.h"

#include <iostream>

namespace pencil::app {

int parseCommand(std::vector<std::string> args) {
    ParseOptions options;
    takeParseOptions(args, options);
    bool json = takeFlag(args, "--json");
    if (args.size() != 1 || args[0].empty() || args[0][0] == '-')
        throw UsageError{"usage: pencil parse SCENE [--json] [-I DIR] [-D NAME=VALUE] [--skip-unsupported] "
                         "[--max-iterations N]"};
    std::string scenePath = args[0];
    if (scenePath.rfind("+I", 0) == 0) scenePath = scenePath.substr(2);
    Scene scene = parseScene(scenePath, options);
    if (json) writeSceneJson(std::cout, scene);
    else writeSceneSummary(std::cout, scene);
    return 0;
}

} // namespace pencil::app
