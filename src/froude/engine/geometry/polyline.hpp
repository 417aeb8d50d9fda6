// Plane polylines and polygons: orientation, point-in-polygon, offset curves and uniform resampling.
// Used to turn case-file shapes into lattices of fluid particles and chains or layers of wall
// particles. Pure geometry, 2D.
#pragma once
#include <vector>

#include "froude/core/vec.hpp"

namespace froude::geometry {

struct Polyline {
  std::vector<Vec2> pts;
  bool closed = false;
};

// Signed area, > 0 for a counter-clockwise polygon.
double signed_area(const std::vector<Vec2>& poly);
bool point_in_polygon(const std::vector<Vec2>& poly, const Vec2& p);
// Distance from p to the polyline (segments; the closing segment too when closed).
double distance_to(const Polyline& line, const Vec2& p);
// The curve at signed distance `d` to the left of the direction of travel (d < 0: to the right),
// with mitred joins (a join's miter length is capped at 4|d|).
Polyline offset(const Polyline& line, double d);
// Points along the curve at spacing close to `spacing`: every vertex is kept, each segment is split
// into round(length / spacing) (at least 1) equal parts. An open curve keeps both end points.
std::vector<Vec2> resample(const Polyline& line, double spacing);

// Left unit normals of a chain of points (Monaghan-Kos walls, seed-methods 2.1): the tangent at k is
// x_{k+1} - x_{k-1}; at an open end a mirrored point stands in for the missing neighbour, so end
// normals are those of the end segment (SPHysics gets them wrong at wall feet and tops).
std::vector<Vec2> chain_left_normals(const std::vector<Vec2>& pts, bool closed);

inline Vec2 rot90(const Vec2& d) { return Vec2{{-d[1], d[0]}}; }

}  // namespace froude::geometry
