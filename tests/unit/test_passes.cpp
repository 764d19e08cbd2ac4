// The bond, mesh, contact and health passes as components (sim/bond_pass.hpp, sim/mesh_pass.hpp,
// sim/contact_pass.hpp, sim/health.hpp), without a Simulation: the bonds a pass forms from
// contact radii and a list, the time step it allows and refuses, its part of the checkpoint both
// ways, the mesh rows that follow a reordering, the contact pass's settings of the contact block,
// and the divergence checks with the contact and the stable step they name.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "flail/core/binary_stream.hpp"
#include "flail/core/error.hpp"
#include "flail/sim/bond_pass.hpp"
#include "flail/sim/contact_pass.hpp"
#include "flail/sim/health.hpp"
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

namespace {

// What a check throws, as its message ("" when it throws nothing).
template <class Error>
std::string message_of(const HealthCheck& h, const HealthCheck::Moment& now, const HealthCheck::View& v) {
  try {
    h.check(now, v);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(HealthComponent, NamesTheDeepestContactByIdsAndItsOwnStableStepAndTellsABadStartFromABlowUp) {
  // Three equal spheres whose ids (10, 11, 12) differ from their indices (2, 1, 0).
  ParticleStore p;
  for (int k = 0; k < 3; ++k)
    p.add_sphere(static_cast<ParticleId>(12 - k), 0, radius, density, Vec3(3.0 * radius * k, 0, 0), Vec3::Zero(), Vec3::Zero());
  std::vector<Index> index(13, std::numeric_limits<Index>::max());
  for (std::size_t i = 0; i < p.size(); ++i) index[p.id[i]] = static_cast<Index>(i);
  MaterialTable materials;
  materials.add(Material{"glume", density, 0.3, 1e7});
  materials.add(Material{"steel", 7850.0, 0.3, 7.9e10});
  materials.finalise();

  HealthCheck h;
  SimulationSpec spec;
  spec.source = "bench.yaml";
  spec.max_overlap_fraction = 0.3;
  spec.walls.push_back(WallSpec{});
  spec.walls.back().name = "floor";
  spec.walls.back().material = "steel";
  spec.walls.push_back(WallSpec{});
  spec.walls.back().name = "drum";
  spec.walls.back().material = "steel";
  h.settings = HealthCheck::settings_of(spec);
  const HealthCheck::View view{p, index, materials};
  const HealthCheck::Moment later{0.01, 4000, 2.5e-6, 1e-5};

  // The pair's 0.4 R is deeper than the mesh's 0.1 R: it is the one counted and named.
  WorstOverlap pair, mesh;
  pair.set_pair(0.4, 10, 11);
  mesh.set_wall(0.1, 12, 1);
  h.record_pass(5, 2, pair, mesh);
  EXPECT_EQ(h.statistics().contacts, 5u);
  EXPECT_EQ(h.statistics().wall_contacts, 2u);
  EXPECT_EQ(h.statistics().max_overlap_fraction, 0.4);
  const std::string blow_up = message_of<DivergenceError>(h, later, view);
  EXPECT_NE(blow_up.find("diverged at t = 0.01 s (step 4000): particles 10 and 11 overlap by 0.4 of the smaller radius"), std::string::npos)
      << blow_up;
  // The contact alone: Sn = 2 E* sqrt(R* dn), R* = R / 2, dn = 0.4 R, on the mass of one sphere,
  // stable for dt < 2 / w (sqrt(1 + z^2) - z), w = sqrt(Sn / m), z = damping factor / 2.
  const PairParameters& pp = materials.pair(0, 0);
  const double m = density * 4.0 / 3.0 * pi * radius * radius * radius;
  const double sn = 2.0 * pp.effective_youngs * std::sqrt(0.5 * radius * 0.4 * radius);
  const double z = 0.5 * pp.damping_factor;
  const double stable = 2.0 / std::sqrt(sn / m) * (std::sqrt(1.0 + z * z) - z);
  EXPECT_NE(blow_up.find(fmt::format("is stable only for a step below {:.3g} s", stable)), std::string::npos) << blow_up;
  EXPECT_NE(blow_up.find(fmt::format("Sn = {:.3g} N/m on {:.3g} kg", sn, m)), std::string::npos) << blow_up;
  // The same overlap at step 0 is a bad initial state, reported against the scenario file.
  const std::string start = message_of<InputError>(h, HealthCheck::Moment{0.0, 0, 2.5e-6, 1e-5}, view);
  EXPECT_EQ(start.rfind("bench.yaml: particles: at t = 0 particles 10 and 11 overlap by 0.4", 0), 0u) << start;

  // A deeper mesh contact is named by the wall's name, its hint with the wall's material.
  mesh.set_wall(0.5, 12, 1);
  h.record_pass(5, 2, pair, mesh);
  EXPECT_EQ(h.worst_contact(), "particle 12 and the wall 'drum'");
  const double sn_wall = 2.0 * materials.pair(0, 1).effective_youngs * std::sqrt(radius * 0.5 * radius);
  EXPECT_NE(message_of<DivergenceError>(h, later, view).find(fmt::format("Sn = {:.3g} N/m", sn_wall)), std::string::npos);

  // Below the limit nothing is thrown; a non-finite particle is named by its id.
  pair.set_pair(0.29, 10, 11);
  mesh = WorstOverlap{};
  h.record_pass(5, 2, pair, mesh);
  EXPECT_EQ(message_of<std::exception>(h, later, view), "");
  h.record_sweep(0);
  EXPECT_TRUE(h.non_finite());
  EXPECT_EQ(message_of<DivergenceError>(h, later, view), "diverged at t = 0.01 s (step 4000): particle 12 has a non-finite position or velocity");

  // Its checkpoint part: the step statistics.
  std::stringstream file;
  io::StateWriter w(file);
  HealthCheck::serialise(w, std::as_const(h));
  HealthCheck back;
  io::StateReader r(file);
  HealthCheck::serialise(r, back);
  EXPECT_EQ(back.statistics().contacts, 5u);
  EXPECT_EQ(back.statistics().max_overlap_fraction, 0.29);
}

TEST(ContactPassComponent, TakesItsSettingsFromTheContactBlockAndKeepsTheWallHistoryInItsCheckpointPart) {
  ContactSpec c;
  c.normal_model = contact::NormalModel::linear_spring;
  c.characteristic_velocity = 2.5;
  c.rolling_model = contact::RollingModel::type_c;
  c.rolling_damping_ratio = 0.4;
  ContactPass pass;
  pass.settings = ContactPass::settings_of(c, 0.25);
  EXPECT_EQ(pass.settings.law.model, contact::NormalModel::linear_spring);
  EXPECT_EQ(pass.settings.law.characteristic_velocity, 2.5);
  EXPECT_TRUE(pass.settings.type_c);
  EXPECT_EQ(pass.settings.rolling_damping_ratio, 0.4);
  EXPECT_FALSE(ContactPass::settings_of(ContactSpec{}, 0.25).type_c);  // the standard model
  // The near lists keep the pairs within the pruning share of the skin.
  pass.set_skin(2e-4);
  EXPECT_DOUBLE_EQ(pass.near.margin, 5e-5);

  // Particle 0 touches walls 1 and 3, particle 1 none, particle 2 wall 0.
  pass.walls.row_offset = {0, 2, 2, 3};
  pass.walls.element = {1, 3, 0};
  pass.walls.tangential_history = {Vec3(1, 2, 3), Vec3(-1, 0, 0), Vec3(0, 0, 5e-6)};
  pass.walls.rolling_history = {Vec3(0, 1, 0), Vec3::Zero(), Vec3(0, 0, -1)};
  pass.walls.index_rows();
  EXPECT_EQ(pass.walls.rows, (std::vector<Index>{0, 2}));
  pass.near.valid = true;

  std::stringstream file;
  io::StateWriter w(file);
  ContactPass::serialise(w, std::as_const(pass));
  ContactPass back;
  back.near.valid = true;
  io::StateReader r(file);
  ContactPass::serialise(r, back);
  EXPECT_EQ(back.walls.row_offset, pass.walls.row_offset);
  EXPECT_EQ(back.walls.element, pass.walls.element);
  EXPECT_EQ(back.walls.tangential_history, pass.walls.tangential_history);
  EXPECT_EQ(back.walls.rolling_history, pass.walls.rolling_history);
  EXPECT_EQ(back.walls.rows, (std::vector<Index>{0, 2}));  // indexed again on reading
  EXPECT_FALSE(back.near.valid);  // a resumed run starts with a full pass
}
