// text { ttf "font.ttf", "string", depth, <offset> }: the glyphs of the string in a TrueType
// font, laid out and extruded as POV-Ray 3.7's Parse_TrueType and TrueType::ProcessNewTTF do.
#include "Interpreter.h"
#include "TrueTypeFont.h"

namespace pencil::sdl {

namespace {

// The string's characters as POV-Ray's String_To_UCS2 gives them: with charset ascii (the
// default) bytes above 127 become spaces from version 3.5 on (their low byte before it); with
// utf8 (and sys, UTF-8 on Linux) decoded, a malformed sequence taken byte by byte.
std::vector<std::uint32_t> characterCodes(const std::string& s, int encoding, double version, bool& replaced) {
    std::vector<std::uint32_t> codes;
    replaced = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (encoding == 0 || c < 0x80) {
            if (c >= 0x80 && version >= 3.5) {
                codes.push_back(' ');
                replaced = true;
            } else {
                codes.push_back(c);
            }
            continue;
        }
        const int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
        std::uint32_t code = extra == 3 ? c & 0x07u : extra == 2 ? c & 0x0Fu : c & 0x1Fu;
        bool ok = extra > 0; // a lead byte, then its continuation bytes
        for (int k = 1; ok && k <= extra; ++k) {
            if (i + k >= s.size() || (static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) ok = false;
            else code = code << 6 | (static_cast<unsigned char>(s[i + k]) & 0x3Fu);
        }
        if (!ok) {
            codes.push_back(c);
            continue;
        }
        codes.push_back(code > 0xFFFF ? ' ' : code); // POV-Ray's characters are UCS-2
        i += static_cast<std::size_t>(extra);
    }
    return codes;
}

} // namespace

TextShape Interpreter::parseTextShape(const Token& kw, ObjectNode& node) {
    TextShape shape;
    Token source = next();
    if (source.is(kw_internal)) {
        // POV-Ray's built-in fonts are compiled into its binary; pencil has no copy of them.
        // Reported where the object is used, as other features are.
        parseFloat();
        accept(Punct::Comma);
        parseString();
        accept(Punct::Comma);
        shape.depth = parseFloat();
        accept(Punct::Comma);
        parseVector3();
        node.unsupported.push_back(Unsupported{"text with an internal font (internal N)", locationOf(source)});
        shape.glyphs = std::make_shared<const std::vector<Glyph>>();
        return shape;
    }
    if (!source.is(kw_ttf)) unexpected(source, "ttf or internal after 'text {'");
    Token fontAt = lookahead();
    const std::string given = parseString();
    if (given.find('\0') != std::string::npos) error(fontAt, "the font file name contains a NUL character");
    accept(Punct::Comma);
    Token stringAt = lookahead();
    shape.string = parseString();
    accept(Punct::Comma);
    shape.depth = parseFloat();
    accept(Punct::Comma);
    const Vec3 offset = parseVector3();
    shape.font = findFileToRead(fontAt, given, "the font file", {".ttf"});
    bool replaced = false;
    const std::vector<std::uint32_t> codes = characterCodes(shape.string, stringEncoding_, languageVersion(), replaced);
    if (replaced) warning(stringAt, "non-ASCII character replaced by a space (charset ascii), as POV-Ray does");
    try {
        shape.glyphs =
            std::make_shared<const std::vector<Glyph>>(layoutTrueTypeText(shape.font, codes, offset, stringEncoding_));
    } catch (const FontError& e) {
        error(fontAt, e.what());
    }
    (void)kw;
    return shape;
}

} // namespace pencil::sdl
