#include "SourceCache.h"

#include <catch2/catch.hpp>

using namespace pencil::sdl;

namespace {
std::vector<Token> lex(const std::string& text, Interner& interner, SourceFile& file) {
    file.text = text;
    file.displayName = "lex.pov";
    tokenize(file, 0, interner);
    return file.tokens;
}
} // namespace

TEST_CASE("numbers in every form POV-Ray accepts", "[lexer]") {
    Interner in;
    SourceFile f;
    auto t = lex("1 .5 5. 1e-3 1E+3 2e3 00012 1e", in, f);
    REQUIRE(t.size() == 9);
    std::vector<double> want{1, 0.5, 5, 1e-3, 1e3, 2e3, 12, 1};
    for (std::size_t i = 0; i < want.size(); ++i) {
        CHECK(t[i].kind == TokenKind::Number);
        CHECK(t[i].number == Approx(want[i]));
    }
    CHECK(t.back().kind == TokenKind::EndOfInput);
}

TEST_CASE("a period after an identifier is member access, not a number", "[lexer]") {
    Interner in;
    SourceFile f;
    auto t = lex("V.x <1,2,3>.z", in, f);
    CHECK(t[0].kind == TokenKind::Identifier);
    CHECK(t[1].is(Punct::Dot));
    CHECK(t[2].is(kw_x));
    CHECK(t[10].is(Punct::Dot));
    CHECK(t[11].is(kw_z));
}

TEST_CASE("block comments nest and line comments end at the newline", "[lexer]") {
    Interner in;
    SourceFile f;
    auto t = lex("a /* one /* two */ still comment */ b // gone\nc", in, f);
    REQUIRE(t.size() == 4);
    CHECK(in.name(t[0].symbol) == "a");
    CHECK(in.name(t[1].symbol) == "b");
    CHECK(in.name(t[2].symbol) == "c");
    CHECK(t[2].line == 2);
    CHECK(t[2].column == 1);
}

TEST_CASE("directives allow spaces after the hash", "[lexer]") {
    Interner in;
    SourceFile f;
    auto t = lex("#declare X = 1; #   debug \"hi\"", in, f);
    CHECK(t[0].isDirective(kw_declare));
    CHECK(t[5].isDirective(kw_debug));
    CHECK(t[6].kind == TokenKind::String);
    CHECK(f.strings[t[6].symbol] == "hi");
}

TEST_CASE("string escapes", "[lexer]") {
    Interner in;
    SourceFile f;
    auto t = lex(R"("a\nb\t\"q\"\\ \u0041")", in, f);
    REQUIRE(t[0].kind == TokenKind::String);
    CHECK(f.strings[t[0].symbol] == "a\nb\t\"q\"\\ A");
}

TEST_CASE("keywords, unsupported reserved words and identifiers are told apart", "[lexer]") {
    Interner in;
    SourceFile f;
    auto t = lex("sphere lathe Sphere my_id2", in, f);
    CHECK(t[0].is(kw_sphere));
    CHECK(t[1].kind == TokenKind::Keyword);
    CHECK(t[1].keyword == kw_unsupported);
    CHECK(in.name(t[1].symbol) == "lathe");
    CHECK(t[2].kind == TokenKind::Identifier); // keywords are case-sensitive
    CHECK(t[3].kind == TokenKind::Identifier);
}

TEST_CASE("two-character operators", "[lexer]") {
    Interner in;
    SourceFile f;
    auto t = lex("<= >= != < > = !", in, f);
    CHECK(t[0].is(Punct::LessEqual));
    CHECK(t[1].is(Punct::GreaterEqual));
    CHECK(t[2].is(Punct::NotEqual));
    CHECK(t[3].is(Punct::Less));
    CHECK(t[4].is(Punct::Greater));
    CHECK(t[5].is(Punct::Equal));
    CHECK(t[6].is(Punct::Bang));
}

TEST_CASE("lexical errors carry their location", "[lexer]") {
    Interner in;
    auto failure = [&](const std::string& text) {
        SourceFile f;
        try {
            lex(text, in, f);
        } catch (const LexError& e) {
            return e;
        }
        return LexError{0, 0, 0, ""};
    };
    auto e1 = failure("a\n  \"unterminated");
    CHECK(e1.line == 2);
    CHECK(e1.column == 3);
    CHECK(e1.message == "unterminated string");
    auto e2 = failure("/* open");
    CHECK(e2.line == 1);
    CHECK(e2.message == "unterminated comment");
    auto e3 = failure("x \x01");
    CHECK(e3.column == 3);
    CHECK(e3.message.find("0x01") != std::string::npos);
    auto e4 = failure("\"bad \\q\"");
    CHECK(e4.message.find("illegal escape") != std::string::npos);
    auto e5 = failure("1.5.3");
    CHECK(e5.message.find("additional '.'") != std::string::npos);
    auto e6 = failure("1e999");
    CHECK(e6.message.find("out of range") != std::string::npos);
}
