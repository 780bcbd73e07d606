// Tests of geometry/shapes.hpp: tessellations are closed, outward oriented, inscribed in their
// primitive (every vertex on the analytic surface) and converge to the analytic volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "igmp/geometry/shapes.hpp"

namespace {

using igmp::Shape;
using igmp::TriangleMesh;

// Every directed edge must occur once and its reverse once: the mesh is closed, and neighboring
// triangles agree on orientation.
void expect_closed_and_consistent(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_LT(t[k], mesh.vertices.size());
      ++directed[{t[k], t[(k + 1) % 3]}];
    }
    // No degenerate triangles.
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    EXPECT_GT(n.norm(), 1e-12);
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " repeated";
    const auto reverse = directed.find({edge.second, edge.first});
    EXPECT_TRUE(reverse != directed.end())
        << "edge " << edge.first << "-" << edge.second << " has no opposite (mesh not closed)";
  }
}

// Outward orientation: each face normal points away from the (convex) shape's centre.
void expect_outward(const TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3;
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    EXPECT_GT(n.dot(c), 0.0);
  }
}

TEST(Shapes, BoxTessellationIsExact) {
  const igmp::Box box{Eigen::Vector3d(0.1, 0.2, 0.3)};
  for (int n : {1, 2, 5}) {
    igmp::TessellationSettings s;
    s.box_subdivisions = n;
    const TriangleMesh mesh = igmp::tessellate(box, s);
    EXPECT_EQ(mesh.triangles.size(), static_cast<std::size_t>(12 * n * n));
    // Surface lattice points: all (n+1)^3 minus the interior (n-1)^3.
    EXPECT_EQ(mesh.vertices.size(),
              static_cast<std::size_t>((n + 1) * (n + 1) * (n + 1) - (n - 1) * (n - 1) * (n - 1)));
    expect_closed_and_consistent(mesh);
    expect_outward(mesh);
    EXPECT_NEAR(igmp::mesh_volume(mesh), 8 * 0.1 * 0.2 * 0.3, 1e-12);
    for (const auto& v : mesh.vertices) {
      const Eigen::Vector3d r = v.cwiseAbs().cwiseQuotient(box.half_extents);
      EXPECT_NEAR(r.maxCoeff(), 1.0, 1e-12);  // on the surface
    }
  }
}

TEST(Shapes, CylinderTessellation) {
  const igmp::Cylinder cyl{0.05, 0.1};
  const TriangleMesh mesh = igmp::tessellate(cyl);
  expect_closed_and_consistent(mesh);
  expect_outward(mesh);
  for (const auto& v : mesh.vertices) {
    const double radial = v.head<2>().norm();
    const bool on_side = std::abs(radial - 0.05) < 1e-12 && std::abs(v.z()) <= 0.1 + 1e-12;
    const bool on_cap = std::abs(std::abs(v.z()) - 0.1) < 1e-12 && radial <= 0.05 + 1e-12;
    EXPECT_TRUE(on_side || on_cap) << v.transpose();
  }
  // A regular 32-gon has area (n/2) sin(2 pi / n) r^2: the inscribed prism volume, by hand.
  const double n = 32, pi = std::acos(-1.0);
  const double prism = n / 2 * std::sin(2 * pi / n) * 0.05 * 0.05 * 0.2;
  EXPECT_NEAR(igmp::mesh_volume(mesh), prism, 1e-12);
  EXPECT_LT(igmp::mesh_volume(mesh), igmp::shape_volume(cyl));
  EXPECT_GT(igmp::mesh_volume(mesh), 0.99 * igmp::shape_volume(cyl));
}

TEST(Shapes, CapsuleAndSphereTessellation) {
  for (const igmp::ShapeGeometry& g :
       {igmp::ShapeGeometry{igmp::Capsule{0.06, 0.2}}, igmp::ShapeGeometry{igmp::Sphere{0.04}},
        igmp::ShapeGeometry{igmp::Capsule{0.03, 0.0}}}) {
    const TriangleMesh mesh = igmp::tessellate(g);
    expect_closed_and_consistent(mesh);
    expect_outward(mesh);
    double radius = 0, half = 0;
    if (const auto* c = std::get_if<igmp::Capsule>(&g)) {
      radius = c->radius;
      half = c->half_length;
    } else {
      radius = std::get<igmp::Sphere>(g).radius;
    }
    for (const auto& v : mesh.vertices) {
      // Distance from the inner segment equals the radius on a capsule's surface.
      const Eigen::Vector3d closest(0, 0, std::clamp(v.z(), -half, half));
      EXPECT_NEAR((v - closest).norm(), radius, 1e-12);
    }
    const double exact = igmp::shape_volume(g);
    EXPECT_LT(igmp::mesh_volume(mesh), exact);
    EXPECT_GT(igmp::mesh_volume(mesh), 0.97 * exact);
  }
}

TEST(Shapes, FinerTessellationConvergesToTheVolume) {
  const igmp::Capsule cap{0.05, 0.15};
  igmp::TessellationSettings coarse, fine;
  coarse.segments = 8;
  coarse.rings = 2;
  fine.segments = 64;
  fine.rings = 16;
  const double exact = igmp::shape_volume(cap);
  const double e_coarse = exact - igmp::mesh_volume(igmp::tessellate(cap, coarse));
  const double e_fine = exact - igmp::mesh_volume(igmp::tessellate(cap, fine));
  EXPECT_GT(e_coarse, 0);
  EXPECT_GT(e_fine, 0);
  EXPECT_LT(e_fine, e_coarse / 10);
}

TEST(Shapes, CapsuleBetweenPlacesTheSegment) {
  const Eigen::Vector3d a(0.1, -0.2, 0.3), b(0.4, 0.2, -0.1);
  const Shape s = igmp::capsule_between(a, b, 0.05);
  const auto& cap = std::get<igmp::Capsule>(s.geometry);
  EXPECT_NEAR(cap.half_length, 0.5 * (b - a).norm(), 1e-12);
  EXPECT_TRUE((s.frame_T_shape * Eigen::Vector3d(0, 0, cap.half_length)).isApprox(b, 1e-12));
  EXPECT_TRUE((s.frame_T_shape * Eigen::Vector3d(0, 0, -cap.half_length)).isApprox(a, 1e-12));
  const Shape degenerate = igmp::capsule_between(a, a, 0.05);
  EXPECT_EQ(std::get<igmp::Capsule>(degenerate.geometry).half_length, 0.0);
  EXPECT_NO_THROW(igmp::validate_shape(degenerate, "s"));
}

// padded() contains every point within the padding of the original: points on the original's
// surface pushed out by the padding along random directions stay inside the padded primitive
// (signed distances from the analytic formulas), and the sizes grow as documented.
TEST(Shapes, PaddedContainsTheOffsetBody) {
  const double pad = 0.01;
  const Shape box = igmp::padded(Shape::box({0.1, 0.2, 0.3}), pad);
  EXPECT_LT(
      (std::get<igmp::Box>(box.geometry).half_extents - Eigen::Vector3d(0.11, 0.21, 0.31)).norm(),
      1e-15);
  const Shape cylinder = igmp::padded(Shape::cylinder(0.033, 0.061), pad);
  EXPECT_DOUBLE_EQ(std::get<igmp::Cylinder>(cylinder.geometry).radius, 0.043);
  EXPECT_DOUBLE_EQ(std::get<igmp::Cylinder>(cylinder.geometry).half_length, 0.071);
  const Shape capsule = igmp::padded(Shape::capsule(0.02, 0.1), pad);
  EXPECT_DOUBLE_EQ(std::get<igmp::Capsule>(capsule.geometry).radius, 0.03);
  EXPECT_DOUBLE_EQ(std::get<igmp::Capsule>(capsule.geometry).half_length, 0.1);
  EXPECT_DOUBLE_EQ(std::get<igmp::Sphere>(igmp::padded(Shape::sphere(0.05), pad).geometry).radius,
                   0.06);
  EXPECT_EQ(igmp::padded(Shape::box({0.1, 0.1, 0.1}), 0.0).geometry.index(), 0u);
  // A cylinder point pushed out by < pad along any direction is inside the padded cylinder.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double angle = 3.14159 * u(rng), z = 0.061 * u(rng);
    const Eigen::Vector3d on_side(0.033 * std::cos(angle), 0.033 * std::sin(angle), z);
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d p = on_side + 0.999 * pad * dir;
    EXPECT_LE(std::hypot(p.x(), p.y()), 0.043);
    EXPECT_LE(std::abs(p.z()), 0.071);
  }
  // Bad paddings are refused with the argument named.
  EXPECT_THROW((void)igmp::padded(Shape::box({0.1, 0.1, 0.1}), -0.01), igmp::InvalidArgumentError);
  EXPECT_THROW((void)igmp::padded(Shape::box({0.1, 0.1, 0.1}), std::nan("")),
               igmp::InvalidArgumentError);
}

// A padded mesh moves every triangle out by the padding: the three corners of each new
// triangle lie at least `pad` outside the plane of the old one, and by about `pad` only (the
// corners of a flat face move straight out); a box tessellation's vertices move out along the
// axes of the faces they lie on. Triangles are kept; a mesh whose vertex normals cancel is
// refused.
TEST(Shapes, PaddedMeshMovesEveryTriangleOutByThePadding) {
  const double pad = 0.005;
  for (const Shape& primitive : {Shape::box({0.03, 0.05, 0.08}), Shape::cylinder(0.033, 0.061),
                                 Shape::sphere(0.04), Shape::capsule(0.02, 0.05)}) {
    const Shape mesh = igmp::tessellated(primitive);
    const Shape grown = igmp::padded(mesh, pad);
    const auto& in = std::get<igmp::TriangleMesh>(mesh.geometry);
    const auto& out = std::get<igmp::TriangleMesh>(grown.geometry);
    ASSERT_EQ(out.triangles, in.triangles);
    double least = 1.0, most = 0.0;
    for (const auto& t : in.triangles) {
      const Eigen::Vector3d n = (in.vertices[t[1]] - in.vertices[t[0]])
                                    .cross(in.vertices[t[2]] - in.vertices[t[0]])
                                    .normalized();
      for (const std::uint32_t v : t) {
        const double moved = n.dot(out.vertices[v] - in.vertices[t[0]]);
        least = std::min(least, moved);
        most = std::max(most, moved);
      }
    }
    EXPECT_GE(least, pad - 1e-12) << primitive.name;
    EXPECT_LT(most, 1.5 * pad) << primitive.name;
  }
  // A box: every vertex on a face moves out by pad along that face's axis (corners along all
  // three, edges along two), face-interior lattice coordinates stay.
  const Eigen::Vector3d half(0.03, 0.05, 0.08);
  const igmp::TriangleMesh box_mesh = igmp::tessellate(igmp::Box{half});
  const Shape box_grown = igmp::padded(Shape{box_mesh, Eigen::Isometry3d::Identity(), "box"}, pad);
  const auto& box = std::get<igmp::TriangleMesh>(box_grown.geometry);
  for (std::size_t v = 0; v < box.vertices.size(); ++v) {
    Eigen::Vector3d expected = box_mesh.vertices[v];
    for (int c = 0; c < 3; ++c)
      if (std::abs(std::abs(expected(c)) - half(c)) < 1e-15)
        expected(c) += expected(c) > 0.0 ? pad : -pad;
    EXPECT_LT((box.vertices[v] - expected).norm(), 1e-12) << v;
  }
  igmp::TriangleMesh fold;  // two copies of a triangle with opposite windings
  fold.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  fold.triangles = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_THROW((void)igmp::padded(Shape{fold, Eigen::Isometry3d::Identity(), "fold"}, pad),
               igmp::InvalidArgumentError);
  EXPECT_EQ(std::get<igmp::TriangleMesh>(
                igmp::padded(Shape{fold, Eigen::Isometry3d::Identity(), "fold"}, 0.0).geometry)
                .vertices,
            fold.vertices);  // zero padding leaves a mesh as it is
}

TEST(Shapes, ValidationNamesTheArgument) {
  EXPECT_THROW(igmp::validate_shape(Shape::sphere(-1.0), "ball"), igmp::InvalidArgumentError);
  EXPECT_THROW(igmp::validate_shape(Shape::box(Eigen::Vector3d(0.1, 0.0, 0.1)), "b"),
               igmp::InvalidArgumentError);
  EXPECT_THROW(igmp::validate_shape(Shape::cylinder(0.1, std::nan("")), "c"),
               igmp::InvalidArgumentError);
  EXPECT_THROW(igmp::validate_shape(Shape::capsule(0.1, -0.1), "c"), igmp::InvalidArgumentError);
  Eigen::Isometry3d skew = Eigen::Isometry3d::Identity();
  skew.linear()(0, 1) = 0.5;
  EXPECT_THROW(igmp::validate_shape(Shape::sphere(0.1, skew), "s"), igmp::InvalidArgumentError);
  TriangleMesh bad;
  bad.vertices = {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  bad.triangles = {{0, 1, 3}};
  try {
    igmp::validate_shape(Shape{bad, Eigen::Isometry3d::Identity(), "m"}, "mesh");
    FAIL() << "expected a throw";
  } catch (const igmp::InvalidArgumentError& e) {
    EXPECT_EQ(e.argument(), "mesh.triangles");
    EXPECT_NE(std::string(e.what()).find("3"), std::string::npos);
  }
  igmp::TessellationSettings s;
  s.segments = 2;
  EXPECT_THROW((void)igmp::tessellate(igmp::Cylinder{}, s), igmp::InvalidArgumentError);
  EXPECT_NO_THROW(igmp::validate_shape(Shape::box(Eigen::Vector3d(0.1, 0.2, 0.3)), "b"));
}

}  // namespace
