#pragma once
// Rigid multi-sphere bodies in the time loop. The member spheres stay in the particle store
// (so contacts, walls, meshes and bonds treat them like any sphere; a member's contact takes
// in m* the mass the body opposes at the contact point along the normal, 1/M + (r x n)^T
// I^-1 (r x n), Simulation::contact_inverse_mass()); each step the members' forces and
// torques are summed to the body, the body is integrated (leapfrog for the centre of mass,
// NO_SQUISH rotation of the orientation with the angular momentum, rigid/rigid_body.hpp),
// and the members are placed and given the body's velocity field. Members of one body never
// collide (NeighbourSearch does not list them).
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "flail/material/material.hpp"
#include "flail/particles/particle_store.hpp"
#include "flail/rigid/mass_properties.hpp"
#include "flail/rigid/rigid_body.hpp"
#include "flail/sim/scenario.hpp"

namespace flail {

struct RigidBody {
  std::vector<ParticleId> members;  // ids of the member spheres
  std::vector<Vec3> member_offsets;  // m, member centres in the body (principal) frame
  double reach = 0.0;  // m, largest distance of a member centre from the centre of mass
  double mass = 0.0;  // kg, of the union of the spheres
  Vec3 principal_moments = Vec3::Zero();  // kg m^2
  rigid::RigidBodyState state;  // centre of mass, velocity (half step), orientation, L
};

// Mass properties of the bodies a run has met, so that a congruent copy (the same radii in
// the same order, centres related by a proper rigid motion) costs a fit instead of an
// integration: a plant's 56 half glumes and 28 grains are copies of two or three shapes, and
// a factory inserts the plant again and again. A copy's properties are the cached shape's,
// moved by the rigid motion that maps the cached centres onto the copy's (Eigen::umeyama,
// accepted when no centre is off by more than 1e-9 of the body's size; a mirror image does not
// fit and is integrated as a new shape). The result depends on which shape was integrated
// first, so each Simulation keeps its own cache and fills it in the order its bodies are
// made; a run resumed from a checkpoint makes them in the same order and gets bitwise the same
// bodies.
//
// A shape new to a cache is integrated once per process: the integrations are kept, keyed by
// the exact bits of the centres and radii, and a later cache (the next run of a campaign, which
// cuts the same specimen from the same template) that meets exactly those spheres takes the
// kept result, which is bitwise what integrating them again gives (the integration is a
// deterministic function of its input). Only identical inputs are shared, never a fit, so no
// result depends on what another Simulation met first.
class RigidShapeCache {
 public:
  rigid::MassProperties mass_properties(std::span<const rigid::MemberSphere> spheres, double density);
  std::size_t shapes() const { return shapes_.size(); }  // shapes met (not fitted to an earlier one)
  std::size_t hits() const { return hits_; }  // copies fitted
  // Octree integrations this process has run (the kept ones are not run again).
  static std::size_t integrations();

 private:
  struct Shape {
    std::vector<rigid::MemberSphere> spheres;
    rigid::MassProperties unit;  // at density 1
  };
  std::vector<Shape> shapes_;
  std::size_t hits_ = 0;
};

// Bodies of the scenario's `body` labels (per group), their mass properties, and the members'
// inverse mass set to the body's (m* of their contacts). group_ends: from create_particles.
std::vector<RigidBody> make_rigid_bodies(const SimulationSpec& scenario, const std::vector<std::size_t>& group_ends, const MaterialTable& materials,
                                         ParticleStore& particles, RigidShapeCache& cache);

// The shape of a body (members, mass, principal moments, member offsets, centre of mass and
// orientation at the spheres' current positions); velocity and angular momentum left zero.
RigidBody rigid_body_shape(const std::vector<ParticleId>& members, const std::vector<rigid::MemberSphere>& spheres, double density,
                           RigidShapeCache& cache);

// One body of the member spheres at store indices `ids` (mass properties of their union at
// `density`), moving at `velocity` and `angular_velocity`; the members get the body's index,
// its inverse mass and the body's velocity field. Throws InputError for a degenerate body.
RigidBody make_rigid_body(const std::vector<std::size_t>& ids, ParticleStore& particles, double density, const Vec3& velocity,
                          const Vec3& angular_velocity, std::int32_t index, RigidShapeCache& cache);

// The least mass member k of the body opposes to a contact through its centre, over every
// direction n: 1 / (1/M + max_n (r x n)^T I^-1 (r x n)), r its offset from the centre of
// mass. A contact on that member moves at most as fast as one on a free sphere of this mass,
// so the member's Rayleigh time step is taken with it (Simulation's time step).
double member_least_mass(const RigidBody& body, std::size_t k);

// Normal stiffness tensor K = sum S n n^T (N/m) of a set of contacts (contact.member_damping:
// shared): K along a unit n is n^T K n.
struct StiffnessTensor {
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
  void add(double s, const Vec3& n) {
    xx += s * n.x() * n.x(), yy += s * n.y() * n.y(), zz += s * n.z() * n.z();
    xy += s * n.x() * n.y(), xz += s * n.x() * n.z(), yz += s * n.y() * n.z();
  }
  void add(const StiffnessTensor& o) { xx += o.xx, yy += o.yy, zz += o.zz, xy += o.xy, xz += o.xz, yz += o.yz; }
  double along(const Vec3& n) const {
    return xx * n.x() * n.x() + yy * n.y() * n.y() + zz * n.z() * n.z() + 2.0 * (xy * n.x() * n.y() + xz * n.x() * n.z() + yz * n.y() * n.z());
  }
};

// The members' stiffness tensors of one contact pass (per store index), with a flag per
// member that says whether its tensor holds anything: most members of a pile touch nothing in
// a pass, and the bodies' sums skip them without loading their 48 bytes (a skipped tensor is
// all +0.0, and adding +0.0 to a sum that started at +0.0 leaves it bitwise as it is, so the
// sums are those of the full loop).
struct MemberStiffness {
  std::vector<StiffnessTensor> tensor;
  std::vector<std::uint8_t> touched;
  std::size_t size() const { return tensor.size(); }
  void reset(std::size_t n) {
    tensor.assign(n, StiffnessTensor{});
    touched.assign(n, 0);
  }
  void add(std::size_t i, double s, const Vec3& n) {
    tensor[i].add(s, n);
    touched[i] = 1;
  }
  // Adds member i's tensor to *sum and clears it.
  void take(std::size_t i, StiffnessTensor& sum) {
    if (!touched[i]) return;
    sum.add(tensor[i]);
    tensor[i] = StiffnessTensor{};
    touched[i] = 0;
  }
};

// Sums the members' loads, kicks the body over `span` (dt, or dt/2 on the first step),
// rotates and drifts it over dt, and places the members with the body's velocity field;
// clears the members' forces. index_by_id maps ids to store indices. With member_stiffness
// (not null), the members' stiffness tensors of the last contact pass are summed into
// *stiffness (member order) and cleared. Returns a bound of |v - u| over the members after
// the step, |v_body - u| + |omega| reach (the sweep's spread for the rebuild criterion);
// NaN when the body's state is not finite.
double advance_rigid_body(RigidBody& body, ParticleStore& particles, const std::vector<Index>& index_by_id, double span, double dt,
                          const Vec3& gravity, const Vec3& u, MemberStiffness* member_stiffness = nullptr, StiffnessTensor* stiffness = nullptr);

// The rigid bodies as a component of the time step: the bodies, their frames as of the current
// positions (the mass a member's contact feels), contact.member_damping with the stiffness
// tensors it shares between a body's contacts, the shape cache, and its part of the
// checkpoint. Simulation's sweep advances the bodies (integrator.cpp) and its contact passes
// ask it for the masses (contact_inverse_mass, damping_inverse_mass).
class RigidBodies {
 public:
  // Per body: its centre of mass and lab-frame inverse inertia tensor.
  struct Frame {
    Vec3 centre = Vec3::Zero();
    Eigen::Matrix3d inverse_inertia = Eigen::Matrix3d::Zero();
  };
  bool empty() const { return bodies.empty(); }
  // The frames at the bodies' current states.
  void update_frames();
  // Whether a body's contacts share its stiffness (member_damping shared, bodies present).
  bool shares_stiffness() const { return damping == MemberDamping::shared && !bodies.empty(); }
  // Before a contact pass over n particles: the tensors it records sized to the store.
  void begin_pass(std::size_t n) {
    if (!shares_stiffness()) return;
    if (member_stiffness.size() != n) member_stiffness.reset(n);
    body_stiffness.resize(bodies.size());
  }
  // After it: the members' tensors of the pass wait to be summed into their bodies when the
  // bodies next advance (stiffness_pending).
  void end_pass() { stiffness_pending = shares_stiffness(); }

  // 1/m that particle i opposes to a contact along the unit normal n (through its centre):
  // 1/m for a free sphere; for a member of a rigid body, 1/M + (r x n)^T I^-1 (r x n) with r
  // from the body's centre of mass to the member's centre (the contact point lies on the
  // member's centre line, so r x n is the lever of the contact point too).
  double contact_inverse_mass(const ParticleStore& p, std::size_t i, const Vec3& n) const {
    const std::int32_t b = p.body[i];
    if (b < 0) return p.inv_mass[i];
    const Frame& f = frames[static_cast<std::size_t>(b)];
    const Vec3 lever = (p.position[i] - f.centre).cross(n);
    return p.inv_mass[i] + lever.dot(f.inverse_inertia * lever);
  }
  // The 1/m that damps a contact of particle i along n (contact.member_damping): for a member
  // of a rigid body, 1/M (body), contact_inverse_mass (contact_point), or (shared)
  // 1/(s M) + (r x n)^T I^-1 (r x n) with s = min(1, S / (n^T K n)) the contact's share of
  // the normal stiffness its body carried along n at the last pass: the contact moves its
  // share s M of the body's mass, and its own lever turns the body. One contact (s = 1) is
  // contact_point; k equal contacts carrying the body together (a flat landing) damp it as one
  // contact of k times the stiffness would. The contact's own S = 2 E* sqrt(R* overlap) is
  // recorded for the next pass. Writes only member i of member_stiffness: call it where
  // particle i's loads are written.
  double damping_inverse_mass(const ParticleStore& p, std::size_t i, const Vec3& n, double effective_youngs, double effective_radius,
                              double overlap) {
    const std::int32_t b = p.body[i];
    if (b < 0 || damping == MemberDamping::body) return p.inv_mass[i];
    if (damping == MemberDamping::contact_point) return contact_inverse_mass(p, i, n);
    const double stiffness = 2.0 * effective_youngs * std::sqrt(effective_radius * overlap);
    member_stiffness.add(i, stiffness, n);
    const double carried = body_stiffness[static_cast<std::size_t>(b)].along(n);
    const double translation = carried > stiffness ? p.inv_mass[i] * (carried / stiffness) : p.inv_mass[i];
    return translation + (contact_inverse_mass(p, i, n) - p.inv_mass[i]);
  }

  // Its part of the checkpoint, both ways: each body's state, then (member_damping shared)
  // the stiffness the next pass will use. index_by_id and n: the store's, to sum a pending
  // pass when writing and size the tensors when reading.
  template <class Archive, class Self>
  static void serialise(Archive& a, Self& s, const std::vector<Index>& index_by_id, std::size_t n);

  std::vector<RigidBody> bodies;
  std::vector<Frame> frames;
  MemberDamping damping = MemberDamping::contact_point;
  // member_damping shared: normal stiffness tensors per particle, of the contacts of the last
  // pass (summed into their body's and cleared when the bodies advance, so stiffness_pending
  // says whether they hold a pass not yet summed); per body, of its members' contacts at the
  // pass before the one being computed.
  MemberStiffness member_stiffness;
  std::vector<StiffnessTensor> body_stiffness;
  bool stiffness_pending = false;
  RigidShapeCache shape_cache;  // mass properties of the body shapes met so far
};

template <class Archive, class Self>
void RigidBodies::serialise(Archive& a, Self& s, const std::vector<Index>& index_by_id, std::size_t n) {
  auto count = static_cast<std::uint64_t>(s.bodies.size());
  a(count);
  if (Archive::reading && count != s.bodies.size()) throw std::runtime_error("checkpoint holds another number of rigid bodies");
  for (auto& b : s.bodies) {
    a(b.state.position);
    a(b.state.velocity);
    Eigen::Vector4d q = b.state.orientation.coeffs();
    a(q);
    if constexpr (Archive::reading) b.state.orientation.coeffs() = q;
    a(b.state.angular_momentum);
  }
  if (s.damping != MemberDamping::shared) return;
  if constexpr (Archive::reading) {
    a(s.body_stiffness);
    if (s.body_stiffness.size() != s.bodies.size()) throw std::runtime_error("checkpoint is damaged (body stiffness)");
    s.member_stiffness.reset(n);
    s.stiffness_pending = false;
  } else {
    // The stiffness the next pass will use: the bodies' sums of the last pass if the bodies
    // have not summed it yet (they do when they next advance; a resumed run reads it summed).
    std::vector<StiffnessTensor> next = s.body_stiffness;
    if (s.stiffness_pending) {
      next.assign(s.bodies.size(), StiffnessTensor{});
      for (std::size_t k = 0; k < s.bodies.size(); ++k)
        for (ParticleId id : s.bodies[k].members) next[k].add(s.member_stiffness.tensor[index_by_id[id]]);
    }
    a(next);
  }
}

}  // namespace flail
