#pragma once
// The time loop: velocity Verlet over particles, the pair and wall force passes, the
// neighbour list rebuilds and the divergence checks. Owns the state of one run; output and
// progress live in io/ and call in through the accessors.
#include <algorithm>
#include <cstdint>
#include <istream>
#include <limits>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "flail/geometry/mesh.hpp"
#include "flail/geometry/mesh_grid.hpp"
#include "flail/geometry/walls.hpp"
#include "flail/material/material.hpp"
#include "flail/neighbour/neighbour_list.hpp"
#include "flail/particles/particle_store.hpp"
#include "flail/sim/bond_pass.hpp"
#include "flail/sim/bonds.hpp"
#include "flail/sim/contact_pass.hpp"
#include "flail/sim/health.hpp"
#include "flail/sim/insertion_schedule.hpp"
#include "flail/sim/mesh_pass.hpp"
#include "flail/sim/near_lists.hpp"
#include "flail/sim/rebuild_bounds.hpp"
#include "flail/sim/rigid_bodies.hpp"
#include "flail/sim/scenario.hpp"
#include "flail/sim/thread_shares.hpp"
#include "flail/sim/worst_overlap.hpp"

namespace flail {

struct EnergyReport {
  double kinetic_translational = 0.0;  // J
  double kinetic_rotational = 0.0;  // J
  double gravitational = 0.0;  // J, -m g.x relative to the origin
  double elastic = 0.0;  // J, Hertz normal energy stored in contacts
  double bond_elastic = 0.0;  // J, stored in the intact bonds (bond::bond_elastic_energy)
  double total() const { return kinetic_translational + kinetic_rotational + gravitational + elastic + bond_elastic; }
};

// Rayleigh time step of one sphere (EDEM; physics.md §1.6):
//   T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766)
double rayleigh_time(double radius, const Material& material);

class Simulation {
 public:
  // Builds materials, walls and particles from the scenario; checks the time step.
  explicit Simulation(SimulationSpec scenario);

  // Lists and forces of the initial state; refuses (InputError) an initial state that
  // already overlaps beyond the divergence limit. step() calls it on first use.
  void initialise();
  void step();
  void run_steps(std::uint64_t n);

  double time() const { return time_; }
  std::uint64_t step_count() const { return steps_; }
  double time_step() const { return dt_; }
  // Rayleigh time step of the smallest sphere with its own density (the scale of
  // time.rayleigh_fraction), and the largest step the run accepts: the same with every rigid
  // member taken with the least mass its body opposes at it (member_least_mass()).
  double rayleigh_time_step() const { return rayleigh_; }
  double rayleigh_limit() const { return rayleigh_limit_; }
  const SimulationSpec& scenario() const { return scenario_; }
  const MaterialTable& materials() const { return materials_; }
  const ParticleStore& particles() const { return particles_; }
  ParticleStore& particles() { return particles_; }
  const std::vector<WallElement>& wall_elements() const { return elements_; }
  const std::vector<MeshWall>& meshes() const { return mesh_.walls; }
  const std::vector<RigidBody>& rigid_bodies() const { return rigid_.bodies; }
  std::vector<MeshLoad> mesh_loads() const { return mesh_.loads(time_); }
  // Runs step k of mesh `name`'s motion between start and stop instead (start >= now; the
  // step must not have begun). Throws InputError otherwise. The scenario is updated too, so
  // scenario() writes what ran.
  void reschedule_motion(const std::string& name, std::size_t k, double start, double stop);
  const NeighbourSearch& neighbours() const { return search_; }
  // The neighbour skin from the next step on (m, > 0): that step rebuilds the pair, wall and
  // mesh lists with it, and scenario() writes it. For benchmarks that time one state at
  // several skins; a run's results then differ in their bits from one at the scenario's skin.
  void change_skin(double skin);
  const StepStatistics& statistics() const { return health_.statistics(); }
  // Contact passes so far: full, pruned, and the near pairs the pruned ones tested (contact_pass.hpp).
  using PairPassCounts = flail::PairPassCounts;
  const PairPassCounts& pair_pass_counts() const { return contact_.counts; }
  // Mesh contacts of the last mesh pass, and the same count by a full grid query of every
  // particle against every mesh at the current positions and poses (for tests: the near
  // list must never miss one); near_list_builds counts MeshNearList builds.
  std::size_t mesh_contact_count() const { return mesh_.contact_count; }
  std::size_t mesh_contacts_by_full_query() const { return mesh_.contacts_by_full_query(particles_); }
  std::size_t mesh_near_list_builds() const { return mesh_.near.builds; }
  EnergyReport energy() const;

  // Velocities at the current time (the store holds half-step values between steps).
  Vec3 velocity(std::size_t i) const;
  Vec3 angular_velocity(std::size_t i) const;

  // Parallel bonds (docs/bonds.md §4): the intact ones, the break log, the types.
  const BondStore& bonds() const { return bonds_.store; }
  const std::vector<BondBreak>& bond_breaks() const { return bonds_.breaks; }
  const bond::BondTypeTable& bond_types() const { return bonds_.types; }
  bool bonds_formed() const { return !bonds_.pending; }
  std::vector<std::size_t> intact_bonds_per_type() const { return bonds_.intact_per_type(); }
  // Smallest critical time step over the bonds (bond_critical_time_step; infinity without
  // bonds), evaluated for the bonds the initial state would form, and refreshed when
  // they form. The run refuses a dt above it.
  double bond_time_step() const { return bonds_.limit.time_step; }
  // Contact radius of a particle (bond formation), by id.
  double contact_radius(ParticleId id) const { return bonds_.contact_radius_by_id[id]; }

  // Factories: the copies inserted so far (in insertion order) and each factory's progress.
  const std::vector<InsertedCopy>& inserted() const { return schedule_.inserted(); }
  const std::vector<FactoryStatus>& factory_status() const { return schedule_.status(); }
  // Particles created at t = 0 (ids 0 .. n - 1); inserted ones follow.
  std::size_t initial_particle_count() const { return initial_count_; }
  // Bonds configured: a bonds block or a factory template with bonds.
  bool uses_bonds() const { return bonds_.configured; }

  // Index of a particle by id (after sorting); -1 when absent.
  long index_of(ParticleId id) const;

  std::size_t memory_bytes() const;

  // Checkpoints: everything that evolves (particles in their current order, neighbour and
  // wall lists with contact history, time, integrator phase), so that a resumed run
  // continues bit for bit. read_state throws std::runtime_error on a file that does not
  // belong to this scenario or is damaged.
  void write_state(std::ostream& out) const;
  void read_state(std::istream& in);

 private:
  // The parts of rebuild_lists() after the neighbour rebuild (`order`: old index of each new one).
  void rebuild_wall_list(const std::vector<Index>& order);

  // Set-up (simulation.cpp), in the constructor's order.
  struct SizeLimits {
    double largest = 0.0;  // m, radius of the largest sphere, factories' included
    std::string smallest_what;  // the sphere that sets rayleigh_limit_
  };
  void set_up_walls();
  std::size_t set_up_factories();
  SizeLimits resolve_rayleigh_steps();
  void check_probes(std::size_t planned_ids) const;
  void set_up_bonds(const std::vector<std::size_t>& group_ends);
  void choose_time_step(const std::string& smallest_what);
  void set_up_search(double largest);

  // The checkpoint state both ways (simulation_state.cpp): one routine, Self const when
  // writing (io::StateWriter), not when reading (io::StateReader).
  template <class Archive, class Self>
  static void serialise(Archive& a, Self& self);

  // What one thread saw during a force pass; merged after the pass.
  struct ForceTally {
    std::size_t contacts = 0, wall_contacts = 0;
    WorstOverlap worst;
    void merge(const ForceTally& o) {
      contacts += o.contacts;
      wall_contacts += o.wall_contacts;
      worst.merge(o.worst);  // ties broken by ids, so the contact named does not depend on the thread count
    }
  };

  // The integrator sweep (integrator.cpp): largest squared |v - u| and first non-finite particle.
  struct Sweep {
    double fastest_sq = 0.0;
    std::size_t first_bad = 0;
  };
  Sweep sweep(double span);
  Sweep advance_bodies(double span);  // fastest_sq: the bodies' largest |v - u| bound (not squared); first_bad: a bad body
  double sweep_range(std::size_t begin, std::size_t end, double span, std::size_t& first_bad);
  bool advance_rebuild_bounds(double fastest_sq);
  // The bond pass (bond_pass.cpp) with this run's particles, indices and threads.
  void bond_step();
  void form_bonds();
  bool bond_forces(double span);  // true when a bond broke

  bool insert_due();
  void insert_copy(std::uint32_t factory, std::uint64_t copy, const Vec3& position, const Eigen::Quaterniond& orientation, bool restore);
  void rebuild_lists();
  void place_meshes(double t) { mesh_.place(t); }
  // The mesh pass (mesh_pass.cpp): the contacts of every particle with every mesh, their loads.
  void mesh_contacts();
  template <class Law>
  void mesh_contacts_with(const Law& law);
  void compute_forces();
  void balance_threads(bool pruned);  // pruned: the pass tests the near lists only
  // The threads' shares of the particles (slab_phases.hpp): those of the last force pass when
  // they still cover the store, else equal shares.
  std::vector<std::size_t> thread_split() const;
  using NearPair = flail::NearPair;  // near_lists.hpp
  enum class PairScan { full, full_and_keep_near, near };
  void pair_rows(Index begin, Index end, ForceTally& tally, std::vector<NearPair>& near, PairScan scan);
  // pair_rows() with the scenario's contact law (contact/laws.hpp) compiled in.
  template <class Law>
  void pair_rows_with(const Law& law, Index begin, Index end, ForceTally& tally, std::vector<NearPair>& near, PairScan scan);
  // The raw arrays and pair parameters of one contact pass (contact_pass.cpp: pair_pass()), a
  // contact it found (row i, partner j, list entry k), and one contact's loads to add.
  struct PairPass;
  struct FoundPair {
    Index i, j;
    std::uint32_t k;
  };
  struct PairLoads;
  PairPass pair_pass();
  // The contact law on found[0 .. lanes) (T = double: one contact; simd::Lanes: two, one per
  // SSE2 lane), their loads added.
  template <class T, class Law>
  void lane_contacts(const Law& law, const PairPass& pass, const FoundPair* c, ForceTally& tally);
  void add_pair_loads(const PairPass& pass, const FoundPair& c, const PairLoads& loads, ForceTally& tally);
  // The pruned pass: only the pairs the last full pass kept, in its order, each given to
  // tested(i, j, k, touching).
  template <class Tested>
  static void scan_near(const PairPass& pass, const std::vector<NearPair>& near, Tested& tested);
  template <class Law>
  void wall_contacts(const Law& law, std::size_t i, ForceTally& tally);
  // The masses a contact of particle i feels along n (RigidBodies, rigid_bodies.hpp).
  double contact_inverse_mass(std::size_t i, const Vec3& n) const { return rigid_.contact_inverse_mass(particles_, i, n); }
  double damping_inverse_mass(std::size_t i, const Vec3& n, double effective_youngs, double effective_radius, double overlap) {
    return rigid_.damping_inverse_mass(particles_, i, n, effective_youngs, effective_radius, overlap);
  }
  // A wall or mesh contact's loads on particle i: the contact force, its torque about the
  // centre (lever: centre to contact point) and the rolling friction of the scenario's model
  // (relative_spin: i's spin minus the wall's; rolling_history: type C's spring torque, null
  // for the standard model).
  [[gnu::always_inline]] void add_wall_loads(std::size_t i, const PairParameters& pp, const contact::ContactResult& res, const Vec3& normal,
                                             double lever, const Vec3& relative_spin, Vec3* rolling_history) {
    ParticleStore& p = particles_;
    p.force[i] += res.force;
    p.torque[i] -= lever * normal.cross(res.tangential);
    if (pp.rolling_friction <= 0.0) return;
    if (!contact_.settings.type_c) {
      p.rolling_resistance[i] += contact::standard_rolling_magnitude(pp.rolling_friction, res.normal_elastic, lever);
      return;
    }
    const double r = p.radius[i];
    const double rolling_inertia = p.inertia(i) + p.mass(i) * r * r;
    p.torque[i] += contact::type_c_rolling_torque(pp.rolling_friction, res.normal_stiffness, res.normal_elastic, r, rolling_inertia,
                                                  contact_.settings.rolling_damping_ratio, normal, relative_spin, dt_, *rolling_history);
  }
  Vec3 rolling_torque(std::size_t i, double span) const;
  // The health pass (health.hpp) on the run as it stands.
  void check_health() const { health_.check({time_, steps_, dt_, rayleigh_}, {particles_, index_by_id_, materials_}); }

  SimulationSpec scenario_;
  MaterialTable materials_;
  std::vector<WallElement> elements_;
  ParticleStore particles_;
  NeighbourSearch search_;
  MeshPass mesh_;  // mesh walls, near list, contacts (mesh_pass.hpp)
  RigidBodies rigid_;  // bodies, frames, member damping, shape cache (rigid_bodies.hpp)
  ContactPass contact_;  // law, rolling model, wall contacts, near lists, pass counts (contact_pass.hpp)
  ThreadShares shares_;  // work sharing between threads (thread_shares.hpp)
  std::vector<Index> index_by_id_;
  BondPass bonds_;  // bond types, intact bonds, break log, limits (bond_pass.hpp)
  InsertionSchedule schedule_;  // factories (insertion_schedule.hpp)
  ParticleId next_id_ = 0;
  std::size_t initial_count_ = 0;
  HealthCheck health_;  // step statistics, deepest overlap, divergence checks (health.hpp)
  double dt_ = 0.0;
  double rayleigh_ = 0.0;
  double rayleigh_limit_ = 0.0;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  bool forces_ready_ = false;
  bool rebuild_requested_ = false;  // change_skin(): rebuild at the next step
  bool half_step_ = false;
  RebuildBounds bounds_;  // the rebuild criterion (rebuild_bounds.hpp)
};

}  // namespace flail
