#pragma once
// Point clouds of known shapes, as a depth camera above and to one side
// would sample them (a few millimetres apart), with optional noise.
#include <cmath>
#include <random>

#include "grab_tamp/perception/geometry.h"

namespace grab_tamp::perception::test {

constexpr double kPi = 3.14159265358979323846;

class ShapeSampler {
 public:
  ShapeSampler(double spacing, double noise, unsigned seed) : spacing_(spacing), noise_(0.0, noise), rng_(seed), noisy_(noise > 0) {}

  void add(double x, double y, double z) {
    const double n = noisy_ ? noise_(rng_) : 0.0;
    cloud_.push_back(pcl::PointXYZ(static_cast<float>(x + n), static_cast<float>(y + n), static_cast<float>(z + n)));
  }

  // An open cylindrical vessel standing at (x, y) on z = 0.
  void cup(double x, double y, double radius, double height, double depth, double wall, bool floor_visible) {
    for (double z = 0; z <= height; z += spacing_) ring(x, y, radius, z);              // outer wall
    for (double z = height - depth; z <= height; z += spacing_) ring(x, y, radius - wall, z);  // inner wall
    for (double r = radius - wall; r <= radius; r += spacing_ / 2) ring(x, y, r, height);  // rim
    if (floor_visible)
      for (double r = 0; r < radius - wall; r += spacing_) ring(x, y, r, height - depth);
  }

  // A table: a top of length x width at `height` and four square legs 5 cm wide.
  void table(double x, double y, double length, double width, double height) {
    constexpr double kLeg = 0.025;
    for (double u = -length / 2; u <= length / 2; u += spacing_)
      for (double v = -width / 2; v <= width / 2; v += spacing_) add(x + u, y + v, height);
    for (double z = 0; z < height; z += spacing_)
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0})
          for (double t = -kLeg; t <= kLeg; t += spacing_) {
            const double cx = x + sx * (length / 2 - kLeg), cy = y + sy * (width / 2 - kLeg);
            add(cx + t, cy - kLeg, z);
            add(cx + t, cy + kLeg, z);
            add(cx - kLeg, cy + t, z);
            add(cx + kLeg, cy + t, z);
          }
  }

  // A capsule (a spoon's handle) lying along x at `yaw`, its upper half.
  void capsule(double x, double y, double yaw, double length, double radius) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    for (double u = -length / 2 + radius; u <= length / 2 - radius; u += spacing_)
      for (double a = 0; a <= kPi; a += spacing_ / radius) {
        const double v = radius * std::cos(a), z = radius + radius * std::sin(a);
        add(x + c * u - s * v, y + s * u + c * v, z);
      }
    for (double end : {-1.0, 1.0})
      for (double a = 0; a <= kPi / 2; a += spacing_ / radius)
        for (double b = 0; b <= kPi; b += spacing_ / radius) {
          const double u = end * (length / 2 - radius + radius * std::cos(a));
          const double v = radius * std::sin(a) * std::cos(b), z = radius + radius * std::sin(a) * std::sin(b);
          add(x + c * u - s * v, y + s * u + c * v, z);
        }
  }

  // A part lying along `yaw` from (x, y): a thick end (`thick_length` of a
  // cylinder of `thick_radius`, resting on z = 0), then a thin one on the same
  // axis (`thin_length`, `thin_radius`): a driver's handle and shaft. Upper halves.
  // `thick_arc`: how much of the thick part's upper half was seen, from
  // its +v side (pi: all of it; pi / 2: the half towards +v, as from a camera there).
  void lyingPart(double x, double y, double yaw, double thick_length, double thick_radius, double thin_length,
                 double thin_radius, double thick_arc = kPi) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    for (double r = thin_radius; r <= thick_radius; r += spacing_)  // the face where the thin end leaves the thick one
      for (double a = 0; a <= thick_arc; a += spacing_ / r) add(x + c * thick_length - s * r * std::cos(a), y + s * thick_length + c * r * std::cos(a),
                                                            thick_radius + r * std::sin(a));
    for (double u = 0; u <= thick_length + thin_length; u += spacing_) {
      const double radius = u <= thick_length ? thick_radius : thin_radius, arc = u <= thick_length ? thick_arc : kPi;
      for (double a = 0; a <= arc; a += spacing_ / radius) {
        const double v = radius * std::cos(a), z = thick_radius + radius * std::sin(a);
        add(x + c * u - s * v, y + s * u + c * v, z);
      }
    }
  }

  const Cloud& cloud() const { return cloud_; }

 private:
  void ring(double x, double y, double radius, double z) {
    const int n = std::max(6, static_cast<int>(2 * kPi * radius / spacing_));
    for (int i = 0; i < n; ++i) add(x + radius * std::cos(2 * kPi * i / n), y + radius * std::sin(2 * kPi * i / n), z);
  }

  double spacing_;
  std::normal_distribution<double> noise_;
  std::mt19937 rng_;
  bool noisy_;
  Cloud cloud_;
};

}  // namespace grab_tamp::perception::test
