// The scanner: scene text -> token vector, once per file.
#include "SourceCache.h"
#include "Spelling.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pencil::sdl {

std::uint32_t Interner::intern(std::string_view s) {
    auto it = ids_.find(std::string(s));
    if (it != ids_.end()) return it->second;
    auto id = static_cast<std::uint32_t>(names_.size());
    names_.emplace_back(s);
    ids_.emplace(names_.back(), id);
    return id;
}

std::string_view SourceFile::lineText(std::uint32_t line) const {
    if (line == 0 || line > lineStarts.size()) return {};
    std::size_t begin = lineStarts[line - 1];
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    if (end > begin && text[end - 1] == '\r') --end;
    return std::string_view(text).substr(begin, end - begin);
}

const char* punctSpelling(Punct p) {
    static const char* spell[] = {"{", "}", "(", ")", "[", "]", "<", ">", "<=", ">=", "=", "!=", ",",
                                  ";", ".", "+", "-", "*", "/", "!", "?", ":", "&", "|", "#"};
    return spell[static_cast<int>(p)];
}

namespace {

class Scanner {
public:
    Scanner(SourceFile& file, std::uint32_t fileIndex, Interner& interner)
        : f_(file), text_(file.text), fileIndex_(fileIndex), interner_(interner) {}

    void run() {
        f_.lineStarts.push_back(0);
        // A UTF-8 byte-order mark is allowed at the very start.
        if (text_.size() >= 3 && static_cast<unsigned char>(text_[0]) == 0xEF &&
            static_cast<unsigned char>(text_[1]) == 0xBB && static_cast<unsigned char>(text_[2]) == 0xBF)
            pos_ = 3;
        for (;;) {
            skipSpaceAndComments();
            if (pos_ >= text_.size()) break;
            scanToken();
        }
        Token end;
        end.kind = TokenKind::EndOfInput;
        end.file = fileIndex_;
        end.line = line_;
        end.column = col_;
        f_.tokens.push_back(end);
    }

private:
    SourceFile& f_;
    const std::string& text_;
    std::uint32_t fileIndex_;
    Interner& interner_;
    std::size_t pos_ = 0;
    std::uint32_t line_ = 1, col_ = 1;

    [[noreturn]] void fail(std::uint32_t line, std::uint32_t col, std::string msg) {
        throw LexError{fileIndex_, line, col, std::move(msg)};
    }
    char peek(std::size_t ahead = 0) const {
        return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
    }
    void advance() {
        if (text_[pos_] == '\n') {
            ++line_;
            col_ = 1;
            f_.lineStarts.push_back(static_cast<std::uint32_t>(pos_ + 1));
        } else {
            ++col_;
        }
        ++pos_;
    }

    void skipSpaceAndComments() {
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            // Tab, CR, ^Z and NUL count as white space, as in POV-Ray.
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || c == '\0' || c == '\x1a') {
                advance();
            } else if (c == '/' && peek(1) == '/') {
                while (pos_ < text_.size() && text_[pos_] != '\n') advance();
            } else if (c == '/' && peek(1) == '*') {
                // Block comments nest, as in POV-Ray.
                std::uint32_t startLine = line_, startCol = col_;
                int depth = 0;
                do {
                    if (pos_ >= text_.size()) fail(startLine, startCol, "unterminated comment");
                    if (text_[pos_] == '/' && peek(1) == '*') {
                        ++depth;
                        advance();
                        advance();
                    } else if (text_[pos_] == '*' && peek(1) == '/') {
                        --depth;
                        advance();
                        advance();
                    } else {
                        advance();
                    }
                } while (depth > 0);
            } else {
                break;
            }
        }
    }

    Token make(TokenKind kind, std::uint32_t line, std::uint32_t col) {
        Token t;
        t.kind = kind;
        t.file = fileIndex_;
        t.line = line;
        t.column = col;
        return t;
    }

    static bool isIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
    static bool isIdentChar(char c) { return isIdentStart(c) || (c >= '0' && c <= '9'); }
    static bool isDigit(char c) { return c >= '0' && c <= '9'; }

    void scanToken() {
        std::uint32_t line = line_, col = col_;
        char c = text_[pos_];
        if (isIdentStart(c)) {
            std::size_t b = pos_;
            while (pos_ < text_.size() && isIdentChar(text_[pos_])) advance();
            std::string_view word(text_.data() + b, pos_ - b);
            Keyword k = lookupKeyword(word);
            Token t = make(k == kw_count ? TokenKind::Identifier : TokenKind::Keyword, line, col);
            t.keyword = k;
            t.symbol = interner_.intern(word);
            f_.tokens.push_back(t);
            return;
        }
        if (isDigit(c) || (c == '.' && isDigit(peek(1)))) {
            scanNumber(line, col);
            return;
        }
        if (c == '"') {
            scanString(line, col);
            return;
        }
        if (c == '#') {
            advance();
            // "# declare" is allowed: spaces between the hash and the word.
            while (peek() == ' ' || peek() == '\t') advance();
            if (!isIdentStart(peek())) {
                // POV-Ray ignores a '#' that no directive name follows.
                f_.strayHashes.push_back({line, col});
                return;
            }
            std::size_t b = pos_;
            while (pos_ < text_.size() && isIdentChar(text_[pos_])) advance();
            std::string_view word(text_.data() + b, pos_ - b);
            Token t = make(TokenKind::Directive, line, col);
            t.keyword = lookupKeyword(word);
            t.symbol = interner_.intern(word);
            if (t.keyword == kw_count) {
                // The directives are the first keywords, #declare to #default.
                SpellingGuess guess(word);
                for (int k = kw_declare; k <= kw_default; ++k) guess.consider(keywordName(static_cast<Keyword>(k)));
                std::string hint = guess.best().empty() ? "" : " (did you mean '#" + guess.best() + "'?)";
                fail(line, col, "unknown directive '#" + std::string(word) + "'" + hint);
            }
            f_.tokens.push_back(t);
            return;
        }
        Punct p;
        int len = 1;
        switch (c) {
        case '{': p = Punct::LBrace; break;
        case '}': p = Punct::RBrace; break;
        case '(': p = Punct::LParen; break;
        case ')': p = Punct::RParen; break;
        case '[': p = Punct::LBracket; break;
        case ']': p = Punct::RBracket; break;
        case '<':
            if (peek(1) == '=') p = Punct::LessEqual, len = 2;
            else p = Punct::Less;
            break;
        case '>':
            if (peek(1) == '=') p = Punct::GreaterEqual, len = 2;
            else p = Punct::Greater;
            break;
        case '=': p = Punct::Equal; break;
        case '!':
            if (peek(1) == '=') p = Punct::NotEqual, len = 2;
            else p = Punct::Bang;
            break;
        case ',': p = Punct::Comma; break;
        case ';': p = Punct::Semicolon; break;
        case '.': p = Punct::Dot; break;
        case '+': p = Punct::Plus; break;
        case '-': p = Punct::Minus; break;
        case '*': p = Punct::Star; break;
        case '/': p = Punct::Slash; break;
        case '?': p = Punct::Question; break;
        case ':': p = Punct::Colon; break;
        case '&': p = Punct::Amp; break;
        case '|': p = Punct::Bar; break;
        default: {
            unsigned char u = static_cast<unsigned char>(c);
            char buf[64];
            if (u >= 0x20 && u < 0x7f) std::snprintf(buf, sizeof buf, "unexpected character '%c'", c);
            else std::snprintf(buf, sizeof buf, "unexpected byte 0x%02X (binary or non-ASCII input?)", u);
            fail(line, col, buf);
        }
        }
        for (int i = 0; i < len; ++i) advance();
        Token t = make(TokenKind::Punct, line, col);
        t.punct = p;
        f_.tokens.push_back(t);
    }

    void scanNumber(std::uint32_t line, std::uint32_t col) {
        std::size_t b = pos_;
        while (isDigit(peek())) advance();
        // "1." is a number, but "1.x" is not ("." then member access is not valid on numbers anyway).
        if (peek() == '.' && !isIdentStart(peek(1))) {
            advance();
            while (isDigit(peek())) advance();
        }
        if (peek() == 'e' || peek() == 'E') {
            // POV-Ray accepts a dangling exponent ("1e", "1e+") as no exponent at all.
            char after = peek(1);
            bool signedExp = after == '+' || after == '-';
            if (isDigit(after) || signedExp || !isIdentChar(after)) {
                advance();
                if (signedExp) advance();
                while (isDigit(peek())) advance();
            }
        }
        if (peek() == '.' && isDigit(peek(1))) fail(line_, col_, "unexpected additional '.' in a number");
        std::string lit(text_.data() + b, pos_ - b);
        while (!lit.empty() && (lit.back() == 'e' || lit.back() == 'E' || lit.back() == '+' || lit.back() == '-'))
            lit.pop_back();
        errno = 0;
        double v = std::strtod(lit.c_str(), nullptr);
        if (errno == ERANGE && std::isinf(v)) fail(line, col, "number out of range: " + lit);
        if (errno == ERANGE) v = 0.0; // underflow to zero is harmless
        Token t = make(TokenKind::Number, line, col);
        t.number = v;
        f_.tokens.push_back(t);
    }

    void scanString(std::uint32_t line, std::uint32_t col) {
        advance(); // opening quote
        std::string s;
        for (;;) {
            if (pos_ >= text_.size() || peek() == '\n') fail(line, col, "unterminated string");
            char c = peek();
            // A NUL would end the string wherever it meets a C interface (a file name opened up
            // to it, a message cut short): refused, as a \u0000 is below.
            if (c == '\0') fail(line_, col_, "a NUL character in a string");
            if (c == '"') {
                advance();
                break;
            }
            if (c == '\\') {
                advance();
                if (pos_ >= text_.size()) fail(line, col, "unterminated string");
                char e = peek();
                switch (e) {
                case 'n': s += '\n'; break;
                case 't': s += '\t'; break;
                case 'r': s += '\r'; break;
                case 'a': s += '\a'; break;
                case 'b': s += '\b'; break;
                case 'f': s += '\f'; break;
                case 'v': s += '\v'; break;
                case '\\': s += '\\'; break;
                case '"': s += '"'; break;
                case '\'': s += '\''; break;
                case 'u': {
                    // \uXXXX: four hex digits, stored as UTF-8.
                    unsigned code = 0;
                    for (int i = 1; i <= 4; ++i) {
                        char h = peek(i);
                        int d = (h >= '0' && h <= '9') ? h - '0' : (h >= 'a' && h <= 'f') ? h - 'a' + 10
                                : (h >= 'A' && h <= 'F') ? h - 'A' + 10 : -1;
                        if (d < 0) fail(line_, col_, "\\u needs four hexadecimal digits");
                        code = code * 16 + static_cast<unsigned>(d);
                    }
                    if (code == 0) fail(line_, col_ - 1, "\\u0000 (a NUL character) in a string");
                    for (int i = 0; i < 4; ++i) advance();
                    if (code < 0x80) s += static_cast<char>(code);
                    else if (code < 0x800) s += static_cast<char>(0xC0 | (code >> 6)), s += static_cast<char>(0x80 | (code & 0x3F));
                    else s += static_cast<char>(0xE0 | (code >> 12)), s += static_cast<char>(0x80 | ((code >> 6) & 0x3F)),
                         s += static_cast<char>(0x80 | (code & 0x3F));
                    break;
                }
                default: fail(line_, col_ - 1, std::string("illegal escape sequence '\\") + e + "' in string");
                }
                advance();
                continue;
            }
            s += c;
            advance();
        }
        Token t = make(TokenKind::String, line, col);
        t.symbol = static_cast<std::uint32_t>(f_.strings.size());
        f_.strings.push_back(std::move(s));
        f_.tokens.push_back(t);
    }
};

} // namespace

void tokenize(SourceFile& file, std::uint32_t fileIndex, Interner& interner) {
    Scanner(file, fileIndex, interner).run();
}

std::uint32_t SourceCache::loadText(std::string text, const std::string& displayName, const std::string& path) {
    auto f = std::make_unique<SourceFile>();
    f->path = path;
    f->displayName = displayName;
    f->internedName = internFileName(displayName);
    f->text = std::move(text);
    auto index = static_cast<std::uint32_t>(files_.size());
    files_.push_back(std::move(f));
    byPath_[path] = index;
    tokenize(*files_.back(), index, interner_);
    return index;
}

std::uint32_t SourceCache::load(const std::string& path, const std::string& displayName) {
    auto it = byPath_.find(path);
    if (it != byPath_.end()) return it->second;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw LexError{~0u, 0, 0, path + ": error: is a folder, not a scene file"};
    // A device or pipe (/dev/zero) could be read for ever: only regular files are scenes.
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
        throw LexError{~0u, 0, 0, path + ": error: is not a regular file, not a scene file"};
    std::ifstream in(path, std::ios::binary);
    if (!in) throw LexError{~0u, 0, 0, path + ": error: cannot open the file (" + std::strerror(errno) + ")"};
    std::ostringstream ss;
    ss << in.rdbuf();
    return loadText(ss.str(), displayName, path);
}

} // namespace pencil::sdl
