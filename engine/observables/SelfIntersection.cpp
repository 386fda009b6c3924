#include "engine/observables/SelfIntersection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gyrify {
namespace {

struct Segment {
  double ax, ay, bx, by;
  long index;  // segment i joins node i and node i + 1 (mod n)
  int image;   // periodic image: shifted by image * width
  double xmin() const { return std::min(ax, bx); }
  double xmax() const { return std::max(ax, bx); }
};

// Sign of the orientation of (p, q, r): > 0 counter-clockwise, < 0 clockwise, 0 collinear.
int orientation(double px, double py, double qx, double qy, double rx, double ry) {
  const double v = (qx - px) * (ry - py) - (qy - py) * (rx - px);
  return (v > 0.0) - (v < 0.0);
}

bool on_segment(double px, double py, double qx, double qy, double rx, double ry) {
  // r collinear with p, q: is it within their bounding box?
  return std::min(px, qx) <= rx && rx <= std::max(px, qx) && std::min(py, qy) <= ry && ry <= std::max(py, qy);
}

bool intersect(const Segment& s, const Segment& t) {
  const int o1 = orientation(s.ax, s.ay, s.bx, s.by, t.ax, t.ay);
  const int o2 = orientation(s.ax, s.ay, s.bx, s.by, t.bx, t.by);
  const int o3 = orientation(t.ax, t.ay, t.bx, t.by, s.ax, s.ay);
  const int o4 = orientation(t.ax, t.ay, t.bx, t.by, s.bx, s.by);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(s.ax, s.ay, s.bx, s.by, t.ax, t.ay)) ||
         (o2 == 0 && on_segment(s.ax, s.ay, s.bx, s.by, t.bx, t.by)) ||
         (o3 == 0 && on_segment(t.ax, t.ay, t.bx, t.by, s.ax, s.ay)) ||
         (o4 == 0 && on_segment(t.ax, t.ay, t.bx, t.by, s.bx, s.by));
}

}  // namespace

long count_self_intersections(const std::vector<double>& top, double width) {
  const long n = static_cast<long>(top.size() / 2);
  if (!(width > 0.0)) throw std::invalid_argument("count_self_intersections: width must be > 0");
  if (n < 4 || top.size() % 2 != 0)
    throw std::invalid_argument("count_self_intersections: need >= 4 nodes, 2 values each");

  // Every segment in the periodic images -1, 0, +1; a pair is counted once, from its
  // image-0 member with the smaller index (or, for two image-0 members, from the first).
  std::vector<Segment> segs;
  segs.reserve(std::size_t(3 * n));
  for (int image = -1; image <= 1; ++image)
    for (long i = 0; i < n; ++i) {
      const long j = (i + 1) % n;
      const double wrap = j == 0 ? width : 0.0;  // the last segment ends at node 0's image
      const double shift = image * width;
      segs.push_back({top[2 * i] + shift, top[2 * i + 1], top[2 * j] + wrap + shift, top[2 * j + 1], i, image});
    }
  std::sort(segs.begin(), segs.end(), [](const Segment& a, const Segment& b) { return a.xmin() < b.xmin(); });

  long count = 0;
  for (std::size_t a = 0; a < segs.size(); ++a) {
    for (std::size_t b = a + 1; b < segs.size() && segs[b].xmin() <= segs[a].xmax(); ++b) {
      const Segment& s = segs[a];
      const Segment& t = segs[b];
      if (s.image != 0 && t.image != 0) continue;
      const long gap = std::labs(s.index - t.index);
      if (gap == 0 || gap == 1 || gap == n - 1) continue;  // the same or adjacent segments
      // Pairs (i, j + image) and (j, i - image) are the same geometric crossing: keep the one
      // whose image-0 member has the smaller index.
      if (s.image == 0 && t.image == 0) {
        // counted once: a < b
      } else {
        const Segment& base = s.image == 0 ? s : t;
        const Segment& other = s.image == 0 ? t : s;
        if (base.index > other.index) continue;
      }
      if (std::max(std::min(s.ay, s.by), std::min(t.ay, t.by)) > std::min(std::max(s.ay, s.by), std::max(t.ay, t.by)))
        continue;  // y-ranges apart
      if (intersect(s, t)) ++count;
    }
  }
  return count;
}

}  // namespace gyrify
