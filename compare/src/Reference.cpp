#include "pencil/compare/Reference.h"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <cerrno>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace pencil {

namespace fs = std::filesystem;

std::string findPovray() {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        fs::path candidate = fs::path(dir.empty() ? "." : dir) / "povray";
        if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
    return "";
}

namespace {

// FNV-1a, twice with different offsets: a cache key, not a security boundary, so a
// dependency-free 128-bit hash is enough.
struct Hash {
    std::uint64_t a = 1469598103934665603ull, b = 0x84222325cbf29ce4ull;
    void add(const void* data, std::size_t n) {
        auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            a = (a ^ p[i]) * 1099511628211ull;
            b = (b ^ p[i]) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull;
        }
    }
    void add(const std::string& s) {
        std::uint64_t n = s.size();
        add(&n, sizeof n);
        add(s.data(), s.size());
    }
    std::string hex() const {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(a),
                      static_cast<unsigned long long>(b));
        return buf;
    }
};

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// POV-Ray's stock configuration restricts reads to these trees (and writes to /tmp and ".").
bool readableByPovray(const fs::path& p) {
    std::string s = fs::absolute(p).lexically_normal().string();
    const char* home = std::getenv("HOME");
    for (std::string root : {std::string("/tmp/"), std::string("/usr/share/povray-3.7/"),
                             std::string("/usr/share/doc/povray/examples/"), home ? std::string(home) + "/" : ""}) {
        if (!root.empty() && root != "/" && s.rfind(root, 0) == 0) return true;
    }
    return false;
}

// Copies a folder of scene files (small ones; scenes and their includes, images, data).
void copySceneFolder(const fs::path& from, const fs::path& to) {
    fs::create_directories(to);
    std::size_t copied = 0;
    for (auto it = fs::recursive_directory_iterator(from, fs::directory_options::skip_permission_denied);
         it != fs::recursive_directory_iterator(); ++it) {
        if (it.depth() > 3) {
            it.disable_recursion_pending();
            continue;
        }
        fs::path rel = fs::relative(it->path(), from);
        std::error_code ec;
        if (it->is_directory(ec)) {
            std::string name = it->path().filename().string();
            if (name == ".git" || name.rfind("build", 0) == 0) {
                it.disable_recursion_pending();
                continue;
            }
            fs::create_directories(to / rel, ec);
        } else if (it->is_regular_file(ec) && it->file_size(ec) < (16u << 20) && ++copied < 4000) {
            fs::copy_file(it->path(), to / rel, fs::copy_options::overwrite_existing, ec);
        }
    }
}

int runProcess(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& log) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    // POV-Ray resolves the scene's includes and may write relative to its working folder.
    posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
    pid_t pid;
    int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return -1;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) return -1;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// Copies `from` to `to` through a temporary file in the destination folder and a rename, so a
// reader never sees a partial image.
void publish(const fs::path& from, const fs::path& to) {
    fs::path tmp = to;
    tmp += ".tmp-" + std::to_string(::getpid());
    fs::copy_file(from, tmp, fs::copy_options::overwrite_existing);
    fs::rename(tmp, to);
}

std::string tail(const std::string& text, std::size_t lines) {
    std::size_t pos = text.size();
    for (std::size_t n = 0; n <= lines && pos > 0; ++n) {
        std::size_t p = text.rfind('\n', pos - 1);
        if (p == std::string::npos) return text;
        pos = p;
    }
    return text.substr(pos + 1);
}

} // namespace

ReferenceResult renderReference(const std::string& scene, const std::string& output, const ReferenceOptions& o,
                                const std::vector<std::string>& inputs) {
    std::string povray = findPovray();
    if (povray.empty())
        throw ReferenceError{"POV-Ray 3.7 is not installed (on Debian: apt-get install povray povray-includes; "
                             "scripts/setup.sh installs it)"};
    if (o.bits != 8 && o.bits != 16) throw ReferenceError{"--bits must be 8 or 16"};
    fs::path scenePath = fs::absolute(scene).lexically_normal();
    if (!fs::is_regular_file(scenePath)) throw ReferenceError{"cannot read the scene '" + scene + "'"};

    Hash key;
    key.add(std::string("pencil-reference-1"));
    key.add(povray);
    for (const auto& in : inputs) key.add(readFile(in));
    key.add(readFile(scenePath));
    key.add(std::to_string(o.width) + "x" + std::to_string(o.height) + "/" + std::to_string(o.bits) +
            (o.linear ? "/linear" : "/srgb"));
    for (const auto& [n, v] : o.declares) key.add(n + "=" + v);
    for (const auto& d : o.includeDirs) key.add(d);

    fs::path cacheDir = o.cacheDir;
    if (cacheDir.empty()) {
        const char* xdg = std::getenv("XDG_CACHE_HOME");
        const char* home = std::getenv("HOME");
        cacheDir = xdg && *xdg ? fs::path(xdg) / "pencil" / "reference"
                               : fs::path(home ? home : "/tmp") / ".cache" / "pencil" / "reference";
    }
    fs::path cached = cacheDir / (key.hex() + ".png");

    ReferenceResult result;
    std::error_code ec;
    if (o.useCache && fs::is_regular_file(cached, ec)) {
        publish(cached, output);
        result.fromCache = true;
        return result;
    }

    char tmpl[] = "/tmp/pencil-reference-XXXXXX";
    if (!::mkdtemp(tmpl)) throw ReferenceError{"cannot create a temporary folder in /tmp"};
    fs::path work(tmpl);
    struct Cleanup {
        fs::path p;
        ~Cleanup() {
            std::error_code e;
            fs::remove_all(p, e);
        }
    } cleanup{work};

    // Run where POV-Ray's restricted file access lets it read everything the scene needs.
    fs::path sceneDir = scenePath.parent_path();
    fs::path runDir = sceneDir;
    if (!readableByPovray(sceneDir)) {
        runDir = work / "scene";
        copySceneFolder(sceneDir, runDir);
    }
    std::vector<std::string> args{povray, "+I" + (runDir / scenePath.filename()).string(),
                                  "+O" + (work / "out.png").string()};
    if (o.width > 0) args.push_back("+W" + std::to_string(o.width));
    if (o.height > 0) args.push_back("+H" + std::to_string(o.height));
    args.insert(args.end(), {"-A", "-D", "+WT1", "-GS", "-GR", "-GD", "+GF", "-GW", "-P", "-V"});
    args.push_back(o.bits == 16 ? "+FN16" : "+FN8");
    if (o.linear) args.push_back("File_Gamma=1.0");
    int n = 0;
    for (const auto& d : o.includeDirs) {
        fs::path dir = fs::absolute(d);
        if (!readableByPovray(dir)) {
            fs::path copy = work / ("include" + std::to_string(n++));
            copySceneFolder(dir, copy);
            dir = copy;
        }
        args.push_back("+L" + dir.string());
    }
    for (const auto& [name, value] : o.declares) args.push_back("Declare=" + name + "=" + value);
    for (const auto& a : args) result.povrayCommand += (result.povrayCommand.empty() ? "" : " ") + a;

    auto start = std::chrono::steady_clock::now();
    int rc = runProcess(args, runDir, work / "povray.log");
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (rc != 0 || !fs::is_regular_file(work / "out.png", ec))
        throw ReferenceError{"POV-Ray failed (exit status " + std::to_string(rc) + "):\n" +
                             tail(readFile(work / "povray.log"), 12)};
    publish(work / "out.png", output);
    if (o.useCache) {
        fs::create_directories(cacheDir, ec);
        if (!ec) {
            try {
                publish(work / "out.png", cached);
            } catch (const fs::filesystem_error&) {
                // A read-only cache is not an error: the reference was still produced.
            }
        }
    }
    return result;
}

} // namespace pencil
