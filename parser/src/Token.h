#pragma once
// One lexical token. Tokens are produced once per file and never re-lexed: loops and macro
// calls jump between positions of a file's token vector.
#include "Keywords.h"

#include <cstdint>

namespace pencil::sdl {

enum class TokenKind : std::uint8_t {
    EndOfInput, // end of a token range (file, function body)
    Number,
    String,     // text in SourceFile::strings[index]
    Identifier, // interned name in `symbol`
    Keyword,    // `keyword`; `symbol` holds the interned spelling
    Directive,  // '#' followed by a keyword; `keyword` says which
    Punct,      // `punct`
};

enum class Punct : std::uint8_t {
    LBrace, RBrace, LParen, RParen, LBracket, RBracket, Less, Greater, LessEqual, GreaterEqual,
    Equal, NotEqual, Comma, Semicolon, Dot, Plus, Minus, Star, Slash, Bang, Question, Colon, Amp,
    Bar, Hash
};

struct Token {
    TokenKind kind = TokenKind::EndOfInput;
    Keyword keyword = kw_count;
    Punct punct = Punct::Hash;
    std::uint32_t file = 0;   // index in the SourceCache
    std::uint32_t line = 0;   // 1-based
    std::uint32_t column = 0; // 1-based
    std::uint32_t symbol = 0; // identifier / keyword spelling (interned), or string index
    double number = 0.0;

    bool is(Punct p) const { return kind == TokenKind::Punct && punct == p; }
    bool is(Keyword k) const { return kind == TokenKind::Keyword && keyword == k; }
    bool isDirective(Keyword k) const { return kind == TokenKind::Directive && keyword == k; }
};

const char* punctSpelling(Punct p);

} // namespace pencil::sdl
