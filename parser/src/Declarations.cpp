// Symbols and the directives that create values: #declare/#local (with arrays and functions),
// #include, #version, #debug/#warning/#error, #default.
#include "ExpressionParser.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

namespace pencil::sdl {

const char* typeName(const Value& v) {
    switch (v.index()) {
    case 0: return "undefined";
    case 1: {
        const auto& n = std::get<Numeric>(v);
        return n.isFloat() ? "a float" : n.colour ? "a colour" : "a vector";
    }
    case 2: return "a string";
    case 3: return "an array";
    case 4: return "an object";
    case 5: return "a texture";
    case 6: return "a pigment";
    case 7: return "a finish";
    case 8: return "an interior";
    case 9: return "a material";
    case 10: return "a camera";
    case 11: return "a light_source";
    case 12: return "a transform";
    case 13: return "a function";
    case 14: return "a macro";
    case 15: return "an unsupported item";
    case 16: {
        const auto& m = std::get<std::shared_ptr<const BlendMapItem>>(v);
        return m && m->value.pigments ? "a pigment_map" : "a color_map";
    }
    case 17: return "a sky_sphere";
    case 19: return "a normal";
    case 18: return "a file identifier";
    }
    return "a value";
}

std::shared_ptr<Symbol> Interpreter::lookup(std::uint32_t name) const {
    const std::shared_ptr<Symbol>* s = scopes_.find(name);
    return s ? *s : nullptr;
}

const std::shared_ptr<Symbol>& Interpreter::lookupChecked(const Token& ident) {
    const std::shared_ptr<Symbol>* found = scopes_.find(ident.symbol);
    if (!found) {
        std::string msg = "undeclared identifier '" + spelling(ident) + "'";
        std::string guess = suggestIdentifier(spelling(ident));
        if (!guess.empty()) msg += " (did you mean '" + guess + "'?)";
        error(ident, msg);
    }
    const std::shared_ptr<Symbol>& sym = *found;
    if (sym->deprecated && !(sym->deprecatedOnce && sym->deprecationShown)) {
        sym->deprecationShown = true;
        warning(ident, "'" + spelling(ident) + "' is deprecated" +
                           (sym->deprecatedMessage.empty() ? std::string() : ": " + sym->deprecatedMessage));
    }
    if (auto* u = std::get_if<std::shared_ptr<const Unsupported>>(&sym->value)) {
        std::string msg = "'" + spelling(ident) + "' is " + (*u)->feature + ", which is not supported (declared at " +
                          (*u)->where.str() + ")";
        error(ident, msg);
    }
    return sym;
}

// #declare overwrites an existing identifier wherever it lives (so a macro parameter passed by
// reference is written through) and otherwise creates a global; #local always writes the
// innermost table.
Value Interpreter::valueOf(const Token& ident) {
    auto sym = lookupChecked(ident);
    auto* arr = std::get_if<std::shared_ptr<ArrayValue>>(&sym->value);
    if (!arr || !lookahead().is(Punct::LBracket)) return sym->value;
    auto keep = *arr; // an index expression could redeclare the array
    return arrayElement(ident, keep);
}

std::size_t Interpreter::parseArrayIndex(const Token& name, const ArrayValue& a, bool chained) {
    std::size_t index = 0;
    for (std::size_t dim = 0; dim < a.dims.size(); ++dim) {
        Token lb = next();
        if (!lb.is(Punct::LBracket)) unexpected(lb, ("'[' to index the array '" + spelling(name) + "'").c_str());
        Token at = lookahead();
        double i = parseFloat();
        expect(Punct::RBracket, "after the array index");
        // POV-Ray truncates (int)(i + 1e-10), so 1.9999999999999 is 2.
        if (!std::isfinite(i)) error(at, "array index for '" + spelling(name) + "' is not a finite number");
        if (i < -1e-10) error(at, "negative array index for '" + spelling(name) + "'");
        double k = std::floor(i + 1e-10);
        if (k >= a.dims[dim])
            error(at, "array index " + std::to_string(static_cast<long long>(std::min(k, 9e18))) + " out of range for '" +
                          spelling(name) + "' (size " + std::to_string(a.dims[dim]) + ")");
        index = index * static_cast<std::size_t>(a.dims[dim]) + static_cast<std::size_t>(k);
    }
    if (lookahead().is(Punct::LBracket) &&
        !(chained && std::holds_alternative<std::shared_ptr<ArrayValue>>(a.elements[index])))
        error(lookahead(), "too many indices for '" + spelling(name) + "'");
    return index;
}

Interpreter::ElementRef Interpreter::elementAt(const Token& name, std::shared_ptr<ArrayValue> a) {
    // An element that is an array is indexed in turn (A[1][0] with A[1] an array), as POV-Ray
    // reads it; each array is held while its index is parsed (that expression could redeclare
    // the outer one). parseArrayIndex lets a '[' follow only an element that is an array.
    std::size_t index = parseArrayIndex(name, *a, true);
    while (lookahead().is(Punct::LBracket)) {
        std::shared_ptr<ArrayValue> inner = std::get<std::shared_ptr<ArrayValue>>(a->elements[index]);
        a = std::move(inner);
        index = parseArrayIndex(name, *a, true);
    }
    return {std::move(a), index};
}

const Value& Interpreter::arrayElement(const Token& name, std::shared_ptr<ArrayValue> a) {
    ElementRef r = elementAt(name, std::move(a));
    elementHolder_ = std::move(r.array); // held until the caller has read the element
    const Value& e = elementHolder_->elements[r.index];
    if (std::holds_alternative<std::monostate>(e))
        error(name, "array element of '" + spelling(name) + "' used before it was initialised");
    return e;
}

void Interpreter::declare(std::uint32_t name, Value value, bool local, const Token& at) {
    if (local) {
        if (const std::shared_ptr<Symbol>* existing = scopes_.findInCurrent(name)) {
            (*existing)->value = std::move(value);
            return;
        }
        auto s = newSymbol();
        s->value = std::move(value);
        s->declaredAt = locationOf(at);
        scopes_.bindCurrent(name, std::move(s));
        return;
    }
    if (auto existing = lookup(name)) {
        existing->value = std::move(value);
        return;
    }
    auto s = newSymbol();
    s->value = std::move(value);
    s->declaredAt = locationOf(at);
    scopes_.bind(0, name, std::move(s));
}

void Interpreter::directiveDeclare(const Token& d, bool local) {
    Token name = rawNext();
    bool deprecated = false, once = false;
    std::string deprecationMessage;
    if (name.is(kw_deprecated)) {
        deprecated = true;
        name = rawNext();
        if (name.is(kw_once)) {
            once = true;
            name = rawNext();
        }
        if (name.kind == TokenKind::String) {
            deprecationMessage = sources_.file(name.file).strings[name.symbol];
            name = rawNext();
        }
    }
    if (name.kind == TokenKind::Keyword)
        error(name, "cannot #" + spelling(d) + " the reserved word '" + spelling(name) + "'");
    if (name.kind != TokenKind::Identifier) unexpected(name, ("an identifier after #" + spelling(d)).c_str());

    if (rawAt(0).is(Punct::LBracket)) {
        auto sym = lookupChecked(name);
        assignArrayElement(name, sym, local);
        return;
    }
    Token eq = rawNext();
    if (!eq.is(Punct::Equal)) unexpected(eq, ("'=' after '#" + spelling(d) + " " + spelling(name) + "'").c_str());
    // The target is chosen before the value is parsed, as POV-Ray does: the value may end a
    // macro body ("#declare Param = object { ... } #end"), and after that the macro's table,
    // where a by-reference parameter lives, is gone.
    std::shared_ptr<Symbol> target;
    if (local) {
        if (const std::shared_ptr<Symbol>* s = scopes_.findInCurrent(name.symbol)) target = *s;
    } else {
        target = lookup(name.symbol);
    }
    const std::size_t depth = scopes_.depth();
    Value v = parseRValue();
    if (lookahead().is(Punct::Semicolon)) next();
    else if (std::holds_alternative<Numeric>(v) && languageVersion_ >= 3.5)
        unexpected(lookahead(), ("';' to end the declaration of '" + spelling(name) +
                                 "' (floats, vectors and colours need one)").c_str());
    if (target) {
        target->value = std::move(v);
    } else if (!local) {
        declare(name.symbol, std::move(v), false, name);
    } else if (scopes_.depth() >= depth) {
        // A new local in the table that was current when the directive began (if it still exists).
        auto sym = newSymbol();
        sym->value = std::move(v);
        sym->declaredAt = locationOf(name);
        scopes_.bind(depth - 1, name.symbol, sym);
        target = sym;
    }
    if (deprecated) {
        auto sym = target ? target : lookup(name.symbol);
        if (!sym) return;
        sym->deprecated = true;
        sym->deprecatedOnce = once;
        sym->deprecatedMessage = deprecationMessage;
    }
}

namespace {
// A copy of an array and of the arrays it holds (elements can be written in place, C[0][1] = 5,
// so a copy must share none of them).
std::shared_ptr<ArrayValue> copyArray(const ArrayValue& a) {
    auto out = std::make_shared<ArrayValue>(a);
    for (Value& e : out->elements)
        if (auto* inner = std::get_if<std::shared_ptr<ArrayValue>>(&e)) e = copyArray(**inner);
    return out;
}
} // namespace

void Interpreter::assignArrayElement(const Token& nameTok, const std::shared_ptr<Symbol>& sym, bool) {
    auto* arr = std::get_if<std::shared_ptr<ArrayValue>>(&sym->value);
    if (!arr) error(nameTok, "'" + spelling(nameTok) + "' is not an array");
    auto keep = *arr; // the index or the value may redeclare the array itself
    const ElementRef target = elementAt(nameTok, keep); // an inner array's element for C[0][1]
    ArrayValue& a = *target.array;
    const std::size_t index = target.index;
    expect(Punct::Equal, "in the array element assignment");
    Value v = parseRValue();
    if (lookahead().is(Punct::Semicolon)) next();
    auto* now = std::get_if<std::shared_ptr<ArrayValue>>(&sym->value);
    if (!now || *now != keep) error(nameTok, "'" + spelling(nameTok) + "' was redeclared while assigning to one of its elements");
    // The first assignment fixes the element type of the array.
    for (const auto& e : a.elements) {
        if (std::holds_alternative<std::monostate>(e)) continue;
        if (e.index() == v.index()) break;
        error(nameTok, std::string("cannot store ") + typeName(v) + " in an array of " + typeName(e));
    }
    a.elements[index] = std::move(v);
}

std::vector<int> Interpreter::parseArrayDims(const Token& at) {
    std::vector<int> dims;
    std::size_t total = 1;
    while (lookahead().is(Punct::LBracket)) {
        next();
        Token sizeAt = lookahead();
        double n = parseFloat();
        expect(Punct::RBracket, "after the array size");
        n = std::floor(n + 1e-10);
        if (!std::isfinite(n) || n < 1 || n > 1e8) error(sizeAt, "array size " + std::to_string(static_cast<long long>(n)) + " is out of range");
        if (dims.size() == 5) error(sizeAt, "arrays have at most 5 dimensions");
        dims.push_back(static_cast<int>(n));
        total *= static_cast<std::size_t>(n);
        if (total > options_.maxArrayElements)
            error(sizeAt, "array of more than " + std::to_string(options_.maxArrayElements) +
                              " elements (raise the limit with --max-array-elements)");
    }
    if (dims.empty()) unexpected(lookahead(), "'[' with the array size");
    (void)at;
    return dims;
}

namespace {

bool isObjectKeyword(Keyword k) {
    switch (k) {
    case kw_sphere:
    case kw_plane:
    case kw_box:
    case kw_cylinder:
    case kw_cone:
    case kw_torus:
    case kw_text:
    case kw_disc:
    case kw_cubic:
    case kw_quartic:
    case kw_poly:
    case kw_quadric:
    case kw_union:
    case kw_intersection:
    case kw_difference:
    case kw_merge:
    case kw_object: return true;
    default: return false;
    }
}

} // namespace

bool Interpreter::isObjectStart(const Token& t) { return t.kind == TokenKind::Keyword && isObjectKeyword(t.keyword); }

Value Interpreter::parseRValue(bool allowObjects) {
    Token t = next();
    NestingGuard guard(*this, t);
    if (t.kind == TokenKind::Keyword) {
        if (isObjectKeyword(t.keyword)) {
            if (!allowObjects) unexpected(t, "a value");
            return std::shared_ptr<const ObjectNode>(parseObject(t));
        }
        switch (t.keyword) {
        case kw_color_map:
        case kw_colour_map: return parseColourMap(t);
        case kw_pigment_map: return parsePigmentMap(t);
        case kw_sky_sphere: return parseSkySphereItem(t);
        default: break;
        }
        switch (outsidePigment(t.keyword)) {
        case kw_light_source: return parseLight(t);
        case kw_texture: {
            auto tex = parseTexture(t);
            // "texture { A } texture { B }" declares a layered texture.
            while (lookahead().is(kw_texture)) {
                Token more = next();
                tex = layerTextures(*parseTexture(more), std::move(tex), languageVersion(), locationOf(more));
            }
            return tex;
        }
        case kw_pigment: return parsePigment(t);
        case kw_normal: return parseNormal(t, nullptr);
        case kw_finish: return parseFinish(t);
        case kw_interior: return parseInterior(t);
        case kw_material: return parseMaterial(t);
        case kw_camera: return parseCamera(t);
        case kw_transform: return parseTransformBlock(t);
        case kw_color:
        case kw_colour:
        case kw_red:
        case kw_green:
        case kw_blue:
        case kw_filter:
        case kw_transmit:
            unget(t);
            return fromColour(parseColour());
        case kw_concat:
        case kw_str:
        case kw_vstr:
        case kw_substr:
        case kw_chr:
        case kw_strupr:
        case kw_strlwr:
            unget(t);
            return parseString();
        case kw_array: {
            auto arr = std::make_shared<ArrayValue>();
            arr->dims = parseArrayDims(t);
            std::size_t total = 1;
            for (int d : arr->dims) total *= static_cast<std::size_t>(d);
            // All arrays together: a loop declaring big arrays must not exhaust the memory.
            arrayElements_ += total;
            if (arrayElements_ > 4 * options_.maxArrayElements)
                error(t, "arrays of more than " + std::to_string(4 * options_.maxArrayElements) +
                             " elements in all (raise the limit with --max-array-elements)");
            arr->elements.resize(total);
            if (lookahead().is(Punct::LBrace)) {
                // Nested initialiser lists, one level per dimension, filled row-major.
                std::size_t cursor = 0;
                std::function<void(std::size_t)> fill = [&](std::size_t level) {
                    Token lb = expect(Punct::LBrace, "to start the array initialiser");
                    for (int i = 0; i < arr->dims[level]; ++i) {
                        if (i > 0) accept(Punct::Comma); // commas are optional
                        if (lookahead().is(Punct::RBrace))
                            error(lookahead(), "too few elements in the array initialiser (size " +
                                                   std::to_string(arr->dims[level]) + ")");
                        if (level + 1 < arr->dims.size()) {
                            fill(level + 1);
                        } else {
                            Value e = parseRValue();
                            if (cursor > 0 && arr->elements[0].index() != e.index())
                                error(lb, std::string("array initialiser mixes ") + typeName(arr->elements[0]) +
                                              " and " + typeName(e));
                            arr->elements[cursor++] = std::move(e);
                        }
                    }
                    accept(Punct::Comma); // a trailing comma is allowed
                    Token rb = next();
                    if (!rb.is(Punct::RBrace))
                        error(rb, rb.is(Punct::Comma) || rb.kind == TokenKind::Number
                                      ? "too many elements in the array initialiser (size " +
                                            std::to_string(arr->dims[level]) + ")"
                                      : "expected '}' to close the array initialiser, found " + describe(rb));
                };
                fill(0);
            }
            return arr;
        }
        case kw_function: {
            auto f = std::make_shared<FunctionDef>();
            f->where = locationOf(t);
            if (accept(Punct::LParen)) {
                if (!accept(Punct::RParen)) {
                    for (;;) {
                        Token p = next();
                        if (p.kind != TokenKind::Identifier && p.kind != TokenKind::Keyword)
                            unexpected(p, "a function parameter name");
                        f->params.push_back(p.symbol);
                        if (accept(Punct::RParen)) break;
                        expect(Punct::Comma, "between function parameters");
                    }
                }
            } else {
                f->params = {interner_.intern("x"), interner_.intern("y"), interner_.intern("z")};
            }
            Token lb = expect(Punct::LBrace, "to start the function body");
            if (!pushback_.empty()) error(lb, "internal: function body with pending tokens");
            Frame& fr = frames_.back();
            const auto& toks = sources_.file(fr.file).tokens;
            if (fr.pos < fr.end && toks[fr.pos].is(kw_internal)) {
                next();
                expect(Punct::LParen, "after 'internal'");
                f->internal = static_cast<int>(std::clamp(parseInteger(), -1LL, 1000LL));
                expect(Punct::RParen, "to close 'internal'");
                expect(Punct::RBrace, "to close the function body");
                return std::shared_ptr<const FunctionDef>(f);
            }
            if (fr.pos < fr.end && toks[fr.pos].is(kw_transform)) {
                Token tk = next();
                f->transform = *parseTransformBlock(tk);
                expect(Punct::RBrace, "to close the function body");
                return std::shared_ptr<const FunctionDef>(f);
            }
            if (fr.pos < fr.end && toks[fr.pos].kind == TokenKind::Keyword &&
                (toks[fr.pos].keyword == kw_pigment || toks[fr.pos].keyword == kw_unsupported)) {
                Token what = toks[fr.pos];
                skipBlock(lb);
                auto u = std::make_shared<Unsupported>();
                u->feature = "a function of a " + spelling(what);
                u->where = locationOf(what);
                return std::shared_ptr<const Unsupported>(u);
            }
            f->file = fr.file;
            f->begin = fr.pos;
            int depth = 1;
            std::size_t p = fr.pos;
            for (; p < fr.end; ++p) {
                if (toks[p].is(Punct::LBrace)) ++depth;
                if (toks[p].is(Punct::RBrace) && --depth == 0) break;
            }
            if (p >= fr.end) error(lb, "unclosed function body");
            f->end = p;
            // Bind the identifiers the body uses now, as POV-Ray compiles functions when declared.
            for (std::size_t i = f->begin; i < f->end; ++i) {
                const Token& b = toks[i];
                if (b.kind != TokenKind::Identifier) continue;
                if (std::find(f->params.begin(), f->params.end(), b.symbol) != f->params.end()) continue;
                auto sym = lookup(b.symbol);
                if (!sym) continue;
                if (auto* n = std::get_if<Numeric>(&sym->value)) f->captures[b.symbol] = *n;
            }
            fr.pos = p + 1;
            return std::shared_ptr<const FunctionDef>(f);
        }
        case kw_fog: // a declared fog is outside the supported set
        case kw_unsupported: {
            Token after = lookahead();
            auto u = std::make_shared<Unsupported>();
            u->feature = "a " + spelling(t);
            u->where = locationOf(t);
            if (after.is(Punct::LBrace)) {
                Token lb = next();
                skipBlock(lb);
                return std::shared_ptr<const Unsupported>(u);
            }
            error(t, "unsupported feature '" + spelling(t) + "'");
        }
        default: break;
        }
    }
    if (t.kind == TokenKind::String) return sources_.file(t.file).strings[t.symbol];
    if (t.kind == TokenKind::Identifier) {
        if (!functionArgs_.empty()) {
            unget(t);
            return parseNumeric();
        }
        auto sym = lookupChecked(t);
        const Value& v = sym->value;
        // A function's name alone ("#declare G = F;") is the function itself, as POV-Ray copies it.
        if (std::holds_alternative<std::shared_ptr<const FunctionDef>>(v) && !lookahead().is(Punct::LParen)) return v;
        if (std::holds_alternative<Numeric>(v) || std::holds_alternative<std::shared_ptr<const FunctionDef>>(v)) {
            unget(t);
            return parseNumeric();
        }
        if (auto* arr = std::get_if<std::shared_ptr<ArrayValue>>(&v)) {
            if (!lookahead().is(Punct::LBracket)) return copyArray(**arr); // arrays copy, deeply
            auto keep = *arr; // an index expression could redeclare the array
            Value e = arrayElement(t, keep);
            if (auto* n = std::get_if<Numeric>(&e)) {
                ExpressionParser p(*this);
                p.pendingPrimary = *n;
                return p.expression();
            }
            return e;
        }
        return v;
    }
    unget(t);
    return parseNumeric();
}

void Interpreter::includeFile(const Token& d) {
    Token nameAt = lookahead();
    std::string name = parseString();
    // chr(0) can still put a NUL into a computed name; a file system path ends at it.
    if (name.find('\0') != std::string::npos) error(nameAt, "the include file name contains a NUL character");
    namespace fs = std::filesystem;
    std::vector<std::string> searched;
    std::string found;
    auto tryDir = [&](const std::string& dir) {
        if (!found.empty()) return;
        fs::path p = dir.empty() ? fs::path(name) : fs::path(dir) / name;
        searched.push_back(dir.empty() ? "." : dir);
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) found = p.lexically_normal().string();
    };
    if (fs::path(name).is_absolute()) {
        std::error_code ec;
        if (fs::is_regular_file(name, ec)) found = name;
        searched.push_back("(absolute path)");
    } else {
        const SourceFile& current = sources_.file(frames_.back().file);
        tryDir(fs::path(current.path).parent_path().string());
        for (const auto& dir : options_.includeDirs) tryDir(dir);
        if (options_.standardIncludes) tryDir("/usr/share/povray-3.7/include");
    }
    if (found.empty()) {
        std::string list;
        for (const auto& s : searched) list += (list.empty() ? "" : ", ") + s;
        error(nameAt, "cannot find include file \"" + name + "\" (searched: " + list + ")");
    }
    if (includeDepth_ + 1 > options_.maxIncludeDepth)
        error(d, "#include nested deeper than " + std::to_string(options_.maxIncludeDepth) + " files");
    std::uint32_t index;
    try {
        index = sources_.load(found, found);
    } catch (const LexError& e) {
        lexFailure(e);
    }
    const SourceFile& f = sources_.file(index);
    Frame fr{Frame::File, index, 0, f.tokens.size() - 1, {}, d, true, 0, scopes_.depth()};
    scopes_.push(); // include files have their own #local table
    pushFrame(fr);
    ++includeDepth_;
}

void Interpreter::directiveVersion(const Token& d) {
    Token at = lookahead();
    double v = parseFloat();
    if (lookahead().is(Punct::Semicolon)) next();
    v = std::floor(v * 100.0 + 0.5) / 100.0;
    if (v > 3.7) error(at, "this scene requires POV-Ray version " + std::to_string(v).substr(0, 4) + " or later (pencil reads 3.7)");
    if (v < 1.0) error(at, "#version " + std::to_string(v) + " is out of range");
    languageVersion_ = v;
    versionSet_ = true;
    (void)d;
}

void Interpreter::directiveMessage(const Token& d) {
    std::string text = parseString();
    if (d.keyword == kw_debug) {
        messages() << text;
        messages().flush();
        if (!text.empty()) debugLineOpen_ = text.back() != '\n';
    } else if (d.keyword == kw_warning) {
        warning(d, text);
    } else {
        error(d, "#error: " + text);
    }
}

void Interpreter::directiveDefault(const Token& d) {
    expect(Punct::LBrace, "after #default");
    for (;;) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.is(kw_texture)) {
            auto tex = parseTexture(t);
            if (tex->value.layered()) error(t, "a default texture cannot be layered");
            defaultTexture_ = tex;
        } else if (t.is(kw_pigment)) {
            auto p = parsePigment(t);
            auto tex = std::make_shared<TextureItem>(*defaultTexture_);
            tex->value.pigment = p->value;
            tex->unsupported.insert(tex->unsupported.end(), p->unsupported.begin(), p->unsupported.end());
            defaultTexture_ = tex;
        } else if (t.is(kw_finish)) {
            auto tex = std::make_shared<TextureItem>(*defaultTexture_);
            auto f = parseFinish(t, &tex->value.finish);
            tex->value.finish = f->value;
            tex->unsupported.insert(tex->unsupported.end(), f->unsupported.begin(), f->unsupported.end());
            defaultTexture_ = tex;
        } else if (t.is(kw_normal)) {
            auto tex = std::make_shared<TextureItem>(*defaultTexture_);
            parseNormalInto(t, *tex);
            defaultTexture_ = tex;
        } else if (t.kind == TokenKind::Keyword && (outsidePigment(t.keyword) == kw_unsupported)) {
            unsupported(t, spelling(t) + " in #default");
            skipUnsupportedItem(t);
        } else {
            unexpected(t, "texture, pigment or finish in #default");
        }
    }
    (void)d;
}

} // namespace pencil::sdl
