// Built-in float and vector functions, colour keywords and calls of user functions.
#include "ExpressionParser.h"
#include "ObjectBounds.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace pencil::sdl {

std::vector<Numeric> ExpressionParser::arguments(const Token& fn, std::size_t minCount, std::size_t maxCount) {
    in_.expect(Punct::LParen, "after", fn);
    std::vector<Numeric> args;
    // A one-argument function takes the full grammar; several arguments are each parsed at the
    // additive level, as POV-Ray does.
    if (!in_.lookahead().is(Punct::RParen)) {
        for (;;) {
            args.push_back(maxCount == 1 ? expression() : additive());
            if (!in_.accept(Punct::Comma)) break;
        }
    }
    Token rp = in_.expect(Punct::RParen, "to close the arguments of", fn);
    if (args.size() < minCount || args.size() > maxCount) {
        std::string want = minCount == maxCount ? std::to_string(minCount)
                                                : std::to_string(minCount) + " to " +
                                                      (maxCount > 99 ? std::string("any") : std::to_string(maxCount));
        in_.error(fn, "'" + in_.spelling(fn) + "' takes " + want + " arguments, " + std::to_string(args.size()) +
                          " given");
    }
    (void)rp;
    return args;
}

namespace {

// C's (int) x as POV-Ray 3.7 computes int(), div() and seed() on x86-64: toward zero, and
// INT_MIN for a value outside int's range or NaN (the cvttsd2si result); as a double, so that
// int(-0.5) is 0, not -0.
double cInt(double x) {
    const double t = std::trunc(x);
    if (!(t >= -2147483648.0 && t <= 2147483647.0)) return -2147483648.0;
    return static_cast<double>(static_cast<int>(t));
}

double requireFloat(Interpreter& in, const Token& fn, const Numeric& n, int which) {
    if (!n.isFloat())
        in.error(fn, "argument " + std::to_string(which) + " of '" + in.spelling(fn) + "' must be a float");
    return n.v[0];
}

Vec3 requireVector(const Numeric& n) { return n.vec3(); }

Numeric vec(const Vec3& v) { return Numeric::vector3(v); }

double srgbToLinear(double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

} // namespace

Numeric ExpressionParser::colourKeyword(const Token& kw) {
    const bool srgb = kw.keyword == kw_srgb || kw.keyword == kw_srgbf || kw.keyword == kw_srgbt || kw.keyword == kw_srgbft;
    // sRGB colours are converted into the working gamma, which must be known (as POV-Ray requires).
    if (srgb && !in_.scene_.settings.assumedGamma)
        in_.error(kw, "sRGB colours cannot be parsed before assumed_gamma has been set in global_settings");
    Numeric e = expression();
    Numeric c;
    c.size = 5;
    c.colour = true;
    auto comp = [&](int i) { return e.size == 1 ? e.v[0] : (i < e.size ? e.v[i] : 0.0); };
    switch (kw.keyword) {
    case kw_rgb:
    case kw_srgb:
        if (e.size == 2) in_.error(kw, "'rgb' needs 3 components");
        c.v[0] = comp(0), c.v[1] = comp(1), c.v[2] = comp(2);
        break;
    case kw_rgbf:
    case kw_srgbf:
        if (e.size != 1 && e.size < 4) in_.error(kw, "'rgbf' needs 4 components");
        c.v[0] = comp(0), c.v[1] = comp(1), c.v[2] = comp(2), c.v[3] = comp(3);
        break;
    case kw_rgbt:
    case kw_srgbt:
        if (e.size != 1 && e.size < 4) in_.error(kw, "'rgbt' needs 4 components");
        c.v[0] = comp(0), c.v[1] = comp(1), c.v[2] = comp(2), c.v[4] = comp(3);
        break;
    default: // rgbft, srgbft
        if (e.size != 1 && e.size < 5) in_.error(kw, "'rgbft' needs 5 components");
        for (int i = 0; i < 5; ++i) c.v[i] = comp(i);
        break;
    }
    if (kw.keyword == kw_srgb || kw.keyword == kw_srgbf || kw.keyword == kw_srgbt || kw.keyword == kw_srgbft) {
        // From sRGB into the working space: linear light, then the assumed_gamma power if any.
        double g = in_.workingGamma();
        for (int i = 0; i < 3; ++i) {
            double lin = srgbToLinear(c.v[i]);
            c.v[i] = g == 1.0 || lin <= 0.0 ? lin : std::pow(lin, 1.0 / g);
        }
    }
    // Component modifiers may follow, as after "color" (POV-Ray's Parse_Colour loops over them):
    // "rgb <1, 2, 3> transmit 0.5".
    in_.parseComponentModifiers(c);
    return c;
}

Numeric ExpressionParser::callUserFunction(const Token& name, const FunctionDef& f) {
    std::vector<Numeric> args = arguments(name, 0, 64);
    if (f.transform) {
        if (args.size() != 3) in_.error(name, "a transform function takes 3 arguments");
        return Numeric::vector3(f.transform->point(Vec3(args[0].v[0], args[1].v[0], args[2].v[0])));
    }
    if (f.internal >= 0)
        in_.error(name, "'" + in_.spelling(name) + "' is POV-Ray's internal function " + std::to_string(f.internal) +
                            ", which is not supported");
    if (args.size() != f.params.size())
        in_.error(name, "function '" + in_.spelling(name) + "' takes " + std::to_string(f.params.size()) +
                            " arguments, " + std::to_string(args.size()) + " given");
    for (std::size_t i = 0; i < args.size(); ++i)
        if (!args[i].isFloat()) in_.error(name, "function arguments must be floats");
    Value v = in_.evaluateFunction(f, args, name);
    return std::get<Numeric>(v);
}

Value Interpreter::evaluateFunction(const FunctionDef& f, const std::vector<Numeric>& args, const Token& at) {
    if (macroDepth_ + static_cast<int>(functionArgs_.size()) + 1 > options_.maxMacroDepth)
        error(at, "function calls nested too deeply (runaway recursion?)");
    std::unordered_map<std::uint32_t, Numeric> bound = f.captures;
    for (std::size_t i = 0; i < args.size(); ++i) bound[f.params[i]] = args[i];
    functionArgs_.push_back(std::move(bound));
    Token savedEnd = currentFunctionEnd_;
    std::vector<Token> savedPushback;
    savedPushback.swap(pushback_);
    const auto& toks = sources_.file(f.file).tokens;
    currentFunctionEnd_ = toks[f.end];
    currentFunctionEnd_.kind = TokenKind::EndOfInput;
    pushFrame(Frame{Frame::FunctionBody, f.file, f.begin, f.end, {}, at, true, 0, scopes_.depth()});
    // The whole body is one expression of the full grammar: POV-Ray's function syntax takes
    // comparisons and & | without the parentheses a scene expression needs ("a < 1").
    Numeric result = parseExpression();
    Token end = next();
    if (end.kind != TokenKind::EndOfInput) unexpected(end, "the end of the function body");
    popFrame();
    pushback_.swap(savedPushback);
    currentFunctionEnd_ = savedEnd;
    functionArgs_.pop_back();
    if (!result.isFloat()) error(at, "function bodies must compute a float");
    return result;
}

Numeric ExpressionParser::callBuiltin(const Token& fn) {
    auto one = [&](double (*f)(double)) {
        auto a = arguments(fn, 1, 1);
        return Numeric::scalar(f(requireFloat(in_, fn, a[0], 1)));
    };
    auto domain = [&](bool ok, const char* what) {
        if (!ok) in_.error(fn, std::string("domain error: ") + what);
    };
    switch (fn.keyword) {
    case kw_sin: return one([](double x) { return std::sin(x); });
    case kw_cos: return one([](double x) { return std::cos(x); });
    case kw_tan: return one([](double x) { return std::tan(x); });
    case kw_sinh: return one([](double x) { return std::sinh(x); });
    case kw_cosh: return one([](double x) { return std::cosh(x); });
    case kw_tanh: return one([](double x) { return std::tanh(x); });
    case kw_asinh: return one([](double x) { return std::asinh(x); });
    case kw_atan: return one([](double x) { return std::atan(x); });
    case kw_exp: return one([](double x) { return std::exp(x); });
    case kw_abs: {
        auto a = arguments(fn, 1, 1);
        Numeric r = a[0];
        for (int i = 0; i < r.size; ++i) r.v[i] = std::fabs(r.v[i]);
        return r;
    }
    case kw_int: return one(cInt);
    case kw_floor: return one([](double x) { return std::floor(x); });
    case kw_ceil: return one([](double x) { return std::ceil(x); });
    case kw_radians: return one([](double x) { return x * M_PI / 180.0; });
    case kw_degrees: return one([](double x) { return x * 180.0 / M_PI; });
    case kw_asin:
    case kw_acos: {
        auto a = arguments(fn, 1, 1);
        double x = requireFloat(in_, fn, a[0], 1);
        if (x < -1.0 || x > 1.0) {
            in_.warning(fn, "argument of " + in_.spelling(fn) + " outside [-1, 1] clamped");
            x = std::clamp(x, -1.0, 1.0);
        }
        return Numeric::scalar(fn.keyword == kw_asin ? std::asin(x) : std::acos(x));
    }
    case kw_sqr: return one([](double x) { return x * x; });
    case kw_acosh: {
        auto a = arguments(fn, 1, 1);
        double x = requireFloat(in_, fn, a[0], 1);
        domain(x >= 1.0, "acosh of a number below 1");
        return Numeric::scalar(std::acosh(x));
    }
    case kw_atanh: {
        auto a = arguments(fn, 1, 1);
        double x = requireFloat(in_, fn, a[0], 1);
        domain(x > -1.0 && x < 1.0, "atanh outside (-1, 1)");
        return Numeric::scalar(std::atanh(x));
    }
    case kw_sqrt: {
        auto a = arguments(fn, 1, 1);
        double x = requireFloat(in_, fn, a[0], 1);
        domain(x >= 0.0, "square root of a negative number");
        return Numeric::scalar(std::sqrt(x));
    }
    case kw_log:
    case kw_ln: {
        auto a = arguments(fn, 1, 1);
        double x = requireFloat(in_, fn, a[0], 1);
        domain(x > 0.0, "logarithm of a number that is not positive");
        return Numeric::scalar(fn.keyword == kw_log ? std::log10(x) : std::log(x));
    }
    case kw_atan2: {
        auto a = arguments(fn, 2, 2);
        return Numeric::scalar(std::atan2(requireFloat(in_, fn, a[0], 1), requireFloat(in_, fn, a[1], 2)));
    }
    case kw_pow: {
        auto a = arguments(fn, 2, 2);
        double b = requireFloat(in_, fn, a[0], 1), e = requireFloat(in_, fn, a[1], 2);
        if (b == 0.0 && e <= 0.0) in_.error(fn, "domain error: pow(0, " + std::to_string(e) + ")");
        return Numeric::scalar(std::pow(b, e));
    }
    case kw_mod: {
        auto a = arguments(fn, 2, 2);
        double p = requireFloat(in_, fn, a[0], 1), q = requireFloat(in_, fn, a[1], 2);
        if (q == 0.0) in_.error(fn, "division by zero in mod()");
        return Numeric::scalar(std::fmod(p, q));
    }
    case kw_div: {
        auto a = arguments(fn, 2, 2);
        double p = requireFloat(in_, fn, a[0], 1), q = requireFloat(in_, fn, a[1], 2);
        if (q == 0.0) in_.error(fn, "division by zero in div()");
        return Numeric::scalar(cInt(p / q));
    }
    case kw_min:
    case kw_max: {
        auto a = arguments(fn, 1, 1000);
        double r = requireFloat(in_, fn, a[0], 1);
        for (std::size_t i = 1; i < a.size(); ++i) {
            double x = requireFloat(in_, fn, a[i], static_cast<int>(i + 1));
            r = fn.keyword == kw_min ? std::min(r, x) : std::max(r, x);
        }
        return Numeric::scalar(r);
    }
    case kw_select: {
        auto a = arguments(fn, 3, 4);
        double s = requireFloat(in_, fn, a[0], 1);
        if (a.size() == 3) return s < 0.0 ? a[1] : a[2];
        return s < 0.0 ? a[1] : (s == 0.0 ? a[2] : a[3]);
    }
    case kw_bitwise_and:
    case kw_bitwise_or:
    case kw_bitwise_xor: {
        auto a = arguments(fn, 2, 1000);
        auto r = in_.checkedInteger(requireFloat(in_, fn, a[0], 1), fn);
        for (std::size_t i = 1; i < a.size(); ++i) {
            auto x = in_.checkedInteger(requireFloat(in_, fn, a[i], static_cast<int>(i + 1)), fn);
            r = fn.keyword == kw_bitwise_and ? (r & x) : fn.keyword == kw_bitwise_or ? (r | x) : (r ^ x);
        }
        return Numeric::scalar(static_cast<double>(r));
    }
    case kw_vlength: {
        auto a = arguments(fn, 1, 1);
        Numeric v = a[0];
        double s = 0;
        for (int i = 0; i < v.size; ++i) s += v.v[i] * v.v[i];
        return Numeric::scalar(std::sqrt(s));
    }
    case kw_vnormalize: {
        auto a = arguments(fn, 1, 1);
        Vec3 v = requireVector(a[0]);
        double len = v.norm();
        if (len == 0.0) {
            in_.warning(fn, "normalizing a zero-length vector gives <0,0,0>");
            return vec(Vec3::Zero());
        }
        return vec(v / len);
    }
    case kw_vdot: {
        auto a = arguments(fn, 2, 2);
        return Numeric::scalar(requireVector(a[0]).dot(requireVector(a[1])));
    }
    case kw_vcross: {
        auto a = arguments(fn, 2, 2);
        return vec(requireVector(a[0]).cross(requireVector(a[1])));
    }
    case kw_vrotate: {
        auto a = arguments(fn, 2, 2);
        return vec(Transform::rotation(requireVector(a[1])).vector(requireVector(a[0])));
    }
    case kw_vaxis_rotate: {
        auto a = arguments(fn, 3, 3);
        Vec3 axis = requireVector(a[1]);
        if (axis.norm() == 0.0) in_.error(fn, "vaxis_rotate about a zero-length axis");
        return vec(Transform::axisRotation(axis, requireFloat(in_, fn, a[2], 3)).vector(requireVector(a[0])));
    }
    case kw_seed: {
        auto a = arguments(fn, 1, 1);
        // The generator starts from the seed converted to an int as C converts it (cInt).
        const double s = cInt(requireFloat(in_, fn, a[0], 1));
        in_.randomStreams_.push_back(static_cast<std::uint32_t>(static_cast<std::int32_t>(s)));
        return Numeric::scalar(static_cast<double>(in_.randomStreams_.size() - 1));
    }
    case kw_rand: {
        auto a = arguments(fn, 1, 1);
        double s = requireFloat(in_, fn, a[0], 1);
        auto k = static_cast<long>(in_.checkedInteger(s, fn));
        if (k < 0 || k >= static_cast<long>(in_.randomStreams_.size()))
            in_.error(fn, "rand() of a value that is not a random stream from seed()");
        // POV-Ray 3.7's stream generator: a 32-bit linear congruential step; the new state
        // scaled to [0, 1], both ends included.
        std::uint32_t& state = in_.randomStreams_[static_cast<std::size_t>(k)];
        state = state * 1812433253u + 12345u;
        return Numeric::scalar(static_cast<double>(state) / 4294967295.0);
    }
    case kw_strlen: {
        in_.expect(Punct::LParen, "after 'strlen'");
        std::string s = in_.parseString();
        in_.expect(Punct::RParen, "to close 'strlen'");
        return Numeric::scalar(static_cast<double>(s.size()));
    }
    case kw_strcmp: {
        in_.expect(Punct::LParen, "after 'strcmp'");
        std::string s1 = in_.parseString();
        in_.expect(Punct::Comma, "between the arguments of 'strcmp'");
        std::string s2 = in_.parseString();
        in_.expect(Punct::RParen, "to close 'strcmp'");
        // Like C's strcmp: the difference of the first differing character codes.
        std::size_t i = 0;
        while (i < s1.size() && i < s2.size() && s1[i] == s2[i]) ++i;
        int c1 = i < s1.size() ? static_cast<unsigned char>(s1[i]) : 0;
        int c2 = i < s2.size() ? static_cast<unsigned char>(s2[i]) : 0;
        return Numeric::scalar(static_cast<double>(c1 - c2));
    }
    case kw_val: {
        in_.expect(Punct::LParen, "after 'val'");
        std::string s = in_.parseString();
        in_.expect(Punct::RParen, "to close 'val'");
        return Numeric::scalar(std::atof(s.c_str()));
    }
    case kw_asc: {
        in_.expect(Punct::LParen, "after 'asc'");
        std::string s = in_.parseString();
        in_.expect(Punct::RParen, "to close 'asc'");
        return Numeric::scalar(s.empty() ? 0.0 : static_cast<unsigned char>(s[0]));
    }
    case kw_file_exists: {
        in_.expect(Punct::LParen, "after 'file_exists'");
        std::string s = in_.parseString();
        in_.expect(Punct::RParen, "to close 'file_exists'");
        std::error_code ec;
        return Numeric::scalar(std::filesystem::is_regular_file(s, ec) ? 1.0 : 0.0);
    }
    case kw_dimensions:
    case kw_dimension_size: {
        in_.expect(Punct::LParen, "after", fn);
        Token name = in_.next();
        if (name.kind != TokenKind::Identifier) in_.unexpected(name, "an array identifier");
        auto sym = in_.lookupChecked(name);
        auto* arrp = std::get_if<std::shared_ptr<ArrayValue>>(&sym->value);
        if (!arrp) in_.error(name, "'" + in_.spelling(name) + "' is not an array");
        auto keep = *arrp; // the dimension expression may redeclare the array
        if (in_.lookahead().is(Punct::LBracket)) {
            // An element that is an array: dimensions(A[i]) (arrays of arrays).
            const Value& e = in_.arrayElement(name, keep);
            auto* inner = std::get_if<std::shared_ptr<ArrayValue>>(&e);
            if (!inner) in_.error(name, "this element of '" + in_.spelling(name) + "' is not an array");
            std::shared_ptr<ArrayValue> held = *inner;
            keep = std::move(held);
        }
        auto* arr = &keep;
        double r = static_cast<double>((*arr)->dims.size());
        if (fn.keyword == kw_dimension_size) {
            in_.expect(Punct::Comma, "after the array");
            Token at = in_.lookahead();
            auto d = static_cast<long>(std::clamp(in_.parseInteger(), -1000LL, 1000LL));
            r = (d < 1 || d > static_cast<long>((*arr)->dims.size())) ? 0.0
                                                                      : (*arr)->dims[static_cast<std::size_t>(d - 1)];
            (void)at;
        }
        in_.expect(Punct::RParen, "to close", fn);
        return Numeric::scalar(r);
    }
    case kw_defined: {
        in_.expect(Punct::LParen, "after 'defined'");
        // Read raw, as #ifdef reads it: a macro's name is not called, an element may be asked about.
        Token name = in_.pushback_.empty() ? in_.rawNext() : in_.next();
        const bool d = name.kind == TokenKind::Identifier && in_.nameDefined(name);
        in_.expect(Punct::RParen, "to close 'defined'");
        return Numeric::scalar(d ? 1.0 : 0.0);
    }
    case kw_min_extent:
    case kw_max_extent: {
        in_.expect(Punct::LParen, "after", fn);
        Token at = in_.lookahead();
        Value v = in_.parseRValue();
        in_.expect(Punct::RParen, "to close", fn);
        auto* obj = std::get_if<std::shared_ptr<const ObjectNode>>(&v);
        if (!obj) in_.error(at, "'" + in_.spelling(fn) + "' needs an object");
        if (!*obj) in_.error(at, "'" + in_.spelling(fn) + "' of an object that was left out (unsupported)");
        Bounds b = worldBounds(**obj);
        return vec(fn.keyword == kw_min_extent ? b.min : b.max);
    }
    default: break;
    }
    if (fn.keyword == kw_unsupported)
        in_.error(fn, "unsupported feature '" + in_.spelling(fn) + "' in an expression");
    in_.unexpected(fn, "a number, vector or expression");
}

} // namespace pencil::sdl
