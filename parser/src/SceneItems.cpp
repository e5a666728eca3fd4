// Top-level scene statements: camera, light_source, background, fog, global_settings, objects;
// and the freezing of parse-time objects into the immutable Scene.
#include "ExpressionParser.h"

#include <algorithm>
#include <cmath>

namespace pencil::sdl {

bool startsNumericValue(Interpreter& in, const Token& t);

std::shared_ptr<const Camera> Interpreter::parseCamera(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after 'camera'");
    auto cam = std::make_shared<Camera>();
    cam->location = locationOf(kw);
    // POV-Ray parses every modifier first, then applies them in a fixed order.
    std::optional<Vec3> right, direction, up, sky, location, lookAt;
    std::optional<double> angle;
    Transform transforms;
    bool any = false;
    bool first = true;
    // POV-Ray reads the camera's type before its modifiers (Parse_Camera): a type keyword
    // after a modifier is a parse error there, and here; after a camera identifier only
    // transforms may follow.
    bool typeAllowed = true, copiedCamera = false;
    for (;; first = false) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        const bool typeHere = typeAllowed;
        typeAllowed = false;
        if (first && t.kind == TokenKind::Identifier) {
            Value symValue = valueOf(t);
            auto* c = std::get_if<std::shared_ptr<const Camera>>(&symValue);
            if (!c) error(t, "'" + spelling(t) + "' is " + typeName(symValue) + ", not a camera");
            *cam = **c;
            copiedCamera = true;
            continue;
        }
        Transform tr;
        if (parseTransformModifier(t, tr)) {
            transforms = transforms.then(tr);
            any = true;
            continue;
        }
        if (t.kind != TokenKind::Keyword) unexpected(t, "a camera modifier or '}'");
        if (copiedCamera) unexpected(t, "a transform or '}' after a camera identifier");
        using P = Camera::Projection;
        const Keyword type = outsidePigment(t.keyword);
        const bool isType = t.keyword == kw_spherical || type == kw_perspective || type == kw_orthographic ||
                            type == kw_fisheye || type == kw_ultra_wide_angle || type == kw_omnimax ||
                            type == kw_panoramic || type == kw_cylinder;
        if (isType) {
            if (!typeHere) error(t, "the camera type '" + spelling(t) + "' must come first in the camera, before its modifiers");
            typeAllowed = true; // several in a row are taken, the last one counting
        }
        if (t.keyword == kw_spherical) { // a pattern word elsewhere
            cam->projection = P::Spherical;
            any = true;
            continue;
        }
        switch (outsidePigment(t.keyword)) {
        case kw_perspective: cam->projection = P::Perspective; break;
        case kw_orthographic: cam->projection = P::Orthographic; break;
        case kw_fisheye: cam->projection = P::Fisheye; break;
        case kw_ultra_wide_angle: cam->projection = P::UltraWideAngle; break;
        case kw_omnimax: cam->projection = P::Omnimax; break;
        case kw_panoramic: cam->projection = P::Panoramic; break;
        case kw_cylinder: {
            Token at = lookahead();
            const int type = static_cast<int>(parseFloat());
            if (type < 1 || type > 4) error(at, "cylinder camera type must be 1, 2, 3 or 4");
            cam->projection = type == 1 ? P::Cylinder1 : type == 2 ? P::Cylinder2 : type == 3 ? P::Cylinder3 : P::Cylinder4;
            break;
        }
        case kw_location: location = parseVector3(); break;
        case kw_look_at: lookAt = parseVector3(); break;
        case kw_direction: direction = parseVector3(); break;
        case kw_up: up = parseVector3(); break;
        case kw_right: right = parseVector3(); break;
        case kw_sky: sky = parseVector3(); break;
        case kw_angle: {
            Token at = lookahead();
            const bool ortho = cam->orthographic();
            // An orthographic camera's angle is optional (POV-Ray's Allow_Float(0.0)).
            if (ortho && !startsNumericValue(*this, at)) {
                angle = 0.0;
                break;
            }
            if (cam->projection == P::Spherical) { // angle H [, V], V defaulting to H / 2
                cam->hAngle = parseFloat();
                if (cam->hAngle < 0.0) error(at, "spherical camera angles cannot be negative");
                accept(Punct::Comma);
                cam->vAngle = startsNumericValue(*this, lookahead()) ? parseFloat() : 0.5 * cam->hAngle;
                if (cam->vAngle < 0.0) error(at, "spherical camera angles cannot be negative");
                break;
            }
            angle = parseFloat();
            if (cam->projection != P::Perspective && !ortho) {
                if (*angle < 0.0) error(at, "camera angle cannot be negative");
                break;
            }
            if (ortho ? (*angle < 0.0 || *angle >= 180.0) : (*angle <= 0.0 || *angle >= 180.0))
                error(at, std::string(ortho ? "orthographic" : "perspective") + " camera angle must lie in " +
                              (ortho ? "[0, 180)" : "(0, 180)"));
            break;
        }
        case kw_unsupported:
            unsupported(t, spelling(t) + " camera");
            skipUnsupportedItem(t);
            break;
        default: unexpected(t, "a camera modifier or '}'");
        }
        any = true;
    }
    (void)any;
    if (right) cam->right = *right;
    if (direction) cam->direction = *direction;
    // The angle sizes the direction of a perspective or orthographic camera; the others use it
    // as their field of view when tracing.
    const bool pinholeLike = cam->projection == Camera::Projection::Perspective || cam->orthographic();
    if (angle && !pinholeLike) cam->angle = *angle;
    if (angle && pinholeLike && *angle > 0.0) {
        double len = cam->right.norm() / (2.0 * std::tan(*angle * M_PI / 360.0));
        cam->direction = cam->direction.normalized() * len;
    }
    if (up) cam->up = *up;
    if (sky) cam->sky = *sky;
    if (location) cam->position = *location;
    if (lookAt) {
        double dl = cam->direction.norm(), ul = cam->up.norm(), rl = cam->right.norm();
        double handed = cam->up.cross(cam->direction).dot(cam->right);
        Vec3 d = *lookAt - cam->position;
        // POV-Ray 3.7 refuses a look_at within 1e-5 of the location (squared length under its
        // EPSILON, 1e-10), where the direction could not be normalised reliably.
        if (!(d.squaredNorm() >= 1e-10))
            error(kw, "camera location and look_at must be different (they are closer than 1e-5)");
        d.normalize();
        Vec3 r = cam->sky.cross(d);
        if (r.norm() < 1e-10) {
            warning(kw, "camera looks along its sky vector; keeping the previous right vector");
            r = cam->right.normalized();
        } else {
            r.normalize();
        }
        Vec3 u = d.cross(r);
        cam->direction = d * dl;
        cam->right = r * (handed > 0 ? rl : -rl);
        cam->up = u * ul;
        cam->lookAt = *lookAt;
    }
    // POV-Ray sizes an orthographic view to cover what the perspective one would at the
    // look_at distance, unless up or right were given without an angle.
    if (cam->orthographic() && ((!up && !right) || angle)) {
        double k1 = (cam->lookAt - cam->position).norm(), k2 = cam->direction.norm();
        if (k1 > 1e-10 && k2 > 1e-10) {
            cam->right *= k1 / k2;
            cam->up *= k1 / k2;
        }
    }
    if (!transforms.isIdentity()) {
        cam->position = transforms.point(cam->position);
        cam->direction = transforms.vector(cam->direction);
        cam->up = transforms.vector(cam->up);
        cam->right = transforms.vector(cam->right);
        cam->sky = transforms.vector(cam->sky);
    }
    return cam;
}

std::shared_ptr<const LightItem> Interpreter::parseLight(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after 'light_source'");
    auto item = std::make_shared<LightItem>();
    LightSource& l = item->light;
    l.location = locationOf(kw);
    Token first = next();
    bool fromId = false;
    if (first.kind == TokenKind::Identifier) {
        Value symValue = valueOf(first);
        if (auto* li = std::get_if<std::shared_ptr<const LightItem>>(&symValue)) {
            *item = **li;
            fromId = true;
        }
    }
    if (!fromId) {
        unget(first);
        l.position = parseVector3();
        accept(Punct::Comma);
        l.colour = parseColour().rgb();
    }
    bool cylinderLight = false; // the last type keyword was `cylinder` (not supported)
    for (;;) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        Transform tr;
        if (parseTransformModifier(t, tr)) {
            l.position = tr.point(l.position);
            l.pointAt = tr.point(l.pointAt);
            if (item->looksLike) transformObject(item->looksLike, tr);
            continue;
        }
        if (t.kind != TokenKind::Keyword) unexpected(t, "a light_source modifier or '}'");
        if (fromId) { // POV-Ray takes only transforms and a colour after a light identifier
            switch (outsidePigment(t.keyword)) {
            case kw_color: case kw_colour: case kw_rgb: case kw_rgbf: case kw_rgbt: case kw_rgbft: case kw_srgb: break;
            default: unexpected(t, "a transform, a colour or '}' after a light_source identifier");
            }
        }
        if (t.is(kw_looks_like)) {
            // One object, moved to where the light is now; it casts no shadows (POV-Ray's
            // Parse_Light_Source). Modifiers after it inside the braces would apply after that
            // move in POV-Ray: not supported.
            if (item->looksLike) error(t, "only one looks_like per light_source");
            Token open = expect(Punct::LBrace, "after 'looks_like'");
            Token c = next();
            std::shared_ptr<ObjectNode> node;
            if (isObjectStart(c)) {
                node = parseObject(c);
            } else if (c.kind == TokenKind::Identifier) {
                Value v = valueOf(c);
                auto* o = std::get_if<std::shared_ptr<const ObjectNode>>(&v);
                if (!o) error(c, "'" + spelling(c) + "' is " + typeName(v) + ", not an object");
                node = std::make_shared<ObjectNode>(**o);
            } else {
                unexpected(c, "an object in looks_like");
            }
            if (!accept(Punct::RBrace)) {
                item->unsupported.push_back(Unsupported{"modifiers after the object in looks_like", locationOf(lookahead())});
                skipBlock(open);
            }
            if (node) {
                node->object.noShadow = true;
                transformObject(node, Transform::translation(l.position));
                item->looksLike = node;
                item->looksLikeAt = t;
            }
            continue;
        }
        switch (outsidePigment(t.keyword)) {
        case kw_color:
        case kw_colour:
        case kw_rgb:
        case kw_rgbf:
        case kw_rgbt:
        case kw_rgbft:
        case kw_srgb:
            unget(t);
            l.colour = parseColour().rgb();
            break;
        // POV-Ray keeps one light type, the last keyword's (Parse_Light_Source): `shadowless`
        // makes a fill light, which a later `spotlight` turns back into a spotlight (casting
        // shadows again, its cone reset to the defaults); a fill light has no spot cone.
        case kw_spotlight:
            cylinderLight = false;
            l.spotlight = true;
            l.shadowless = false;
            l.radius = LightSource{}.radius;
            l.falloff = LightSource{}.falloff;
            l.tightness = LightSource{}.tightness;
            break;
        case kw_parallel: l.parallel = true; break;
        case kw_shadowless:
            cylinderLight = false;
            l.shadowless = true;
            l.spotlight = false;
            break;
        case kw_point_at:
            if (!l.spotlight && !l.parallel && !cylinderLight) error(t, "'point_at' cannot be used with a standard light source (only after spotlight or parallel)");
            l.pointAt = parseVector3();
            break;
        case kw_radius:
        case kw_falloff:
        case kw_tightness: {
            if (!l.spotlight && !cylinderLight) error(t, "'" + spelling(t) + "' cannot be used with a standard light source (only after spotlight)");
            const double v = parseFloat();
            (t.is(kw_radius) ? l.radius : t.is(kw_falloff) ? l.falloff : l.tightness) = v;
            break;
        }
        case kw_fade_distance: l.fadeDistance = parseFloat(); break;
        case kw_fade_power: l.fadePower = parseFloat(); break;
        case kw_cylinder: { // a light type with an axis, like spotlight (then reported as unsupported)
            item->unsupported.push_back(Unsupported{"cylinder light_source", locationOf(t)});
            cylinderLight = true;
            break;
        }
        case kw_unsupported:
            item->unsupported.push_back(Unsupported{spelling(t) + " in a light_source", locationOf(t)});
            skipUnsupportedItem(t);
            break;
        default: unexpected(t, "a light_source modifier or '}'");
        }
    }
    return item;
}

void Interpreter::parseGlobalSettings(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after 'global_settings'");
    Settings& s = scene_.settings;
    for (;;) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        if (t.kind != TokenKind::Keyword) unexpected(t, "a global setting or '}'");
        switch (outsidePigment(t.keyword)) {
        case kw_assumed_gamma: {
            Token at = lookahead();
            double g = parseFloat();
            if (g <= 0.0) error(at, "assumed_gamma must be positive");
            s.assumedGamma = g;
            break;
        }
        case kw_max_trace_level: {
            // POV-Ray truncates to a whole number, takes anything under 1 as 1 and caps it at
            // 256 with a warning.
            Token at = lookahead();
            double v = parseFloat();
            if (!(v <= 256.0)) {
                warning(at, "the largest max_trace_level is 256; 256 is used");
                v = 256.0;
            }
            s.maxTraceLevel = std::max(1, static_cast<int>(v));
            break;
        }
        case kw_adc_bailout: {
            Token at = lookahead();
            s.adcBailout = parseFloat();
            if (s.adcBailout < 0.0) error(at, "adc_bailout must not be negative");
            break;
        }
        case kw_ambient_light: s.ambientLight = parseColour().rgb(); break;
        case kw_charset: {
            Token c = next();
            if (!c.is(kw_ascii) && !c.is(kw_utf8) && !c.is(kw_sys)) unexpected(c, "ascii, utf8 or sys");
            // How text objects read their strings (String_To_UCS2); sys is UTF-8 on Linux.
            stringEncoding_ = c.is(kw_ascii) ? 0 : c.is(kw_utf8) ? 1 : 2;
            break;
        }
        case kw_noise_generator: {
            Token at = lookahead();
            double v = parseFloat();
            if (v < 1 || v > 3) error(at, "noise_generator must be 1, 2 or 3");
            s.noiseGenerator = static_cast<int>(v);
            break;
        }
        case kw_number_of_waves: {
            // (int) of the value; under 1 POV-Ray warns and takes 1. Capped at a million sources:
            // each is summed at every hit of a ripples or waves normal.
            double v = parseFloat();
            if (!(v >= 1.0)) warning(t, "number_of_waves must be greater than 0; 1 is used");
            s.numberOfWaves = v >= 1.0 ? static_cast<int>(std::min(v, 1e6)) : 1;
            break;
        }
        case kw_unsupported: {
            std::string name = spelling(t);
            // Settings that change nothing for the supported feature set.
            if (name == "max_intersections" || name == "irid_wavelength" ||
                name == "hf_gray_16") {
                skipUnsupportedItem(t);
                break;
            }
            unsupported(t, name);
            skipUnsupportedItem(t);
            break;
        }
        default: unexpected(t, "a global setting or '}'");
        }
    }
    (void)kw;
}

void Interpreter::parseBackground(const Token& kw) {
    expect(Punct::LBrace, "after 'background'");
    scene_.settings.background = parseColour();
    expect(Punct::RBrace, "to close 'background'");
    (void)kw;
}

void Interpreter::parseFog(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after 'fog'");
    Fog fog;
    fog.location = locationOf(kw);
    auto turbulence = [&fog]() -> Turbulence& {
        if (!fog.turbulence) fog.turbulence = Turbulence{};
        return *fog.turbulence;
    };
    for (;;) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        Transform tr;
        if (parseTransformModifier(t, tr)) {
            // Only the up vector turns; POV-Ray ignores a translation (with a warning).
            if (t.is(kw_translate)) warning(t, "a fog's up vector can't be translated");
            fog.up = tr.vector(fog.up);
            continue;
        }
        // A colour (a colour word or a declared colour) or, for old scenes, a bare distance.
        bool colourId = false;
        if (t.kind == TokenKind::Identifier)
            if (auto sym = lookup(t.symbol))
                if (auto* n = std::get_if<Numeric>(&sym->value)) colourId = n->colour;
        if (colourId || (t.kind == TokenKind::Keyword &&
                         (t.is(kw_color) || t.is(kw_colour) || t.is(kw_rgb) || t.is(kw_rgbf) || t.is(kw_rgbt) ||
                          t.is(kw_rgbft) || t.is(kw_srgb) || t.is(kw_srgbf) || t.is(kw_srgbt) || t.is(kw_srgbft) ||
                          t.is(kw_red) || t.is(kw_green) || t.is(kw_blue) || t.is(kw_filter) || t.is(kw_transmit)))) {
            unget(t);
            fog.colour = parseColour();
            continue;
        }
        if (t.kind != TokenKind::Keyword || t.is(kw_x) || t.is(kw_y) || t.is(kw_z)) {
            if (!startsNumericValue(*this, t)) unexpected(t, "a fog modifier or '}'");
            unget(t);
            fog.distance = parseFloat();
            continue;
        }
        switch (t.keyword) { // the turbulence words are pattern words: no outsidePigment here
        case kw_distance: fog.distance = parseFloat(); break;
        case kw_fog_type: {
            Token at = lookahead();
            fog.type = static_cast<int>(parseFloat());
            if (fog.type < 1 || fog.type > 2) warning(at, "unknown fog type (a constant fog is used)");
            break;
        }
        case kw_fog_alt: fog.alt = parseFloat(); break;
        case kw_fog_offset: fog.offset = parseFloat(); break;
        case kw_turb_depth: fog.turbDepth = parseFloat(); break;
        case kw_up: fog.up = parseVector3(); break;
        case kw_turbulence: turbulence().amount = parseVector3(); break;
        case kw_octaves: turbulence().octaves = std::clamp(static_cast<int>(parseFloat()), 1, 10); break;
        case kw_omega: turbulence().omega = parseFloat(); break;
        case kw_lambda: turbulence().lambda = parseFloat(); break;
        default:
            if (startsNumericValue(*this, t)) {
                unget(t);
                fog.distance = parseFloat();
                break;
            }
            unexpected(t, "a fog modifier or '}'");
        }
    }
    fog.up.normalize();
    scene_.settings.fogs.push_back(fog);
}

void Interpreter::collectUnsupported(const ObjectNode& node, UnsupportedList& out) const {
    out.insert(out.end(), node.unsupported.begin(), node.unsupported.end());
    if (node.texture) out.insert(out.end(), node.texture->unsupported.begin(), node.texture->unsupported.end());
    if (node.interior) out.insert(out.end(), node.interior->unsupported.begin(), node.interior->unsupported.end());
    if (node.light) out.insert(out.end(), node.light->unsupported.begin(), node.light->unsupported.end());
    for (const auto& c : node.children) collectUnsupported(*c, out);
    for (const auto& c : node.clippedBy) collectUnsupported(*c, out);
    for (const auto& c : node.boundedBy) collectUnsupported(*c, out);
}

// Reports features outside the supported set at the place that uses them. Returns true when
// the item can be kept (in --skip-unsupported mode the features are left out with a warning).
bool Interpreter::reportUnsupported(const UnsupportedList& list, const Token& usedAt) {
    if (list.empty()) return true;
    SourceLocation use = locationOf(usedAt);
    for (const auto& u : list) {
        std::string msg = "unsupported feature '" + u.feature + "'";
        if (!options_.skipUnsupported) {
            if (u.where.file == use.file) error(u.where, msg + " (use --skip-unsupported to leave it out)");
            error(usedAt, msg + ", declared at " + u.where.str() + " (use --skip-unsupported to leave it out)");
        }
        warning(u.where, msg + " left out");
    }
    return true;
}

std::shared_ptr<const Object> Interpreter::freeze(const ObjectNode& node,
                                                  const std::shared_ptr<const Texture>& inherited,
                                                  const std::shared_ptr<const Interior>& inheritedInterior,
                                                  const std::shared_ptr<const Texture>& inheritedInteriorTexture) {
    if (++objectsFrozen_ > options_.maxObjects)
        error(node.object.location, "the scene has more than " + std::to_string(options_.maxObjects) +
                                        " objects (raise the limit with --max-objects)");
    auto o = std::make_shared<Object>(node.object);
    o->texture = node.texture ? std::make_shared<const Texture>(node.texture->value) : inherited;
    o->interiorTexture =
        node.interiorTexture ? std::make_shared<const Texture>(node.interiorTexture->value) : inheritedInteriorTexture;
    o->interior = node.interior ? std::make_shared<const Interior>(node.interior->value) : inheritedInterior;
    for (const auto& c : node.children)
        if (!c->light) o->children.push_back(freeze(*c, o->texture, o->interior, o->interiorTexture));
    for (const auto& c : node.clippedBy) o->clippedBy.push_back(freeze(*c, o->texture, o->interior));
    for (const auto& c : node.boundedBy) o->boundedBy.push_back(freeze(*c, o->texture, o->interior));
    return o;
}

void Interpreter::collectLights(const ObjectNode& node) {
    if (node.light) {
        scene_.lights.push_back(node.light->light);
        if (node.light->looksLike) addTopLevelObject(node.light->looksLike, node.light->looksLikeAt);
    }
    for (const auto& c : node.children) collectLights(*c);
}

void Interpreter::addTopLevelObject(const std::shared_ptr<ObjectNode>& node, const Token& at) {
    if (!node) return;
    UnsupportedList list;
    collectUnsupported(*node, list);
    reportUnsupported(list, at);
    collectLights(*node);
    if (node->light && node->children.empty()) return; // object { Light }
    // Link_To_Frame: the bounding objects of an object cheap to intersect go, their box stays
    // (CSG, quadrics without a clip to bound them, and quartics keep the objects).
    std::shared_ptr<ObjectNode> placed = node;
    if (!node->boundedBy.empty()) {
        const Object& o = node->object;
        const bool keeps = std::holds_alternative<CsgShape>(o.shape) || std::holds_alternative<PolyShape>(o.shape) ||
                           std::holds_alternative<TextShape>(o.shape) || // a CSG union of glyphs in POV-Ray
                          
                           (o.kind == ObjectKind::Quadric && node->clippedBy.empty());
        if (!keeps) {
            warnOnce(node->boundedAt, "bounded_by: only its bounding box is used on an object this cheap to "
                                      "intersect (POV-Ray removes the bounding object)");
            placed = std::make_shared<ObjectNode>(*node);
            placed->object.boundShapesTested = false;
        }
    }
    auto defaultTex = std::make_shared<const Texture>(defaultTexture_->value);
    // Each top-level object gets an interior of its own, as in POV-Ray: the refraction stack
    // tells objects apart by their interiors.
    auto defaultInterior = std::make_shared<const Interior>();
    scene_.objects.push_back(freeze(*placed, defaultTex, defaultInterior));
}

void Interpreter::parseStatement(const Token& t) {
    if (isObjectStart(t)) {
        addTopLevelObject(parseObject(t), t);
        return;
    }
    if (t.is(kw_sky_sphere)) {
        parseSkySphere(t);
        return;
    }
    if (t.kind == TokenKind::Keyword) {
        switch (outsidePigment(t.keyword)) {
        case kw_camera: {
            auto cam = parseCamera(t);
            scene_.camera = *cam;
            return;
        }
        case kw_light_source: {
            auto l = parseLight(t);
            reportUnsupported(l->unsupported, t);
            scene_.lights.push_back(l->light);
            if (l->looksLike) addTopLevelObject(l->looksLike, t);
            return;
        }
        case kw_background: parseBackground(t); return;
        case kw_default: directiveDefault(t); return; // POV-Ray takes "default { ... }" without '#' too
        case kw_fog: parseFog(t); return;
        case kw_global_settings: parseGlobalSettings(t); return;
        case kw_unsupported:
            unsupported(t, spelling(t));
            skipUnsupportedItem(t);
            return;
        default: break;
        }
    }
    if (t.is(Punct::Semicolon)) return; // a stray ';' after a declaration is harmless
    if (t.kind == TokenKind::Identifier) {
        auto sym = lookup(t.symbol);
        if (!sym) unexpected(t, "a scene item");
        error(t, "'" + spelling(t) + "' is " + typeName(sym->value) +
                     "; a scene item is expected here (use object { " + spelling(t) + " } for objects)");
    }
    unexpected(t, "a scene item (object, camera, light_source, background, global_settings or a directive)");
}

} // namespace pencil::sdl
