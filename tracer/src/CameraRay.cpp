#include "CameraRay.h"

#include <Eigen/Geometry>
#include <cmath>

namespace pencil::exact {

using P = Camera::Projection;

CameraRays::CameraRays(const Camera& c, int width, int height)
    : projection_(c.projection), location_(c.position), direction_(c.direction), right_(c.right), up_(c.up),
      lengthRight_(c.right.norm()), lengthUp_(c.up.norm()), angle_(c.angle), hAngle_(c.hAngle), vAngle_(c.vAngle),
      width_(width), height_(height) {
    // SetupCamera: each projection's aspect ratio, and which want unit vectors.
    bool normalise = true;
    switch (projection_) {
    case P::Cylinder1:
    case P::Cylinder3: aspect_ = lengthUp_; break;
    case P::Cylinder2:
    case P::Cylinder4: aspect_ = lengthRight_; break;
    case P::UltraWideAngle: aspect_ = lengthUp_ / lengthRight_; break;
    case P::Omnimax:
    case P::Fisheye: aspect_ = lengthRight_ / lengthUp_; break;
    default:
        aspect_ = lengthRight_ / lengthUp_;
        normalise = false;
        break;
    }
    if (normalise) {
        right_.normalize();
        up_.normalize();
        direction_.normalize();
    }
}

bool CameraRays::at(int px, int py, Ray& out) const {
    // Pixel centres: x0 in (-0.5, 0.5) left to right, y0 in (-0.5, 0.5) bottom to top.
    const double x0 = (px + 0.5) / width_ - 0.5;
    const double y0 = 0.5 - (py + 0.5) / height_;
    Vec3 origin = location_, d = direction_;
    // The fisheye and omnimax disc: polar coordinates of the pixel in [-1, 1]^2.
    auto polar = [](double x, double y, double& phi) {
        const double rad = std::sqrt(x * x + y * y);
        phi = rad == 0.0 ? 0.0 : x < 0.0 ? M_PI - std::asin(y / rad) : std::asin(y / rad);
        return rad;
    };
    switch (projection_) {
    case P::Perspective: d = direction_ + x0 * right_ + y0 * up_; break;
    case P::Orthographic:
        d = direction_;
        origin = location_ + x0 * right_ + y0 * up_;
        break;
    case P::Fisheye: {
        double phi;
        const double rad = polar(2.0 * x0 * lengthRight_, 2.0 * y0 * lengthUp_, phi);
        if (rad > 1.0) return false;
        const double theta = rad * angle_ * M_PI / 360.0;
        d = std::cos(phi) * std::sin(theta) * right_ + std::sin(phi) * std::sin(theta) * up_ + std::cos(theta) * direction_;
        break;
    }
    case P::Omnimax: {
        double x = 2.0 * x0, y = 2.0 * y0;
        if (aspect_ > 1.0) {
            if (aspect_ > 1.283458) {
                x *= aspect_ / 1.283458;
                y = (y - 1.0) / 1.283458 + 1.0;
            } else {
                y = (y - 1.0) / aspect_ + 1.0;
            }
        } else {
            y /= aspect_;
        }
        double phi;
        const double rad = polar(x, y, phi);
        if (rad > 1.0) return false;
        const double theta = 1.411269 * rad - 0.09439 * rad * rad * rad + 0.25674 * std::pow(rad, 5);
        const double sx = std::sin(phi), sy = std::sin(theta), cy = std::cos(theta);
        if (sx * sy < std::tan(135.0 * M_PI / 180.0) * cy) return false;
        d = std::cos(phi) * sy * right_ + sx * sy * up_ + cy * direction_;
        break;
    }
    case P::Panoramic: {
        const double x = (1.0 - (x0 + 0.5)) * M_PI, y = M_PI / 2 * (2.0 * y0);
        const double ty = std::abs(M_PI / 2 - std::abs(y)) < kEpsilon ? (y > 0.0 ? kBoundHuge : -kBoundHuge) : std::tan(y);
        d = std::cos(x) * right_ + ty * up_ + std::sin(x) * direction_;
        break;
    }
    case P::UltraWideAngle: {
        const double x = x0 * angle_ * M_PI / 180.0, y = y0 * angle_ * aspect_ * M_PI / 180.0;
        d = std::sin(x) * right_ + std::sin(y) * up_ + std::cos(x) * std::cos(y) * direction_;
        break;
    }
    case P::Cylinder1: {
        const double x = x0 * angle_ * M_PI / 180.0;
        d = std::sin(x) * right_ + y0 * aspect_ * up_ + std::cos(x) * direction_;
        break;
    }
    case P::Cylinder2: {
        const double y = y0 * angle_ * M_PI / 180.0;
        d = x0 * aspect_ * right_ + std::sin(y) * up_ + std::cos(y) * direction_;
        break;
    }
    case P::Cylinder3: {
        const double x = x0 * angle_ * M_PI / 180.0;
        d = std::sin(x) * right_ + std::cos(x) * direction_;
        origin = location_ + y0 * aspect_ * up_;
        break;
    }
    case P::Cylinder4: {
        const double y = y0 * angle_ * M_PI / 180.0;
        d = std::sin(y) * up_ + std::cos(y) * direction_;
        origin = location_ + x0 * aspect_ * right_;
        break;
    }
    case P::Spherical: {
        // Latitude about right, then longitude about up (Compute_Axis_Rotation_Transform is a
        // right-handed rotation by the angle about the normalised axis).
        const double lat = y0 * vAngle_ / 360.0 * 2.0 * M_PI, lon = x0 * hAngle_ / 360.0 * 2.0 * M_PI;
        const Vec3 v = Eigen::AngleAxisd(-lat, right_.normalized()) * direction_;
        d = Eigen::AngleAxisd(lon, up_.normalized()) * v;
        break;
    }
    }
    out = Ray{origin, d.normalized()};
    return true;
}

} // namespace pencil::exact
