// Image I/O and the comparison against POV-Ray: exact round trips of POV-Ray's encodings, the
// decoding rules for PNG chunks, the quantisation floor, the pass/fail logic, and the command.
#include "pencil/compare/AtomicFile.h"
#include "pencil/compare/ColourEncoding.h"
#include "pencil/compare/ComparisonReport.h"
#include "pencil/compare/Heatmap.h"
#include "pencil/compare/ImageComparison.h"
#include "pencil/compare/ImageIO.h"
#include "pencil/compare/Reference.h"

#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

using namespace pencil;
namespace fs = std::filesystem;

namespace {

// A fresh folder under /tmp (POV-Ray's restricted mode may write there), removed afterwards.
struct TempDir {
    fs::path path;
    TempDir() {
        char tmpl[] = "/tmp/pencil-compare-test-XXXXXX";
        REQUIRE(::mkdtemp(tmpl) != nullptr);
        path = tmpl;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
};

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

// --- A minimal PNG writer for crafted test files (any colour type, any chunks) ---------------

std::uint32_t crc32(const std::string& data) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : data) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

std::string be32(std::uint32_t v) {
    return {char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
}

std::string chunk(const std::string& type, const std::string& body) {
    return be32(static_cast<std::uint32_t>(body.size())) + type + body + be32(crc32(type + body));
}

// zlib with stored (uncompressed) blocks: enough for libpng to inflate.
std::string zlibStored(const std::string& raw) {
    std::string out = "\x78\x01";
    std::size_t pos = 0;
    do {
        std::size_t n = std::min<std::size_t>(raw.size() - pos, 65535);
        bool last = pos + n == raw.size();
        out += char(last ? 1 : 0);
        out += char(n & 0xff);
        out += char(n >> 8);
        out += char(~n & 0xff);
        out += char((~n >> 8) & 0xff);
        out += raw.substr(pos, n);
        pos += n;
    } while (pos < raw.size());
    std::uint32_t a = 1, b = 0;
    for (unsigned char c : raw) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    return out + be32((b << 16) | a);
}

// `samples` are the file's code values, row by row, `channels` per pixel.
std::string craftPng(int w, int h, int depth, int colourType, int channels, const std::vector<unsigned>& samples,
                     const std::vector<std::string>& extraChunks) {
    std::string ihdr = be32(w) + be32(h) + char(depth) + char(colourType) + '\0' + '\0' + '\0';
    std::string raw;
    std::size_t i = 0;
    for (int y = 0; y < h; ++y) {
        raw += '\0'; // filter: none
        for (int k = 0; k < w * channels; ++k, ++i) {
            if (depth == 16) raw += {char(samples[i] >> 8), char(samples[i] & 0xff)};
            else raw += char(samples[i]);
        }
    }
    std::string png = "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr);
    for (const auto& c : extraChunks) png += c;
    return png + chunk("IDAT", zlibStored(raw)) + chunk("IEND", "");
}

std::string gamaChunk(std::uint32_t g) { return chunk("gAMA", be32(g)); }
std::string srgbChunk() { return chunk("sRGB", std::string(1, '\0')); }

struct Chunk {
    std::string type, body;
};

std::vector<Chunk> chunksOf(const std::string& png) {
    std::vector<Chunk> out;
    std::size_t p = 8;
    while (p + 12 <= png.size()) {
        auto u = [&](std::size_t at) {
            return (std::uint32_t(std::uint8_t(png[at])) << 24) | (std::uint32_t(std::uint8_t(png[at + 1])) << 16) |
                   (std::uint32_t(std::uint8_t(png[at + 2])) << 8) | std::uint32_t(std::uint8_t(png[at + 3]));
        };
        std::uint32_t n = u(p);
        out.push_back({png.substr(p + 4, 4), png.substr(p + 8, n)});
        p += 12 + n;
    }
    return out;
}

const Chunk* findChunk(const std::vector<Chunk>& chunks, const std::string& type) {
    for (const auto& c : chunks)
        if (c.type == type) return &c;
    return nullptr;
}

// --- Images ---------------------------------------------------------------------------------

LinearImage solid(int w, int h, float v) {
    LinearImage im;
    im.width = w;
    im.height = h;
    im.rgb.assign(std::size_t(3) * w * h, v);
    return im;
}

// Every code value of the encoding, decoded as the reader decodes it, so that a writer that
// quantises correctly reproduces every float.
LinearImage allCodes(unsigned maxValue, bool srgb) {
    unsigned n = maxValue + 1, w = 256, h = (n + 3 * w - 1) / (3 * w);
    LinearImage im = solid(int(w), int(h), 0.0f);
    for (std::size_t i = 0; i < im.rgb.size(); ++i) {
        float v = float(i % n) / float(maxValue);
        im.rgb[i] = srgb ? srgbDecode(v) : v;
    }
    im.bits = maxValue == 255 ? 8 : 16;
    im.srgb = srgb;
    return im;
}

bool sameFloats(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!(a[i] == b[i])) return false;
    return true;
}

std::size_t firstDifference(const std::vector<float>& a, const std::vector<float>& b) {
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        if (!(a[i] == b[i])) return i;
    return a.size() == b.size() ? std::string::npos : std::min(a.size(), b.size());
}

int exitStatus(int systemResult) { return WIFEXITED(systemResult) ? WEXITSTATUS(systemResult) : -1; }

// The pencil executable of this build: the unit tests live in build/tests, pencil in build/app.
std::string pencilExecutable() {
    std::error_code ec;
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    fs::path candidate = self.parent_path().parent_path() / "app" / "pencil";
    return fs::exists(candidate, ec) ? candidate.string() : "";
}

std::string shellQuoted(const std::string& s) { return "'" + s + "'"; }

} // namespace

// --- Encoding -------------------------------------------------------------------------------

TEST_CASE("the sRGB quantiser gives quantise(srgbEncode(v)) for every float it is asked about", "[compare][encoding]") {
    for (unsigned maxValue : {255u, 65535u}) {
        const SrgbQuantiser& q = SrgbQuantiser::forMax(maxValue);
        auto reference = [&](float v) { return quantise(srgbEncode(v), maxValue); };
        std::size_t checked = 0, mismatches = 0;
        auto check = [&](float v) {
            ++checked;
            if (q(v) != reference(v)) ++mismatches;
        };
        // Around every level's edge, where a table built wrong would be off by one: the 9
        // floats each side of the exact inverse of the encoding at the edge.
        for (unsigned k = 1; k <= maxValue; ++k) {
            double edge = (k - 0.5) / maxValue;
            float v = static_cast<float>(edge <= 0.04045 ? edge / 12.92 : std::pow((edge + 0.055) / 1.055, 2.4));
            for (int s = 0; s < 9; ++s) v = std::nextafter(v, -1.0f);
            for (int s = 0; s < 19; ++s, v = std::nextafter(v, 2.0f)) check(v);
        }
        // A sweep over the bit patterns of [0, 1] and beyond, and the special values.
        for (std::uint32_t bits = 0; bits <= 0x3f900000u; bits += 997) {
            float v;
            std::memcpy(&v, &bits, sizeof v);
            check(v);
            check(-v);
        }
        for (float v : {0.0f, -0.0f, 1.0f, 2.0f, 1e30f, -1e30f, INFINITY, -INFINITY}) check(v);
        INFO("levels " << maxValue << ": " << mismatches << " of " << checked << " differ");
        CHECK(mismatches == 0);
        CHECK(q(NAN) == 0);
    }
}

// --- Round trips ----------------------------------------------------------------------------

TEST_CASE("PNG round trips reproduce every code value", "[compare][io]") {
    TempDir dir;
    for (int bits : {8, 16}) {
        for (bool linear : {false, true}) {
            DYNAMIC_SECTION(bits << "-bit " << (linear ? "linear" : "sRGB")) {
                LinearImage im = allCodes(bits == 8 ? 255u : 65535u, !linear);
                std::string path = dir / "codes.png";
                writePng(path, im, bits, linear);
                LinearImage back = readImage(path);
                CHECK(back.width == im.width);
                CHECK(back.height == im.height);
                CHECK(back.bits == bits);
                CHECK(back.srgb == !linear);
                CHECK_FALSE(back.floatingPoint);
                CHECK(back.error.empty());
                INFO("first difference at sample " << firstDifference(im.rgb, back.rgb));
                CHECK(sameFloats(im.rgb, back.rgb));
            }
        }
    }
}

TEST_CASE("PNG image data of a tall image round trips, the same file for any thread count", "[compare][io]") {
    TempDir dir;
    // 1000 rows of 400 pixels (1.2 MB of image data at 8 bits, 2.4 MB at 16): filtered and
    // deflated in parallel bands of 1 MiB or more, two or three joined into one zlib stream.
    LinearImage im = solid(400, 1000, 0.0f);
    for (std::size_t i = 0; i < im.rgb.size(); ++i) im.rgb[i] = float((i * 7919u) % 65536u) / 65535.0f;
    for (int bits : {8, 16}) {
        DYNAMIC_SECTION(bits << " bits") {
            std::string many = dir / "many.png", one = dir / "one.png";
            writePng(many, im, bits, true);
            {
                tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
                writePng(one, im, bits, true);
            }
            LinearImage back = readImage(many);
            REQUIRE(back.height == 1000);
            const float q = bits == 8 ? 255.0f : 65535.0f;
            double worst = 0;
            for (std::size_t i = 0; i < im.rgb.size(); ++i) worst = std::max(worst, double(std::abs(back.rgb[i] - im.rgb[i])));
            CHECK(worst <= 0.5 / q + 1e-7);
            std::ifstream a(many, std::ios::binary), b(one, std::ios::binary);
            std::string bytesA((std::istreambuf_iterator<char>(a)), {}), bytesB((std::istreambuf_iterator<char>(b)), {});
            CHECK(bytesA == bytesB);
        }
    }
}

TEST_CASE("PNG writing follows POV-Ray's quantisation and chunks", "[compare][io]") {
    TempDir dir;
    LinearImage im = solid(4, 1, 0.0f);
    // Out of range, a value just under a rounding boundary, NaN (black).
    im.rgb = {-0.5f, 2.0f, 0.5f, 0.25f, 1.0f / 255.0f, 0.0f, std::nanf(""), 1.0f, 0.0f, 0.2f, 0.4f, 0.6f};
    writePng(dir / "lin.png", im, 8, true);
    LinearImage lin = readImage(dir / "lin.png");
    auto code = [](float v) { return std::lround(v * 255.0f); };
    CHECK(code(lin.rgb[0]) == 0);
    CHECK(code(lin.rgb[1]) == 255);
    CHECK(code(lin.rgb[2]) == 128); // floor(0.5*255 + 0.5)
    CHECK(code(lin.rgb[3]) == 64);  // floor(63.75 + 0.5)
    CHECK(code(lin.rgb[4]) == 1);
    CHECK(code(lin.rgb[6]) == 0);
    auto linChunks = chunksOf(readBytes(dir / "lin.png"));
    REQUIRE(findChunk(linChunks, "gAMA"));
    CHECK(findChunk(linChunks, "gAMA")->body == be32(100000));
    CHECK_FALSE(findChunk(linChunks, "sRGB"));

    writePng(dir / "srgb.png", im, 16, false);
    auto srgbChunks = chunksOf(readBytes(dir / "srgb.png"));
    REQUIRE(findChunk(srgbChunks, "gAMA"));
    CHECK(findChunk(srgbChunks, "gAMA")->body == be32(45455));
    REQUIRE(findChunk(srgbChunks, "sRGB"));
    CHECK(findChunk(srgbChunks, "sRGB")->body == std::string(1, '\0'));
    // gAMA precedes sRGB as in POV-Ray's files.
    std::size_t g = 0, s = 0;
    for (std::size_t i = 0; i < srgbChunks.size(); ++i) {
        if (srgbChunks[i].type == "gAMA") g = i;
        if (srgbChunks[i].type == "sRGB") s = i;
    }
    CHECK(g < s);
    LinearImage back = readImage(dir / "srgb.png");
    CHECK(std::lround(srgbEncode(back.rgb[2]) * 65535.0f) == quantise(srgbEncode(0.5f), 65535));
}

TEST_CASE("EXR round trips with and without error channels", "[compare][io]") {
    TempDir dir;
    LinearImage im = solid(5, 3, 0.0f);
    for (std::size_t i = 0; i < im.rgb.size(); ++i) im.rgb[i] = 0.001f * float(i * i) - 0.01f; // HDR, negatives
    im.rgb[7] = 1.0f / 3.0f;
    SECTION("colour only") {
        writeExr(dir / "a.exr", im);
        LinearImage back = readImage(dir / "a.exr");
        CHECK(back.width == 5);
        CHECK(back.height == 3);
        CHECK(back.bits == 32);
        CHECK(back.floatingPoint);
        CHECK_FALSE(back.srgb);
        CHECK(back.error.empty());
        CHECK(sameFloats(back.rgb, im.rgb));
    }
    SECTION("with error bounds") {
        im.error.resize(im.rgb.size());
        for (std::size_t i = 0; i < im.error.size(); ++i) im.error[i] = 1e-5f * float(i + 1);
        writeExr(dir / "b.exr", im);
        LinearImage back = readImage(dir / "b.exr");
        CHECK(sameFloats(back.rgb, im.rgb));
        CHECK(sameFloats(back.error, im.error));
    }
    SECTION("the signature decides, not the name") {
        writeExr(dir / "looks-like.png", im);
        CHECK(readImage(dir / "looks-like.png").floatingPoint);
    }
}

TEST_CASE("writers replace the destination atomically and leave no temporary files", "[compare][io]") {
    TempDir dir;
    writeBytes(dir / "out.png", "old");
    writePng(dir / "out.png", solid(2, 2, 0.5f), 8, false);
    writeExr(dir / "out.exr", solid(2, 2, 0.5f));
    writeTextFileAtomically(dir / "r.json", "{}\n");
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir.path)) {
        (void)e;
        ++files;
    }
    CHECK(files == 3);
    CHECK(readImage(dir / "out.png").width == 2);
    // A failing write leaves the old file and nothing else.
    CHECK_THROWS_AS(writePng(dir / "out.png", solid(2, 2, 0.5f), 12, false), ImageError);
    CHECK_THROWS_AS(writePng(dir / "missing-folder/x.png", solid(2, 2, 0.5f), 8, false), ImageError);
    CHECK_THROWS_AS(writeExr(dir / "missing-folder/x.exr", solid(2, 2, 0.5f)), ImageError);
    LinearImage bad = solid(2, 2, 0.5f);
    bad.rgb.pop_back();
    CHECK_THROWS_AS(writePng(dir / "out.png", bad, 8, false), ImageError);
    CHECK(readImage(dir / "out.png").width == 2);
    files = 0;
    for (const auto& e : fs::directory_iterator(dir.path)) {
        (void)e;
        ++files;
    }
    CHECK(files == 3);
}

// --- Decoding ---------------------------------------------------------------------------------

TEST_CASE("PNG decoding honours the gAMA and sRGB chunks", "[compare][io]") {
    TempDir dir;
    std::vector<unsigned> codes{0, 64, 128, 255, 10, 200};
    auto read = [&](const std::vector<std::string>& chunks) {
        writeBytes(dir / "c.png", craftPng(2, 1, 8, 2, 3, codes, chunks));
        return readImage(dir / "c.png");
    };
    auto srgbOf = [&](unsigned q) { return srgbDecode(float(q) / 255.0f); };
    SECTION("sRGB chunk") {
        LinearImage im = read({srgbChunk()});
        CHECK(im.srgb);
        CHECK(im.rgb[2] == srgbOf(128));
    }
    SECTION("gAMA 1/2.2 alone, as other tools write it") {
        for (std::uint32_t g : {45455u, 45454u}) {
            LinearImage im = read({gamaChunk(g)});
            CHECK(im.srgb);
            CHECK(im.rgb[1] == srgbOf(64));
        }
    }
    SECTION("gAMA 1.0: linear data") {
        LinearImage im = read({gamaChunk(100000)});
        CHECK_FALSE(im.srgb);
        CHECK(im.rgb[2] == 128.0f / 255.0f);
        CHECK(im.rgb[3] == 1.0f);
    }
    SECTION("no chunk: sRGB assumed") {
        LinearImage im = read({});
        CHECK(im.srgb);
        CHECK(im.rgb[4] == srgbOf(10));
    }
    SECTION("an sRGB chunk wins over an inconsistent gAMA") {
        LinearImage im = read({gamaChunk(100000), srgbChunk()});
        CHECK(im.srgb);
    }
    SECTION("another gAMA: that power law") {
        LinearImage im = read({gamaChunk(50000)});
        CHECK_FALSE(im.srgb);
        CHECK(im.rgb[2] == Approx(std::pow(128.0 / 255.0, 2.0)).epsilon(1e-6));
    }
}

TEST_CASE("every PNG colour type is read as RGB and its alpha is ignored", "[compare][io]") {
    TempDir dir;
    auto linear = std::vector<std::string>{gamaChunk(100000)};
    SECTION("grey 8-bit") {
        writeBytes(dir / "g.png", craftPng(2, 1, 8, 0, 1, {51, 255}, linear));
        LinearImage im = readImage(dir / "g.png");
        CHECK(im.rgb == std::vector<float>{0.2f, 0.2f, 0.2f, 1.0f, 1.0f, 1.0f});
    }
    SECTION("grey+alpha 16-bit") {
        writeBytes(dir / "ga.png", craftPng(1, 2, 16, 4, 2, {65535, 0, 0, 12345}, linear));
        LinearImage im = readImage(dir / "ga.png");
        CHECK(im.bits == 16);
        CHECK(im.rgb == std::vector<float>{1.0f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f});
    }
    SECTION("RGBA 8-bit") {
        writeBytes(dir / "rgba.png", craftPng(2, 1, 8, 6, 4, {255, 0, 51, 0, 0, 102, 255, 128}, linear));
        LinearImage im = readImage(dir / "rgba.png");
        CHECK(im.rgb == std::vector<float>{1.0f, 0.0f, 0.2f, 0.0f, 0.4f, 1.0f});
    }
    SECTION("RGB 16-bit sRGB") {
        writeBytes(dir / "rgb16.png", craftPng(1, 1, 16, 2, 3, {0, 32768, 65535}, {srgbChunk()}));
        LinearImage im = readImage(dir / "rgb16.png");
        CHECK(im.bits == 16);
        CHECK(im.rgb[1] == srgbDecode(32768.0f / 65535.0f));
    }
    SECTION("palette") {
        std::string plte{char(255), 0, 0, 0, char(51), 0};
        writeBytes(dir / "p.png", craftPng(2, 1, 8, 3, 1, {1, 0}, {gamaChunk(100000), chunk("PLTE", plte)}));
        LinearImage im = readImage(dir / "p.png");
        CHECK(im.rgb == std::vector<float>{0.0f, 0.2f, 0.0f, 1.0f, 0.0f, 0.0f});
    }
}

TEST_CASE("unreadable image files give clear errors and no crash", "[compare][io]") {
    TempDir dir;
    auto message = [](const std::string& path) {
        try {
            readImage(path);
        } catch (const ImageError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(message(dir / "missing.png"), Catch::Contains("cannot open") && Catch::Contains("missing.png"));
    CHECK_THAT(message(dir.path.string()), Catch::Contains("folder"));
    writeBytes(dir / "empty.png", "");
    CHECK_THAT(message(dir / "empty.png"), Catch::Contains("not a PNG or OpenEXR"));
    writeBytes(dir / "text.png", "P3 1 1 255 0 0 0\n");
    CHECK_THAT(message(dir / "text.png"), Catch::Contains("not a PNG or OpenEXR"));

    writePng(dir / "good.png", solid(40, 30, 0.3f), 16, false);
    std::string good = readBytes(dir / "good.png");
    for (std::size_t keep : {8ul, 20ul, 40ul, good.size() / 2, good.size() - 13}) {
        writeBytes(dir / "cut.png", good.substr(0, keep));
        CHECK_THAT(message(dir / "cut.png"), Catch::Contains("cannot read the PNG"));
    }
    std::string corrupt = good;
    corrupt[20] ^= 0x55; // inside IHDR: its CRC no longer matches
    writeBytes(dir / "crc.png", corrupt);
    CHECK_THAT(message(dir / "crc.png"), Catch::Contains("cannot read the PNG"));
    // A header asking for a huge image is refused before anything is allocated.
    auto header = [](std::uint32_t w, std::uint32_t h) {
        return "\x89PNG\r\n\x1a\n" + chunk("IHDR", be32(w) + be32(h) + std::string{8, 2, 0, 0, 0}) +
               chunk("IDAT", zlibStored("")) + chunk("IEND", "");
    };
    writeBytes(dir / "wide.png", header(0x7fffffff, 1));
    CHECK_THAT(message(dir / "wide.png"), Catch::Contains("cannot read the PNG"));
    writeBytes(dir / "huge.png", header(60000, 60000));
    CHECK_THAT(message(dir / "huge.png"), Catch::Contains("too large"));

    writeExr(dir / "good.exr", solid(8, 8, 0.5f));
    std::string exr = readBytes(dir / "good.exr");
    writeBytes(dir / "cut.exr", exr.substr(0, exr.size() / 2));
    CHECK_THAT(message(dir / "cut.exr"), Catch::Contains("cannot read the OpenEXR"));
    writeBytes(dir / "head.exr", exr.substr(0, 6));
    CHECK_THAT(message(dir / "head.exr"), Catch::Contains("cannot read the OpenEXR"));
}

// --- Floor -----------------------------------------------------------------------------------

TEST_CASE("the floor is 4 quanta of the reference's encoding at its value", "[compare][floor]") {
    auto d = [](int q) { return double(srgbDecode(float(q) / 255.0f)); };
    SECTION("8-bit sRGB, dark: the linear segment, clamped at 0") {
        CHECK(quantisationFloor(0.0f, 8, true) == Approx(d(4) - d(0)));
        CHECK(quantisationFloor(0.0f, 8, true) == Approx(4.0 / 255.0 / 12.92));
        CHECK(quantisationFloor(srgbDecode(2.0f / 255.0f), 8, true) == Approx(d(6) - d(2)));
    }
    SECTION("8-bit sRGB, mid and bright: the larger step, clamped at 1") {
        CHECK(quantisationFloor(srgbDecode(128.0f / 255.0f), 8, true) == Approx(d(132) - d(128)));
        CHECK(quantisationFloor(1.0f, 8, true) == Approx(d(255) - d(251)));
        CHECK(quantisationFloor(srgbDecode(253.0f / 255.0f), 8, true) == Approx(d(253) - d(249)));
        CHECK(quantisationFloor(1.0f, 8, true) > 10 * quantisationFloor(0.0f, 8, true));
    }
    SECTION("linear encodings: 4 / max everywhere") {
        for (float v : {0.0f, 0.25f, 1.0f}) {
            CHECK(quantisationFloor(v, 16, false) == Approx(4.0 / 65535.0));
            CHECK(quantisationFloor(v, 8, false) == Approx(4.0 / 255.0));
        }
    }
    SECTION("float encodings: 4 units in the last place") {
        CHECK(quantisationFloor(1.0f, 16, false, true) == Approx(4.0 / 1024.0));
        CHECK(quantisationFloor(0.75f, 16, false, true) == Approx(4.0 / 2048.0));
        CHECK(quantisationFloor(1.0f, 32, false, true) == Approx(4.0 * std::ldexp(1.0, -23)));
        CHECK(quantisationFloor(0.0f, 16, false, true) == Approx(4.0 * std::ldexp(1.0, -24)));
    }
}

// --- Pass/fail -------------------------------------------------------------------------------

TEST_CASE("a channel passes when its difference is within allowed plus floor", "[compare][logic]") {
    LinearImage ref = solid(3, 1, 0.5f);
    ref.bits = 16;
    ref.srgb = false;
    LinearImage ours = ref;
    ours.rgb[0] += 0.01f; // pixel 0, red
    ours.rgb[4] -= 0.001f; // pixel 1, green
    double f = 4.0 / 65535.0;

    SECTION("no tolerance: only the floor") {
        ComparisonResult r = compareImages(ours, ref, {});
        CHECK(r.pixels == 3);
        CHECK(r.pixelsWithin == 1);
        CHECK_FALSE(r.passed());
        CHECK(r.maxDiff == Approx(0.01).epsilon(1e-4));
        CHECK(r.meanDiff == Approx((0.01 + 0.001) / 9).epsilon(1e-3));
        CHECK(r.psnr == Approx(10 * std::log10(9 / (0.01 * 0.01 + 0.001 * 0.001))).epsilon(1e-4));
        CHECK(r.shareWithin() == Approx(1.0 / 3));
        REQUIRE(r.worst.size() == 2); // the equal pixel is not listed
        CHECK(r.worst[0].x == 0);
        CHECK(r.worst[0].allowance[0] == Approx(f));
        CHECK(r.worst[0].excess == Approx(0.01 - f).epsilon(1e-4));
    }
    SECTION("--tolerance widens every channel") {
        ComparisonOptions o;
        o.tolerance = 0.005;
        CHECK(compareImages(ours, ref, o).pixelsWithin == 2);
        o.tolerance = 0.01;
        CHECK(compareImages(ours, ref, o).passed());
        o.tolerance = 0.01 - 2 * f; // just short, even with the floor
        CHECK_FALSE(compareImages(ours, ref, o).passed());
    }
    SECTION("--floor replaces the quantisation floor") {
        ComparisonOptions o;
        o.floor = 0.0;
        o.tolerance = 0.001;
        ComparisonResult r = compareImages(ours, ref, o);
        CHECK(r.pixelsWithin == 2);
        o.floor = 0.02;
        o.tolerance = 0.0;
        CHECK(compareImages(ours, ref, o).passed());
    }
    SECTION("error channels are the allowance per channel; the tolerance then does not apply") {
        ours.error.assign(ours.rgb.size(), 0.0f);
        ours.error[0] = 0.0101f;
        ComparisonOptions o;
        o.tolerance = 1.0;
        ComparisonResult r = compareImages(ours, ref, o);
        CHECK(r.usedErrorChannels);
        CHECK(r.pixelsWithin == 2); // pixel 1's green has no bound beyond the floor
        ours.error[4] = 0.0009f; // 0.0009 + the floor (6.1e-5) is still short of 0.001
        CHECK(compareImages(ours, ref, o).pixelsWithin == 2);
        ours.error[4] = 0.001f;
        CHECK(compareImages(ours, ref, o).passed());
        ours.error[0] = 0.0099f - float(f); // the bound on red is now too small
        CHECK_FALSE(compareImages(ours, ref, o).passed());
    }
    SECTION("NaN fails, however large the allowance") {
        ours.rgb[8] = std::nanf("");
        ComparisonOptions o;
        o.tolerance = 10.0;
        ComparisonResult r = compareImages(ours, ref, o);
        CHECK(r.pixelsWithin == 2);
        REQUIRE_FALSE(r.worst.empty());
        CHECK(r.worst[0].x == 2);
        CHECK(std::isinf(r.maxDiff));
    }
    SECTION("identical images: PSNR is infinite, nothing is listed") {
        ComparisonResult r = compareImages(ref, ref, {});
        CHECK(r.passed());
        CHECK(std::isinf(r.psnr));
        CHECK(r.maxDiff == 0.0);
        CHECK(r.worst.empty());
    }
}

TEST_CASE("the worst pixels are ordered by excess over the allowance", "[compare][logic]") {
    LinearImage ref = solid(8, 3, 0.25f);
    ref.bits = 16;
    ref.srgb = false;
    LinearImage ours = ref;
    ComparisonOptions o;
    o.floor = 0.0;
    // Pixel k (row-major) differs by k/1000 in one channel; every fourth has an error bound of
    // 0.01 there: the excess, not the raw difference, decides the order.
    ours.error.assign(ours.rgb.size(), 0.0f);
    for (int k = 0; k < 24; ++k) {
        ours.rgb[3 * k + k % 3] += 0.001f * float(k);
        if (k % 4 == 0) ours.error[3 * k + k % 3] = 0.01f; // within for these
    }
    ours.rgb[3 * 1 + 1] = 0.25f + 0.0235f; // pixel 1 now differs most
    ComparisonResult r = compareImages(ours, ref, o);
    REQUIRE(r.worst.size() == 10);
    for (std::size_t i = 1; i < r.worst.size(); ++i) CHECK(r.worst[i - 1].excess >= r.worst[i].excess);
    CHECK((r.worst[0].x == 1 && r.worst[0].y == 0));
    CHECK((r.worst[1].x == 7 && r.worst[1].y == 2)); // pixel 23
    // 1, 23, 22, 21, 19, 18, 17, 15, 14, 13: the bounded pixels 20 and 16 fall behind.
    for (const auto& p : r.worst) CHECK_FALSE((p.y * 8 + p.x) % 4 == 0);
    ComparisonOptions five = o;
    five.worstCount = 5;
    auto r5 = compareImages(ours, ref, five);
    REQUIRE(r5.worst.size() == 5);
    for (int i = 0; i < 5; ++i) {
        CHECK(r5.worst[i].x == r.worst[i].x);
        CHECK(r5.worst[i].y == r.worst[i].y);
    }

    // Equal excess: row-major order breaks the tie.
    LinearImage tie = ref;
    tie.rgb[3 * 5] += 0.5f;  // (5, 0)
    tie.rgb[3 * 2] += 0.5f;  // (2, 0)
    tie.rgb[3 * 9] += 0.5f;  // (1, 1)
    auto rt = compareImages(tie, ref, o);
    REQUIRE(rt.worst.size() == 3);
    CHECK((rt.worst[0].x == 2 && rt.worst[0].y == 0));
    CHECK((rt.worst[1].x == 5 && rt.worst[1].y == 0));
    CHECK((rt.worst[2].x == 1 && rt.worst[2].y == 1));
}

TEST_CASE("comparing images of different sizes is an error", "[compare][logic]") {
    try {
        compareImages(solid(4, 3, 0.5f), solid(3, 4, 0.5f), {});
        FAIL("no error");
    } catch (const ImageError& e) {
        CHECK_THAT(std::string(e.what()), Catch::Contains("size mismatch") && Catch::Contains("4x3") &&
                                              Catch::Contains("3x4"));
    }
    CHECK_THROWS_AS(differenceHeatmap(solid(4, 3, 0.5f), solid(4, 2, 0.5f), {}), ImageError);
    LinearImage badError = solid(2, 2, 0.5f);
    badError.error.assign(5, 0.0f);
    CHECK_THROWS_AS(compareImages(badError, solid(2, 2, 0.5f), {}), ImageError);
}

TEST_CASE("the report and the heatmap say the same as the comparison", "[compare][report]") {
    LinearImage ref = solid(3, 1, 0.5f);
    LinearImage ours = ref;
    ours.rgb[0] = 0.9f;                       // far beyond
    ours.rgb[3] = 0.5f + 0.5f * float(quantisationFloor(0.5f, 8, true)); // within
    ComparisonResult r = compareImages(ours, ref, {});
    ComparisonNames names{"ours \"a\".png", "ref.png", encodingName(ref)};
    std::string json = comparisonJson(r, {}, names);
    CHECK_THAT(json, Catch::Contains("\"pixels\": 3"));
    CHECK_THAT(json, Catch::Contains("\"passed\": false"));
    CHECK_THAT(json, Catch::Contains("\"pixels_within\": 2"));
    CHECK_THAT(json, Catch::Contains("\"ours\": \"ours \\\"a\\\".png\""));
    CHECK_THAT(json, Catch::Contains("\"reference_encoding\": \"8-bit sRGB\""));
    CHECK_THAT(comparisonJson(compareImages(ref, ref, {}), {}, names), Catch::Contains("\"psnr\": null"));
    std::string table = comparisonTable(r, {}, names);
    CHECK_THAT(table, Catch::Contains("pixels      3") && Catch::Contains("FAIL"));

    LinearImage map = differenceHeatmap(ours, ref, {});
    auto display = [&](int x, int c) { return srgbEncode(map.rgb[map.index(x, 0) + c]); };
    CHECK(display(0, 0) > 0.5f); // red
    CHECK(display(0, 1) == Approx(0.0f).margin(1e-6));
    CHECK(display(1, 1) > 0.3f); // green-yellow: within
    CHECK(display(1, 0) < display(1, 1));
    CHECK(display(2, 0) == 0.0f); // black: identical
    CHECK(display(2, 1) == 0.0f);
}

// --- Real POV-Ray ----------------------------------------------------------------------------

TEST_CASE("POV-Ray PNGs and EXR read and write back bit-identically", "[compare][povray]") {
    // Not skipped without POV-Ray: the comparison exists to check against it.
    std::string povray = findPovray();
    INFO("POV-Ray 3.7 is not installed (on Debian: apt-get install povray)");
    REQUIRE_FALSE(povray.empty());
    TempDir dir;
    writeBytes(dir / "scene.pov",
               "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
               "camera { location <0, 0.5, -4> look_at 0 }\nlight_source { <3, 4, -5> rgb 1 }\n"
               "sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } finish { phong 0.2 } }\n"
               "plane { y, -1 pigment { checker rgb 1 rgb 0.05 } }\n");
    auto render = [&](const std::string& out, const std::string& flags) {
        std::string cmd = "cd " + shellQuoted(dir.path.string()) + " && " + shellQuoted(povray) + " +Iscene.pov +O" + out +
                          " +W32 +H24 -A -D +WT1 -GA " + flags + " > povray.log 2>&1";
        INFO(cmd << "\n" << readBytes(dir / "povray.log"));
        REQUIRE(exitStatus(std::system(cmd.c_str())) == 0);
        REQUIRE(fs::exists(dir / out));
    };
    render("lin16.png", "+FN16 File_Gamma=1.0");
    render("srgb8.png", "+FN8");
    render("srgb16.png", "+FN16");
    render("half.exr", "+FE");

    struct Case {
        const char* file;
        int bits;
        bool linear;
    };
    // Loops, not sections: Catch would rerun the renders for every section.
    for (Case c : {Case{"lin16.png", 16, true}, Case{"srgb8.png", 8, false}, Case{"srgb16.png", 16, false}}) {
        INFO(c.file);
        {
            LinearImage ref = readImage(dir / c.file);
            CHECK(ref.width == 32);
            CHECK(ref.height == 24);
            CHECK(ref.bits == c.bits);
            CHECK(ref.srgb == !c.linear);
            writePng(dir / "ours.png", ref, c.bits, c.linear);
            LinearImage back = readImage(dir / "ours.png");
            INFO("first difference at sample " << firstDifference(ref.rgb, back.rgb));
            CHECK(sameFloats(ref.rgb, back.rgb));
            // The colour chunks are POV-Ray's.
            auto theirs = chunksOf(readBytes(dir / c.file)), ours = chunksOf(readBytes(dir / "ours.png"));
            for (const char* type : {"IHDR", "gAMA", "sRGB", "sBIT"}) {
                INFO(type);
                REQUIRE(bool(findChunk(theirs, type)) == bool(findChunk(ours, type)));
                if (findChunk(theirs, type)) CHECK(findChunk(theirs, type)->body == findChunk(ours, type)->body);
            }
            // Identical files compare as identical.
            CHECK(compareImages(back, ref, {}).passed());
            CHECK(std::isinf(compareImages(back, ref, {}).psnr));
        }
    }
    // The 8-bit sRGB and 16-bit linear renders agree within the 8-bit floor.
    CHECK(compareImages(readImage(dir / "lin16.png"), readImage(dir / "srgb8.png"), {}).passed());
    {
        // POV-Ray's half-float EXR.
        LinearImage half = readImage(dir / "half.exr");
        CHECK(half.floatingPoint);
        CHECK(half.bits == 16);
        LinearImage lin = readImage(dir / "lin16.png");
        ComparisonOptions o;
        o.tolerance = 2e-3; // half precision against 16-bit quanta
        CHECK(compareImages(half, lin, o).passed());
    }
}

// --- The command -----------------------------------------------------------------------------

TEST_CASE("pencil compare exits 0 when within and 1 when not and 2 for bad input", "[compare][cli]") {
    std::string pencil = pencilExecutable();
    INFO("the pencil executable next to the unit tests (build/app/pencil)");
    REQUIRE_FALSE(pencil.empty());
    TempDir dir;
    LinearImage a = solid(6, 4, 0.5f), b = a;
    b.rgb[3 * 7 + 1] = 0.9f;
    writePng(dir / "a.png", a, 8, false);
    writePng(dir / "b.png", b, 8, false);
    writePng(dir / "small.png", solid(3, 4, 0.5f), 8, false);
    auto run = [&](const std::string& args) {
        std::string cmd = shellQuoted(pencil) + " compare " + args + " > " + shellQuoted(dir / "out.txt") + " 2>&1";
        return exitStatus(std::system(cmd.c_str()));
    };
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "a.png")) == 0);
    CHECK_THAT(readBytes(dir / "out.txt"), Catch::Contains("PASS"));
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "b.png") + " --report " + shellQuoted(dir / "r.json") +
              " --heatmap " + shellQuoted(dir / "h.png")) == 1);
    CHECK_THAT(readBytes(dir / "out.txt"), Catch::Contains("FAIL") && Catch::Contains("    1     1"));
    CHECK_THAT(readBytes(dir / "r.json"), Catch::Contains("\"passed\": false") && Catch::Contains("\"x\": 1, \"y\": 1"));
    LinearImage map = readImage(dir / "h.png");
    CHECK(map.width == 6);
    CHECK(srgbEncode(map.rgb[map.index(1, 1)]) > 0.5f);
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "b.png") + " --tolerance 0.5") == 0);
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "b.png") + " --floor=0.5") == 0);
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "small.png")) == 2);
    CHECK_THAT(readBytes(dir / "out.txt"), Catch::Contains("size mismatch"));
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "missing.png")) == 2);
    CHECK(run(shellQuoted(dir / "a.png")) == 2);
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "a.png") + " --tolerance -1") == 2);
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "a.png") + " --tolerance") == 2);
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "a.png") + " --bogus") == 2);
    CHECK(run(shellQuoted(dir / "a.png") + " " + shellQuoted(dir / "a.png") + " --report " + shellQuoted(dir / "no/such/dir.json")) == 2);
}
