// String expressions: literals, identifiers and the string functions.
#include "ExpressionParser.h"

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace pencil::sdl {

namespace {

// str(V, L, P): L is the minimum width (negative: pad with zeros), P the number of decimals
// (negative: POV-Ray's default of 6).
std::string formatFloat(double v, int width, int precision) {
    if (precision < 0) precision = 6;
    precision = std::min(precision, 60);
    width = std::clamp(width, -200, 200);
    char buf[1024];
    int n;
    if (width < 0) n = std::snprintf(buf, sizeof buf, "%0*.*f", -width, precision, v);
    else n = std::snprintf(buf, sizeof buf, "%*.*f", width, precision, v);
    // POV-Ray switches to %g when %f would not fit its 255-character buffer.
    if (n >= 255) {
        if (width < 0) std::snprintf(buf, sizeof buf, "%0*.*g", -width, precision, v);
        else std::snprintf(buf, sizeof buf, "%*.*g", width, precision, v);
    }
    return buf;
}

} // namespace

bool Interpreter::isStringStart(const Token& t) {
    if (t.kind == TokenKind::String) return true;
    if (t.kind == TokenKind::Keyword) {
        switch (t.keyword) {
        case kw_concat:
        case kw_str:
        case kw_vstr:
        case kw_substr:
        case kw_chr:
        case kw_strupr:
        case kw_strlwr: return true;
        default: return false;
        }
    }
    if (t.kind == TokenKind::Identifier) {
        auto sym = lookup(t.symbol);
        if (!sym) return false;
        if (std::holds_alternative<std::string>(sym->value)) return true;
        if (auto* a = std::get_if<std::shared_ptr<ArrayValue>>(&sym->value)) {
            for (const auto& e : (*a)->elements)
                if (!std::holds_alternative<std::monostate>(e)) return std::holds_alternative<std::string>(e);
        }
    }
    return false;
}

std::string Interpreter::parseString() {
    Token t = next();
    std::string s = parseStringAfter(t);
    if (s.size() > options_.maxStringLength)
        error(t, "string of " + std::to_string(s.size()) + " bytes is longer than the limit of " +
                     std::to_string(options_.maxStringLength) + " (raise it with --max-string-length)");
    return s;
}

std::string Interpreter::parseStringAfter(const Token& t) {
    auto open = [&] { expect(Punct::LParen, "after", t); };
    auto close = [&] { expect(Punct::RParen, "to close", t); };
    switch (t.kind) {
    case TokenKind::String: return sources_.file(t.file).strings[t.symbol];
    case TokenKind::Identifier: {
        unget(t);
        Value v = parseRValue(false);
        if (auto* s = std::get_if<std::string>(&v)) return *s;
        error(t, "expected a string, but '" + spelling(t) + "' is " + typeName(v));
    }
    case TokenKind::Keyword:
        switch (t.keyword) {
        case kw_concat: {
            open();
            std::string r = parseString();
            for (;;) {
                accept(Punct::Comma); // commas are optional
                if (lookahead().is(Punct::RParen)) break;
                r += parseString();
            }
            close();
            return r;
        }
        case kw_str: {
            open();
            double v = parseFloat();
            expect(Punct::Comma, "in str()");
            int w = static_cast<int>(std::clamp(parseInteger(), -1000000LL, 1000000LL));
            expect(Punct::Comma, "in str()");
            int p = static_cast<int>(std::clamp(parseInteger(), -1000000LL, 1000000LL));
            close();
            return formatFloat(v, w, p);
        }
        case kw_vstr: {
            open();
            int n = static_cast<int>(std::clamp(parseInteger(), -1000000LL, 1000000LL));
            expect(Punct::Comma, "in vstr()");
            Numeric v = parseNumeric();
            expect(Punct::Comma, "in vstr()");
            std::string sep = parseString();
            expect(Punct::Comma, "in vstr()");
            int w = static_cast<int>(std::clamp(parseInteger(), -1000000LL, 1000000LL));
            expect(Punct::Comma, "in vstr()");
            int p = static_cast<int>(std::clamp(parseInteger(), -1000000LL, 1000000LL));
            close();
            n = std::clamp(n, 2, 5);
            // The value is not broadcast here: missing components print as 0.
            std::string r;
            for (int i = 0; i < n; ++i) {
                if (i) r += sep;
                r += formatFloat(i < v.size ? v.v[i] : 0.0, w, p);
            }
            return r;
        }
        case kw_substr: {
            open();
            std::string s = parseString();
            expect(Punct::Comma, "in substr()");
            Token at = lookahead();
            long start = static_cast<long>(std::clamp(parseInteger(), -(1LL << 40), 1LL << 40));
            expect(Punct::Comma, "in substr()");
            long len = static_cast<long>(std::clamp(parseInteger(), -(1LL << 40), 1LL << 40));
            close();
            // 1-based start, as POV-Ray.
            if (start < 1 || len < 0 || start - 1 + len > static_cast<long>(s.size()))
                error(at, "substr(): range " + std::to_string(start) + ", length " + std::to_string(len) +
                              " lies outside the string of length " + std::to_string(s.size()));
            return s.substr(static_cast<std::size_t>(start - 1), static_cast<std::size_t>(len));
        }
        case kw_chr: {
            open();
            Token at = lookahead();
            long c = static_cast<long>(std::clamp(parseInteger(), -(1LL << 40), 1LL << 40));
            close();
            if (c < 0 || c > 65535) error(at, "chr() of " + std::to_string(c) + " is out of range (0..65535)");
            std::string r; // UTF-8
            if (c < 0x80) r += static_cast<char>(c);
            else if (c < 0x800) r += static_cast<char>(0xC0 | (c >> 6)), r += static_cast<char>(0x80 | (c & 0x3F));
            else
                r += static_cast<char>(0xE0 | (c >> 12)), r += static_cast<char>(0x80 | ((c >> 6) & 0x3F)),
                    r += static_cast<char>(0x80 | (c & 0x3F));
            return r;
        }
        case kw_strupr:
        case kw_strlwr: {
            open();
            std::string s = parseString();
            close();
            for (char& c : s) c = static_cast<char>(t.keyword == kw_strupr ? std::toupper(c) : std::tolower(c));
            return s;
        }
        case kw_unsupported: error(t, "unsupported feature '" + spelling(t) + "' in a string"); // datetime()
        default: break;
        }
        break;
    default: break;
    }
    unexpected(t, "a string");
}

} // namespace pencil::sdl
