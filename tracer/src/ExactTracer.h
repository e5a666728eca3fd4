#pragma once
// Exact (one ray per pixel) ray tracing with POV-Ray 3.7's shading rules: ambient, diffuse,
// brilliance, phong, specular, metallic; point, spot and parallel lights with fade; shadows
// through filter/transmit; reflection (plain, falloff, fresnel, metallic, exponent,
// conserve_energy); refraction with the interior stack, total internal reflection and fade.
#include "SceneGeometry.h"

#include <array>

namespace pencil::exact {

// The interiors a ray is inside, innermost last (POV-Ray's ray interior list).
struct InteriorStack {
    std::array<const Interior*, 16> items{};
    int size = 0;
    bool empty() const { return size == 0; }
    const Interior* back() const { return items[size - 1]; }
    bool contains(const Interior* i) const {
        for (int k = 0; k < size; ++k)
            if (items[k] == i) return true;
        return false;
    }
    void push(const Interior* i) {
        if (size < static_cast<int>(items.size())) items[size++] = i;
    }
    bool remove(const Interior* i) {
        for (int k = size - 1; k >= 0; --k)
            if (items[k] == i) {
                for (int j = k; j + 1 < size; ++j) items[j] = items[j + 1];
                --size;
                return true;
            }
        return false;
    }
};

class ExactTracer {
public:
    ExactTracer(const Scene& scene, const SceneGeometry& geometry);

    // POV-Ray's TraceRay: black past max_trace_level or below adc_bailout.
    Rgb trace(const Ray& ray, double weight, int level, const InteriorStack& interiors, bool continued,
              RayCounters& counters, std::vector<Hit>& scratch) const;

private:
    const Scene& scene_;
    const SceneGeometry& geometry_;
    double effectiveVersion_;
    Rgb background_;

    Rgb shade(const Hit& hit, const Ray& ray, double weight, int level, const InteriorStack& interiors,
              RayCounters& counters, std::vector<Hit>& scratch) const;
    Rgb lightContribution(const LightSource& light, const Vec3& point, const Vec3& normal, const Ray& eye,
                          const InteriorStack& interiors, const Colour& pigment, const Finish& finish, double att, RayCounters& counters,
                          std::vector<Hit>& scratch) const;
    // Attenuates `colour` by the objects between point and the light; false when fully blocked.
    bool shadow(const Vec3& point, const Vec3& toLight, double distance, const InteriorStack& eyeInteriors, Rgb& colour,
                RayCounters& counters, std::vector<Hit>& scratch) const;
    Rgb reflect(const Vec3& point, const Ray& ray, const Vec3& normal, double weight, int level,
                const InteriorStack& interiors, RayCounters& counters, std::vector<Hit>& scratch) const;
    // Returns true on total internal reflection (its colour then is not filtered).
    bool refract(const Vec3& point, const Ray& ray, const Vec3& normal, const Interior* interior, double weight,
                 int level, const InteriorStack& interiors, Rgb& colour, RayCounters& counters,
                 std::vector<Hit>& scratch) const;
};

// The pigment's colour at a world point (solid colour or checker).
Colour pigmentAt(const Pigment& pigment, const Vec3& point);

} // namespace pencil::exact
