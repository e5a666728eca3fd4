// POV-Ray 3.7's lighting model for one texture layer (trace.cpp: TraceRay,
// ComputeLightedTexture, ComputeOneDiffuseLight, TracePointLightShadowRay, ComputeReflection,
// ComputeRefraction), re-derived; see the project's POV-Ray model notes for each formula.
#include "ExactTracer.h"

#include <algorithm>
#include <cmath>

namespace pencil::exact {

namespace {

double max3(const Rgb& c) { return std::max({c[0], c[1], c[2]}); }
double grey(const Rgb& c) { return 0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2]; }

// x^e by repeated squaring where e is a whole number up to 1024 (spot tightness, phong size,
// brilliance, specular 1/roughness as scenes write them: glibc's pow was 8 % of the time on
// glass_metal), else std::pow. Each squaring doubles the relative rounding error, so the
// product is within about e ulps of x^e: below 1.2e-13 relative, far under any output step.
double power(double x, double e) {
    // (Whole where truncation keeps it: no call to floor, which is a library call on x86-64.)
    if (!(e >= 0.0 && e <= 1024.0 && static_cast<double>(static_cast<unsigned>(e)) == e)) return std::pow(x, e);
    double result = 1.0, square = x;
    for (unsigned n = static_cast<unsigned>(e); n; n >>= 1) {
        if (n & 1u) result *= square;
        square *= square;
    }
    return result;
}

// Interior fade over a path of length `depth` inside the interior: exponential for
// fade_power >= 1000, else fade_colour + (1 - fade_colour) / (1 + (depth / fade_distance)^fade_power).
Rgb interiorFade(const Interior& in, double depth) {
    if (in.fadePower >= 1000) return (-(1.0 - in.fadeColour) * (depth / in.fadeDistance)).exp();
    double k = 1.0 + std::pow(depth / in.fadeDistance, in.fadePower);
    return in.fadeColour + (1.0 - in.fadeColour) / k;
}

} // namespace

Rgb transmitted(const Colour& c) {
    return Rgb(c.red * c.filter + c.transmit, c.green * c.filter + c.transmit, c.blue * c.filter + c.transmit);
}

double cubicSpline(double low, double high, double pos) {
    if (pos < low) return 0.0;
    if (pos >= high) return 1.0;
    pos = (pos - low) / (high - low);
    return (3 - 2 * pos) * pos * pos;
}

// The empirical Fresnel-like term POV-Ray uses for "metallic" (x: angle / 90 degrees).
double metallicF(double cosine) {
    double x = std::abs(std::acos(std::clamp(cosine, -1.0, 1.0))) / (M_PI / 2);
    double f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    return std::clamp(f, 0.0, 1.0);
}

Colour pigmentAt(const Pigment& pigment, const Vec3& point) {
    if (pigment.kind == Pigment::Kind::Solid) return pigment.colour;
    return patterns::pigmentColour(pigment, point);
}

ExactTracer::ExactTracer(const Scene& scene, const SceneGeometry& geometry)
    : scene_(scene), geometry_(geometry), fog_(scene), waves_(scene.settings.numberOfWaves) {
    // Without #version POV-Ray 3.7 behaves as 3.62 (EffectiveLanguageVersion).
    effectiveVersion_ = scene.settings.versionSet ? scene.settings.languageVersion : 3.62;
    const Colour& bg = scene.settings.background;
    // No alpha channel is written, so the background's transmit is pre-multiplied.
    background_ = bg.rgb() * (1.0 - bg.transmit);
    for (const LightSource& light : scene.lights) spotCones_.push_back(light.spotlight ? spotCosines(light) : SpotCosines{});
}

InteriorStack ExactTracer::containing(const Vec3& origin, std::vector<const Primitive*>& held) const {
    InteriorStack stack;
    geometry_.boxesHolding(origin, held);
    for (const Primitive* p : held) {
        // An inverted shape's box is not kept (its own box is what POV-Ray tests): left out.
        if (p->inverted) continue;
        if (p->inside(origin) && !stack.contains(p->interior)) stack.push(p->interior);
    }
    return stack;
}

Rgb ExactTracer::trace(const Ray& ray, double weight, int level, const InteriorStack& interiors, bool continued,
                       RayCounters& counters, std::vector<Hit>& scratch) const {
    if (level >= scene_.settings.maxTraceLevel || weight < scene_.settings.adcBailout) return Rgb::Zero();
    Hit hit;
    // Fog acts on the ray's whole colour, its surface's secondary rays included (TraceRay).
    if (!geometry_.nearest(ray, kBoundHuge, false, hit, scratch, counters))
        return miss(ray, interiors);
    return fogged(ray, interiors, hit.depth, shade(hit, ray, weight, continued ? level : level + 1, interiors, counters, scratch));
}

Vec3 facingNormal(const Hit& hit, const Ray& ray) {
    const Primitive& prim = *hit.primitive;
    Vec3 normal = prim.normalAt(hit);
    if (prim.inverted) normal = -normal;
    if (normal.dot(ray.direction) > 0.0) normal = -normal; // face the ray
    return normal;
}

namespace {

// The texture a ray sees at a hit: the interior_texture where it meets the surface from inside
// (its raw normal, after the inverse flag, points along the ray), else the texture.
const Texture& textureSeen(const Hit& hit, const Ray& ray) {
    const Primitive& prim = *hit.primitive;
    if (prim.insideTexture) {
        Vec3 normal = prim.normalAt(hit);
        if (prim.inverted) normal = -normal;
        if (normal.dot(ray.direction) > 0.0) return *prim.insideTexture;
    }
    return *prim.texture;
}

} // namespace

double fresnelIor(const Primitive& prim, const InteriorStack& interiors) {
    double ior = 1.0;
    if (const Interior* in = prim.interior) {
        if (interiors.empty()) ior = in->ior;
        else if (interiors.contains(in)) ior = interiors.size == 1 ? 1.0 / in->ior : interiors.back()->ior / in->ior;
        else ior = in->ior / interiors.back()->ior;
    }
    return ior;
}

Rgb reflectivity(const Finish& finish, double cosIncidence, double ior, const Rgb& rgb) {
    Rgb reflec = Rgb::Zero();
    if (finish.fresnel) {
        double sqx = ior * ior + cosIncidence * cosIncidence - 1.0;
        if (sqx > 0.0) {
            double g = std::sqrt(sqx), c = cosIncidence;
            double f = 0.5 * ((g - c) * (g - c)) / ((g + c) * (g + c));
            f *= 1.0 + ((c * (g + c) - 1.0) * (c * (g + c) - 1.0)) / ((c * (g - c) + 1.0) * (c * (g - c) + 1.0));
            f = std::clamp(f, 0.0, 1.0);
            reflec = f * finish.reflectionMax + (1.0 - f) * finish.reflectionMin;
        } else {
            reflec = finish.reflectionMax;
        }
    } else {
        double frac = std::abs(finish.reflectionFalloff - 1.0) > kEpsilon ? std::pow(1.0 - cosIncidence, finish.reflectionFalloff)
                                                                          : 1.0 - cosIncidence;
        if (std::abs(frac) < kEpsilon) reflec = finish.reflectionMin;
        else if (std::abs(frac - 1.0) < kEpsilon) reflec = finish.reflectionMax;
        else reflec = frac * finish.reflectionMax + (1.0 - frac) * finish.reflectionMin;
    }
    if (finish.reflectionMetallic != 0.0) {
        double F = metallicF(cosIncidence);
        reflec *= 1.0 + finish.reflectionMetallic * (1.0 - F) * (rgb - 1.0);
    }
    return reflec;
}

SpotCosines spotCosines(const LightSource& light) {
    return {std::cos(light.radius * M_PI / 180.0), std::cos(light.falloff * M_PI / 180.0)};
}

double lightAttenuation(const LightSource& light, double cosSpot, double distance) {
    return lightAttenuation(light, light.spotlight ? spotCosines(light) : SpotCosines{}, cosSpot, distance);
}

double lightAttenuation(const LightSource& light, const SpotCosines& cone, double cosSpot, double distance) {
    double a = 1.0;
    if (light.spotlight) {
        if (cosSpot <= 0.0) return 0.0;
        a = power(cosSpot, light.tightness);
        if (cone.radius > 0.0 && cosSpot < cone.radius) a *= cubicSpline(cone.falloff, cone.radius, cosSpot);
    }
    if (a > 0.0 && light.fadePower > 0.0 && std::abs(light.fadeDistance) > kEpsilon)
        a *= 2.0 / (1.0 + std::pow(distance / light.fadeDistance, light.fadePower));
    return a;
}

Rgb ExactTracer::shade(const Hit& hit, const Ray& ray, double weight, int level, const InteriorStack& interiors,
                       RayCounters& counters, std::vector<Hit>& scratch) const {
    SurfaceResponse r = respond(hit, ray, weight, level, interiors, ShadowHints{}, counters, scratch);
    Rgb colours[2];
    for (int i = 0; i < r.count; ++i) {
        const SecondaryRay& s = r.rays[i];
        colours[i] = trace(s.ray, s.weight, s.level, s.interiors, s.continued, counters, scratch);
    }
    return combine(r, colours);
}

Rgb ExactTracer::combine(const SurfaceResponse& r, const Rgb* colours) {
    Rgb result = r.local;
    for (int i = 0; i < r.count; ++i) result += term(r.rays[i].coefficient, r.rays[i].exponent, colours[i]);
    return result;
}

LayerTerms ExactTracer::layerTerms(const Colour& pigment, const Finish& finish, double cosIncidence,
                                   double fresnelIor) const {
    LayerTerms t;
    t.pigment = pigment;
    const Rgb rgb = t.pigment.rgb();
    // Reflectivity (ComputeReflectivity) and what scales the reflection ray's weight.
    const bool reflective = (finish.reflectionMax != 0.0).any() || (finish.reflectionMin != 0.0).any();
    if (reflective) {
        t.reflec = reflectivity(finish, cosIncidence, fresnelIor, rgb);
        t.reflectionScale = finish.fresnel ? max3(t.reflec) : std::max(max3(finish.reflectionMax), max3(finish.reflectionMin));
    }
    // The layer's own brightness is reduced when it is transparent.
    const Colour& C = t.pigment;
    t.att = effectiveVersion_ < 3.7 ? 1.0 - (C.filter * max3(rgb) + C.transmit) : 1.0 - C.filter - C.transmit;
    t.local = rgb * finish.ambient * scene_.settings.ambientLight * t.att + rgb * finish.emission * t.att;
    t.albedo = finish.diffuse * t.att * rgb;
    return t;
}

SurfaceResponse ExactTracer::respond(const Hit& hit, const Ray& ray, double weight, int level,
                                     const InteriorStack& interiors, const ShadowHints& hints, RayCounters& counters,
                                     std::vector<Hit>& scratch, const Vec3* givenNormal,
                                     pencils::ShadingUncertainty* uncertainty) const {
    SurfaceResponse response;
    const Primitive& prim = *hit.primitive;
    if (!prim.texture) return response;
    const Texture& texture = textureSeen(hit, ray);
    const Vec3 rawNormal = givenNormal ? *givenNormal : facingNormal(hit, ray);
    const double adc = scene_.settings.adcBailout;
    // Shading shared over a set of points is bounded for one unperturbed layer only.
    const bool perturbed = texture.perturbed();
    if (uncertainty && (texture.layered() || perturbed)) uncertainty->ok = false;
    // Each layer shades, and reflects, with its own normal, perturbed by its normal pattern
    // (ComputeLightedTexture); the transmitted ray bends by the top layer's.
    auto layerNormal = [&](const Normal* n) {
        return n ? patterns::perturbedNormal(*n, rawNormal, hit.point, waves_) : rawNormal;
    };
    const Vec3 normal = layerNormal(texture.normal.get());
    // Relative ior for fresnel reflection: inverted with respect to refraction (ComputeRelativeIOR).

    // The layers, top first (ComputeLightedTexture), while enough of them shows through: each
    // adds its own light filtered by the layers above; each reflects by its own finish with the
    // weight left to it; the transmitted part is filtered by every layer.
    struct LayerReflection {
        Rgb reflec;
        double weight, exponent;
        Vec3 normal;
    };
    std::array<LayerReflection, 8> reflections;
    int reflectionCount = 0;
    std::vector<LayerReflection> moreReflections;
    Rgb result = Rgb::Zero();
    Rgb filCol = Rgb::Ones();
    double trans = 1.0;
    const std::size_t layers = 1 + texture.below.size();
    for (std::size_t layer = 0; layer < layers && (layer == 0 || trans > adc); ++layer) {
        const Pigment& pigment = layer == 0 ? texture.pigment : texture.below[layer - 1].pigment;
        const Finish& finish = layer == 0 ? texture.finish : texture.below[layer - 1].finish;
        const Vec3 layerN = layer == 0 || !perturbed ? normal : layerNormal(texture.below[layer - 1].normal.get());
        const double cosIncidence = -ray.direction.dot(layerN);
        const LayerTerms t = layerTerms(pigment, finish, hit.point, cosIncidence, finish.fresnel ? fresnelIor(prim, interiors) : 1.0);
        const Colour& C = t.pigment;
        const Rgb& reflec = t.reflec;
        if ((reflec != 0.0).any()) {
            LayerReflection r{reflec, weight * trans * t.reflectionScale, finish.reflectionExponent, layerN};
            if (reflectionCount < static_cast<int>(reflections.size())) reflections[reflectionCount++] = r;
            else moreReflections.push_back(r);
        }

        Rgb local = t.local;
        const double att = t.att;
        if (hints.skipLights) {
            response.albedo = t.albedo;
            response.pigment = C;
            response.att = att;
        } else {
            local += lightsAt(hit.point, layerN, ray, interiors, hints, C, finish, att, counters, scratch, uncertainty);
        }
        if (layer == 0) result = local;
        else result += local * filCol;

        filCol *= transmitted(C);
        if (finish.conserveEnergy)
            filCol *= Rgb((1.0 - reflec[0]), (1.0 - reflec[1]), (1.0 - reflec[2])).min(1.0);
        trans = std::min(1.0, std::abs(grey(filCol)));
    }

    // The transmitted part, bent by the top layer's normal.
    bool tir = false;
    if (prim.interior && trans > adc) {
        double w1 = filCol.abs().maxCoeff();
        SecondaryRay s = refraction(hit.point, ray, normal, prim.interior, weight * w1, level, interiors, counters,
                                    perturbed ? &rawNormal : nullptr);
        Rgb attCol = Rgb::Ones();
        const Interior* in = prim.interior;
        if (interiors.contains(in) && std::abs(in->fadeDistance) > kEpsilon) attCol = interiorFade(*in, hit.depth);
        tir = s.kind == SecondaryRay::Kind::InternalReflection;
        s.coefficient = tir ? attCol : Rgb(attCol * filCol);
        response.rays[response.count++] = s;
    }

    // Under total internal reflection the reflection was already traced by the refraction step,
    // about the top layer's normal: the layers that reflect about it are skipped (all of them
    // unless a layer's normal is perturbed otherwise). The rays beyond what a response holds are
    // traced here and added to the surface's own light.
    for (int i = 0; i < reflectionCount + static_cast<int>(moreReflections.size()); ++i) {
        const LayerReflection& r = i < reflectionCount ? reflections[i] : moreReflections[i - reflectionCount];
        if (tir && (r.normal - normal).cwiseAbs().maxCoeff() <= kEpsilon) continue;
        SecondaryRay s = reflection(hit.point, ray, r.normal, r.weight, level, interiors, counters,
                                    perturbed ? &rawNormal : nullptr);
        s.coefficient = r.reflec;
        s.exponent = r.exponent;
        if (response.count < static_cast<int>(response.rays.size())) {
            response.rays[response.count++] = s;
        } else {
            if (uncertainty) uncertainty->ok = false;
            result += term(s.coefficient, s.exponent,
                           trace(s.ray, s.weight, s.level, s.interiors, s.continued, counters, scratch));
        }
    }
    response.local = result;
    return response;
}

Rgb ExactTracer::lightsAt(const Vec3& point, const Vec3& normal, const Ray& ray, const InteriorStack& interiors,
                          const ShadowHints& hints, const Colour& pigment, const Finish& finish, double att,
                          RayCounters& counters, std::vector<Hit>& scratch, pencils::ShadingUncertainty* u) const {
    Rgb local = Rgb::Zero();
    if (finish.diffuse == 0.0 && finish.specular == 0.0 && finish.phong == 0.0) return local;
    for (std::size_t i = 0; i < scene_.lights.size(); ++i) {
        if (i < 64 && (hints.culledLights >> i & 1u)) continue;
        bool clear = i < 64 && (hints.clearLights >> i & 1u);
        local += lightContribution(scene_.lights[i], clear, hints, point, normal, ray, interiors, pigment, finish, att,
                                   counters, scratch, u);
    }
    return local;
}

Rgb ExactTracer::lights(const Hit& hit, const Ray& ray, const InteriorStack& interiors, const ShadowHints& hints,
                        const SurfaceResponse& response, RayCounters& counters, std::vector<Hit>& scratch) const {
    return lightsAt(hit.point, facingNormal(hit, ray), ray, interiors, hints, response.pigment,
                    textureSeen(hit, ray).finish, response.att, counters, scratch, nullptr);
}

Rgb ExactTracer::lightContribution(const LightSource& light, bool clear, const ShadowHints& hints, const Vec3& point,
                                   const Vec3& normal, const Ray& eye, const InteriorStack& interiors,
                                   const Colour& pigment, const Finish& finish, double att, RayCounters& counters,
                                   std::vector<Hit>& scratch, pencils::ShadingUncertainty* u) const {
    Vec3 toLight = light.position - point;
    double distance = toLight.norm();
    toLight /= distance;
    // With an uncertainty: how far the light direction and distance can move.
    double dL = 0.0, dDistance = 0.0;
    if (u) {
        if (!(u->pointError < 0.5 * distance) || !pencils::monotoneTerms(light, finish)) {
            u->ok = false;
            return Rgb::Zero();
        }
        dL = 2.0 * u->pointError / distance; // |change of a unit vector| <= 2 |change| / length
        dDistance = u->pointError;
    }
    // The axis of a spotlight or parallel light (only those need it: a normalisation per light).
    const Vec3 spotDir = light.spotlight || light.parallel ? Vec3((light.pointAt - light.position).normalized()) : Vec3::Zero();
    if (light.parallel) {
        distance *= -spotDir.dot(toLight);
        toLight = -spotDir;
        dL = 0.0;
    }
    const double cosSpot = light.spotlight ? -toLight.dot(spotDir) : 1.0;
    const double a = lightAttenuation(light, spotCones_[static_cast<std::size_t>(&light - scene_.lights.data())], cosSpot, distance);
    Rgb lightColour = light.colour * a;
    const double cosLight = normal.dot(toLight);
    double dA = 0.0, dc = 0.0;
    bool mayBeOff = false;
    if (u) {
        if (light.spotlight || light.fadePower > 0.0) dA = pencils::attenuationVariation(light, cosSpot, distance, dL, dDistance);
        dc = u->normalError + dL;
        double colourMax = light.colour.abs().maxCoeff();
        if ((a + dA) * colourMax < kEpsilon || cosLight + dc < kEpsilon) return Rgb::Zero(); // off everywhere in reach
        mayBeOff = (a - dA) * colourMax < kEpsilon || cosLight - dc < kEpsilon;
        if (mayBeOff && ((lightColour.abs() < kEpsilon).all() || cosLight < kEpsilon)) {
            u->ok = false; // off here, on nearby: no bound from this side
            return Rgb::Zero();
        }
        if (!light.shadowless && !clear) {
            u->ok = false; // shadow rays from an uncertain point: no bound
            return Rgb::Zero();
        }
    }
    if ((lightColour.abs() < kEpsilon).all()) return Rgb::Zero();
    if (cosLight < kEpsilon) return Rgb::Zero(); // the light is behind the surface

    if (!light.shadowless && !clear) {
        const auto index = static_cast<std::size_t>(&light - scene_.lights.data());
        if (hints.crossedLights && index < 64 && (hints.crossedLights >> index & 1u)) {
            // What shadow() would find: the crossings, each filtered as it filters them (a
            // filter of zero ends in the same nothing as its full shadow).
            const int crossings = (hints.crossedTwice >> index & 1u) ? 2 : 1;
            for (int k = 0; k < crossings; ++k) {
                lightColour *= hints.crossedFilters[index];
                if ((lightColour.abs() < kEpsilon).all()) return Rgb::Zero();
            }
        } else if (!shadow(point, toLight, distance, interiors, lightColour, hints.occluders, counters, scratch)) {
            return Rgb::Zero();
        }
    }
    if (!((lightColour.abs() > kEpsilon).any())) return Rgb::Zero();
    const Rgb rgb = pigment.rgb();
    Rgb out = Rgb::Zero();
    double diffuse = 0.0, dDiffuse = 0.0; // the diffuse intensity and its possible change
    if (finish.diffuse > 0.0) {
        double c = cosLight;
        diffuse = finish.brilliance != 1.0 ? power(std::abs(c), finish.brilliance) : std::abs(c);
        out += diffuse * finish.diffuse * att * rgb * lightColour;
        if (u) dDiffuse = finish.brilliance != 1.0 ? pencils::powerVariation(c, diffuse, finish.brilliance, dc) : dc;
    }
    if (light.shadowless && !u) return out; // fill lights give no highlights
    auto tint = [&](double c) {
        return finish.metallic <= 0.0 ? Rgb(Rgb::Ones()) : Rgb(1.0 + finish.metallic * (1.0 - metallicF(c)) * (rgb - 1.0));
    };
    double highlight = 0.0, dHighlight = 0.0; // phong + specular intensity and its possible change
    if (!light.shadowless) {
        if (finish.phong > 0.0) {
            Vec3 r = eye.direction - 2.0 * eye.direction.dot(normal) * normal;
            double c = r.dot(toLight);
            double v = 0.0;
            if (c > 0.0) {
                v = power(c, finish.phongSize);
                highlight += (finish.phongSize < 60 || c > 0.0008) ? finish.phong * v : 0.0;
            }
            if (u) {
                // R = d - 2 (d.n) n moves by <= 3 dd + 4 dn, L by dL; the cut-off may switch within reach.
                double delta = 4.0 * u->normalError + 3.0 * u->directionError + dL;
                double var = c > 0.0 ? pencils::powerVariation(c, v, finish.phongSize, delta)
                                     : (c + delta > 0.0 ? std::pow(c + delta, finish.phongSize) : 0.0);
                if (finish.phongSize >= 60 && std::abs(c - 0.0008) <= delta) var = std::max(var, v) + std::pow(0.0008 + delta, finish.phongSize);
                dHighlight += finish.phong * var;
            }
        }
        if (finish.specular > 0.0) {
            Vec3 h = 0.5 * (-eye.direction + toLight);
            double hl = h.norm();
            const double dH = u ? dL + u->directionError : 0.0; // H = (L - d) / 2 moves by <= dH / 2
            if (u && hl - 0.5 * dH < 1e-6) {
                u->ok = false;
                return Rgb::Zero();
            }
            if (hl > 0.0) {
                double c = h.dot(normal) / hl, s = finish.roughness != 0.0 ? 1.0 / finish.roughness : 0.0;
                double v = c > 0.0 ? power(c, s) : 0.0;
                highlight += c > 0.0 ? finish.specular * v : 0.0;
                if (u) {
                    double delta = u->normalError + dH / (hl - 0.5 * dH);
                    double var = c > 0.0 ? pencils::powerVariation(c, v, s, delta) : (c + delta > 0.0 ? std::pow(c + delta, s) : 0.0);
                    dHighlight += finish.specular * var;
                }
            }
        }
        if (highlight > 0.0) out += highlight * Rgb(lightColour * tint(cosLight));
    }
    if (u) {
        Rgb t = tint(cosLight), dT = Rgb::Zero();
        if (finish.metallic > 0.0) dT = (tint(std::min(cosLight + dc, 1.0)) - t).abs().max((t - tint(std::max(cosLight - dc, -1.0))).abs());
        for (int k = 0; k < 3; ++k) {
            double lc = std::abs(lightColour[k]), dLc = std::abs(light.colour[k]) * dA;
            double D = finish.diffuse * att * rgb[k] * diffuse, dD = finish.diffuse * att * std::abs(rgb[k]) * dDiffuse;
            double H = highlight * t[k], dH = dHighlight * (std::abs(t[k]) + dT[k]) + highlight * dT[k];
            double change = dLc * (std::abs(D) + std::abs(H) + dD + dH) + lc * (dD + dH);
            if (mayBeOff) change += std::abs(out[k]);
            u->bound[k] += change;
        }
    }
    return out;
}

bool ExactTracer::shadow(const Vec3& point, const Vec3& toLight, double distance, const InteriorStack& eyeInteriors,
                         Rgb& colour, const std::vector<const Primitive*>* occluders, RayCounters& counters,
                         std::vector<Hit>& scratch) const {
    // TracePointLightShadowRay without the per-thread blocker cache (which makes POV-Ray's
    // terminator pixels depend on the pixel order): from the point itself, no offset. The
    // shadow ray starts inside the interiors the eye ray was in, and interior fade applies to
    // the stretches it travels inside them (ComputeShadowTexture).
    Ray ray{point, toLight};
    if (geometry_.opaqueShadows()) {
        // Every hit blocks completely, so the first found decides; the nearest-hit loop below
        // would stop at the nearest one with the same answer (its range check made the bound).
        ++counters.shadow;
        if (!geometry_.occluded(ray, distance - kSmallTolerance, occluders, scratch, counters)) return true;
        colour = Rgb::Zero();
        return false;
    }
    InteriorStack interiors = eyeInteriors;
    double remaining = distance;
    for (int guard = 0; guard < 1000; ++guard) {
        ++counters.shadow;
        Hit hit;
        bool found = occluders ? geometry_.nearestAmong(*occluders, ray, remaining, true, hit, scratch, counters)
                               : geometry_.nearest(ray, remaining, true, hit, scratch, counters);
        if (!found) return true;
        if (!(hit.depth < remaining - kSmallTolerance && hit.depth > kSmallTolerance)) return true;
        const Primitive& p = *hit.primitive;
        if (p.opaque || !p.texture) {
            colour = Rgb::Zero();
            return false;
        }
        const Texture& texture = textureSeen(hit, ray);
        Colour c = pigmentAt(texture.pigment, hit.point);
        if (!texture.layered()) {
            if (std::abs(c.filter) + std::abs(c.transmit) < scene_.settings.adcBailout) {
                colour = Rgb::Zero();
                return false;
            }
            colour *= transmitted(c);
        } else {
            // A layered texture lets through what every layer lets through; next to nothing
            // is a full shadow (ComputeShadowTexture, ComputeShadowColour).
            Rgb through = transmitted(c);
            for (const TextureLayer& l : texture.below) through *= transmitted(pigmentAt(l.pigment, hit.point));
            if (through.abs().sum() / 3.0 < scene_.settings.adcBailout) {
                colour = Rgb::Zero();
                return false;
            }
            colour *= through;
        }
        if (const Interior* in = p.interior) {
            // Shadow rays, unlike eye rays, also need fade_power > 0 (ComputeShadowTexture).
            if (interiors.contains(in) && in->fadePower > 0.0 && std::abs(in->fadeDistance) > kEpsilon)
                colour *= interiorFade(*in, hit.depth);
            if (!interiors.remove(in)) interiors.push(in);
        }
        if ((colour.abs() < kEpsilon).all()) return false;
        remaining -= hit.depth;
        ray.origin = hit.point;
    }
    return true;
}

SecondaryRay ExactTracer::reflection(const Vec3& point, const Ray& ray, const Vec3& normal, double weight, int level,
                                     const InteriorStack& interiors, RayCounters& counters, const Vec3* raw) const {
    ++counters.reflection;
    SecondaryRay s;
    s.kind = SecondaryRay::Kind::Reflection;
    Vec3 d = ray.direction - 2.0 * ray.direction.dot(normal) * normal;
    if (raw) {
        // A perturbed normal may send the ray into the surface: mirrored about the raw normal
        // instead where it already reflects behind the perturbed one, else reflected back out.
        const double n = d.dot(*raw);
        if (n < 0.0) {
            if (d.dot(normal) < 0.0) d = ray.direction - 2.0 * ray.direction.dot(*raw) * *raw;
            else d += -2.0 * n * *raw;
        }
    }
    s.ray = Ray{point, d.normalized()};
    s.weight = weight;
    s.level = level;
    s.interiors = interiors;
    return s;
}

SecondaryRay ExactTracer::refraction(const Vec3& point, const Ray& ray, const Vec3& normal, const Interior* interior,
                                     double weight, int level, const InteriorStack& interiors,
                                     RayCounters& counters, const Vec3* raw) const {
    // The interior stack decides the relative ior: nested objects count as outside their
    // containers, overlaps belong to the object met last (ComputeRefraction).
    InteriorStack next = interiors;
    double ior;
    if (next.empty()) {
        next.push(interior);
        ior = 1.0 / interior->ior;
    } else if (interior == next.back()) {
        next.remove(interior);
        ior = next.empty() ? interior->ior : interior->ior / next.back()->ior;
    } else if (next.remove(interior)) {
        ior = 1.0;
    } else {
        ior = next.back()->ior / interior->ior;
        next.push(interior);
    }
    if (std::abs(ior - 1.0) < kEpsilon) {
        // Same medium on both sides: the ray continues, and its trace level is not increased.
        SecondaryRay s;
        s.kind = SecondaryRay::Kind::Continued;
        s.ray = Ray{point, ray.direction};
        s.weight = weight;
        s.level = level;
        s.continued = true;
        s.interiors = next;
        return s;
    }
    // The normal faces the ray unless a perturbation turned it away; then the refraction is
    // about its opposite.
    double n = ray.direction.dot(normal);
    Vec3 local = normal;
    if (n <= 0.0) n = -n;
    else local = -normal;
    double t = 1.0 + ior * ior * (n * n - 1.0);
    if (t < 0.0) {
        SecondaryRay s = reflection(point, ray, normal, weight, level, interiors, counters, raw);
        s.kind = SecondaryRay::Kind::InternalReflection;
        return s;
    }
    t = ior * n - std::sqrt(t);
    ++counters.refraction;
    SecondaryRay s;
    s.kind = SecondaryRay::Kind::Refraction;
    s.ray = Ray{point, ior * ray.direction + t * local};
    s.weight = weight;
    s.level = level;
    s.interiors = next;
    return s;
}

} // namespace pencil::exact
