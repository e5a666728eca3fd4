// Compiler-style messages: file:line:column: error: text, the source line, a caret, and the
// chain of includes and macro calls that led there.
#include "Interpreter.h"
#include "Spelling.h"

#include <algorithm>
#include <deque>
#include <iostream>
#include <mutex>
#include <sstream>

namespace pencil {

std::string SourceLocation::str() const {
    if (!file) return "<unknown>";
    return *file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const std::string* internFileName(const std::string& name) {
    static std::mutex mutex;
    static std::deque<std::string> names;
    std::lock_guard lock(mutex);
    for (const auto& n : names)
        if (n == name) return &n;
    names.push_back(name);
    return &names.back();
}

} // namespace pencil

namespace pencil::sdl {

SourceLocation Interpreter::locationOf(const Token& t) const {
    if (t.file >= sources_.size()) return {};
    return SourceLocation{sources_.file(t.file).internedName, t.line, t.column};
}

std::string Interpreter::describe(const Token& t) const {
    switch (t.kind) {
    case TokenKind::EndOfInput: return "end of input";
    case TokenKind::Number: {
        std::ostringstream s;
        s << "number " << t.number;
        return s.str();
    }
    case TokenKind::String: return "string \"" + sources_.file(t.file).strings[t.symbol] + "\"";
    case TokenKind::Identifier: return "identifier '" + interner_.name(t.symbol) + "'";
    case TokenKind::Keyword: return "'" + interner_.name(t.symbol) + "'";
    case TokenKind::Directive: return "'#" + interner_.name(t.symbol) + "'";
    case TokenKind::Punct: return std::string("'") + punctSpelling(t.punct) + "'";
    }
    return "?";
}

namespace {

std::string caretLines(const SourceFile& file, std::uint32_t line, std::uint32_t column) {
    std::string_view text = file.lineText(line);
    if (text.empty() && line == 0) return {};
    std::string shown(text);
    for (char& c : shown)
        if (c == '\t' || static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = ' ';
    std::size_t col = column > 0 ? column - 1 : 0;
    // Very long lines (generated scenes, garbage) are shown as a window around the caret.
    constexpr std::size_t kWindow = 70;
    if (shown.size() > 2 * kWindow) {
        std::size_t begin = col > kWindow ? col - kWindow : 0;
        std::string cut = shown.substr(begin, 2 * kWindow);
        std::string prefix = begin > 0 ? "..." : "";
        shown = prefix + cut + (begin + 2 * kWindow < shown.size() ? "..." : "");
        col = col - begin + prefix.size();
    }
    return "    " + shown + "\n    " + std::string(col, ' ') + "^\n";
}

} // namespace

namespace {
std::string formatAt(const SourceCache& sources, const SourceLocation& at, std::uint32_t file, const char* kind,
                     const std::string& message, const std::string& chain) {
    std::string out = at.str() + ": " + kind + ": " + message + "\n";
    if (file < sources.size()) out += caretLines(sources.file(file), at.line, at.column);
    out += chain;
    return out;
}
} // namespace

// Innermost first: which include or macro call brought us to the current token.
std::string Interpreter::callChain() const {
    std::string chain;
    for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
        if (!it->hasCallSite) continue;
        SourceLocation from = locationOf(it->callSite);
        if (it->kind == Frame::Macro)
            chain += "  in macro '" + interner_.name(it->macroName) + "' called from " + from.str() + "\n";
        else if (it->kind == Frame::File)
            chain += "  included from " + from.str() + "\n";
        else
            chain += "  in function called from " + from.str() + "\n";
    }
    return chain;
}

void Interpreter::error(const Token& at, const std::string& message) {
    SourceLocation where = locationOf(at);
    endDebugLine();
    throw ParseError(where, message, formatAt(sources_, where, at.file, "error", message, callChain()));
}

void Interpreter::error(const SourceLocation& at, const std::string& message) {
    std::uint32_t file = ~0u;
    for (std::uint32_t i = 0; i < sources_.size(); ++i)
        if (sources_.file(i).internedName == at.file) file = i;
    endDebugLine();
    throw ParseError(at, message, formatAt(sources_, at, file, "error", message, ""));
}

void Interpreter::warnOnce(const Token& at, const std::string& message) {
    if (!warningsShown_.insert("once:" + message).second) return;
    warning(at, message);
}

void Interpreter::warning(const Token& at, const std::string& message) {
    if (!options_.warnings) return;
    SourceLocation where = locationOf(at);
    std::string key = where.str() + message;
    if (!warningsShown_.insert(key).second) return;
    endDebugLine();
    messages() << formatAt(sources_, where, at.file, "warning", message, callChain());
}

void Interpreter::warning(const SourceLocation& at, const std::string& message) {
    if (!options_.warnings) return;
    std::string key = at.str() + message;
    if (!warningsShown_.insert(key).second) return;
    endDebugLine();
    messages() << at.str() << ": warning: " << message << "\n";
}

void Interpreter::unexpected(const Token& t, const char* expected) {
    std::string msg = std::string("expected ") + expected + ", found " + describe(t);
    if (t.kind == TokenKind::Identifier && !lookup(t.symbol)) {
        msg = "undeclared identifier '" + spelling(t) + "'";
        // Where a scene item or modifier is expected, a misspelt keyword is the likely mistake.
        std::string guess = suggestIdentifier(spelling(t));
        if (!guess.empty()) msg += " (did you mean '" + guess + "'?)";
        msg += std::string("; expected ") + expected;
    }
    error(t, msg);
}

void Interpreter::unclosed(const Token& end, const Token& keyword, const Token& brace) {
    error(end, "expected '}' to close the '" + spelling(keyword) + "' block opened at " + locationOf(brace).str() +
                   ", found end of input");
}

void Interpreter::unsupported(const Token& at, const std::string& feature) {
    if (!options_.skipUnsupported)
        error(at, "unsupported feature '" + feature + "' (use --skip-unsupported to leave it out)");
    warning(at, "unsupported feature '" + feature + "' left out");
}

void Interpreter::lexFailure(const LexError& e) {
    if (e.file == ~0u) throw ParseError({}, e.message, e.message + "\n");
    Token t;
    t.file = e.file;
    t.line = e.line;
    t.column = e.column;
    error(t, e.message);
}

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

SpellingGuess::SpellingGuess(std::string_view word)
    : word_(word), bestDistance_(std::max<std::size_t>(1, word.size() / 3) + 1) {
    if (word.size() > 64) bestDistance_ = 0; // nobody misspells a name that long; keep this cheap
}

void SpellingGuess::consider(std::string_view candidate) {
    if (candidate == word_) return;
    std::size_t gap = candidate.size() > word_.size() ? candidate.size() - word_.size() : word_.size() - candidate.size();
    if (gap >= bestDistance_) return; // the edit distance is at least the length difference
    std::size_t d = editDistance(word_, candidate);
    if (d < bestDistance_) bestDistance_ = d, best_ = candidate;
}

// Declared names come first, so that they win a tie with a keyword. Keywords are lower case, and
// POV-Ray's convention gives user identifiers a capital to keep them apart: a name with one is
// compared with declared names only ('Radius' is not a misspelt 'radius').
std::string Interpreter::suggestIdentifier(const std::string& name) const {
    SpellingGuess guess(name);
    scopes_.forEachName([&](std::uint32_t id) { guess.consider(interner_.name(id)); });
    if (std::none_of(name.begin(), name.end(), [](char c) { return c >= 'A' && c <= 'Z'; }))
        for (int k = 0; k < kw_unsupported; ++k) guess.consider(keywordName(static_cast<Keyword>(k)));
    return guess.best();
}

} // namespace pencil::sdl
