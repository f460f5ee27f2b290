// adpack core: a plain 3-vector for the contact law (no heap, no virtuals, all inline).
#pragma once

#include <cmath>

namespace adpack {
namespace core {

struct Vec3 {
  double x, y, z;
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator*(double s, const Vec3& a) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator/(const Vec3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
inline Vec3& operator+=(Vec3& a, const Vec3& b) {
  a = a + b;
  return a;
}
inline Vec3& operator-=(Vec3& a, const Vec3& b) {
  a = a - b;
  return a;
}

constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double norm2(const Vec3& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(norm2(a)); }

// True when a squared length can be trusted: neither underflowed nor overflowed (nor NaN).
constexpr bool squared_length_in_range(double length2) { return length2 > 1e-290 && length2 < 1e290; }

// |a| without overflow or underflow of the squares: the slow path for vectors whose squared length
// is out of range (used by the spring clamps, which must work for any finite history).
inline double norm_scaled(const Vec3& a) {
  const double length2 = norm2(a);
  if (squared_length_in_range(length2)) return std::sqrt(length2);
  const double ax = std::fabs(a.x), ay = std::fabs(a.y), az = std::fabs(a.z);
  const double largest = ax > ay ? (ax > az ? ax : az) : (ay > az ? ay : az);
  if (!(largest > 0.0) || !std::isfinite(largest)) return largest;
  return largest * norm(a / largest);
}

// |a| from its squared length a2 = norm2(a), already formed: the square root where a2 is in range, else
// norm_scaled.
inline double length_from_squared(const Vec3& a, double a2) {
  return squared_length_in_range(a2) ? std::sqrt(a2) : norm_scaled(a);
}

// |a| <= limit (limit >= 0, a2 = norm2(a)) decided on squares where a2 is in range, so the common case needs
// no square root; limit² may under- or overflow, and against an a2 in range the comparison still orders like
// the lengths.
inline bool length_at_most(const Vec3& a, double a2, double limit) {
  return squared_length_in_range(a2) ? a2 <= limit * limit : norm_scaled(a) <= limit;
}

}  // namespace core
}  // namespace adpack
