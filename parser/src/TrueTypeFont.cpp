// TrueType fonts read as POV-Ray 3.7 reads them for its text object (truetype.cpp): the
// functions below follow ProcessFontFile, ProcessCharMap, ExtractGlyphOutline,
// ConvertOutlineToGlyph and ProcessNewTTF field by field, with the integer widths POV-Ray
// computes in (its SHORT and FWord sums wrap at 16 bits), so that outlines, boxes and offsets
// come out as POV-Ray's do. POV-Ray reads through a stream and stops with an error at the end of
// the file; every read here is checked against the file's size and stops with a FontError in the
// same places. Where POV-Ray would index past one of its arrays (a glyph index beyond the glyph
// count, contour end points out of order, components that refer back to their glyph) its
// behaviour is undefined, and this reader stops with a FontError too.
#include "TrueTypeFont.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unordered_map>
#include <utility>

namespace pencil {

namespace {

// Point flags of a simple glyph (ExtractGlyphOutline).
constexpr std::uint8_t kOnCurve = 0x01;
constexpr std::uint8_t kXShort = 0x02;
constexpr std::uint8_t kYShort = 0x04;
constexpr std::uint8_t kRepeatFlag = 0x08;
constexpr std::uint8_t kXSameOrPositive = 0x10;
constexpr std::uint8_t kYSameOrPositive = 0x20;

// Component flags of a composite glyph.
constexpr std::uint16_t kArgsAreWords = 0x0001;
constexpr std::uint16_t kArgsAreXYValues = 0x0002;
constexpr std::uint16_t kHaveScale = 0x0008;
constexpr std::uint16_t kMoreComponents = 0x0020;
constexpr std::uint16_t kHaveXAndYScale = 0x0040;
constexpr std::uint16_t kHaveTwoByTwo = 0x0080;
constexpr std::uint16_t kUseMyMetrics = 0x0200;

// Coverage bits of a kerning subtable.
constexpr std::uint16_t kKernHorizontal = 0x01;
constexpr std::uint16_t kKernMinimum = 0x02;
constexpr std::uint16_t kKernCrossStream = 0x04;
constexpr std::uint16_t kKernOverride = 0x08;

// ProcessFontFile looks at the first 40 entries of the table directory only.
constexpr unsigned kMaxDirectoryEntries = 40;
// Limits that keep a corrupt file from exhausting memory or time. POV-Ray keeps a glyph's point
// count in a USHORT and its contour count in a SHORT, so no glyph it reads correctly has more.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(256) << 20;
constexpr std::size_t kMaxGlyphPoints = 0xFFFF;
constexpr std::size_t kMaxGlyphContours = 0x7FFF;
constexpr int kMaxCompositeDepth = 16;
constexpr int kMaxGlyphRecords = 1 << 16; // glyph records read for one character

constexpr std::uint32_t tag(const char (&s)[5]) {
    return std::uint32_t(std::uint8_t(s[0])) << 24 | std::uint32_t(std::uint8_t(s[1])) << 16 |
           std::uint32_t(std::uint8_t(s[2])) << 8 | std::uint32_t(std::uint8_t(s[3]));
}

// The whole file in memory, read big-endian with every access checked against its size.
class FontFile {
public:
    FontFile(std::string path, std::vector<unsigned char> bytes)
        : path_(std::move(path)), bytes_(std::move(bytes)) {}

    [[noreturn]] void fail(const std::string& problem) const {
        throw FontError("TrueType font file '" + path_ + "': " + problem);
    }
    std::uint64_t size() const { return bytes_.size(); }
    void need(std::uint64_t pos, std::uint64_t count, const char* what) const {
        if (pos > bytes_.size() || count > bytes_.size() - pos)
            fail(std::string("the file ends before ") + what + " (" + std::to_string(count) +
                 " bytes at offset " + std::to_string(pos) + " of " + std::to_string(bytes_.size()) +
                 "): truncated or corrupt");
    }
    std::uint8_t u8(std::uint64_t pos, const char* what) const {
        need(pos, 1, what);
        return bytes_[pos];
    }
    std::uint16_t u16(std::uint64_t pos, const char* what) const {
        need(pos, 2, what);
        return std::uint16_t(bytes_[pos] << 8 | bytes_[pos + 1]);
    }
    std::int16_t s16(std::uint64_t pos, const char* what) const { return std::int16_t(u16(pos, what)); }
    std::uint32_t u32(std::uint64_t pos, const char* what) const {
        need(pos, 4, what);
        return std::uint32_t(bytes_[pos]) << 24 | std::uint32_t(bytes_[pos + 1]) << 16 |
               std::uint32_t(bytes_[pos + 2]) << 8 | std::uint32_t(bytes_[pos + 3]);
    }

private:
    std::string path_;
    std::vector<unsigned char> bytes_;
};

std::vector<unsigned char> readWholeFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw FontError("cannot open font file '" + path + "': a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FontError("cannot open font file '" + path + "'");
    std::vector<unsigned char> bytes;
    std::vector<char> chunk(1 << 16);
    while (in) {
        in.read(chunk.data(), std::streamsize(chunk.size()));
        const std::streamsize got = in.gcount();
        if (got <= 0) break;
        if (bytes.size() + std::uint64_t(got) > kMaxFileBytes)
            throw FontError("TrueType font file '" + path + "': larger than " +
                            std::to_string(kMaxFileBytes >> 20) + " MiB, too large for a font");
        bytes.insert(bytes.end(), chunk.begin(), chunk.begin() + got);
    }
    if (in.bad()) throw FontError("cannot read font file '" + path + "'");
    return bytes;
}

struct HorMetric {
    std::uint16_t advanceWidth = 0;
    std::int16_t lsb = 0;
};
struct KernPair {
    std::uint16_t left = 0, right = 0;
    std::int16_t value = 0;
};
struct KernSubtable {
    std::uint16_t coverage = 0;
    std::vector<KernPair> pairs; // empty for the formats POV-Ray skips
};
// The segment arrays of a format 4 character map, read on the first look-up as
// ProcessFormat4Glyph caches them.
struct Format4Segments {
    bool read = false;
    std::vector<std::uint16_t> endCount, startCount, idDelta, idRangeOffset;
    std::uint64_t idRangeOffsetAt = 0; // POV-Ray's glyphIDoffset
};

// POV-Ray's FontFileInfo: what ProcessFontFile keeps of the font.
struct Font {
    explicit Font(FontFile f) : file(std::move(f)) {}
    FontFile file;
    std::array<std::uint16_t, 4> platformOrder{};
    std::uint32_t cmapOffset = 0, glyfOffset = 0;
    std::uint16_t numGlyphs = 0, unitsPerEm = 0;
    std::int16_t indexToLocFormat = 0;
    std::vector<std::uint32_t> loca;
    std::vector<HorMetric> hmtx;
    std::vector<KernSubtable> kern;
    Format4Segments segments;
};

// The kerning table as ProcessKernTable reads it: the 16-bit version and subtable count, then
// the subtables one after another; format 0 pairs are read, and any other format is skipped by
// the subtable's length less the six bytes of its header (a length under six steps back).
void readKernTable(Font& font, std::uint64_t at) {
    const FontFile& f = font.file;
    const std::uint16_t count = f.u16(at + 2, "the kern table's subtable count");
    std::uint64_t pos = at + 4;
    font.kern.resize(count);
    for (KernSubtable& table : font.kern) {
        const std::uint64_t start = pos;
        f.u16(pos, "a kern subtable's version");
        const std::uint16_t length = f.u16(pos + 2, "a kern subtable's length");
        table.coverage = f.u16(pos + 4, "a kern subtable's coverage");
        pos += 6;
        if (table.coverage >> 8 != 0) {
            pos = start + length;
            continue;
        }
        const std::uint16_t nPairs = f.u16(pos, "a kern subtable's pair count");
        f.need(pos + 2, 6, "a kern subtable's search fields");
        pos += 8;
        f.need(pos, std::uint64_t(nPairs) * 6, "the kerning pairs");
        table.pairs.resize(nPairs);
        for (KernPair& pair : table.pairs) {
            pair.left = f.u16(pos, "a kerning pair");
            pair.right = f.u16(pos + 2, "a kerning pair");
            pair.value = f.s16(pos + 4, "a kerning pair");
            pos += 6;
        }
    }
}

// OpenFontFile and ProcessFontFile: the character map search order, the table directory (of
// the first font of a 'ttcf' collection), then head, maxp, loca, hhea, hmtx and kern in that order.
Font loadFont(const std::string& path, int stringEncoding) {
    Font font(FontFile(path, readWholeFile(path)));
    const FontFile& f = font.file;
    if (f.size() == 0) f.fail("the file is empty");

    // Only the platform of a character map counts in ProcessCharMap's search, not its encoding.
    if (stringEncoding == 0) font.platformOrder = {1, 3, 0, 3};
    else font.platformOrder = {0, 3, 1, 3};

    std::uint64_t directory = 0;
    if (f.u32(0, "the file's first tag") == tag("ttcf"))
        directory = f.u32(12, "the offset of the collection's first font");
    f.need(directory, 12, "the font's offset table");
    const std::uint32_t version = f.u32(directory, "the font's version");
    const std::uint16_t numTables = f.u16(directory + 4, "the font's table count");
    std::uint32_t head = 0, loca = 0, maxp = 0, kern = 0, hhea = 0, hmtx = 0;
    for (unsigned i = 0; i < numTables && i < kMaxDirectoryEntries; ++i) {
        const std::uint64_t entry = directory + 12 + std::uint64_t(i) * 16;
        f.need(entry, 16, "a table directory entry");
        const std::uint32_t name = f.u32(entry, "a table tag");
        const std::uint32_t offset = f.u32(entry + 8, "a table offset");
        if (name == tag("cmap")) font.cmapOffset = offset;
        else if (name == tag("glyf")) font.glyfOffset = offset;
        else if (name == tag("head")) head = offset;
        else if (name == tag("loca")) loca = offset;
        else if (name == tag("maxp")) maxp = offset;
        else if (name == tag("kern")) kern = offset;
        else if (name == tag("hhea")) hhea = offset;
        else if (name == tag("hmtx")) hmtx = offset;
    }
    // ProcessFontFile takes a table at offset 0 for a missing one.
    std::vector<std::string> missing;
    const std::pair<const char*, std::uint32_t> mandatory[] = {
        {"cmap", font.cmapOffset}, {"glyf", font.glyfOffset}, {"head", head}, {"hhea", hhea},
        {"hmtx", hmtx},            {"loca", loca},            {"maxp", maxp}};
    for (const auto& [name, offset] : mandatory)
        if (offset == 0) missing.push_back(name);
    if (!missing.empty()) {
        std::string list = missing.front();
        for (std::size_t i = 1; i < missing.size(); ++i)
            list += (i + 1 == missing.size() ? " and " : ", ") + missing[i];
        std::string why = "not a TrueType font POV-Ray can read: it lacks the " + list +
                          (missing.size() == 1 ? " table" : " tables");
        why += " (POV-Ray needs cmap, glyf, head, hhea, hmtx, loca and maxp";
        if (numTables > kMaxDirectoryEntries)
            why += "; it reads only the first 40 of the " + std::to_string(numTables) + " directory entries";
        if (version == tag("OTTO")) why += "; this is an OpenType font with CFF outlines";
        f.fail(why + ")");
    }

    // ProcessHeadTable reads the whole header through glyphDataFormat and checks its magic number.
    f.need(head, 54, "the head table");
    const std::uint32_t magic = f.u32(head + 12, "the head table's magic number");
    if (magic != 0x5F0F3CF5) f.fail("the head table's magic number is not 0x5F0F3CF5: not a TrueType font");
    font.unitsPerEm = f.u16(head + 18, "unitsPerEm");
    font.indexToLocFormat = f.s16(head + 50, "indexToLocFormat");
    // POV-Ray divides by unitsPerEm; it means to refuse bad values but does not (its message is
    // commented out), so only the one that cannot give numbers at all is refused here.
    if (font.unitsPerEm == 0) f.fail("the head table's unitsPerEm is 0");

    font.numGlyphs = f.u16(std::uint64_t(maxp) + 4, "the maxp table's glyph count");

    // ProcessLocaTable: numGlyphs offsets (not numGlyphs + 1), short ones doubled; any format
    // other than 0 is read as long offsets.
    const bool shortLoca = font.indexToLocFormat == 0;
    f.need(loca, std::uint64_t(font.numGlyphs) * (shortLoca ? 2 : 4), "the loca table");
    font.loca.resize(font.numGlyphs);
    for (std::uint32_t i = 0; i < font.numGlyphs; ++i)
        font.loca[i] = shortLoca ? std::uint32_t(f.u16(loca + std::uint64_t(i) * 2, "loca")) << 1
                                 : f.u32(loca + std::uint64_t(i) * 4, "loca");

    const std::uint16_t numberOfHMetrics =
        f.u16(std::uint64_t(hhea) + 34, "the hhea table's numberOfHMetrics");

    // ProcessHmtxTable: numberOfHMetrics pairs, then a left side bearing for each remaining glyph
    // with the last advance width (0 when there are no pairs).
    const std::uint64_t lsbOnly = font.numGlyphs > numberOfHMetrics ? font.numGlyphs - numberOfHMetrics : 0;
    f.need(hmtx, std::uint64_t(numberOfHMetrics) * 4 + lsbOnly * 2, "the hmtx table");
    font.hmtx.resize(font.numGlyphs);
    std::uint16_t lastAdvance = 0;
    std::uint64_t pos = hmtx;
    for (std::uint32_t i = 0; i < numberOfHMetrics; ++i, pos += 4) {
        lastAdvance = f.u16(pos, "hmtx");
        if (i < font.numGlyphs) font.hmtx[i] = {lastAdvance, f.s16(pos + 2, "hmtx")};
    }
    for (std::uint32_t i = numberOfHMetrics; i < font.numGlyphs; ++i, pos += 2)
        font.hmtx[i] = {lastAdvance, f.s16(pos, "hmtx")};

    if (kern != 0) readKernTable(font, kern);
    return font;
}

// ProcessFormat4Glyph: the first segment whose end is at or above the code decides; a code
// under 0x100 not found is looked for again at 0xF000 above (Microsoft's symbol area). The
// index is computed in unsigned int and only cut to 16 bits on return, after the zero test.
std::uint16_t format4GlyphIndex(Font& font, std::uint64_t table, std::uint32_t code) {
    const FontFile& f = font.file;
    Format4Segments& s = font.segments;
    if (!s.read) {
        const std::uint32_t segCount = f.u16(table + 6, "a format 4 character map") >> 1;
        const std::uint64_t ends = table + 14;
        f.need(ends, std::uint64_t(segCount) * 8 + 2, "a format 4 character map's segments");
        auto readArray = [&](std::vector<std::uint16_t>& a, std::uint64_t at) {
            a.resize(segCount);
            for (std::uint32_t i = 0; i < segCount; ++i)
                a[i] = f.u16(at + std::uint64_t(i) * 2, "a format 4 segment");
        };
        readArray(s.endCount, ends);
        readArray(s.startCount, ends + 2 + std::uint64_t(segCount) * 2);
        readArray(s.idDelta, ends + 2 + std::uint64_t(segCount) * 4);
        s.idRangeOffsetAt = ends + 2 + std::uint64_t(segCount) * 6;
        readArray(s.idRangeOffset, s.idRangeOffsetAt);
        s.read = true;
    }
    std::uint32_t glyph = 0;
    for (;;) {
        for (std::size_t i = 0; i < s.endCount.size(); ++i) {
            if (code > s.endCount[i]) continue;
            if (code >= s.startCount[i]) {
                if (s.idRangeOffset[i] == 0) {
                    glyph = code + s.idDelta[i];
                } else {
                    const std::uint64_t at = s.idRangeOffsetAt + 2 * i + s.idRangeOffset[i] +
                                             2 * std::uint64_t(code - s.startCount[i]);
                    glyph = f.u16(at, "a format 4 glyph index");
                    if (glyph != 0) glyph += s.idDelta[i];
                }
            }
            break;
        }
        if (glyph != 0 || code >= 0x100) break;
        code += 0xF000;
    }
    return std::uint16_t(glyph);
}

// ProcessCharMap: for each platform of the search order in turn, the character maps in the
// file's order; the first of that platform in format 0, 4 or 6 answers, even with glyph 0 (the
// missing glyph), which is also the answer when no map fits.
std::uint16_t glyphIndexOf(Font& font, std::uint32_t code) {
    const FontFile& f = font.file;
    const std::uint16_t count = f.u16(std::uint64_t(font.cmapOffset) + 2, "the cmap table's map count");
    for (const std::uint16_t platform : font.platformOrder) {
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::uint64_t entry = std::uint64_t(font.cmapOffset) + 4 + std::uint64_t(i) * 8;
            f.need(entry, 8, "a cmap encoding record");
            if (f.u16(entry, "a cmap platform") != platform) continue;
            // POV-Ray adds the two offsets in 32 bits.
            const std::uint64_t table = std::uint32_t(font.cmapOffset + f.u32(entry + 4, "a cmap offset"));
            f.need(table, 6, "a character map's header");
            switch (f.u16(table, "a character map's format")) {
            case 0: // ProcessFormat0Glyph: the byte at the code, wherever that lies in the file
                return f.u8(table + 6 + code, "a format 0 glyph index");
            case 4:
                return format4GlyphIndex(font, table, code);
            case 6: { // ProcessFormat6Glyph
                const std::uint32_t first = f.u16(table + 6, "a format 6 character map");
                const std::uint32_t entries = f.u16(table + 8, "a format 6 character map");
                if (code < first || code >= first + entries) return 0;
                return f.u16(table + 10 + 2 * std::uint64_t(code - first), "a format 6 glyph index");
            }
            default:
                break; // a format POV-Ray does not read: the next map
            }
        }
    }
    return 0;
}

// POV-Ray's GlyphOutline: the header, end points, raw flags and em-unit coordinates.
struct Outline {
    std::int16_t xMin = 0, yMin = 0, xMax = 0, yMax = 0;
    std::vector<std::uint16_t> endPoints;
    std::vector<std::uint8_t> flags;
    std::vector<double> x, y;
    std::uint16_t myMetrics = 0;
};

// A double assigned to a SHORT, as POV-Ray stores a composite glyph's em-unit coordinates in its
// font-unit header: truncated towards zero to a 32-bit integer and cut to 16 bits, as x86-64
// does (C++ leaves an out-of-range conversion undefined).
std::int16_t doubleToShort(double v) {
    if (!(v > -2147483649.0 && v < 2147483648.0)) return 0;
    return std::int16_t(std::int32_t(v));
}

// Contour end points must not decrease (ConvertOutlineToGlyph copies endPoints[i] - last + 1
// points from the last end), and a contour of no points, which copies the point after the
// previous contour, needs one there.
void checkEndPoints(const FontFile& f, const std::vector<std::uint16_t>& ends, std::size_t points,
                    std::uint32_t glyph) {
    std::size_t start = 0;
    for (const std::uint16_t end : ends) {
        if (std::size_t(end) + 1 < start || start >= points || end >= points)
            f.fail("glyph " + std::to_string(glyph) + " has contour end points out of order");
        start = std::size_t(end) + 1;
    }
}

struct OutlineReader {
    const Font& font;
    int recordsRead = 0;

    Outline read(std::uint32_t index, std::uint32_t c, int depth);
    void readSimple(Outline& g, std::uint64_t pos, int contours, std::uint32_t index);
    void readComposite(Outline& g, std::uint64_t pos, std::uint32_t index, std::uint32_t c, int depth);
};

// ExtractGlyphOutline. A space reads nothing: its header stays zero and it has no contours. The
// record is read at its loca offset whatever its length, so an empty glyph (its offset equal to
// the next one's) reads the next glyph's outline, as POV-Ray does.
Outline OutlineReader::read(std::uint32_t index, std::uint32_t c, int depth) {
    const FontFile& f = font.file;
    Outline g;
    g.myMetrics = std::uint16_t(index);
    if (c == ' ') return g;
    if (index >= font.numGlyphs)
        f.fail("glyph " + std::to_string(index) + " is beyond the font's " + std::to_string(font.numGlyphs) +
               " glyphs");
    if (++recordsRead > kMaxGlyphRecords)
        f.fail("a composite glyph uses more than " + std::to_string(kMaxGlyphRecords) + " glyph records");
    const std::uint64_t pos = std::uint32_t(font.glyfOffset + font.loca[index]); // 32-bit sum, as POV-Ray's
    f.need(pos, 10, "a glyph header");
    const std::int16_t contours = f.s16(pos, "a glyph header");
    g.xMin = f.s16(pos + 2, "a glyph header");
    g.yMin = f.s16(pos + 4, "a glyph header");
    g.xMax = f.s16(pos + 6, "a glyph header");
    g.yMax = f.s16(pos + 8, "a glyph header");
    if (contours > 0) readSimple(g, pos + 10, contours, index);
    else if (contours < 0) readComposite(g, pos + 10, index, c, depth);
    return g;
}

void OutlineReader::readSimple(Outline& g, std::uint64_t pos, int contours, std::uint32_t index) {
    const FontFile& f = font.file;
    f.need(pos, std::uint64_t(contours) * 2 + 2, "a glyph's contour end points");
    g.endPoints.resize(std::size_t(contours));
    for (int i = 0; i < contours; ++i)
        g.endPoints[std::size_t(i)] = f.u16(pos + 2 * std::uint64_t(i), "a contour end point");
    pos += 2 * std::uint64_t(contours);
    pos += 2 + std::uint64_t(f.u16(pos, "a glyph's instruction length")); // the instructions are skipped
    // POV-Ray's point count is a USHORT: a last end point of 0xFFFF would make it 0.
    const std::size_t n = std::size_t(g.endPoints.back()) + 1;
    if (n > kMaxGlyphPoints) f.fail("glyph " + std::to_string(index) + " has more than 65535 points");
    checkEndPoints(f, g.endPoints, n, index);

    // Flags with repeat counts; a count running past the last point is consumed but not stored.
    g.flags.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        g.flags[i] = f.u8(pos++, "a glyph's flags");
        if (g.flags[i] & kRepeatFlag) {
            for (unsigned repeat = f.u8(pos++, "a glyph's flag repeat count"); repeat > 0; --repeat, ++i)
                if (i + 1 < n) g.flags[i + 1] = g.flags[i];
        }
    }

    // Coordinates: deltas summed in an FWord (16 bits, wrapping); the header box grows to take in
    // every point; the points are kept in em units.
    const double unitsPerEm = font.unitsPerEm;
    auto readAxis = [&](std::vector<double>& out, std::uint8_t shortBit, std::uint8_t sameBit,
                        std::int16_t& lo, std::int16_t& hi) {
        out.resize(n);
        std::int16_t coord = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint8_t flag = g.flags[i];
            if (flag & shortBit) {
                const int delta = f.u8(pos++, "a glyph's coordinates");
                coord = std::int16_t(flag & sameBit ? coord + delta : coord - delta);
            } else if (!(flag & sameBit)) {
                coord = std::int16_t(coord + f.s16(pos, "a glyph's coordinates"));
                pos += 2;
            }
            if (coord > hi) hi = coord;
            if (coord < lo) lo = coord;
            out[i] = double(coord) / unitsPerEm;
        }
    };
    readAxis(g.x, kXShort, kXSameOrPositive, g.xMin, g.xMax);
    readAxis(g.y, kYShort, kYSameOrPositive, g.yMin, g.yMax);
}

// The components of a composite glyph: arguments as words or as two bytes (POV-Ray takes the
// bytes unsigned), a scale, an x and y scale or a 2x2 matrix (F2Dot14), then the component's
// outline placed by the arguments as an x, y offset. A component positioned by matching points
// (no ARGS_ARE_XY_VALUES) is left out, and so is one without contours. The header keeps the
// record's box in font units, and each placed point in em units below its minimum or above its
// maximum is stored into it (truncated to a SHORT).
void OutlineReader::readComposite(Outline& g, std::uint64_t pos, std::uint32_t index, std::uint32_t c,
                                  int depth) {
    const FontFile& f = font.file;
    if (depth >= kMaxCompositeDepth)
        f.fail("composite glyph " + std::to_string(index) + " nests components more than " +
               std::to_string(kMaxCompositeDepth) + " deep (a component refers back to its glyph?)");
    const double unitsPerEm = font.unitsPerEm;
    std::uint16_t flags = 0;
    do {
        flags = f.u16(pos, "a glyph component");
        const std::uint16_t component = f.u16(pos + 2, "a glyph component");
        pos += 4;
        int arg1 = 0, arg2 = 0;
        if (flags & kArgsAreWords) {
            arg1 = f.s16(pos, "a glyph component's arguments");
            arg2 = f.s16(pos + 2, "a glyph component's arguments");
            pos += 4;
        } else {
            const std::uint16_t both = f.u16(pos, "a glyph component's arguments");
            arg1 = both >> 8;
            arg2 = both & 0xFF;
            pos += 2;
        }
        auto f2dot14 = [&]() {
            const double v = double(f.s16(pos, "a glyph component's scale")) / 0x4000;
            pos += 2;
            return v;
        };
        double xscale = 1, yscale = 1, scale01 = 0, scale10 = 0;
        if (flags & kHaveScale) {
            xscale = yscale = f2dot14();
        } else if (flags & kHaveXAndYScale) {
            xscale = f2dot14();
            yscale = f2dot14();
        } else if (flags & kHaveTwoByTwo) {
            xscale = f2dot14();
            scale01 = f2dot14();
            scale10 = f2dot14();
            yscale = f2dot14();
        }
        if (!(flags & kArgsAreXYValues)) continue;
        const double xoff = double(arg1) / unitsPerEm;
        const double yoff = double(arg2) / unitsPerEm;
        if (flags & kUseMyMetrics) g.myMetrics = component;

        const Outline sub = read(component, c, depth + 1);
        if (sub.endPoints.empty()) continue;
        const std::size_t n = g.flags.size();
        if (n + sub.flags.size() > kMaxGlyphPoints)
            f.fail("composite glyph " + std::to_string(index) + " has more than 65535 points");
        if (g.endPoints.size() + sub.endPoints.size() > kMaxGlyphContours)
            f.fail("composite glyph " + std::to_string(index) + " has more than 32767 contours");
        for (const std::uint16_t end : sub.endPoints) g.endPoints.push_back(std::uint16_t(end + n));
        for (std::size_t i = 0; i < sub.flags.size(); ++i) {
            g.flags.push_back(sub.flags[i]);
            const double x = xscale * sub.x[i] + scale01 * sub.y[i] + xoff;
            const double y = scale10 * sub.x[i] + yscale * sub.y[i] + yoff;
            g.x.push_back(x);
            g.y.push_back(y);
            if (x < g.xMin) g.xMin = doubleToShort(x);
            if (x > g.xMax) g.xMax = doubleToShort(x);
            if (y < g.yMin) g.yMin = doubleToShort(y);
            if (y > g.yMax) g.yMax = doubleToShort(y);
        }
    } while (flags & kMoreComponents);
}

// ConvertOutlineToGlyph: each contour's points with the first repeated at the end.
Glyph convertOutline(const Font& font, const Outline& g, std::uint32_t index) {
    checkEndPoints(font.file, g.endPoints, g.flags.size(), index);
    Glyph out;
    out.xMin = g.xMin;
    out.yMin = g.yMin;
    out.xMax = g.xMax;
    out.yMax = g.yMax;
    out.unitsPerEm = font.unitsPerEm;
    out.contours.reserve(g.endPoints.size());
    std::size_t start = 0;
    for (const std::uint16_t end : g.endPoints) {
        GlyphContour contour;
        for (std::size_t i = start; i <= end; ++i) {
            contour.x.push_back(g.x[i]);
            contour.y.push_back(g.y[i]);
            contour.onCurve.push_back(g.flags[i] & kOnCurve);
        }
        contour.x.push_back(g.x[start]);
        contour.y.push_back(g.y[start]);
        contour.onCurve.push_back(g.flags[start] & kOnCurve);
        out.contours.push_back(std::move(contour));
        start = std::size_t(end) + 1;
    }
    return out;
}

// A glyph as ProcessCharacter caches it: built for the first character that needed its index.
struct CachedGlyph {
    std::uint16_t index = 0;
    std::uint16_t myMetrics = 0;
    Glyph glyph;
};

} // namespace

std::vector<Glyph> layoutTrueTypeText(const std::string& fontPath, const std::vector<std::uint32_t>& codes,
                                      const Vec3& offset) {
    return layoutTrueTypeText(fontPath, codes, offset, 0);
}

std::vector<Glyph> layoutTrueTypeText(const std::string& fontPath, const std::vector<std::uint32_t>& codes,
                                      const Vec3& offset, int stringEncoding) {
    Font font = loadFont(fontPath, stringEncoding);
    const FontFile& f = font.file;

    // ProcessCharacter's cache, looked up by character code first and then by glyph index. A
    // glyph found by its index keeps what it was built with: a space and another character on the
    // same glyph share the outline of whichever came first (none if it was the space).
    std::vector<CachedGlyph> cache;
    std::unordered_map<std::uint16_t, std::size_t> byCode, byIndex;
    auto glyphFor = [&](std::uint16_t c) -> const CachedGlyph& {
        if (const auto it = byCode.find(c); it != byCode.end()) return cache[it->second];
        const std::uint16_t index = glyphIndexOf(font, c); // 0 (the missing glyph) when not found
        if (const auto it = byIndex.find(index); it != byIndex.end()) return cache[it->second];
        OutlineReader reader{font};
        const Outline outline = reader.read(index, c, 0);
        cache.push_back({index, outline.myMetrics, convertOutline(font, outline, index)});
        byCode[c] = byIndex[index] = cache.size() - 1;
        return cache.back();
    };

    // ProcessNewTTF. The first glyph is shifted to start at x = 0 and the next one placed at its
    // advance less its left side bearing; every later glyph goes at the running offset plus its
    // lsb less its xMin plus the kerning, and the running offset moves on by its advance plus the
    // kerning. The offset vector is added to the running offset after each character. The
    // glyph's own translation has no z: POV-Ray sets only its x and y.
    std::vector<Glyph> glyphs;
    glyphs.reserve(codes.size());
    const double funitSize = 1.0 / double(font.unitsPerEm);
    Vec3 total = Vec3::Zero();
    std::uint16_t lastIndex = 0;
    for (const std::uint32_t code : codes) {
        if (code == 0) break; // the end of POV-Ray's string
        const CachedGlyph& cached = glyphFor(std::uint16_t(code));
        if (cached.myMetrics >= font.numGlyphs)
            f.fail("glyph " + std::to_string(cached.myMetrics) + " is beyond the font's " +
                   std::to_string(font.numGlyphs) + " glyphs");
        const HorMetric metric = font.hmtx[cached.myMetrics];
        Glyph glyph = cached.glyph;
        if (glyphs.empty()) {
            glyph.offset = Vec3(-glyph.xMin * funitSize, 0.0, 0.0);
            total = Vec3((metric.advanceWidth - metric.lsb) * funitSize, 0.0, 0.0);
        } else {
            // Kerning in FWords (16 bits). POV-Ray reads the coverage of the first subtable for
            // every subtable, matches the pair's right glyph against the metrics glyph, stops a
            // subtable's search at the first pair with a larger left glyph, and clamps the sums
            // below at -unitsPerEm (or at a KERN_MINIMUM pair's value).
            std::int16_t kernX = 0, kernY = 0;
            std::int16_t kernMinX = std::int16_t(-int(font.unitsPerEm)), kernMinY = kernMinX;
            for (const KernSubtable& table : font.kern) {
                const std::uint16_t coverage = font.kern.front().coverage;
                if (!(coverage & kKernHorizontal)) continue;
                for (const KernPair& pair : table.pairs) {
                    if (pair.left == lastIndex && pair.right == cached.myMetrics) {
                        const std::int16_t v = pair.value;
                        if (coverage & kKernMinimum) {
                            (coverage & kKernCrossStream ? kernMinY : kernMinX) = v;
                        } else if (coverage & kKernCrossStream) {
                            if (v == std::int16_t(0x8000)) kernY = 0;
                            else kernY = coverage & kKernOverride ? v : std::int16_t(kernY + v);
                        } else {
                            kernX = coverage & kKernOverride ? v : std::int16_t(kernX + v);
                        }
                        break;
                    }
                    if (pair.left > lastIndex) break;
                }
            }
            kernX = kernX > kernMinX ? kernX : kernMinX;
            kernY = kernY > kernMinY ? kernY : kernMinY;
            glyph.offset = Vec3(total.x() + double(metric.lsb - glyph.xMin + kernX) * funitSize,
                                total.y() + double(kernY) * funitSize, 0.0);
            total.x() += (metric.advanceWidth + kernX) * funitSize;
        }
        total += offset;
        lastIndex = cached.index;
        glyphs.push_back(std::move(glyph));
    }
    return glyphs;
}

} // namespace pencil
