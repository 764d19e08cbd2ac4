#include "flail/calib/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/core/rng.hpp"
#include "flail/plant/parts.hpp"
#include "flail/rigid/mass_properties.hpp"

namespace flail::calib {

double Specimen::bounding_radius() const {
  double r = 0.0;
  for (const auto& s : spheres) r = std::max(r, s.offset.norm() + s.radius);
  return r;
}

double Specimen::lowest_point(const Eigen::Matrix3d& rotation) const {
  double z = 1e300;
  for (const auto& s : spheres) z = std::min(z, (rotation * s.offset).z() - s.radius);
  return z;
}

Vec3 Specimen::half_extent(const Eigen::Matrix3d& rotation) const {
  Vec3 e = Vec3::Zero();
  for (const auto& s : spheres) e = e.cwiseMax((rotation * s.offset).cwiseAbs() + Vec3::Constant(s.radius));
  return e;
}

namespace {

// Plant parts cut from a freshly built plant: the build (the glume shells' fill) is a pure
// function of the part's spec, so the parts made in this process are kept and handed out
// again (a campaign makes the same specimen for every run).
std::optional<Specimen> remembered_part(const SpecimenSpec& spec, const Specimen* add = nullptr) {
  static std::mutex mutex;
  static std::vector<std::pair<std::string, Specimen>> parts;
  const std::string key = fmt::format("{}|{}|{}", spec.kind, spec.fidelity, spec.spikelet);
  const std::lock_guard<std::mutex> lock(mutex);
  if (add) {
    parts.emplace_back(key, *add);
    return std::nullopt;
  }
  for (const auto& [k, part] : parts)
    if (k == key) return part;
  return std::nullopt;
}

}  // namespace

Specimen make_specimen(const SpecimenSpec& spec) {
  Specimen out;
  out.kind = spec.kind;
  if (spec.kind == "glume_with_grain" || spec.kind == "half_glume" || spec.kind == "grain") {
    if (auto known = remembered_part(spec)) return *known;
    plant::PlantParameters p;
    p.fidelity = plant::fidelity_from_name(spec.fidelity);
    if (spec.spikelet < 0 || spec.spikelet >= p.grain_count)
      throw InputError(fmt::format("specimen: spikelet {} is not in 0..{}", spec.spikelet, p.grain_count - 1));
    const plant::PlantTemplate t = plant::build_plant(p);
    const plant::PlantPart part = plant::cut_part(t, plant::part_kind_from_name(spec.kind), spec.spikelet, 0);
    // One contact material for the rigid part (a body lies in one particle group, a group
    // has one material): the glume's for parts with a glume (the grain is wrapped inside),
    // with the density that keeps the part's mass (plant convention: density x sphere
    // volumes) on the union volume the rigid body integrates.
    const std::string contact = part.kind == plant::PartKind::grain ? "grain" : "glume";
    double mass = 0.0;
    std::vector<rigid::MemberSphere> members;
    for (const auto& s : part.spheres) {
      const auto m = std::find_if(part.materials.begin(), part.materials.end(), [&](const Material& x) { return x.name == s.material; });
      mass += m->density * 4.0 / 3.0 * pi * s.radius * s.radius * s.radius;
      members.push_back({s.position, s.radius});
      out.spheres.push_back({s.position, s.radius, contact});
    }
    const double union_volume = rigid::multi_sphere_mass_properties(members, 1.0, 16).mass;  // coarse octree: 1e-3
    for (auto m : part.materials) {
      if (m.name != contact) continue;
      m.density = mass / union_volume;
      out.materials.push_back(m);
    }
    // The template's interactions among the contact material and steel (the plant's
    // defaults: glume-steel and glume-glume from the study's §3); the campaign's win.
    for (const auto& i : t.interactions) {
      auto known = [&](const std::string& m) { return m == contact || m == "steel"; };
      if (known(i.material_a) && known(i.material_b)) out.interactions.push_back(i);
    }
    out.mass = mass;
    remembered_part(spec, &out);
    return out;
  }
  if (!(spec.radius > 0.0)) throw InputError("specimen: radius must be > 0");
  const double r = spec.radius;
  if (spec.kind == "sphere") {
    out.spheres.push_back({Vec3::Zero(), r, spec.material});
  } else if (spec.kind == "block") {
    if (spec.count_x < 1 || spec.count_y < 1) throw InputError("specimen: block counts must be >= 1");
    for (int i = 0; i < spec.count_x; ++i)
      for (int j = 0; j < spec.count_y; ++j)
        out.spheres.push_back({Vec3((2 * i - (spec.count_x - 1)) * r, (2 * j - (spec.count_y - 1)) * r, 0.0), r, spec.material});
  } else if (spec.kind == "cylinder") {
    if (spec.spheres < 1) throw InputError("specimen: a cylinder needs >= 1 sphere");
    for (int i = 0; i < spec.spheres; ++i) out.spheres.push_back({Vec3((2 * i - (spec.spheres - 1)) * r, 0, 0), r, spec.material});
  } else {
    throw InputError(fmt::format("specimen: unknown kind '{}'; expected glume_with_grain, half_glume, grain, sphere, block or cylinder", spec.kind));
  }
  return out;
}

void add_specimens(const Specimen& specimen, const std::vector<Eigen::Isometry3d>& poses, Scenario& scenario, const std::string& group) {
  for (const auto& m : specimen.materials) {
    const auto known = std::find_if(scenario.materials.begin(), scenario.materials.end(), [&](const Material& x) { return x.name == m.name; });
    if (known == scenario.materials.end())
      scenario.materials.push_back(m);
    else if (known->density == 0.0)
      known->density = m.density;  // stiffness given, the specimen's density kept (its mass)
  }
  for (const auto& i : specimen.interactions) {
    const bool known = std::any_of(scenario.interactions.begin(), scenario.interactions.end(), [&](const InteractionSpec& x) {
      return (x.material_a == i.material_a && x.material_b == i.material_b) || (x.material_a == i.material_b && x.material_b == i.material_a);
    });
    if (!known) scenario.interactions.push_back(i);
  }
  std::vector<std::string> materials;
  for (const auto& s : specimen.spheres)
    if (std::find(materials.begin(), materials.end(), s.material) == materials.end()) materials.push_back(s.material);
  if (materials.size() != 1) throw InputError("specimen: a rigid specimen must be of one material");
  ParticleGroupSpec g;
  g.name = group;
  g.material = materials.front();
  g.fill = "list";
  for (std::size_t k = 0; k < poses.size(); ++k) {
    for (const auto& s : specimen.spheres) {
      SphereSpec sp;
      sp.position = poses[k] * s.offset;
      sp.radius = s.radius;
      sp.body = static_cast<long>(k);
      g.spheres.push_back(sp);
    }
  }
  scenario.groups.push_back(std::move(g));
}

Eigen::Matrix3d random_rotation(std::uint64_t seed) {
  Rng rng(seed);
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  Eigen::Quaterniond q(b * std::cos(2.0 * pi * u3), a * std::sin(2.0 * pi * u2), a * std::cos(2.0 * pi * u2), b * std::sin(2.0 * pi * u3));
  return q.normalized().toRotationMatrix();
}

}  // namespace flail::calib
