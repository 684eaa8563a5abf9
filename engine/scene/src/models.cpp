// Procedural low-poly models: boxes, cylinders and cones with flat or smooth normals, one material per colour.
#include "arsurf/scene/models.h"

#include <cmath>
#include <numbers>

namespace arsurf::scene {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

class Builder {
 public:
  explicit Builder(std::string name) { model_.name = std::move(name); }

  // A material per colour (linear RGB factors), reused by every part of that colour.
  int material(float r, float g, float b) {
    model_.materials.push_back({Eigen::Vector4f(r, g, b, 1.0f), -1, false});
    return static_cast<int>(model_.materials.size()) - 1;
  }

  // An axis-aligned box from lo to hi (flat faces).
  void box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, int mat) {
    core::MeshPart& p = part(mat);
    const Eigen::Vector3f c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                                  {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                                  {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
    const int faces[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
    const Eigen::Vector3f normals[6] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    for (int f = 0; f < 6; ++f) quad(p, c[faces[f][0]], c[faces[f][1]], c[faces[f][2]], c[faces[f][3]], normals[f]);
  }

  // A vertical cylinder (smooth sides, flat caps) of radius r from y0 to y1 about (cx, cz).
  void cylinder(float cx, float cz, float r, float y0, float y1, int segments, int mat) {
    core::MeshPart& p = part(mat);
    for (int k = 0; k < segments; ++k) {
      const float a0 = 2 * kPi * float(k) / float(segments), a1 = 2 * kPi * float(k + 1) / float(segments);
      const Eigen::Vector3f n0(std::sin(a0), 0, std::cos(a0)), n1(std::sin(a1), 0, std::cos(a1));
      const Eigen::Vector3f b0(cx + r * n0.x(), y0, cz + r * n0.z()), b1(cx + r * n1.x(), y0, cz + r * n1.z());
      const Eigen::Vector3f t0(b0.x(), y1, b0.z()), t1(b1.x(), y1, b1.z());
      const auto base = static_cast<std::uint32_t>(p.positions.size());
      p.positions.insert(p.positions.end(), {b0, b1, t1, t0});
      p.normals.insert(p.normals.end(), {n0, n1, n1, n0});
      p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      triangle(p, {cx, y1, cz}, t0, t1, {0, 1, 0});
      triangle(p, {cx, y0, cz}, b1, b0, {0, -1, 0});
    }
  }

  // A vertical cone of radius r from its base at y0 to its apex at y1 (flat-shaded facets).
  void cone(float cx, float cz, float r, float y0, float y1, int segments, int mat) {
    core::MeshPart& p = part(mat);
    const Eigen::Vector3f apex(cx, y1, cz);
    for (int k = 0; k < segments; ++k) {
      const float a0 = 2 * kPi * float(k) / float(segments), a1 = 2 * kPi * float(k + 1) / float(segments);
      const Eigen::Vector3f b0(cx + r * std::sin(a0), y0, cz + r * std::cos(a0));
      const Eigen::Vector3f b1(cx + r * std::sin(a1), y0, cz + r * std::cos(a1));
      triangle(p, b0, b1, apex, (b1 - b0).cross(apex - b0).normalized());
      triangle(p, {cx, y0, cz}, b1, b0, {0, -1, 0});
    }
  }

  core::Model take() { return std::move(model_); }

 private:
  core::MeshPart& part(int mat) {
    for (auto& p : model_.parts)
      if (p.material == mat) return p;
    model_.parts.emplace_back();
    model_.parts.back().material = mat;
    return model_.parts.back();
  }
  static void triangle(core::MeshPart& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                       const Eigen::Vector3f& n) {
    const auto base = static_cast<std::uint32_t>(p.positions.size());
    p.positions.insert(p.positions.end(), {a, b, c});
    p.normals.insert(p.normals.end(), {n, n, n});
    p.indices.insert(p.indices.end(), {base, base + 1, base + 2});
  }
  static void quad(core::MeshPart& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                   const Eigen::Vector3f& d, const Eigen::Vector3f& n) {
    triangle(p, a, b, c, n);
    triangle(p, a, c, d, n);
  }
  core::Model model_;
};

core::Model tower() {
  Builder b("tower");
  const int stone = b.material(0.62f, 0.60f, 0.56f), dark = b.material(0.30f, 0.28f, 0.26f),
            roof = b.material(0.72f, 0.12f, 0.08f), wood = b.material(0.36f, 0.22f, 0.10f);
  b.cylinder(0, 0, 0.08f, 0.0f, 0.24f, 24, stone);     // the shaft
  b.cylinder(0, 0, 0.085f, 0.0f, 0.02f, 24, dark);     // a plinth
  for (int k = 0; k < 8; ++k) {                        // battlements around the top
    const float a = 2 * kPi * float(k) / 8.0f;
    const float x = 0.072f * std::sin(a), z = 0.072f * std::cos(a);
    b.box({x - 0.016f, 0.24f, z - 0.016f}, {x + 0.016f, 0.275f, z + 0.016f}, stone);
  }
  b.cone(0, 0, 0.075f, 0.26f, 0.40f, 16, roof);       // the roof
  b.box({-0.022f, 0.0f, 0.070f}, {0.022f, 0.07f, 0.083f}, wood);  // a door facing +Z
  b.box({-0.012f, 0.14f, 0.074f}, {0.012f, 0.17f, 0.083f}, dark); // a window
  return b.take();
}

core::Model walker() {
  Builder b("walker");
  const int body = b.material(0.18f, 0.45f, 0.80f), joint = b.material(0.20f, 0.20f, 0.22f),
            eye = b.material(1.0f, 0.85f, 0.20f);
  b.box({-0.035f, 0.0f, -0.025f}, {-0.012f, 0.13f, 0.02f}, joint);   // legs
  b.box({0.012f, 0.0f, -0.025f}, {0.035f, 0.13f, 0.02f}, joint);
  b.box({-0.045f, 0.0f, -0.03f}, {-0.005f, 0.02f, 0.045f}, body);     // feet
  b.box({0.005f, 0.0f, -0.03f}, {0.045f, 0.02f, 0.045f}, body);
  b.box({-0.05f, 0.13f, -0.035f}, {0.05f, 0.23f, 0.035f}, body);     // torso
  b.box({-0.07f, 0.15f, -0.015f}, {-0.05f, 0.22f, 0.015f}, joint);   // arms
  b.box({0.05f, 0.15f, -0.015f}, {0.07f, 0.22f, 0.015f}, joint);
  b.box({-0.035f, 0.235f, -0.03f}, {0.035f, 0.29f, 0.03f}, body);    // head
  b.box({-0.024f, 0.255f, 0.03f}, {-0.008f, 0.27f, 0.034f}, eye);    // eyes, facing +Z
  b.box({0.008f, 0.255f, 0.03f}, {0.024f, 0.27f, 0.034f}, eye);
  b.cylinder(0, 0, 0.004f, 0.29f, 0.30f, 8, joint);                  // an antenna stub
  return b.take();
}

}  // namespace

std::vector<std::string> builtinModelNames() { return {"tower", "walker"}; }

core::Result<core::Model> builtinModel(std::string_view name) {
  if (name == "tower") return tower();
  if (name == "walker") return walker();
  return core::makeError("no built-in model '" + std::string(name) + "' (built-in models: tower, walker)");
}

}  // namespace arsurf::scene
