// libFuzzer target: the scanner alone (scene text -> token vector). Every input either fails
// with a located LexError or yields tokens whose positions and string indices are valid.
#include "SourceCache.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    pencil::sdl::Interner interner;
    pencil::sdl::SourceFile file;
    file.text.assign(reinterpret_cast<const char*>(data), size);
    try {
        pencil::sdl::tokenize(file, 0, interner);
    } catch (const pencil::sdl::LexError& e) {
        if (e.message.empty() || e.line == 0 || e.column == 0) __builtin_trap();
        return 0;
    }
    using pencil::sdl::TokenKind;
    if (file.tokens.empty() || file.tokens.back().kind != TokenKind::EndOfInput) __builtin_trap();
    for (const auto& t : file.tokens) {
        if (t.line == 0 || t.line > file.lineStarts.size() || t.column == 0) __builtin_trap();
        if (t.kind == TokenKind::EndOfInput) continue;
        // The caret line of a message is taken from here; the column lies on the token's line.
        if (t.column > file.lineText(t.line).size() + 1) __builtin_trap();
        if (t.kind == TokenKind::String && t.symbol >= file.strings.size()) __builtin_trap();
        if ((t.kind == TokenKind::Identifier || t.kind == TokenKind::Keyword || t.kind == TokenKind::Directive) &&
            interner.name(t.symbol).empty())
            __builtin_trap();
    }
    return 0;
}
