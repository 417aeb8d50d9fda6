#include "froude/engine/geometry/polyline.hpp"

#include <algorithm>
#include <cmath>

namespace froude::geometry {

double signed_area(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

bool point_in_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a[1] > p[1]) != (b[1] > p[1])) {
      const double xc = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
      if (p[0] < xc) inside = !inside;
    }
  }
  return inside;
}

static double segment_distance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double l2 = norm2(ab);
  double t = l2 > 0.0 ? dot(p - a, ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

double distance_to(const Polyline& line, const Vec2& p) {
  const std::size_t n = line.pts.size();
  if (n == 1) return norm(p - line.pts[0]);
  double d = 1e300;
  const std::size_t nseg = line.closed ? n : n - 1;
  for (std::size_t i = 0; i < nseg; ++i) d = std::min(d, segment_distance(line.pts[i], line.pts[(i + 1) % n], p));
  return d;
}

static Vec2 unit(const Vec2& v) {
  const double l = norm(v);
  return l > 0.0 ? v * (1.0 / l) : v;
}

Polyline offset(const Polyline& line, double d) {
  const std::size_t n = line.pts.size();
  Polyline out{{}, line.closed};
  out.pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_prev = line.closed || i > 0;
    const bool has_next = line.closed || i + 1 < n;
    Vec2 n_prev{}, n_next{};
    if (has_prev) n_prev = rot90(unit(line.pts[i] - line.pts[(i + n - 1) % n]));
    if (has_next) n_next = rot90(unit(line.pts[(i + 1) % n] - line.pts[i]));
    if (!has_prev) n_prev = n_next;
    if (!has_next) n_next = n_prev;
    Vec2 m = unit(n_prev + n_next);
    double c = dot(m, n_prev);
    if (norm2(m) == 0.0 || c < 0.25) {  // a reversal or a very sharp join: cap the miter
      m = norm2(m) == 0.0 ? n_prev : m;
      c = 0.25;
    }
    out.pts.push_back(line.pts[i] + (d / c) * m);
  }
  return out;
}

std::vector<Vec2> resample(const Polyline& line, double spacing) {
  std::vector<Vec2> out;
  const std::size_t n = line.pts.size();
  if (n == 0) return out;
  if (n == 1) return line.pts;
  const std::size_t nseg = line.closed ? n : n - 1;
  for (std::size_t i = 0; i < nseg; ++i) {
    const Vec2 a = line.pts[i], b = line.pts[(i + 1) % n];
    const double len = norm(b - a);
    const int parts = std::max(1, static_cast<int>(std::lround(len / spacing)));
    for (int k = 0; k < parts; ++k) out.push_back(a + (static_cast<double>(k) / parts) * (b - a));
  }
  if (!line.closed) out.push_back(line.pts[n - 1]);
  return out;
}

std::vector<Vec2> chain_left_normals(const std::vector<Vec2>& pts, bool closed) {
  const std::size_t n = pts.size();
  std::vector<Vec2> normals(n);
  for (std::size_t k = 0; k < n; ++k) {
    Vec2 prev, next;
    if (closed) {
      prev = pts[(k + n - 1) % n];
      next = pts[(k + 1) % n];
    } else {
      prev = k > 0 ? pts[k - 1] : pts[k] - (pts[std::min(k + 1, n - 1)] - pts[k]);
      next = k + 1 < n ? pts[k + 1] : pts[k] + (pts[k] - pts[k > 0 ? k - 1 : 0]);
    }
    normals[k] = unit(rot90(next - prev));
  }
  return normals;
}

}  // namespace froude::geometry
