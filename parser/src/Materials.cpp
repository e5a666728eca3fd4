// texture, pigment, finish, interior and material blocks. Unsupported features inside them are
// recorded, not reported: a declaration in an include file may never be used, and the error
// belongs where a scene object uses it.
#include "ExpressionParser.h"

namespace pencil::sdl {

namespace {

bool startsNumeric(Interpreter& in, const Token& t) {
    switch (t.kind) {
    case TokenKind::Number: return true;
    case TokenKind::Punct:
        return t.is(Punct::LParen) || t.is(Punct::Less) || t.is(Punct::Minus) || t.is(Punct::Plus) ||
               t.is(Punct::Bang);
    case TokenKind::Identifier: {
        auto sym = in.lookup(t.symbol);
        if (!sym) return false;
        if (auto* arr = std::get_if<std::shared_ptr<ArrayValue>>(&sym->value)) {
            for (const auto& e : (*arr)->elements)
                if (!std::holds_alternative<std::monostate>(e)) return std::holds_alternative<Numeric>(e);
            return false;
        }
        return std::holds_alternative<Numeric>(sym->value) ||
               std::holds_alternative<std::shared_ptr<const FunctionDef>>(sym->value);
    }
    case TokenKind::Keyword:
        switch (t.keyword) {
        case kw_x: case kw_y: case kw_z: case kw_t: case kw_u: case kw_v: case kw_pi:
        case kw_true: case kw_false: case kw_on: case kw_off: case kw_yes: case kw_no: case kw_clock:
        case kw_clock_on: case kw_now: case kw_version: case kw_sqr:
        case kw_sin: case kw_cos: case kw_tan: case kw_asin: case kw_acos: case kw_atan: case kw_atan2:
        case kw_sqrt: case kw_pow: case kw_exp: case kw_log: case kw_ln: case kw_abs: case kw_min:
        case kw_max: case kw_mod: case kw_div: case kw_int: case kw_floor: case kw_ceil: case kw_radians:
        case kw_degrees: case kw_select: case kw_vlength: case kw_vnormalize: case kw_vdot: case kw_vcross:
        case kw_vrotate: case kw_vaxis_rotate: case kw_rand: case kw_seed: case kw_strlen: case kw_strcmp:
        case kw_val: case kw_asc: case kw_dimension_size: case kw_dimensions: case kw_defined:
        case kw_rgb: case kw_rgbf: case kw_rgbt: case kw_rgbft: case kw_srgb: case kw_srgbf: case kw_srgbt:
        case kw_srgbft: case kw_color: case kw_colour: case kw_red: case kw_green: case kw_blue:
        case kw_filter: case kw_transmit: case kw_min_extent: case kw_max_extent:
            return true;
        default: return false;
        }
    default: return false;
    }
}

} // namespace

bool startsNumericValue(Interpreter& in, const Token& t) { return startsNumeric(in, t); }

namespace {
// "finish { F_Id ... }": a block may start with an identifier of its own kind, copied first.
// Returns true when it did; any other identifier there is an error.
template <class T>
bool copyDeclared(Interpreter& in, const Token& t, bool first, std::shared_ptr<T>& item, const char* kindName) {
    if (!first || t.kind != TokenKind::Identifier) return false;
    Value v = in.valueOf(t);
    if (auto* id = std::get_if<std::shared_ptr<const T>>(&v)) {
        *item = **id;
        return true;
    }
    in.error(t, std::string("expected ") + kindName + " identifier, but '" + in.spelling(t) + "' is " + typeName(v));
}
} // namespace

void Interpreter::skipBlock(const Token& open) {
    int depth = 1;
    while (depth > 0) {
        Token t = next();
        if (t.kind == TokenKind::EndOfInput) error(open, "unclosed '{' (the matching '}' is missing)");
        if (t.is(Punct::LBrace)) ++depth;
        else if (t.is(Punct::RBrace)) --depth;
    }
}

void Interpreter::skipBodyRest(const Token& kw, const Token& open, Punct close) {
    if (close == Punct::RBrace) return skipBlock(open);
    for (int depth = 0;;) {
        Token t = next();
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, open);
        if (t.is(Punct::LBrace) || t.is(Punct::LBracket)) ++depth;
        else if ((t.is(Punct::RBrace) || t.is(Punct::RBracket)) && depth-- == 0) return;
    }
}

void Interpreter::skipUnsupportedItem(const Token& kw) {
    (void)kw;
    if (lookahead().is(Punct::LBrace)) {
        Token lb = next();
        skipBlock(lb);
        return;
    }
    // Keyword arguments without braces ("caustics 0.5", "area_light <1,0,0>, <0,0,1>, 4, 4"), the
    // commas between them optional as everywhere in POV-Ray ("area_light 400*x 400*y 4, 4").
    if (startsNumeric(*this, lookahead()) || isStringStart(lookahead())) {
        parseRValue(false);
        while (accept(Punct::Comma) || startsNumeric(*this, lookahead())) parseRValue(false);
    }
}

namespace {
void record(UnsupportedList& list, Interpreter& in, const Token& t, const std::string& what) {
    list.push_back(Unsupported{what, in.locationOf(t)});
}
} // namespace

std::shared_ptr<const FinishItem> Interpreter::parseFinish(const Token& kw, const Finish* start) {
    Token lb = expect(Punct::LBrace, "after", kw);
    auto f = std::make_shared<FinishItem>();
    f->value = start ? *start : defaultTexture_->value.finish;
    Finish& fin = f->value;
    bool first = true;
    for (;; first = false) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        if (copyDeclared(*this, t, first, f, "a finish")) continue;
        if (t.kind != TokenKind::Keyword) unexpected(t, "a finish item or '}'");
        switch (outsidePigment(t.keyword)) {
        case kw_ambient: fin.ambient = parseColour().rgb(); break;
        case kw_emission: fin.emission = parseColour().rgb(); break;
        case kw_diffuse:
            fin.diffuse = parseFloat();
            if (accept(Punct::Comma)) {
                parseFloat();
                record(f->unsupported, *this, t, "diffuse backside illumination");
            }
            break;
        case kw_brilliance: fin.brilliance = parseFloat(); break;
        case kw_phong: fin.phong = parseFloat(); break;
        case kw_phong_size: fin.phongSize = parseFloat(); break;
        case kw_specular: fin.specular = parseFloat(); break;
        case kw_roughness: {
            Token at = lookahead();
            fin.roughness = parseFloat();
            // POV-Ray takes 1 / roughness as the exponent, and a zero one as the exponent 0
            // (specular light wherever the half vector is in front), with a warning.
            if (fin.roughness == 0.0) warning(at, "zero roughness used");
            break;
        }
        case kw_metallic: fin.metallic = startsNumeric(*this, lookahead()) ? parseFloat() : 1.0; break;
        case kw_conserve_energy:
            fin.conserveEnergy = startsNumeric(*this, lookahead()) ? parseFloat() != 0.0 : true;
            break;
        case kw_reflection_exponent: fin.reflectionExponent = parseFloat(); break;
        case kw_reflection: {
            if (!lookahead().is(Punct::LBrace)) {
                Rgb c = parseColour().rgb();
                fin.reflectionMin = fin.reflectionMax = c;
                fin.reflectionFalloff = 1.0;
                break;
            }
            Token rb = next();
            bool second = false;
            if (startsNumeric(*this, lookahead())) {
                Rgb c1 = parseColour().rgb();
                fin.reflectionMin = fin.reflectionMax = c1;
                accept(Punct::Comma);
                if (startsNumeric(*this, lookahead())) {
                    fin.reflectionMax = parseColour().rgb();
                    second = true;
                }
            }
            for (;;) {
                Token m = next();
                if (m.is(Punct::RBrace)) break;
                if (m.is(kw_fresnel)) fin.fresnel = startsNumeric(*this, lookahead()) ? parseFloat() != 0.0 : true;
                else if (m.is(kw_falloff)) fin.reflectionFalloff = parseFloat();
                else if (m.is(kw_exponent)) fin.reflectionExponent = parseFloat();
                else if (m.is(kw_metallic))
                    fin.reflectionMetallic = startsNumeric(*this, lookahead()) ? parseFloat() : 1.0;
                else if (m.kind == TokenKind::Keyword && outsidePigment(m.keyword) == kw_unsupported) {
                    record(f->unsupported, *this, m, spelling(m) + " in reflection");
                    skipUnsupportedItem(m);
                } else
                    unexpected(m, "fresnel, falloff, exponent, metallic or '}' in reflection");
            }
            // fresnel with a single colour: that colour is the maximum, the minimum is 0.
            if (fin.fresnel && !second) fin.reflectionMin = Rgb::Zero();
            (void)rb;
            break;
        }
        case kw_unsupported:
            record(f->unsupported, *this, t, spelling(t) + " in a finish");
            skipUnsupportedItem(t);
            break;
        default: unexpected(t, "a finish item or '}'");
        }
    }
    (void)lb;
    return f;
}

std::shared_ptr<const InteriorItem> Interpreter::parseInterior(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after", kw);
    auto in = std::make_shared<InteriorItem>();
    Interior& i = in->value;
    bool first = true;
    for (;; first = false) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        if (copyDeclared(*this, t, first, in, "an interior")) continue;
        if (t.is(kw_ior)) {
            Token at = lookahead();
            i.ior = parseFloat();
            if (i.ior <= 0.0) error(at, "ior must be positive");
        } else if (t.is(kw_fade_distance)) {
            i.fadeDistance = parseFloat();
        } else if (t.is(kw_fade_power)) {
            i.fadePower = parseFloat();
        } else if (t.is(kw_fade_color) || t.is(kw_fade_colour)) {
            i.fadeColour = parseColour().rgb();
        } else if (t.kind == TokenKind::Keyword && outsidePigment(t.keyword) == kw_unsupported) {
            record(in->unsupported, *this, t, spelling(t) + " in an interior");
            skipUnsupportedItem(t);
        } else {
            unexpected(t, "ior, fade_distance, fade_power, fade_color or '}' in the interior");
        }
    }
    return in;
}

std::shared_ptr<const TextureItem> layerTextures(const TextureItem& top, std::shared_ptr<const TextureItem> under,
                                                 double version, const SourceLocation& where) {
    auto tex = std::make_shared<TextureItem>(top);
    // Up to version 3.1 POV-Ray turns the layers' filter into transmit.
    if (version <= 3.1 + 1e-9) tex->unsupported.push_back(Unsupported{"layered textures in a version 3.1 (or older) scene", where});
    if (under.use_count() == 1) {
        // Only this call holds it (an object's texture so far, replaced by the result): every
        // TextureItem is made non-const (make_shared<TextureItem>), so taking its parts is sound.
        // The result's layers below its top: top's own, then under's top, then under's own.
        TextureItem& owned = const_cast<TextureItem&>(*under);
        std::deque<TextureLayer> below = std::move(owned.value.below);
        below.push_front(TextureLayer{std::move(owned.value.pigment), std::move(owned.value.finish),
                                      std::move(owned.value.normal)});
        below.insert(below.begin(), tex->value.below.begin(), tex->value.below.end());
        tex->value.below = std::move(below);
        // The unsupported items in source order, the layers below (written first) before the
        // top's: the top's few appended to theirs, which moving theirs after the top's at every
        // layer made quadratic (20000 layers of a version 2.7 scene, each noting that layering
        // is unsupported there: 1.6 s, 12 s under the fuzzer's sanitizers).
        std::vector<Unsupported> notes = std::move(owned.unsupported);
        notes.insert(notes.end(), std::make_move_iterator(tex->unsupported.begin()),
                     std::make_move_iterator(tex->unsupported.end()));
        tex->unsupported = std::move(notes);
        return tex;
    }
    tex->value.below.push_back(TextureLayer{under->value.pigment, under->value.finish, under->value.normal});
    tex->value.below.insert(tex->value.below.end(), under->value.below.begin(), under->value.below.end());
    tex->unsupported.insert(tex->unsupported.begin(), under->unsupported.begin(), under->unsupported.end());
    return tex;
}

void transformTexture(Texture& texture, const Transform& t) {
    auto moved = [&](std::shared_ptr<const Normal>& n) {
        if (!n) return;
        auto m = std::make_shared<Normal>(*n);
        m->pattern.transform = m->pattern.transform.then(t);
        n = std::move(m);
    };
    texture.pigment.transform = texture.pigment.transform.then(t);
    moved(texture.normal);
    for (TextureLayer& l : texture.below) {
        l.pigment.transform = l.pigment.transform.then(t);
        moved(l.normal);
    }
}

std::shared_ptr<const TextureItem> Interpreter::parseTexture(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after", kw);
    auto tex = std::make_shared<TextureItem>(*defaultTexture_);
    bool first = true;
    for (;; first = false) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        Transform tr;
        if (parseTransformModifier(t, tr)) {
            transformTexture(tex->value, tr);
            continue;
        }
        if (copyDeclared(*this, t, first, tex, "a texture")) continue;
        if (t.is(kw_pigment)) {
            auto p = parsePigment(t);
            tex->value.pigment = p->value;
            tex->unsupported.insert(tex->unsupported.end(), p->unsupported.begin(), p->unsupported.end());
        } else if (t.is(kw_finish)) {
            auto f = parseFinish(t, &tex->value.finish);
            tex->value.finish = f->value;
            tex->unsupported.insert(tex->unsupported.end(), f->unsupported.begin(), f->unsupported.end());
        } else if (t.is(kw_normal)) {
            parseNormalInto(t, *tex);
        } else if (t.kind == TokenKind::Keyword && outsidePigment(t.keyword) == kw_unsupported) {
            record(tex->unsupported, *this, t, spelling(t) + " in a texture");
            skipUnsupportedItem(t);
        } else if (t.is(kw_checker) || t.is(kw_object)) {
            record(tex->unsupported, *this, t, t.is(kw_object) ? "texture patterns (object pattern of textures)"
                                                               : "texture patterns (checker of textures)");
            skipBlock(lb);
            return tex;
        } else {
            unexpected(t, "pigment, normal, finish, a transform or '}' in the texture");
        }
    }
    return tex;
}

std::shared_ptr<const MaterialItem> Interpreter::parseMaterial(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after", kw);
    auto m = std::make_shared<MaterialItem>();
    bool first = true;
    for (;; first = false) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        Transform tr;
        if (parseTransformModifier(t, tr)) {
            if (m->texture) {
                auto tex = std::make_shared<TextureItem>(*m->texture);
                transformTexture(tex->value, tr);
                m->texture = tex;
            }
            continue;
        }
        if (copyDeclared(*this, t, first, m, "a material")) continue;
        if (t.is(kw_texture)) {
            auto tex = parseTexture(t);
            m->texture =
                m->texture ? layerTextures(*tex, std::move(m->texture), languageVersion(), locationOf(t)) : tex;
        } else if (t.is(kw_interior)) {
            m->interior = parseInterior(t);
        } else if (t.kind == TokenKind::Keyword && outsidePigment(t.keyword) == kw_unsupported) {
            auto tex = std::make_shared<TextureItem>(m->texture ? *m->texture : *defaultTexture_);
            record(tex->unsupported, *this, t, spelling(t) + " in a material");
            m->texture = tex;
            skipUnsupportedItem(t);
        } else {
            unexpected(t, "texture, interior, a transform or '}' in the material");
        }
    }
    return m;
}

} // namespace pencil::sdl
