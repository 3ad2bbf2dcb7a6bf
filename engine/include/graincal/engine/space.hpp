#pragma once
// The dimension of a simulation, as a type. Plane strain (D = 2) keeps sphere centres in the
// x–y plane with one rotation about z; 3D is the full rigid-body motion of spheres. Everything
// else in the engine is written once, as a template over Space<D>, so both modes share one code
// path (the approach of HOOMD-blue's evaluators: the loop is generic, the algebra is a type).
//
// In plane strain an angular quantity (angular velocity, torque, rolling rotation) is the scalar
// z-component; in 3D it is a vector.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace graincal {

template <int D>
struct Space;

template <>
struct Space<2> {
    static constexpr int dim = 2;
    using Vec = Eigen::Vector2d;
    using Ang = double;
    /// Tangential history: the tangent plane of an in-plane contact is the line t = ẑ × n, so the
    /// accumulated displacement is a scalar along it, carried with the contact exactly.
    using Shear = double;

    static Vec zero() { return Vec::Zero(); }
    static Ang zeroAng() { return 0.0; }
    static Shear zeroShear() { return 0.0; }
    /// The in-plane tangent ẑ × n.
    static Vec tangent(const Vec& n) { return Vec(-n.y(), n.x()); }
    /// z-component of a × b.
    static Ang cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }
    /// ω ẑ × r.
    static Vec cross(Ang w, const Vec& r) { return Vec(-w * r.y(), w * r.x()); }
    static double dot(Ang a, Ang b) { return a * b; }
    static double norm(Ang a) { return std::abs(a); }
    /// Rolling acts on the part of a relative rotation that is not a twist about the normal;
    /// in plane strain every rotation is about z, perpendicular to the in-plane normal.
    static Ang tangentialPart(Ang w, const Vec&) { return w; }
    static bool finite(const Vec& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
};

template <>
struct Space<3> {
    static constexpr int dim = 3;
    using Vec = Eigen::Vector3d;
    using Ang = Eigen::Vector3d;
    using Shear = Eigen::Vector3d;

    static Vec zero() { return Vec::Zero(); }
    static Ang zeroAng() { return Ang::Zero(); }
    static Shear zeroShear() { return Shear::Zero(); }
    static Vec cross(const Vec& a, const Vec& b) { return a.cross(b); }
    static double dot(const Ang& a, const Ang& b) { return a.dot(b); }
    static double norm(const Ang& a) { return a.norm(); }
    static Ang tangentialPart(const Ang& w, const Vec& n) { return w - w.dot(n) * n; }
    static bool finite(const Vec& v) { return v.allFinite(); }
};

}  // namespace graincal
