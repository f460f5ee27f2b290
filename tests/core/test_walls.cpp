// core/walls.hpp: curved and moving walls — the curvature rule, the search distance, the angular velocity
// from velocity samples, and the input of a moving wall: it is wall_input for a wall at rest, Galilean
// invariant, and frame-indifferent under a common rotation of sphere and wall.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact.hpp"
#include "core/walls.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {

using All = Effects<true, true, true, true, true>;
constexpr double r = worked_example_radius;

SphereState resting_sphere() {
  SphereState s;
  s.position = {0.0, 0.0, 0.0};
  s.velocity = {0.0, 0.0, 0.0};
  s.omega = {0.0, 0.0, 0.0};
  s.radius = r;
  s.mass = sphere_mass(r, worked_example_density);
  return s;
}

void expect_near(const Vec3& a, const Vec3& b, double tolerance, const char* what) {
  EXPECT_NEAR(a.x, b.x, tolerance) << what;
  EXPECT_NEAR(a.y, b.y, tolerance) << what;
  EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

PairParameters wall_material(double e = 0.5) { return same_material(worked_example_material(e), DampingRule::exact); }

}  // namespace

TEST(Walls, CurvatureRadius) {
  EXPECT_EQ(curved_wall_radius(r, 0.0), r);                                  // flat
  EXPECT_NEAR(curved_wall_radius(r, -10.0 * r), r * 10.0 / 9.0, 1e-15 * r);  // inside a cylinder of 5 r
  EXPECT_NEAR(curved_wall_radius(r, 3.0 * r), 0.75 * r, 1e-15 * r);          // outside a sphere of 3 r
  EXPECT_TRUE(std::isnan(curved_wall_radius(r, -r)));                        // a cavity no larger than the sphere
  EXPECT_TRUE(std::isnan(curved_wall_radius(r, -0.5 * r)));
  EXPECT_TRUE(wall_radius_supported(curved_wall_radius(r, -4.0 / 3.0 * r * (1.0 + 1e-12)), r));
  EXPECT_FALSE(wall_radius_supported(curved_wall_radius(r, -1.2 * r), r));
  EXPECT_FALSE(wall_radius_supported(std::nan(""), r));
}

TEST(Walls, SearchDistanceCoversTheBreakDistanceOfEverySupportedRadius) {
  const PairParameters p = wall_material();
  for (BreakRule rule : {BreakRule::neck, BreakRule::pulloff}) {
    const double reach = wall_search_distance(r, p, true, rule);
    for (double ratio : {0.5, 1.0, 2.0, max_wall_radius_ratio})
      EXPECT_GE(reach, r + max_separation(p.E_eff, p.w, ratio * r, rule));
    EXPECT_EQ(reach, r + max_separation(p.E_eff, p.w, max_wall_radius_ratio * r, rule));
  }
  EXPECT_EQ(wall_search_distance(r, p, false, BreakRule::neck), r);
}

TEST(Walls, AngularVelocityFromSamples) {
  const Vec3 omega{3.0, -7.0, 11.0}, v0{0.5, 0.25, -1.0};
  const double h = 1e-6;
  const Vec3 vx = v0 + cross(omega, Vec3{h, 0.0, 0.0});
  const Vec3 vy = v0 + cross(omega, Vec3{0.0, h, 0.0});
  const Vec3 found = angular_velocity_from_samples(v0, vx, vy, h);
  EXPECT_NEAR(found.x, omega.x, 1e-7);
  EXPECT_NEAR(found.y, omega.y, 1e-7);
  EXPECT_NEAR(found.z, omega.z, 1e-7);
}

TEST(Walls, WallKeyword) {
  WallSettings s;
  EXPECT_TRUE(s.curvature);
  EXPECT_EQ(parse_wall_keyword("curvature", "off", s).used, 2);
  EXPECT_FALSE(s.curvature);
  EXPECT_FALSE(parse_wall_keyword("curvature", "maybe", s).ok());
  EXPECT_FALSE(parse_wall_keyword("curvature", nullptr, s).ok());
  EXPECT_EQ(parse_wall_keyword("adhesion", "on", s).used, 0);
}

// A wall at rest, flat: the same contact as wall_input, step after step (radius_j does not enter).
TEST(Walls, RestingFlatWallIsWallInput) {
  const PairParameters p = wall_material();
  SphereState s = resting_sphere();
  s.velocity = {0.02, -0.01, -0.05};
  s.omega = {1e4, 3e4, -2e4};
  const Vec3 n{0.0, 0.0, -1.0};
  double h1[All::history_size] = {}, h2[All::history_size] = {};
  bool t1 = false, t2 = false;
  for (int step = 0; step < 200; ++step) {
    const double overlap = 1e-9 + 1e-11 * step;
    const ContactOutput a =
        compute_contact<All>(wall_input(s, n, overlap, Vec3{0, 0, 0}, t1, 1e-10), p, ContactRules{}, h1);
    const ContactOutput b = compute_contact<All>(
        moving_wall_input(s, n, overlap, Vec3{0, 0, 0}, Vec3{0, 0, 0}, r, t2, 1e-10), p, ContactRules{}, h2);
    t1 = a.touching, t2 = b.touching;
    ASSERT_EQ(a.force_i.x, b.force_i.x);
    ASSERT_EQ(a.force_i.z, b.force_i.z);
    ASSERT_EQ(a.torque_i.y, b.torque_i.y);
  }
  for (int k = 0; k < All::history_size; ++k) EXPECT_EQ(h1[k], h2[k]);
}

// Adding one velocity to the sphere and the wall changes nothing.
TEST(Walls, GalileanInvariance) {
  const PairParameters p = wall_material();
  SphereState s = resting_sphere();
  s.velocity = {0.02, -0.01, -0.05};
  s.omega = {1e4, 3e4, -2e4};
  SphereState boosted = s;
  const Vec3 boost{0.3, -0.7, 0.4};
  boosted.velocity = s.velocity + boost;
  const Vec3 n{0.0, 0.0, -1.0}, wall_omega{0.0, 0.0, 5e3};
  double h1[All::history_size] = {}, h2[All::history_size] = {};
  const ContactOutput a = compute_contact<All>(
      moving_wall_input(s, n, 2e-9, Vec3{0, 0, 0}, wall_omega, 1.1 * r, true, 1e-10), p, ContactRules{}, h1);
  const ContactOutput b = compute_contact<All>(
      moving_wall_input(boosted, n, 2e-9, boost, wall_omega, 1.1 * r, true, 1e-10), p, ContactRules{}, h2);
  expect_near(a.force_i, b.force_i, 1e-12 * norm(a.force_i), "force");
  expect_near(a.torque_i, b.torque_i, 1e-12 * norm(a.torque_i), "torque");
}

// A sphere stuck to a wall that rotates about an axis through p (the sphere spins with it, its centre
// moves with it): no sliding, rolling or twisting rate, so after many steps no spring has grown and only
// the normal force acts. With the wall's angular velocity left out (Omega_j = 0) the rolling and twisting
// springs would wind up, with the surface velocity left out the sliding spring.
TEST(Walls, RigidCoRotationLoadsNoSpring) {
  const PairParameters p = wall_material();
  const Vec3 omega{2e4, -1e4, 3e4};
  const Vec3 axis_point{3e-6, -2e-6, 1e-6};
  const Vec3 n = Vec3{0.3, -0.5, 0.8} / norm(Vec3{0.3, -0.5, 0.8});
  const double overlap = equilibrium_overlap_ratio * 2e-9;
  SphereState s = resting_sphere();
  s.position = {0.0, 0.0, 0.0};
  s.velocity = cross(omega, s.position - axis_point);
  s.omega = omega;
  const Vec3 surface_point = s.position + n * (r - overlap);
  const Vec3 surface_velocity = cross(omega, surface_point - axis_point);
  double h[All::history_size] = {};
  ContactOutput out{};
  for (int step = 0; step < 1000; ++step)
    out = compute_contact<All>(moving_wall_input(s, n, overlap, surface_velocity, omega, r, true, 1e-10), p,
                               ContactRules{}, h);
  ASSERT_TRUE(out.touching);
  const double scale = 1e-9 * 1.5 * pi * p.w * r;  // of F_C
  EXPECT_LT(out.tangential_force, scale);
  EXPECT_LT(out.rolling_torque, scale * r);
  EXPECT_LT(out.twisting_torque, scale * r);
  for (int k = 0; k < All::root_slot; ++k) EXPECT_LT(std::fabs(h[k]), 1e-9 * r) << "spring slot " << k;
  // the same sphere with the wall's rotation ignored in the rolling and twisting rates
  double h0[All::history_size] = {};
  for (int step = 0; step < 1000; ++step)
    out = compute_contact<All>(moving_wall_input(s, n, overlap, surface_velocity, Vec3{0, 0, 0}, r, true, 1e-10), p,
                               ContactRules{}, h0);
  EXPECT_GT(out.rolling_torque, 1e3 * scale * r);
}
