// Numeric expressions: precedence climbing over the token stream, with float/vector/colour
// promotion as POV-Ray does it.
#include "ExpressionParser.h"

#include <cmath>
#include <ctime>

namespace pencil::sdl {

Numeric promoteToSize(const Numeric& n, int size) {
    if (n.size >= size) return n;
    Numeric r = n;
    r.size = size;
    if (n.size == 1)
        for (int i = 1; i < size; ++i) r.v[i] = n.v[0];
    else
        for (int i = n.size; i < size; ++i) r.v[i] = 0.0;
    return r;
}

Colour toColour(const Numeric& n) {
    Colour c;
    if (n.size == 1) {
        c.red = c.green = c.blue = n.v[0];
        return c;
    }
    c.red = n.v[0];
    c.green = n.v[1];
    c.blue = n.size > 2 ? n.v[2] : 0.0;
    c.filter = n.size > 3 ? n.v[3] : 0.0;
    c.transmit = n.size > 4 ? n.v[4] : 0.0;
    return c;
}

Numeric fromColour(const Colour& c) {
    Numeric n;
    n.size = 5;
    n.colour = true;
    n.v[0] = c.red, n.v[1] = c.green, n.v[2] = c.blue, n.v[3] = c.filter, n.v[4] = c.transmit;
    return n;
}

Numeric combine(const Numeric& a, const Numeric& b, char op, Interpreter& in, const Token& at) {
    int size = std::max(a.size, b.size);
    Numeric x = promoteToSize(a, size), y = promoteToSize(b, size), r;
    r.size = size;
    r.colour = a.colour || b.colour;
    for (int i = 0; i < size; ++i) {
        double p = x.v[i], q = y.v[i], v = 0;
        switch (op) {
        case '+': v = p + q; break;
        case '-': v = p - q; break;
        case '*': v = p * q; break;
        case '/':
            if (q == 0.0) in.error(at, "division by zero");
            v = p / q;
            break;
        // POV-Ray compares with a 1e-10 tolerance for equality; '<' and '>' are strict.
        case '<': v = p < q; break;
        case 'l': v = p < q || std::abs(p - q) <= 1e-10; break;
        case '=': v = std::abs(p - q) <= 1e-10; break;
        case '!': v = std::abs(p - q) > 1e-10; break;
        case 'g': v = p > q || std::abs(p - q) <= 1e-10; break;
        case '>': v = p > q; break;
        case '&': v = std::abs(p) > 1e-10 && std::abs(q) > 1e-10; break;
        case '|': v = std::abs(p) > 1e-10 || std::abs(q) > 1e-10; break;
        }
        r.v[i] = v;
    }
    if (op != '+' && op != '-' && op != '*' && op != '/') r.colour = false;
    return r;
}

Numeric ExpressionParser::expression() { return ternary(); }

Numeric ExpressionParser::ternary() {
    Numeric c = logical();
    if (!in_.lookahead().is(Punct::Question)) return c;
    Token q = in_.next();
    if (!c.isFloat()) in_.error(q, "the condition of '?:' must be a float");
    Numeric a = ternary();
    in_.expect(Punct::Colon, "in the '?:' expression");
    Numeric b = ternary();
    return std::abs(c.v[0]) > 1e-10 ? a : b;
}

Numeric ExpressionParser::logical() {
    Numeric a = relational();
    for (;;) {
        Token t = in_.lookahead();
        if (!t.is(Punct::Amp) && !t.is(Punct::Bar)) return a;
        Token op = in_.next();
        Numeric b = relational();
        a = combine(a, b, op.is(Punct::Amp) ? '&' : '|', in_, op);
    }
}

Numeric ExpressionParser::relational() {
    // Two strings compare as strcmp orders them ("a" < "b", S = "abc"), as in POV-Ray.
    if (!pendingPrimary && in_.isStringStart(in_.lookahead())) {
        const std::string left = in_.parseString();
        Token opTok = in_.next();
        int order;
        switch (opTok.kind == TokenKind::Punct ? opTok.punct : Punct::Comma) {
        case Punct::Less: order = 0; break;
        case Punct::LessEqual: order = 1; break;
        case Punct::Equal: order = 2; break;
        case Punct::NotEqual: order = 3; break;
        case Punct::GreaterEqual: order = 4; break;
        case Punct::Greater: order = 5; break;
        default: in_.unexpected(opTok, "a comparison after a string (a string is not a number)");
        }
        const int c = left.compare(in_.parseString());
        const bool r[] = {c < 0, c <= 0, c == 0, c != 0, c >= 0, c > 0};
        return Numeric::scalar(r[order] ? 1.0 : 0.0);
    }
    Numeric a = additive();
    for (;;) {
        Token t = in_.lookahead();
        if (t.kind != TokenKind::Punct) return a;
        char op;
        switch (t.punct) {
        case Punct::Less: op = '<'; break;
        case Punct::LessEqual: op = 'l'; break;
        case Punct::Equal: op = '='; break;
        case Punct::NotEqual: op = '!'; break;
        case Punct::GreaterEqual: op = 'g'; break;
        case Punct::Greater: op = '>'; break;
        default: return a;
        }
        Token opTok = in_.next();
        Numeric b = additive();
        a = combine(a, b, op, in_, opTok);
    }
}

Numeric ExpressionParser::additive() {
    Numeric a = multiplicative();
    for (;;) {
        Token t = in_.lookahead();
        if (!t.is(Punct::Plus) && !t.is(Punct::Minus)) return a;
        Token op = in_.next();
        Numeric b = multiplicative();
        a = combine(a, b, op.is(Punct::Plus) ? '+' : '-', in_, op);
    }
}

Numeric ExpressionParser::multiplicative() {
    Numeric a = unary();
    for (;;) {
        Token t = in_.lookahead();
        if (!t.is(Punct::Star) && !t.is(Punct::Slash)) return a;
        Token op = in_.next();
        Numeric b = unary();
        a = combine(a, b, op.is(Punct::Star) ? '*' : '/', in_, op);
    }
}

Numeric ExpressionParser::unary() {
    if (pendingPrimary) return postfix();
    Token t = in_.lookahead();
    if (t.is(Punct::Minus) || t.is(Punct::Plus) || t.is(Punct::Bang)) {
        Token op = in_.next();
        Numeric a = unary();
        if (op.is(Punct::Minus))
            for (int i = 0; i < a.size; ++i) a.v[i] = -a.v[i];
        else if (op.is(Punct::Bang)) {
            for (int i = 0; i < a.size; ++i) a.v[i] = std::abs(a.v[i]) <= 1e-10 ? 1.0 : 0.0;
            a.colour = false;
        }
        return a;
    }
    return postfix();
}

Numeric ExpressionParser::postfix() {
    Numeric a;
    if (pendingPrimary) {
        a = *pendingPrimary;
        pendingPrimary.reset();
    } else {
        a = primary();
    }
    while (in_.lookahead().is(Punct::Dot)) {
        Token dot = in_.next();
        Token m = in_.next();
        int index = -1;
        bool gray = false;
        if (m.kind == TokenKind::Keyword) {
            switch (m.keyword) {
            case kw_x:
            case kw_u:
            case kw_red: index = 0; break;
            case kw_y:
            case kw_v:
            case kw_green: index = 1; break;
            case kw_z:
            case kw_blue: index = 2; break;
            case kw_t:
            case kw_filter: index = 3; break;
            case kw_transmit: index = 4; break;
            case kw_gray: gray = true; break;
            default: break;
            }
        }
        if (index < 0 && !gray) in_.unexpected(m, "a component name (x, y, z, t, u, v, red, green, blue, filter, transmit, gray) after '.'");
        if (a.isFloat()) in_.error(dot, "'." + in_.spelling(m) + "' applied to a float");
        if (gray) {
            Numeric c = promoteToSize(a, 3);
            a = Numeric::scalar(0.297 * c.v[0] + 0.589 * c.v[1] + 0.114 * c.v[2]);
            continue;
        }
        int size = a.colour ? 5 : a.size;
        if (index >= size)
            in_.error(m, "'." + in_.spelling(m) + "' of a " + std::to_string(a.size) + "-component vector");
        a = Numeric::scalar(a.v[index]);
    }
    return a;
}

Numeric ExpressionParser::vectorLiteral(const Token& open) {
    Numeric r;
    r.size = 0;
    for (;;) {
        // Components are parsed at the additive level, so '>' closes the vector.
        Numeric c = additive();
        if (!c.isFloat()) in_.error(open, "vector components must be floats");
        if (r.size == 5) in_.error(open, "vectors have at most 5 components");
        r.v[r.size++] = c.v[0];
        if (in_.accept(Punct::Greater)) break;
        in_.accept(Punct::Comma); // commas between components are optional
        if (in_.accept(Punct::Greater)) break; // a trailing comma is accepted
        if (in_.lookahead().kind == TokenKind::EndOfInput) in_.unexpected(in_.lookahead(), "'>' to close the vector");
    }
    if (r.size < 2) in_.error(open, "a vector needs at least 2 components");
    return r;
}

Numeric ExpressionParser::primary() {
    Token t = in_.next();
    Interpreter::NestingGuard guard(in_, t);
    switch (t.kind) {
    case TokenKind::Number: return Numeric::scalar(t.number);
    case TokenKind::Punct:
        if (t.is(Punct::LParen)) {
            Numeric a = expression();
            in_.expect(Punct::RParen, "to close '('");
            return a;
        }
        if (t.is(Punct::Less)) return vectorLiteral(t);
        break;
    case TokenKind::Identifier: return identifierValue(t);
    case TokenKind::Keyword: {
        if (!in_.functionArgs_.empty()) { // x, y, z ... are the parameters of function bodies
            auto& args = in_.functionArgs_.back();
            auto it = args.find(t.symbol);
            if (it != args.end()) return it->second;
        }
        switch (outsidePigment(t.keyword)) {
        case kw_x: return Numeric::vector3(Vec3::UnitX());
        case kw_y: return Numeric::vector3(Vec3::UnitY());
        case kw_z: return Numeric::vector3(Vec3::UnitZ());
        case kw_t: {
            Numeric n;
            n.size = 4;
            n.v[3] = 1;
            return n;
        }
        case kw_u:
        case kw_v: {
            Numeric n;
            n.size = 2;
            n.v[t.keyword == kw_u ? 0 : 1] = 1;
            return n;
        }
        case kw_pi: return Numeric::scalar(M_PI);
        case kw_true:
        case kw_yes:
        case kw_on: return Numeric::scalar(1);
        case kw_false:
        case kw_no:
        case kw_off: return Numeric::scalar(0);
        case kw_clock: return Numeric::scalar(in_.options().clock);
        case kw_clock_on: return Numeric::scalar(in_.options().clockOn ? 1.0 : 0.0);
        case kw_now: {
            // Days since 2000-01-01 00:00 UTC.
            double seconds = static_cast<double>(std::time(nullptr)) - 946684800.0;
            return Numeric::scalar(seconds / 86400.0);
        }
        case kw_version: return Numeric::scalar(in_.languageVersion());
        case kw_rgb:
        case kw_rgbf:
        case kw_rgbt:
        case kw_rgbft:
        case kw_srgb:
        case kw_srgbf:
        case kw_srgbt:
        case kw_srgbft: return colourKeyword(t);
        case kw_color:
        case kw_colour:
        case kw_red:
        case kw_green:
        case kw_blue:
        case kw_filter:
        case kw_transmit:
            in_.unget(t);
            return fromColour(in_.parseColour());
        case kw_prod: // reserved words of POV-Ray 3.7 whose functions are not implemented
        case kw_sum:
        case kw_vturbulence:
        case kw_unsupported: in_.error(t, "unsupported feature '" + in_.spelling(t) + "' in an expression");
        default: return callBuiltin(t);
        }
    }
    case TokenKind::String: in_.error(t, "expected a number, found a string");
    default: break;
    }
    in_.unexpected(t, "a number, vector or expression");
}

Numeric ExpressionParser::identifierValue(const Token& t) {
    // Inside a function body, parameters shadow everything else.
    if (!in_.functionArgs_.empty()) {
        auto& args = in_.functionArgs_.back();
        auto it = args.find(t.symbol);
        if (it != args.end()) return it->second;
    }
    const Value& v = in_.lookupChecked(t)->value;
    if (auto* n = std::get_if<Numeric>(&v)) return *n;
    if (auto* f = std::get_if<std::shared_ptr<const FunctionDef>>(&v)) {
        auto keep = *f; // the arguments may redeclare the function
        return callUserFunction(t, *keep);
    }
    if (auto* a = std::get_if<std::shared_ptr<ArrayValue>>(&v)) {
        auto keep = *a; // the element expression may redeclare the array
        const Value& e = in_.arrayElement(t, keep);
        if (auto* n = std::get_if<Numeric>(&e)) return *n;
        in_.error(t, "expected a number, but this element of '" + in_.spelling(t) + "' is " + typeName(e));
    }
    if (std::holds_alternative<std::string>(v))
        in_.error(t, "expected a number, but '" + in_.spelling(t) + "' is a string");
    in_.error(t, "expected a number, but '" + in_.spelling(t) + "' is " + typeName(v));
}

// ---- Interpreter entry points ----

Numeric Interpreter::parseNumeric() {
    ExpressionParser p(*this);
    return p.additive();
}

Numeric Interpreter::parseExpression() {
    ExpressionParser p(*this);
    return p.expression();
}

double Interpreter::parseFloat() {
    Token at = lookahead();
    Numeric n = parseNumeric();
    if (!n.isFloat()) error(at, "expected a float, found a " + std::to_string(n.size) + "-component vector");
    return n.v[0];
}

long long Interpreter::checkedInteger(double v, const Token& at) {
    if (!std::isfinite(v) || std::abs(v) > 9007199254740992.0)
        error(at, "expected an integer, found " + std::string(std::isfinite(v) ? "a number too large" : "a value that is not finite"));
    return static_cast<long long>(v);
}

long long Interpreter::parseInteger() {
    Token at = lookahead();
    return checkedInteger(parseFloat(), at);
}

Vec3 Interpreter::parseVector3() {
    Token at = lookahead();
    Numeric n = parseNumeric();
    if (n.size == 1) return Vec3::Constant(n.v[0]);
    if (n.size == 2) return Vec3(n.v[0], n.v[1], 0.0);
    if (n.colour) error(at, "expected a vector, found a colour");
    return Vec3(n.v[0], n.v[1], n.v[2]);
}

namespace {
// The component a modifier keyword sets (red, green, blue, filter, transmit: 0 to 4), or -1.
int componentIndex(const Token& t) {
    if (t.kind != TokenKind::Keyword) return -1;
    switch (t.keyword) {
    case kw_red: return 0;
    case kw_green: return 1;
    case kw_blue: return 2;
    case kw_filter: return 3;
    case kw_transmit: return 4;
    default: return -1;
    }
}
} // namespace

void Interpreter::parseComponentModifiers(Numeric& c) {
    for (int i; (i = componentIndex(lookahead())) >= 0;) {
        next();
        c.v[i] = parseFloat();
    }
}

Colour Interpreter::parseColour() {
    if (!acceptKeyword(kw_color)) acceptKeyword(kw_colour);
    Colour c;
    if (componentIndex(lookahead()) < 0) {
        Token at = lookahead();
        Numeric n = parseExpression();
        if (n.size == 2) error(at, "expected a colour, found a 2-component vector");
        c = toColour(n);
        // A float used as a colour fills all five components, filter and transmit too.
        if (n.size == 1) c.filter = c.transmit = n.v[0];
    }
    // Component modifiers may follow: "color rgb <1,0,0> filter 0.5", "color red 1 green 0.5".
    Numeric n = fromColour(c);
    parseComponentModifiers(n);
    return toColour(n);
}

} // namespace pencil::sdl
