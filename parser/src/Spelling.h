#pragma once
// "Did you mean ...?": the candidate spelling fewest edits away from a misspelt word, when it is
// close enough to be the likely intent (at most a third of the word's letters, at least one).
#include <cstddef>
#include <string>
#include <string_view>

namespace pencil::sdl {

std::size_t editDistance(std::string_view a, std::string_view b); // Levenshtein

class SpellingGuess {
public:
    explicit SpellingGuess(std::string_view word);
    void consider(std::string_view candidate); // earlier candidates win ties
    const std::string& best() const { return best_; } // empty: nothing close enough

private:
    std::string word_;
    std::size_t bestDistance_;
    std::string best_;
};

} // namespace pencil::sdl
