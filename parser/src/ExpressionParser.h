#pragma once
// Recursive-descent evaluation of numeric expressions with POV-Ray's precedence, lowest first:
//   c ? a : b   & |   < <= = != >= >   + -   * /   unary + - !   postfix .x .red ...
// ('&' and '|' share a level, left to right.) Floats are promoted to every component when they
// meet a vector or colour. Like POV-Ray, most places (declarations, parameters, vector
// components) accept only the additive level; the full grammar lives inside parentheses,
// conditions, one-argument functions and after rgb.
#include "Interpreter.h"

#include <optional>

namespace pencil::sdl {

class ExpressionParser {
public:
    explicit ExpressionParser(Interpreter& in) : in_(in) {}

    Numeric expression();          // the full grammar (ternary level)
    Numeric additive();            // + - and tighter: POV-Ray's Parse_Float / Parse_Vector level
    // A primary already consumed by the caller (an array element that turned out numeric).
    std::optional<Numeric> pendingPrimary;

    // Built-in functions (Builtins.cpp). `kw` is the function keyword just read.
    Numeric callBuiltin(const Token& kw);
    Numeric callUserFunction(const Token& name, const FunctionDef& f);
    Numeric colourKeyword(const Token& kw); // rgb rgbf rgbt rgbft srgb...

private:
    Interpreter& in_;
    Numeric ternary();
    Numeric logical();
    Numeric relational();
    Numeric multiplicative();
    Numeric unary();
    Numeric postfix();
    Numeric primary();
    Numeric vectorLiteral(const Token& open);
    Numeric identifierValue(const Token& t);
    std::vector<Numeric> arguments(const Token& fn, std::size_t minCount, std::size_t maxCount);
};

// Element-wise arithmetic with POV-Ray's promotion rules.
Numeric combine(const Numeric& a, const Numeric& b, char op, Interpreter& in, const Token& at);
Numeric promoteToSize(const Numeric& n, int size);
Colour toColour(const Numeric& n);
bool startsNumericValue(Interpreter& in, const Token& t); // a float, vector or colour starts here
Numeric fromColour(const Colour& c);

} // namespace pencil::sdl
