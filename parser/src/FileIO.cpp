// User file I/O: #fopen, #read, #write, #fclose, as POV-Ray 3.7 runs them, under POV-Ray's file
// access policy as Debian configures it (povray.conf, "restricted").
#include "ExpressionParser.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pencil::sdl {

namespace fs = std::filesystem;

// An open user file: a data file being read (its tokens live in the SourceCache, so errors in
// it point into it) or a text file being written.
struct UserFile {
    std::string path; // as opened
    bool reading = false;
    std::uint32_t file = 0; // reading: the data file's index in the SourceCache
    std::size_t pos = 0;    // reading: the next token
    std::FILE* out = nullptr;
    ~UserFile() {
        if (out) std::fclose(out);
    }
};

namespace {

constexpr const char* kPovrayInclude = "/usr/share/povray-3.7/include";

fs::path resolved(const fs::path& p) {
    std::error_code ec;
    fs::path a = fs::absolute(p, ec);
    fs::path c = fs::weakly_canonical(a, ec);
    return ec ? a.lexically_normal() : c;
}

bool under(const fs::path& file, const fs::path& dir) {
    auto f = file.begin();
    for (auto d = dir.begin(); d != dir.end(); ++d, ++f) {
        if (d->empty()) continue; // a trailing separator
        if (f == file.end() || *f != *d) return false;
    }
    return true;
}

// POV-Ray's [Permitted Paths] of Debian's povray.conf: writes only to the working directory
// itself and below /tmp; reads also below the include folder, the example scenes, /etc/povray and
// $HOME. The folder of the scene and the -I folders may be read too (pencil searches them).
bool writePermitted(const fs::path& file) {
    return file.parent_path() == resolved(fs::current_path()) || under(file, resolved("/tmp"));
}

std::string formatG(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

} // namespace

bool Interpreter::readPermitted(const std::string& path) const {
    fs::path file = resolved(path);
    if (writePermitted(file)) return true;
    // Debian links POV-Ray's fonts into its include folder from /usr/share/fonts: a file named
    // in that folder (a system folder) is readable wherever its link leads.
    std::error_code ec;
    if (under(fs::absolute(path, ec).lexically_normal(), kPovrayInclude)) return true;
    std::vector<fs::path> dirs = {kPovrayInclude, "/usr/share/doc/povray/examples", "/etc/povray"};
    if (const char* home = std::getenv("HOME"); home && *home) dirs.emplace_back(home);
    for (const auto& d : options_.includeDirs) dirs.emplace_back(d);
    fs::path sceneDir = fs::path(sources_.file(frames_.front().file).path).parent_path();
    dirs.push_back(sceneDir.empty() ? fs::path(".") : sceneDir);
    for (const auto& d : dirs)
        if (under(file, resolved(d))) return true;
    return false;
}

std::shared_ptr<UserFile> Interpreter::userFile(const Token& ident, const char* directive) {
    if (ident.kind != TokenKind::Identifier) unexpected(ident, ("a file identifier after " + std::string(directive)).c_str());
    auto sym = lookup(ident.symbol);
    auto* f = sym ? std::get_if<std::shared_ptr<UserFile>>(&sym->value) : nullptr;
    if (!f)
        error(ident, "'" + spelling(ident) + "' is not an open file" +
                         (sym ? std::string(" (it is ") + typeName(sym->value) + ")" : std::string()) +
                         "; open it with #fopen");
    return *f;
}

void Interpreter::closeUserFile(const Token& ident) {
    scopes_.unbindInnermost(ident.symbol); // the file's own (global) binding: see userFile()
}

std::string Interpreter::findFileToRead(const Token& at, const std::string& given, const std::string& what,
                                        const std::vector<std::string>& extensions) {
    // POV-Ray's Locate_File: as given, then beside the current file, in each library path and
    // POV-Ray's include folder; at each place the name itself, then with each extension.
    std::vector<std::string> searched;
    std::string found;
    auto tryPath = [&](const fs::path& p, const std::string& shown) {
        std::error_code ec;
        if (found.empty() && fs::is_regular_file(p, ec)) found = p.lexically_normal().string();
        for (const auto& e : extensions)
            if (found.empty() && fs::is_regular_file(fs::path(p.string() + e), ec))
                found = fs::path(p.string() + e).lexically_normal().string();
        searched.push_back(shown);
    };
    if (fs::path(given).is_absolute()) {
        tryPath(given, "(absolute path)");
    } else {
        tryPath(given, ".");
        std::string here = fs::path(sources_.file(frames_.back().file).path).parent_path().string();
        if (!here.empty()) tryPath(fs::path(here) / given, here);
        for (const auto& dir : options_.includeDirs) tryPath(fs::path(dir) / given, dir);
        if (options_.standardIncludes) tryPath(fs::path(kPovrayInclude) / given, kPovrayInclude);
    }
    if (found.empty()) {
        std::string list;
        for (const auto& s : searched) list += (list.empty() ? "" : ", ") + s;
        error(at, "cannot find " + what + " \"" + given + "\" to read (searched: " + list + ")");
    }
    if (!readPermitted(found))
        error(at, "reading \"" + found + "\" is not permitted (POV-Ray's file access policy: the working "
                  "directory, /tmp, the include folders, the scene's folder and $HOME)");
    return found;
}

void Interpreter::directiveFopen(const Token& d) {
    Token name = rawNext();
    if (name.kind == TokenKind::Keyword)
        error(name, "cannot use the reserved word '" + spelling(name) + "' as a file identifier");
    if (name.kind != TokenKind::Identifier) unexpected(name, "a file identifier after #fopen");
    if (auto sym = lookup(name.symbol))
        error(name, std::holds_alternative<std::shared_ptr<UserFile>>(sym->value)
                        ? "'" + spelling(name) + "' is already an open file (close it with #fclose first)"
                        : "#fopen needs a new identifier, but '" + spelling(name) + "' is already declared (" +
                              typeName(sym->value) + ", at " + sym->declaredAt.str() + ")");
    Token nameAt = lookahead();
    std::string given = parseString();
    if (given.find('\0') != std::string::npos) error(nameAt, "the file name contains a NUL character");
    Token mode = next();
    auto f = std::make_shared<UserFile>();
    if (mode.is(kw_read)) {
        const std::string found = findFileToRead(nameAt, given, "the file", {});
        std::error_code ec;
        auto size = fs::file_size(found, ec);
        if (ec || size > options_.maxFileBytes - std::min(fileBytes_, options_.maxFileBytes))
            error(nameAt, "\"" + found + "\" is too large to read: file I/O is limited to " +
                              std::to_string(options_.maxFileBytes) + " bytes per parse");
        std::ifstream in(found, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        if (!in) error(nameAt, "cannot read \"" + found + "\" (" + std::strerror(errno) + ")");
        fileBytes_ += size;
        try {
            f->file = sources_.loadText(text.str(), found, found);
        } catch (const LexError& e) {
            lexFailure(e);
        }
        f->reading = true;
        f->path = found;
    } else if (mode.is(kw_write) || mode.is(kw_append)) {
        if (!options_.fileWrites) error(nameAt, "writing \"" + given + "\" is not permitted (file writes are turned off)");
        fs::path target = resolved(given);
        if (!writePermitted(target))
            error(nameAt, "writing \"" + given + "\" is not permitted (POV-Ray's file access policy: only the "
                          "working directory and /tmp)");
        f->out = std::fopen(given.c_str(), mode.is(kw_write) ? "wb" : "ab");
        if (!f->out)
            error(nameAt, "cannot open \"" + given + "\" to " + spelling(mode) + " (" + std::strerror(errno) + ")");
        f->path = given;
    } else {
        unexpected(mode, "read, write or append after the file name of #fopen");
    }
    auto sym = newSymbol();
    sym->value = f;
    sym->declaredAt = locationOf(name);
    scopes_.bind(0, name.symbol, std::move(sym)); // file identifiers are global, as in POV-Ray
    (void)d;
}

void Interpreter::directiveFclose(const Token& d) {
    // POV-Ray closes an open file and silently accepts anything else (a file already closed at
    // its end by #read, say).
    Token name = rawNext();
    if (name.kind != TokenKind::Identifier) return;
    auto sym = lookup(name.symbol);
    if (sym && std::holds_alternative<std::shared_ptr<UserFile>>(sym->value)) closeUserFile(name);
    (void)d;
}

// One value of a data file, as POV-Ray 3.7 reads it: a number with an optional sign, a vector
// <a, b[, c[, d[, e]]]> of such numbers, or a string literal. After the value one more token is
// consumed, whatever it is (normally the separating comma). Returns false at the end of the file.
bool Interpreter::readDataValue(UserFile& f, Value& out, bool& atEnd) {
    const auto& toks = sources_.file(f.file).tokens;
    auto take = [&]() -> const Token& { return f.pos + 1 < toks.size() ? toks[f.pos++] : toks.back(); };
    auto bad = [&](const Token& t, const std::string& what) {
        bool word = t.kind == TokenKind::Identifier || t.kind == TokenKind::Keyword;
        error(t, "expected " + what + " in the data of #read, found " + (word ? "'" + spelling(t) + "'" : describe(t)));
    };
    auto signedNumber = [&](const Token& first) {
        double sign = 1;
        const Token* t = &first;
        if (t->is(Punct::Minus) || t->is(Punct::Plus)) {
            sign = t->is(Punct::Minus) ? -1 : 1;
            t = &take();
            if (t->kind != TokenKind::Number) bad(*t, "a number");
        }
        return sign * t->number;
    };
    auto startsNumber = [](const Token& t) {
        return t.kind == TokenKind::Number || t.is(Punct::Minus) || t.is(Punct::Plus);
    };
    const Token& t = take();
    if (t.kind == TokenKind::EndOfInput) {
        atEnd = true;
        return false;
    }
    if (startsNumber(t)) {
        out = Numeric::scalar(signedNumber(t));
    } else if (t.kind == TokenKind::String) {
        const std::string& s = sources_.file(f.file).strings[t.symbol];
        if (s.size() > options_.maxStringLength)
            error(t, "string longer than " + std::to_string(options_.maxStringLength) + " bytes in the data of #read");
        out = s;
    } else if (t.is(Punct::Less)) {
        Numeric n;
        n.size = 0;
        for (;;) {
            const Token& c = take();
            if (n.size >= 2 && c.is(Punct::Greater)) break;
            if (!startsNumber(c)) bad(c, n.size < 2 ? "a number in the vector" : "a number or '>' in the vector");
            if (n.size == 5) error(c, "vector data too long (at most 5 components) in the data of #read");
            n.v[n.size++] = signedNumber(c);
            if (toks[f.pos].is(Punct::Comma)) take();
        }
        n.colour = n.size == 5;
        out = n;
    } else {
        bad(t, "a float, vector or string literal");
    }
    atEnd = take().kind == TokenKind::EndOfInput;
    return true;
}

void Interpreter::directiveRead(const Token& d) {
    expect(Punct::LParen, "after #read");
    Token fileTok = next();
    auto f = userFile(fileTok, "#read");
    if (!f->reading) error(fileTok, "cannot read from \"" + f->path + "\": it is open for writing only");
    accept(Punct::Comma);
    bool atEnd = false;
    for (;;) {
        Token t = next();
        if (t.is(Punct::RParen)) break;
        if (atEnd && (t.is(Punct::Comma) || t.kind == TokenKind::Identifier)) continue; // nothing left to read
        if (t.kind != TokenKind::Identifier) unexpected(t, "an identifier to read into");
        auto sym = lookup(t.symbol);
        std::shared_ptr<ArrayValue> array;
        std::size_t index = 0;
        if (sym) {
            if (auto* a = std::get_if<std::shared_ptr<ArrayValue>>(&sym->value); a && lookahead().is(Punct::LBracket)) {
                array = *a;
                index = parseArrayIndex(t, *array);
            } else if (!std::holds_alternative<Numeric>(sym->value) && !std::holds_alternative<std::string>(sym->value)) {
                error(t, "cannot #read into '" + spelling(t) + "', which is " + typeName(sym->value) +
                             " (only floats, vectors and strings are read)");
            }
        }
        Value v;
        if (readDataValue(*f, v, atEnd)) {
            if (array) array->elements[index] = std::move(v);
            else declare(t.symbol, std::move(v), false, t);
        }
        accept(Punct::Comma);
    }
    if (atEnd) closeUserFile(fileTok); // POV-Ray closes the file at its end: defined(F) is false
    (void)d;
}

void Interpreter::directiveWrite(const Token& d) {
    expect(Punct::LParen, "after #write");
    Token fileTok = next();
    auto f = userFile(fileTok, "#write");
    if (f->reading) error(fileTok, "cannot write to \"" + f->path + "\": it is open for reading only");
    auto put = [&](const std::string& s, const Token& at) {
        fileBytes_ += s.size();
        if (fileBytes_ > options_.maxFileBytes)
            error(at, "#write exceeded " + std::to_string(options_.maxFileBytes) + " bytes of file I/O in this parse");
        if (std::fwrite(s.data(), 1, s.size(), f->out) != s.size())
            error(at, "cannot write to \"" + f->path + "\" (" + std::strerror(errno) + ")");
    };
    for (;;) {
        Token at = lookahead();
        if (at.is(Punct::RParen)) {
            next();
            break;
        }
        if (at.is(Punct::Comma)) {
            next();
            continue;
        }
        if (at.kind == TokenKind::Keyword && at.keyword >= kw_sint8 && at.keyword <= kw_uint16le) {
            // Binary integers, rounded and clamped to the type's range, one per component.
            Token type = next();
            std::string_view w = keywordName(type.keyword);
            int bytes = w.find("32") != w.npos ? 4 : w.find("16") != w.npos ? 2 : 1;
            bool isSigned = w[0] == 's', bigEndian = w.size() > 2 && w.substr(w.size() - 2) == "be";
            double lo = isSigned ? -std::ldexp(1.0, bytes * 8 - 1) : 0.0;
            double hi = isSigned ? std::ldexp(1.0, bytes * 8 - 1) - 1 : std::ldexp(1.0, bytes * 8) - 1;
            while (!lookahead().is(Punct::RParen) && !lookahead().is(Punct::Comma)) {
                Token vat = lookahead();
                Numeric n = parseExpression();
                std::string raw;
                for (int i = 0; i < n.size; ++i) {
                    double c = n.v[i] <= lo ? lo : n.v[i] >= hi ? hi : std::floor(n.v[i] + 0.5);
                    auto value = static_cast<std::int64_t>(c);
                    for (int j = 0; j < bytes; ++j)
                        raw += static_cast<char>((value >> ((bigEndian ? bytes - 1 - j : j) * 8)) & 0xFF);
                }
                put(raw, vat);
            }
            continue;
        }
        if (isStringStart(at)) {
            put(parseString(), at);
            continue;
        }
        if (at.kind == TokenKind::Keyword && at.keyword >= kw_color && at.keyword <= kw_srgbft)
            unexpected(at, "a string or a float or vector expression in #write");
        Numeric n = parseExpression();
        if (n.size == 1) {
            put(formatG(n.v[0]), at);
        } else {
            std::string s = "<";
            for (int i = 0; i < n.size; ++i) {
                if (i) s += ',';
                s += formatG(n.v[i]);
            }
            put(s + "> ", at);
        }
    }
    (void)d;
}

} // namespace pencil::sdl
