#pragma once
// Two doubles in one SSE2 register, and the few operations the lane-wise laws need (the bond
// law, the pair contact law). A law written once as a template on T = double (one item) or
// T = Lanes (two items, one per lane) performs the same IEEE operations in the same order
// either way (the build contracts nothing: -ffp-contract=off), so an item's result is bitwise
// the same whichever way, and beside whichever partner, it is computed.
#include <emmintrin.h>

#include <cmath>

#include "flail/core/types.hpp"

namespace flail::simd {

using Lanes = double __attribute__((vector_size(16)));

inline double lane_sqrt(double x) { return std::sqrt(x); }
// The SSE2 intrinsics (sqrtpd, andnpd) compile with GCC and clang alike (the sanitizer builds).
inline Lanes lane_sqrt(Lanes x) { return (Lanes)_mm_sqrt_pd((__m128d)x); }
inline double lane_abs(double x) { return std::abs(x); }
inline Lanes lane_abs(Lanes x) { return (Lanes)_mm_andnot_pd(_mm_set1_pd(-0.0), (__m128d)x); }  // clears the sign
template <class T>
inline T splat(double x) {
  return T{} + x;
}
// {a b}[I], {a b}[J] (0, 1: a's lanes; 2, 3: b's), GCC's __builtin_shuffle or clang's
// __builtin_shufflevector: one shufpd / unpck either way.
template <int I, int J>
inline Lanes shuffle(Lanes a, Lanes b) {
#if defined(__clang__)
  return __builtin_shufflevector(a, b, I, J);
#else
  using Pick = long long __attribute__((vector_size(16)));
  return __builtin_shuffle(a, b, Pick{I, J});
#endif
}
template <class M>
inline double lane_select(M m, double a, double b) {
  return m ? a : b;
}
template <class M>
inline Lanes lane_select(M m, Lanes a, Lanes b) {
  return m ? a : b;
}

template <class T>
struct V3 {
  T x, y, z;
};
template <class T>
inline V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
inline V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
inline V3<T> operator-(const V3<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
inline V3<T> operator*(const T& s, const V3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
inline T dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
inline V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T, class M>
inline V3<T> select(M m, const V3<T>& a, const V3<T>& b) {
  return {lane_select(m, a.x, b.x), lane_select(m, a.y, b.y), lane_select(m, a.z, b.z)};
}
inline V3<double> v3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 vec3(const V3<double>& v) { return {v.x, v.y, v.z}; }
inline V3<Lanes> v3(const Vec3& a, const Vec3& b) { return {Lanes{a.x(), b.x()}, Lanes{a.y(), b.y()}, Lanes{a.z(), b.z()}}; }
inline Vec3 lane(const V3<Lanes>& v, int l) { return {v.x[l], v.y[l], v.z[l]}; }
// Whether any lane of a comparison's mask is set (for a branch around work that only some
// contacts need; the selects after it decide what each lane keeps).
inline bool any_lane(bool m) { return m; }
template <class M>
requires(sizeof(M) == 16) inline bool any_lane(M m) { return (m[0] | m[1]) != 0; }
inline Lanes lane_max(Lanes a, Lanes b) { return a < b ? b : a; }  // std::max's rule, per lane
inline double lane_max(double a, double b) { return std::max(a, b); }
// x^y lane by lane (std::pow on each: a lane's value does not depend on its partner).
inline double lane_pow(double x, double y) { return std::pow(x, y); }
inline Lanes lane_pow(Lanes x, double y) { return Lanes{std::pow(x[0], y), std::pow(x[1], y)}; }

}  // namespace flail::simd
