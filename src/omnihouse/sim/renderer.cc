// SPDX-License-Identifier: MIT
#include "omnihouse/sim/renderer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>
#include <utility>

#include <opencv2/imgproc.hpp>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "omnihouse/camera/mirror.h"
#include "omnihouse/geometry/frames.h"
#include "omnihouse/geometry/polygon.h"

namespace omnihouse::sim {
namespace {

using camera::CameraId;
using Eigen::Vector2d;
using Eigen::Vector2f;
using Eigen::Vector3d;
using Eigen::Vector3f;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kEps = 1e-4f;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

using Rgb = Eigen::Array3f;

// Colours of light, linear RGB of luminance 1: the sun's (warm, about 5500 K) and a sky seen
// through a window (cool, about 8000 K). The room's lamps are white: the cameras' white balance is
// set for them.
const Rgb kSunColour(1.067f, 0.992f, 0.875f);
const Rgb kSkyColour(0.851f, 1.011f, 1.330f);

// A lamp as the cameras see it: a bulb of this radius whose radiance gives the lamp's intensity
// at 1 m (E = L pi r^2 / d^2).
constexpr float kBulbRadiusCm = 4.0f;

// Integer lattice hash (a 32-bit finaliser in the style of MurmurHash3's fmix32): well mixed, fast.
inline std::uint32_t LatticeHash(std::int32_t a, std::int32_t b, std::uint32_t seed) {
  std::uint32_t h = static_cast<std::uint32_t>(a) * 0x8DA6B343u ^ static_cast<std::uint32_t>(b) * 0xD8163841u ^
                    seed * 0xCB1AB31Fu;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return h;
}
inline float Hash01(std::int32_t a, std::int32_t b, std::uint32_t seed) {
  return static_cast<float>(LatticeHash(a, b, seed) >> 8) * (1.0f / 16777216.0f);
}
// floor(x) for |x| < 2^31 without a library call (the textures' hot path; baseline x86-64 has no
// rounding instruction).
inline float FastFloor(float x) {
  const float t = static_cast<float>(static_cast<std::int32_t>(x));
  return t > x ? t - 1.0f : t;
}

// Value noise in [0, 1] with unit lattice spacing, smoothly interpolated.
inline float ValueNoise(float x, float y, std::uint32_t seed) {
  const float fx0 = FastFloor(x), fy0 = FastFloor(y);
  const auto ix = static_cast<std::int32_t>(fx0), iy = static_cast<std::int32_t>(fy0);
  float fx = x - fx0, fy = y - fy0;
  fx = fx * fx * (3.0f - 2.0f * fx);
  fy = fy * fy * (3.0f - 2.0f * fy);
  const float a = Hash01(ix, iy, seed), b = Hash01(ix + 1, iy, seed);
  const float c = Hash01(ix, iy + 1, seed), d = Hash01(ix + 1, iy + 1, seed);
  return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
}

double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// An upright frame turned by a heading (cos c, sin s) about the vertical: a vector into it and
// back (rigid, so a ray's t is kept). OrientedBox and OrientedBoxGroup trace in their own frames.
inline Vector3f IntoUprightFrame(const Vector3f& v, float c, float s) {
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()};
}
inline Vector3f OutOfUprightFrame(const Vector3f& v, float c, float s) {
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

// SplitMix64 (Steele, Lea, Flood, OOPSLA 2014): a seedable, fast, well-mixed stream.
struct SplitMix64 {
  std::uint64_t state;
  explicit SplitMix64(std::uint64_t seed) : state(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 24 bits; float.
  float Uniform() { return static_cast<float>(Next() >> 40) * (1.0f / 16777216.0f); }
};

// A stream per (purpose, camera, row): results do not depend on which thread draws them.
std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t purpose, std::uint64_t camera, std::uint64_t row) {
  SplitMix64 mix(seed ^ (purpose * 0xD1B54A32D192ED03ull));
  mix.state ^= camera * 0x8CB92BA72F3D8DD7ull + row * 0x9E3779B97F4A7C15ull;
  mix.Next();
  return mix.Next();
}

// Runs f(0..n-1) on `threads` threads, items handed out in order from a shared counter.
template <typename F>
void ParallelFor(int n, int threads, F&& f) {
  threads = std::max(1, std::min(threads, n));
  if (threads == 1) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next.fetch_add(1); i < n; i = next.fetch_add(1)) f(i);
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int k = 1; k < threads; ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

int ThreadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// The "diamond angle" of a 2-D direction, in [0, 4): monotonic in the true angle and free of
// trigonometry, for the shadow look-ups. Precondition: (x, y) != 0.
template <typename T>
T DiamondAngle(T x, T y) {
  if (y >= 0) return x >= 0 ? y / (x + y) : 1 - x / (-x + y);
  return x < 0 ? 2 - y / (-x - y) : 3 + x / (x - y);
}
Vector2d DiamondDirection(double p) {
  const int quadrant = std::clamp(static_cast<int>(std::floor(p)), 0, 3);
  const double q = p - quadrant;
  switch (quadrant) {
    case 0: return {1 - q, q};
    case 1: return {-q, 1 - q};
    case 2: return {-(1 - q), -q};
    default: return {q, -(1 - q)};
  }
}

// ---- The room's shell, per render --------------------------------------------------------------

struct Patch {  // a door or window on a wall: along-wall range and height range, cm
  float s0, s1, z0, z1;
  Look look;
  Rgb emission = Rgb::Zero();  // a daylight window's outside
  int opening = -1;            // its index in room.openings
};

struct Wall {
  Vector2d a, b;             // corners, room frame (double, for the index builds)
  float ax, ay, ex, ey;      // start and B - A
  float dir_x, dir_y;        // unit along the wall
  float nx, ny;              // inward unit normal (left of a counter-clockwise edge)
  float length;              // cm
  float c_origin = 0.0f;     // cross(A - O, B - A) for the cameras' mast O: > 0 when facing O
  float s_start = 0.0f;      // the walls' run before this one, cm: textures continue round corners
  std::vector<Patch> patches;
};

// For a point O inside the room: angular buckets, each with the walls that are the nearest along
// some direction in it (widened by a hair for rounding). Exact: between consecutive corner
// directions the nearest wall of a simple polygon does not change, so probing every such interval
// finds every wall that can be first hit.
class PolarIndex {
 public:
  static constexpr int kMaxCandidates = 6;
  static constexpr std::uint8_t kAll = 0xFF;
  struct Bucket {
    std::uint8_t count = 0;
    std::array<std::uint16_t, kMaxCandidates> wall{};
  };

  // diamond: buckets over DiamondAngle (period 4), else over the true angle in [0, 2 pi).
  void Build(const std::vector<Wall>& walls, const Vector2d& origin, bool diamond, int buckets) {
    period_ = diamond ? 4.0 : kTwoPi;
    buckets_.assign(buckets, Bucket{});
    scale_ = static_cast<float>(buckets / period_);
    auto angle_of = [&](const Vector2d& v) {
      if (diamond) return DiamondAngle(v.x(), v.y());
      const double a = std::atan2(v.y(), v.x());
      return a < 0 ? a + kTwoPi : a;
    };
    auto direction_of = [&](double angle) {
      angle = angle - period_ * std::floor(angle / period_);
      return diamond ? DiamondDirection(angle) : Vector2d(std::cos(angle), std::sin(angle));
    };
    std::vector<double> events;
    for (const Wall& w : walls) {
      const Vector2d v = w.a - origin;
      if (v.squaredNorm() < 1e-18) continue;
      const double a = angle_of(v);
      events.insert(events.end(), {a - period_, a, a + period_});
    }
    std::sort(events.begin(), events.end());
    const double width = period_ / buckets;
    const double widen = 1e-5;  // covers the float rounding of the look-up angles
    std::vector<double> cuts;
    for (int b = 0; b < buckets; ++b) {
      const double lo = b * width - widen, hi = (b + 1) * width + widen;
      cuts.assign({lo});
      for (auto it = std::upper_bound(events.begin(), events.end(), lo); it != events.end() && *it < hi; ++it)
        cuts.push_back(*it);
      cuts.push_back(hi);
      Bucket& bucket = buckets_[b];
      for (size_t k = 0; k + 1 < cuts.size(); ++k) {
        if (cuts[k + 1] - cuts[k] <= 0.0) continue;
        const int nearest = Nearest(walls, origin, direction_of(0.5 * (cuts[k] + cuts[k + 1])));
        if (nearest < 0 || bucket.count == kAll) continue;
        if (std::find(bucket.wall.begin(), bucket.wall.begin() + bucket.count, nearest) !=
            bucket.wall.begin() + bucket.count)
          continue;
        if (bucket.count == kMaxCandidates) {
          bucket.count = kAll;
        } else {
          bucket.wall[bucket.count++] = static_cast<std::uint16_t>(nearest);
        }
      }
    }
  }

  const Bucket& ForTrueAngle(float angle_rad) const {
    return buckets_[std::min(static_cast<int>(angle_rad * scale_), static_cast<int>(buckets_.size()) - 1)];
  }
  const Bucket& bucket(int index) const { return buckets_[index]; }
  const Bucket& ForDiamond(float diamond) const {
    return buckets_[std::min(static_cast<int>(diamond * scale_), static_cast<int>(buckets_.size()) - 1)];
  }

  // The wall first hit from `origin` along `u`, or -1.
  static int Nearest(const std::vector<Wall>& walls, const Vector2d& origin, const Vector2d& u) {
    int best = -1;
    double best_t = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < walls.size(); ++k) {
      const Vector2d e = walls[k].b - walls[k].a, rel = walls[k].a - origin;
      const double den = Cross(u, e);
      if (!(den > 0.0)) continue;  // parallel, or seen from behind: never the first hit
      const double t = Cross(rel, e) / den, s = Cross(rel, u) / den;
      if (t > 0.0 && s >= -1e-9 && s <= 1.0 + 1e-9 && t < best_t) {
        best_t = t;
        best = static_cast<int>(k);
      }
    }
    return best;
  }

 private:
  double period_ = kTwoPi;
  float scale_ = 1.0f;
  std::vector<Bucket> buckets_;
};

// For a point O on the floor plan: angular buckets, each with the objects whose footprint circle
// (Primitive::FootprintCircle, grown by `widen`) some direction in it passes through; objects
// with no circle, or whose circle holds O, are in every bucket. A ray from above or below O (or
// within `widen` of it) can hit only its bucket's objects. Compressed rows: first[b] .. first[b+1].
class ObjectIndex {
 public:
  // diamond: buckets over DiamondAngle (period 4), else over the true angle in [0, 2 pi).
  void Build(std::span<const Primitive* const> objects, const Vector2f& origin, bool diamond, int buckets, float widen) {
    scale_ = static_cast<float>(buckets / (diamond ? 4.0 : kTwoPi));
    std::vector<std::vector<std::uint16_t>> lists(buckets);
    for (size_t k = 0; k < objects.size(); ++k) {
      Vector2f c;
      float r = 0.0f;
      const auto add_all = [&] {
        for (auto& l : lists) l.push_back(static_cast<std::uint16_t>(k));
      };
      if (!objects[k]->FootprintCircle(&c, &r)) {
        add_all();
        continue;
      }
      r += widen;
      const Vector2f rel = c - origin;
      const double d = rel.norm();
      if (!(d > r + 1e-3)) {
        add_all();
        continue;
      }
      const double mid = std::atan2(rel.y(), rel.x()), half = std::asin(r / d) + 1e-4;
      auto position = [&](double angle) {
        if (diamond) return DiamondAngle(std::cos(angle), std::sin(angle));
        angle -= kTwoPi * std::floor(angle / kTwoPi);
        return angle;
      };
      const double a0 = position(mid - half), a1 = position(mid + half);
      const int b0 = std::min(static_cast<int>(a0 * scale_), buckets - 1), b1 = std::min(static_cast<int>(a1 * scale_), buckets - 1);
      // From b0 counter-clockwise to b1 (wrapping past the period when a1 < a0; the interval is
      // under half a turn, as asin(r / d) < pi / 2).
      const int span = (b1 - b0 + buckets) % buckets;
      for (int i = 0; i <= span; ++i) lists[(b0 + i) % buckets].push_back(static_cast<std::uint16_t>(k));
    }
    first_.assign(buckets + 1, 0);
    items_.clear();
    for (int b = 0; b < buckets; ++b) {
      items_.insert(items_.end(), lists[b].begin(), lists[b].end());
      first_[b + 1] = static_cast<std::uint32_t>(items_.size());
    }
  }
  // The candidates along a direction: its true angle in [0, 2 pi), or its diamond angle in [0, 4).
  std::span<const std::uint16_t> At(float angle) const {
    const int last = static_cast<int>(first_.size()) - 2;
    const int b = std::clamp(static_cast<int>(angle * scale_), 0, last);
    return {items_.data() + first_[b], items_.data() + first_[b + 1]};
  }

 private:
  float scale_ = 1.0f;
  std::vector<std::uint32_t> first_{0, 0};
  std::vector<std::uint16_t> items_;
};

struct Light {
  float x, y, z;
  bool sees_everything;   // in the polygon's kernel: no wall can shadow it
  PolarIndex index;       // otherwise: the walls nearest to it, by direction
  ObjectIndex objects;    // the objects that may stand between it and a point, by diamond angle
};

constexpr int kMaxLights = 64;  // RenderOptions::Check() enforces it

constexpr int kPrimaryBuckets = 2048;
constexpr int kLightBuckets = 2048;

// Everything one Render needs of the room and the pose.
struct Scene {
  std::vector<Wall> walls;
  std::vector<Light> lights;
  // The lights again, as arrays padded with powerless lights to a multiple of 4, for Irradiance.
  int packed_lights = 0;
  std::vector<float> light_x, light_y, light_z, light_power;  // power: intensity * 1e4 (cm^2)
  std::vector<int> shadowing_lights;  // those outside the kernel, whose light walls can block
  PolarIndex primary;  // around the mast
  float height;        // ceiling, cm
  float mopboard;      // cm
  float mopboard_depth;  // cm its face stands proud of the wall
  Look floor, ceiling, wall, mopboard_look;
  float ambient;
  // The sun through the daylight windows (room/2).
  struct SunWindow {
    int wall;
    float s0, s1, z0, z1;
  };
  bool has_sun = false;
  Vector3f sun_dir = Vector3f::UnitZ();  // towards the sun
  float sun_intensity = 0.0f;
  std::vector<SunWindow> sun_windows;
  std::vector<Sphere> bulbs;  // the room's lamps as seen; they cast no shadow
  std::vector<std::unique_ptr<Primitive>> solids;  // the room's own (RoomSolids)
  std::vector<const Primitive*> object_list;       // the solids and the caller's objects: seen, and cast shadows
  std::span<const Primitive* const> objects;       // object_list
  std::vector<const Primitive*> seen;              // object_list and the bulbs
  ObjectIndex primary_objects;                     // `seen` by the true angle round the mast
  // Pose: CCS_local -> room.
  float cos_t, sin_t, theta;  // theta in [0, 2 pi)
  float mast_x, mast_y;
};

// Whether the straight segment p -> q properly crosses the wall (touching does not count).
inline bool SegmentCrossesWall(float px, float py, float qx, float qy, const Wall& w) {
  const float d1 = w.ex * (py - w.ay) - w.ey * (px - w.ax);
  const float d2 = w.ex * (qy - w.ay) - w.ey * (qx - w.ax);
  if (!(d1 * d2 < 0.0f)) return false;
  const float sx = qx - px, sy = qy - py;
  const float e1 = sx * (w.ay - py) - sy * (w.ax - px);
  const float e2 = sx * (w.ay + w.ey - py) - sy * (w.ax + w.ex - px);
  return e1 * e2 < 0.0f;
}

// A light's share below this (in irradiance; ambient is ~0.3) is added without a shadow test: it
// changes no pixel by a grey level. It spares the ceiling, lit at grazing incidence.
constexpr float kNegligibleIrradiance = 1e-4f;

// Irradiance at a surface point p with unit normal n (room frame): ambient plus each light's
// inverse-square cosine term where no wall (except skip_wall, the one p lies on) and no object
// stands between. The unshadowed terms are computed for all lights at once (vectorized).
inline float Irradiance(const Scene& sc, const Vector3f& p, const Vector3f& n, int skip_wall) {
  alignas(16) float c[kMaxLights];
  alignas(16) float near[kMaxLights];          // |dx| + |dy| from the light to p
  alignas(16) std::int32_t bucket_index[kMaxLights];  // of the light's PolarIndex
  const int m = sc.packed_lights;
  const float* lx = sc.light_x.data();
  const float* ly = sc.light_y.data();
  const float* lz = sc.light_z.data();
  const float* lp = sc.light_power.data();
#if defined(__SSE2__)
  // Four lights at a time; 1/d by the reciprocal square root estimate and one Newton step
  // (relative error ~1e-7, below float rounding of the rest).
  const __m128 px = _mm_set1_ps(p.x()), py = _mm_set1_ps(p.y()), pz = _mm_set1_ps(p.z());
  const __m128 nx = _mm_set1_ps(n.x()), ny = _mm_set1_ps(n.y()), nz = _mm_set1_ps(n.z());
  const __m128 half = _mm_set1_ps(0.5f), three_halves = _mm_set1_ps(1.5f), zero = _mm_setzero_ps();
  for (int j = 0; j < m; j += 4) {
    const __m128 vx = _mm_sub_ps(_mm_loadu_ps(lx + j), px);
    const __m128 vy = _mm_sub_ps(_mm_loadu_ps(ly + j), py);
    const __m128 vz = _mm_sub_ps(_mm_loadu_ps(lz + j), pz);
    const __m128 n_dot_v = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, vx), _mm_mul_ps(ny, vy)), _mm_mul_ps(nz, vz));
    const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(vx, vx), _mm_mul_ps(vy, vy)), _mm_mul_ps(vz, vz));
    __m128 r = _mm_rsqrt_ps(d2);
    r = _mm_mul_ps(r, _mm_sub_ps(three_halves, _mm_mul_ps(_mm_mul_ps(half, d2), _mm_mul_ps(r, r))));
    const __m128 v = _mm_mul_ps(_mm_mul_ps(_mm_loadu_ps(lp + j), n_dot_v), _mm_mul_ps(r, _mm_mul_ps(r, r)));
    _mm_store_ps(c + j, _mm_max_ps(v, zero));  // facing away (or NaN at d = 0): no light
    // The shadow look-up's bucket: the diamond angle of light -> point, t = y / (|x| + |y|) and
    // then t (x >= 0) or 2 - t, plus 4 where negative.
    const __m128 sign = _mm_set1_ps(-0.0f);
    const __m128 wx = _mm_xor_ps(vx, sign), wy = _mm_xor_ps(vy, sign);
    const __m128 l1 = _mm_add_ps(_mm_andnot_ps(sign, wx), _mm_andnot_ps(sign, wy));
    const __m128 t = _mm_div_ps(wy, _mm_max_ps(l1, _mm_set1_ps(1e-30f)));
    const __m128 right = _mm_cmpge_ps(wx, zero);
    __m128 diamond = _mm_or_ps(_mm_and_ps(right, t), _mm_andnot_ps(right, _mm_sub_ps(_mm_set1_ps(2.0f), t)));
    diamond = _mm_add_ps(diamond, _mm_and_ps(_mm_cmplt_ps(diamond, zero), _mm_set1_ps(4.0f)));
    const __m128i index = _mm_cvttps_epi32(_mm_mul_ps(diamond, _mm_set1_ps(kLightBuckets / 4.0f)));
    _mm_store_si128(reinterpret_cast<__m128i*>(bucket_index + j), index);  // in [0, buckets]
    _mm_store_ps(near + j, l1);
  }
#else
  for (int j = 0; j < m; ++j) {
    const float vx = lx[j] - p.x(), vy = ly[j] - p.y(), vz = lz[j] - p.z();
    const float n_dot_v = n.x() * vx + n.y() * vy + n.z() * vz;
    const float d2 = vx * vx + vy * vy + vz * vz;
    const float inv_d = 1.0f / std::sqrt(d2);
    const float v = lp[j] * n_dot_v * inv_d * inv_d * inv_d;
    c[j] = n_dot_v > 0.0f ? v : 0.0f;
  }
#endif
  for (const int j : sc.shadowing_lights) {
    if (!(c[j] > kNegligibleIrradiance)) continue;
    const Light& l = sc.lights[j];
#if defined(__SSE2__)
    if (!(near[j] > 1e-3f)) continue;  // right below the light
    const PolarIndex::Bucket& bucket = l.index.bucket(std::min(bucket_index[j], kLightBuckets - 1));
#else
    const float wx = p.x() - l.x, wy = p.y() - l.y;  // light -> point
    if (!(std::abs(wx) + std::abs(wy) > 1e-3f)) continue;
    const PolarIndex::Bucket& bucket = l.index.ForDiamond(DiamondAngle(wx, wy));
#endif
    bool shadowed = false;
    if (bucket.count == 1) {
      // One wall is first hit along every direction of the bucket, so p is lit exactly when it
      // lies on the light's side of that wall's line (on it counts as lit).
      const Wall& w = sc.walls[bucket.wall[0]];
      shadowed = w.ex * (p.y() - w.ay) - w.ey * (p.x() - w.ax) < -1e-3f * w.length;
    } else if (bucket.count == PolarIndex::kAll) {
      for (size_t k = 0; k < sc.walls.size() && !shadowed; ++k)
        shadowed = static_cast<int>(k) != skip_wall && SegmentCrossesWall(l.x, l.y, p.x(), p.y(), sc.walls[k]);
    } else {
      for (int k = 0; k < bucket.count && !shadowed; ++k)
        shadowed = bucket.wall[k] != skip_wall && SegmentCrossesWall(l.x, l.y, p.x(), p.y(), sc.walls[bucket.wall[k]]);
    }
    if (shadowed) c[j] = 0.0f;
  }
  if (!sc.objects.empty()) {
    const Vector3f origin = p + 1e-3f * n;
    for (int j = 0; j < static_cast<int>(sc.lights.size()); ++j) {
      if (!(c[j] > 0.0f)) continue;
      const Light& l = sc.lights[j];
      const float wx = p.x() - l.x, wy = p.y() - l.y;  // light -> point
      const std::span<const std::uint16_t> candidates =
          l.objects.At(std::abs(wx) + std::abs(wy) > 1e-6f ? DiamondAngle(wx, wy) : 0.0f);
      if (candidates.empty()) continue;
      const Vector3f v(lx[j] - origin.x(), ly[j] - origin.y(), lz[j] - origin.z());
      const float d = v.norm();
      PrimitiveHit unused;
      for (const std::uint16_t k : candidates) {
        if (sc.objects[k]->Intersect(origin, v / d, d, &unused)) {
          c[j] = 0.0f;
          break;
        }
      }
    }
  }
  float e = sc.ambient;
  for (int j = 0; j < m; ++j) e += c[j];
  return e;
}

// ---- The per-camera ray bundle ------------------------------------------------------------------

struct Sample {
  float dx, dy, dz;   // unit direction in CCS_local axes
  float azimuth;      // atan2(dy, dx) in [0, 2 pi)
};

struct RobotSurface {  // what of the robot a sample sees, CCS_local
  Vector3f p, n;
  Rgb albedo, emission;
};

constexpr std::int32_t kMissesMirror = -2;
constexpr std::int32_t kSeesRoom = -1;

struct Bundle {
  int width = 0, height = 0, spp = 1;
  Vector3f origin_local = Vector3f::Zero();  // the focal point, CCS_local
  std::vector<int> row_x0, row_x1;
  std::vector<std::int64_t> row_offset;      // first sample of each row
  std::vector<Sample> samples;
  std::vector<std::int32_t> ref;             // kMissesMirror, kSeesRoom, or an index into robot
  std::vector<RobotSurface> robot;
  cv::Mat mask;
  // The lens and sensor (CameraHardware): vignetting about the mirror's centre, channel gains.
  float center_x = 0.0f, center_y = 0.0f, rim_px = 1.0f, vignetting = 0.0f;
  Rgb channel_gain = Rgb::Ones();
};

// Strata rows x cols with rows the largest divisor of n not above sqrt(n).
std::pair<int, int> Strata(int n) {
  int rows = 1;
  for (int r = 1; r * r <= n; ++r)
    if (n % r == 0) rows = r;
  return {rows, n / rows};
}

// The z range, CCS_local, of a camera part spanning [z0, z1] along its CCS Z axis (the parts are
// drawn upright on the mast: a camera's fraction of a degree of tilt does not show on them).
std::pair<float, float> LocalZRange(const CameraHardware& c, double z0, double z1) {
  const double h = c.focal_height_cm;
  const bool upright = c.mount == camera::Mount::kUpright;
  const double a = upright ? h + z0 : h - z0, b = upright ? h + z1 : h - z1;
  return {static_cast<float>(std::min(a, b)), static_cast<float>(std::max(a, b))};
}

struct CameraParts {
  std::pair<float, float> housing, mirror;
};

CameraParts PartsOf(const CameraHardware& c, const RobotAppearance& robot) {
  const camera::MirrorOptions& m = c.mirror;
  const double apex = m.b_cm - m.c_cm;
  const double rim = -m.c_cm + m.b_cm * std::sqrt(1.0 + m.rim_radius_cm * m.rim_radius_cm / (m.a_cm * m.a_cm));
  // The housing's mirror-facing end lies where the steepest ray the mirror passes grazes it.
  const double near_end = robot.housing_radius_cm * std::tan(m.min_elevation_deg * std::numbers::pi / 180.0);
  const double far_end = -2.0 * m.c_cm - robot.housing_depth_cm;
  return {LocalZRange(c, far_end, near_end), LocalZRange(c, apex, rim)};
}

// The robot's parts as camera `id` sees them (its own mirror left out: its rays start there).
std::vector<std::unique_ptr<Primitive>> RobotParts(const Hardware& hw_unit, CameraId id, const RobotAppearance& r) {
  std::vector<std::unique_ptr<Primitive>> parts;
  if (!r.visible) return parts;
  const float l_bias = static_cast<float>(hw_unit.l_bias_cm);
  const float hw = static_cast<float>(r.body_width_cm / 2), hl = static_cast<float>(r.body_length_cm / 2);
  const float top = static_cast<float>(r.body_height_cm);
  parts.push_back(std::make_unique<AxisAlignedBox>(Vector3f(-hw, -hl - l_bias, 0.0f), Vector3f(hw, hl - l_bias, top),
                                                   static_cast<float>(r.body_albedo)));
  const CameraParts lower = PartsOf(hw_unit.lower, r), upper = PartsOf(hw_unit.upper, r);
  const Vector2f axis(0.0f, 0.0f);
  const float housing_r = static_cast<float>(r.housing_radius_cm), mast_r = static_cast<float>(r.mast_radius_cm);
  for (const CameraParts* c : {&lower, &upper})
    parts.push_back(std::make_unique<VerticalCylinder>(axis, housing_r, c->housing.first, c->housing.second,
                                                       static_cast<float>(r.housing_albedo)));
  const CameraParts& other = id == CameraId::kLower ? upper : lower;
  parts.push_back(std::make_unique<VerticalCylinder>(
      axis, static_cast<float>(hw_unit.camera(id == CameraId::kLower ? CameraId::kUpper : CameraId::kLower).mirror.rim_radius_cm),
      other.mirror.first, other.mirror.second, static_cast<float>(r.mirror_albedo)));
  // The mast: from the body's top to the lower camera, and on between the two cameras.
  const float lower_bottom = std::min(lower.housing.first, lower.mirror.first);
  const float lower_top = std::max(lower.housing.second, lower.mirror.second);
  const float upper_bottom = std::min(upper.housing.first, upper.mirror.first);
  if (lower_bottom > top)
    parts.push_back(std::make_unique<VerticalCylinder>(axis, mast_r, top, lower_bottom, static_cast<float>(r.mast_albedo)));
  if (upper_bottom > lower_top)
    parts.push_back(
        std::make_unique<VerticalCylinder>(axis, mast_r, lower_top, upper_bottom, static_cast<float>(r.mast_albedo)));
  return parts;
}

Bundle BuildBundle(const Hardware& hw_unit, CameraId id, const RenderOptions& options, int threads) {
  const camera::HyperboloidalMirror mirror(hw_unit.camera(id).TrueMirror());
  const camera::MirrorOptions& m = mirror.options();
  const Eigen::Isometry3d local_from_ccs = hw_unit.LocalFromCcs(id);
  Bundle b;
  b.width = m.width_px;
  b.height = m.height_px;
  b.spp = options.samples_per_pixel;
  b.origin_local = local_from_ccs.translation().cast<float>();
  b.mask = cv::Mat::zeros(b.height, b.width, CV_8UC1);
  b.center_x = static_cast<float>(m.center_px.x());
  b.center_y = static_cast<float>(m.center_px.y());
  b.rim_px = static_cast<float>(mirror.rim_radius_px());
  b.vignetting = static_cast<float>(hw_unit.camera(id).vignetting);
  b.channel_gain = hw_unit.camera(id).channel_gain.cast<float>().array();
  // Rows cover the rim circle, padded by the pixel footprint.
  const double reach = mirror.rim_radius_px() + 1.5;
  b.row_x0.assign(b.height, 0);
  b.row_x1.assign(b.height, 0);
  b.row_offset.assign(b.height + 1, 0);
  for (int y = 0; y < b.height; ++y) {
    const double dy = y - m.center_px.y();
    if (std::abs(dy) < reach) {
      const double half = std::sqrt(reach * reach - dy * dy);
      b.row_x0[y] = std::clamp(static_cast<int>(std::floor(m.center_px.x() - half)), 0, b.width);
      b.row_x1[y] = std::clamp(static_cast<int>(std::ceil(m.center_px.x() + half)) + 1, b.row_x0[y], b.width);
    }
    b.row_offset[y + 1] = b.row_offset[y] + static_cast<std::int64_t>(b.row_x1[y] - b.row_x0[y]) * b.spp;
  }
  b.samples.resize(b.row_offset[b.height]);
  b.ref.assign(b.row_offset[b.height], kMissesMirror);

  const auto parts = RobotParts(hw_unit, id, options.robot);
  const Vector3d turn_x = local_from_ccs.linear().col(0);
  const Vector3d turn_y = local_from_ccs.linear().col(1);
  const Vector3d turn_z = local_from_ccs.linear().col(2);
  const Vector3d pinhole(0.0, 0.0, -2.0 * m.c_cm);
  const auto [strata_rows, strata_cols] = Strata(b.spp);
  std::vector<std::vector<RobotSurface>> robot_rows(b.height);
  ParallelFor(b.height, threads, [&](int y) {
    SplitMix64 rng(StreamSeed(options.seed, 1, static_cast<int>(id), y));
    std::int64_t index = b.row_offset[y];
    for (int x = b.row_x0[y]; x < b.row_x1[y]; ++x) {
      bool any = false;
      for (int j = 0; j < strata_rows; ++j) {
        for (int i = 0; i < strata_cols; ++i, ++index) {
          const double u = options.jitter ? rng.Uniform() : 0.5, v = options.jitter ? rng.Uniform() : 0.5;
          const Vector2d pixel(x + (i + u) / strata_cols - 0.5, y + (j + v) / strata_rows - 0.5);
          const auto hit = mirror.IntersectPixelRay(pixel);
          if (!hit) continue;
          any = true;
          // The law of reflection at the exact surface; for this single-viewpoint mirror the
          // reflected ray passes through the focus, so it is traced from there.
          const Vector3d in = (hit->point - pinhole).normalized();
          const Vector3d out = (in - 2.0 * in.dot(hit->normal) * hit->normal).normalized();
          const Vector3d d = out.x() * turn_x + out.y() * turn_y + out.z() * turn_z;
          double az = std::atan2(d.y(), d.x());
          if (az < 0) az += kTwoPi;
          b.samples[index] = Sample{static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z()),
                                    static_cast<float>(std::min(az, std::nextafter(kTwoPi, 0.0)))};
          b.ref[index] = kSeesRoom;
          PrimitiveHit best;
          best.t = kInf;
          const Vector3f df = d.cast<float>();
          for (const auto& part : parts) part->Intersect(b.origin_local, df, best.t, &best);
          if (best.t < kInf) {
            b.ref[index] = static_cast<std::int32_t>(robot_rows[y].size());  // row-local for now
            robot_rows[y].push_back(
                RobotSurface{b.origin_local + best.t * df, best.normal, best.look->albedo, best.emission});
          }
        }
      }
      if (any) b.mask.at<std::uint8_t>(y, x) = 255;
    }
  });
  // Row-local robot indices to global ones, in row order (deterministic).
  for (int y = 0; y < b.height; ++y) {
    const auto base = static_cast<std::int32_t>(b.robot.size());
    for (std::int64_t k = b.row_offset[y]; k < b.row_offset[y + 1]; ++k)
      if (b.ref[k] >= 0) b.ref[k] += base;
    b.robot.insert(b.robot.end(), robot_rows[y].begin(), robot_rows[y].end());
  }
  return b;
}

// ---- Scene set-up --------------------------------------------------------------------------------

Scene BuildScene(const Room& room, const geometry::Pose2& room_from_vcs, const RenderOptions& options,
                 double l_bias_cm, std::span<const Primitive* const> objects) {
  Scene sc;
  const int n = room.wall_count();
  sc.walls.resize(n);
  const geometry::Pose2 room_from_local = geometry::GcsFromCcsLocalTransform(room_from_vcs, l_bias_cm);
  const Vector2d mast = room_from_local.translation;
  for (int k = 0; k < n; ++k) {
    Wall& w = sc.walls[k];
    w.a = room.WallStart(k);
    w.b = room.WallEnd(k);
    const Vector2d e = w.b - w.a;
    const double len = e.norm();
    w.ax = static_cast<float>(w.a.x());
    w.ay = static_cast<float>(w.a.y());
    w.ex = static_cast<float>(e.x());
    w.ey = static_cast<float>(e.y());
    w.length = static_cast<float>(len);
    w.dir_x = static_cast<float>(e.x() / len);
    w.dir_y = static_cast<float>(e.y() / len);
    w.nx = -w.dir_y;
    w.ny = w.dir_x;
    w.c_origin = static_cast<float>(Cross(w.a - mast, e));
    w.s_start = k == 0 ? 0.0f : sc.walls[k - 1].s_start + sc.walls[k - 1].length;
  }
  // An open door shows the unlit room beyond; a daylight window is an emitter (set below, once
  // the lights are known), its albedo 0.
  constexpr float kRoomBeyondAlbedo = 0.03f;
  for (int k = 0; k < static_cast<int>(room.openings.size()); ++k) {
    const Opening& o = room.openings[k];
    if (o.wall < 0 || o.wall >= n) continue;
    Look look = Look::Of(o.type == Opening::Type::kDoor ? room.materials.door : room.materials.window, 100 + k);
    if (o.type == Opening::Type::kDoor && o.open_deg > 0) look = Look::Grey(kRoomBeyondAlbedo);
    if (o.daylight) look = Look::Grey(0.0f);
    sc.walls[o.wall].patches.push_back(Patch{static_cast<float>(o.offset_cm), static_cast<float>(o.offset_cm + o.width_cm),
                                             static_cast<float>(o.bottom_cm), static_cast<float>(o.top_cm), look,
                                             Rgb::Zero(), k});
    if (o.daylight && room.sun)
      sc.sun_windows.push_back(Scene::SunWindow{o.wall, static_cast<float>(o.offset_cm),
                                                static_cast<float>(o.offset_cm + o.width_cm),
                                                static_cast<float>(o.bottom_cm), static_cast<float>(o.top_cm)});
  }
  if (room.sun && !sc.sun_windows.empty()) {
    const double az = room.sun->azimuth_rad, el = room.sun->elevation_rad;
    sc.has_sun = room.sun->intensity > 0.0;
    sc.sun_dir = Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)).cast<float>();
    sc.sun_intensity = static_cast<float>(room.sun->intensity);
  }
  sc.primary.Build(sc.walls, mast, /*diamond=*/false, kPrimaryBuckets);
  const std::vector<PointLight> lights = RoomLights(room, options);
  sc.lights.resize(lights.size());
  for (size_t j = 0; j < lights.size(); ++j) {
    Light& l = sc.lights[j];
    const Vector3d& p = lights[j].position_cm;
    l.x = static_cast<float>(p.x());
    l.y = static_cast<float>(p.y());
    l.z = static_cast<float>(p.z());
    // In the kernel of the polygon (inside every wall's half-plane) a light sees the whole room.
    l.sees_everything = true;
    for (const Wall& w : sc.walls) l.sees_everything &= Cross(w.b - w.a, p.head<2>() - w.a) > 1e-6;
    if (!l.sees_everything) {
      l.index.Build(sc.walls, p.head<2>(), /*diamond=*/true, kLightBuckets);
      sc.shadowing_lights.push_back(static_cast<int>(j));
    }
  }
  sc.packed_lights = static_cast<int>((lights.size() + 3) / 4 * 4);
  sc.light_x.assign(sc.packed_lights, 0.0f);
  sc.light_y.assign(sc.packed_lights, 0.0f);
  sc.light_z.assign(sc.packed_lights, 1e6f);  // far above: no light from the padding
  sc.light_power.assign(sc.packed_lights, 0.0f);
  for (size_t j = 0; j < lights.size(); ++j) {
    sc.light_x[j] = sc.lights[j].x;
    sc.light_y[j] = sc.lights[j].y;
    sc.light_z[j] = sc.lights[j].z;
    sc.light_power[j] = static_cast<float>(lights[j].intensity * 1e4);
  }
  sc.height = static_cast<float>(room.ceiling_height_cm);
  sc.mopboard = static_cast<float>(room.mopboard_height_cm);
  sc.floor = Look::Of(room.materials.floor, 1);
  sc.ceiling = Look::Of(room.materials.ceiling, 2);
  sc.wall = Look::Of(room.materials.wall, 3);
  sc.mopboard_look = Look::Of(room.materials.mopboard, 4);
  // The room's own lamps are seen, as bulbs; the default lights stand for a ceiling's lighting and
  // are not drawn.
  for (const RoomLight& l : room.lights) {
    const float radiance = static_cast<float>(l.intensity * 1e4 / (std::numbers::pi * kBulbRadiusCm * kBulbRadiusCm));
    sc.bulbs.emplace_back(l.position_cm.cast<float>(), kBulbRadiusCm, Look::Grey(0.0f), Rgb::Constant(radiance));
  }
  sc.mopboard_depth = static_cast<float>(room.mopboard_depth_cm);
  sc.ambient = static_cast<float>(options.ambient);
  sc.solids = RoomSolids(room);
  for (const auto& s : sc.solids) sc.object_list.push_back(s.get());
  sc.object_list.insert(sc.object_list.end(), objects.begin(), objects.end());
  sc.objects = sc.object_list;
  sc.seen = sc.object_list;
  for (const Sphere& b : sc.bulbs) sc.seen.push_back(&b);
  // Culling by direction: the cameras sit within a few mm of the mast's line (its tilt, their
  // decentring), so 2 cm of widening keeps every object a camera ray can meet in its bucket.
  constexpr int kObjectBuckets = 1024;
  if (!sc.seen.empty()) sc.primary_objects.Build(sc.seen, mast.cast<float>(), /*diamond=*/false, kObjectBuckets, 2.0f);
  if (!sc.objects.empty())
    for (Light& l : sc.lights) l.objects.Build(sc.objects, Vector2f(l.x, l.y), /*diamond=*/true, kObjectBuckets, 0.01f);
  // Daylight: L times the radiance of a white (albedo 1) wall at the window's centre.
  for (const Opening& o : room.openings) {
    if (!o.daylight || o.wall < 0 || o.wall >= n) continue;
    Wall& w = sc.walls[o.wall];
    const double s_mid = o.offset_cm + 0.5 * o.width_cm, z_mid = 0.5 * (o.bottom_cm + o.top_cm);
    const Vector3f p(static_cast<float>(w.a.x() + s_mid * w.dir_x) + 0.01f * w.nx,
                     static_cast<float>(w.a.y() + s_mid * w.dir_y) + 0.01f * w.ny, static_cast<float>(z_mid));
    const float white = Irradiance(sc, p, Vector3f(w.nx, w.ny, 0.0f), o.wall);
    const int index = static_cast<int>(&o - room.openings.data());
    for (Patch& patch : w.patches)
      if (patch.opening == index) patch.emission = static_cast<float>(*o.daylight) * white * kSkyColour;
  }
  double theta = room_from_local.rotation_rad;
  theta -= kTwoPi * std::floor(theta / kTwoPi);
  sc.theta = static_cast<float>(theta);
  if (!(sc.theta < static_cast<float>(kTwoPi))) sc.theta = 0.0f;
  sc.cos_t = static_cast<float>(std::cos(theta));
  sc.sin_t = static_cast<float>(std::sin(theta));
  sc.mast_x = static_cast<float>(mast.x());
  sc.mast_y = static_cast<float>(mast.y());
  return sc;
}

// The sun's irradiance at p (normal n) through the daylight windows: where the ray towards the
// sun leaves the room through a window's opening, with no other wall and no object in between.
inline float SunIrradiance(const Scene& sc, const Vector3f& p, const Vector3f& n) {
  if (!sc.has_sun) return 0.0f;
  const Vector3f& s = sc.sun_dir;
  const float cos_in = n.dot(s);
  if (!(cos_in > 0.0f)) return 0.0f;
  float e = 0.0f;
  for (const Scene::SunWindow& win : sc.sun_windows) {
    const Wall& w = sc.walls[win.wall];
    const float den = s.x() * w.nx + s.y() * w.ny;
    if (!(den < -1e-6f)) continue;  // the sun is on the room's side of this wall
    const float inside = (p.x() - w.ax) * w.nx + (p.y() - w.ay) * w.ny;
    if (!(inside >= -0.5f)) continue;
    const float lambda = -inside / den;
    const float qx = p.x() + lambda * s.x(), qy = p.y() + lambda * s.y(), qz = p.z() + lambda * s.z();
    const float along = (qx - w.ax) * w.dir_x + (qy - w.ay) * w.dir_y;
    if (along < win.s0 || along > win.s1 || qz < win.z0 || qz > win.z1) continue;
    bool blocked = false;
    for (size_t k = 0; k < sc.walls.size() && !blocked; ++k)
      blocked = static_cast<int>(k) != win.wall && SegmentCrossesWall(p.x(), p.y(), qx, qy, sc.walls[k]);
    if (!blocked && !sc.objects.empty()) {
      const Vector3f origin = p + 1e-3f * n;
      PrimitiveHit unused;
      for (const Primitive* o : sc.objects) {
        if (o->Intersect(origin, s, lambda, &unused)) {
          blocked = true;
          break;
        }
      }
    }
    if (!blocked) e += sc.sun_intensity * cos_in;
  }
  return e;
}

// The albedo of `look` at room point p on a surface with normal n, with the surface coordinates
// derived from the surface (floor and ceiling x, y; anything upright: its run and its height).
inline Rgb AlbedoAt(const Look& look, const Vector3f& p, const Vector3f& n) {
  if (look.plain()) return look.albedo;
  if (std::abs(n.z()) > 0.5f) return TexturedAlbedo(look, p.x(), p.y());
  return TexturedAlbedo(look, -n.y() * p.x() + n.x() * p.y(), p.z());
}

// Schlick's approximation of a dielectric finish's Fresnel reflectance (F0 = 0.04, n ~ 1.5).
inline float Fresnel(float cos_incidence) {
  const float m = 1.0f - std::clamp(cos_incidence, 0.0f, 1.0f);
  const float m2 = m * m;
  return 0.04f + 0.96f * m2 * m2 * m;
}

// What a glossy floor mirrors, traced once per pixel: the samples of one pixel meet the floor
// within a fraction of it, and the reflection is blurred far wider than that.
struct MirrorCache {
  bool valid = false;
  Rgb value = Rgb::Zero();
};

// Radiance along a ray from o in the room's direction (ux, uy, uz), unit, whose horizontal
// direction has azimuth az in [0, 2 pi) (the primary index is around the mast; every ray traced
// here starts above or below the cameras' mast position to within their offset on it). `jitter`
// in [-1, 1] spreads a glossy floor's reflection; with no `mirror` no reflection is traced.
Rgb TraceRoom(const Scene& sc, const Vector3f& o, float ux, float uy, float uz, float az, float jitter, MirrorCache* mirror) {
  const PolarIndex::Bucket& bucket = sc.primary.ForTrueAngle(az);
  // cross(A - o, E) from the mast's cross(A - O, E): the ray starts at o, not at the mast O.
  const float dx = sc.mast_x - o.x(), dy = sc.mast_y - o.y();
  const auto c_of = [&](const Wall& w) { return w.c_origin + dx * w.ey - dy * w.ex; };
  int wall = -1;
  float t = kInf;
  if (bucket.count == 1) {
    const Wall& w = sc.walls[bucket.wall[0]];
    const float den = ux * w.ey - uy * w.ex;
    if (den > 0.0f) {
      t = c_of(w) / den;
      wall = bucket.wall[0];
    }
  } else {
    const int count = bucket.count == PolarIndex::kAll ? static_cast<int>(sc.walls.size()) : bucket.count;
    for (int k = 0; k < count; ++k) {
      const int index = bucket.count == PolarIndex::kAll ? k : bucket.wall[k];
      const Wall& w = sc.walls[index];
      const float den = ux * w.ey - uy * w.ex;
      if (!(den > 0.0f)) continue;
      const float rx = w.ax - o.x(), ry = w.ay - o.y();
      const float tk = c_of(w) / den, sk = (rx * uy - ry * ux) / den;
      if (sk >= -1e-4f && sk <= 1.0f + 1e-4f && tk < t) {
        t = tk;
        wall = index;
      }
    }
  }
  enum class Surface { kFloor, kCeiling, kWall, kMopboard, kPatch, kObject };
  Surface surface;
  Vector3f n;
  const Look* look = nullptr;
  Rgb emission = Rgb::Zero();
  int on_wall = -1;
  const float z = o.z() + t * uz;
  if (!(z >= 0.0f)) {  // below the wall's foot: the floor
    t = -o.z() / uz;
    n = Vector3f::UnitZ();
    look = &sc.floor;
    surface = Surface::kFloor;
  } else if (z > sc.height) {
    t = (sc.height - o.z()) / uz;
    n = -Vector3f::UnitZ();
    look = &sc.ceiling;
    surface = Surface::kCeiling;
  } else {
    const Wall& w = sc.walls[wall];
    n = Vector3f(w.nx, w.ny, 0.0f);
    on_wall = wall;
    const float along = (o.x() + t * ux - w.ax) * w.dir_x + (o.y() + t * uy - w.ay) * w.dir_y;
    surface = z < sc.mopboard ? Surface::kMopboard : Surface::kWall;
    look = z < sc.mopboard ? &sc.mopboard_look : &sc.wall;
    for (const Patch& patch : w.patches) {
      if (along >= patch.s0 && along <= patch.s1 && z >= patch.z0 && z <= patch.z1) {
        look = &patch.look;
        emission = patch.emission;
        surface = Surface::kPatch;
      }
    }
  }
  // A mopboard proud of the wall (room/2): its face, `depth` in front of the wall's plane, and its
  // top between the two (the wall the ray meets; at a corner the neighbour's face is not drawn).
  if (sc.mopboard_depth > 0.0f && wall >= 0 && uz < 0.0f && std::isfinite(t)) {
    const Wall& w = sc.walls[wall];
    const float den = ux * w.ey - uy * w.ex;
    const float t_face = (c_of(w) - sc.mopboard_depth * w.length) / den;
    const float z_face = o.z() + t_face * uz;
    if (z_face >= 0.0f && z_face < sc.mopboard) {
      t = t_face;
      n = Vector3f(w.nx, w.ny, 0.0f);
      surface = Surface::kMopboard;
      look = &sc.mopboard_look;
      emission = Rgb::Zero();
      on_wall = -1;
    } else if (z_face >= sc.mopboard && o.z() + t * uz < sc.mopboard) {
      t = (sc.mopboard - o.z()) / uz;
      n = Vector3f::UnitZ();
      surface = Surface::kMopboard;
      look = &sc.mopboard_look;
      emission = Rgb::Zero();
      on_wall = -1;
    }
  }
  const Vector3f u(ux, uy, uz);
  if (!sc.seen.empty()) {
    PrimitiveHit hit;
    hit.t = t;
    bool any = false;
    for (const std::uint16_t k : sc.primary_objects.At(az)) any |= sc.seen[k]->Intersect(o, u, hit.t, &hit);
    if (any) {
      t = hit.t;
      n = hit.normal;
      look = hit.look;
      emission = hit.emission;
      surface = Surface::kObject;
      on_wall = -1;
    }
  }
  if (!std::isfinite(t)) return sc.ambient * look->albedo;  // a horizontal ray with no wall: cannot happen inside
  if ((look->albedo == 0.0f).all()) return emission;
  const Vector3f p = o + t * u;
  Rgb albedo;
  if (look->plain()) {
    albedo = look->albedo;
  } else if (surface == Surface::kWall || surface == Surface::kMopboard || surface == Surface::kPatch) {
    const Wall& w = sc.walls[wall];
    albedo = TexturedAlbedo(*look, w.s_start + (p.x() - w.ax) * w.dir_x + (p.y() - w.ay) * w.dir_y, p.z());
  } else {
    albedo = AlbedoAt(*look, p, n);
  }
  const float lamps = Irradiance(sc, p, n, on_wall);
  const float sun = SunIrradiance(sc, p, n);
  Rgb radiance = albedo * (lamps + sun * kSunColour) + emission;
  // A glossy floor mirrors the room (the image method: the reflected ray is the ray from the
  // cameras' mirror image below the floor), its sharpness spread in elevation by the roughness.
  if (mirror != nullptr && surface == Surface::kFloor && look->gloss > 0.0f) {
    const float f = look->gloss * Fresnel(-uz);
    if (!mirror->valid) {
      const float spread = 0.002f + 0.12f * (1.0f - look->gloss);
      const float rz = std::clamp(-uz + spread * jitter, 0.002f, 0.999f);
      const float k = std::sqrt((1.0f - rz * rz) / std::max(ux * ux + uy * uy, 1e-12f));
      mirror->value = TraceRoom(sc, Vector3f(o.x(), o.y(), -o.z()), k * ux, k * uy, rz, az, 0.0f, nullptr);
      mirror->valid = true;
    }
    radiance = (1.0f - f) * radiance + f * mirror->value;
  }
  return radiance;
}

// Traces one row of one camera into linear RGB pixel values (interleaved, exposure not applied).
void TraceRow(const Bundle& b, const Scene& sc, int y, float* out) {
  const Vector3f o(sc.cos_t * b.origin_local.x() - sc.sin_t * b.origin_local.y() + sc.mast_x,
                   sc.sin_t * b.origin_local.x() + sc.cos_t * b.origin_local.y() + sc.mast_y, b.origin_local.z());
  const float scale = 1.0f / static_cast<float>(b.spp);
  std::int64_t index = b.row_offset[y];
  for (int x = b.row_x0[y]; x < b.row_x1[y]; ++x) {
    Rgb sum = Rgb::Zero();
    MirrorCache mirror;
    for (int k = 0; k < b.spp; ++k, ++index) {
      const std::int32_t ref = b.ref[index];
      if (ref == kMissesMirror) continue;
      if (ref == kSeesRoom) {
        const Sample& s = b.samples[index];
        const float ux = sc.cos_t * s.dx - sc.sin_t * s.dy, uy = sc.sin_t * s.dx + sc.cos_t * s.dy;
        float az = s.azimuth + sc.theta;
        if (az >= static_cast<float>(kTwoPi)) az -= static_cast<float>(kTwoPi);
        // A fixed pattern per sample (like its jitter) spreads a glossy reflection.
        const float jitter = 2.0f * Hash01(static_cast<std::int32_t>(index), 977, 0x61055) - 1.0f;
        sum += TraceRoom(sc, o, ux, uy, s.dz, az, jitter, &mirror);
      } else {
        const RobotSurface& r = b.robot[ref];
        const Vector3f p(sc.cos_t * r.p.x() - sc.sin_t * r.p.y() + sc.mast_x,
                         sc.sin_t * r.p.x() + sc.cos_t * r.p.y() + sc.mast_y, r.p.z());
        const Vector3f n(sc.cos_t * r.n.x() - sc.sin_t * r.n.y(), sc.sin_t * r.n.x() + sc.cos_t * r.n.y(), r.n.z());
        sum += r.albedo * (Irradiance(sc, p, n, -1) + SunIrradiance(sc, p, n) * kSunColour) + r.emission;
      }
    }
    sum *= scale;
    out[3 * x] = sum.x();
    out[3 * x + 1] = sum.y();
    out[3 * x + 2] = sum.z();
  }
}

cv::Mat MotionKernel(double sigma_px, double angle_rad) {
  const int half = static_cast<int>(std::ceil(3.0 * sigma_px));
  cv::Mat kernel = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32F);
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  for (double t = -3.0 * sigma_px; t <= 3.0 * sigma_px + 1e-9; t += 0.125) {
    const double w = std::exp(-0.5 * t * t / (sigma_px * sigma_px));
    const double x = half + t * c, y = half + t * s;
    const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, 2 * half - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, 2 * half - 1);
    const double fx = std::clamp(x - x0, 0.0, 1.0), fy = std::clamp(y - y0, 0.0, 1.0);
    kernel.at<float>(y0, x0) += static_cast<float>(w * (1 - fx) * (1 - fy));
    kernel.at<float>(y0, x0 + 1) += static_cast<float>(w * fx * (1 - fy));
    kernel.at<float>(y0 + 1, x0) += static_cast<float>(w * (1 - fx) * fy);
    kernel.at<float>(y0 + 1, x0 + 1) += static_cast<float>(w * fx * fy);
  }
  return kernel / cv::sum(kernel)[0];
}

constexpr int kGammaLutSize = 65536;

// The standard normal's quantile at p in (0, 1): Newton's method on the CDF from 0, which on the
// convex lower half never overshoots (the upper half by symmetry).
double NormalQuantile(double p) {
  if (p > 0.5) return -NormalQuantile(1.0 - p);
  double x = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double cdf = 0.5 * std::erfc(-x / std::numbers::sqrt2);
    const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
    const double step = (cdf - p) / pdf;
    x -= step;
    if (std::abs(step) < 1e-12) break;
  }
  return x;
}

// normal_table[i]: the standard normal's quantile at (i + 0.5) / 65536, built once per process.
const std::vector<float>& NormalTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(65536);
    for (int i = 0; i < 65536; ++i) t[i] = static_cast<float>(NormalQuantile((i + 0.5) / 65536.0));
    return t;
  }();
  return table;
}

}  // namespace

// ---- Primitives ----------------------------------------------------------------------------------

Look Look::Of(const Material& m, std::uint32_t seed) {
  Look look;
  look.albedo = m.albedo.cast<float>().array();
  look.texture = m.texture;
  look.scale_cm = static_cast<float>(m.ScaleCm());
  look.contrast = static_cast<float>(m.contrast);
  look.gloss = static_cast<float>(m.gloss);
  look.seed = seed;
  return look;
}

Look Look::Grey(float albedo) {
  Look look;
  look.albedo = Rgb::Constant(albedo);
  return look;
}

Rgb TexturedAlbedo(const Look& look, float u, float v) {
  if (look.plain()) return look.albedo;
  const float s = look.scale_cm, c = look.contrast;
  const std::uint32_t seed = look.seed * 0x9E3779B9u + static_cast<std::uint32_t>(look.texture);
  float factor = 1.0f;
  Rgb albedo = look.albedo;
  switch (look.texture) {
    case Texture::kPlanks: {
      // Boards `s` wide and 8 s long, each row's joints staggered; a tone per board, a grain of
      // streaks along it, dark seams 2 mm wide between boards.
      const float length = 8.0f * s;
      const float rv = v / s, row_f = FastFloor(rv);
      const auto row = static_cast<std::int32_t>(row_f);
      const float shifted = u / length + Hash01(row, 7, seed);
      const float col_f = FastFloor(shifted);
      const auto col = static_cast<std::int32_t>(col_f);
      const float fv = rv - row_f, fu = shifted - col_f;
      const float tone = 1.0f + 0.8f * c * (Hash01(row, col, seed) - 0.5f);
      const float grain = 1.0f + 0.5f * c * (ValueNoise(u / 25.0f, v / 0.35f + 31.0f * col, seed + 1) - 0.5f) +
                          0.2f * c * (ValueNoise(u / 4.0f, v / 0.12f, seed + 2) - 0.5f);
      factor = tone * grain;
      const float seam = 0.1f;  // half a seam, cm
      if (std::min(fv, 1.0f - fv) * s < seam || std::min(fu, 1.0f - fu) * length < seam) factor *= 1.0f - 0.6f * std::min(1.0f, 2.0f * c);
      break;
    }
    case Texture::kTiles: {
      // Square tiles of side s with grout lines between, a tone per tile and a faint mottle.
      const float half_grout = std::max(0.15f, 0.006f * s);
      const float ru = u / s, rv = v / s;
      const float iu = FastFloor(ru), iv = FastFloor(rv);
      const float fu = ru - iu, fv = rv - iv;
      if (std::min(fu, 1.0f - fu) * s < half_grout || std::min(fv, 1.0f - fv) * s < half_grout) {
        const float grout = 0.45f;  // a mid-grey cement
        return (albedo + std::min(1.0f, 1.5f * c) * (Rgb::Constant(grout) - albedo)).min(1.0f).max(0.0f);
      }
      factor = 1.0f + 0.25f * c * (Hash01(static_cast<std::int32_t>(iu), static_cast<std::int32_t>(iv), seed) - 0.5f) +
               0.12f * c * (ValueNoise(u / 3.0f, v / 3.0f, seed + 1) - 0.5f);
      break;
    }
    case Texture::kCarpet: {
      // Tufts of size s and a mottle 12 times larger.
      factor = 1.0f + c * (0.8f * (ValueNoise(u / s, v / s, seed) - 0.5f) + 0.5f * (ValueNoise(u / (12.0f * s), v / (12.0f * s), seed + 1) - 0.5f));
      break;
    }
    case Texture::kPlaster: {
      // A trowelled surface: undulations of size s and a finer grain.
      factor = 1.0f + c * (0.6f * (ValueNoise(u / s, v / s, seed) - 0.5f) + 0.3f * (ValueNoise(4.0f * u / s, 4.0f * v / s, seed + 1) - 0.5f));
      break;
    }
    case Texture::kPlain: break;
  }
  return (albedo * factor).min(1.0f).max(0.0f);
}

AxisAlignedBox::AxisAlignedBox(const Vector3f& min, const Vector3f& max, float albedo, float emission)
    : min_(min), max_(max), look_(Look::Grey(albedo)), emission_(Rgb::Constant(emission)) {}
AxisAlignedBox::AxisAlignedBox(const Vector3f& min, const Vector3f& max, const Look& look, const Rgb& emission)
    : min_(min), max_(max), look_(look), emission_(emission) {}

OrientedBox::OrientedBox(const Vector2f& center_xy, const Vector2f& half_extents, float heading_rad, float z0, float z1,
                         const Look& albedo, const Rgb& emission)
    : center_(center_xy),
      half_(half_extents),
      cos_(std::cos(heading_rad)),
      sin_(std::sin(heading_rad)),
      local_(Vector3f(-half_extents.x(), -half_extents.y(), z0), Vector3f(half_extents.x(), half_extents.y(), z1), albedo,
             emission) {}

bool AxisAlignedBox::FootprintCircle(Vector2f* center, float* radius) const {
  *center = 0.5f * (min_ + max_).head<2>();
  *radius = 0.5f * (max_ - min_).head<2>().norm();
  return true;
}

bool OrientedBox::FootprintCircle(Vector2f* center, float* radius) const {
  *center = center_;
  *radius = half_.norm();
  return true;
}

bool VerticalCylinder::FootprintCircle(Vector2f* center, float* radius) const {
  *center = axis_;
  *radius = radius_;
  return true;
}

bool Sphere::FootprintCircle(Vector2f* center, float* radius) const {
  *center = center_.head<2>();
  *radius = radius_;
  return true;
}

bool OrientedBox::Intersect(const Vector3f& o, const Vector3f& d, float t_max, PrimitiveHit* hit) const {
  // Into the box's frame: translate to its centre, turn by -heading.
  const Vector3f ol = IntoUprightFrame(Vector3f(o.x() - center_.x(), o.y() - center_.y(), o.z()), cos_, sin_);
  PrimitiveHit local = *hit;
  if (!local_.Intersect(ol, IntoUprightFrame(d, cos_, sin_), t_max, &local)) return false;
  *hit = local;
  hit->normal = OutOfUprightFrame(local.normal, cos_, sin_);
  return true;
}

OrientedBoxGroup::OrientedBoxGroup(const Vector2f& origin_xy, float heading_rad,
                                   const std::vector<std::pair<Vector3f, Vector3f>>& parts, const Look& look)
    : origin_(origin_xy), cos_(std::cos(heading_rad)), sin_(std::sin(heading_rad)) {
  min_ = Vector3f::Constant(kInf);
  max_ = Vector3f::Constant(-kInf);
  for (const auto& [lo, hi] : parts) {
    parts_.emplace_back(lo, hi, look);
    min_ = min_.cwiseMin(lo);
    max_ = max_.cwiseMax(hi);
  }
}

bool OrientedBoxGroup::Intersect(const Vector3f& o, const Vector3f& d, float t_max, PrimitiveHit* hit) const {
  const Vector3f ol = IntoUprightFrame(Vector3f(o.x() - origin_.x(), o.y() - origin_.y(), o.z()), cos_, sin_);
  const Vector3f dl = IntoUprightFrame(d, cos_, sin_);
  // Does the segment o + t d, 0 < t < t_max, pass through the bounds at all (from inside counts)?
  float t0 = 0.0f, t1 = t_max;
  for (int i = 0; i < 3; ++i) {
    if (dl[i] == 0.0f) {
      if (ol[i] < min_[i] || ol[i] > max_[i]) return false;
      continue;
    }
    const float inv = 1.0f / dl[i];
    float tn = (min_[i] - ol[i]) * inv, tf = (max_[i] - ol[i]) * inv;
    if (tn > tf) std::swap(tn, tf);
    t0 = std::max(t0, tn);
    t1 = std::min(t1, tf);
    if (t0 > t1) return false;
  }
  PrimitiveHit local = *hit;
  bool any = false;
  float best = t_max;
  for (const AxisAlignedBox& part : parts_) {
    if (part.Intersect(ol, dl, best, &local)) {
      any = true;
      best = local.t;
    }
  }
  if (!any) return false;
  *hit = local;
  hit->normal = OutOfUprightFrame(local.normal, cos_, sin_);
  return true;
}

bool OrientedBoxGroup::FootprintCircle(Vector2f* center, float* radius) const {
  const Vector3f c = OutOfUprightFrame(0.5f * (min_ + max_), cos_, sin_);
  *center = origin_ + c.head<2>();
  *radius = 0.5f * (max_ - min_).head<2>().norm();
  return true;
}

bool AxisAlignedBox::Intersect(const Vector3f& o, const Vector3f& d, float t_max, PrimitiveHit* hit) const {
  float t0 = -kInf, t1 = t_max;
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0f) {
      if (o[i] < min_[i] || o[i] > max_[i]) return false;
      continue;
    }
    const float inv = 1.0f / d[i];
    float tn = (min_[i] - o[i]) * inv, tf = (max_[i] - o[i]) * inv;
    if (tn > tf) std::swap(tn, tf);
    if (tn > t0) {
      t0 = tn;
      axis = i;
    }
    t1 = std::min(t1, tf);
    if (t0 > t1) return false;
  }
  if (axis < 0 || !(t0 > kEps) || !(t0 < t_max)) return false;  // from inside, or beyond t_max
  hit->t = t0;
  hit->normal = Vector3f::Zero();
  hit->normal[axis] = d[axis] > 0.0f ? -1.0f : 1.0f;
  hit->look = &look_;
  hit->emission = emission_;
  return true;
}

VerticalCylinder::VerticalCylinder(const Vector2f& axis_xy, float radius, float z0, float z1, float albedo,
                                   float emission)
    : axis_(axis_xy), radius_(radius), z0_(z0), z1_(z1), look_(Look::Grey(albedo)), emission_(Rgb::Constant(emission)) {}

bool VerticalCylinder::Intersect(const Vector3f& o, const Vector3f& d, float t_max, PrimitiveHit* hit) const {
  float best = t_max;
  Vector3f normal = Vector3f::UnitZ();
  const float rx = o.x() - axis_.x(), ry = o.y() - axis_.y();
  const float a = d.x() * d.x() + d.y() * d.y();
  if (a > 0.0f) {
    const float b = rx * d.x() + ry * d.y(), c = rx * rx + ry * ry - radius_ * radius_;
    const float disc = b * b - a * c;
    if (disc >= 0.0f && c > 0.0f) {  // from outside: the entry point
      const float t = (-b - std::sqrt(disc)) / a;
      const float z = o.z() + t * d.z();
      if (t > kEps && t < best && z >= z0_ && z <= z1_) {
        best = t;
        normal = Vector3f((rx + t * d.x()) / radius_, (ry + t * d.y()) / radius_, 0.0f);
      }
    }
  }
  if (d.z() != 0.0f) {
    const float cap = d.z() > 0.0f ? z0_ : z1_;  // the cap that faces the ray
    const float t = (cap - o.z()) / d.z();
    const float px = rx + t * d.x(), py = ry + t * d.y();
    if (t > kEps && t < best && px * px + py * py <= radius_ * radius_) {
      best = t;
      normal = Vector3f(0.0f, 0.0f, d.z() > 0.0f ? -1.0f : 1.0f);
    }
  }
  if (!(best < t_max)) return false;
  hit->t = best;
  hit->normal = normal;
  hit->look = &look_;
  hit->emission = emission_;
  return true;
}

Sphere::Sphere(const Vector3f& center, float radius, float albedo, float emission)
    : center_(center), radius_(radius), look_(Look::Grey(albedo)), emission_(Rgb::Constant(emission)) {}
Sphere::Sphere(const Vector3f& center, float radius, const Look& look, const Rgb& emission)
    : center_(center), radius_(radius), look_(look), emission_(emission) {}

bool Sphere::Intersect(const Vector3f& o, const Vector3f& d, float t_max, PrimitiveHit* hit) const {
  const Vector3f r = o - center_;
  const float b = r.dot(d), c = r.squaredNorm() - radius_ * radius_;
  const float disc = b * b - c;
  if (disc < 0.0f) return false;
  const float sq = std::sqrt(disc);
  float t = -b - sq;
  if (!(t > kEps)) t = -b + sq;
  if (!(t > kEps) || !(t < t_max)) return false;
  hit->t = t;
  hit->normal = (r + t * d) / radius_;
  hit->look = &look_;
  hit->emission = emission_;
  return true;
}

// ---- Options -------------------------------------------------------------------------------------

std::string RenderOptions::Check() const {
  auto finite = [](double v) { return std::isfinite(v); };
  auto unit = [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; };
  if (samples_per_pixel < 1 || samples_per_pixel > 256) return "samples_per_pixel must be in [1, 256]";
  if (!(finite(ambient) && ambient >= 0.0)) return "ambient must be a finite number >= 0";
  if (lights.size() > 64) return "lights: at most 64";
  for (size_t j = 0; j < lights.size(); ++j) {
    if (!lights[j].position_cm.allFinite()) return "lights[" + std::to_string(j) + "].position must be finite";
    if (!(finite(lights[j].intensity) && lights[j].intensity >= 0.0))
      return "lights[" + std::to_string(j) + "].intensity must be a finite number >= 0";
  }
  if (!(finite(default_light_intensity) && default_light_intensity >= 0.0))
    return "default_light_intensity must be a finite number >= 0";
  if (!(finite(exposure) && exposure > 0.0)) return "exposure must be a finite number > 0";
  if (!(finite(gamma) && gamma > 0.0)) return "gamma must be a finite number > 0";
  if (!(finite(metering_target) && metering_target > 0.0 && metering_target < 1.0))
    return "metering_target must be in (0, 1)";
  if (!(finite(exposure_min) && finite(exposure_max) && exposure_min > 0.0 && exposure_max >= exposure_min))
    return "exposure_min and exposure_max must be finite with 0 < min <= max";
  if (!(finite(glare) && glare >= 0.0 && glare <= 1.0)) return "glare must be in [0, 1]";
  if (!(finite(glare_radius_px) && glare_radius_px > 0.0 && glare_radius_px <= 50.0))
    return "glare_radius_px must be in (0, 50]";
  if (!(finite(full_well_e) && full_well_e > 0.0)) return "full_well_e must be a finite number > 0";
  if (!(finite(read_noise_e) && read_noise_e >= 0.0)) return "read_noise_e must be a finite number >= 0";
  if (!(finite(defocus_sigma_px) && defocus_sigma_px >= 0.0 && defocus_sigma_px <= 20.0))
    return "defocus_sigma_px must be in [0, 20]";
  if (!(finite(motion_blur_sigma_px) && motion_blur_sigma_px >= 0.0 && motion_blur_sigma_px <= 20.0))
    return "motion_blur_sigma_px must be in [0, 20]";
  if (!finite(motion_blur_angle_rad)) return "motion_blur_angle_rad must be finite";
  const RobotAppearance& r = robot;
  if (!(finite(r.body_length_cm) && r.body_length_cm > 0.0)) return "robot.body_length_cm must be > 0";
  if (!(finite(r.body_width_cm) && r.body_width_cm > 0.0)) return "robot.body_width_cm must be > 0";
  if (!(finite(r.body_height_cm) && r.body_height_cm > 0.0)) return "robot.body_height_cm must be > 0";
  if (!(finite(r.mast_radius_cm) && r.mast_radius_cm > 0.0)) return "robot.mast_radius_cm must be > 0";
  if (!(finite(r.housing_radius_cm) && r.housing_radius_cm > 0.0)) return "robot.housing_radius_cm must be > 0";
  if (!(finite(r.housing_depth_cm) && r.housing_depth_cm >= 0.0)) return "robot.housing_depth_cm must be >= 0";
  if (!unit(r.body_albedo)) return "robot.body_albedo must be in [0, 1]";
  if (!unit(r.mast_albedo)) return "robot.mast_albedo must be in [0, 1]";
  if (!unit(r.housing_albedo)) return "robot.housing_albedo must be in [0, 1]";
  if (!unit(r.mirror_albedo)) return "robot.mirror_albedo must be in [0, 1]";
  if (threads < 0) return "threads must be >= 0 (0: one per core)";
  // Cross-field.
  if (2.0 * r.mast_radius_cm >= std::min(r.body_width_cm, r.body_length_cm))
    return "robot.mast_radius_cm must leave the mast narrower than the body";
  bool lit = ambient > 0.0 || (lights.empty() && default_light_intensity > 0.0);
  for (const PointLight& l : lights) lit |= l.intensity > 0.0;
  if (!lit) return "no light reaches the scene: ambient and every light intensity are 0";
  return {};
}

std::vector<PointLight> RoomLights(const Room& room, const RenderOptions& options) {
  if (!options.lights.empty()) return options.lights;
  if (room.lights.empty()) return DefaultLights(room, options);
  std::vector<PointLight> lights;
  for (const RoomLight& l : room.lights) lights.push_back(PointLight{l.position_cm, l.intensity});
  return lights;
}

std::vector<std::unique_ptr<Primitive>> RoomSolids(const Room& room) {
  std::vector<std::unique_ptr<Primitive>> solids;
  const auto box = [&](const Vector2d& center, double half_along, double half_across, double heading, double z0, double z1,
                       const Look& albedo) {
    if (!(z1 > z0 && half_along > 0 && half_across > 0)) return;
    solids.push_back(std::make_unique<OrientedBox>(center.cast<float>(),
                                                   Vector2f(static_cast<float>(half_along), static_cast<float>(half_across)),
                                                   static_cast<float>(heading), static_cast<float>(z0),
                                                   static_cast<float>(z1), albedo));
  };
  for (const Furniture& f : room.furniture) {
    const Look albedo = Look::Of(f.material, 200 + static_cast<std::uint32_t>(&f - room.furniture.data()));
    const Vector2d c(f.x_cm, f.y_cm);
    if (!f.legs) {
      box(c, 0.5 * f.width_cm, 0.5 * f.depth_cm, f.heading_rad, 0.0, f.height_cm, albedo);
      continue;
    }
    // The top and its four legs, in the piece's own frame.
    const auto w = static_cast<float>(0.5 * f.width_cm), d = static_cast<float>(0.5 * f.depth_cm);
    const auto s = static_cast<float>(f.legs->size_cm), clear = static_cast<float>(f.legs->clearance_cm);
    std::vector<std::pair<Vector3f, Vector3f>> parts{{Vector3f(-w, -d, clear), Vector3f(w, d, static_cast<float>(f.height_cm))}};
    for (const float a : {-1.0f, 1.0f})
      for (const float b : {-1.0f, 1.0f}) {
        const Vector2f leg(a * (w - 0.5f * s), b * (d - 0.5f * s));
        parts.emplace_back(Vector3f(leg.x() - 0.5f * s, leg.y() - 0.5f * s, 0.0f), Vector3f(leg.x() + 0.5f * s, leg.y() + 0.5f * s, clear));
      }
    solids.push_back(std::make_unique<OrientedBoxGroup>(c.cast<float>(), static_cast<float>(f.heading_rad), parts, albedo));
  }
  const Look frame_albedo = Look::Of(room.materials.frame, 5);
  for (const Opening& o : room.openings) {
    if (o.wall < 0 || o.wall >= room.wall_count()) continue;
    const Vector2d a = room.WallStart(o.wall), e = room.WallEnd(o.wall) - a;
    const Vector2d dir = e.normalized();
    const double heading = std::atan2(dir.y(), dir.x());
    if (o.frame && o.frame->depth_cm > 0) {
      // The jambs, the head (and a window's sill) in the wall's frame: x along it from corner k,
      // y into the room, `depth` proud.
      const double w = o.frame->width_cm, d = o.frame->depth_cm;
      const double bottom = o.type == Opening::Type::kDoor ? 0.0 : o.bottom_cm - w;
      std::vector<std::pair<Vector3f, Vector3f>> parts;
      const auto on_wall = [&](double s0, double s1, double z0, double z1) {
        parts.emplace_back(Vector3d(s0, 0.0, z0).cast<float>(), Vector3d(s1, d, z1).cast<float>());
      };
      on_wall(o.offset_cm - w, o.offset_cm, bottom, o.top_cm + w);                                // near jamb
      on_wall(o.offset_cm + o.width_cm, o.offset_cm + o.width_cm + w, bottom, o.top_cm + w);      // far jamb
      on_wall(o.offset_cm, o.offset_cm + o.width_cm, o.top_cm, o.top_cm + w);                     // head
      if (o.type == Opening::Type::kWindow) on_wall(o.offset_cm, o.offset_cm + o.width_cm, bottom, o.bottom_cm);  // sill
      solids.push_back(std::make_unique<OrientedBoxGroup>(a.cast<float>(), static_cast<float>(heading), parts, frame_albedo));
    }
    // An open door's leaf: the slab OpenLeafCorners gives (hinge, far edge, far face, hinge face).
    if (const std::vector<Vector2d> leaf = OpenLeafCorners(room, o); !leaf.empty()) {
      const Vector2d along = leaf[1] - leaf[0];
      box(0.5 * (leaf[0] + leaf[2]), 0.5 * along.norm(), 0.5 * kDoorLeafThicknessCm, std::atan2(along.y(), along.x()), 0.0,
          o.top_cm, Look::Of(room.materials.door, 6));
    }
  }
  return solids;
}

std::vector<PointLight> DefaultLights(const Room& room, const RenderOptions& options) {
  const Eigen::AlignedBox2d bounds = geometry::BoundingBox(room.corners);
  const Vector2d lo = bounds.min(), size = bounds.sizes();
  int nx = size.x() >= 250.0 ? 2 : 1, ny = size.y() >= 250.0 ? 2 : 1;
  if (nx * ny == 1) (size.x() >= size.y() ? nx : ny) = 2;
  const double z = room.ceiling_height_cm - 1.0;
  std::vector<PointLight> lights;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vector2d p = lo + Vector2d((i + 0.5) / nx * size.x(), (j + 0.5) / ny * size.y());
      if (geometry::EvenOddInside(p, room.corners) && geometry::DistanceToBoundary(p, room.corners) >= 20.0)
        lights.push_back(PointLight{Vector3d(p.x(), p.y(), z), options.default_light_intensity});
    }
  }
  if (lights.empty()) {
    Vector2d best = bounds.center();
    double best_clearance = -1.0;
    for (int j = 0; j < 16; ++j) {
      for (int i = 0; i < 16; ++i) {
        const Vector2d p = lo + Vector2d((i + 0.5) / 16 * size.x(), (j + 0.5) / 16 * size.y());
        if (!geometry::EvenOddInside(p, room.corners)) continue;
        const double c = geometry::DistanceToBoundary(p, room.corners);
        if (c > best_clearance) {
          best_clearance = c;
          best = p;
        }
      }
    }
    lights.push_back(PointLight{Vector3d(best.x(), best.y(), z), options.default_light_intensity});
  }
  return lights;
}

// ---- Renderer ------------------------------------------------------------------------------------

struct Renderer::Impl {
  Hardware hardware;
  RenderOptions options;
  int threads;
  std::array<Bundle, 2> bundles;
  std::vector<std::uint8_t> gamma_lut;  // indexed by sqrt(x) * (size - 1)
  const std::vector<float>& normal_lut = NormalTable();

  Impl(const Hardware& h, const RenderOptions& o) : hardware(h), options(o), threads(ThreadCount(o.threads)) {
    bundles[0] = BuildBundle(hardware, CameraId::kLower, options, threads);
    bundles[1] = BuildBundle(hardware, CameraId::kUpper, options, threads);
    gamma_lut.resize(kGammaLutSize);
    for (int i = 0; i < kGammaLutSize; ++i) {
      const double y = static_cast<double>(i) / (kGammaLutSize - 1);  // sqrt of the linear value
      gamma_lut[i] = static_cast<std::uint8_t>(std::lround(255.0 * std::pow(y * y, 1.0 / options.gamma)));
    }
  }

  // Traces both cameras into linear RGB images on the sensor (CV_32FC3): the scene's radiance
  // through the lens (vignetting, channel gains), blur, the exposure (metered per camera when
  // auto_exposure is on) and glare; then, when `sensor` is given, each row through the sensor into
  // 8-bit BGR. The exposure is applied as the sensor reads a row (blur commutes with it), so
  // `linear` holds the radiance unexposed unless `expose_linear`.
  void Run(const Room& room, const geometry::Pose2& room_from_vcs, std::span<const Primitive* const> objects,
           std::array<cv::Mat, 2>* linear, std::array<cv::Mat, 2>* sensor, std::uint64_t seed, bool expose_linear) const {
    const Scene scene = BuildScene(room, room_from_vcs, options, hardware.l_bias_cm, objects);
    std::array<std::vector<float>, 2> row_max;
    for (int c = 0; c < 2; ++c) {
      (*linear)[c].create(bundles[c].height, bundles[c].width, CV_32FC3);
      row_max[c].assign(bundles[c].height, 0.0f);
      if (sensor) (*sensor)[c] = cv::Mat::zeros(bundles[c].height, bundles[c].width, CV_8UC3);
    }
    // Work items: blocks of 4 rows of either camera.
    constexpr int kRowsPerItem = 4;
    const int items0 = (bundles[0].height + kRowsPerItem - 1) / kRowsPerItem;
    const int items1 = (bundles[1].height + kRowsPerItem - 1) / kRowsPerItem;
    ParallelFor(items0 + items1, threads, [&](int item) {
      const int c = item < items0 ? 0 : 1;
      const int first = (item < items0 ? item : item - items0) * kRowsPerItem;
      for (int y = first; y < std::min(first + kRowsPerItem, bundles[c].height); ++y) {
        float* row = (*linear)[c].ptr<float>(y);
        const Bundle& b = bundles[c];
        std::fill(row, row + 3 * b.row_x0[y], 0.0f);
        std::fill(row + 3 * b.row_x1[y], row + 3 * b.width, 0.0f);
        TraceRow(b, scene, y, row);
        row_max[c][y] = Lens(b, y, row);
      }
    });
    std::array<float, 2> exposure{};
    for (int c = 0; c < 2; ++c) {
      cv::Mat& image = (*linear)[c];
      if (options.defocus_sigma_px > 0.0)
        cv::GaussianBlur(image, image, cv::Size(), options.defocus_sigma_px, options.defocus_sigma_px);
      if (options.motion_blur_sigma_px > 0.0)
        cv::filter2D(image, image, -1, MotionKernel(options.motion_blur_sigma_px, options.motion_blur_angle_rad));
      exposure[c] = static_cast<float>(options.auto_exposure ? MeteredExposure(bundles[c], image) : options.exposure);
      // Glare only where something saturates (blur only spreads the maximum, never raises it).
      const float peak = *std::max_element(row_max[c].begin(), row_max[c].end());
      if (options.glare > 0.0 && exposure[c] * peak > 1.0f) Glare(exposure[c], &image);
      if (expose_linear) image *= exposure[c];
    }
    if (!sensor) return;
    ParallelFor(bundles[0].height + bundles[1].height, threads, [&](int item) {
      const int c = item < bundles[0].height ? 0 : 1;
      const int y = c == 0 ? item : item - bundles[0].height;
      SensorRow(bundles[c], c, y, seed, expose_linear ? 1.0f : exposure[c], (*linear)[c].ptr<float>(y),
                (*sensor)[c].ptr<std::uint8_t>(y));
    });
  }

  // The lens on one traced row: the vignetting's fall-off from the mirror's centre and the
  // channels' gains. Returns the row's largest value.
  static float Lens(const Bundle& b, int y, float* row) {
    const float dy = static_cast<float>(y) - b.center_y, inv_rim2 = 1.0f / (b.rim_px * b.rim_px);
    float peak = 0.0f;
    for (int x = b.row_x0[y]; x < b.row_x1[y]; ++x) {
      const float dx = static_cast<float>(x) - b.center_x;
      const float fall = std::max(0.0f, 1.0f - b.vignetting * (dx * dx + dy * dy) * inv_rim2);
      for (int k = 0; k < 3; ++k) {
        row[3 * x + k] *= fall * b.channel_gain[k];
        peak = std::max(peak, row[3 * x + k]);
      }
    }
    return peak;
  }

  // The exposure a camera's auto-exposure settles on: a few rounds of its metering loop, each
  // scaling the exposure by target / (the mean luminance over the mirror, clipped at full well as
  // the sensor records it), then rounded to 1/6 stop within [exposure_min, exposure_max]. Meters
  // every other pixel of every other row.
  double MeteredExposure(const Bundle& b, const cv::Mat& image) const {
    std::vector<float> luminance;
    luminance.reserve(static_cast<size_t>(b.width) * b.height / 4);
    for (int y = 0; y < b.height; y += 2) {
      const float* row = image.ptr<float>(y);
      const std::uint8_t* mask = b.mask.ptr<std::uint8_t>(y);
      for (int x = b.row_x0[y] + (y / 2) % 2; x < b.row_x1[y]; x += 2)
        if (mask[x]) luminance.push_back(0.2126f * row[3 * x] + 0.7152f * row[3 * x + 1] + 0.0722f * row[3 * x + 2]);
    }
    if (luminance.empty()) return options.exposure;
    double exposure = options.exposure;
    for (int round = 0; round < 6; ++round) {
      double sum = 0.0;
      for (const float l : luminance) sum += std::min(1.0, exposure * l);
      const double mean = sum / static_cast<double>(luminance.size());
      if (!(mean > 0.0)) break;
      exposure = std::clamp(exposure * options.metering_target / mean, options.exposure_min, options.exposure_max);
    }
    const double stops = std::round(6.0 * std::log2(exposure)) / 6.0;
    return std::clamp(std::exp2(stops), options.exposure_min, options.exposure_max);
  }

  // Glare: the light above full well at this exposure, blurred by glare_radius_px, glare times
  // added back (at a quarter of the resolution: a halo is smooth), in the unexposed image's units.
  void Glare(float exposure, cv::Mat* image) const {
    cv::Mat small;
    cv::resize(cv::max(*image * exposure - cv::Scalar::all(1.0), 0.0), small, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
    const double sigma = std::max(0.5, options.glare_radius_px / 4.0);
    cv::GaussianBlur(small, small, cv::Size(), sigma, sigma);
    cv::Mat halo;
    cv::resize(small, halo, image->size(), 0, 0, cv::INTER_LINEAR);
    cv::scaleAdd(halo, options.glare / exposure, *image, *image);
  }

  // The sensor on one row: shot and read noise in electrons per channel, clipping, gamma, 8 bits
  // BGR; black off the mirror. Its noise stream depends on (seed, camera, row) only.
  void SensorRow(const Bundle& b, int camera, int y, std::uint64_t seed, float exposure, const float* in,
                 std::uint8_t* row) const {
    if (b.row_x0[y] == b.row_x1[y]) return;
    const float full_well = static_cast<float>(options.full_well_e);
    const float read2 = static_cast<float>(options.read_noise_e * options.read_noise_e);
    const float lut_scale = static_cast<float>(kGammaLutSize - 1);
    SplitMix64 rng(StreamSeed(seed, 2, camera, y));
    const std::uint8_t* mask = b.mask.ptr<std::uint8_t>(y);
    std::uint64_t bits = 0;
    int left = 0;
    for (int x = b.row_x0[y]; x < b.row_x1[y]; ++x) {
      if (!mask[x]) continue;
      for (int k = 0; k < 3; ++k) {
        float v = std::max(exposure * in[3 * x + k], 0.0f);
        if (options.noise) {
          if (left == 0) {
            bits = rng.Next();
            left = 4;
          }
          const float g = normal_lut[bits & 0xFFFF];  // a standard normal, 16 bits at a time
          bits >>= 16;
          --left;
          const float electrons = std::min(v, 1.0f) * full_well;
          v = (electrons + std::sqrt(electrons + read2) * g) / full_well;
        }
        v = std::clamp(v, 0.0f, 1.0f);
        row[3 * x + 2 - k] = gamma_lut[static_cast<int>(std::sqrt(v) * lut_scale + 0.5f)];  // RGB -> BGR
      }
    }
  }
};

Renderer::Renderer(const Hardware& hardware, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(hardware, options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

RenderedPair Renderer::Render(const Room& room, const geometry::Pose2& room_from_vcs) const {
  return Render(room, room_from_vcs, impl_->options.seed);
}

RenderedPair Renderer::Render(const Room& room, const geometry::Pose2& room_from_vcs, std::uint64_t noise_seed,
                              std::span<const Primitive* const> objects) const {
  // The linear images are scratch: kept per thread, so that a survey's renders reuse their memory.
  thread_local std::array<cv::Mat, 2> linear;
  std::array<cv::Mat, 2> sensor;
  impl_->Run(room, room_from_vcs, objects, &linear, &sensor, noise_seed, false);
  return RenderedPair{sensor[0], sensor[1]};
}

std::array<cv::Mat, 2> Renderer::RenderLinear(const Room& room, const geometry::Pose2& room_from_vcs,
                                              std::span<const Primitive* const> objects) const {
  std::array<cv::Mat, 2> linear;
  impl_->Run(room, room_from_vcs, objects, &linear, nullptr, 0, true);
  return linear;
}

const cv::Mat& Renderer::MirrorMask(CameraId id) const { return impl_->bundles[id == CameraId::kLower ? 0 : 1].mask; }

const RenderOptions& Renderer::options() const { return impl_->options; }

}  // namespace omnihouse::sim
