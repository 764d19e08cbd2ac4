#include "flail/plant/parts.hpp"

#include <algorithm>
#include <set>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "flail/core/error.hpp"

namespace flail::plant {

PartKind part_kind_from_name(const std::string& name) {
  if (name == "glume_with_grain") return PartKind::glume_with_grain;
  if (name == "half_glume") return PartKind::half_glume;
  if (name == "grain") return PartKind::grain;
  throw InputError(fmt::format("unknown plant part '{}'; expected glume_with_grain, half_glume or grain", name));
}

const char* part_kind_name(PartKind kind) {
  switch (kind) {
    case PartKind::glume_with_grain:
      return "glume_with_grain";
    case PartKind::half_glume:
      return "half_glume";
    case PartKind::grain:
      return "grain";
  }
  return "?";
}

PlantPart cut_part(const PlantTemplate& plant, PartKind kind, int spikelet, int half) {
  auto wanted = [&](const PlantSphere& s) {
    if (s.instance != spikelet) return false;
    switch (kind) {
      case PartKind::glume_with_grain:
        return s.organ == Organ::grain || s.organ == Organ::glume;
      case PartKind::half_glume:
        return s.organ == Organ::glume && s.half == half;
      case PartKind::grain:
        return s.organ == Organ::grain;
    }
    return false;
  };
  PlantPart part;
  part.kind = kind;
  std::vector<long> index(plant.spheres.size(), -1);
  for (std::size_t i = 0; i < plant.spheres.size(); ++i) {
    if (!wanted(plant.spheres[i])) continue;
    index[i] = static_cast<long>(part.spheres.size());
    part.spheres.push_back(plant.spheres[i]);
  }
  if (part.spheres.empty())
    throw InputError(fmt::format("plant part {}: the template has no spikelet {} (half {})", part_kind_name(kind), spikelet, half));

  // Recentre on the volume centroid; principal axes of the centres, largest spread along x.
  Vec3 centroid = Vec3::Zero();
  double volume = 0.0;
  for (const auto& s : part.spheres) {
    const double v = s.radius * s.radius * s.radius;
    centroid += v * s.position;
    volume += v;
  }
  centroid /= volume;
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const auto& s : part.spheres) {
    const Vec3 d = s.position - centroid;
    spread += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(spread);  // ascending eigenvalues
  Eigen::Matrix3d axes;
  axes.col(0) = eig.eigenvectors().col(2);
  axes.col(1) = eig.eigenvectors().col(1);
  axes.col(2) = axes.col(0).cross(axes.col(1));  // right-handed
  for (auto& s : part.spheres) s.position = axes.transpose() * (s.position - centroid);

  std::set<std::string> bond_types, materials;
  for (const auto& b : plant.bonds) {
    if (index[b.a] < 0 || index[b.b] < 0) continue;
    part.bonds.push_back({static_cast<std::uint32_t>(index[b.a]), static_cast<std::uint32_t>(index[b.b]), b.type});
    bond_types.insert(b.type);
  }
  for (const auto& s : part.spheres) materials.insert(s.material);
  for (const auto& m : plant.materials)
    if (materials.count(m.name)) part.materials.push_back(m);
  for (const auto& i : plant.interactions)
    if (materials.count(i.material_a) && materials.count(i.material_b)) part.interactions.push_back(i);
  for (const auto& t : plant.bond_types)
    if (bond_types.count(t.name)) part.bond_types.push_back(t);
  return part;
}

}  // namespace flail::plant
