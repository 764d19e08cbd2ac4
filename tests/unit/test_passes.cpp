// The bond and mesh passes as components (sim/bond_pass.hpp, sim/mesh_pass.hpp), without a
// Simulation: the bonds a pass forms from contact radii and a list, the time step it allows and
// refuses, its part of the checkpoint both ways, and the mesh rows that follow a reordering.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <utility>

#include "flail/core/binary_stream.hpp"
#include "flail/core/error.hpp"
#include "flail/sim/bond_pass.hpp"
#include "flail/sim/mesh_pass.hpp"

using namespace flail;

namespace {

constexpr double radius = 1e-3;  // m
constexpr double density = 1000.0;  // kg/m^3

bond::BondType bond_type(const std::string& name, double normal_stiffness) {
  bond::BondType t;
  t.name = name;
  t.normal_stiffness_per_area = normal_stiffness;
  t.shear_stiffness_per_area = 0.5 * normal_stiffness;
  t.critical_normal_stress = 1e6;
  t.critical_shear_stress = 1e6;
  t.bonded_disk_scale = 0.5;
  return t;
}

// Four spheres on the x axis: 0-1-2 touching in a row (centres 2R apart), 3 far away.
ParticleStore row_of_spheres() {
  ParticleStore p;
  for (int k = 0; k < 3; ++k) p.add_sphere(static_cast<ParticleId>(k), 0, radius, density, Vec3(2.0 * radius * k, 0, 0), Vec3::Zero(), Vec3::Zero());
  p.add_sphere(3, 0, radius, density, Vec3(1.0, 0, 0), Vec3::Zero(), Vec3::Zero());
  return p;
}

std::vector<Index> identity_index(std::size_t n) {
  std::vector<Index> index(n);
  for (std::size_t i = 0; i < n; ++i) index[i] = static_cast<Index>(i);
  return index;
}

}  // namespace

TEST(BondPassComponent, FormsTheOverlappingPairsAndTheListKeepsItsTypeWithTheStiffestBondAsTheLimit) {
  const ParticleStore p = row_of_spheres();
  const std::vector<Index> index = identity_index(p.size());
  BondPass pass;
  pass.types.add(bond_type("soft", 1e10));
  pass.types.add(bond_type("stiff", 1e12));
  pass.settings.type = "soft";
  const std::vector<BondListEntry> list = {BondListEntry{1, 2, "stiff"}};
  // Contact radii 1.1 R: 0-1 and 1-2 overlap (2.2 R > 2 R), 0-2 (4 R apart) and 3 do not.
  pass.contact_radius_by_id.assign(p.size(), 1.1 * radius);
  pass.pending = true;

  const auto found = pass.candidates(p, p.size(), list);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].a, 0u);
  EXPECT_EQ(found[0].b, 1u);
  EXPECT_EQ(found[0].type, 0u);  // soft: formed from the contact radii
  EXPECT_EQ(found[1].a, 1u);
  EXPECT_EQ(found[1].b, 2u);
  EXPECT_EQ(found[1].type, 1u);  // stiff: the listed pair keeps its type
  // Particles at or after initial_count are an inserted copy's: they bring their own bonds,
  // so no pair with one of them forms from the contact radii (the list still does).
  const auto before_copy = pass.candidates(p, 1, list);
  ASSERT_EQ(before_copy.size(), 1u);
  EXPECT_EQ(before_copy[0].a, 1u);
  EXPECT_EQ(before_copy[0].type, 1u);

  // The limit is the stiff bond's: the axial mode of two equal spheres is
  // dt = 2 / w, w^2 = Sn A (2 / m), A = pi (0.5 R)^2 (undamped).
  const BondPass::Limit limit = pass.limit_of(found, p, index);
  const double m = density * 4.0 / 3.0 * pi * radius * radius * radius;
  const double area = pi * 0.25 * radius * radius;
  const double axial = 2.0 / std::sqrt(1e12 * area * 2.0 / m);
  EXPECT_EQ(limit.type, 1u);
  EXPECT_EQ(limit.a, 1u);
  EXPECT_EQ(limit.b, 2u);
  EXPECT_LE(limit.time_step, axial * (1.0 + 1e-12));  // another mode may be smaller still
  EXPECT_GT(limit.time_step, 0.1 * axial);

  pass.form(p, index, p.size(), list);
  EXPECT_FALSE(pass.pending);
  ASSERT_EQ(pass.store.size(), 2u);
  EXPECT_DOUBLE_EQ(pass.store.state[0].reference_length, 2.0 * radius);  // stress-free
  EXPECT_EQ(pass.limit.time_step, limit.time_step);
  EXPECT_EQ(pass.intact_per_type(), (std::vector<std::size_t>{1, 1}));
  EXPECT_TRUE(pass.skips_bonded_contacts());
  EXPECT_TRUE(pass.store.joins(1, 2));
  EXPECT_FALSE(pass.store.joins(0, 2));
}

TEST(BondPassComponent, RefusesAStepAboveTheBondsLimitNamingTheFileTheTypeAndTheMode) {
  const ParticleStore p = row_of_spheres();
  BondPass pass;
  pass.types.add(bond_type("stiff", 1e12));
  const std::vector<BondListEntry> list = {BondListEntry{0, 1, "stiff"}};
  pass.contact_radius_by_id.assign(p.size(), radius);
  pass.form(p, identity_index(p.size()), p.size(), list);
  const double limit = pass.limit.time_step;
  ASSERT_TRUE(std::isfinite(limit));
  EXPECT_NO_THROW(pass.check_time_step(0.99 * limit, false, "bonded.yaml", ""));
  EXPECT_NO_THROW(pass.check_time_step(2.0 * limit, true, "bonded.yaml", ""));  // forced
  try {
    pass.check_time_step(2.0 * limit, false, "bonded.yaml", " formed at t = 0.1 s");
    FAIL() << "a step above the limit was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bonded.yaml: bonds:"), std::string::npos) << what;
    EXPECT_NE(what.find("of the bonds formed at t = 0.1 s"), std::string::npos) << what;
    EXPECT_NE(what.find("bond type 'stiff' between particles 0 and 1"), std::string::npos) << what;
    EXPECT_NE(what.find(pass.limit.mode), std::string::npos) << what;
  }
}

TEST(BondPassComponent, ItsCheckpointPartReadsBackWhatWasWritten) {
  const ParticleStore p = row_of_spheres();
  BondPass pass;
  pass.types.add(bond_type("soft", 1e10));
  const std::vector<BondListEntry> list = {BondListEntry{0, 1, "soft"}, BondListEntry{1, 2, "soft"}};
  pass.contact_radius_by_id.assign(p.size(), radius);
  pass.form(p, identity_index(p.size()), p.size(), list);
  pass.store.state[1].shear_force = Vec3(1.0, -2.0, 3.0);
  pass.breaks.push_back(BondBreak{0.25, 2, 3, 0, bond::BondFailure::shear, 1.5e6, 2.5e6});

  std::stringstream file;
  io::StateWriter w(file);
  BondPass::serialise(w, std::as_const(pass));
  BondPass back;
  io::StateReader r(file);
  BondPass::serialise(r, back);
  EXPECT_FALSE(back.pending);
  EXPECT_EQ(back.store.id_a, pass.store.id_a);
  EXPECT_EQ(back.store.id_b, pass.store.id_b);
  EXPECT_EQ(back.store.type, pass.store.type);
  ASSERT_EQ(back.store.state.size(), 2u);
  EXPECT_EQ(back.store.state[1].shear_force, Vec3(1.0, -2.0, 3.0));
  EXPECT_EQ(back.store.state[0].reference_length, pass.store.state[0].reference_length);
  ASSERT_EQ(back.store.constants.size(), 2u);  // derived again from the parameters
  ASSERT_EQ(back.breaks.size(), 1u);
  EXPECT_EQ(back.breaks[0].id_b, 3u);
  EXPECT_EQ(back.breaks[0].criterion, bond::BondFailure::shear);
  EXPECT_EQ(back.breaks[0].shear_stress, 2.5e6);
}

TEST(MeshPassComponent, NearAndContactRowsFollowTheirParticlesToANewOrder) {
  MeshPass pass;
  // Three particles; near rows: 0 -> {(0, 5)}, 1 -> {}, 2 -> {(0, 7), (1, 2)}.
  pass.near.row_offset = {0, 1, 1, 3};
  pass.near.mesh = {0, 0, 1};
  pass.near.triangle = {5, 7, 2};
  pass.near.position_at_build = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  // Contacts: particle 2 touches (1, 2) with a history.
  pass.contacts.row_offset = {0, 0, 0, 1};
  pass.contacts.mesh = {1};
  pass.contacts.triangle = {2};
  pass.contacts.tangential_history = {Vec3(0, 1e-6, 0)};
  pass.contacts.force = {Vec3(0, 0, 1)};
  pass.contacts.point = {Vec3(2, 0, -1)};

  // New order: old 2, old 0, old 1.
  pass.reorder({2, 0, 1}, 3);
  EXPECT_EQ(pass.near.row_offset, (std::vector<std::uint32_t>{0, 2, 3, 3}));
  EXPECT_EQ(pass.near.mesh, (std::vector<std::uint16_t>{0, 1, 0}));
  EXPECT_EQ(pass.near.triangle, (std::vector<std::uint32_t>{7, 2, 5}));
  EXPECT_EQ(pass.near.position_at_build[0], Vec3(2, 0, 0));
  EXPECT_EQ(pass.contacts.row_offset, (std::vector<std::uint32_t>{0, 1, 1, 1}));
  EXPECT_EQ(pass.contacts.tangential_history[0], Vec3(0, 1e-6, 0));
  EXPECT_EQ(pass.contacts.point[0], Vec3(2, 0, -1));

  // A store that grew since the build (4 particles): the near list is dropped, to be built
  // again before the next pass; the contact rows of another size are left as they are.
  pass.reorder({0, 1, 2, 3}, 4);
  EXPECT_TRUE(pass.near.row_offset.empty());
  EXPECT_EQ(pass.contacts.row_offset.size(), 4u);
}
