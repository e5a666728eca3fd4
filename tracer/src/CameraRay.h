#pragma once
// The primary ray of a pixel for each of POV-Ray 3.7's camera types (tracepixel.cpp
// SetupCamera and CreateCameraRay), re-derived.
#include "Primitive.h"
#include "pencil/parser/Scene.h"

namespace pencil::exact {

class CameraRays {
public:
    CameraRays(const Camera& camera, int width, int height);
    // The ray through the centre of pixel (px, py); false where the projection has none (outside
    // a fisheye's or omnimax's circle): POV-Ray leaves such a pixel black.
    bool at(int px, int py, Ray& out) const;

private:
    Camera::Projection projection_;
    Vec3 location_, direction_, right_, up_; // normalised for the projections that want it
    double lengthRight_ = 1, lengthUp_ = 1, aspect_ = 1, angle_ = 90, hAngle_ = 360, vAngle_ = 180;
    int width_ = 1, height_ = 1;
};

} // namespace pencil::exact
