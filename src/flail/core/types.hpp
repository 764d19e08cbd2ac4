#pragma once
// Basic numeric types shared by every layer. SI units everywhere inside the solver.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace flail {

using Vec3 = Eigen::Vector3d;
using Index = std::uint32_t;  // index into the local particle store
using ParticleId = std::uint64_t;  // stable global id (survives sorting, restarts, ranks)

// Below this many particles the threaded loops run on one thread: thread start-up would
// cost more than the work. Results do not depend on it (see neighbour_list.hpp).
inline constexpr std::size_t parallel_threshold = 1024;

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double deg = pi / 180.0;  // one degree in radians

}  // namespace flail
