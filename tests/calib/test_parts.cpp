// Specimens cut from a plant template (plant/parts) and the rigid specimens built from them.
#include <gtest/gtest.h>

#include "flail/calib/specimen.hpp"
#include "flail/core/error.hpp"
#include "flail/plant/parts.hpp"
#include <algorithm>

using namespace flail;

TEST(PlantParts, GlumeWithGrainHoldsTheGrainAndBothHalvesRecentred) {
  plant::PlantParameters p;
  p.fidelity = plant::Fidelity::coarse;
  const plant::PlantTemplate t = plant::build_plant(p);
  const plant::PlantPart part = plant::cut_part(t, plant::PartKind::glume_with_grain, 3);
  std::size_t grain = 0, half0 = 0, half1 = 0;
  Vec3 centroid = Vec3::Zero();
  double volume = 0;
  double xspan = 0, zspan = 0;
  for (const auto& s : part.spheres) {
    EXPECT_EQ(s.instance, 3);
    grain += s.organ == plant::Organ::grain;
    half0 += s.organ == plant::Organ::glume && s.half == 0;
    half1 += s.organ == plant::Organ::glume && s.half == 1;
    centroid += s.radius * s.radius * s.radius * s.position;
    volume += s.radius * s.radius * s.radius;
    xspan = std::max(xspan, std::abs(s.position.x()));
    zspan = std::max(zspan, std::abs(s.position.z()));
  }
  EXPECT_EQ(grain, 8u);
  EXPECT_EQ(half0, 60u);
  EXPECT_EQ(half1, 60u);
  EXPECT_LT((centroid / volume).norm(), 1e-12);
  // Long axis along x: the glume is 10 mm long, 4 mm wide.
  EXPECT_GT(xspan, 4.0e-3);
  EXPECT_LT(zspan, 2.5e-3);
  // Internal bonds only: grain (18), two half glumes, seam and glume-grain bonds.
  for (const auto& b : part.bonds) {
    EXPECT_LT(b.a, part.spheres.size());
    EXPECT_LT(b.b, part.spheres.size());
    EXPECT_NE(b.type, "glume_rachis");
  }
  EXPECT_EQ(std::count_if(part.bonds.begin(), part.bonds.end(), [](const plant::PlantBond& b) { return b.type == "half_glume_half_glume"; }), 8);
  EXPECT_EQ(std::count_if(part.bonds.begin(), part.bonds.end(), [](const plant::PlantBond& b) { return b.type == "glume_grain"; }), 4);
  EXPECT_THROW((void)plant::cut_part(t, plant::PartKind::half_glume, 99), InputError);
}

TEST(PlantParts, RigidSpecimenKeepsThePartMass) {
  calib::SpecimenSpec spec;
  spec.kind = "glume_with_grain";
  spec.fidelity = "coarse";
  const calib::Specimen s = calib::make_specimen(spec);
  // Grain 48.5 mg + two half glumes of 3.726 mg (docs/plant.md §2).
  EXPECT_NEAR(s.mass, 48.5e-6 + 2 * 3.726e-6, 0.2e-6);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "glume");
  for (const auto& sp : s.spheres) EXPECT_EQ(sp.material, "glume");
}
