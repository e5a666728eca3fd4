// Pattern pigments (POV-Ray 3.7's Parse_Pattern, Parse_Colour_Map, Parse_Blend_Map,
// Parse_Blend_List, Post_Pigment) and the sky_sphere (Parse_Skysphere), re-derived: a pattern
// keyword changes the kind of the pigment being parsed and keeps its modifiers; a pattern
// without a map takes the pattern's default map when the pigment is closed.
#include "ExpressionParser.h"

namespace pencil::sdl {

namespace {

void record(UnsupportedList& list, Interpreter& in, const Token& t, const std::string& what) {
    list.push_back(Unsupported{what, in.locationOf(t)});
}

// POV-Ray's default maps (pigment.cpp), by pattern.
std::vector<BlendEntry> defaultMap(Pigment::Kind kind) {
    auto c = [](double r, double g, double b) { return Colour{r, g, b, 0, 0}; };
    auto e = [](float v, Colour col) { return BlendEntry{v, col, nullptr}; };
    using K = Pigment::Kind;
    switch (kind) {
    case K::Bozo:
        return {e(0.4f, c(1, 1, 1)), e(0.4f, c(0, 1, 0)), e(0.6f, c(0, 1, 0)),
                e(0.6f, c(0, 0, 1)), e(0.8f, c(0, 0, 1)), e(0.8f, c(1, 0, 0))};
    case K::Wood: return {e(0.6f, c(0.666, 0.312, 0.2)), e(0.6f, c(0.4, 0.1333, 0.066))};
    case K::Agate:
        return {e(0.0f, c(1, 1, 1)),      e(0.5f, c(0.95, 0.75, 0.5)), e(0.5f, c(0.9, 0.7, 0.5)),
                e(0.6f, c(0.9, 0.7, 0.4)), e(0.6f, c(1, 0.7, 0.4)),    e(1.0f, c(0.6, 0.3, 0))};
    case K::Radial:
        return {e(0.0f, c(0, 1, 1)), e(0.333f, c(1, 1, 0)), e(0.666f, c(1, 0, 1)), e(1.0f, c(0, 1, 1))};
    case K::Marble: return {e(0.0f, c(0.9, 0.8, 0.8)), e(0.9f, c(0.9, 0.08, 0.08)), e(0.9f, c(0, 0, 0))};
    case K::Brick: return {e(0.0f, c(0.5, 0.5, 0.5)), e(1.0f, c(0.6, 0.15, 0.15))};
    case K::Hexagon: return {e(0.0f, c(0, 0, 1)), e(1.0f, c(0, 1, 0)), e(2.0f, c(1, 0, 0))};
    case K::Checker: return {e(0.0f, c(0, 0, 1)), e(1.0f, c(0, 1, 0))};
    default: return {e(0.0f, c(0, 0, 0)), e(1.0f, c(1, 1, 1))}; // Gray_Default_Map
    }
}

bool isColourKeyword(const Token& t) {
    if (t.kind != TokenKind::Keyword) return false;
    switch (t.keyword) {
    case kw_color: case kw_colour: case kw_rgb: case kw_rgbf: case kw_rgbt: case kw_rgbft: case kw_srgb:
    case kw_srgbf: case kw_srgbt: case kw_srgbft: case kw_red: case kw_green: case kw_blue: case kw_filter:
    case kw_transmit:
        return true;
    default: return false;
    }
}

// "color_map { M }" / "pigment_map { M }": a declared map of the same kind, then the '}'.
bool copyMapIdentifier(Interpreter& in, const Token& kw, bool pigments, BlendMapItem& m) {
    if (in.lookahead().kind != TokenKind::Identifier) return false;
    Token id = in.next();
    Value v = in.valueOf(id);
    auto* map = std::get_if<std::shared_ptr<const BlendMapItem>>(&v);
    if (!map || (*map)->value.pigments != pigments)
        in.error(id, std::string("expected a ") + (pigments ? "pigment_map" : "color_map") + " identifier, but '" +
                         in.spelling(id) + "' is " + typeName(v));
    m = **map;
    in.expect(Punct::RBrace, "to close", kw);
    return true;
}

double asFloat(double v) { return static_cast<float>(v); } // POV-Ray keeps these as SNGL

} // namespace

std::shared_ptr<const PigmentItem> Interpreter::parsePigment(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after", kw);
    auto p = std::make_shared<PigmentItem>();
    p->value = defaultTexture_->value.pigment;
    parsePigmentBody(kw, lb, Punct::RBrace, *p);
    return p;
}

void Interpreter::parsePigmentBody(const Token& kw, const Token& open, Punct close, PigmentItem& item) {
    auto skipRest = [&](const Token& from, Punct end) { skipBodyRest(kw, from, end); };
    bool first = true, copied = false; // copied: the item before this one was a pigment identifier
    for (;; first = false) {
        Token t = next();
        const bool afterCopy = copied;
        copied = false;
        if (t.is(close)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, open);
        Pigment& p = item.value;
        Transform tr;
        if (parseTransformModifier(t, tr)) {
            p.transform = p.transform.then(tr);
            continue;
        }
        if (first && t.kind == TokenKind::Identifier) {
            Value symValue = valueOf(t);
            if (auto* pig = std::get_if<std::shared_ptr<const PigmentItem>>(&symValue)) {
                item = **pig;
                copied = true;
                continue;
            }
        }
        // A colour first, or right after a pigment identifier (POV-Ray parses it fresh: the
        // pigment becomes that plain colour, whatever the identifier's pattern was).
        if ((first || afterCopy) && startsNumericValue(*this, t)) {
            unget(t);
            p = Pigment{};
            p.kind = Pigment::Kind::Solid;
            p.colour = parseColour();
            continue;
        }
        if (t.is(kw_quick_color) || t.is(kw_quick_colour)) {
            parseColour(); // only used by POV-Ray's quality settings below 6
            continue;
        }
        if (parsePatternItem(t, item)) continue;
        if (outsidePigment(t.keyword) == kw_unsupported && t.kind == TokenKind::Keyword) {
            record(item.unsupported, *this, t, spelling(t) + " in a pigment");
            skipRest(open, close);
            return;
        }
        if (t.is(kw_object)) { // the object pattern
            record(item.unsupported, *this, t, "object pattern in a pigment");
            skipRest(open, close);
            return;
        }
        if (t.is(kw_function)) {
            record(item.unsupported, *this, t, "function pattern in a pigment");
            skipRest(open, close);
            return;
        }
        if (t.is(kw_pigment)) {
            // pigment { pigment_id } written with the keyword; not supported
            record(item.unsupported, *this, t, "nested pigment");
            skipRest(open, close);
            return;
        }
        unexpected(t, "a colour, a pattern, a pattern modifier, a transform or '}' in the pigment");
    }
    if (item.value.kind == Pigment::Kind::Average && item.value.map.empty())
        error(kw, "an average pigment needs a pigment_map");
    finishPigment(item.value);
}

void Interpreter::finishPigment(Pigment& p) {
    if (p.kind == Pigment::Kind::Solid || !p.map.empty()) return;
    if (p.kind == Pigment::Kind::Checker) return; // its two colours are in checker[]
    p.map = defaultMap(p.kind);
    p.pigmentMap = false;
}

bool Interpreter::parsePatternItem(const Token& t, PigmentItem& item) {
    if (t.kind != TokenKind::Keyword) return false;
    Pigment& p = item.value;
    using K = Pigment::Kind;
    // A pattern keyword: the new kind, keeping the modifiers already given (Parse_Pattern).
    auto setKind = [&](K k) {
        if (p.kind == K::Solid) {
            Transform keep = p.transform;
            p = Pigment{};
            p.transform = keep;
            p.noiseGenerator = scene_.settings.noiseGenerator;
        }
        p.kind = k;
    };
    // The colours or pigments listed after checker, brick and hexagon (Parse_Blend_List).
    auto parseList = [&](int count) {
        std::vector<BlendEntry> entries = defaultMap(p.kind);
        bool pigments = lookahead().is(kw_pigment);
        for (int i = 0; i < count; ++i) {
            Token n = lookahead();
            if (pigments && n.is(kw_pigment)) {
                Token pk = next();
                auto sub = parsePigment(pk);
                item.unsupported.insert(item.unsupported.end(), sub->unsupported.begin(), sub->unsupported.end());
                entries[i] = BlendEntry{static_cast<float>(i), Colour{}, std::make_shared<Pigment>(sub->value)};
            } else if (!pigments && startsNumericValue(*this, n)) {
                entries[i].colour = parseColour();
            } else {
                break;
            }
            accept(Punct::Comma);
        }
        if (pigments) // entries not given are the default texture's pigment
            for (auto& e : entries)
                if (!e.pigment) e.pigment = std::make_shared<Pigment>(defaultTexture_->value.pigment);
        p.map = std::move(entries);
        p.pigmentMap = pigments;
        p.frequency = 0.0; // tiled patterns ignore frequency and phase
    };
    switch (t.keyword) {
    case kw_checker: {
        setKind(K::Checker);
        parseList(2);
        if (p.pigmentMap) {
            // a patterned pigment inside a checker cell is not (yet) handled by pencil mode's
            // checker cell proof; solid pigments are taken as their colours
            for (auto& e : p.map) {
                if (e.pigment->kind != K::Solid) record(item.unsupported, *this, t, "checker of patterned pigments");
                e.colour = e.pigment->colour;
                e.pigment.reset();
            }
            p.pigmentMap = false;
        }
        p.checker[0] = p.map[0].colour;
        p.checker[1] = p.map[1].colour;
        p.map.clear();
        return true;
    }
    case kw_brick:
        if (p.kind != K::Brick) {
            setKind(K::Brick);
            p.brickSize = Vec3(8.0, 3.0, 4.5);
            p.mortar = asFloat(0.5 - 2e-10);
        }
        parseList(2);
        return true;
    case kw_hexagon: setKind(K::Hexagon); parseList(3); return true;
    case kw_agate:
        setKind(K::Agate);
        if (!p.turbulence) p.turbulence = Turbulence{};
        p.agateTurbulence = 1.0;
        return true;
    case kw_bozo: setKind(K::Bozo); return true;
    case kw_spotted: setKind(K::Spotted); return true;
    case kw_granite: setKind(K::Granite); return true;
    case kw_leopard: setKind(K::Leopard); return true;
    case kw_onion: setKind(K::Onion); return true;
    case kw_radial: setKind(K::Radial); return true;
    case kw_marble: setKind(K::Marble); p.wave = Pigment::Wave::Triangle; return true;
    case kw_wood: setKind(K::Wood); p.wave = Pigment::Wave::Triangle; return true;
    case kw_gradient: {
        setKind(K::Gradient);
        Vec3 g = parseVector3();
        p.gradient = g.norm() > 0.0 ? Vec3(g / g.norm()) : g;
        return true;
    }
    case kw_wrinkles: setKind(K::Wrinkles); return true;
    case kw_dents: setKind(K::Dents); return true;
    case kw_bumps: setKind(K::Bumps); return true;
    case kw_planar: setKind(K::Planar); return true;
    case kw_spherical: setKind(K::Spherical); return true;
    case kw_cylindrical: setKind(K::Cylindrical); return true;
    case kw_boxed: setKind(K::Boxed); return true;
    case kw_average: setKind(K::Average); return true;
    case kw_crackle:
        setKind(K::Crackle);
        p.crackleForm = Vec3(-1.0, 1.0, 0.0);
        p.crackleMetric = 2.0;
        p.crackleOffset = 0.0;
        p.crackleSolid = false;
        return true;
    default: break;
    }
    if (p.kind == K::Solid) return false; // modifiers below belong to patterns
    switch (t.keyword) {
    case kw_color_map:
    case kw_colour_map: {
        if (p.kind == K::Checker || p.kind == K::Brick || p.kind == K::Hexagon)
            error(t, "cannot use color_map with this pattern type");
        auto m = parseColourMap(t);
        p.map = m->value.entries;
        p.pigmentMap = false;
        return true;
    }
    case kw_pigment_map: {
        if (p.kind == K::Checker || p.kind == K::Brick || p.kind == K::Hexagon)
            error(t, "cannot use pigment_map with this pattern type");
        auto m = parsePigmentMap(t, p.kind == K::Average);
        item.unsupported.insert(item.unsupported.end(), m->unsupported.begin(), m->unsupported.end());
        p.map = m->value.entries;
        p.pigmentMap = true;
        return true;
    }
    case kw_turbulence:
        if (!p.turbulence) p.turbulence = Turbulence{};
        p.turbulence->amount = parseVector3();
        return true;
    case kw_octaves: {
        if (!p.turbulence) p.turbulence = Turbulence{};
        double v = parseFloat();
        p.turbulence->octaves = static_cast<int>(std::clamp(v, 1.0, 10.0));
        return true;
    }
    case kw_omega:
        if (!p.turbulence) p.turbulence = Turbulence{};
        p.turbulence->omega = parseFloat();
        return true;
    case kw_lambda:
        if (!p.turbulence) p.turbulence = Turbulence{};
        p.turbulence->lambda = parseFloat();
        return true;
    case kw_frequency: p.frequency = asFloat(parseFloat()); return true;
    case kw_phase: p.phase = asFloat(parseFloat()); return true;
    case kw_ramp_wave: p.wave = Pigment::Wave::Ramp; return true;
    case kw_triangle_wave: p.wave = Pigment::Wave::Triangle; return true;
    case kw_sine_wave: p.wave = Pigment::Wave::Sine; return true;
    case kw_scallop_wave: p.wave = Pigment::Wave::Scallop; return true;
    case kw_cubic_wave: p.wave = Pigment::Wave::Cubic; return true;
    case kw_poly_wave:
        p.wave = Pigment::Wave::Poly;
        if (startsNumericValue(*this, lookahead())) p.exponent = asFloat(parseFloat());
        return true;
    case kw_noise_generator: {
        Token at = lookahead();
        double v = parseFloat();
        if (v < 0 || v > 3) error(at, "noise_generator must be 0, 1, 2 or 3");
        p.noiseGenerator = v >= 1 ? static_cast<int>(v) : scene_.settings.noiseGenerator;
        return true;
    }
    case kw_agate_turb:
        if (p.kind != K::Agate) error(t, "agate_turb is only for the agate pattern");
        p.agateTurbulence = asFloat(parseFloat());
        if (!p.turbulence) p.turbulence = Turbulence{};
        return true;
    case kw_brick_size:
        if (p.kind != K::Brick) error(t, "brick_size is only for the brick pattern");
        p.brickSize = parseVector3();
        return true;
    case kw_mortar:
        if (p.kind != K::Brick) error(t, "mortar is only for the brick pattern");
        p.mortar = asFloat(parseFloat() - 2e-10);
        return true;
    case kw_form:
        if (p.kind != K::Crackle) error(t, "form is only for the crackle pattern");
        p.crackleForm = parseVector3();
        return true;
    case kw_metric:
        if (p.kind != K::Crackle) error(t, "metric is only for the crackle pattern");
        p.crackleMetric = parseVector3().x();
        return true;
    case kw_offset:
        if (p.kind != K::Crackle) error(t, "offset is only for the crackle pattern");
        p.crackleOffset = parseFloat();
        return true;
    case kw_solid:
        if (p.kind != K::Crackle) error(t, "solid is only for the crackle pattern");
        p.crackleSolid = true;
        return true;
    default: return false;
    }
}

std::shared_ptr<const BlendMapItem> Interpreter::parseColourMap(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after", kw);
    auto m = std::make_shared<BlendMapItem>();
    if (copyMapIdentifier(*this, kw, false, *m)) return m;
    auto& entries = m->value.entries;
    for (;;) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        if (!t.is(Punct::LBracket)) unexpected(t, "'[' (a color_map entry) or '}'");
        if (entries.size() >= 256) error(t, "too many entries in the color_map (the maximum is 256)");
        BlendEntry e;
        e.value = static_cast<float>(parseFloat());
        accept(Punct::Comma);
        if (isColourKeyword(lookahead())) {
            e.colour = parseColour();
            entries.push_back(e);
        } else {
            Token at = lookahead();
            Numeric n = parseExpression();
            if (n.size == 1) {
                // old style: [from to colour c1 colour c2]
                BlendEntry e2;
                e2.value = static_cast<float>(n.v[0]);
                e.colour = parseColour();
                Token c = next();
                if (!c.is(kw_color) && !c.is(kw_colour)) unexpected(c, "'color' before the second colour");
                e2.colour = parseColour();
                entries.push_back(e);
                entries.push_back(e2);
            } else {
                if (n.size == 2) error(at, "expected a colour, found a 2-component vector");
                e.colour = toColour(n);
                entries.push_back(e);
            }
        }
        expect(Punct::RBracket, "to close the color_map entry");
    }
    if (entries.empty()) error(kw, "a color_map needs at least one entry");
    // POV-Ray drops an entry identical to the one before it.
    auto same = [](const BlendEntry& a, const BlendEntry& b) {
        return a.value == b.value && a.colour.red == b.colour.red && a.colour.green == b.colour.green &&
               a.colour.blue == b.colour.blue && a.colour.filter == b.colour.filter &&
               a.colour.transmit == b.colour.transmit;
    };
    entries.erase(std::unique(entries.begin(), entries.end(), same), entries.end());
    return m;
}

std::shared_ptr<const BlendMapItem> Interpreter::parsePigmentMap(const Token& kw, bool average) {
    Token lb = expect(Punct::LBrace, "after", kw);
    auto m = std::make_shared<BlendMapItem>();
    m->value.pigments = true;
    if (copyMapIdentifier(*this, kw, true, *m)) return m;
    for (;;) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        if (!t.is(Punct::LBracket)) unexpected(t, "'[' (a pigment_map entry) or '}'");
        if (m->value.entries.size() >= 256) error(t, "too many entries in the pigment_map (the maximum is 256)");
        BlendEntry e;
        // average's entries may leave out the weight (1)
        e.value = !average || (startsNumericValue(*this, lookahead()) && !isColourKeyword(lookahead()))
                      ? static_cast<float>(parseFloat())
                      : 1.0f;
        accept(Punct::Comma);
        // The entry is a pigment body (Parse_Pigment) closed by ']'.
        PigmentItem sub;
        sub.value = defaultTexture_->value.pigment;
        parsePigmentBody(kw, t, Punct::RBracket, sub);
        m->unsupported.insert(m->unsupported.end(), sub.unsupported.begin(), sub.unsupported.end());
        e.pigment = std::make_shared<Pigment>(sub.value);
        m->value.entries.push_back(e);
    }
    if (m->value.entries.empty()) error(kw, "a pigment_map needs at least one entry");
    return m;
}

std::shared_ptr<const SkySphereItem> Interpreter::parseSkySphereItem(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after", kw);
    auto s = std::make_shared<SkySphereItem>();
    bool first = true;
    for (;; first = false) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        if (first && t.kind == TokenKind::Identifier) {
            Value v = valueOf(t);
            auto* sky = std::get_if<std::shared_ptr<const SkySphereItem>>(&v);
            if (!sky) error(t, "expected a sky_sphere identifier, but '" + spelling(t) + "' is " + typeName(v));
            *s = **sky;
            continue;
        }
        Transform tr;
        if (parseTransformModifier(t, tr)) {
            s->value.transform = s->value.transform.then(tr);
            continue;
        }
        if (t.is(kw_pigment)) {
            auto p = parsePigment(t);
            s->value.pigments.push_back(p->value);
            s->unsupported.insert(s->unsupported.end(), p->unsupported.begin(), p->unsupported.end());
            continue;
        }
        if (t.is(kw_emission)) {
            s->value.emission = parseColour().rgb();
            continue;
        }
        unexpected(t, "pigment, emission, a transform or '}' in the sky_sphere");
    }
    if (s->value.pigments.empty()) error(kw, "empty sky_sphere (it needs a pigment)");
    return s;
}

void Interpreter::parseSkySphere(const Token& kw) {
    auto s = parseSkySphereItem(kw);
    reportUnsupported(s->unsupported, kw);
    scene_.settings.skySphere = s->value;
}

} // namespace pencil::sdl
