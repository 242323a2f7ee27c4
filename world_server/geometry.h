#pragma once
// Small 2-D geometry for discs, thin segments and rays. Everything in double,
// no fused multiply-add (the build sets -ffp-contract=off), so the same
// inputs give the same bits everywhere.

#include <algorithm>
#include <cmath>

#include "world_server/world_def.h"

namespace swarm::world {

// Vector arithmetic for Vec2 (found by argument-dependent lookup).
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }

}  // namespace swarm::world

namespace swarm::world::geom {

inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm2(Vec2 a) { return dot(a, a); }

// A wall segment with what every query needs precomputed.
struct Seg {
  Vec2 a;
  Vec2 b;
  Vec2 u;          // unit direction a -> b
  Vec2 n;          // unit normal (u rotated +90 degrees)
  double length;   // |b - a|
  bool boundary;   // one of the four virtual boundary walls
};

inline Seg make_seg(Vec2 a, Vec2 b, bool boundary) {
  const Vec2 e = b - a;
  const double len = std::sqrt(norm2(e));
  const Vec2 u = (1.0 / len) * e;
  return Seg{a, b, u, Vec2{-u.y, u.x}, len, boundary};
}

// Squared distance from p to the segment.
inline double dist2_point_seg(Vec2 p, const Seg& s) {
  const Vec2 ap = p - s.a;
  const double w = std::clamp(dot(ap, s.u), 0.0, s.length);
  return norm2(ap - w * s.u);
}

// First time t in [0, 1] at which a point moving p -> p + d comes within
// rho of the centre c; 1 if it never does. A point already within rho gets
// 0 if it is moving closer and 1 if not (distance along a line is convex,
// so a point moving away never comes back).
inline double sweep_point_circle(Vec2 p, Vec2 d, Vec2 c, double rho) {
  const Vec2 m = p - c;
  const double b = dot(m, d);
  if (b >= 0.0) return 1.0;  // not approaching
  const double cc = norm2(m) - rho * rho;
  if (cc <= 0.0) return 0.0;  // already in contact and approaching
  const double dd = norm2(d);
  const double disc = b * b - dd * cc;
  if (disc < 0.0) return 1.0;
  const double t = (-b - std::sqrt(disc)) / dd;
  return t < 1.0 ? t : 1.0;
}

// Same against the capsule of radius rho around a segment.
inline double sweep_point_capsule(Vec2 p, Vec2 d, const Seg& s, double rho) {
  const Vec2 ap = p - s.a;
  const double w = std::clamp(dot(ap, s.u), 0.0, s.length);
  const Vec2 m = ap - w * s.u;  // from the closest point of the segment to p
  if (norm2(m) <= rho * rho) return dot(m, d) < 0.0 ? 0.0 : 1.0;
  double t = 1.0;
  // Flat side facing p.
  double s0 = dot(ap, s.n);
  double dn = dot(d, s.n);
  if (s0 < 0.0) {
    s0 = -s0;
    dn = -dn;
  }
  if (dn < 0.0 && s0 > rho && s0 - rho < -dn) {  // reaches the offset line within the step
    const double th = (s0 - rho) / -dn;
    const double along = dot(ap + th * d, s.u);
    if (along >= 0.0 && along <= s.length) t = th;
  }
  // Rounded ends.
  t = std::min(t, sweep_point_circle(p, d, s.a, rho));
  t = std::min(t, sweep_point_circle(p, d, s.b, rho));
  return std::max(t, 0.0);
}

// Distance along the unit ray p + s*u (s >= 0) to the segment; `best` if it
// misses or hits farther than best.
inline double ray_seg(Vec2 p, Vec2 u, const Seg& seg, double best) {
  const Vec2 e = seg.b - seg.a;
  const double denom = cross(u, e);
  if (denom == 0.0) return best;  // parallel: a zero-thickness wall is unseen edge-on
  const Vec2 ap = seg.a - p;
  const double s = cross(ap, e) / denom;
  if (s < 0.0 || s >= best) return best;
  const double w = cross(ap, u) / denom;
  if (w < 0.0 || w > 1.0) return best;
  return s;
}

// Distance along the unit ray p + s*u (s >= 0) to where it enters the disc
// of radius r at c (0 if p is inside); `best` if it misses or hits farther.
inline double ray_circle(Vec2 p, Vec2 u, Vec2 c, double r, double best) {
  const Vec2 m = c - p;
  const double b = dot(m, u);
  const double cc = norm2(m) - r * r;
  if (cc <= 0.0) return 0.0;
  if (b <= 0.0) return best;
  const double disc = b * b - cc;
  if (disc < 0.0) return best;
  const double s = b - std::sqrt(disc);
  return s < best ? s : best;
}

}  // namespace swarm::world::geom
