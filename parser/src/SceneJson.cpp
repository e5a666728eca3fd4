// `pencil parse` output: JSON for machines, a short summary for people.
#include "pencil/parser/SceneJson.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <string>

namespace pencil {

namespace {

class Json {
public:
    explicit Json(std::ostream& out) : out_(out) {}

    void num(double v) {
        if (!std::isfinite(v)) {
            out_ << "null";
            return;
        }
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        out_ << buf;
    }
    void str(const std::string& s) {
        out_ << '"';
        for (unsigned char c : s) {
            if (c == '"' || c == '\\') out_ << '\\' << c;
            else if (c == '\n') out_ << "\\n";
            else if (c < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                out_ << buf;
            } else out_ << c;
        }
        out_ << '"';
    }
    void key(const char* k) {
        sep();
        str(k);
        out_ << ':';
        pendingValue_ = true;
    }
    void begin(char c) {
        sep();
        out_ << c;
        first_ = true;
    }
    void end(char c) {
        out_ << c;
        first_ = false;
    }
    void value(double v) {
        sep();
        num(v);
    }
    void null() {
        sep();
        out_ << "null";
    }
    void value(bool b) {
        sep();
        out_ << (b ? "true" : "false");
    }
    void value(const std::string& s) {
        sep();
        str(s);
    }
    template <class V> void field(const char* k, const V& v) {
        key(k);
        value(v);
    }
    void vec(const char* k, const Vec3& v) {
        key(k);
        begin('[');
        for (int i = 0; i < 3; ++i) value(v[i]);
        end(']');
    }
    void rgb(const char* k, const Rgb& c) {
        key(k);
        begin('[');
        for (int i = 0; i < 3; ++i) value(c[i]);
        end(']');
    }
    void colour(const char* k, const Colour& c) {
        key(k);
        begin('[');
        value(c.red), value(c.green), value(c.blue), value(c.filter), value(c.transmit);
        end(']');
    }
    void matrix(const char* k, const Matrix4& m) {
        key(k);
        begin('[');
        for (int r = 0; r < 4; ++r) {
            begin('[');
            for (int c = 0; c < 4; ++c) value(m(r, c));
            end(']');
        }
        end(']');
    }

private:
    std::ostream& out_;
    bool first_ = true;
    bool pendingValue_ = false;
    void sep() {
        if (pendingValue_) {
            pendingValue_ = false;
            first_ = false;
            return;
        }
        if (!first_) out_ << ',';
        first_ = false;
    }
};

void writePigmentObject(Json& j, const Pigment& p) {
    j.begin('{');
    if (p.kind == Pigment::Kind::Solid) {
        j.field("type", std::string("solid"));
        j.colour("color", p.colour);
    } else if (p.kind != Pigment::Kind::Checker || !p.map.empty()) {
        static const char* const kNames[] = {"solid",  "checker", "brick",  "hexagon", "gradient",
                                             "wood",   "marble",  "onion",  "radial",  "leopard",
                                             "agate",  "bozo",    "spotted", "granite", "crackle",
                                             "wrinkles", "dents", "bumps", "planar", "spherical",
                                             "cylindrical", "boxed", "average", "ripples", "waves",
                                             "quilted"};
        j.field("type", std::string(kNames[static_cast<int>(p.kind)]));
        j.key(p.pigmentMap ? "pigment_map" : "color_map");
        j.begin('[');
        for (const auto& e : p.map) {
            j.begin('[');
            j.value(static_cast<double>(e.value));
            if (e.pigment) {
                writePigmentObject(j, *e.pigment);
            } else {
                const Colour& c = e.colour;
                j.value(c.red), j.value(c.green), j.value(c.blue), j.value(c.filter), j.value(c.transmit);
            }
            j.end(']');
        }
        j.end(']');
    } else {
        j.field("type", std::string("checker"));
        j.key("colors");
        j.begin('[');
        for (const auto& c : p.checker) {
            j.begin('[');
            j.value(c.red), j.value(c.green), j.value(c.blue), j.value(c.filter), j.value(c.transmit);
            j.end(']');
        }
        j.end(']');
    }
    j.matrix("transform", p.transform.matrix);
    j.end('}');
}

void writePigment(Json& j, const Pigment& p) {
    j.key("pigment");
    writePigmentObject(j, p);
}

// A layer's normal perturbation (absent: the surface's own normal).
void writeNormal(Json& j, const std::shared_ptr<const Normal>& n) {
    if (!n) return;
    j.key("normal");
    j.begin('{');
    static const char* const kKinds[] = {"slope", "bumps", "dents", "wrinkles", "ripples", "waves", "quilted", "normal_map"};
    j.field("type", std::string(kKinds[static_cast<int>(n->kind)]));
    j.field("amount", static_cast<double>(n->amount));
    j.field("accuracy", static_cast<double>(n->accuracy));
    j.field("no_bump_scale", n->noBumpScale);
    if (n->kind == Normal::Kind::Slope || n->kind == Normal::Kind::Map) {
        j.key("pattern");
        writePigmentObject(j, n->pattern);
    } else {
        j.matrix("transform", n->pattern.transform.matrix);
    }
    if (!n->slopeMap.empty()) {
        j.key("slope_map");
        j.begin('[');
        for (const Normal::SlopeEntry& e : n->slopeMap) {
            j.begin('[');
            j.value(static_cast<double>(e.value)), j.value(e.height), j.value(e.slope);
            j.end(']');
        }
        j.end(']');
    }
    if (!n->normalMap.empty()) {
        j.key("normal_map");
        j.begin('[');
        for (const Normal::MapEntry& e : n->normalMap) {
            j.begin('{');
            j.field("value", static_cast<double>(e.value));
            writeNormal(j, e.normal);
            j.end('}');
        }
        j.end(']');
    }
    j.end('}');
}

void writeFinish(Json& j, const Finish& f) {
    j.key("finish");
    j.begin('{');
    j.rgb("ambient", f.ambient);
    j.rgb("emission", f.emission);
    j.field("diffuse", f.diffuse);
    j.field("brilliance", f.brilliance);
    j.field("phong", f.phong);
    j.field("phong_size", f.phongSize);
    j.field("specular", f.specular);
    j.field("roughness", f.roughness);
    j.field("metallic", f.metallic);
    j.key("reflection");
    j.begin('{');
    j.rgb("min", f.reflectionMin);
    j.rgb("max", f.reflectionMax);
    j.field("fresnel", f.fresnel);
    j.field("falloff", f.reflectionFalloff);
    j.field("exponent", f.reflectionExponent);
    j.field("metallic", f.reflectionMetallic);
    j.end('}');
    j.field("conserve_energy", f.conserveEnergy);
    j.end('}');
}

void writeObject(Json& j, const Object& o) {
    j.begin('{');
    j.field("type", std::string(keywordOf(o.kind)));
    if (o.location.valid()) j.field("location", o.location.str());
    std::visit(
        [&](const auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, SphereShape>) {
                j.vec("center", s.centre);
                j.field("radius", s.radius);
            } else if constexpr (std::is_same_v<S, PlaneShape>) {
                j.vec("normal", s.normal);
                j.field("distance", s.distance);
            } else if constexpr (std::is_same_v<S, BoxShape>) {
                j.vec("corner1", s.corner1);
                j.vec("corner2", s.corner2);
            } else if constexpr (std::is_same_v<S, CylinderShape>) {
                j.vec("base", s.base);
                j.vec("cap", s.cap);
                j.field("radius", s.radius);
                j.field("open", s.open);
            } else if constexpr (std::is_same_v<S, PolyShape>) {
                j.field("order", static_cast<double>(s.order));
                j.key("coefficients");
                j.begin('[');
                for (double c : s.coefficients) j.value(c);
                j.end(']');
                j.field("sturm", s.sturm);
            } else if constexpr (std::is_same_v<S, DiscShape>) {
                j.vec("center", s.centre);
                j.vec("normal", s.normal);
                j.field("radius", s.radius);
                j.field("hole_radius", s.holeRadius);
            } else if constexpr (std::is_same_v<S, TextShape>) {
                j.field("font", s.font);
                j.field("string", s.string);
                j.field("depth", s.depth);
                j.field("glyphs", static_cast<double>(s.glyphs ? s.glyphs->size() : 0));
            } else if constexpr (std::is_same_v<S, TorusShape>) {
                j.field("major", s.major);
                j.field("minor", s.minor);
                j.field("sturm", s.sturm);
            } else if constexpr (std::is_same_v<S, ConeShape>) {
                j.vec("base", s.base);
                j.field("base_radius", s.baseRadius);
                j.vec("cap", s.cap);
                j.field("cap_radius", s.capRadius);
                j.field("open", s.open);
            } else if constexpr (std::is_same_v<S, QuadricShape>) {
                j.key("coefficients");
                j.begin('[');
                for (double c : s.coefficients) j.value(c);
                j.end(']');
            }
        },
        o.shape);
    j.matrix("transform", o.transform.matrix);
    j.field("inverse", o.inverse);
    j.field("hollow", o.hollow);
    j.field("no_shadow", o.noShadow);
    if (o.kind == ObjectKind::Union) j.field("split_union", o.splitUnion);
    j.key("material");
    j.begin('{');
    if (o.texture) {
        writePigment(j, o.texture->pigment);
        writeNormal(j, o.texture->normal);
        writeFinish(j, o.texture->finish);
        if (o.texture->layered()) { // the layers under the top one, nearest first
            j.key("layers_below");
            j.begin('[');
            for (const TextureLayer& l : o.texture->below) {
                j.begin('{');
                writePigment(j, l.pigment);
                writeNormal(j, l.normal);
                writeFinish(j, l.finish);
                j.end('}');
            }
            j.end(']');
        }
    }
    if (o.interior) {
        j.key("interior");
        j.begin('{');
        j.field("ior", o.interior->ior);
        j.field("fade_distance", o.interior->fadeDistance);
        j.field("fade_power", o.interior->fadePower);
        j.rgb("fade_color", o.interior->fadeColour);
        j.end('}');
    }
    j.end('}');
    if (!o.children.empty()) {
        j.key("children");
        j.begin('[');
        for (const auto& c : o.children) writeObject(j, *c);
        j.end(']');
    }
    if (!o.clippedBy.empty()) {
        j.key("clipped_by");
        j.begin('[');
        for (const auto& c : o.clippedBy) writeObject(j, *c);
        j.end(']');
    }
    if (!o.boundedBy.empty()) {
        j.key("bounded_by");
        j.begin('[');
        for (const auto& c : o.boundedBy) writeObject(j, *c);
        j.end(']');
    }
    j.end('}');
}

const char* projectionName(Camera::Projection p) {
    static const char* const kNames[] = {"perspective", "orthographic", "fisheye", "ultra_wide_angle",
                                         "omnimax", "panoramic", "cylinder 1", "cylinder 2",
                                         "cylinder 3", "cylinder 4", "spherical"};
    return kNames[static_cast<int>(p)];
}

const char* lightType(const LightSource& l) {
    if (l.spotlight) return "spotlight";
    if (l.parallel) return "parallel";
    return "point";
}

void countKinds(const Object& o, std::map<std::string, int>& counts) {
    ++counts[keywordOf(o.kind)];
    for (const auto& c : o.children) countKinds(*c, counts);
}

} // namespace

void writeSceneJson(std::ostream& out, const Scene& scene) {
    Json j(out);
    j.begin('{');
    j.key("camera");
    j.begin('{');
    j.field("type", std::string(projectionName(scene.camera.projection)));
    if (scene.camera.projection == Camera::Projection::Spherical) {
        j.field("h_angle", scene.camera.hAngle);
        j.field("v_angle", scene.camera.vAngle);
    } else if (scene.camera.projection != Camera::Projection::Perspective && !scene.camera.orthographic()) {
        j.field("angle", scene.camera.angle);
    }
    j.vec("location", scene.camera.position);
    j.vec("direction", scene.camera.direction);
    j.vec("up", scene.camera.up);
    j.vec("right", scene.camera.right);
    j.vec("sky", scene.camera.sky);
    j.end('}');
    j.key("lights");
    j.begin('[');
    for (const auto& l : scene.lights) {
        j.begin('{');
        j.field("type", std::string(lightType(l)));
        if (l.location.valid()) j.field("location", l.location.str());
        j.vec("position", l.position);
        j.rgb("color", l.colour);
        j.field("shadowless", l.shadowless);
        j.field("parallel", l.parallel);
        j.field("spotlight", l.spotlight);
        j.vec("point_at", l.pointAt);
        j.field("radius", l.radius);
        j.field("falloff", l.falloff);
        j.field("tightness", l.tightness);
        j.field("fade_distance", l.fadeDistance);
        j.field("fade_power", l.fadePower);
        j.end('}');
    }
    j.end(']');
    j.key("objects");
    j.begin('[');
    for (const auto& o : scene.objects) writeObject(j, *o);
    j.end(']');
    j.key("settings");
    j.begin('{');
    j.field("version", scene.settings.languageVersion);
    j.field("version_set", scene.settings.versionSet);
    j.key("assumed_gamma");
    if (scene.settings.assumedGamma) j.value(*scene.settings.assumedGamma);
    else j.null();
    j.field("max_trace_level", static_cast<double>(scene.settings.maxTraceLevel));
    j.field("adc_bailout", scene.settings.adcBailout);
    j.field("number_of_waves", static_cast<double>(scene.settings.numberOfWaves));
    j.rgb("ambient_light", scene.settings.ambientLight);
    j.colour("background", scene.settings.background);
    if (!scene.settings.fogs.empty()) { // only where the scene has fog: other scenes' JSON stays as it was
        j.key("fogs");
        j.begin('[');
        for (const Fog& f : scene.settings.fogs) {
            j.begin('{');
            j.field("fog_type", static_cast<double>(f.type));
            j.field("distance", f.distance);
            j.colour("color", f.colour);
            j.field("fog_offset", f.offset);
            j.field("fog_alt", f.alt);
            j.vec("up", f.up);
            if (f.turbulence) {
                j.vec("turbulence", f.turbulence->amount);
                j.field("octaves", static_cast<double>(f.turbulence->octaves));
                j.field("omega", f.turbulence->omega);
                j.field("lambda", f.turbulence->lambda);
                j.field("turb_depth", f.turbDepth);
            }
            j.end('}');
        }
        j.end(']');
    }
    if (scene.headerWidth) j.field("header_width", static_cast<double>(*scene.headerWidth));
    if (scene.headerHeight) j.field("header_height", static_cast<double>(*scene.headerHeight));
    j.end('}');
    j.end('}');
    out << '\n';
}

void writeSceneSummary(std::ostream& out, const Scene& scene) {
    char buf[256];
    auto v3 = [&](const Vec3& v) {
        std::snprintf(buf, sizeof buf, "<%g, %g, %g>", v.x(), v.y(), v.z());
        return std::string(buf);
    };
    out << "scene    " << scene.sourceFile;
    if (scene.headerWidth && scene.headerHeight) out << "  (header size " << *scene.headerWidth << "x" << *scene.headerHeight << ")";
    out << "\n";
    out << "camera   " << (scene.camera.projection != Camera::Projection::Perspective
                                ? std::string(projectionName(scene.camera.projection)) + "  "
                                : std::string())
        << "location " << v3(scene.camera.position) << "  direction " << v3(scene.camera.direction)
        << "\n         up " << v3(scene.camera.up) << "  right " << v3(scene.camera.right) << "\n";
    std::map<std::string, int> lightKinds;
    for (const auto& l : scene.lights) ++lightKinds[lightType(l)];
    out << "lights   " << scene.lights.size();
    for (const auto& [k, n] : lightKinds) out << "  " << k << " " << n;
    out << "\n";
    std::map<std::string, int> kinds;
    for (const auto& o : scene.objects) countKinds(*o, kinds);
    out << "objects  " << scene.objects.size() << " top-level";
    for (const auto& [k, n] : kinds) out << "  " << k << " " << n;
    out << "\n";
    const Settings& s = scene.settings;
    std::snprintf(buf, sizeof buf, "settings #version %g%s  assumed_gamma %s  max_trace_level %d  adc_bailout %g\n",
                  s.languageVersion, s.versionSet ? "" : " (not set)",
                  s.assumedGamma ? std::to_string(*s.assumedGamma).c_str() : "none", s.maxTraceLevel, s.adcBailout);
    out << buf;
    std::snprintf(buf, sizeof buf, "parsed in %.1f ms\n", scene.parseSeconds * 1000.0);
    out << buf;
}

} // namespace pencil
