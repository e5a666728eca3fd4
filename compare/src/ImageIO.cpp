#include "pencil/compare/ImageIO.h"

#include "ExrFile.h"
#include "PngFile.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace pencil {

LinearImage readImage(const std::string& path) {
    // The signature decides, not the name: a reference saved as .png by a tool that wrote EXR
    // (or the reverse) is still read correctly.
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw ImageError("cannot read '" + path + "': it is a folder");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ImageError("cannot open '" + path + "': " + std::strerror(errno));
    unsigned char magic[8] = {};
    in.read(reinterpret_cast<char*>(magic), sizeof magic);
    in.close();
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static const unsigned char exr[4] = {0x76, 0x2f, 0x31, 0x01};
    if (std::memcmp(magic, png, 8) == 0) return readPng(path);
    if (std::memcmp(magic, exr, 4) == 0) return readExr(path);
    throw ImageError("cannot read '" + path + "': not a PNG or OpenEXR file");
}

void writePng(const std::string& path, const LinearImage& image, int bits, bool linear) {
    writePngFile(path, image, bits, linear);
}

void writeExr(const std::string& path, const LinearImage& image) { writeExrFile(path, image); }

} // namespace pencil
