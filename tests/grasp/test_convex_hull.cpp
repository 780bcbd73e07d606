// ConvexHull<D> against Qhull (the oracle) and against brute-force convexity checks, at D = 2, 3,
// 4 and 6, plus degenerate inputs.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "grasp/test_convex_hull_qhull_oracle.hpp"
#include "igmp/core/error.hpp"
#include "igmp/core/random.hpp"
#include "igmp/grasp/convex_hull.hpp"
#include "test_support/thrown_argument.hpp"

namespace {

template <int D>
using Points = std::vector<Eigen::Matrix<double, D, 1>>;

template <int D>
Points<D> random_points(igmp::Rng& rng, int n, int kind) {
  Points<D> pts;
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix<double, D, 1> p;
    for (int c = 0; c < D; ++c)
      p(c) = kind == 0 ? igmp::uniform(rng, -1.0, 1.0) : igmp::standard_normal(rng);
    if (kind == 2) p.normalize();  // on the sphere: every point a vertex
    pts.push_back(p + Eigen::Matrix<double, D, 1>::Constant(0.1));
  }
  return pts;
}

// Every facet is supporting: its vertices lie on it and no input point is beyond it; normals are
// unit; the vertex-to-facet adjacency is consistent with the facets' vertex lists.
template <int D>
void expect_valid_hull(const igmp::ConvexHull<D>& hull, const Points<D>& pts) {
  ASSERT_TRUE(hull.ok());
  const double tol = 1e-9;
  std::size_t incidences = 0;
  for (std::size_t k = 0; k < hull.facets().size(); ++k) {
    const auto& f = hull.facets()[k];
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
    for (std::uint32_t v : f.vertices) {
      EXPECT_NEAR(f.normal.dot(pts[v]), f.offset, tol);
      const auto of = hull.facets_of_vertex(v);
      EXPECT_NE(std::find(of.begin(), of.end(), static_cast<std::uint32_t>(k)), of.end());
    }
    for (const auto& p : pts) ASSERT_LE(f.normal.dot(p), f.offset + tol);
  }
  for (std::uint32_t v : hull.vertices()) incidences += hull.facets_of_vertex(v).size();
  EXPECT_EQ(incidences, hull.facets().size() * D);
}

// Same hull as Qhull: same vertex set and, for points in general position, the same facets.
template <int D>
void expect_matches_qhull(const igmp::ConvexHull<D>& hull, const Points<D>& pts) {
  const auto q = igmp_test::run_qhull<D>(std::span<const Eigen::Matrix<double, D, 1>>(pts));
  ASSERT_TRUE(q.ok);
  std::vector<int> ours(hull.vertices().begin(), hull.vertices().end());
  EXPECT_EQ(ours, q.vertices);
  ASSERT_EQ(hull.facets().size(), q.facets.size());
  for (const auto& f : hull.facets()) {
    double best = 1e9;
    for (const auto& g : q.facets)
      best = std::min(best, (f.normal - g.normal).norm() + std::abs(f.offset - g.offset));
    EXPECT_LT(best, 1e-9);
  }
  EXPECT_NEAR(hull.min_offset(), q.min_offset(), 1e-9);
}

template <int D>
void run_random_against_qhull(std::uint64_t seed, int trials) {
  igmp::Rng rng(seed);
  igmp::ConvexHull<D> hull;  // reused on purpose: results must not depend on earlier calls
  for (int t = 0; t < trials; ++t) {
    const int n = D + 1 + static_cast<int>(igmp::uniform_index(rng, 60));
    const auto pts = random_points<D>(rng, n, t % 3);
    ASSERT_EQ(hull.compute(pts), igmp::HullStatus::kOk) << "trial " << t;
    expect_valid_hull<D>(hull, pts);
    expect_matches_qhull<D>(hull, pts);
  }
}

TEST(ConvexHull, D2RandomMatchesQhull) { run_random_against_qhull<2>(1, 150); }
TEST(ConvexHull, D3RandomMatchesQhull) { run_random_against_qhull<3>(2, 150); }
TEST(ConvexHull, D4RandomMatchesQhull) { run_random_against_qhull<4>(3, 100); }
TEST(ConvexHull, D6RandomMatchesQhull) { run_random_against_qhull<6>(4, 40); }

TEST(ConvexHull, SquareHandComputed) {
  // Unit square around the origin plus interior and boundary points that must not be vertices.
  const Points<2> pts = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, 0}, {0, 1}, {1, 0}, {0.5, 0.2}};
  igmp::ConvexHull<2> hull;
  ASSERT_EQ(hull.compute(pts), igmp::HullStatus::kOk);
  expect_valid_hull<2>(hull, pts);
  EXPECT_EQ(std::vector<std::uint32_t>(hull.vertices().begin(), hull.vertices().end()),
            (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(hull.facets().size(), 4u);
  for (const auto& f : hull.facets()) EXPECT_NEAR(f.offset, 1.0, 1e-15);
  EXPECT_NEAR(hull.min_offset(), 1.0, 1e-15);
}

// Heavily degenerate but full-dimensional: hypercube corners, duplicated, with points on the
// faces and inside. Every corner is a vertex (once, though duplicated), every facet lies on a cube
// face. (A point on a face may stay a vertex of that face's triangulation: harmless, the facets
// are the same hyperplanes; Qhull would merge it away.)
template <int D>
void run_cube() {
  Points<D> pts;
  for (int mask = 0; mask < (1 << D); ++mask) {
    Eigen::Matrix<double, D, 1> p;
    for (int c = 0; c < D; ++c) p(c) = (mask >> c) & 1 ? 1.0 : -1.0;
    pts.push_back(p);
    pts.push_back(p);  // exact duplicate
  }
  igmp::Rng rng(99);
  for (int i = 0; i < 30; ++i) {
    Eigen::Matrix<double, D, 1> p;
    for (int c = 0; c < D; ++c) p(c) = igmp::uniform(rng, -1.0, 1.0);
    pts.push_back(p);
    p(static_cast<int>(igmp::uniform_index(rng, D))) = 1.0;  // on a face
    pts.push_back(p);
  }
  igmp::ConvexHull<D> hull;
  ASSERT_EQ(hull.compute(pts), igmp::HullStatus::kOk);
  expect_valid_hull<D>(hull, pts);
  int corners = 0;
  for (std::uint32_t v : hull.vertices()) {
    EXPECT_DOUBLE_EQ(pts[v].cwiseAbs().maxCoeff(), 1.0);  // on the boundary
    if (pts[v].cwiseAbs().minCoeff() == 1.0) ++corners;
  }
  EXPECT_EQ(corners, 1 << D);  // so never both copies of a corner
  for (const auto& f : hull.facets()) {
    EXPECT_NEAR(f.normal.cwiseAbs().maxCoeff(), 1.0, 1e-12);
    EXPECT_NEAR(f.offset, 1.0, 1e-12);
  }
  EXPECT_NEAR(hull.min_offset(), 1.0, 1e-12);
}

TEST(ConvexHull, CubeWithDuplicatesAndFacePoints3D) { run_cube<3>(); }
TEST(ConvexHull, CubeWithDuplicatesAndFacePoints4D) { run_cube<4>(); }
TEST(ConvexHull, CubeWithDuplicatesAndFacePoints6D) { run_cube<6>(); }

TEST(ConvexHull, FewerThanDPlusOnePointsIsReported) {
  igmp::ConvexHull<3> hull;
  const Points<3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(hull.compute(pts), igmp::HullStatus::kTooFewPoints);
  EXPECT_FALSE(hull.ok());
  EXPECT_TRUE(hull.facets().empty());
  EXPECT_EQ(hull.compute(std::span<const Eigen::Vector3d>()), igmp::HullStatus::kTooFewPoints);
  EXPECT_EQ(hull.affine_dimension(), -1);
}

TEST(ConvexHull, CoplanarPointsAreLowerDimensional) {
  igmp::Rng rng(5);
  Points<3> pts;
  for (int i = 0; i < 50; ++i)
    pts.emplace_back(igmp::uniform(rng, -1, 1), igmp::uniform(rng, -1, 1), 0.3);
  igmp::ConvexHull<3> hull;
  EXPECT_EQ(hull.compute(pts), igmp::HullStatus::kLowerDimensional);
  EXPECT_EQ(hull.affine_dimension(), 2);
  EXPECT_TRUE(hull.facets().empty());
  EXPECT_TRUE(hull.vertices().empty());
  // Qhull agrees that there is no full-dimensional hull.
  EXPECT_FALSE(igmp_test::run_qhull<3>(std::span<const Eigen::Vector3d>(pts)).ok);
}

TEST(ConvexHull, TiltedHyperplaneIn6DIsLowerDimensional) {
  // Points on a random 4-flat in R^6 (rotated, offset): dimension 4 must be found.
  igmp::Rng rng(6);
  Eigen::Matrix<double, 6, 4> basis = Eigen::Matrix<double, 6, 4>::Random();
  Points<6> pts;
  for (int i = 0; i < 40; ++i) {
    Eigen::Vector4d u;
    for (int c = 0; c < 4; ++c) u(c) = igmp::standard_normal(rng);
    pts.push_back(basis * u + Eigen::Matrix<double, 6, 1>::Constant(0.5));
  }
  igmp::ConvexHull<6> hull;
  EXPECT_EQ(hull.compute(pts), igmp::HullStatus::kLowerDimensional);
  EXPECT_EQ(hull.affine_dimension(), 4);
}

TEST(ConvexHull, DuplicatePointsOnlyAreLowerDimensional) {
  const Points<4> pts(10, Eigen::Vector4d(1, 2, 3, 4));
  igmp::ConvexHull<4> hull;
  EXPECT_EQ(hull.compute(pts), igmp::HullStatus::kLowerDimensional);
  EXPECT_EQ(hull.affine_dimension(), 0);
  Points<4> line;
  for (int i = 0; i < 10; ++i) line.push_back(Eigen::Vector4d(1, 2, 3, 4) * (0.1 * i));
  EXPECT_EQ(hull.compute(line), igmp::HullStatus::kLowerDimensional);
  EXPECT_EQ(hull.affine_dimension(), 1);
}

TEST(ConvexHull, NonFinitePointThrowsNamingIt) {
  Points<3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.1, NAN, 0}};
  igmp::ConvexHull<3> hull;
  EXPECT_EQ(igmp::test::thrown_argument([&] { (void)hull.compute(pts); }), "points[4]");
}

TEST(ConvexHull, ReuseGivesSameResultAsFreshObject) {
  igmp::Rng rng(8);
  igmp::ConvexHull<4> reused;
  for (int t = 0; t < 20; ++t) {
    const auto pts = random_points<4>(rng, 8 + 5 * t, 1);
    igmp::ConvexHull<4> fresh;
    ASSERT_EQ(reused.compute(pts), igmp::HullStatus::kOk);
    ASSERT_EQ(fresh.compute(pts), igmp::HullStatus::kOk);
    ASSERT_EQ(reused.facets().size(), fresh.facets().size());
    for (std::size_t k = 0; k < fresh.facets().size(); ++k) {
      EXPECT_EQ(reused.facets()[k].vertices, fresh.facets()[k].vertices);
      EXPECT_EQ(reused.facets()[k].offset, fresh.facets()[k].offset);
    }
  }
}

TEST(ConvexHull, StatusNames) {
  EXPECT_EQ(igmp::to_string(igmp::HullStatus::kOk), "ok");
  EXPECT_EQ(igmp::to_string(igmp::HullStatus::kLowerDimensional), "lower_dimensional");
  igmp::ConvexHull<2> hull;
  EXPECT_EQ(hull.status(), igmp::HullStatus::kNotComputed);
}

}  // namespace
