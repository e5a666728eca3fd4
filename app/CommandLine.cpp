#include "CommandLine.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace pencil::app {

std::optional<std::string> takeValue(std::vector<std::string>& args, const std::string& name) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == name) {
            if (i + 1 >= args.size()) throw UsageError{"option " + name + " needs a value"};
            std::string v = args[i + 1];
            args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
            return v;
        }
        if (args[i].rfind(name + "=", 0) == 0) {
            std::string v = args[i].substr(name.size() + 1);
            args.erase(args.begin() + static_cast<long>(i));
            return v;
        }
    }
    return std::nullopt;
}

bool takeFlag(std::vector<std::string>& args, const std::string& name) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == name) {
            args.erase(args.begin() + static_cast<long>(i));
            return true;
        }
    }
    return false;
}

int parseSize(const std::string& s, const std::string& option, int maxValue) {
    char* end = nullptr;
    long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end || v <= 0 || v > maxValue)
        throw UsageError{option + " needs a size from 1 to " + std::to_string(maxValue) + ", got '" + s + "'"};
    return static_cast<int>(v);
}

std::pair<int, int> sceneHeaderSize(const std::string& scenePath) {
    std::error_code ec;
    if (std::filesystem::exists(scenePath, ec) && !std::filesystem::is_regular_file(scenePath, ec))
        throw UsageError{"the scene '" + scenePath + "' is not a regular file"};
    std::ifstream in(scenePath);
    if (!in) throw UsageError{"cannot read the scene '" + scenePath + "'"};
    std::ostringstream text;
    text << in.rdbuf();
    auto [w, h] = headerImageSize(text.str());
    return {w.value_or(320), h.value_or(240)};
}

void checkOutputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
    namespace fs = std::filesystem;
    std::error_code ec;
    // The same file however spelled: the canonical form of what exists of the path.
    auto key = [&](const std::string& p) { return fs::weakly_canonical(fs::absolute(p, ec), ec).string(); };
    std::vector<std::pair<std::string, const NamedPath*>> seen;
    for (const NamedPath& in : inputs) seen.emplace_back(key(in.path), &in);
    for (const NamedPath& out : outputs) {
        if (out.path.empty()) continue;
        const fs::path dir = fs::absolute(out.path, ec).parent_path();
        const std::string named = out.role + " '" + out.path + "'";
        if (!fs::is_directory(dir, ec)) throw UsageError{"the folder of " + named + " does not exist"};
        if (fs::is_directory(out.path, ec)) throw UsageError{named + " is a folder"};
        if (::access(dir.c_str(), W_OK) != 0) throw UsageError{"the folder of " + named + " is not writable"};
        const std::string k = key(out.path);
        for (const auto& [other, earlier] : seen)
            if (other == k)
                throw UsageError{named + " is the same file as " + earlier->role + " '" + earlier->path + "'"};
        seen.emplace_back(k, &out);
    }
}

namespace {
std::uint64_t parseCount(const std::string& s, const std::string& option) {
    // strtoull would read "-1" as its largest value and saturate silently: digits only, and
    // no overflow.
    char* end = nullptr;
    errno = 0;
    unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    const bool digits = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || *end || v == 0 || errno == ERANGE)
        throw UsageError{"option " + option + " needs a positive integer (at most " +
                         std::to_string(std::numeric_limits<unsigned long long>::max()) + "), got '" + s + "'"};
    return v;
}

void addDeclare(const std::string& spec, ParseOptions& options) {
    auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError{"expected NAME=VALUE, got '" + spec + "'"};
    options.declares.emplace_back(spec.substr(0, eq), spec.substr(eq + 1));
}
} // namespace

void takeParseOptions(std::vector<std::string>& args, ParseOptions& options) {
    std::vector<std::string> rest;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](const std::string& opt) {
            if (i + 1 >= args.size()) throw UsageError{"option " + opt + " needs a value"};
            return args[++i];
        };
        if (a == "-I") options.includeDirs.push_back(value(a));
        else if (a.rfind("-I", 0) == 0 && a.size() > 2) options.includeDirs.push_back(a.substr(2));
        else if (a.rfind("+L", 0) == 0 && a.size() > 2) options.includeDirs.push_back(a.substr(2));
        else if (a.rfind("Library_Path=", 0) == 0) options.includeDirs.push_back(a.substr(13));
        else if (a == "-D") addDeclare(value(a), options);
        else if (a.rfind("-D", 0) == 0 && a.size() > 2 && a.find('=') != std::string::npos) addDeclare(a.substr(2), options);
        else if (a.rfind("Declare=", 0) == 0) addDeclare(a.substr(8), options);
        else if (a == "--skip-unsupported") options.skipUnsupported = true;
        else if (a == "--no-warnings" || a == "-w") options.warnings = false;
        else if (a == "--max-iterations") options.maxIterations = parseCount(value(a), a);
        else if (a.rfind("--max-iterations=", 0) == 0) options.maxIterations = parseCount(a.substr(17), "--max-iterations");
        else if (a == "--max-array-elements") options.maxArrayElements = parseCount(value(a), a);
        else if (a == "--max-objects") options.maxObjects = parseCount(value(a), a);
        else if (a == "--max-string-length") options.maxStringLength = parseCount(value(a), a);
        else if (a == "--max-macro-depth") options.maxMacroDepth = static_cast<int>(parseCount(value(a), a));
        else if (a == "--max-include-depth") options.maxIncludeDepth = static_cast<int>(parseCount(value(a), a));
        else rest.push_back(a);
    }
    args = std::move(rest);
}

} // namespace pencil::app
