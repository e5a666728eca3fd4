// normal { } blocks (POV-Ray's Parse_Tnormal and the normal parts of Parse_Pattern), their
// slope_map and normal_map. Unsupported normal patterns are recorded, not reported, as in the
// other material blocks.
#include "ExpressionParser.h"

namespace pencil::sdl {

namespace {

void record(UnsupportedList& list, Interpreter& in, const Token& t, const std::string& what) {
    list.push_back(Unsupported{what, in.locationOf(t)});
}

// The keywords that name a pattern: a normal takes one, first.
bool namesPattern(Keyword k) {
    switch (k) {
    case kw_agate: case kw_bozo: case kw_brick: case kw_checker: case kw_crackle: case kw_gradient:
    case kw_granite: case kw_hexagon: case kw_leopard: case kw_marble: case kw_onion: case kw_radial:
    case kw_spotted: case kw_wood: case kw_wrinkles: case kw_dents: case kw_bumps: case kw_planar:
    case kw_spherical: case kw_cylindrical: case kw_boxed: case kw_average: case kw_ripples: case kw_waves:
    case kw_quilted:
        return true;
    default: return false;
    }
}

// Post_Tnormal: a normal_map's entries take no_bump_scale from the normal that holds them.
void propagateNoBumpScale(Normal& n) {
    if (!n.noBumpScale) return;
    for (Normal::MapEntry& e : n.normalMap) {
        if (e.normal->noBumpScale) continue;
        auto copy = std::make_shared<Normal>(*e.normal);
        copy->noBumpScale = true;
        propagateNoBumpScale(*copy);
        e.normal = std::move(copy);
    }
}

} // namespace

std::shared_ptr<const NormalItem> Interpreter::parseNormal(const Token& kw, const Normal* start) {
    Token lb = expect(Punct::LBrace, "after", kw);
    auto item = std::make_shared<NormalItem>();
    if (start) item->value = *start;
    else if (defaultTexture_->value.normal) item->value = *defaultTexture_->value.normal;
    parseNormalBody(kw, lb, Punct::RBrace, *item);
    return item;
}

void Interpreter::parseNormalInto(const Token& kw, TextureItem& tex) {
    auto n = parseNormal(kw, tex.value.normal.get());
    // (one with an unsupported part is left out, under --skip-unsupported)
    if (n->unsupported.empty()) tex.value.normal = std::make_shared<Normal>(n->value);
    tex.unsupported.insert(tex.unsupported.end(), n->unsupported.begin(), n->unsupported.end());
}

void Interpreter::parseNormalBody(const Token& kw, const Token& open, Punct close, NormalItem& item) {
    using K = Normal::Kind;
    using P = Pigment::Kind;
    Normal& n = item.value;
    auto skipRest = [&]() { skipBodyRest(kw, open, close); };
    // The entries of a slope_map or normal_map: '[' value [,] ... ']' each, one to 256 of them;
    // `entry` parses what follows the value (given the entry's '[').
    auto parseMap = [&](const Token& map, const std::string& name, auto&& entry) {
        Token lb = expect(Punct::LBrace, "after", map);
        std::size_t count = 0;
        for (;; ++count) {
            Token e = next();
            if (e.is(Punct::RBrace)) break;
            if (e.kind == TokenKind::EndOfInput) unclosed(e, map, lb);
            if (!e.is(Punct::LBracket)) unexpected(e, ("'[' (a " + name + " entry) or '}'").c_str());
            if (count >= 256) error(e, "too many entries in the " + name + " (the maximum is 256)");
            const float value = static_cast<float>(parseFloat());
            accept(Punct::Comma);
            entry(e, value);
        }
        if (count == 0) error(map, "a " + name + " needs at least one entry");
    };
    Token t = next();
    // [normal_id]
    if (t.kind == TokenKind::Identifier) {
        Value v = valueOf(t);
        auto* id = std::get_if<std::shared_ptr<const NormalItem>>(&v);
        if (!id) error(t, "expected a normal identifier, but '" + spelling(t) + "' is " + typeName(v));
        item = **id;
        t = next();
    }
    // [pattern]: a new kind keeps the modifiers given so far (Parse_Pattern).
    PigmentItem pattern;
    pattern.value = n.pattern;
    if (t.kind == TokenKind::Keyword && (namesPattern(t.keyword) || t.keyword == kw_unsupported)) {
        switch (t.keyword) {
        case kw_checker:
        case kw_brick:
        case kw_hexagon:
        case kw_average:
            record(item.unsupported, *this, t, spelling(t) + " normal");
            skipRest();
            return;
        case kw_unsupported:
            record(item.unsupported, *this, t, spelling(t) + " in a normal");
            skipRest();
            return;
        case kw_ripples:
        case kw_waves:
        case kw_quilted: {
            Pigment& p = pattern.value;
            if (p.kind == P::Solid) {
                Transform keep = p.transform;
                p = Pigment{};
                p.transform = keep;
                p.noiseGenerator = scene_.settings.noiseGenerator;
            }
            p.kind = t.is(kw_ripples) ? P::Ripples : t.is(kw_waves) ? P::Waves : P::Quilted;
            n.kind = t.is(kw_ripples) ? K::Ripples : t.is(kw_waves) ? K::Waves : K::Quilted;
            if (t.is(kw_quilted)) {
                n.control0 = n.control1 = 1.0f;
                p.frequency = 0.0;
            }
            break;
        }
        default:
            parsePatternItem(t, pattern);
            n.kind = t.is(kw_bumps)      ? K::Bumps
                     : t.is(kw_dents)    ? K::Dents
                     : t.is(kw_wrinkles) ? K::Wrinkles
                                         : K::Slope;
            break;
        }
        t = next();
    }
    // [amount]
    if (t.is(Punct::Comma)) t = next();
    if (startsNumericValue(*this, t)) {
        unget(t);
        n.amount = static_cast<float>(parseFloat());
        t = next();
    }
    for (;; t = next()) {
        if (t.is(close)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, open);
        Transform tr;
        if (parseTransformModifier(t, tr)) {
            pattern.value.transform = pattern.value.transform.then(tr);
            continue;
        }
        if (t.kind != TokenKind::Keyword) unexpected(t, "a normal modifier, a transform or '}'");
        switch (t.keyword) {
        case kw_bump_size: n.amount = static_cast<float>(parseFloat()); continue;
        case kw_accuracy: n.accuracy = static_cast<float>(parseFloat()); continue;
        case kw_no_bump_scale: n.noBumpScale = true; continue;
        case kw_control0:
        case kw_control1: {
            if (n.kind != K::Quilted) error(t, spelling(t) + " is only for the quilted pattern");
            (t.is(kw_control0) ? n.control0 : n.control1) = static_cast<float>(parseFloat());
            continue;
        }
        case kw_slope_map: {
            // (The normal-only patterns have no value to map: POV-Ray takes and ignores it.)
            n.slopeMap.clear();
            parseMap(t, "slope_map", [&](const Token&, float value) {
                Numeric v = parseExpression(); // <height, slope>; a float stands for both
                n.slopeMap.push_back(Normal::SlopeEntry{value, v.v[0], v.size == 1 ? v.v[0] : v.v[1]});
                expect(Punct::RBracket, "to close the slope_map entry");
            });
            continue;
        }
        case kw_normal_map: {
            if (n.kind == K::Ripples || n.kind == K::Waves || n.kind == K::Quilted) {
                record(item.unsupported, *this, t, "normal_map of ripples, waves or quilted");
                skipRest();
                return;
            }
            if (pattern.value.kind == P::Solid) error(t, "normal_map needs a pattern before it");
            n.normalMap.clear();
            parseMap(t, "normal_map", [&](const Token& open, float value) {
                // The entry is a normal body closed by ']', from the default texture's normal.
                NormalItem sub;
                if (defaultTexture_->value.normal) sub.value = *defaultTexture_->value.normal;
                parseNormalBody(t, open, Punct::RBracket, sub);
                auto& u = item.unsupported;
                u.insert(u.end(), sub.unsupported.begin(), sub.unsupported.end());
                n.normalMap.push_back(Normal::MapEntry{value, std::make_shared<Normal>(sub.value)});
            });
            n.kind = K::Map;
            continue;
        }
        case kw_color_map:
        case kw_colour_map:
        case kw_pigment_map: error(t, spelling(t) + " can only be used in a pigment");
        case kw_unsupported:
            record(item.unsupported, *this, t, spelling(t) + " in a normal");
            skipRest();
            return;
        default: break;
        }
        if (namesPattern(t.keyword)) unexpected(t, "a normal modifier (the pattern comes first in a normal)");
        if (parsePatternItem(t, pattern)) continue;
        unexpected(t, "a normal modifier, a transform or '}'");
    }
    if (pattern.value.kind == P::Solid) error(kw, "the normal has no pattern (bumps, ripples, granite, ...)");
    item.unsupported.insert(item.unsupported.end(), pattern.unsupported.begin(), pattern.unsupported.end());
    n.pattern = std::move(pattern.value);
    propagateNoBumpScale(n);
}

} // namespace pencil::sdl
