#pragma once
// A position in a scene file. Travels with every parsed entity so that errors found
// after parsing (by the tracer, by a later check) still point at the user's text.
#include <cstdint>
#include <string>

namespace pencil {

struct SourceLocation {
    const std::string* file = nullptr; // interned, lives for the whole process
    std::uint32_t line = 0;
    std::uint32_t column = 0;

    bool valid() const { return file != nullptr; }
    std::string str() const; // "file:line:column"
};

// Interns a file name so SourceLocation can point at it cheaply.
const std::string* internFileName(const std::string& name);

} // namespace pencil
