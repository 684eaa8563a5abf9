// scoreTypes(): each ground-truth surface's majority machine region, and whether its shape and parameters agree.
#include "arsurf/eval/typing.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <unordered_map>

namespace arsurf::eval {
namespace {

// The angle between two lines (either sign), in degrees; 90 for a zero vector.
double lineAngleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float na = a.norm(), nb = b.norm();
  if (na == 0.0f || nb == 0.0f) return 90.0;
  const double c = std::min(1.0, std::abs(double(a.dot(b)) / (double(na) * double(nb))));
  return std::acos(c) * 180.0 / std::numbers::pi;
}

std::string number(const char* format, double v) {
  char text[48];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// Empty when `found` is `truth` within the tolerances, else what differs.
std::string difference(const TypedShape& truth, const TypedShape& found, const TypeTolerance& tol) {
  using core::Shape;
  if (found.shape != truth.shape) {
    std::string what = "a " + std::string(core::toString(found.shape));
    if (found.shape == Shape::Sphere || found.shape == Shape::Cylinder)
      what += number(" of radius %.2f m", found.radius);
    if (found.shape == Shape::Cone) what += number(" of half-angle %.0f deg", found.halfAngleDeg);
    return what;
  }
  if (truth.shape == Shape::Sphere || truth.shape == Shape::Cylinder) {
    if (std::abs(double(found.radius) / double(truth.radius) - 1.0) > tol.radius)
      return "radius " + number("%.3f", found.radius) + " m for " + number("%.3f", truth.radius);
  }
  if (truth.shape == Shape::Plane) {
    const double a = lineAngleDeg(found.normal, truth.normal);
    if (a > tol.normalDeg) return "normal " + number("%.1f", a) + " deg off";
  }
  if (truth.shape == Shape::Cylinder || truth.shape == Shape::Cone) {
    const double a = lineAngleDeg(found.axis, truth.axis);
    if (a > tol.axisDeg) return "axis " + number("%.1f", a) + " deg off";
  }
  if (truth.shape == Shape::Cone && std::abs(double(found.halfAngleDeg) / double(truth.halfAngleDeg) - 1.0) >
                                        tol.halfAngle)
    return "half-angle " + number("%.1f", found.halfAngleDeg) + " deg for " + number("%.1f", truth.halfAngleDeg);
  return {};
}

}  // namespace

TypeReport scoreTypes(std::span<const std::uint32_t> groundTruth, std::span<const std::uint32_t> machine,
                      std::span<const TypedShape> truth, std::span<const TypedShape> found,
                      const TypeTolerance& tolerance) {
  assert(groundTruth.size() == machine.size());
  TypeReport report;
  if (groundTruth.size() != machine.size()) return report;
  // Overlap counts per ground-truth label, over the machine labels (sparse: a surface meets few regions).
  std::unordered_map<std::uint32_t, std::size_t> truthIndex;
  for (std::size_t i = 0; i < truth.size(); ++i) truthIndex.emplace(truth[i].label, i);
  std::vector<std::unordered_map<std::uint32_t, std::uint32_t>> overlap(truth.size());
  std::vector<std::uint32_t> points(truth.size(), 0);
  for (std::size_t i = 0; i < groundTruth.size(); ++i) {
    if (groundTruth[i] == 0) continue;
    const auto t = truthIndex.find(groundTruth[i]);
    if (t == truthIndex.end()) continue;
    ++points[t->second];
    if (machine[i] != 0) ++overlap[t->second][machine[i]];
  }
  std::unordered_map<std::uint32_t, const TypedShape*> foundByLabel;
  for (const TypedShape& f : found) foundByLabel.emplace(f.label, &f);

  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (points[i] < tolerance.minPoints || truth[i].shape == core::Shape::FreeForm) continue;
    TypeVerdict v;
    v.truthLabel = truth[i].label;
    v.truthPoints = points[i];
    v.truthShape = truth[i].shape;
    std::uint32_t most = 0;
    for (const auto& [label, count] : overlap[i])
      if (count > most || (count == most && label < v.machineLabel)) most = count, v.machineLabel = label;
    if (v.machineLabel == 0) {
      v.why = "not found";
    } else {
      const auto f = foundByLabel.find(v.machineLabel);
      TypedShape freeForm;
      freeForm.shape = core::Shape::FreeForm;
      const TypedShape& shape = f == foundByLabel.end() ? freeForm : *f->second;
      v.foundShape = shape.shape;
      v.why = difference(truth[i], shape, tolerance);
    }
    v.right = v.why.empty();
    const bool plane = v.truthShape == core::Shape::Plane;
    (plane ? report.planes : report.curved) += 1;
    if (v.right) (plane ? report.planesRight : report.curvedRight) += 1;
    report.surfaces.push_back(std::move(v));
  }
  return report;
}

}  // namespace arsurf::eval
