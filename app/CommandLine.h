#pragma once
// Shared option handling for the subcommands: flags in our spelling and in POV-Ray's.
#include "pencil/parser/Parser.h"

#include <optional>
#include <string>
#include <vector>

namespace pencil::app {

// Thrown for bad command lines; main prints it and exits with status 2.
struct UsageError {
    std::string message;
};

// Consumes the options every scene-reading command shares (-I, -D, +L, Declare=, --skip-unsupported,
// --max-iterations) from args; leaves the rest in order.
void takeParseOptions(std::vector<std::string>& args, ParseOptions& options);

// Returns the value of "--name VALUE" / "--name=VALUE" and removes it, if present.
std::optional<std::string> takeValue(std::vector<std::string>& args, const std::string& name);
bool takeFlag(std::vector<std::string>& args, const std::string& name);

// An integer option value from 1 to maxValue (image sizes, threads, bits).
int parseSize(const std::string& value, const std::string& option, int maxValue);

// Refuses, before any work, outputs that would fail or destroy an input: an output in a
// folder that does not exist or cannot be written, one that is a folder, and two named paths
// that are the same file
// (an output over an input, or two outputs over each other). Each entry: the path and what it is
// ("the scene", "--stats-json").
struct NamedPath {
    std::string path, role;
};
void checkOutputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);
// The image size a scene's header comment asks for ("// -w320 -h240"), else 320x240.
std::pair<int, int> sceneHeaderSize(const std::string& scenePath);

} // namespace pencil::app
