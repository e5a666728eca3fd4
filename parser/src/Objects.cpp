// Object statements: primitives, CSG, object { Id }, their modifiers and transforms.
#include "ExpressionParser.h"
#include "ObjectBounds.h"

#include <cmath>

namespace pencil::sdl {

bool startsNumericValue(Interpreter& in, const Token& t);

namespace {

// A copy that shares its children: object { Id } is cheap even for deep trees. Children are
// copied only when a transform has to change them (copy on write, see transformNode).
std::shared_ptr<ObjectNode> cloneNode(const ObjectNode& n) { return std::make_shared<ObjectNode>(n); }

void ensureUnique(std::shared_ptr<ObjectNode>& p) {
    if (p.use_count() > 1) p = std::make_shared<ObjectNode>(*p);
}

// Applies a transform after everything the object already has: shape, attached textures
// (their patterns move with the object), children and clipping objects.
void transformNode(ObjectNode& n, const Transform& t) {
    n.object.transform = n.object.transform.then(t);
    for (auto* texture : {&n.texture, &n.interiorTexture})
        if (*texture) {
            auto tex = std::make_shared<TextureItem>(**texture);
            transformTexture(tex->value, t);
            *texture = tex;
        }
    if (n.light) {
        auto l = std::make_shared<LightItem>(*n.light);
        l->light.position = t.point(l->light.position);
        l->light.pointAt = t.point(l->light.pointAt);
        if (l->looksLike) transformObject(l->looksLike, t);
        n.light = l;
    }
    for (auto& child : n.children) {
        ensureUnique(child);
        transformNode(*child, t);
    }
    // Linked bounds and clips are the same nodes (transformed once, as clips).
    const bool linked = !n.boundedBy.empty() && n.boundedBy == n.clippedBy;
    for (auto& clip : n.clippedBy) {
        ensureUnique(clip);
        transformNode(*clip, t);
    }
    if (linked) {
        n.boundedBy = n.clippedBy;
    } else {
        for (auto& bound : n.boundedBy) {
            ensureUnique(bound);
            transformNode(*bound, t);
        }
    }
}

ObjectKind kindOf(Keyword k) {
    switch (k) {
    case kw_sphere: return ObjectKind::Sphere;
    case kw_plane: return ObjectKind::Plane;
    case kw_box: return ObjectKind::Box;
    case kw_cylinder: return ObjectKind::Cylinder;
    case kw_cone: return ObjectKind::Cone;
    case kw_quadric: return ObjectKind::Quadric;
    case kw_torus: return ObjectKind::Torus;
    case kw_text: return ObjectKind::Text;
    case kw_disc: return ObjectKind::Disc;
    case kw_cubic:
    case kw_quartic:
    case kw_poly: return ObjectKind::Poly;
    case kw_union: return ObjectKind::Union;
    case kw_merge: return ObjectKind::Merge;
    case kw_intersection: return ObjectKind::Intersection;
    default: return ObjectKind::Difference;
    }
}

bool isCsg(ObjectKind k) {
    return k == ObjectKind::Union || k == ObjectKind::Merge || k == ObjectKind::Intersection ||
           k == ObjectKind::Difference;
}

} // namespace

void transformObject(std::shared_ptr<ObjectNode>& node, const Transform& t) {
    ensureUnique(node);
    transformNode(*node, t);
}

bool Interpreter::parseTransformModifier(const Token& t, Transform& out) {
    if (t.kind != TokenKind::Keyword) return false;
    switch (t.keyword) {
    case kw_translate: out = Transform::translation(parseVector3()); return true;
    case kw_rotate: out = Transform::rotation(parseVector3()); return true;
    case kw_scale: {
        Vec3 s = parseVector3();
        for (int i = 0; i < 3; ++i) {
            if (s[i] == 0.0) {
                warning(t, "scale by 0 in a component changed to 1, as POV-Ray does");
                s[i] = 1.0;
            }
        }
        out = Transform::scaling(s);
        return true;
    }
    case kw_matrix: {
        Token open = expect(Punct::Less, "to start the 12 matrix values");
        double m[12];
        ExpressionParser p(*this);
        for (int i = 0; i < 12; ++i) {
            if (i) expect(Punct::Comma, "between matrix values");
            // Each value is a float; '>' must close the list, so parse below comparisons.
            Numeric n = p.additive();
            if (!n.isFloat()) error(open, "matrix values must be floats");
            m[i] = n.v[0];
        }
        expect(Punct::Greater, "after the 12 matrix values");
        out = Transform::fromPovMatrix(m);
        if (std::abs(out.matrix.block<3, 3>(0, 0).determinant()) < 1e-300) error(open, "singular matrix");
        return true;
    }
    case kw_transform: {
        if (lookahead().is(Punct::LBrace)) {
            out = *parseTransformBlock(t);
            return true;
        }
        Token id = next();
        if (id.kind != TokenKind::Identifier) unexpected(id, "a transform identifier or '{'");
        Value symValue = valueOf(id);
        auto* tr = std::get_if<std::shared_ptr<const Transform>>(&symValue);
        if (!tr) error(id, "'" + spelling(id) + "' is " + typeName(symValue) + ", not a transform");
        out = **tr;
        return true;
    }
    default: return false;
    }
}

std::shared_ptr<const Transform> Interpreter::parseTransformBlock(const Token& kw) {
    Token lb = expect(Punct::LBrace, "after", kw);
    Transform total;
    for (;;) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        if (t.is(kw_inverse)) {
            total = total.inverted();
            continue;
        }
        if (t.kind == TokenKind::Identifier) {
            Value symValue = valueOf(t);
            auto* tr = std::get_if<std::shared_ptr<const Transform>>(&symValue);
            if (!tr) error(t, "'" + spelling(t) + "' is " + typeName(symValue) + ", not a transform");
            total = total.then(**tr);
            continue;
        }
        Transform step;
        if (!parseTransformModifier(t, step)) unexpected(t, "translate, rotate, scale, matrix, inverse or '}'");
        total = total.then(step);
    }
    return std::make_shared<const Transform>(total);
}

std::shared_ptr<ObjectNode> Interpreter::parseObject(const Token& kw) {
    NestingGuard guard(*this, kw);
    Token lb = expect(Punct::LBrace, "after", kw);
    std::shared_ptr<ObjectNode> node;
    auto comma = [&] { accept(Punct::Comma); }; // POV-Ray's commas between arguments are optional

    if (kw.is(kw_object)) {
        Token t = next();
        if (t.kind == TokenKind::Identifier) {
            Value symValue = valueOf(t);
            if (auto* o = std::get_if<std::shared_ptr<const ObjectNode>>(&symValue)) {
                if (!*o) { // declared from an object left out (--skip-unsupported): so is this one
                    warning(t, "'" + spelling(t) + "' was left out (unsupported), and so is this object");
                    skipBlock(lb);
                    return nullptr;
                }
                node = cloneNode(**o);
            } else if (auto* l = std::get_if<std::shared_ptr<const LightItem>>(&symValue)) {
                node = std::make_shared<ObjectNode>();
                node->light = *l;
                node->object.kind = ObjectKind::Union;
                node->object.shape = CsgShape{};
            } else {
                error(t, "'" + spelling(t) + "' is " + typeName(symValue) + ", not an object");
            }
        } else if (isObjectStart(t)) {
            node = parseObject(t);
        } else if (t.is(kw_light_source)) {
            node = std::make_shared<ObjectNode>();
            node->light = parseLight(t);
            node->object.kind = ObjectKind::Union;
            node->object.shape = CsgShape{};
        } else if (t.kind == TokenKind::Keyword && outsidePigment(t.keyword) == kw_unsupported) {
            unsupported(t, spelling(t));
            skipUnsupportedItem(t);
            skipBlock(lb);
            return nullptr;
        } else {
            unexpected(t, "an object identifier or an object");
        }
    } else {
        node = std::make_shared<ObjectNode>();
        node->object.kind = kindOf(kw.keyword);
        node->object.location = locationOf(kw);
        switch (kw.keyword) {
        case kw_sphere: {
            SphereShape s;
            s.centre = parseVector3();
            comma();
            Token at = lookahead();
            s.radius = parseFloat();
            if (s.radius <= 0.0) warning(at, "sphere radius is not positive");
            node->object.shape = s;
            break;
        }
        case kw_plane: {
            PlaneShape p;
            Token at = lookahead();
            p.normal = parseVector3();
            if (p.normal.norm() == 0.0) error(at, "plane normal is a zero vector");
            comma();
            p.distance = parseFloat();
            node->object.shape = p;
            break;
        }
        case kw_box: {
            BoxShape b;
            b.corner1 = parseVector3();
            comma();
            b.corner2 = parseVector3();
            node->object.shape = b;
            break;
        }
        case kw_cylinder: {
            CylinderShape c;
            c.base = parseVector3();
            comma();
            Token at = lookahead();
            c.cap = parseVector3();
            comma();
            c.radius = parseFloat();
            if ((c.cap - c.base).norm() == 0.0) error(at, "cylinder with identical base and cap points");
            node->object.shape = c;
            break;
        }
        case kw_cubic:
        case kw_quartic:
        case kw_poly: {
            PolyShape s;
            if (kw.is(kw_poly)) {
                Token at = lookahead();
                double order = parseFloat();
                comma();
                order = std::trunc(order);
                if (!(order >= 2.0 && order <= 35.0)) error(at, "the order of a poly must lie in 2 .. 35");
                s.order = static_cast<int>(order);
                if (s.order < 3 || s.order > 15) // reported where the object is used, as other features
                    node->unsupported.push_back(
                        Unsupported{"poly of order " + std::to_string(s.order) + " (orders 3 to 15 are)", locationOf(at)});
            } else {
                s.order = kw.is(kw_cubic) ? 3 : 4;
            }
            const std::size_t terms = static_cast<std::size_t>((s.order + 1) * (s.order + 2) * (s.order + 3) / 6);
            Token open = expect(Punct::Less, ("'<' to begin the " + std::to_string(terms) + " coefficients").c_str());
            ExpressionParser p(*this); // coefficients at the additive level, so that '>' closes the list
            for (std::size_t i = 0; i < terms; ++i) {
                if (lookahead().is(Punct::Greater))
                    error(lookahead(), "a poly of order " + std::to_string(s.order) + " has " + std::to_string(terms) +
                                           " coefficients; the list ends after " + std::to_string(i));
                Numeric c = p.additive();
                if (!c.isFloat()) error(open, "polynomial coefficients must be floats");
                s.coefficients.push_back(c.v[0]);
                if (i + 1 < terms) accept(Punct::Comma);
            }
            accept(Punct::Comma);
            expect(Punct::Greater, ("'>' after the " + std::to_string(terms) + " coefficients").c_str());
            node->object.shape = std::move(s);
            break;
        }
        case kw_disc: {
            DiscShape d;
            d.centre = parseVector3();
            comma();
            Token at = lookahead();
            d.normal = parseVector3();
            if (d.normal.norm() == 0.0) error(at, "disc normal is a zero vector");
            d.normal.normalize();
            comma();
            d.radius = parseFloat();
            comma();
            if (startsNumericValue(*this, lookahead())) d.holeRadius = parseFloat();
            node->object.shape = d;
            break;
        }
        case kw_torus: {
            TorusShape s;
            s.major = parseFloat();
            comma();
            s.minor = parseFloat();
            node->object.shape = s;
            break;
        }
        case kw_text: {
            node->object.shape = parseTextShape(kw, *node);
            // POV-Ray turns every text object by 0.001 degrees about each axis "to fix cracks in
            // text that lies along an axis" (Parse_TrueType), before any modifier.
            node->object.transform = Transform::rotation(Vec3(0.001, 0.001, 0.001));
            break;
        }
        case kw_cone: {
            ConeShape c;
            c.base = parseVector3();
            comma();
            c.baseRadius = parseFloat();
            comma();
            Token at = lookahead();
            c.cap = parseVector3();
            comma();
            c.capRadius = parseFloat();
            if ((c.cap - c.base).norm() == 0.0) error(at, "cone with identical base and cap points");
            node->object.shape = c;
            break;
        }
        case kw_quadric: {
            QuadricShape q;
            Vec3 a = parseVector3();
            comma();
            Vec3 b = parseVector3();
            comma();
            Vec3 c = parseVector3();
            comma();
            double j = parseFloat();
            double coeff[10] = {a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z(), j};
            std::copy(coeff, coeff + 10, q.coefficients);
            node->object.shape = q;
            break;
        }
        default: node->object.shape = CsgShape{}; break;
        }
    }

    const bool csg = isCsg(node->object.kind) && !node->light && !kw.is(kw_object);
    int children = 0;
    for (;;) {
        Token t = next();
        if (t.is(Punct::RBrace)) break;
        if (t.kind == TokenKind::EndOfInput) unclosed(t, kw, lb);
        Transform tr;
        if (parseTransformModifier(t, tr)) {
            transformNode(*node, tr);
            continue;
        }
        if (csg && (isObjectStart(t) || t.is(kw_light_source))) {
            std::shared_ptr<ObjectNode> child;
            if (t.is(kw_light_source)) {
                child = std::make_shared<ObjectNode>();
                child->light = parseLight(t);
                child->object.kind = ObjectKind::Union;
                child->object.shape = CsgShape{};
            } else {
                child = parseObject(t);
            }
            if (child) {
                // The freezing and the tracer walk trees recursively: bound their depth.
                if (child->depth + 1 > 1000) error(t, "objects nested deeper than 1000 levels");
                node->depth = std::max(node->depth, child->depth + 1);
                node->children.push_back(child);
                ++children;
            }
            continue;
        }
        if (t.kind != TokenKind::Keyword) unexpected(t, "an object modifier or '}'");
        switch (outsidePigment(t.keyword)) {
        case kw_texture: {
            auto tex = parseTexture(t);
            node->texture =
                node->texture ? layerTextures(*tex, std::move(node->texture), languageVersion(), locationOf(t)) : tex;
            break;
        }
        case kw_interior_texture: {
            auto tex = parseTexture(t);
            node->interiorTexture =
                node->interiorTexture
                    ? layerTextures(*tex, std::move(node->interiorTexture), languageVersion(), locationOf(t))
                    : tex;
            node->interiorTextureAt = t;
            break;
        }
        case kw_pigment: {
            auto p = parsePigment(t);
            auto tex = std::make_shared<TextureItem>(node->texture ? *node->texture : *defaultTexture_);
            tex->value.pigment = p->value;
            tex->unsupported.insert(tex->unsupported.end(), p->unsupported.begin(), p->unsupported.end());
            node->texture = tex;
            break;
        }
        case kw_finish: {
            auto tex = std::make_shared<TextureItem>(node->texture ? *node->texture : *defaultTexture_);
            auto f = parseFinish(t, &tex->value.finish);
            tex->value.finish = f->value;
            tex->unsupported.insert(tex->unsupported.end(), f->unsupported.begin(), f->unsupported.end());
            node->texture = tex;
            break;
        }
        case kw_normal: {
            auto tex = std::make_shared<TextureItem>(node->texture ? *node->texture : *defaultTexture_);
            parseNormalInto(t, *tex);
            node->texture = tex;
            break;
        }
        case kw_interior: node->interior = parseInterior(t); break;
        case kw_material: {
            auto m = parseMaterial(t);
            if (m->texture) node->texture = m->texture;
            if (m->interior) node->interior = m->interior;
            break;
        }
        case kw_inverse: node->object.inverse = !node->object.inverse; break;
        case kw_hollow:
            node->object.hollow = startsNumericValue(*this, lookahead()) ? parseFloat() != 0.0 : true;
            break;
        case kw_no_shadow: node->object.noShadow = true; break;
        case kw_open:
            if (auto* c = std::get_if<CylinderShape>(&node->object.shape)) c->open = true;
            else if (auto* k = std::get_if<ConeShape>(&node->object.shape)) k->open = true;
            else error(t, "'open' applies only to cylinders and cones");
            break;
        case kw_sturm:
            if (auto* s = std::get_if<TorusShape>(&node->object.shape)) s->sturm = true;
            else if (auto* q = std::get_if<PolyShape>(&node->object.shape)) q->sturm = true;
            else if (node->object.kind != ObjectKind::Quadric) error(t, "'sturm' does not apply to this object");
            break; // a quadric is solved in closed form either way
        case kw_split_union:
            // (A merge is a union to POV-Ray here; it is never split.)
            if (node->object.kind != ObjectKind::Union && node->object.kind != ObjectKind::Merge)
                error(t, "'split_union' applies only to unions");
            node->object.splitUnion = !startsNumericValue(*this, lookahead()) || static_cast<int>(parseFloat()) != 0;
            break;
        case kw_clipped_by: {
            Token cb = expect(Punct::LBrace, "after 'clipped_by'");
            for (;;) {
                Token c = next();
                if (c.is(Punct::RBrace)) break;
                if (c.is(kw_bounded_by)) { // clip with the bounding objects
                    if (!node->clippedBy.empty()) error(c, "cannot link clips with earlier clipped_by objects");
                    node->clippedBy = node->boundedBy;
                    continue;
                }
                if (!isObjectStart(c)) unexpected(c, "an object in clipped_by");
                if (auto clip = parseObject(c)) {
                    if (clip->depth + 1 > 1000) error(c, "objects nested deeper than 1000 levels");
                    node->depth = std::max(node->depth, clip->depth + 1);
                    node->clippedBy.push_back(clip);
                }
            }
            (void)cb;
            break;
        }
        case kw_bounded_by: {
            // Kept (POV-Ray's Ray_In_Bound decides which rays test the object); a top-level
            // object cheap to intersect drops it when it is placed, as POV-Ray does.
            Token bb = expect(Punct::LBrace, "after 'bounded_by'");
            node->boundedAt = t;
            for (;;) {
                Token c = next();
                if (c.is(Punct::RBrace)) break;
                if (c.is(kw_clipped_by)) { // bound by the clipping objects
                    if (!node->boundedBy.empty()) error(c, "cannot link bounds with earlier bounded_by objects");
                    node->boundedBy = node->clippedBy;
                    continue;
                }
                if (!isObjectStart(c)) unexpected(c, "an object in bounded_by");
                if (auto bound = parseObject(c)) {
                    if (bound->depth + 1 > 1000) error(c, "objects nested deeper than 1000 levels");
                    node->depth = std::max(node->depth, bound->depth + 1);
                    node->boundedBy.push_back(bound);
                }
            }
            (void)bb;
            break;
        }
        case kw_unsupported: {
            node->unsupported.push_back(Unsupported{spelling(t), locationOf(t)});
            skipUnsupportedItem(t);
            break;
        }
        default: unexpected(t, "an object modifier or '}'");
        }
    }
    if (csg && children == 0 && !options_.skipUnsupported) warning(kw, "CSG object without children");
    if (node->interiorTexture && !node->texture) // POV-Ray's check, at the end of the object
        error(node->interiorTextureAt, "an interior_texture needs the object to have a texture of its own too");
    (void)lb;
    return node;
}

// ---- bounds ----

namespace {

constexpr double kHuge = 1e10; // POV-Ray's BOUND_HUGE / 2

Bounds transformBox(const Vec3& lo, const Vec3& hi, const Transform& t) {
    Bounds b{Vec3::Constant(std::numeric_limits<double>::infinity()),
             Vec3::Constant(-std::numeric_limits<double>::infinity())};
    for (int i = 0; i < 8; ++i) {
        Vec3 c((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
        Vec3 p = t.point(c);
        b.min = b.min.cwiseMin(p);
        b.max = b.max.cwiseMax(p);
    }
    return b;
}

Bounds infinite() { return Bounds{Vec3::Constant(-kHuge), Vec3::Constant(kHuge)}; }

} // namespace

Bounds worldBounds(const ObjectNode& n) {
    const Object& o = n.object;
    Bounds b = infinite();
    if (n.light) return Bounds{n.light->light.position, n.light->light.position};
    if (!o.inverse) {
        if (auto* s = std::get_if<SphereShape>(&o.shape)) {
            b = transformBox(s->centre - Vec3::Constant(s->radius), s->centre + Vec3::Constant(s->radius), o.transform);
        } else if (auto* bx = std::get_if<BoxShape>(&o.shape)) {
            b = transformBox(bx->corner1.cwiseMin(bx->corner2), bx->corner1.cwiseMax(bx->corner2), o.transform);
        } else if (auto* c = std::get_if<CylinderShape>(&o.shape)) {
            Vec3 r = Vec3::Constant(c->radius);
            b = transformBox(c->base.cwiseMin(c->cap) - r, c->base.cwiseMax(c->cap) + r, o.transform);
        } else if (auto* d = std::get_if<DiscShape>(&o.shape)) {
            // The disc's own frame box (Disc::Compute_BBox: 1e-3 thick), as POV-Ray bounds it.
            b = transformBox(Vec3(-d->radius, -d->radius, -1e-3), Vec3(d->radius, d->radius, 1e-3),
                             d->frame().then(o.transform));
        } else if (auto* tx = std::get_if<TextShape>(&o.shape); tx && tx->glyphs && !tx->glyphs->empty()) {
            // The union of the glyphs' boxes (TrueType::Compute_BBox: the header's box in em
            // units, z from -1e-6 to depth + 1e-6, moved to the glyph's place).
            b = Bounds{Vec3::Constant(std::numeric_limits<double>::infinity()),
                       Vec3::Constant(-std::numeric_limits<double>::infinity())};
            for (const Glyph& g : *tx->glyphs) {
                const double em = 1.0 / g.unitsPerEm;
                Bounds c = transformBox(Vec3(g.xMin * em, g.yMin * em, -1e-6), Vec3(g.xMax * em, g.yMax * em, tx->depth + 1e-6),
                                        Transform::translation(g.offset).then(o.transform));
                b.min = b.min.cwiseMin(c.min);
                b.max = b.max.cwiseMax(c.max);
            }
        } else if (auto* t = std::get_if<TorusShape>(&o.shape)) {
            double r = t->major + t->minor; // POV-Ray's Torus::Compute_BBox
            b = transformBox(Vec3(-r, -t->minor, -r), Vec3(r, t->minor, r), o.transform);
        } else if (auto* k = std::get_if<ConeShape>(&o.shape)) {
            Vec3 r = Vec3::Constant(std::max(std::abs(k->baseRadius), std::abs(k->capRadius)));
            b = transformBox(k->base.cwiseMin(k->cap) - r, k->base.cwiseMax(k->cap) + r, o.transform);
        } else if (std::holds_alternative<CsgShape>(o.shape) && !n.children.empty()) {
            if (o.kind == ObjectKind::Union || o.kind == ObjectKind::Merge) {
                b = worldBounds(*n.children[0]);
                for (std::size_t i = 1; i < n.children.size(); ++i) {
                    Bounds c = worldBounds(*n.children[i]);
                    b.min = b.min.cwiseMin(c.min);
                    b.max = b.max.cwiseMax(c.max);
                }
            } else if (o.kind == ObjectKind::Intersection) {
                for (const auto& child : n.children) {
                    Bounds c = worldBounds(*child);
                    b.min = b.min.cwiseMax(c.min);
                    b.max = b.max.cwiseMin(c.max);
                }
            } else { // difference: inside the first child
                b = worldBounds(*n.children[0]);
            }
        }
    }
    for (const auto& clip : n.clippedBy) {
        Bounds c = worldBounds(*clip);
        b.min = b.min.cwiseMax(c.min);
        b.max = b.max.cwiseMin(c.max);
    }
    return b;
}

} // namespace pencil::sdl
