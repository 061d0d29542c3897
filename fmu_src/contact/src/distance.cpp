// GJK distance (Gilbert, Johnson, Keerthi 1988, in van den Bergen's form) and the expanding
// polytope algorithm (EPA, van den Bergen 2001) on the Minkowski difference K = A - B.
// Everything is on the stack: a contact query allocates nothing.
#include "lwr/contact/distance.hpp"

#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>

namespace lwr::contact {
namespace {

/// A point of K with the points of A and B it is made of: w = a - b.
struct SupportPoint {
  Vec3 w, a, b;
};

/// Support mapping of K = A - B for the cores of A and B.
class MinkowskiDifference {
 public:
  MinkowskiDifference(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB)
      : a_(a), b_(b), X_WA_(X_WA), X_WB_(X_WB) {}

  /// The point of K farthest along d_W (d_W not zero).
  SupportPoint support(const Vec3& d_W) const {
    const Vec3 a = X_WA_.transform_point(a_.core_support(X_WA_.R.transpose() * d_W));
    const Vec3 b = X_WB_.transform_point(b_.core_support(X_WB_.R.transpose() * -d_W));
    return {a - b, a, b};
  }

 private:
  const Shape& a_;
  const Shape& b_;
  const Pose& X_WA_;
  const Pose& X_WB_;
};

/// The GJK simplex: up to four points of K, and the barycentric weights of the point of their
/// hull nearest the origin.
struct Simplex {
  std::array<SupportPoint, 4> p;
  std::array<double, 4> weight{};
  int size = 0;

  Vec3 closest() const {
    Vec3 v = Vec3::Zero();
    for (int i = 0; i < size; ++i) v += weight[i] * p[i].w;
    return v;
  }
  /// Keeps only the points with the given indices (in that order), with their weights.
  void keep(std::initializer_list<int> indices, std::initializer_list<double> weights) {
    std::array<SupportPoint, 4> q;
    std::array<double, 4> w{};
    int n = 0;
    auto wi = weights.begin();
    for (int i : indices) {
      q[n] = p[i];
      w[n] = *wi++;
      ++n;
    }
    p = q;
    weight = w;
    size = n;
  }
};

// The nearest point to the origin of a segment, triangle or tetrahedron, reducing the simplex
// to the smallest face that holds it (the Voronoi-region tests of Ericson, Real-Time Collision
// Detection, 5.1.2 and 5.1.5, with P the origin).
void reduce_segment(Simplex& s) {
  const Vec3& a = s.p[0].w;
  const Vec3 ab = s.p[1].w - a;
  const double t = -a.dot(ab);
  if (t <= 0.0) return s.keep({0}, {1.0});
  const double len2 = ab.squaredNorm();
  if (t >= len2) return s.keep({1}, {1.0});
  const double u = t / len2;
  s.keep({0, 1}, {1.0 - u, u});
}

/// Nearest point of triangle (i, j, k) of the simplex; returns its indices' weights in w.
/// Returns the number of vertices of the face that holds it and which ones, in `out`.
int triangle_region(const Simplex& s, int i, int j, int k, std::array<int, 3>& out, std::array<double, 3>& w) {
  const Vec3& a = s.p[i].w;
  const Vec3& b = s.p[j].w;
  const Vec3& c = s.p[k].w;
  const Vec3 ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0.0 && d2 <= 0.0) {
    out = {i, 0, 0};
    w = {1.0, 0.0, 0.0};
    return 1;
  }
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0.0 && d4 <= d3) {
    out = {j, 0, 0};
    w = {1.0, 0.0, 0.0};
    return 1;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    out = {i, j, 0};
    w = {1.0 - v, v, 0.0};
    return 2;
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0.0 && d5 <= d6) {
    out = {k, 0, 0};
    w = {1.0, 0.0, 0.0};
    return 1;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double v = d2 / (d2 - d6);
    out = {i, k, 0};
    w = {1.0 - v, v, 0.0};
    return 2;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double v = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    out = {j, k, 0};
    w = {1.0 - v, v, 0.0};
    return 2;
  }
  const double denominator = va + vb + vc;
  if (!(denominator > 0.0)) {  // degenerate (collinear) triangle: its longest edge will do
    out = {i, j, 0};
    w = {0.5, 0.5, 0.0};
    return 2;
  }
  const double v = vb / denominator, u = vc / denominator;
  out = {i, j, k};
  w = {1.0 - v - u, v, u};
  return 3;
}

void apply_region(Simplex& s, int n, const std::array<int, 3>& idx, const std::array<double, 3>& w) {
  if (n == 1) s.keep({idx[0]}, {w[0]});
  else if (n == 2) s.keep({idx[0], idx[1]}, {w[0], w[1]});
  else s.keep({idx[0], idx[1], idx[2]}, {w[0], w[1], w[2]});
}

void reduce_triangle(Simplex& s) {
  std::array<int, 3> idx;
  std::array<double, 3> w;
  const int n = triangle_region(s, 0, 1, 2, idx, w);
  apply_region(s, n, idx, w);
}

/// Returns true when the origin is inside the tetrahedron (the simplex is kept whole).
bool reduce_tetrahedron(Simplex& s) {
  static constexpr int kFaces[4][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}};
  double best = std::numeric_limits<double>::infinity();
  int best_n = 0;
  std::array<int, 3> best_idx{};
  std::array<double, 3> best_w{};
  bool outside_any = false;
  for (const auto& f : kFaces) {
    const Vec3& a = s.p[f[0]].w;
    const Vec3 n = (s.p[f[1]].w - a).cross(s.p[f[2]].w - a);
    const double origin_side = -a.dot(n);
    const double opposite_side = (s.p[f[3]].w - a).dot(n);
    // The origin is beyond this face when it is on the other side of it from the 4th vertex.
    // A flat tetrahedron (opposite_side ~ 0) has no inside: every face is a candidate.
    if (origin_side * opposite_side > 0.0 && std::abs(opposite_side) > 1e-30) continue;
    outside_any = true;
    std::array<int, 3> idx;
    std::array<double, 3> w;
    const int n_region = triangle_region(s, f[0], f[1], f[2], idx, w);
    Vec3 v = Vec3::Zero();
    for (int m = 0; m < n_region; ++m) v += w[m] * s.p[idx[m]].w;
    if (v.squaredNorm() < best) {
      best = v.squaredNorm();
      best_n = n_region;
      best_idx = idx;
      best_w = w;
    }
  }
  if (!outside_any) return true;
  apply_region(s, best_n, best_idx, best_w);
  return false;
}

/// Adds w to the simplex and reduces it; returns true when the origin is inside.
bool add_and_reduce(Simplex& s, const SupportPoint& w) {
  s.p[s.size++] = w;
  switch (s.size) {
    case 2: reduce_segment(s); return false;
    case 3: reduce_triangle(s); return false;
    default: return reduce_tetrahedron(s);
  }
}

struct GjkResult {
  enum class Kind { apart, overlapping } kind = Kind::apart;
  Simplex simplex;
  Vec3 v = Vec3::Zero();  ///< nearest point of K to the origin (apart)
  bool converged = true;
};

/// GJK: the distance of K from the origin, or a simplex of K around (or touching) the origin.
/// `touch` is the distance [m] below which K counts as touching the origin.
GjkResult gjk(const MinkowskiDifference& K, const Vec3& initial_direction, double touch) {
  GjkResult r;
  Simplex& s = r.simplex;
  s.p[0] = K.support(initial_direction.squaredNorm() > 0.0 ? initial_direction : Vec3::UnitX());
  s.weight[0] = 1.0;
  s.size = 1;
  Vec3 v = s.p[0].w;
  constexpr int kMaxIterations = 64;
  constexpr double kRelativeGap = 1e-12;  // on squared distances: about 1e-12 relative in distance
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const double v2 = v.squaredNorm();
    if (v2 <= touch * touch) {
      r.kind = GjkResult::Kind::overlapping;
      return r;
    }
    const SupportPoint w = K.support(-v);
    // v.v - v.w bounds the distance error from above: |v| - distance <= (v.v - v.w) / |v|.
    if (v2 - v.dot(w.w) <= kRelativeGap * v2) {
      r.v = v;
      return r;
    }
    // A point already in the simplex means no progress is possible any more.
    for (int i = 0; i < s.size; ++i)
      if ((s.p[i].w - w.w).squaredNorm() <= 1e-30) {
        r.v = v;
        return r;
      }
    const Simplex previous = s;
    if (add_and_reduce(s, w)) {
      r.kind = GjkResult::Kind::overlapping;
      return r;
    }
    const Vec3 next = s.closest();
    if (next.squaredNorm() >= v2) {  // rounding: the distance no longer decreases
      s = previous;                  // the simplex that v belongs to
      r.v = v;
      return r;
    }
    v = next;
  }
  r.v = v;
  r.converged = false;
  return r;
}

// ---- EPA ----

constexpr int kMaxVertices = 128;
constexpr int kMaxFaces = 512;
constexpr int kMaxEdges = 96;

struct Face {
  int v[3];
  Vec3 normal;      ///< outward unit normal
  double distance;  ///< of its plane from the origin (>= 0 when the origin is inside)
  bool alive;
  int removed_in = -1;  ///< the EPA iteration that removed it
};

class Polytope {
 public:
  std::array<SupportPoint, kMaxVertices> vertices;
  std::array<Face, kMaxFaces> faces;
  int vertex_count = 0;
  int face_count = 0;

  int add_vertex(const SupportPoint& p) {
    vertices[vertex_count] = p;
    return vertex_count++;
  }
  /// Adds face (i, j, k), counter-clockwise seen from outside; false if there is no room or
  /// the face has no area.
  bool add_face(int i, int j, int k) {
    if (face_count >= kMaxFaces) return false;
    const Vec3& a = vertices[i].w;
    Vec3 n = (vertices[j].w - a).cross(vertices[k].w - a);
    const double length = n.norm();
    if (!(length > 1e-300)) return false;
    n /= length;
    faces[face_count++] = Face{{i, j, k}, n, n.dot(a), true, -1};
    return true;
  }
};

/// Grows the GJK simplex that touches or holds the origin into a tetrahedron of K holding it:
/// K has volume (every shape here does), so support points off the simplex's line or plane
/// exist in some direction.
bool make_tetrahedron(const MinkowskiDifference& K, Simplex& s) {
  const auto distinct = [&](const SupportPoint& q) {
    for (int i = 0; i < s.size; ++i)
      if ((s.p[i].w - q.w).squaredNorm() < 1e-24) return false;
    return true;
  };
  static const Vec3 kAxes[6] = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
  if (s.size == 1) {
    for (const Vec3& d : kAxes) {
      const SupportPoint q = K.support(d);
      if (distinct(q)) {
        s.p[s.size++] = q;
        break;
      }
    }
    if (s.size < 2) return false;
  }
  if (s.size == 2) {
    const Vec3 line = (s.p[1].w - s.p[0].w).normalized();
    // Directions perpendicular to the segment, at 60 degree steps.
    const Vec3 seed = std::abs(line.x()) < 0.6 ? Vec3::UnitX() : (std::abs(line.y()) < 0.6 ? Vec3::UnitY() : Vec3::UnitZ());
    const Vec3 perpendicular = line.cross(seed).normalized();
    for (int step = 0; step < 6 && s.size < 3; ++step) {
      const Vec3 d = Eigen::AngleAxisd(step * M_PI / 3.0, line) * perpendicular;
      const SupportPoint q = K.support(d);
      if ((q.w - s.p[0].w).cross(line).squaredNorm() > 1e-24) s.p[s.size++] = q;
    }
    if (s.size < 3) return false;
  }
  if (s.size == 3) {
    const Vec3 n = (s.p[1].w - s.p[0].w).cross(s.p[2].w - s.p[0].w);
    if (!(n.squaredNorm() > 0.0)) return false;
    SupportPoint q = K.support(n);
    if (std::abs((q.w - s.p[0].w).dot(n.normalized())) < 1e-12) q = K.support(-n);
    if (std::abs((q.w - s.p[0].w).dot(n.normalized())) < 1e-12) return false;
    s.p[s.size++] = q;
  }
  return true;
}

Proximity epa(const MinkowskiDifference& K, Simplex& s) {
  Proximity out;
  out.converged = false;
  if (!make_tetrahedron(K, s)) {
    // K without volume cannot happen for these shapes; report touching rather than guess.
    out.distance = 0.0;
    out.point_A_W = s.p[0].a;
    out.point_B_W = s.p[0].b;
    return out;
  }
  Polytope poly;
  for (int i = 0; i < 4; ++i) poly.add_vertex(s.p[i]);
  // Orient the tetrahedron so that faces (0,1,2), (0,3,1), (0,2,3), (1,3,2) face outwards.
  if ((poly.vertices[1].w - poly.vertices[0].w).cross(poly.vertices[2].w - poly.vertices[0].w).dot(poly.vertices[3].w - poly.vertices[0].w) > 0.0)
    std::swap(poly.vertices[1], poly.vertices[2]);
  poly.add_face(0, 1, 2);
  poly.add_face(0, 3, 1);
  poly.add_face(0, 2, 3);
  poly.add_face(1, 3, 2);

  constexpr double kTolerance = 1e-10;  // [m] on the depth
  int best = -1;
  for (int iteration = 0; iteration < kMaxVertices - 4; ++iteration) {
    best = -1;
    for (int f = 0; f < poly.face_count; ++f)
      if (poly.faces[f].alive && (best < 0 || poly.faces[f].distance < poly.faces[best].distance)) best = f;
    if (best < 0) break;
    const Face& nearest = poly.faces[best];
    const SupportPoint q = K.support(nearest.normal);
    const double gain = q.w.dot(nearest.normal) - nearest.distance;
    if (gain <= kTolerance) {
      out.converged = true;
      break;
    }
    if (poly.vertex_count >= kMaxVertices) break;
    // The faces the new point sees, grown from the nearest face across shared edges (so that
    // they form one patch even when rounding makes a face far away look visible too), are
    // removed; the edges between a removed and a kept face form the horizon, closed again
    // with faces to the new point.
    constexpr double kVisible = 1e-13;  // [m] beyond a face's plane: nearly coplanar points do not see it
    const auto sees = [&](const Face& face) { return face.normal.dot(q.w - poly.vertices[face.v[0]].w) > kVisible; };
    std::array<int, kMaxFaces> stack;
    int stacked = 0;
    stack[stacked++] = best;
    poly.faces[best].alive = false;
    poly.faces[best].removed_in = iteration;
    std::array<std::array<int, 2>, kMaxEdges> horizon;
    int edges = 0;
    bool overflow = false;
    while (stacked > 0 && !overflow) {
      const Face face = poly.faces[stack[--stacked]];
      for (int e = 0; e < 3 && !overflow; ++e) {
        const int from = face.v[e], to = face.v[(e + 1) % 3];
        // The face across this edge (it holds the edge the other way round): live, or
        // removed in this iteration already.
        int neighbour = -1;
        for (int f = 0; f < poly.face_count && neighbour < 0; ++f) {
          const Face& g = poly.faces[f];
          if (!g.alive && g.removed_in != iteration) continue;
          for (int k = 0; k < 3; ++k)
            if (g.v[k] == to && g.v[(k + 1) % 3] == from) neighbour = f;
        }
        if (neighbour >= 0 && !poly.faces[neighbour].alive) continue;  // inside the patch
        if (neighbour >= 0 && sees(poly.faces[neighbour])) {
          poly.faces[neighbour].alive = false;
          poly.faces[neighbour].removed_in = iteration;
          stack[stacked++] = neighbour;
        } else {
          // A kept neighbour (or none, where a face without area was left out): horizon.
          if (edges < kMaxEdges) horizon[edges++] = {from, to};
          else overflow = true;
        }
      }
    }
    if (overflow) break;
    const int apex = poly.add_vertex(q);
    // A face without area (the apex in line with a horizon edge) is left out: it has no
    // nearest point of its own.
    for (int h = 0; h < edges; ++h) poly.add_face(horizon[h][0], horizon[h][1], apex);
    if (poly.face_count >= kMaxFaces) break;
  }
  if (best < 0) return out;

  // The nearest point of the best face, d n, as barycentric weights of its vertices.
  const Face& f = poly.faces[best];
  const Vec3 v = f.distance * f.normal;
  const Vec3& a = poly.vertices[f.v[0]].w;
  const Vec3& b = poly.vertices[f.v[1]].w;
  const Vec3& c = poly.vertices[f.v[2]].w;
  const Vec3 n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  const double wb = (v - a).cross(c - a).dot(n) / area2;
  const double wc = (b - a).cross(v - a).dot(n) / area2;
  const double wa = 1.0 - wb - wc;
  out.distance = -f.distance;
  out.normal_W = f.normal;
  out.point_A_W = wa * poly.vertices[f.v[0]].a + wb * poly.vertices[f.v[1]].a + wc * poly.vertices[f.v[2]].a;
  out.point_B_W = wa * poly.vertices[f.v[0]].b + wb * poly.vertices[f.v[1]].b + wc * poly.vertices[f.v[2]].b;
  return out;
}

/// A unit vector perpendicular to the axes of the swept cores (points and segments) of a and b:
/// the normal when their cores cross exactly and the gap gives no direction.
Vec3 crossing_normal(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB) {
  const bool a_segment = a.type == Shape::Type::capsule && a.half_length > 0.0;
  const bool b_segment = b.type == Shape::Type::capsule && b.half_length > 0.0;
  if (a_segment && b_segment) {
    const Vec3 n = X_WA.R.col(2).cross(X_WB.R.col(2));
    if (n.norm() > 1e-9) return n.normalized();
  }
  if (a_segment) return X_WA.R.col(2).unitOrthogonal();
  if (b_segment) return X_WB.R.col(2).unitOrthogonal();
  return Vec3::UnitZ();  // two coincident sphere centres: every direction is as good
}

}  // namespace

Proximity signed_distance(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB) {
  // Below this core distance [m] the direction between the cores is not trusted.
  constexpr double kCoreTouch = 1e-9;
  const Vec3 initial = X_WA.p - X_WB.p;
  const MinkowskiDifference cores(a, X_WA, b, X_WB);
  // Spheres and capsules only: the cores are points and segments, K has no volume, and GJK
  // gives their distance exactly however small; EPA is never needed.
  const bool swept_cores_only = a.margin() > 0.0 && b.margin() > 0.0;
  const GjkResult core = gjk(cores, initial, swept_cores_only ? 0.0 : kCoreTouch);

  Proximity out;
  if (core.kind == GjkResult::Kind::apart || swept_cores_only) {
    const double core_distance = core.kind == GjkResult::Kind::apart ? core.v.norm() : 0.0;
    out.normal_W = core_distance > 1e-12 ? Vec3(-core.v / core_distance) : crossing_normal(a, X_WA, b, X_WB);
    Vec3 point_a = Vec3::Zero(), point_b = Vec3::Zero();
    for (int i = 0; i < core.simplex.size; ++i) {
      point_a += core.simplex.weight[i] * core.simplex.p[i].a;
      point_b += core.simplex.weight[i] * core.simplex.p[i].b;
    }
    out.distance = core_distance - a.margin() - b.margin();
    out.point_A_W = point_a + a.margin() * out.normal_W;
    out.point_B_W = point_b - b.margin() * out.normal_W;
    out.converged = core.converged;
    return out;
  }
  // The cores overlap, and one of them is a box or a cylinder: K has volume and EPA finds its
  // depth. The whole shapes overlap by that depth plus both margins (the support function of
  // a core swept by a ball of radius m is the core's plus m, in every direction).
  Simplex simplex = core.simplex;
  out = epa(cores, simplex);
  out.distance -= a.margin() + b.margin();
  out.point_A_W += a.margin() * out.normal_W;
  out.point_B_W -= b.margin() * out.normal_W;
  return out;
}

Proximity sphere_box_distance(const Shape& sphere, const Pose& X_WA, const Shape& box, const Pose& X_WB) {
  const Vec3& e = box.half_extents;
  const Vec3 c_B = X_WB.R.transpose() * (X_WA.p - X_WB.p);  // the sphere's centre, in the box's frame
  const Vec3 nearest_B = c_B.cwiseMax(-e).cwiseMin(e);
  Proximity out;
  Vec3 normal_B;  // from A (the sphere) to B (the box)
  if (nearest_B != c_B) {
    // Outside: the clamp is the box's nearest point, and the distance runs along the line to it.
    const Vec3 gap = nearest_B - c_B;
    const double core_distance = gap.norm();
    normal_B = gap / core_distance;
    out.distance = core_distance - sphere.radius;
    out.point_B_W = X_WB.transform_point(nearest_B);
  } else {
    // Inside: out through the nearest face (the first of equals, as any will do).
    int axis = 0;
    double depth = e.x() - std::abs(c_B.x());
    for (int i = 1; i < 3; ++i)
      if (e[i] - std::abs(c_B[i]) < depth) {
        depth = e[i] - std::abs(c_B[i]);
        axis = i;
      }
    const double side = c_B[axis] < 0.0 ? -1.0 : 1.0;
    // The box moves along -normal to come free: the normal points into the face, from outside.
    normal_B = Vec3::Zero();
    normal_B[axis] = -side;
    Vec3 on_face = c_B;
    on_face[axis] = side * e[axis];
    out.distance = -depth - sphere.radius;
    out.point_B_W = X_WB.transform_point(on_face);
  }
  out.normal_W = X_WB.R * normal_B;
  out.point_A_W = X_WA.p + sphere.radius * out.normal_W;
  return out;
}

}  // namespace lwr::contact
