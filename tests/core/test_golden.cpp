// The core against the golden forces (tests/golden/golden_forces.txt, see golden.hpp): every case rerun
// from its configuration must end in the recorded state, forces, torques, contact outputs and history.
// The file was written by this same harness, so any difference is a change of the law or of its
// arithmetic: the tolerance is 1e-12 of each quantity's largest magnitude in the case (round-off of a
// reordered sum, nothing more).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "golden.hpp"

using namespace adpack::golden;
using adpack::core::Vec3;

namespace {

constexpr double tolerance = 1e-12;

std::vector<Case> golden_cases() { return read(ADPACK_GOLDEN_FILE); }

double largest(const std::vector<FinalAtom>& atoms, Vec3 FinalAtom::*member) {
  double m = 0.0;
  for (const FinalAtom& a : atoms) {
    const Vec3& v = a.*member;
    m = std::max({m, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  }
  return m;
}

void expect_near(const Vec3& got, const Vec3& want, double scale, const std::string& what) {
  EXPECT_NEAR(got.x, want.x, tolerance * scale) << what << " x";
  EXPECT_NEAR(got.y, want.y, tolerance * scale) << what << " y";
  EXPECT_NEAR(got.z, want.z, tolerance * scale) << what << " z";
}

}  // namespace

TEST(Golden, FileHoldsEveryConfigurationAndEffectSet) {
  const std::vector<Case> cases = golden_cases();
  EXPECT_EQ(cases.size(), 40u);
  int with_contacts = 0, with_necks = 0;
  for (const Case& c : cases) {
    with_contacts += !c.contacts.empty();
    for (const ContactRecord& r : c.contacts) with_necks += r.state == 2;
  }
  // the file must exercise the law: most cases end with live contacts, some of them necked
  EXPECT_GE(with_contacts, 20);
  EXPECT_GE(with_necks, 3);
}

TEST(Golden, CoreReproducesTheRecordedRuns) {
  for (const Case& recorded : golden_cases()) {
    Case rerun = recorded;
    run(rerun);
    SCOPED_TRACE(recorded.name);
    ASSERT_EQ(rerun.final_atoms.size(), recorded.final_atoms.size());
    const double x_scale = largest(recorded.final_atoms, &FinalAtom::x);
    const double v_scale = largest(recorded.final_atoms, &FinalAtom::v);
    const double w_scale = largest(recorded.final_atoms, &FinalAtom::omega);
    const double f_scale = largest(recorded.final_atoms, &FinalAtom::force);
    const double t_scale = largest(recorded.final_atoms, &FinalAtom::torque);
    for (std::size_t k = 0; k < recorded.final_atoms.size(); ++k) {
      const FinalAtom& want = recorded.final_atoms[k];
      const FinalAtom& got = rerun.final_atoms[k];
      const std::string atom = "atom " + std::to_string(want.id);
      expect_near(got.x, want.x, x_scale, atom + " position");
      expect_near(got.v, want.v, v_scale, atom + " velocity");
      expect_near(got.omega, want.omega, w_scale, atom + " angular velocity");
      expect_near(got.force, want.force, f_scale, atom + " force");
      expect_near(got.torque, want.torque, t_scale, atom + " torque");
    }
    ASSERT_EQ(rerun.contacts.size(), recorded.contacts.size());
    for (std::size_t k = 0; k < recorded.contacts.size(); ++k) {
      const ContactRecord& want = recorded.contacts[k];
      const ContactRecord& got = rerun.contacts[k];
      const std::string contact = "contact " + std::to_string(want.id_i) + " " + std::to_string(want.id_j);
      EXPECT_EQ(got.id_i, want.id_i);
      EXPECT_EQ(got.id_j, want.id_j);
      EXPECT_EQ(got.state, want.state) << contact;
      const double quantities[6][2] = {
          {got.normal_force, want.normal_force},     {got.tangential_force, want.tangential_force},
          {got.rolling_torque, want.rolling_torque}, {got.twisting_torque, want.twisting_torque},
          {got.contact_radius, want.contact_radius}, {got.overlap, want.overlap}};
      for (const auto& q : quantities) EXPECT_NEAR(q[0], q[1], tolerance * std::max(std::fabs(q[1]), 1e-30)) << contact;
      ASSERT_EQ(got.history.size(), want.history.size()) << contact;
      double h_scale = 0.0;
      for (double h : want.history) h_scale = std::max(h_scale, std::fabs(h));
      for (std::size_t m = 0; m < want.history.size(); ++m)
        EXPECT_NEAR(got.history[m], want.history[m], tolerance * h_scale) << contact << " history " << m;
    }
  }
}
