// Meshes as objects: orient_mesh against known windings (closed tessellations, the same meshes
// with windings reversed at random or all inward, open and two-part meshes, a Moebius strip) and
// bad input; the vertex pointshell against the sphere it approximates and against the mesh's
// own edge list.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/core/random.hpp"
#include "igmp/geometry/mesh_orientation.hpp"
#include "igmp/geometry/pointshell_generators.hpp"
#include "igmp/geometry/shapes.hpp"
#include "test_support/thrown_argument.hpp"

namespace {

using igmp::TriangleMesh;
using igmp::Vector3;

std::vector<TriangleMesh> closed_meshes() {
  igmp::TessellationSettings fine;
  fine.segments = 24;
  fine.rings = 6;
  return {igmp::tessellate(igmp::Box{Vector3(0.03, 0.05, 0.08)}, fine),
          igmp::tessellate(igmp::Cylinder{0.033, 0.061}, fine),
          igmp::tessellate(igmp::Sphere{0.04}, fine),
          igmp::tessellate(igmp::Capsule{0.02, 0.05}, fine)};
}

void reverse(std::array<std::uint32_t, 3>& t) { std::swap(t[1], t[2]); }

TEST(MeshOrientation, ClosedOutwardTessellationsAreKeptAsTheyAre) {
  for (const TriangleMesh& mesh : closed_meshes()) {
    igmp::MeshReport report;
    const TriangleMesh out = igmp::orient_mesh(mesh, {}, &report);
    EXPECT_TRUE(report.watertight());
    EXPECT_EQ(report.components, 1u);
    EXPECT_EQ(report.flipped, 0u);
    EXPECT_EQ(report.zero_area_triangles, 0u);
    EXPECT_EQ(out.triangles, mesh.triangles);
    EXPECT_EQ(out.vertices, mesh.vertices);
    EXPECT_NO_THROW((void)igmp::orient_mesh(mesh, {.repair = false}));
  }
}

TEST(MeshOrientation, ReversedWindingsAreRepaired) {
  igmp::Rng rng(11);
  for (const TriangleMesh& mesh : closed_meshes()) {
    for (const double share : {0.3, 1.0}) {  // a random third reversed, or every triangle inward
      TriangleMesh damaged = mesh;
      std::size_t reversed = 0;
      for (auto& t : damaged.triangles)
        if (share == 1.0 || igmp::uniform01(rng) < share) {
          reverse(t);
          ++reversed;
        }
      igmp::MeshReport report;
      const TriangleMesh out = igmp::orient_mesh(damaged, {}, &report);
      EXPECT_EQ(out.triangles, mesh.triangles) << "share " << share;
      EXPECT_EQ(report.flipped, reversed);
      EXPECT_TRUE(report.watertight());
      const std::string argument =
          igmp::test::thrown_argument([&] { (void)igmp::orient_mesh(damaged, {.repair = false}); });
      EXPECT_EQ(argument, "mesh");
    }
  }
}

TEST(MeshOrientation, OpenAndTwoPartMeshesAreReported) {
  const TriangleMesh sphere = closed_meshes()[2];
  TriangleMesh open = sphere;
  open.triangles.erase(open.triangles.begin() + 7);
  igmp::MeshReport report;
  const TriangleMesh out = igmp::orient_mesh(open, {}, &report);
  EXPECT_EQ(report.boundary_edges, 3u);
  EXPECT_FALSE(report.watertight());
  EXPECT_EQ(report.flipped, 0u);
  EXPECT_EQ(out.triangles, open.triangles);

  // A box and, beside it, the sphere wound inward: two components, the sphere turned outward.
  TriangleMesh two = closed_meshes()[0];
  const auto offset = static_cast<std::uint32_t>(two.vertices.size());
  for (const Vector3& v : sphere.vertices) two.vertices.push_back(v + Vector3(0.3, 0.0, 0.0));
  for (auto t : sphere.triangles) {
    for (auto& v : t) v += offset;
    reverse(t);
    two.triangles.push_back(t);
  }
  const TriangleMesh fixed = igmp::orient_mesh(two, {}, &report);
  EXPECT_EQ(report.components, 2u);
  EXPECT_EQ(report.flipped, sphere.triangles.size());
  for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
    auto expected = sphere.triangles[t];
    for (auto& v : expected) v += offset;
    EXPECT_EQ(fixed.triangles[closed_meshes()[0].triangles.size() + t], expected);
  }
}

// Two tetrahedra sharing one edge (four triangles on it): the edge is non-manifold and reported,
// each tetrahedron is oriented through its other edges, both outward.
TEST(MeshOrientation, NonManifoldEdgeIsReportedAndTheRestOriented) {
  TriangleMesh two;
  two.vertices = {Vector3(0, 0, 0), Vector3(1, 0, 0),  Vector3(0, 1, 0),
                  Vector3(0, 0, 1), Vector3(0, -1, 0), Vector3(0, 0, -1)};
  // Tetrahedron 0-1-2-3 and tetrahedron 0-1-4-5 (edge 0-1 shared), outward windings, then the
  // second one reversed.
  const std::vector<std::array<std::uint32_t, 3>> outward = {
      {0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 4, 1}, {0, 1, 5}, {0, 5, 4}, {1, 4, 5}};
  two.triangles = outward;
  for (std::size_t t = 4; t < 8; ++t) std::swap(two.triangles[t][1], two.triangles[t][2]);
  igmp::MeshReport report;
  const TriangleMesh out = igmp::orient_mesh(two, {}, &report);
  EXPECT_EQ(report.non_manifold_edges, 1u);
  EXPECT_EQ(report.components, 2u);
  EXPECT_FALSE(report.watertight());
  EXPECT_EQ(report.flipped, 4u);
  EXPECT_EQ(out.triangles, outward);
}

TEST(MeshOrientation, MoebiusStripCannotBeOriented) {
  TriangleMesh strip;
  const int n = 24;
  for (int i = 0; i < n; ++i) {
    const double u = 2.0 * std::numbers::pi * i / n;
    for (const double w : {-0.01, 0.01}) {
      const double r = 0.05 + w * std::cos(0.5 * u);
      strip.vertices.emplace_back(r * std::cos(u), r * std::sin(u), w * std::sin(0.5 * u));
    }
  }
  for (int i = 0; i < n; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i), b = a + 1;
    // The last quad joins the first with its sides swapped: the half twist.
    const bool last = i == n - 1;
    const auto c = last ? 1u : a + 2, d = last ? 0u : a + 3;
    strip.triangles.push_back({a, c, b});
    strip.triangles.push_back({b, c, d});
  }
  try {
    (void)igmp::orient_mesh(strip);
    FAIL() << "a Moebius strip was oriented";
  } catch (const igmp::InvalidArgumentError& e) {
    EXPECT_EQ(e.argument(), "mesh");
    EXPECT_NE(std::string(e.what()).find("cannot be made consistent"), std::string::npos);
  }
}

TEST(MeshOrientation, BadInputIsANamedError) {
  using igmp::test::thrown_argument;
  TriangleMesh mesh = closed_meshes()[0];
  TriangleMesh nan = mesh;
  nan.vertices[3].y() = NAN;
  EXPECT_EQ(thrown_argument([&] { (void)igmp::orient_mesh(nan); }), "mesh.vertices[3]");
  TriangleMesh inf = mesh;
  inf.vertices[5].x() = INFINITY;
  EXPECT_EQ(thrown_argument([&] { (void)igmp::orient_mesh(inf, {}, nullptr, "object"); }),
            "object.vertices[5]");
  TriangleMesh index = mesh;
  index.triangles[2][1] = static_cast<std::uint32_t>(mesh.vertices.size());
  EXPECT_EQ(thrown_argument([&] { (void)igmp::orient_mesh(index); }), "mesh.triangles[2]");
  EXPECT_EQ(thrown_argument([] { (void)igmp::orient_mesh(TriangleMesh{}); }), "mesh.vertices");
  TriangleMesh flat;
  flat.vertices = {Vector3::Zero(), Vector3::UnitX(), Vector3(2.0, 0.0, 0.0)};
  flat.triangles = {{0, 1, 2}, {0, 0, 1}};
  EXPECT_EQ(thrown_argument([&] { (void)igmp::orient_mesh(flat); }), "mesh");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::orient_mesh(mesh, {.min_area = -1.0}); }),
            "settings.min_area");
  // A zero-area triangle among good ones is left out and counted.
  TriangleMesh sliver = mesh;
  sliver.triangles.push_back({0, 0, 1});
  igmp::MeshReport report;
  const TriangleMesh out = igmp::orient_mesh(sliver, {}, &report);
  EXPECT_EQ(report.zero_area_triangles, 1u);
  EXPECT_EQ(out.triangles, mesh.triangles);
}

TEST(MeshVertexPointshell, SphereVerticesNormalsAndEdges) {
  igmp::TessellationSettings fine;
  fine.segments = 48;
  fine.rings = 12;
  const double radius = 0.04;
  const TriangleMesh mesh = igmp::tessellate(igmp::Sphere{radius}, fine);
  const igmp::Pointshell shell = igmp::make_mesh_vertex_pointshell(mesh);
  ASSERT_EQ(shell.size(), mesh.vertices.size());
  std::vector<std::set<std::uint32_t>> edges(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) {
      edges[t[c]].insert(t[(c + 1) % 3]);
      edges[t[(c + 1) % 3]].insert(t[c]);
    }
  for (std::uint32_t i = 0; i < shell.size(); ++i) {
    EXPECT_EQ(shell.point(i), mesh.vertices[i]);
    const Vector3 radial = mesh.vertices[i].normalized();
    EXPECT_LT(std::acos(std::clamp(shell.normal(i).dot(radial), -1.0, 1.0)),
              3.0 / 180.0 * std::numbers::pi)
        << "vertex " << i;
    const auto n = shell.neighbors(i);
    EXPECT_EQ(std::set<std::uint32_t>(n.begin(), n.end()), edges[i]) << "vertex " << i;
  }
  EXPECT_LT(shell.reference_point().norm(), 1e-3 * radius);
  EXPECT_NEAR(shell.torque_length(), radius, 1e-12);
  const igmp::Pointshell about_origin = igmp::make_mesh_vertex_pointshell(mesh, Vector3::Zero());
  EXPECT_EQ(about_origin.reference_point(), Vector3::Zero());
}

TEST(MeshVertexPointshell, BadInputIsANamedError) {
  using igmp::test::thrown_argument;
  EXPECT_EQ(thrown_argument([] { (void)igmp::make_mesh_vertex_pointshell(TriangleMesh{}); }),
            "mesh.vertices");
  TriangleMesh mesh = closed_meshes()[1];
  mesh.triangles[0][0] = 1u << 30;
  EXPECT_EQ(thrown_argument([&] { (void)igmp::make_mesh_vertex_pointshell(mesh); }),
            "mesh.triangles[0]");
  // Two copies of a triangle wound against each other: the normals cancel at every vertex.
  TriangleMesh fold;
  fold.vertices = {Vector3::Zero(), Vector3::UnitX(), Vector3::UnitY()};
  fold.triangles = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_EQ(thrown_argument([&] { (void)igmp::make_mesh_vertex_pointshell(fold); }), "mesh");
}

}  // namespace

namespace {

double surface_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                      .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                      .norm();
  return area;
}

}  // namespace

// The mesh object's shell: a mesh whose edges are all within 2 x spacing keeps its own vertices
// (kAuto and kVertices give the vertex shell, point for point); a coarse one is resampled to
// about area / spacing^2 points, or refused under kVertices; kResampled resamples a fine one.
TEST(MeshObjectPointshell, VerticesWhenFineEnoughResampledOtherwise) {
  TriangleMesh triangle;  // legs 3 and 4; a zero-area sliver with a longer edge does not count
  triangle.vertices = {{0, 0, 0}, {3, 0, 0}, {0, 4, 0}, {9, 0, 0}};
  triangle.triangles = {{0, 1, 2}, {0, 1, 3}};
  EXPECT_DOUBLE_EQ(igmp::longest_mesh_edge(triangle), 5.0);
  igmp::TessellationSettings fine;
  fine.segments = 48;
  fine.rings = 12;
  const TriangleMesh can = igmp::tessellate(igmp::Sphere{0.04}, fine);
  const double longest = igmp::longest_mesh_edge(can);
  EXPECT_GT(longest, 0.004);
  EXPECT_LT(longest, 0.008);
  igmp::PointshellSettings settings;
  settings.spacing = 0.6 * longest;  // fine enough: longest <= 2 spacing
  const igmp::Pointshell own = igmp::make_mesh_vertex_pointshell(can);
  for (const igmp::MeshShell mode : {igmp::MeshShell::kAuto, igmp::MeshShell::kVertices}) {
    settings.mesh_shell = mode;
    const igmp::Pointshell shell = igmp::make_mesh_object_pointshell(can, settings);
    ASSERT_EQ(shell.size(), own.size());
    EXPECT_EQ(shell.points(), own.points());
    EXPECT_EQ(shell.neighbor_indices(), own.neighbor_indices());
  }
  const double area = surface_area(can);
  settings.mesh_shell = igmp::MeshShell::kResampled;
  const double expected = area / (settings.spacing * settings.spacing);
  EXPECT_NEAR(static_cast<double>(igmp::make_mesh_object_pointshell(can, settings).size()),
              expected, 1.0);
  settings.spacing = 0.4 * longest;  // too coarse for the vertices
  settings.mesh_shell = igmp::MeshShell::kAuto;
  const igmp::Pointshell resampled = igmp::make_mesh_object_pointshell(can, settings);
  EXPECT_NEAR(static_cast<double>(resampled.size()), area / (settings.spacing * settings.spacing),
              1.0);
  settings.mesh_shell = igmp::MeshShell::kVertices;
  EXPECT_EQ(
      igmp::test::thrown_argument([&] { (void)igmp::make_mesh_object_pointshell(can, settings); }),
      "settings.mesh_shell");
  // Far more vertices than the spacing asks for: resampled under kAuto.
  settings.spacing = 4.0 * longest;
  settings.mesh_shell = igmp::MeshShell::kAuto;
  EXPECT_LT(igmp::make_mesh_object_pointshell(can, settings).size(), own.size() / 4);
}

// with_reference moves the point torques are taken about and sets lambda: by default the largest
// distance to a shell point from the new reference, recomputed by brute force here.
TEST(MeshObjectPointshell, ReferencePointAndTorqueLength) {
  const igmp::Pointshell shell =
      igmp::make_mesh_vertex_pointshell(igmp::tessellate(igmp::Box{Vector3(0.03, 0.05, 0.08)}));
  EXPECT_LT(shell.reference_point().norm(), 1e-12);  // the box's surface centroid
  const Vector3 base(0.0, 0.0, -0.08);
  const igmp::Pointshell moved = shell.with_reference(base);
  double farthest = 0.0;
  for (const Vector3& p : shell.points()) farthest = std::max(farthest, (p - base).norm());
  EXPECT_EQ(moved.reference_point(), base);
  EXPECT_DOUBLE_EQ(moved.torque_length(), farthest);
  EXPECT_DOUBLE_EQ(shell.with_reference(base, 0.25).torque_length(), 0.25);
  EXPECT_EQ(igmp::test::thrown_argument([&] { (void)shell.with_reference(base, 0.0); }),
            "torque_length");
  EXPECT_EQ(igmp::test::thrown_argument(
                [&] { (void)shell.with_reference(Vector3(0.0, std::nan(""), 0.0)); }),
            "reference_point");
}
