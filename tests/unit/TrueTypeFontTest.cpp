// The TrueType reader behind the text object: glyph outlines, boxes and placements as POV-Ray
// 3.7's truetype.cpp computes them, checked against the fonts Debian's povray package installs
// (read here by a small reader of the test's own) and against small fonts the test builds to
// reach POV-Ray's quirks (composite glyphs, kerning subtables, empty glyphs, the glyph cache).
#include "TrueTypeFont.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace pencil;

namespace {

const std::string kFontDir = "/usr/share/povray-3.7/include/";

// Catch2 v2 has no SKIP: a test whose font is not installed says so and passes.
bool haveFont(const std::string& path) {
    if (std::filesystem::exists(path)) return true;
    WARN("skipped: " << path << " is not installed");
    return false;
}

std::vector<std::uint32_t> codesOf(const std::string& s) {
    std::vector<std::uint32_t> codes;
    for (const unsigned char c : s) codes.push_back(c);
    return codes;
}

std::vector<Glyph> layout(const std::string& path, const std::string& text,
                          const Vec3& step = Vec3::Zero()) {
    return layoutTrueTypeText(path, codesOf(text), step);
}

std::vector<unsigned char> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A scratch directory of the test's own, removed when the test ends.
struct TempDir {
    std::filesystem::path path;
    TempDir() {
        std::random_device random;
        path = std::filesystem::temp_directory_path() / ("pencil-truetype-test-" + std::to_string(random()));
        std::filesystem::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    std::string write(const std::string& name, const std::vector<unsigned char>& bytes) const {
        const std::filesystem::path file = path / name;
        std::ofstream out(file, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        return file.string();
    }
};

enum class Outcome { Laid, FontError, OtherError };

// What the layout of `text` does with the file: a result, a FontError, or anything else.
Outcome outcomeOf(const std::string& path, const std::string& text) {
    try {
        layout(path, text);
        return Outcome::Laid;
    } catch (const FontError&) {
        return Outcome::FontError;
    } catch (...) {
        return Outcome::OtherError;
    }
}

std::string fontErrorOf(const std::string& path, const std::string& text) {
    try {
        layout(path, text);
    } catch (const FontError& e) {
        return e.what();
    }
    return "";
}

// The test's own reader of the few tables it checks the layout against, written from the
// TrueType specification: the table directory, head, maxp, hhea, hmtx, loca and glyph headers,
// the Macintosh (1, 0) format 0 character map POV-Ray's default charset searches first, and the
// horizontal format 0 kerning pairs.
class FontView {
public:
    explicit FontView(const std::string& path) : d_(readBytes(path)) {
        for (int i = 0; i < u16(4); ++i) {
            const std::size_t entry = 12 + 16 * std::size_t(i);
            tables_[std::string(d_.begin() + long(entry), d_.begin() + long(entry) + 4)] = {u32(entry + 8),
                                                                                          u32(entry + 12)};
        }
    }
    std::size_t size() const { return d_.size(); }
    std::uint32_t offset(const std::string& t) const { return tables_.at(t).first; }
    std::uint32_t length(const std::string& t) const { return tables_.at(t).second; }
    bool has(const std::string& t) const { return tables_.count(t) != 0; }
    int unitsPerEm() const { return u16(offset("head") + 18); }
    int numGlyphs() const { return u16(offset("maxp") + 4); }
    int numberOfHMetrics() const { return u16(offset("hhea") + 34); }
    int advance(int g) const {
        const int n = numberOfHMetrics();
        return u16(offset("hmtx") + 4 * std::size_t(std::min(g, n - 1)));
    }
    int lsb(int g) const {
        const int n = numberOfHMetrics();
        if (g < n) return s16(offset("hmtx") + 4 * std::size_t(g) + 2);
        return s16(offset("hmtx") + 4 * std::size_t(n) + 2 * std::size_t(g - n));
    }
    std::uint32_t glyphStart(int g) const {
        const bool longOffsets = s16(offset("head") + 50) != 0;
        const std::uint32_t at = longOffsets ? u32(offset("loca") + 4 * std::size_t(g))
                                             : 2u * u16(offset("loca") + 2 * std::size_t(g));
        return offset("glyf") + at;
    }
    // numContours, xMin, yMin, xMax, yMax of the glyph's record.
    std::array<int, 5> glyphHeader(int g) const {
        const std::uint32_t at = glyphStart(g);
        return {s16(at), s16(at + 2), s16(at + 4), s16(at + 6), s16(at + 8)};
    }
    int macGlyph(unsigned code) const {
        const std::uint32_t cmap = offset("cmap");
        for (int i = 0; i < u16(cmap + 2); ++i) {
            const std::size_t rec = cmap + 4 + 8 * std::size_t(i);
            if (u16(rec) == 1 && u16(rec + 2) == 0) {
                const std::uint32_t table = cmap + u32(rec + 4);
                REQUIRE(u16(table) == 0);
                return d_.at(table + 6 + code);
            }
        }
        FAIL("no Macintosh Roman character map");
        return 0;
    }
    // Where the kerning table's subtables end (the file's start when it has none).
    std::size_t kernEnd() const {
        if (!has("kern")) return 0;
        std::size_t at = offset("kern") + 4;
        for (int t = 0; t < u16(offset("kern") + 2); ++t)
            at += (u16(at + 4) >> 8) == 0 ? 14 + 6 * std::size_t(u16(at + 6)) : std::size_t(u16(at + 2));
        return at;
    }
    // The kerning value for the pair, summed over the horizontal format 0 subtables (0 if none).
    int kern(int left, int right) const {
        if (!has("kern")) return 0;
        std::size_t at = offset("kern") + 4;
        int sum = 0;
        for (int t = 0; t < u16(offset("kern") + 2); ++t) {
            const int coverage = u16(at + 4);
            const int pairs = (coverage >> 8) == 0 ? u16(at + 6) : 0;
            for (int k = 0; k < pairs; ++k) {
                const std::size_t p = at + 14 + 6 * std::size_t(k);
                if ((coverage & 1) && u16(p) == left && u16(p + 2) == right) sum += s16(p + 4);
            }
            at += (coverage >> 8) == 0 ? 14 + 6 * std::size_t(pairs) : u16(at + 2);
        }
        return sum;
    }

private:
    int u16(std::size_t at) const { return d_.at(at) << 8 | d_.at(at + 1); }
    int s16(std::size_t at) const { return std::int16_t(u16(at)); }
    std::uint32_t u32(std::size_t at) const {
        return std::uint32_t(u16(at)) << 16 | std::uint32_t(u16(at + 2));
    }
    std::vector<unsigned char> d_;
    std::map<std::string, std::pair<std::uint32_t, std::uint32_t>> tables_;
};

// What ProcessNewTTF specifies for a glyph's translation: the first glyph shifted by -xMin and
// followed at its advance less its lsb; each later one at the running offset plus its lsb less
// its xMin plus the kerning (clamped at -unitsPerEm), the running offset moving on by the
// advance plus the kerning and by the offset vector after every character.
struct Placement {
    int advance = 0, lsb = 0, xMin = 0, kernBefore = 0;
};
std::vector<Vec3> expectedOffsets(const std::vector<Placement>& places, int unitsPerEm, const Vec3& step) {
    std::vector<Vec3> out;
    const double f = 1.0 / unitsPerEm;
    Vec3 total = Vec3::Zero();
    for (std::size_t i = 0; i < places.size(); ++i) {
        const Placement& p = places[i];
        if (i == 0) {
            out.emplace_back(-p.xMin * f, 0.0, 0.0);
            total = Vec3((p.advance - p.lsb) * f, 0.0, 0.0);
        } else {
            const int k = std::max(p.kernBefore, -unitsPerEm);
            out.emplace_back(total.x() + (p.lsb - p.xMin + k) * f, total.y(), 0.0);
            total.x() += (p.advance + k) * f;
        }
        total += step;
    }
    return out;
}

void checkOffsets(const std::vector<Glyph>& glyphs, const std::vector<Vec3>& expected) {
    REQUIRE(glyphs.size() == expected.size());
    for (std::size_t i = 0; i < glyphs.size(); ++i) {
        INFO("glyph " << i);
        CHECK(glyphs[i].offset.x() == Approx(expected[i].x()).margin(1e-12));
        CHECK(glyphs[i].offset.y() == Approx(expected[i].y()).margin(1e-12));
        CHECK(glyphs[i].offset.z() == expected[i].z());
    }
}

// Placements for a text in a real font, from the test's reader (with the library's xMin, which
// the box test checks on its own).
std::vector<Placement> placementsOf(const FontView& font, const std::string& text,
                                    const std::vector<Glyph>& glyphs) {
    std::vector<Placement> places;
    int previous = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const int g = font.macGlyph(static_cast<unsigned char>(text[i]));
        places.push_back(
            {font.advance(g), font.lsb(g), glyphs.at(i).xMin, i == 0 ? 0 : font.kern(previous, g)});
        previous = g;
    }
    return places;
}

bool sameContours(const Glyph& a, const Glyph& b) {
    if (a.contours.size() != b.contours.size()) return false;
    for (std::size_t i = 0; i < a.contours.size(); ++i)
        if (a.contours[i].x != b.contours[i].x || a.contours[i].y != b.contours[i].y ||
            a.contours[i].onCurve != b.contours[i].onCurve)
            return false;
    return true;
}

// ---- Fonts built by the test -------------------------------------------------------------

struct Bytes {
    std::vector<unsigned char> b;
    void u8(int v) { b.push_back(static_cast<unsigned char>(v & 0xFF)); }
    void u16(int v) {
        u8(v >> 8);
        u8(v);
    }
    void u32(std::uint32_t v) {
        u16(int(v >> 16));
        u16(int(v & 0xFFFF));
    }
    void append(const std::vector<unsigned char>& more) { b.insert(b.end(), more.begin(), more.end()); }
};

struct Pt {
    int x, y;
    bool on;
};
using Contours = std::vector<std::vector<Pt>>;

std::array<int, 4> boxOf(const Contours& contours) {
    std::array<int, 4> box = {1 << 20, 1 << 20, -(1 << 20), -(1 << 20)};
    for (const auto& c : contours)
        for (const Pt& p : c) box = {std::min(box[0], p.x), std::min(box[1], p.y), std::max(box[2], p.x),
                                     std::max(box[3], p.y)};
    return box;
}

// A simple glyph record, coordinates in the shortest form (unchanged, a byte with its sign in the
// flag, or a word) and runs of equal flags written with repeat counts.
std::vector<unsigned char> simpleGlyph(const Contours& contours, const std::array<int, 4>& box) {
    Bytes g;
    g.u16(int(contours.size()));
    for (const int v : box) g.u16(v);
    int end = -1;
    for (const auto& c : contours) g.u16(end += int(c.size()));
    g.u16(0); // no instructions
    std::vector<int> flags;
    Bytes xs, ys;
    int lastX = 0, lastY = 0;
    for (const auto& c : contours) {
        for (const Pt& p : c) {
            int flag = p.on ? 0x01 : 0;
            const int dx = p.x - lastX, dy = p.y - lastY;
            if (dx == 0) {
                flag |= 0x10;
            } else if (dx > -256 && dx < 256) {
                flag |= 0x02 | (dx > 0 ? 0x10 : 0);
                xs.u8(std::abs(dx));
            } else {
                xs.u16(dx);
            }
            if (dy == 0) {
                flag |= 0x20;
            } else if (dy > -256 && dy < 256) {
                flag |= 0x04 | (dy > 0 ? 0x20 : 0);
                ys.u8(std::abs(dy));
            } else {
                ys.u16(dy);
            }
            flags.push_back(flag);
            lastX = p.x;
            lastY = p.y;
        }
    }
    for (std::size_t i = 0; i < flags.size();) {
        std::size_t run = 1;
        while (i + run < flags.size() && flags[i + run] == flags[i] && run < 256) ++run;
        if (run > 1) {
            g.u8(flags[i] | 0x08);
            g.u8(int(run - 1));
        } else {
            g.u8(flags[i]);
        }
        i += run;
    }
    g.append(xs.b);
    g.append(ys.b);
    return g.b;
}
std::vector<unsigned char> simpleGlyph(const Contours& contours) {
    return simpleGlyph(contours, boxOf(contours));
}

struct Component {
    int flags = 0x0002; // ARGS_ARE_XY_VALUES, byte arguments
    int glyph = 0;
    int arg1 = 0, arg2 = 0;
    std::vector<int> scales; // F2Dot14 values as written
};
std::vector<unsigned char> compositeGlyph(const std::array<int, 4>& box,
                                          const std::vector<Component>& parts) {
    Bytes g;
    g.u16(-1);
    for (const int v : box) g.u16(v);
    for (const Component& c : parts) {
        g.u16(c.flags);
        g.u16(c.glyph);
        if (c.flags & 0x0001) {
            g.u16(c.arg1);
            g.u16(c.arg2);
        } else {
            g.u8(c.arg1);
            g.u8(c.arg2);
        }
        for (const int s : c.scales) g.u16(s);
    }
    return g.b;
}

struct KernSub {
    int coverage = 0x0001;
    std::vector<std::array<int, 3>> pairs; // left, right, value
};
std::vector<unsigned char> kernTable(const std::vector<KernSub>& subs) {
    Bytes k;
    k.u16(0);
    k.u16(int(subs.size()));
    for (const KernSub& s : subs) {
        k.u16(0);
        k.u16(14 + 6 * int(s.pairs.size()));
        k.u16(s.coverage);
        k.u16(int(s.pairs.size()));
        k.u16(0);
        k.u16(0);
        k.u16(0);
        for (const auto& p : s.pairs) {
            k.u16(p[0]);
            k.u16(p[1]);
            k.u16(p[2]);
        }
    }
    return k.b;
}

struct FontSpec {
    int unitsPerEm = 1000;
    std::vector<std::vector<unsigned char>> glyphs; // records; an empty one has no outline
    std::vector<std::pair<int, int>> metrics;       // advance width, lsb of each glyph
    std::map<int, int> map;                         // character code -> glyph (a (1, 0) format 6 map)
    std::map<int, int> microsoftMap;                // a (3, 0) format 4 map, if not empty ...
    std::set<int> byDelta;                          // ... its codes mapped by idDelta, not the array
    std::vector<unsigned char> kern;                // the kern table, if any
    std::set<std::string> leaveOut;                 // tables not to write
};

// A TrueType file of the spec's tables; `base` is where it starts in a larger file (a collection).
std::vector<unsigned char> buildFont(const FontSpec& spec, std::uint32_t base = 0) {
    const int numGlyphs = int(spec.glyphs.size());
    std::map<std::string, std::vector<unsigned char>> tables;
    Bytes mac;
    const int entries = spec.map.empty() ? 1 : spec.map.rbegin()->first + 1;
    mac.u16(6);
    mac.u16(10 + 2 * entries);
    mac.u16(0);
    mac.u16(0);
    mac.u16(entries);
    for (int c = 0; c < entries; ++c) mac.u16(spec.map.count(c) ? spec.map.at(c) : 0);
    // Format 4: a segment of one code for each entry, and the closing segment at 0xFFFF.
    Bytes microsoft;
    const int segments = int(spec.microsoftMap.size()) + 1;
    microsoft.u16(4);
    microsoft.u16(16 + 8 * segments + 2 * int(spec.microsoftMap.size()));
    microsoft.u16(0);
    microsoft.u16(2 * segments);
    microsoft.u16(0);
    microsoft.u16(0);
    microsoft.u16(0);
    for (const auto& entry : spec.microsoftMap) microsoft.u16(entry.first);
    microsoft.u16(0xFFFF);
    microsoft.u16(0);
    for (const auto& entry : spec.microsoftMap) microsoft.u16(entry.first);
    microsoft.u16(0xFFFF);
    for (const auto& [code, glyph] : spec.microsoftMap)
        microsoft.u16(spec.byDelta.count(code) ? glyph - code : 0);
    microsoft.u16(1);
    int i = 0, k = 0;
    for (const auto& entry : spec.microsoftMap) {
        // From this idRangeOffset entry to glyph array entry k.
        microsoft.u16(spec.byDelta.count(entry.first) ? 0 : 2 * (segments - i) + 2 * k);
        ++i;
        ++k;
    }
    microsoft.u16(0);
    for (const auto& entry : spec.microsoftMap) microsoft.u16(entry.second);
    Bytes cmap;
    const bool both = !spec.microsoftMap.empty();
    cmap.u16(0);
    cmap.u16(both ? 2 : 1);
    cmap.u16(1);
    cmap.u16(0);
    cmap.u32(both ? 20 : 12);
    if (both) {
        cmap.u16(3);
        cmap.u16(0);
        cmap.u32(20 + std::uint32_t(mac.b.size()));
    }
    cmap.append(mac.b);
    if (both) cmap.append(microsoft.b);
    tables["cmap"] = cmap.b;
    Bytes glyf, loca;
    for (const auto& g : spec.glyphs) {
        loca.u32(std::uint32_t(glyf.b.size()));
        glyf.append(g);
    }
    loca.u32(std::uint32_t(glyf.b.size()));
    tables["glyf"] = glyf.b;
    tables["loca"] = loca.b;
    Bytes head;
    head.u32(0x00010000);
    head.u32(0x00010000);
    head.u32(0);
    head.u32(0x5F0F3CF5);
    head.u16(0);
    head.u16(spec.unitsPerEm);
    for (int i = 0; i < 4; ++i) head.u32(0); // created, modified
    for (int i = 0; i < 4; ++i) head.u16(0); // the font's box
    head.u16(0);
    head.u16(8);
    head.u16(2);
    head.u16(1); // long loca offsets
    head.u16(0);
    tables["head"] = head.b;
    Bytes hhea;
    hhea.u32(0x00010000);
    for (int i = 0; i < 15; ++i) hhea.u16(0);
    hhea.u16(int(spec.metrics.size()));
    tables["hhea"] = hhea.b;
    Bytes hmtx;
    for (const auto& [advance, lsb] : spec.metrics) {
        hmtx.u16(advance);
        hmtx.u16(lsb);
    }
    tables["hmtx"] = hmtx.b;
    Bytes maxp;
    maxp.u32(0x00005000);
    maxp.u16(numGlyphs);
    tables["maxp"] = maxp.b;
    if (!spec.kern.empty()) tables["kern"] = spec.kern;
    for (const std::string& t : spec.leaveOut) tables.erase(t);

    Bytes file;
    file.u32(0x00010000);
    file.u16(int(tables.size()));
    file.u16(0);
    file.u16(0);
    file.u16(0);
    std::uint32_t at = 12 + 16 * std::uint32_t(tables.size());
    std::vector<unsigned char> data;
    for (const auto& [name, bytes] : tables) {
        for (const char c : name) file.u8(c);
        file.u32(0);
        file.u32(base + at + std::uint32_t(data.size()));
        file.u32(std::uint32_t(bytes.size()));
        data.insert(data.end(), bytes.begin(), bytes.end());
        while (data.size() % 4) data.push_back(0);
    }
    file.append(data);
    return file.b;
}

// The test fonts' glyphs: 0 a triangle (the missing glyph), 1 a flat rectangle whose lsb differs
// from its xMin, 2 a square.
const Contours kTriangle = {{{0, 0, true}, {400, 0, true}, {200, 600, true}}};
const Contours kRectangle = {{{50, 0, true}, {550, 0, true}, {550, 100, true}, {50, 100, true}}};
const Contours kSquare = {{{20, 0, true}, {420, 0, true}, {420, 400, true}, {20, 400, true}}};

FontSpec basicSpec() {
    FontSpec s;
    s.glyphs = {simpleGlyph(kTriangle), simpleGlyph(kRectangle), simpleGlyph(kSquare)};
    s.metrics = {{500, 0}, {600, 30}, {700, 20}};
    s.map = {{'A', 1}, {'V', 2}};
    return s;
}

// The contour's points in font units (the library keeps em units).
std::vector<Pt> pointsOf(const GlyphContour& c, int unitsPerEm) {
    std::vector<Pt> pts;
    for (std::size_t i = 0; i + 1 < c.x.size(); ++i)
        pts.push_back({int(std::lround(c.x[i] * unitsPerEm)), int(std::lround(c.y[i] * unitsPerEm)),
                       c.onCurve[i] != 0});
    return pts;
}
bool samePoints(const std::vector<Pt>& a, const std::vector<Pt>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const Pt& p, const Pt& q) { return p.x == q.x && p.y == q.y && p.on == q.on; });
}

} // namespace

// ---- The installed fonts ---------------------------------------------------------------------

TEST_CASE("every contour is closed and lies in its glyph's box", "[truetype]") {
    for (const char* name : {"timrom.ttf", "cyrvetic.ttf", "crystal.ttf", "povlogo.ttf"}) {
        const std::string path = kFontDir + name;
        if (!haveFont(path)) continue;
        INFO(name);
        const FontView view(path);
        std::string text;
        for (int c = 33; c < 127; ++c) text += char(c);
        const std::vector<Glyph> glyphs = layout(path, text);
        REQUIRE(glyphs.size() == text.size());
        int drawn = 0;
        for (std::size_t i = 0; i < glyphs.size(); ++i) {
            const Glyph& g = glyphs[i];
            INFO("character " << text[i]);
            CHECK(g.unitsPerEm == view.unitsPerEm());
            const int index = view.macGlyph(static_cast<unsigned char>(text[i]));
            const std::array<int, 5> header = view.glyphHeader(index);
            if (header[0] <= 0) continue; // not a simple glyph with its own outline
            CHECK(int(g.contours.size()) == header[0]);
            const double f = 1.0 / g.unitsPerEm, eps = 1e-9;
            int xMin = header[1], yMin = header[2], xMax = header[3], yMax = header[4];
            for (const GlyphContour& c : g.contours) {
                REQUIRE(c.x.size() >= 2);
                REQUIRE(c.y.size() == c.x.size());
                REQUIRE(c.onCurve.size() == c.x.size());
                CHECK(c.x.front() == c.x.back());
                CHECK(c.y.front() == c.y.back());
                CHECK(c.onCurve.front() == c.onCurve.back());
                for (std::size_t k = 0; k < c.x.size(); ++k) {
                    CHECK(c.x[k] >= g.xMin * f - eps);
                    CHECK(c.x[k] <= g.xMax * f + eps);
                    CHECK(c.y[k] >= g.yMin * f - eps);
                    CHECK(c.y[k] <= g.yMax * f + eps);
                    CHECK((c.onCurve[k] == 0 || c.onCurve[k] == 1));
                    xMin = std::min<int>(xMin, int(std::lround(c.x[k] * g.unitsPerEm)));
                    xMax = std::max<int>(xMax, int(std::lround(c.x[k] * g.unitsPerEm)));
                    yMin = std::min<int>(yMin, int(std::lround(c.y[k] * g.unitsPerEm)));
                    yMax = std::max<int>(yMax, int(std::lround(c.y[k] * g.unitsPerEm)));
                }
            }
            // The box is the record's, grown to take in every point (ExtractGlyphOutline).
            CHECK(std::array<int, 4>{g.xMin, g.yMin, g.xMax, g.yMax} ==
                  std::array<int, 4>{xMin, yMin, xMax, yMax});
            ++drawn;
        }
        CHECK(drawn > 0);
    }
}

TEST_CASE("the first glyph is shifted to start at the origin", "[truetype]") {
    for (const char* name : {"timrom.ttf", "cyrvetic.ttf", "crystal.ttf", "povlogo.ttf"}) {
        const std::string path = kFontDir + name;
        if (!haveFont(path)) continue;
        INFO(name);
        for (const char* text : {"A", "j", "W.", "Pov"}) {
            const std::vector<Glyph> glyphs = layout(path, text, Vec3(0.3, 0.2, 0.1));
            REQUIRE(!glyphs.empty());
            const double shift = -glyphs[0].xMin / double(glyphs[0].unitsPerEm);
            CHECK(glyphs[0].offset.x() == Approx(shift).margin(1e-12));
            CHECK(glyphs[0].offset.y() == 0.0);
            CHECK(glyphs[0].offset.z() == 0.0);
        }
    }
}

TEST_CASE("each glyph follows the one before by advance, lsb and kerning", "[truetype]") {
    for (const char* name : {"timrom.ttf", "cyrvetic.ttf", "crystal.ttf", "povlogo.ttf"}) {
        const std::string path = kFontDir + name;
        if (!haveFont(path)) continue;
        INFO(name);
        const FontView view(path);
        for (const std::string& text : std::vector<std::string>{"AVAWa To", "LT Yo, Pov", "PPP"}) {
            INFO(text);
            const std::vector<Glyph> glyphs = layout(path, text);
            checkOffsets(glyphs,
                         expectedOffsets(placementsOf(view, text, glyphs), view.unitsPerEm(), Vec3::Zero()));
        }
    }
}

TEST_CASE("a kerning pair moves the second glyph of AV", "[truetype]") {
    const std::string path = kFontDir + "timrom.ttf";
    if (!haveFont(path)) return;
    const FontView view(path);
    const int a = view.macGlyph('A'), v = view.macGlyph('V');
    const int k = view.kern(a, v);
    REQUIRE(k != 0); // Times Roman kerns A and V
    const std::vector<Glyph> av = layout(path, "AV");
    const std::vector<Glyph> justV = layout(path, "V");
    REQUIRE(av.size() == 2);
    // The V is the same glyph wherever it stands; only its place differs.
    CHECK(sameContours(av[1], justV[0]));
    CHECK(av[1].xMin == justV[0].xMin);
    const double f = 1.0 / view.unitsPerEm();
    const double unkerned = (view.advance(a) - view.lsb(a)) * f + (view.lsb(v) - av[1].xMin) * f;
    CHECK(av[1].offset.x() == Approx(unkerned + k * f).margin(1e-12));
    CHECK(av[1].offset.x() != Approx(unkerned).margin(1e-9));
}

TEST_CASE("offsets increase along x for ordinary text", "[truetype]") {
    for (const char* name : {"timrom.ttf", "cyrvetic.ttf", "crystal.ttf"}) {
        const std::string path = kFontDir + name;
        if (!haveFont(path)) continue;
        INFO(name);
        const std::vector<Glyph> glyphs = layout(path, "Hello, World");
        for (std::size_t i = 1; i < glyphs.size(); ++i)
            CHECK(glyphs[i].offset.x() > glyphs[i - 1].offset.x());
    }
}

TEST_CASE("the offset vector adds i times itself to glyph i in x and y, never in z", "[truetype]") {
    const std::string path = kFontDir + "cyrvetic.ttf";
    if (!haveFont(path)) return;
    const Vec3 step(0.5, -0.25, 2.0);
    const std::vector<Glyph> plain = layout(path, "abcd");
    const std::vector<Glyph> stepped = layout(path, "abcd", step);
    REQUIRE(stepped.size() == plain.size());
    for (std::size_t i = 0; i < plain.size(); ++i) {
        INFO("glyph " << i);
        CHECK(stepped[i].offset.x() == Approx(plain[i].offset.x() + double(i) * step.x()).margin(1e-12));
        CHECK(stepped[i].offset.y() == Approx(plain[i].offset.y() + double(i) * step.y()).margin(1e-12));
        // ProcessNewTTF translates each glyph by a vector whose z it never sets.
        CHECK(stepped[i].offset.z() == 0.0);
    }
}

TEST_CASE("a space has no contours and a zero box, and advances by its metrics", "[truetype]") {
    const std::string path = kFontDir + "timrom.ttf";
    if (!haveFont(path)) return;
    const FontView view(path);
    const std::vector<Glyph> glyphs = layout(path, " a a");
    REQUIRE(glyphs.size() == 4);
    for (const std::size_t i : {0, 2}) {
        CHECK(glyphs[i].contours.empty());
        CHECK(std::array<int, 4>{glyphs[i].xMin, glyphs[i].yMin, glyphs[i].xMax, glyphs[i].yMax} ==
              std::array<int, 4>{0, 0, 0, 0});
    }
    CHECK(!glyphs[1].contours.empty());
    CHECK(glyphs[0].offset.x() == 0.0);
    checkOffsets(glyphs,
                 expectedOffsets(placementsOf(view, " a a", glyphs), view.unitsPerEm(), Vec3::Zero()));
}

TEST_CASE("a character the font lacks is drawn with glyph 0", "[truetype]") {
    const std::string path = kFontDir + "timrom.ttf";
    if (!haveFont(path)) return;
    const FontView view(path);
    REQUIRE(view.macGlyph(1) == 0);
    REQUIRE(view.macGlyph(2) == 0);
    const std::vector<Glyph> glyphs = layoutTrueTypeText(path, {'a', 1, 'b', 2}, Vec3::Zero());
    REQUIRE(glyphs.size() == 4);
    CHECK(sameContours(glyphs[1], glyphs[3]));
    const std::array<int, 5> header = view.glyphHeader(0);
    CHECK(int(glyphs[1].contours.size()) == header[0]);
    const double f = 1.0 / view.unitsPerEm();
    // Glyph 0's metrics place it and the glyph after it.
    const double total = (view.advance(view.macGlyph('a')) - view.lsb(view.macGlyph('a'))) * f;
    const int kern = view.kern(view.macGlyph('a'), 0);
    CHECK(glyphs[1].offset.x() == Approx(total + (view.lsb(0) - glyphs[1].xMin + kern) * f).margin(1e-12));
    // The Microsoft map (charset utf8) lacks U+4E00 too.
    const std::vector<Glyph> han = layoutTrueTypeText(path, {0x4E00}, Vec3::Zero(), 1);
    REQUIRE(han.size() == 1);
    CHECK(sameContours(han[0], glyphs[1]));
}

TEST_CASE("charset utf8 finds a symbol font's characters 0xF000 up", "[truetype]") {
    const std::string path = kFontDir + "povlogo.ttf";
    if (!haveFont(path)) return;
    // povlogo's Microsoft map is a symbol map at 0xF020-0xF0FF; with charset ascii the
    // Macintosh map answers, with utf8 the Microsoft map, found by the second look at 0xF050.
    const std::vector<Glyph> mac = layoutTrueTypeText(path, {'P'}, Vec3::Zero(), 0);
    const std::vector<Glyph> microsoft = layoutTrueTypeText(path, {'P'}, Vec3::Zero(), 1);
    REQUIRE(mac.size() == 1);
    REQUIRE(microsoft.size() == 1);
    CHECK(!mac[0].contours.empty());
    CHECK(sameContours(mac[0], microsoft[0]));
}

TEST_CASE("the layout stops at a code 0, the end of POV-Ray's string", "[truetype]") {
    const std::string path = kFontDir + "timrom.ttf";
    if (!haveFont(path)) return;
    CHECK(layoutTrueTypeText(path, {'a', 'b', 0, 'c'}, Vec3::Zero()).size() == 2);
    CHECK(layoutTrueTypeText(path, {}, Vec3::Zero()).empty());
}

// ---- Files that are not fonts POV-Ray reads --------------------------------------------------

TEST_CASE("a missing, empty or non-font file is a FontError naming it", "[truetype]") {
    TempDir dir;
    const std::string missing = (dir.path / "no-such-font.ttf").string();
    CHECK_THROWS_WITH(layout(missing, "a"),
                      Catch::Contains("cannot open font file") && Catch::Contains(missing));
    CHECK_THROWS_AS(layout(dir.path.string(), "a"), FontError);
    const std::string empty = dir.write("empty.ttf", {});
    CHECK_THROWS_WITH(layout(empty, "a"), Catch::Contains(empty) && Catch::Contains("empty"));
    const std::string text = "This is a text file, not a font. It has no table directory, only words.";
    const std::string notFont = dir.write("words.ttf", std::vector<unsigned char>(text.begin(), text.end()));
    CHECK(outcomeOf(notFont, "a") == Outcome::FontError);
    for (const std::size_t size : {1, 3, 7, 12, 64, 1000, 40000}) {
        std::mt19937 random{static_cast<unsigned>(size)};
        std::vector<unsigned char> garbage(size);
        for (auto& b : garbage) b = static_cast<unsigned char>(random());
        const std::string path = dir.write("garbage.ttf", garbage);
        INFO(size << " random bytes");
        CHECK(outcomeOf(path, "Hello") == Outcome::FontError);
        garbage.resize(std::max<std::size_t>(size, 16));
        std::copy_n("ttcf", 4, garbage.begin()); // a collection header pointing anywhere
        CHECK(outcomeOf(dir.write("garbage.ttc", garbage), "Hello") == Outcome::FontError);
    }
}

TEST_CASE("a font lacking a mandatory table is refused, naming the table", "[truetype]") {
    TempDir dir;
    FontSpec spec = basicSpec();
    spec.leaveOut = {"hmtx", "loca"};
    const std::string message = fontErrorOf(dir.write("partial.ttf", buildFont(spec)), "A");
    CHECK_THAT(message, Catch::Contains("lacks the hmtx and loca tables") && Catch::Contains("partial.ttf"));
}

TEST_CASE("truncated copies of a font are FontErrors, never crashes", "[truetype]") {
    const std::string path = kFontDir + "timrom.ttf";
    if (!haveFont(path)) return;
    const FontView view(path);
    const std::vector<unsigned char> whole = readBytes(path);
    // POV-Ray reads these parts whole for any text; a copy that ends before one of them ends
    // cannot be read.
    const std::size_t numGlyphs = std::size_t(view.numGlyphs());
    const std::size_t hMetrics = std::size_t(view.numberOfHMetrics());
    const std::size_t needed = std::max({std::size_t(view.offset("head")) + 54,
                                         std::size_t(view.offset("maxp")) + 6,
                                         std::size_t(view.offset("hhea")) + 36,
                                         view.offset("loca") + 2 * numGlyphs,
                                         view.offset("hmtx") + 4 * hMetrics + 2 * (numGlyphs - hMetrics),
                                         view.kernEnd()});
    REQUIRE(needed <= whole.size());
    TempDir dir;
    std::vector<std::size_t> lengths = {0, 1, 4, 11, 12, 13, 27, 100, 250, needed - 1, whole.size() - 1};
    for (std::size_t n = 0; n < whole.size(); n += 397) lengths.push_back(n);
    for (const std::size_t n : lengths) {
        INFO("the first " << n << " bytes");
        const std::vector<unsigned char> cut(whole.begin(), whole.begin() + long(n));
        const std::string copy = dir.write("cut.ttf", cut);
        const Outcome outcome = outcomeOf(copy, "Hello, World");
        CHECK(outcome != Outcome::OtherError);
        if (n < needed) CHECK(outcome == Outcome::FontError);
    }
    CHECK(outcomeOf(dir.write("whole.ttf", whole), "Hello, World") == Outcome::Laid);
}

TEST_CASE("corrupt bytes in a font give a layout or a FontError", "[truetype]") {
    const std::string path = kFontDir + "timrom.ttf";
    if (!haveFont(path)) return;
    const std::vector<unsigned char> whole = readBytes(path);
    TempDir dir;
    std::mt19937 random(7);
    int errors = 0;
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<unsigned char> bytes = whole;
        const int changes = 1 + int(random() % 8);
        for (int c = 0; c < changes; ++c) {
            // Mostly the directory and the small tables at the front, sometimes anywhere.
            const std::size_t span = trial % 2 ? bytes.size() : std::min<std::size_t>(bytes.size(), 700);
            const std::size_t at = random() % span;
            bytes[at] = static_cast<unsigned char>(random());
        }
        const Outcome outcome = outcomeOf(dir.write("corrupt.ttf", bytes), "AVAWa To, Hello");
        INFO("trial " << trial);
        CHECK(outcome != Outcome::OtherError);
        errors += outcome == Outcome::FontError;
    }
    CHECK(errors > 0); // the corruption does reach what the reader checks
}

// ---- Fonts built for POV-Ray's quirks ----------------------------------------------------------

TEST_CASE("simple glyphs decode flags, repeats, byte and word deltas", "[truetype]") {
    TempDir dir;
    FontSpec spec = basicSpec();
    const Contours shape = {
        {{0, 0, true}, {300, 0, true}, {600, 0, true}, {900, 0, false}, {900, -5, true}, {-400, 700, true}},
        {{10, 10, false}, {10, 10, false}, {265, 10, true}, {9, 266, true}}};
    spec.glyphs.push_back(simpleGlyph(shape, {0, 0, 0, 0})); // a header box smaller than the points
    spec.metrics.push_back({1000, 0});
    spec.map['S'] = 3;
    const std::string path = dir.write("simple.ttf", buildFont(spec));
    const std::vector<Glyph> glyphs = layout(path, "S");
    REQUIRE(glyphs.size() == 1);
    const Glyph& g = glyphs[0];
    REQUIRE(g.contours.size() == shape.size());
    for (std::size_t c = 0; c < shape.size(); ++c) {
        CHECK(samePoints(pointsOf(g.contours[c], 1000), shape[c]));
        for (std::size_t k = 0; k < shape[c].size(); ++k)
            CHECK(g.contours[c].x[k] == shape[c][k].x / 1000.0);
    }
    // The box grows from the record's to take in the points.
    CHECK(std::array<int, 4>{g.xMin, g.yMin, g.xMax, g.yMax} == std::array<int, 4>{-400, -5, 900, 700});
}

TEST_CASE("a flag repeat count running past the last point is consumed", "[truetype]") {
    TempDir dir;
    FontSpec spec = basicSpec();
    Bytes g;
    g.u16(1);
    for (const int v : {0, 0, 100, 100}) g.u16(v);
    g.u16(2); // one contour of three points
    g.u16(0);
    g.u8(0x01 | 0x08); // on curve, word deltas, repeated ...
    g.u8(5);           // ... five more times though two points remain
    for (const int dx : {0, 100, -50}) g.u16(dx);
    for (const int dy : {0, 0, 100}) g.u16(dy);
    spec.glyphs.push_back(g.b);
    spec.metrics.push_back({100, 0});
    spec.map['R'] = 3;
    const std::vector<Glyph> glyphs = layout(dir.write("repeat.ttf", buildFont(spec)), "R");
    REQUIRE(glyphs.at(0).contours.size() == 1);
    CHECK(samePoints(pointsOf(glyphs[0].contours[0], 1000),
                     {{0, 0, true}, {100, 0, true}, {50, 100, true}}));
}

TEST_CASE("composite glyphs: unsigned byte offsets and an em-unit box truncated into the header",
          "[truetype]") {
    TempDir dir;
    FontSpec spec = basicSpec();
    // POV-Ray reads byte arguments unsigned: 0xF6 is 246, not -10.
    spec.glyphs.push_back(compositeGlyph({100, 100, 900, 900}, {{0x0002, 2, 0xF6, 20, {}}}));
    // Word arguments; the header lies wholly left of and below the points.
    spec.glyphs.push_back(compositeGlyph({-300, -300, -100, -50}, {{0x0003, 2, 10, 5, {}}}));
    // Points at negative x against a header minimum of 0: -0.68 truncates to 0, not -1.
    spec.glyphs.push_back(compositeGlyph({0, 0, 10, 10}, {{0x0003, 2, -700, 0, {}}}));
    spec.metrics.insert(spec.metrics.end(), {{800, 0}, {800, 0}, {800, 0}});
    spec.map['a'] = 3;
    spec.map['b'] = 4;
    spec.map['c'] = 5;
    const std::string path = dir.write("composite.ttf", buildFont(spec));
    auto box = [](const Glyph& g) { return std::array<int, 4>{g.xMin, g.yMin, g.xMax, g.yMax}; };

    const Glyph a = layout(path, "a").at(0);
    REQUIRE(a.contours.size() == 1);
    CHECK(samePoints(pointsOf(a.contours[0], 1000),
                     {{266, 20, true}, {666, 20, true}, {666, 420, true}, {266, 420, true}}));
    // Every point (0.266 .. 0.666 em) is below the minima 100: they become 0; the maxima stay.
    CHECK(box(a) == std::array<int, 4>{0, 0, 900, 900});

    const Glyph b = layout(path, "b").at(0);
    CHECK(samePoints(pointsOf(b.contours.at(0), 1000),
                     {{30, 5, true}, {430, 5, true}, {430, 405, true}, {30, 405, true}}));
    CHECK(box(b) == std::array<int, 4>{-300, -300, 0, 0});

    const Glyph c = layout(path, "c").at(0);
    CHECK(c.contours.at(0).x.at(0) == Approx(-0.68).margin(1e-12));
    CHECK(box(c) == std::array<int, 4>{0, 0, 10, 10});
    // The first glyph is shifted by the header's xMin, whatever the points say.
    CHECK(layout(path, "b").at(0).offset.x() == Approx(0.3).margin(1e-12));
}

TEST_CASE("composite glyphs: scales, the 2x2 order, skipped components and USE_MY_METRICS", "[truetype]") {
    TempDir dir;
    FontSpec spec = basicSpec();
    spec.glyphs.push_back(compositeGlyph(
        {0, 0, 0, 0},
        {// Half size, moved 100 right; its metrics are the glyph's (USE_MY_METRICS); more follow.
         {0x0001 | 0x0002 | 0x0008 | 0x0200 | 0x0020, 1, 100, 0, {0x2000}},
         // Placed by matching points: POV-Ray leaves it out, its USE_MY_METRICS too.
         {0x0001 | 0x0008 | 0x0200 | 0x0020, 2, 0, 0, {0x4000}},
         // 2x2 read as xscale, scale01, scale10, yscale: x' = 0x + 1y, y' = 0.5x + 0y + 1; the last.
         {0x0001 | 0x0002 | 0x0080, 1, 0, 1000, {0, 0x4000, 0x2000, 0}}}));
    spec.metrics.push_back({900, 40});
    spec.map['C'] = 3;
    const std::string path = dir.write("scaled.ttf", buildFont(spec));
    const std::vector<Glyph> glyphs = layout(path, "CV");
    REQUIRE(glyphs.size() == 2);
    const Glyph& c = glyphs[0];
    REQUIRE(c.contours.size() == 2);
    CHECK(samePoints(pointsOf(c.contours[0], 1000),
                     {{125, 0, true}, {375, 0, true}, {375, 50, true}, {125, 50, true}}));
    CHECK(samePoints(pointsOf(c.contours[1], 1000),
                     {{0, 1025, true}, {0, 1275, true}, {100, 1275, true}, {100, 1025, true}}));
    // Glyph 1's metrics (600, 30) place the V, not glyph 3's own (900, 40).
    const std::vector<Vec3> expected =
        expectedOffsets({{600, 30, c.xMin, 0}, {700, 20, 20, 0}}, 1000, Vec3::Zero());
    checkOffsets(glyphs, expected);
}

TEST_CASE("composite glyphs that nest without end or name missing glyphs are refused", "[truetype]") {
    TempDir dir;
    FontSpec spec = basicSpec();
    spec.glyphs.push_back(compositeGlyph({0, 0, 10, 10}, {{0x0002, 3, 1, 1, {}}})); // itself
    spec.glyphs.push_back(compositeGlyph({0, 0, 10, 10}, {{0x0002, 77, 1, 1, {}}})); // no glyph 77
    spec.metrics.insert(spec.metrics.end(), {{800, 0}, {800, 0}});
    spec.map['s'] = 3;
    spec.map['m'] = 4;
    spec.map['z'] = 99; // a character map naming a glyph the font does not have
    const std::string path = dir.write("loops.ttf", buildFont(spec));
    CHECK_THROWS_WITH(layout(path, "s"), Catch::Contains("deep") && Catch::Contains(path));
    CHECK_THROWS_WITH(layout(path, "m"), Catch::Contains("77"));
    CHECK_THROWS_WITH(layout(path, "z"), Catch::Contains("99"));
    CHECK(layout(path, "AV").size() == 2);
}

TEST_CASE("an empty glyph reads the next glyph's outline; a space reads none; the cache shares",
          "[truetype]") {
    TempDir dir;
    FontSpec spec = basicSpec();
    Bytes zero; // no contours, a box of its own
    zero.u16(0);
    for (const int v : {10, 20, 30, 40}) zero.u16(v);
    spec.glyphs.push_back({});                     // 3: empty (its loca offset is the next one's)
    spec.glyphs.push_back(simpleGlyph(kTriangle)); // 4
    spec.glyphs.push_back(zero.b);                 // 5
    spec.metrics.insert(spec.metrics.end(), {{300, 5}, {400, 0}, {450, 0}});
    spec.map['e'] = 3;
    spec.map[' '] = 4;
    spec.map['x'] = 4;
    spec.map['0'] = 5;
    const std::string path = dir.write("empty.ttf", buildFont(spec));

    // ExtractGlyphOutline reads at glyph 3's offset, where glyph 4 is; glyph 3's metrics place it.
    const std::vector<Glyph> e = layout(path, "eA");
    REQUIRE(e.size() == 2);
    CHECK(e[0].contours.size() == 1);
    CHECK(samePoints(pointsOf(e[0].contours[0], 1000), kTriangle[0]));
    checkOffsets(e, expectedOffsets({{300, 5, 0, 0}, {600, 30, 50, 0}}, 1000, Vec3::Zero()));

    // A space and an x on the same glyph share whichever was built first.
    const std::vector<Glyph> spaceFirst = layout(path, " x");
    CHECK(spaceFirst.at(0).contours.empty());
    CHECK(spaceFirst.at(1).contours.empty());
    const std::vector<Glyph> xFirst = layout(path, "x ");
    CHECK(xFirst.at(0).contours.size() == 1);
    CHECK(xFirst.at(1).contours.size() == 1);

    const Glyph z = layout(path, "0").at(0);
    CHECK(z.contours.empty());
    CHECK(std::array<int, 4>{z.xMin, z.yMin, z.xMax, z.yMax} == std::array<int, 4>{10, 20, 30, 40});

    // A character outside the map is glyph 0, the triangle.
    const Glyph q = layout(path, "q").at(0);
    REQUIRE(q.contours.size() == 1);
    CHECK(samePoints(pointsOf(q.contours[0], 1000), kTriangle[0]));
}

TEST_CASE("kerning follows POV-Ray: the first subtable's coverage, sums, clamps and cross-stream",
          "[truetype]") {
    TempDir dir;
    auto kerningOf = [&](const std::vector<KernSub>& subs, const std::string& text) {
        FontSpec spec = basicSpec();
        spec.kern = kernTable(subs);
        return layout(dir.write("kern.ttf", buildFont(spec)), text);
    };
    auto xKern = [&](const std::vector<KernSub>& subs) {
        // The V's offset less its unkerned place, in font units.
        const std::vector<Glyph> g = kerningOf(subs, "AV");
        return std::lround((g.at(1).offset.x() - (600 - 30) / 1000.0) * 1000.0);
    };
    CHECK(xKern({{0x0001, {{1, 2, -80}}}}) == -80);
    // The second subtable claims no horizontal coverage, but POV-Ray reads the first's.
    CHECK(xKern({{0x0001, {{5, 6, -10}}}, {0x0000, {{1, 2, -80}}}}) == -80);
    CHECK(xKern({{0x0000, {{5, 6, -10}}}, {0x0001, {{1, 2, -80}}}}) == 0);
    // Values add up over subtables; with the first's override bit the last one found wins.
    CHECK(xKern({{0x0001, {{1, 2, -30}}}, {0x0001, {{1, 2, -20}}}}) == -50);
    CHECK(xKern({{0x0009, {{1, 2, -30}}}, {0x0001, {{1, 2, -20}}}}) == -20);
    // No kerning below -unitsPerEm, or below a KERN_MINIMUM value (when the first subtable says
    // so: a later subtable's own minimum bit is never read, and its value just adds).
    CHECK(xKern({{0x0001, {{1, 2, -3000}}}}) == -1000);
    CHECK(xKern({{0x0003, {{1, 2, 50}}}}) == 50);
    CHECK(xKern({{0x0001, {{1, 2, -300}}}, {0x0003, {{1, 2, -120}}}}) == -420);
    // The search of a subtable stops at the first pair whose left glyph is larger.
    CHECK(xKern({{0x0001, {{5, 9, -10}, {1, 2, -80}}}}) == 0);
    CHECK(xKern({{0x0001, {{0, 9, -10}, {1, 2, -80}}}}) == -80);
    // The pair's right glyph must be the second glyph, its left the first.
    CHECK(xKern({{0x0001, {{2, 1, -80}}}}) == 0);

    // Cross-stream kerning moves that glyph alone in y; the next one is back on the line.
    const std::vector<Glyph> cross = kerningOf({{0x0005, {{1, 2, 40}}}}, "AVA");
    REQUIRE(cross.size() == 3);
    CHECK(cross[1].offset.y() == Approx(0.04).margin(1e-12));
    CHECK(cross[2].offset.y() == 0.0);
    checkOffsets({cross[0], cross[2]},
                 {Vec3(-0.05, 0, 0), Vec3((600 - 30 + 700 + 30 - 50) / 1000.0, 0, 0)});
    // 0x8000 resets the cross-stream sum.
    CHECK(kerningOf({{0x0005, {{1, 2, 40}}}, {0x0005, {{1, 2, -32768}}}}, "AV").at(1).offset.y() == 0.0);
}

TEST_CASE("kerning matches the right glyph against the metrics glyph of a composite", "[truetype]") {
    TempDir dir;
    FontSpec spec = basicSpec();
    // Glyph 3: glyph 1 with USE_MY_METRICS, so its metrics glyph is 1.
    spec.glyphs.push_back(compositeGlyph({0, 0, 0, 0}, {{0x0002 | 0x0200, 1, 0, 0, {}}}));
    spec.metrics.push_back({900, 40});
    spec.map['C'] = 3;
    auto kernOf = [&](const std::array<int, 3>& pair, const std::string& text) {
        spec.kern = kernTable({{0x0001, {pair}}});
        const std::vector<Glyph> g = layout(dir.write("kern.ttf", buildFont(spec)), text);
        return g.at(1).offset.x();
    };
    // V then C: the pair (2, 1) counts, (2, 3) does not.
    const double vc = kernOf({2, 9, -10}, "VC");
    CHECK(kernOf({2, 1, -60}, "VC") == Approx(vc - 0.06).margin(1e-12));
    CHECK(kernOf({2, 3, -60}, "VC") == Approx(vc).margin(1e-12));
    // C then V: the left glyph is the character's glyph, 3, not its metrics glyph.
    const double cv = kernOf({3, 9, -10}, "CV");
    CHECK(kernOf({3, 2, -60}, "CV") == Approx(cv - 0.06).margin(1e-12));
    CHECK(kernOf({1, 2, -60}, "CV") == Approx(cv).margin(1e-12));
}

TEST_CASE("a TrueType collection is read at its first font", "[truetype]") {
    TempDir dir;
    const FontSpec spec = basicSpec();
    Bytes ttc;
    for (const char c : std::string("ttcf")) ttc.u8(c);
    ttc.u32(0x00010000);
    ttc.u32(1);
    ttc.u32(16);
    ttc.append(buildFont(spec, 16));
    const std::vector<Glyph> plain = layout(dir.write("plain.ttf", buildFont(spec)), "AVA");
    const std::vector<Glyph> collected = layout(dir.write("fonts.ttc", ttc.b), "AVA");
    REQUIRE(collected.size() == plain.size());
    for (std::size_t i = 0; i < plain.size(); ++i) {
        CHECK(sameContours(collected[i], plain[i]));
        CHECK(collected[i].offset == plain[i].offset);
    }
    CHECK(plain[0].unitsPerEm == 1000);
}

TEST_CASE("the character maps are searched by platform in the charset's order", "[truetype]") {
    TempDir dir;
    FontSpec spec = basicSpec();
    spec.microsoftMap = {{'B', 1}, {0x263A, 1}, {0xF041, 2}, {0xF141, 2}};
    spec.byDelta = {0xF041};
    const std::string path = dir.write("maps.ttf", buildFont(spec));
    auto glyphOf = [&](std::uint32_t code, int charset) {
        const Glyph g = layoutTrueTypeText(path, {code}, Vec3::Zero(), charset).at(0);
        for (const auto& [contours, index] : {std::pair{kTriangle, 0}, {kRectangle, 1}, {kSquare, 2}})
            if (g.contours.size() == 1 && samePoints(pointsOf(g.contours[0], 1000), contours[0]))
                return index;
        return -1;
    };
    // charset ascii: the Macintosh map answers, even where it has only glyph 0.
    CHECK(glyphOf('A', 0) == 1);
    CHECK(glyphOf('B', 0) == 0);
    CHECK(glyphOf(0x263A, 0) == 0);
    // charset utf8: the Microsoft map; a code under 0x100 it lacks is looked for 0xF000 up.
    CHECK(glyphOf('B', 1) == 1);
    CHECK(glyphOf(0x263A, 1) == 1);
    CHECK(glyphOf('A', 1) == 2);
    CHECK(glyphOf(0x141, 1) == 0);
    CHECK(glyphOf('V', 1) == 0);
}
