#pragma once
// TrueType fonts read for the text object exactly as POV-Ray 3.7 reads them
// (backend/shape/truetype.cpp): the same tables, fields, search orders and arithmetic, so
// that each glyph's outline, box and place in the text agree with POV-Ray's bit for bit.
#include "pencil/parser/Scene.h" // defines Glyph, GlyphContour (already there: read them)

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pencil {

// A font file that cannot be read as POV-Ray reads TrueType fonts; the message names the file and
// the problem.
struct FontError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// POV-Ray 3.7's text layout (TrueType::ProcessNewTTF with the glyphs of ProcessCharacter):
// one Glyph per character code of `codes`, with its contours, header box, unitsPerEm and offset.
// The codes are POV-Ray's UCS-2 characters (a code above 0xFFFF keeps its low 16 bits, as a
// UCS-2 string would); like POV-Ray's loop over its zero-terminated string, the layout stops
// at a code 0. The font's character map is searched in the order POV-Ray uses for its default
// charset (ascii): Macintosh tables first, then Microsoft, then Unicode.
std::vector<Glyph> layoutTrueTypeText(const std::string& fontPath, const std::vector<std::uint32_t>& codes,
                                      const Vec3& offset);

// The same with the charset of global_settings, which decides the order in which POV-Ray's
// OpenFontFile has the character maps searched: 0 ascii (as above), 1 utf8 and 2 sys (Unicode
// tables first, then Microsoft, then Macintosh).
std::vector<Glyph> layoutTrueTypeText(const std::string& fontPath, const std::vector<std::uint32_t>& codes,
                                      const Vec3& offset, int stringEncoding);

} // namespace pencil
