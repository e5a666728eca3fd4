#pragma once
// The error thrown for bad input. what() is the complete, compiler-style message:
//   file:line:column: error: message
//       <source line>
//       ^
//     included from other.pov:3:1
#include "pencil/parser/SourceLocation.h"

#include <stdexcept>
#include <string>

namespace pencil {

class ParseError : public std::runtime_error {
public:
    ParseError(SourceLocation where, std::string message, std::string formatted)
        : std::runtime_error(std::move(formatted)), where_(where), message_(std::move(message)) {}
    const SourceLocation& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    SourceLocation where_;
    std::string message_;
};

} // namespace pencil
