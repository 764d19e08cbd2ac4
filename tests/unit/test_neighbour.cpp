// The linked-cell Verlet list against the O(N^2) reference search.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include <omp.h>

#include "flail/core/rng.hpp"
#include "flail/neighbour/neighbour_list.hpp"
#include "flail/neighbour/slab_phases.hpp"

using namespace flail;

namespace {
ParticleStore random_set(std::size_t n, double box, double r_min, double r_max, std::uint64_t seed) {
  ParticleStore p;
  Rng rng(seed);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x(rng.uniform(0, box), rng.uniform(0, box), rng.uniform(0, box));
    p.add_sphere(i, 0, rng.uniform(r_min, r_max), 1000.0, x, Vec3::Zero(), Vec3::Zero());
  }
  return p;
}

// A copy of p sorted and listed by one rebuild on `threads` threads: the store and its list.
std::pair<ParticleStore, NeighbourList> rebuilt_on(const ParticleStore& p, double skin, int threads) {
  ParticleStore q = p;
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  NeighbourSearch search(NeighbourSettings{skin, false});
  search.rebuild(q);
  omp_set_num_threads(before);
  return {q, search.list()};
}
}  // namespace

class NeighbourAgainstBruteForce : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(NeighbourAgainstBruteForce, SamePairsOnRandomPolydisperseSets) {
  // Dense and sparse, narrow and wide size ranges.
  const std::uint64_t seed = GetParam();
  const double r_max = 1e-3 * (1 + static_cast<double>(seed % 4));
  ParticleStore p = random_set(1500, 0.03, 0.2e-3, r_max, seed);
  const double skin = 0.3e-3;
  NeighbourSearch search(NeighbourSettings{skin, false});
  search.rebuild(p);
  const auto fast = list_pairs(p, search.list());
  const auto reference = brute_force_pairs(p, skin);
  ASSERT_GT(reference.size(), 100u);
  EXPECT_EQ(fast, reference);
}

INSTANTIATE_TEST_SUITE_P(Seeds, NeighbourAgainstBruteForce, ::testing::Values(1, 2, 3, 4, 5, 6, 7, 8));

// Narrow size ranges take the grid's own 13 forward cells (the spheres-only loop of the
// rebuild, without rigid members or exclusions): the same pairs as the O(N^2) search, each row
// ascending, on 1 and 2 threads.
TEST(Neighbour, SamePairsOnNarrowSizeRangesThroughTheGridCells) {
  const int saved = omp_get_max_threads();
  for (std::uint64_t seed : {41u, 42u, 43u}) {
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      ParticleStore p = random_set(3000, 0.03, 0.8e-3, 1.0e-3, seed);
      const double skin = 0.2e-3;
      NeighbourSearch search(NeighbourSettings{skin, false});
      search.rebuild(p);
      const auto& list = search.list();
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::uint32_t k = list.row_offset[i]; k + 1 < list.row_offset[i + 1]; ++k)
          ASSERT_LT(list.partner[k], list.partner[k + 1]) << "row " << i;
      const auto reference = brute_force_pairs(p, skin);
      ASSERT_GT(reference.size(), 1000u);
      EXPECT_EQ(list_pairs(p, list), reference) << "seed " << seed << ", " << threads << " thread(s)";
    }
  }
  omp_set_num_threads(saved);
}

TEST(Neighbour, SlabsOfOneParityNeverShareAWrittenParticle) {
  ParticleStore p = random_set(3000, 0.04, 0.5e-3, 1.0e-3, 11);
  NeighbourSearch search(NeighbourSettings{0.2e-3, false});
  search.rebuild(p);
  const NeighbourList& list = search.list();
  ASSERT_GE(list.slab_count(), 4u);
  EXPECT_EQ(list.slab_start.front(), 0u);
  EXPECT_EQ(list.slab_start.back(), p.size());
  // Within the even (odd) slabs, each particle is written by at most one slab.
  for (std::size_t parity = 0; parity < 2; ++parity) {
    std::vector<long> owner(p.size(), -1);
    for (std::size_t s = parity; s < list.slab_count(); s += 2) {
      for (Index i = list.slab_start[s]; i < list.slab_start[s + 1]; ++i) {
        auto claim = [&](Index k) {
          ASSERT_TRUE(owner[k] == -1 || owner[k] == static_cast<long>(s)) << "particle " << k << " slab " << s;
          owner[k] = static_cast<long>(s);
        };
        claim(i);
        for (std::uint32_t k = list.row_offset[i]; k < list.row_offset[i + 1]; ++k) claim(list.partner[k]);
      }
    }
  }
}

TEST(Neighbour, RebuildCriterionAndHistorySurvive) {
  ParticleStore p = random_set(800, 0.02, 0.5e-3, 1.0e-3, 21);
  const double skin = 0.4e-3;
  NeighbourSearch search(NeighbourSettings{skin, false});
  search.rebuild(p);
  // Tag each pair's history with a function of the ordered ids.
  auto tag = [](ParticleId a, ParticleId b) { return Vec3(static_cast<double>(a), static_cast<double>(b), 1.0); };
  auto& list = search.list();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = list.row_offset[i]; k < list.row_offset[i + 1]; ++k) list.tangential_history[k] = tag(p.id[i], p.id[list.partner[k]]);
  list.mark_histories();  // histories set from outside the contact pass
  EXPECT_FALSE(search.needs_rebuild(p));
  // Small moves (< skin/2): the list stays valid for all pairs in contact range.
  Rng rng(5);
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += 0.2 * skin * rng.unit_vector();
  EXPECT_FALSE(search.needs_rebuild(p));
  // 0.6 skin for one particle: the displacements still fit in a ball of radius skin/2 (their
  // box is [-0.2, 0.6] x [-0.2, 0.2]^2 skins), so no pair can have closed by a skin yet.
  p.position[17] = p.position_at_build[17] + Vec3(0.6 * skin, 0, 0);
  EXPECT_FALSE(search.needs_rebuild(p));
  p.position[17] = p.position_at_build[17] + Vec3(1.1 * skin, 0, 0);
  EXPECT_TRUE(search.needs_rebuild(p));
  search.rebuild(p);
  std::size_t carried = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = search.list().row_offset[i]; k < search.list().row_offset[i + 1]; ++k) {
      const Vec3 h = search.list().tangential_history[k];
      if (h.z() == 0.0) continue;  // new pair
      const ParticleId a = p.id[i], b = p.id[search.list().partner[k]];
      // Stored as (a, b) or flipped (b, a) with a sign change.
      const bool same = h == tag(a, b), flipped = h == -tag(b, a);
      EXPECT_TRUE(same || flipped) << a << "," << b;
      ++carried;
    }
  EXPECT_GT(carried, 100u);
  EXPECT_EQ(list_pairs(p, search.list()), brute_force_pairs(p, skin));
}

// The rebuild criterion counts how far the particles moved apart, not how far they moved
// (neighbour_list.hpp). A set carried three skins as one, each particle also moved by up to
// 0.25 skin: no rebuild is due, and every pair within contact range (reach without the skin)
// is still listed. Against the old criterion ("any particle moved skin/2") this is a case it
// would rebuild; moving half the set instead makes one due.
TEST(Neighbour, ACommonDisplacementNeedsNoRebuild) {
  ParticleStore p = random_set(2000, 0.025, 0.5e-3, 1.0e-3, 23);
  const double skin = 0.4e-3;
  NeighbourSearch search(NeighbourSettings{skin, false});
  search.rebuild(p);
  Rng rng(9);
  const Vec3 carried(3.0 * skin, -1.0 * skin, 2.0 * skin);
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += carried + 0.25 * skin * rng.uniform(0.0, 1.0) * rng.unit_vector();
  const Displacements d = search.displacements(p);
  EXPECT_GT(d.largest, 3.0 * skin);
  EXPECT_LE(d.spread, 0.25 * std::sqrt(3.0) * skin + 1e-15);
  EXPECT_FALSE(search.needs_rebuild(p));
  // Every touching pair (brute force with no skin) is in the list.
  const auto listed = list_pairs(p, search.list());
  const auto touching = brute_force_pairs(p, 0.0);
  ASSERT_GT(touching.size(), 20u);
  for (const auto& pair : touching) EXPECT_TRUE(std::binary_search(listed.begin(), listed.end(), pair)) << pair.first << "," << pair.second;
  // Half the set carried further by a skin: their distances to the other half change by up
  // to that, so a rebuild is due.
  for (std::size_t i = 0; i < p.size() / 2; ++i) p.position[i] += Vec3(skin, 0, 0);
  EXPECT_TRUE(search.needs_rebuild(p));
  EXPECT_GT(search.displacements(p).spread, 0.5 * skin);
}

// Two particles' displacements differ by at most the sum of the two largest distances from a
// common vector (neighbour_list.hpp): six particles carried 0.4 skin along +-x, +-y and +-z
// differ by at most 0.8 skin, so no pair can have closed by a skin and no rebuild is due,
// though the displacements' box has a half diagonal of 0.69 skin (the bound before). One of
// them carried to 0.65 skin: two may now have closed by 1.05 skins, so one is due.
TEST(Neighbour, TheTwoLargestDisplacementsBoundTheRebuild) {
  ParticleStore p = random_set(500, 0.02, 0.5e-3, 1.0e-3, 29);
  const double skin = 0.4e-3;
  NeighbourSearch search(NeighbourSettings{skin, false});
  search.rebuild(p);
  for (int k = 0; k < 6; ++k) {
    Vec3 d = Vec3::Zero();
    d[k % 3] = (k < 3 ? 0.4 : -0.4) * skin;
    p.position[static_cast<std::size_t>(10 * k)] += d;
  }
  const Displacements d = search.displacements(p);
  EXPECT_NEAR(d.largest, 0.4 * skin, 1e-15);
  EXPECT_NEAR(d.spread, 0.4 * skin, 1e-15);
  EXPECT_FALSE(search.needs_rebuild(p));
  const auto listed = list_pairs(p, search.list());
  for (const auto& pair : brute_force_pairs(p, 0.0))
    EXPECT_TRUE(std::binary_search(listed.begin(), listed.end(), pair)) << pair.first << "," << pair.second;
  p.position[0] += Vec3(0.25 * skin, 0, 0);
  EXPECT_NEAR(search.displacements(p).spread, 0.525 * skin, 1e-15);
  EXPECT_TRUE(search.needs_rebuild(p));
}

TEST(Neighbour, MembersOfOneRigidBodyAreNeverListed) {
  // Bodies of 5 consecutive particles (the last 500 particles free): the list holds every
  // close pair except those inside one body, and the reference search agrees.
  ParticleStore p = random_set(1500, 0.02, 0.5e-3, 1.0e-3, 31);
  for (std::size_t i = 0; i < 1000; ++i) p.body[i] = static_cast<std::int32_t>(i / 5);
  const double skin = 0.4e-3;
  NeighbourSearch search(NeighbourSettings{skin, false});
  search.rebuild(p);
  const auto fast = list_pairs(p, search.list());
  std::size_t inside = 0, total = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j] + skin;
      if ((p.position[i] - p.position[j]).squaredNorm() >= reach * reach) continue;
      ++total;
      const bool same_body = p.body[i] >= 0 && p.body[i] == p.body[j];
      const std::pair<ParticleId, ParticleId> pair(std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]));
      EXPECT_EQ(std::binary_search(fast.begin(), fast.end(), pair), !same_body) << pair.first << "," << pair.second;
      inside += same_body ? 1 : 0;
    }
  EXPECT_GT(inside, 0u);  // the case is exercised
  EXPECT_EQ(fast.size(), total - inside);
  EXPECT_EQ(fast, brute_force_pairs(p, skin));
}

TEST(Neighbour, MixedSizesGiveTheSameAscendingRows) {
  // Many small spheres and a few large ones (a plant: glume spheres beside stem spheres)
  // take the two-level search; rows must be the reference pairs, each row ascending, and
  // the same on 1 and 2 threads.
  ParticleStore p;
  Rng rng(41);
  for (std::size_t i = 0; i < 4000; ++i) {
    const bool large = i % 25 == 0;
    const Vec3 x(rng.uniform(0, 0.03), rng.uniform(0, 0.03), rng.uniform(0, 0.03));
    p.add_sphere(i, 0, large ? rng.uniform(2.0e-3, 2.5e-3) : rng.uniform(0.4e-3, 0.5e-3), 1000.0, x, Vec3::Zero(), Vec3::Zero());
  }
  for (std::size_t i = 1000; i < 1600; ++i) p.body[i] = static_cast<std::int32_t>(i / 6);  // some rigid bodies too
  const double skin = 0.3e-3;
  const auto [q1, l1] = rebuilt_on(p, skin, 1);
  const auto [q2, l2] = rebuilt_on(p, skin, 2);
  EXPECT_EQ(l1.row_offset, l2.row_offset);
  EXPECT_EQ(l1.partner, l2.partner);
  for (std::size_t i = 0; i + 1 < l1.row_offset.size(); ++i)
    for (std::uint32_t k = l1.row_offset[i]; k < l1.row_offset[i + 1]; ++k) {
      ASSERT_GT(l1.partner[k], i);
      if (k > l1.row_offset[i]) {
        ASSERT_LT(l1.partner[k - 1], l1.partner[k]);
      }
    }
  const auto reference = brute_force_pairs(q1, skin);
  ASSERT_GT(reference.size(), 1000u);
  std::size_t large_pairs = 0;
  for (const auto& [a, b] : reference) large_pairs += (a % 25 == 0 || b % 25 == 0) ? 1 : 0;
  EXPECT_GT(large_pairs, 100u);  // pairs with a large sphere are exercised
  EXPECT_EQ(list_pairs(q1, l1), reference);
}

// A plant's sizes in clusters (the threshing bench: ten thousand 0.48 mm glume and grain
// spheres, a few hundred of 0.9-1.5 mm and 2.5 mm): the two-level search finds a large
// sphere's small partners through the fine cells within its reach and its large partners
// through the grid's cells. Spheres are put on the faces of fine cells too, where a box of
// cells that is one cell short would miss a pair. The same pairs as the O(N^2) search, on 1
// and 2 threads, with a large skin as the bench's (1 mm).
TEST(Neighbour, PlantSizesInClustersGiveTheBruteForcePairs) {
  ParticleStore p;
  Rng rng(7);
  const double radii[] = {0.88e-3, 1.11e-3, 1.24e-3, 1.31e-3, 1.5e-3, 2.5e-3};
  for (std::size_t i = 0; i < 5000; ++i) {
    const std::size_t cluster = i % 5;
    const Vec3 centre(0.01 * static_cast<double>(cluster), 0.004 * static_cast<double>(cluster % 2), 0.0);
    Vec3 x = centre + Vec3(rng.uniform(0, 0.012), rng.uniform(0, 0.012), rng.uniform(0, 0.012));
    if (i % 17 == 0) x[0] = centre[0] + 1.97e-3 * std::floor(x[0] / 1.97e-3 - centre[0] / 1.97e-3);  // on a face
    const double r = i % 11 == 0 ? radii[(i / 11) % 6] : 0.48e-3;
    p.add_sphere(i, 0, r, 1000.0, x, Vec3::Zero(), Vec3::Zero());
  }
  for (std::size_t i = 2000; i < 2600; ++i) p.body[i] = static_cast<std::int32_t>(i / 12);  // glumes as rigid bodies
  const double skin = 1e-3;
  for (int threads : {1, 2}) {
    const auto [q, list] = rebuilt_on(p, skin, threads);
    const auto reference = brute_force_pairs(q, skin);
    std::size_t large_small = 0, large_large = 0;
    for (const auto& [a, b] : reference) {
      const bool la = p.radius[a] > 0.5e-3, lb = p.radius[b] > 0.5e-3;  // ids are p's indices
      large_small += la != lb ? 1 : 0;
      large_large += la && lb ? 1 : 0;
    }
    EXPECT_GT(large_small, 1000u);
    EXPECT_GT(large_large, 50u);
    EXPECT_EQ(list_pairs(q, list), reference) << threads << " thread(s)";
  }
}

// Full-fidelity half glumes: compact rigid bodies of 0.22 mm members, dozens of them in each
// fine cell they cross and interleaved with other bodies' members, free small spheres, and
// large spheres (grains as rigid bodies, stems free) among them. The fine cells pass over a
// body's own members a run at a time, and a large sphere visits only the fine cells within
// its reach: the same pairs as the O(N^2) search, on 1 and 2 threads (fails when a run is
// skipped for another body's or a cell within reach is left out).
TEST(Neighbour, CompactRigidBodiesAmongMixedSizesGiveTheBruteForcePairs) {
  ParticleStore p;
  Rng rng(11);
  std::size_t next = 0;
  auto add = [&](double r, const Vec3& x, std::int32_t body) {
    p.add_sphere(next, 0, r, 1000.0, x, Vec3::Zero(), Vec3::Zero());
    p.body[next++] = body;
  };
  std::int32_t bodies = 0;
  for (int b = 0; b < 120; ++b) {  // glume-like clumps, centres close enough to interleave
    const Vec3 centre(rng.uniform(0, 0.012), rng.uniform(0, 0.012), rng.uniform(0, 0.006));
    const std::int32_t body = bodies++;
    for (int m = 0; m < 30; ++m) add(0.2237e-3, centre + Vec3(rng.uniform(0, 2e-3), rng.uniform(0, 1e-3), rng.uniform(0, 0.6e-3)), body);
  }
  for (int k = 0; k < 400; ++k) add(0.2237e-3, Vec3(rng.uniform(0, 0.014), rng.uniform(0, 0.014), rng.uniform(0, 0.007)), -1);
  for (int g = 0; g < 12; ++g) {  // grains: rigid bodies of a few large spheres
    const Vec3 centre(rng.uniform(0, 0.012), rng.uniform(0, 0.012), rng.uniform(0, 0.006));
    const std::int32_t body = bodies++;
    for (int m = 0; m < 4; ++m) add(rng.uniform(0.9e-3, 1.5e-3), centre + Vec3(0.8e-3 * m, 0, 0), body);
  }
  for (int k = 0; k < 20; ++k) add(2.5e-3, Vec3(rng.uniform(0, 0.014), rng.uniform(0, 0.014), rng.uniform(0, 0.007)), -1);
  const double skin = 1e-3;
  for (int threads : {1, 2}) {
    const auto [q, list] = rebuilt_on(p, skin, threads);
    const auto reference = brute_force_pairs(q, skin);
    // The case is exercised: close pairs within one body (never listed), between bodies,
    // and with large spheres.
    std::size_t same_body = 0, between_bodies = 0, with_large = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
      for (std::size_t j = i + 1; j < q.size(); ++j) {
        const double reach = q.radius[i] + q.radius[j] + skin;
        if ((q.position[i] - q.position[j]).squaredNorm() >= reach * reach) continue;
        if (q.body[i] >= 0 && q.body[i] == q.body[j]) {
          ++same_body;
        } else {
          between_bodies += q.body[i] >= 0 && q.body[j] >= 0 ? 1 : 0;
          with_large += q.radius[i] > 0.5e-3 || q.radius[j] > 0.5e-3 ? 1 : 0;
        }
      }
    EXPECT_GT(same_body, 20000u);
    EXPECT_GT(between_bodies, 5000u);
    EXPECT_GT(with_large, 1000u);
    EXPECT_EQ(list_pairs(q, list), reference) << threads << " thread(s)";
  }
}

// Pairs left out by an exclusion come back through insert_pairs(), as a rebuild without the
// exclusion would list them: the same rows, ascending, the histories of listed pairs kept.
TEST(Neighbour, InsertedPairsGiveTheRowsOfAFullRebuild) {
  for (const bool rolling : {false, true}) {
    SCOPED_TRACE(rolling ? "with rolling histories" : "tangential histories only");
    ParticleStore p = random_set(1200, 0.02, 0.5e-3, 1.0e-3, 33);
    const double skin = 0.3e-3;
    NeighbourSearch search(NeighbourSettings{skin, rolling});
    // Leave out every pair whose ids differ by a multiple of 7 (stand-ins for bonded pairs).
    auto excluded = [](ParticleId a, ParticleId b) { return (a > b ? a - b : b - a) % 7 == 0; };
    search.rebuild(p, excluded);
    const auto all = brute_force_pairs(p, skin);
    std::vector<std::pair<Index, Index>> left_out;
    std::vector<Index> index_of(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) index_of[p.id[i]] = static_cast<Index>(i);
    for (const auto& [a, b] : all)
      if (excluded(a, b)) left_out.emplace_back(index_of[b], index_of[a]);  // either order is taken
    ASSERT_GT(left_out.size(), 50u);
    ASSERT_EQ(list_pairs(p, search.list()).size(), all.size() - left_out.size());
    // Mark the listed pairs' histories; they must survive the insertion.
    auto& list = search.list();
    ASSERT_EQ(list.rolling_history.size(), rolling ? list.partner.size() : 0u);
    for (std::size_t k = 0; k < list.partner.size(); ++k) {
      list.tangential_history[k] = Vec3(1.0 + static_cast<double>(k), 0, 0);
      if (rolling) list.rolling_history[k] = Vec3(0, 2.0 + static_cast<double>(k), 0);
    }
    list.mark_histories();
    std::map<std::pair<ParticleId, ParticleId>, double> before;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = list.row_offset[i]; k < list.row_offset[i + 1]; ++k)
        before[{p.id[i], p.id[list.partner[k]]}] = list.tangential_history[k].x();
    left_out.push_back(left_out.front());  // a duplicate, and a pair listed already
    for (std::size_t i = 0; i < p.size(); ++i)
      if (list.row_offset[i + 1] > list.row_offset[i]) {
        left_out.emplace_back(list.partner[list.row_offset[i]], static_cast<Index>(i));
        break;
      }
    ASSERT_TRUE(search.insert_pairs(left_out));
    EXPECT_EQ(list_pairs(p, search.list()), all);
    const auto& after = search.list();
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_TRUE(std::is_sorted(after.partner.begin() + after.row_offset[i], after.partner.begin() + after.row_offset[i + 1]));
      for (std::uint32_t k = after.row_offset[i]; k < after.row_offset[i + 1]; ++k) {
        EXPECT_GT(after.partner[k], i);
        const auto it = before.find({p.id[i], p.id[after.partner[k]]});
        if (it != before.end()) {
          EXPECT_EQ(after.tangential_history[k].x(), it->second);
          if (rolling) {
            EXPECT_EQ(after.rolling_history[k].y(), it->second + 1.0);
          }
          EXPECT_EQ(after.history_set[k], 1);
        } else {
          EXPECT_EQ(after.tangential_history[k], Vec3::Zero());
          if (rolling) {
            EXPECT_EQ(after.rolling_history[k], Vec3::Zero());
          }
          EXPECT_EQ(after.history_set[k], 0);
        }
      }
    }
    // A pair across more than two slabs is refused and changes nothing.
    const std::size_t slabs = after.slab_count();
    ASSERT_GE(slabs, 4u);
    const auto pairs_now = after.pair_count();
    EXPECT_FALSE(search.insert_pairs({{after.slab_start[0], after.slab_start[3]}}));
    EXPECT_EQ(search.list().pair_count(), pairs_now);
    EXPECT_EQ(search.list().row_offset.back(), pairs_now);
  }
}

// The threads' shares (slab_phases.hpp) lie on slab starts, cover every particle once and
// balance the slabs' costs: with one heavy slab in ten, the first thread's share ends where
// the costs before and after it are closest to equal.
TEST(Neighbour, BalancedSplitSharesTheSlabCostsAtSlabStarts) {
  const std::vector<std::uint32_t> slab_start{0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100};
  std::vector<double> cost(10, 1.0);
  cost[0] = 9.0;  // a floor: the lowest slab costs as much as the nine others together
  const auto two = balanced_split(slab_start, cost, 2, 100);
  ASSERT_EQ(two.size(), 3u);
  EXPECT_EQ(two[0], 0u);
  EXPECT_EQ(two[1], 10u);  // 9 | 9: the heavy slab alone
  EXPECT_EQ(two[2], 100u);
  // Uniform costs: equal shares; four threads on ten slabs split at the nearest slab starts.
  const std::vector<double> flat(10, 1.0);
  EXPECT_EQ(balanced_split(slab_start, flat, 2, 100), (std::vector<std::size_t>{0, 50, 100}));
  const auto four = balanced_split(slab_start, flat, 4, 100);
  ASSERT_EQ(four.size(), 5u);
  for (std::size_t t = 1; t < 4; ++t) {
    EXPECT_TRUE(std::find(slab_start.begin(), slab_start.end(), four[t]) != slab_start.end()) << four[t];
    EXPECT_LE(four[t - 1], four[t]);
    EXPECT_NEAR(static_cast<double>(four[t]), 25.0 * static_cast<double>(t), 5.0);
  }
  EXPECT_EQ(four[4], 100u);
  // One thread, or no slabs: everything in one share.
  EXPECT_EQ(balanced_split(slab_start, flat, 1, 100), (std::vector<std::size_t>{0, 100}));
  EXPECT_EQ(balanced_split({}, {}, 2, 7), (std::vector<std::size_t>{0, 7}));
}

// slab_phases visits every slab once, all even slabs before any odd one, each by the thread
// whose share it starts in, whatever the team (shares left to a smaller team are taken too).
TEST(Neighbour, SlabPhasesVisitEachSlabOnceEvenSlabsFirst) {
  const std::vector<std::uint32_t> slab_start{0, 3, 3, 9, 12, 20, 21, 30};  // slab 1 is empty
  const std::vector<std::size_t> split{0, 9, 30};  // shares at slab starts
  const int saved = omp_get_max_threads();
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    std::vector<int> visits(7, 0), order(7, -1), by(7, -1);
    int clock = 0;
    slab_phases(slab_start, split, [&](std::size_t s, std::size_t me) {
#pragma omp critical(test_slab_phases)
      {
        ++visits[s];
        order[s] = clock++;
        by[s] = static_cast<int>(me);
      }
    });
    int last_even = -1, first_odd = 1 << 20;
    for (std::size_t s = 0; s < 7; ++s) {
      EXPECT_EQ(visits[s], 1) << "slab " << s << ", " << threads << " thread(s)";
      if (s % 2 == 0)
        last_even = std::max(last_even, order[s]);
      else
        first_odd = std::min(first_odd, order[s]);
      if (threads == 2) {
        EXPECT_EQ(by[s], slab_start[s] < 9 ? 0 : 1) << "slab " << s;
      }
    }
    EXPECT_LT(last_even, first_odd) << threads << " thread(s)";
  }
  omp_set_num_threads(saved);
}

// Measured speeds move the split: a thread that did its share's work in twice the time of the
// other gets about half as much next (speeds move a fifth of the way per pass, so after many
// passes they reach the measured ratio), and a share without work changes nothing.
TEST(Neighbour, SharesFollowTheThreadsMeasuredSpeeds) {
  const std::vector<std::uint32_t> slab_start{0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120};
  const std::vector<double> cost(12, 1.0);
  std::vector<double> speed(2, 1.0);
  EXPECT_EQ(balanced_split(slab_start, cost, 2, 120, speed), (std::vector<std::size_t>{0, 60, 120}));
  for (int pass = 0; pass < 60; ++pass) {
    const auto split = balanced_split(slab_start, cost, 2, 120, speed);
    // Thread 1 runs at half the speed of thread 0: busy time = its share's cost / its speed.
    const double c0 = static_cast<double>(split[1]) / 10.0, c1 = static_cast<double>(split[2] - split[1]) / 10.0;
    const std::vector<double> busy{c0 / 1.0, c1 / 0.5};
    update_share_speeds(split, slab_start, cost, busy, speed);
  }
  EXPECT_NEAR(speed[0] / speed[1], 2.0, 0.05);
  EXPECT_EQ(balanced_split(slab_start, cost, 2, 120, speed), (std::vector<std::size_t>{0, 80, 120}));  // 8 : 4 slabs
  const std::vector<double> before = speed;
  update_share_speeds(std::vector<std::size_t>{0, 120, 120}, slab_start, cost, std::vector<double>{1.0, 0.0}, speed);
  EXPECT_EQ(speed, before);
}
