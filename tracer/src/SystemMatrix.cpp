#include "SystemMatrix.h"

#include <cmath>

namespace pencil::pencils {

SystemMatrix transferMatrix(double z, double k) {
    SystemMatrix t = SystemMatrix::Identity();
    t.block<2, 2>(0, 2) = (z / k) * Mat2::Identity();
    return t;
}

SystemMatrix basisChange(const ReferencePlane& from, const Vec3& toE1, const Vec3& toE2) {
    // Components in the new basis: c'_i = to_i . (c_1 from.e1 + c_2 from.e2), for x and s alike.
    Mat2 r;
    r << toE1.dot(from.e1), toE1.dot(from.e2), toE2.dot(from.e1), toE2.dot(from.e2);
    SystemMatrix t = SystemMatrix::Zero();
    t.block<2, 2>(0, 0) = r;
    t.block<2, 2>(2, 2) = r;
    return t;
}

Mat2 curvatureMatrix(const Quadric& q, const Vec3& x, const Vec3& t1, const Vec3& t2, const Vec3& incident) {
    Vec3 half = q.A * x + q.b; // half the gradient
    double len = half.norm();
    Mat2 w;
    w << t1.dot(q.A * t1), t1.dot(q.A * t2), t2.dot(q.A * t1), t2.dot(q.A * t2);
    w /= len;
    // N points along the ray: the shape operator of -n is -W.
    return half.dot(incident) >= 0 ? w : Mat2(-w);
}

Interface makeInterface(const Quadric& q, const Vec3& point, const Vec3& incident, double k, double kOut,
                        bool reflect) {
    Interface i;
    i.point = point;
    i.incident = incident;
    i.k = k;
    i.kOut = reflect ? k : kOut;
    Vec3 n = q.gradient(point).normalized();
    if (n.dot(incident) < 0) n = -n;
    i.normal = n;
    i.cosIn = incident.dot(n);
    Vec3 e2 = incident.cross(n);
    if (e2.norm() < 1e-12) {
        // Normal incidence: any unit vector perpendicular to the ray.
        Vec3 helper = std::abs(incident.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
        e2 = incident.cross(helper);
    }
    e2.normalize();
    i.e2 = e2;
    i.e1 = e2.cross(incident);
    i.t1 = e2.cross(n);
    i.t2 = e2;
    if (reflect) {
        i.outgoing = incident - 2.0 * incident.dot(n) * n;
    } else {
        // Snell in vector form: k' d' = k d + (k' cos' - k cos) N with N along the ray.
        double eta = k / kOut;
        double c2 = 1.0 - eta * eta * (1.0 - i.cosIn * i.cosIn);
        if (c2 < 0.0) {
            i.totalInternalReflection = true;
            i.outgoing = incident - 2.0 * incident.dot(n) * n;
            i.kOut = k;
            reflect = true;
        } else {
            i.outgoing = eta * incident + (std::sqrt(c2) - eta * i.cosIn) * n;
        }
    }
    i.outgoing.normalize();
    i.cosOut = i.outgoing.dot(n);
    i.e1Out = e2.cross(i.outgoing);
    i.Q = curvatureMatrix(q, point, i.t1, i.t2, incident);
    return i;
}

SystemMatrix interfaceMatrix(const Interface& i) {
    Mat2 theta = Vec2(i.cosIn, 1.0).asDiagonal();
    Mat2 thetaOut = Vec2(i.cosOut, 1.0).asDiagonal();
    Mat2 thetaInv = Vec2(1.0 / i.cosIn, 1.0).asDiagonal();
    Mat2 thetaOutInv = Vec2(1.0 / i.cosOut, 1.0).asDiagonal();
    double h = i.kOut * i.cosOut - i.k * i.cosIn;
    SystemMatrix t = SystemMatrix::Zero();
    t.block<2, 2>(0, 0) = thetaOut * thetaInv;
    t.block<2, 2>(2, 0) = h * thetaOutInv * i.Q * thetaInv;
    t.block<2, 2>(2, 2) = thetaOutInv * theta;
    return t;
}

Vec2 focalDistances(const SystemMatrix& t, double kOut, int* count) {
    // det(B + w D) = det D w^2 + beta w + det B with w = z / k', solved in the cancellation-free
    // pair q / a, c / q (D^-1 B would divide by det D, which vanishes for a collimated pencil).
    // B and D are first scaled by powers of two (exactly) to a largest entry in [1, 2): det D
    // of a tiny D would underflow to 0 and lose a root.
    Mat2 B = t.block<2, 2>(0, 2), D = t.block<2, 2>(2, 2);
    Vec2 z = Vec2::Zero();
    int n = 0;
    double sB = B.cwiseAbs().maxCoeff(), sD = D.cwiseAbs().maxCoeff();
    if (!(sD > 0.0) || !std::isfinite(sD) || !std::isfinite(sB)) {
        if (count) *count = 0; // D = 0: collimated in every direction (or no matrix at all)
        return z;
    }
    const int eB = sB > 0.0 ? std::ilogb(sB) : 0, eD = std::ilogb(sD);
    B = B.unaryExpr([eB](double x) { return std::scalbn(x, -eB); });
    D = D.unaryExpr([eD](double x) { return std::scalbn(x, -eD); });
    double a = D.determinant(), c = B.determinant();
    double beta = B(0, 0) * D(1, 1) + D(0, 0) * B(1, 1) - B(0, 1) * D(1, 0) - D(0, 1) * B(1, 0);
    auto keep = [&](double w) {
        double zk = kOut * std::scalbn(w, eB - eD);
        if (std::isfinite(zk)) z[n++] = zk;
    };
    if (a == 0.0) {
        if (beta != 0.0) keep(-c / beta);
    } else {
        double disc = beta * beta - 4.0 * a * c;
        if (disc >= 0.0) {
            double q = -0.5 * (beta + std::copysign(std::sqrt(disc), beta));
            if (q != 0.0) {
                keep(q / a);
                keep(c / q);
            } else {
                keep(0.0); // beta = c = 0: a double root at 0
                keep(0.0);
            }
        }
    }
    if (n == 2 && z[0] > z[1]) std::swap(z[0], z[1]);
    if (count) *count = n;
    return z;
}

} // namespace pencil::pencils
