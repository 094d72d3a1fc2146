#pragma once
/// \file quaternion.h
/// Quaternion<F>: w + x i + y j + z k over an exact field F (Rational, QSqrt2, ...).
/// Unit quaternions over Q(sqrt2) are the SU(2) lifts of the cube rotations; the product is
/// Hamilton's, so (i j = k) and q -> R(q) is a homomorphism onto SO(3).
#include <array>
#include <string>

namespace cubemono {

template <class F>
struct Quaternion {
  F w, x, y, z;  // scalar part w, vector part (x, y, z)

  Quaternion operator*(const Quaternion& o) const {
    return {w * o.w - x * o.x - y * o.y - z * o.z, w * o.x + x * o.w + y * o.z - z * o.y,
            w * o.y - x * o.z + y * o.w + z * o.x, w * o.z + x * o.y - y * o.x + z * o.w};
  }
  Quaternion operator-() const { return {-w, -x, -y, -z}; }
  Quaternion operator+(const Quaternion& o) const { return {w + o.w, x + o.x, y + o.y, z + o.z}; }
  Quaternion operator-(const Quaternion& o) const { return {w - o.w, x - o.x, y - o.y, z - o.z}; }
  bool operator==(const Quaternion& o) const { return w == o.w && x == o.x && y == o.y && z == o.z; }
  bool operator!=(const Quaternion& o) const { return !(*this == o); }

  /// The conjugate w - x i - y j - z k (the inverse of a unit quaternion).
  Quaternion conj() const { return {w, -x, -y, -z}; }
  /// w^2 + x^2 + y^2 + z^2.
  F norm2() const { return w * w + x * x + y * y + z * z; }
};

/// "w x y z" with each component written by the field's to_string.
template <class F>
std::string to_string(const Quaternion<F>& q) {
  return to_string(q.w) + " " + to_string(q.x) + " " + to_string(q.y) + " " + to_string(q.z);
}

}  // namespace cubemono
