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

}  // namespace core
}  // namespace adpack
