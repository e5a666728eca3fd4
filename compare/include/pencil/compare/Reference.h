#pragma once
// The reference image: real POV-Ray 3.7 run so that its output is deterministic (no
// anti-aliasing, one render thread, no display), cached by the content of the scene, the files
// it reads and the options.
#include <string>
#include <utility>
#include <vector>

namespace pencil {

struct ReferenceOptions {
    int width = 0, height = 0; // 0: the scene's header size, else 320x240
    int bits = 8;              // 8 or 16
    bool linear = false;       // File_Gamma=1.0 (linear data) instead of sRGB
    std::vector<std::string> includeDirs;
    std::vector<std::pair<std::string, std::string>> declares;
    std::string cacheDir;      // empty: $XDG_CACHE_HOME/pencil/reference or ~/.cache/pencil/reference
    bool useCache = true;
};

struct ReferenceResult {
    bool fromCache = false;
    std::string povrayCommand; // what was run (for the record)
    double seconds = 0.0;      // POV-Ray's wall time (0 when cached)
};

// Thrown when POV-Ray is missing or fails; the message says what to do.
struct ReferenceError {
    std::string message;
};

// Renders `scene` with POV-Ray into `output` (a PNG), written atomically.
// `inputs` are the files whose content decides the cache key (the scene and its includes).
ReferenceResult renderReference(const std::string& scene, const std::string& output, const ReferenceOptions& options,
                                const std::vector<std::string>& inputs);

// The POV-Ray binary, or "" when it is not installed.
std::string findPovray();

} // namespace pencil
