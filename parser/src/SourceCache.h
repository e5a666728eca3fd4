#pragma once
// Every scene or include file is read and tokenized exactly once per parse and kept here;
// tokens refer to files by index, and loops/macros replay token ranges from these vectors.
#include "Token.h"

#include "pencil/parser/SourceLocation.h"

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace pencil::sdl {

// Identifier spellings <-> dense ids, so symbol tables hash integers, not strings.
class Interner {
public:
    std::uint32_t intern(std::string_view s);
    const std::string& name(std::uint32_t id) const { return names_[id]; }

private:
    std::unordered_map<std::string, std::uint32_t> ids_;
    std::vector<std::string> names_;
};

struct SourceFile {
    std::string path;          // as resolved (used to open it)
    std::string displayName;   // as shown in messages
    const std::string* internedName = nullptr;
    std::string text;
    std::vector<std::uint32_t> lineStarts; // offsets of each line, for caret display
    std::vector<Token> tokens;             // always ends with EndOfInput
    std::vector<std::string> strings;      // string literal contents (escapes processed)
    struct Position {
        std::uint32_t line, column;
    };
    std::vector<Position> strayHashes; // '#' without a directive name (ignored, warned about)

    std::string_view lineText(std::uint32_t line) const;
};

class SourceCache {
public:
    explicit SourceCache(Interner& interner) : interner_(interner) {}
    // Returns the index of the tokenized file; throws LexError on bad characters etc.
    std::uint32_t load(const std::string& path, const std::string& displayName);
    std::uint32_t loadText(std::string text, const std::string& displayName, const std::string& path);
    const SourceFile& file(std::uint32_t index) const { return *files_[index]; }
    std::size_t size() const { return files_.size(); }

private:
    Interner& interner_;
    std::vector<std::unique_ptr<SourceFile>> files_;
    std::unordered_map<std::string, std::uint32_t> byPath_;
};

// Thrown by the lexer; the parser turns it into a located ParseError.
struct LexError {
    std::uint32_t file, line, column;
    std::string message;
};

void tokenize(SourceFile& file, std::uint32_t fileIndex, Interner& interner);

} // namespace pencil::sdl
