#include "Keywords.h"

#include <string>
#include <unordered_map>

namespace pencil::sdl {
namespace {

// POV-Ray 3.7 reserved words this parser does not implement. They are still reserved (a scene
// cannot #declare them), and using one is reported as an unsupported feature by name.
constexpr std::string_view kUnsupportedWords[] = {
#include "UnsupportedWords.inc"
};

const std::unordered_map<std::string_view, Keyword>& table() {
    static const std::unordered_map<std::string_view, Keyword> words = [] {
        std::unordered_map<std::string_view, Keyword> m;
#define PENCIL_KEYWORD_ENTRY(name) m.emplace(#name, kw_##name);
        PENCIL_KEYWORDS(PENCIL_KEYWORD_ENTRY)
#undef PENCIL_KEYWORD_ENTRY
        for (std::string_view w : kUnsupportedWords) m.emplace(w, kw_unsupported);
        return m;
    }();
    return words;
}

constexpr std::string_view kNames[] = {
#define PENCIL_KEYWORD_NAME(name) #name,
    PENCIL_KEYWORDS(PENCIL_KEYWORD_NAME)
#undef PENCIL_KEYWORD_NAME
    "<unsupported>",
};

} // namespace

Keyword lookupKeyword(std::string_view word) {
    auto it = table().find(word);
    return it == table().end() ? kw_count : it->second;
}

std::string_view keywordName(Keyword k) { return k < kw_count ? kNames[k] : "<none>"; }

} // namespace pencil::sdl
