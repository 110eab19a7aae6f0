#pragma once
// Small 2-D vector arithmetic on flockid::Vec2, for the behaviours' geometry.
// The operators live in namespace behaviors, so code outside it brings them in with
// `using namespace behaviors;` (flockid::Vec2 itself stays a plain aggregate).

#include <cmath>

#include "flockid/types.hpp"

namespace behaviors {

using flockid::Vec2;

/// Component-wise sum.
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
/// Component-wise difference.
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
/// Negation.
inline Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
/// Scaling by a scalar.
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
/// Scaling by a scalar.
inline Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
/// In-place sum.
inline Vec2& operator+=(Vec2& a, Vec2 b) { a.x += b.x; a.y += b.y; return a; }
/// In-place difference.
inline Vec2& operator-=(Vec2& a, Vec2 b) { a.x -= b.x; a.y -= b.y; return a; }

/// Dot product.
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z component of the 3-D cross product (positive when b is counter-clockwise of a).
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
/// Euclidean length. sqrt rather than std::hypot: our lengths are metres, far from overflow,
/// and glibc's hypot costs several times more (4% of a 1,000-sheep tick).
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
/// Squared length.
inline double norm2(Vec2 a) { return a.x * a.x + a.y * a.y; }
/// Distance between two points.
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
/// Unit vector along `a`; the zero vector stays zero (so an absent term adds nothing).
inline Vec2 unit(Vec2 a) {
  const double n = norm(a);
  return n > 0.0 ? Vec2{a.x / n, a.y / n} : Vec2{};
}
/// Unit vector at angle `theta` (rad, counter-clockwise from +x).
inline Vec2 fromAngle(double theta) { return {std::cos(theta), std::sin(theta)}; }
/// Angle of `a` (rad, in (-pi, pi]).
inline double angleOf(Vec2 a) { return std::atan2(a.y, a.x); }
/// `a` rotated counter-clockwise by 90 degrees.
inline Vec2 perpendicular(Vec2 a) { return {-a.y, a.x}; }
/// `a` rotated counter-clockwise by `theta` rad.
inline Vec2 rotated(Vec2 a, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}
/// `angle` wrapped into [-pi, pi).
inline double wrapAngle(double angle) {
  constexpr double kPi = 3.14159265358979323846;
  angle = std::fmod(angle + kPi, 2.0 * kPi);
  if (angle < 0.0) angle += 2.0 * kPi;
  return angle - kPi;
}

}  // namespace behaviors
