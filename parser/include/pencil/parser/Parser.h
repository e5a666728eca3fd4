#pragma once
// Entry point of the scene-language front end: POV-Ray 3.7 SDL -> immutable Scene.
#include "pencil/parser/ParseError.h"
#include "pencil/parser/Scene.h"

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pencil {

struct ParseOptions {
    std::vector<std::string> includeDirs;                        // -I DIR, searched after the file's folder
    std::vector<std::pair<std::string, std::string>> declares;   // -D NAME=VALUE
    bool skipUnsupported = false; // unsupported features become warnings and the item is left out
    bool standardIncludes = true; // search POV-Ray's include folder last
    std::uint64_t maxIterations = 10'000'000; // #while / #for iterations, all loops together
    std::size_t maxArrayElements = 10'000'000; // one array (4x that for all arrays together)
    std::size_t maxStringLength = 16u << 20;  // bytes in one string
    std::size_t maxObjects = 5'000'000;       // objects in the finished scene (CSG children included)
    std::uint64_t maxFileBytes = 64u << 20;   // #fopen files read and #write output, all together
    bool fileWrites = true; // false: #fopen for write or append is an error (no file is ever written)
    int maxMacroDepth = 1000;
    int maxIncludeDepth = 64;
    int imageWidth = 320, imageHeight = 240; // image_width / image_height
    // Animation (POV-Ray's +KFI/+KFF/+KI/+KF): what clock and the frame identifiers read.
    double clock = 0.0;
    bool clockOn = false;
    double clockDelta = 0.0, initialClock = 0.0, finalClock = 0.0;
    int frameNumber = 0, initialFrame = 0, finalFrame = 0;
    std::ostream* messages = nullptr; // #debug, warnings; stderr when null
    bool warnings = true;             // false: warnings are not shown (errors and #debug still are)
};

// The intended image size from a scene's header comment ("// -w320 -h240"), if any.
std::pair<std::optional<int>, std::optional<int>> headerImageSize(const std::string& sceneText);

// Throws ParseError (with a complete located message) on bad input.
Scene parseScene(const std::string& path, const ParseOptions& options = {});
// Same, from text in memory; `name` is used in messages and for relative includes.
Scene parseSceneText(const std::string& text, const std::string& name, const ParseOptions& options = {});

} // namespace pencil
