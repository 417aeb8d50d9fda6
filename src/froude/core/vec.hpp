// Vec<Dim>: a small fixed-size vector of doubles. Dimension is a template parameter so that the
// physics written against Vec<Dim> serves 2D now and 3D later without a rewrite.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>

namespace froude {

template <int Dim>
struct Vec {
  static_assert(Dim == 2 || Dim == 3, "froude supports 2D and 3D");
  std::array<double, Dim> c{};

  constexpr double& operator[](int i) { return c[static_cast<std::size_t>(i)]; }
  constexpr double operator[](int i) const { return c[static_cast<std::size_t>(i)]; }

  constexpr Vec& operator+=(const Vec& o) {
    for (int d = 0; d < Dim; ++d) (*this)[d] += o[d];
    return *this;
  }
  constexpr Vec& operator-=(const Vec& o) {
    for (int d = 0; d < Dim; ++d) (*this)[d] -= o[d];
    return *this;
  }
  constexpr Vec& operator*=(double s) {
    for (int d = 0; d < Dim; ++d) (*this)[d] *= s;
    return *this;
  }
  friend constexpr Vec operator+(Vec a, const Vec& b) { return a += b; }
  friend constexpr Vec operator-(Vec a, const Vec& b) { return a -= b; }
  friend constexpr Vec operator*(Vec a, double s) { return a *= s; }
  friend constexpr Vec operator*(double s, Vec a) { return a *= s; }
  friend constexpr Vec operator-(Vec a) { return a *= -1.0; }
  friend constexpr bool operator==(const Vec& a, const Vec& b) { return a.c == b.c; }
};

template <int Dim>
constexpr double dot(const Vec<Dim>& a, const Vec<Dim>& b) {
  double s = 0.0;
  for (int d = 0; d < Dim; ++d) s += a[d] * b[d];
  return s;
}
template <int Dim>
constexpr double norm2(const Vec<Dim>& a) { return dot(a, a); }
template <int Dim>
inline double norm(const Vec<Dim>& a) { return std::sqrt(norm2(a)); }

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

// The "vertical" axis: z is the last coordinate (2D: (x, z); 3D: (x, y, z)).
template <int Dim>
constexpr int vertical_axis() { return Dim - 1; }

}  // namespace froude
