#pragma once
// The half-glume pile as a LAMMPS problem (run_pile_bench.sh): a simulation's state of rigid
// clumps on a floor inside a vertical cylinder written as a LAMMPS data file (every member
// sphere: position, diameter, velocity, spin, molecule = its body), a `fix rigid/small`
// infile (each body's mass, centre of mass, lab-frame inertia tensor, velocity and angular
// momentum, flail's, so that LAMMPS integrates the same bodies) and an input with the same
// contact law (lammps_granular.hpp), time step and skin. The mapping and what differs:
// bench/README.md "Study workloads".
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "flail/sim/simulation.hpp"
#include "lammps_granular.hpp"

namespace flail::bench {

struct PileLammps {
  const Simulation& sim;

  // The floor (a plane with normal +z) and the cylinder (a mesh primitive about z through
  // x = y = 0) of the accumulation rig; anything else is refused.
  const WallSpec& wall(const char* type) const {
    for (const WallSpec& w : sim.scenario().walls) {
      if (w.type == "plane" && std::string(type) == "plane") {
        if (w.normal.normalized().z() < 1.0 - 1e-12) throw std::invalid_argument("the pile's floor is not horizontal");
        return w;
      }
      if (w.type == "mesh" && w.mesh.primitive == type) {
        if (w.mesh.axis.normalized().z() < 1.0 - 1e-12 || w.mesh.base.head<2>().norm() > 0.0) {
          throw std::invalid_argument("the pile's cylinder is not about the z axis");
        }
        return w;
      }
    }
    throw std::invalid_argument(fmt::format("the scenario has no {} wall (is it the accumulation rig?)", type));
  }
  MaterialIndex particle_material() const {
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.body[i] < 0) throw std::invalid_argument("the pile has a free sphere; the LAMMPS problem takes rigid bodies only");
      if (p.material[i] != p.material[0]) throw std::invalid_argument("the pile's spheres are of more than one material");
    }
    return p.material[0];
  }
  double largest_radius() const {
    const auto& r = sim.particles().radius;
    return *std::max_element(r.begin(), r.end());
  }
  double skin() const { return sim.scenario().skin > 0.0 ? sim.scenario().skin : 0.2 * largest_radius(); }

  // Data file, atom_style hybrid sphere bond: id type x y z diameter density molecule, then
  // the velocities (id vx vy vz wx wy wz). Each member's density is its body's mass over
  // the members' summed volume (LAMMPS takes the bodies' masses from the infile anyway).
  std::string data() const {
    const auto& p = sim.particles();
    const auto& bodies = sim.rigid_bodies();
    particle_material();
    std::vector<double> volume(bodies.size(), 0.0);
    double z_top = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      volume[static_cast<std::size_t>(p.body[i])] += 4.0 / 3.0 * pi * std::pow(p.radius[i], 3);
      z_top = std::max(z_top, p.position[i].z() + p.radius[i]);
    }
    const double r_cyl = wall("cylinder").mesh.radius + 1e-3, z_floor = wall("plane").point.z();
    std::string atoms, velocities;
    for (ParticleId id = 0; id < p.size(); ++id) {
      const auto i = static_cast<std::size_t>(sim.index_of(id));
      const auto b = static_cast<std::size_t>(p.body[i]);
      const Vec3 &x = p.position[i], &v = p.velocity[i], &w = p.angular_velocity[i];
      atoms += fmt::format("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {}\n", id + 1, x[0], x[1], x[2], 2 * p.radius[i], bodies[b].mass / volume[b],
                           b + 1);
      velocities += fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", id + 1, v[0], v[1], v[2], w[0], w[1], w[2]);
    }
    return fmt::format(
        "flail bench half-glume pile ({} rigid bodies, {} spheres)\n\n{} atoms\n1 atom types\n0 bonds\n1 bond types\n\n"
        "{:.17g} {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n{:.17g} {:.17g} zlo zhi\n\nAtoms # hybrid\n\n{}\nVelocities\n\n{}",
        bodies.size(), p.size(), p.size(), -r_cyl, r_cyl, -r_cyl, r_cyl, z_floor - 1e-3, z_top + 0.05, atoms, velocities);
  }

  // fix rigid/small infile: mol mass xcm ycm zcm ixx iyy izz ixy ixz iyz vxcm vycm vzcm lx ly lz
  // ix iy iz (LAMMPS' FixRigidSmall::readfile).
  std::string bodies() const {
    const auto& bodies = sim.rigid_bodies();
    std::string out = fmt::format("# flail bench half-glume pile: the bodies' mass properties and motion\n{}\n", bodies.size());
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const RigidBody& body = bodies[b];
      const Eigen::Matrix3d r = body.state.orientation.toRotationMatrix();
      const Eigen::Matrix3d inertia = r * body.principal_moments.asDiagonal() * r.transpose();
      const Vec3 &x = body.state.position, &v = body.state.velocity, &l = body.state.angular_momentum;
      out += fmt::format(
          "{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} "
          "{:.17g} {:.17g} {:.17g} 0 0 0\n",
          b + 1, body.mass, x[0], x[1], x[2], inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1), inertia(0, 2), inertia(1, 2), v[0], v[1],
          v[2], l[0], l[1], l[2]);
    }
    return out;
  }

  // Input script; run with `-var steps N`. Times `run ${steps}` after a `run 1` that does the
  // set-up. Rolling: `sds` with flail's cap and a spring of the Mindlin stiffness at a
  // contact radius of R*/10 (a stand-in: see lammps_granular_model).
  std::string input() const {
    const MaterialIndex g = particle_material();
    const MaterialTable& m = sim.materials();
    const MaterialIndex steel = m.index_of(wall("plane").material);
    if (m.index_of(wall("cylinder").material) != steel) throw std::invalid_argument("the floor and the cylinder are of different materials");
    const PairParameters &pair = m.pair(g, g), &wall_pair = m.pair(g, steel);
    const double r = largest_radius(), r_pair = 0.5 * r;
    const std::string pair_model = lammps_granular_model(pair, r / r_pair, 8.0 * pair.effective_shear * 0.1 * r_pair);
    const std::string wall_model = lammps_granular_model(wall_pair, 1.0, 8.0 * wall_pair.effective_shear * 0.1 * r);
    const Vec3 gravity = sim.scenario().gravity;
    if (gravity.head<2>().norm() > 0.0 || gravity.z() > 0.0) throw std::invalid_argument("the pile's gravity is not along -z");
    double reach = 0.0;
    for (const RigidBody& b : sim.rigid_bodies()) reach = std::max(reach, b.reach);
    return fmt::format(R"(# Generated by flail_workload_bench --write-lammps-pile: the half-glume pile at step {step} of
# flail's run ({bodies} rigid bodies of {spheres} spheres). Contacts: lammps_granular.hpp
# (Hertz k_n = 4/3 E*, Mindlin k_t = 8 G*, tsuji damping matched to flail's, rolling sds).
units si
atom_style hybrid sphere bond
atom_modify map array
boundary f f f
comm_modify vel yes cutoff {comm:.17g}
read_data data.pile
neighbor {skin:.17g} bin
neigh_modify delay 0 exclude molecule/intra all
pair_style granular
pair_coeff 1 1 {pair}
timestep {dt:.17g}
# Gravity on the bodies' centres of mass (rigid/small's `gravity` keyword, fix gravity on no
# atom): per-atom gravity would turn bodies of overlapping spheres.
group nobody empty
fix grav nobody gravity {g:.17g} vector 0.0 0.0 -1.0
fix bodies all rigid/small molecule infile bodies.rigid gravity grav
fix floor all wall/gran granular {wall} zplane {floor:.17g} NULL
fix cylinder all wall/gran granular {wall} zcylinder {radius:.17g}
compute ket all ke/rigid bodies
compute ker all erotate/rigid bodies
variable zmean equal xcm(all,z)
variable zmin equal bound(all,zmin)
thermo_style custom step atoms c_ket c_ker v_zmean v_zmin
thermo_modify format float %.9g
thermo ${{steps}}
run 1
run ${{steps}}
)",
                       fmt::arg("step", sim.step_count()), fmt::arg("bodies", sim.rigid_bodies().size()), fmt::arg("spheres", sim.particles().size()),
                       fmt::arg("comm", 2.0 * reach + 2.0 * r + skin()), fmt::arg("skin", skin()), fmt::arg("pair", pair_model),
                       fmt::arg("dt", sim.time_step()), fmt::arg("g", -gravity.z()), fmt::arg("wall", wall_model),
                       fmt::arg("floor", wall("plane").point.z()), fmt::arg("radius", wall("cylinder").mesh.radius));
  }
};

}  // namespace flail::bench
