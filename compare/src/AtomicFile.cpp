#include "pencil/compare/AtomicFile.h"

#include "pencil/compare/Image.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

namespace pencil {

namespace fs = std::filesystem;

namespace {

// Unique within the folder: the process id keeps concurrent runs apart, the counter this
// process's own writes (tests write many files from one process).
std::string temporaryName(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    fs::path p(path);
    // Built by appending: GCC 12 warns falsely (-Wrestrict) on a literal + std::string chain.
    std::string name(".");
    name += p.filename().string();
    name += ".tmp-";
    name += std::to_string(::getpid());
    name += "-";
    name += std::to_string(counter++);
    return (p.parent_path() / name).string();
}

// The data reaches the disk before the rename makes it visible, so even a power cut leaves
// either the old file or the whole new one.
void syncFile(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

} // namespace

void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
    if (path.empty()) throw ImageError("no output file name given");
    std::string tmp = temporaryName(path);
    try {
        write(tmp);
        syncFile(tmp);
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            throw ImageError("cannot write '" + path + "': " + std::strerror(errno));
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
    writeFileAtomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw ImageError("cannot write '" + path + "': " + std::strerror(errno));
        out << text;
        out.close();
        if (!out) throw ImageError("cannot write '" + path + "' (disk full?)");
    });
}

} // namespace pencil
