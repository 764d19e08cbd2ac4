// Damaged checkpoints: each class of damage (header, counts, state, truncation, a foreign or
// older file) is refused with exit 2, a message naming the file and what is wrong, and a run
// folder left byte for byte as it was; a damaged latest checkpoint falls back to the previous.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "flail/output/checkpoint_file.hpp"

namespace fs = std::filesystem;
using cli_test::read;
using cli_test::Result;
using cli_test::run_flail;
using cli_test::temp_dir;
using cli_test::write;

namespace {

// 20 beads dropped in a box: some 290 steps, an output every 6 steps.
std::string beads(int seed, int checkpoint_every) {
  return "name: beads20\nseed: " + std::to_string(seed) + R"(
time: {duration_s: 0.001, rayleigh_fraction: 0.2}
)" + cli_test::glass_and_steel +
      R"(walls:
  - {name: bin, type: box, material: steel, min_m: [0, 0, 0], max_m: [0.01, 0.01, 0.02]}
particles:
  - {name: beads, material: glass, fill: random, count: 20, velocity_m_s: [0, 0, -0.5],
     radius: {distribution: fixed, value_m: 0.001}, region: {type: box, min_m: [0, 0, 0], max_m: [0.01, 0.01, 0.01]}}
output:
  interval_s: 2.0e-5
  probes: [0, 7]
  vtk: false
  checkpoint_every: )" +
      std::to_string(checkpoint_every) + "\n";
}

// Every file under the folder, by relative path, with its size and a hash of its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string bytes = e.is_regular_file() ? read(e.path()) : "";
    files[fs::relative(e.path(), dir).string()] =
        e.is_regular_file() ? std::to_string(bytes.size()) + " bytes, hash " + std::to_string(flail::io::content_hash(bytes)) : "folder";
  }
  return files;
}

// A run of `beads` stopped after 40 steps in DIR/NAME.
fs::path stopped_run(const fs::path& dir, const std::string& name, int seed, int checkpoint_every) {
  write(dir / (name + ".yaml"), beads(seed, checkpoint_every));
  const Result r = run_flail("run -q -t 1 " + (dir / (name + ".yaml")).string() + " --out " + (dir / name).string() + " --stop-after-steps 40");
  EXPECT_EQ(r.code, 0) << r.output;
  return dir / name;
}

// The checkpoint's state changed by `change` and sealed again with valid checksums: what a
// reader must survive when the damage is not in the bytes the checksums cover.
std::string resealed(const std::string& file, const std::function<void(std::string&)>& change) {
  std::uint64_t scenario_hash = 0, step = 0;
  double time = 0.0;
  std::memcpy(&scenario_hash, file.data() + 32, 8);
  std::memcpy(&step, file.data() + 40, 8);
  std::memcpy(&time, file.data() + 48, 8);
  std::string payload = file.substr(flail::io::checkpoint_header_bytes);
  change(payload);
  return flail::io::seal_checkpoint(payload, scenario_hash, step, time);
}

void put_u64(std::string& bytes, std::size_t offset, std::uint64_t value) { std::memcpy(bytes.data() + offset, &value, 8); }
std::uint64_t get_u64(const std::string& bytes, std::size_t offset) {
  std::uint64_t v = 0;
  std::memcpy(&v, bytes.data() + offset, 8);
  return v;
}

// Where the state's index-by-id array (20 uint32 holding a permutation of 0..19, after its
// count) begins; npos if not found.
std::size_t index_by_id_at(const std::string& payload) {
  for (std::size_t at = 0; at + 8 + 80 <= payload.size(); ++at) {
    if (get_u64(payload, at) != 20) continue;
    std::vector<bool> seen(20, false);
    bool permutation = true;
    for (std::size_t k = 0; k < 20 && permutation; ++k) {
      std::uint32_t v = 0;
      std::memcpy(&v, payload.data() + at + 8 + 4 * k, 4);
      permutation = v < 20 && !seen[v];
      if (permutation) seen[v] = true;
    }
    if (permutation) return at + 8;
  }
  return std::string::npos;
}

// The state's layout in the payload of this scenario (5 output series, no VTK frames): the
// series count and sizes, the frame count, then Simulation::write_state (magic, particle
// count, dt, steps, time, two flags, two bounds, the reference velocity, the factory and
// copy counts, then the particle fields, each a count and its values).
constexpr std::size_t frame_count_at = 8 + 5 * 8;
constexpr std::size_t state_at = frame_count_at + 8;
constexpr std::size_t particle_count_at = state_at + 8;
constexpr std::size_t first_field_at = state_at + 8 * 5 + 2 + 8 * 2 + 24 + 8 * 2;

}  // namespace

// Each case damages a copy of the same stopped run; the resume must refuse it with exit 2,
// say what is wrong with which file, and leave every byte of the folder as it was. (Before
// checksums, the state, count and foreign cases were read as good and the run went on.)
// A checkpoint streamed to its file (CheckpointWriter: a paper-scale state is never held in
// memory) is byte for byte the sealed payload, the one it replaces is kept as the previous one,
// and an unfinished writer leaves no temporary file.
TEST(Checkpoint, StreamedToTheFileIsTheSealedPayload) {
  const fs::path dir = fs::temp_directory_path() / "flail_checkpoint_writer";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string payload;
  for (int k = 0; k < 3'000'000; ++k) payload.push_back(static_cast<char>((k * 2654435761u) >> 24));  // past the 1 MiB buffer
  for (int pass = 0; pass < 2; ++pass) {
    flail::io::CheckpointWriter w(dir);
    w.stream().write(payload.data(), 1000);  // in pieces of several sizes, as a state is written
    w.stream().put(payload[1000]);
    w.stream().write(payload.data() + 1001, static_cast<std::streamsize>(payload.size() - 1001));
    w.finish(0xfeedULL, 7 + pass, 0.5, pass > 0);
  }
  auto read = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(read(dir / "checkpoint.bin"), flail::io::seal_checkpoint(payload, 0xfeedULL, 8, 0.5));
  EXPECT_EQ(read(dir / "checkpoint.previous.bin"), flail::io::seal_checkpoint(payload, 0xfeedULL, 7, 0.5));
  {
    flail::io::CheckpointWriter w(dir);
    w.stream() << "half a state";
  }  // never finished
  EXPECT_FALSE(fs::exists(dir / "checkpoint.bin.tmp"));
  EXPECT_EQ(read(dir / "checkpoint.bin"), flail::io::seal_checkpoint(payload, 0xfeedULL, 8, 0.5));  // untouched
  fs::remove_all(dir);
}

TEST(Checkpoint, EveryClassOfDamageIsRefusedAndTheFolderIsUntouched) {
  const fs::path dir = temp_dir("damaged_checkpoint");
  const fs::path good = stopped_run(dir, "good", 3, 0);
  const std::string original = read(good / "checkpoint.bin");
  ASSERT_GT(original.size(), flail::io::checkpoint_header_bytes + first_field_at + 8);
  ASSERT_FALSE(fs::exists(good / "checkpoint.previous.bin"));  // one checkpoint only: no fallback
  const std::string payload = original.substr(flail::io::checkpoint_header_bytes);
  ASSERT_EQ(get_u64(payload, 0), 5u);  // output series
  ASSERT_EQ(get_u64(payload, frame_count_at), 0u);  // no VTK frames
  ASSERT_EQ(get_u64(payload, particle_count_at), 20u);
  ASSERT_EQ(get_u64(payload, first_field_at), 20u);  // the first particle field's count
  const std::size_t index_at = index_by_id_at(payload);
  ASSERT_NE(index_at, std::string::npos);
  const fs::path foreign = stopped_run(dir, "other", 4, 0);

  struct Case {
    const char* what;
    std::function<std::string()> bytes;
    const char* message;
  };
  auto flipped = [&](std::size_t offset) {
    std::string b = original;
    b[offset] = static_cast<char>(b[offset] ^ 0x5a);
    return b;
  };
  const std::size_t h = flail::io::checkpoint_header_bytes;
  const std::vector<Case> cases = {
      {"magic", [&] { return flipped(0); }, "is not a flail checkpoint"},
      {"format version", [&] { return flipped(8); }, "header is damaged"},
      {"flail version", [&] { return flipped(17); }, "header is damaged"},
      {"scenario hash", [&] { return flipped(33); }, "header is damaged"},
      {"payload size", [&] { return flipped(57); }, "header is damaged"},
      {"header checksum", [&] { return flipped(75); }, "header is damaged"},
      {"series count", [&] { return flipped(h + 0); }, "state is damaged (checksum"},
      {"particle count", [&] { return flipped(h + particle_count_at); }, "state is damaged (checksum"},
      {"particle position", [&] { return flipped(original.size() / 2); }, "state is damaged (checksum"},
      {"last byte", [&] { return flipped(original.size() - 1); }, "state is damaged (checksum"},
      {"resealed frame count", [&] { return resealed(original, [](std::string& p) { put_u64(p, frame_count_at, 1ull << 40); }); },
       "VTK frame count 1099511627776 exceeds the bytes that remain"},
      {"resealed particle count", [&] { return resealed(original, [](std::string& p) { put_u64(p, particle_count_at, 21); }); },
       "checkpoint holds 21 particles"},
      {"resealed array count", [&] { return resealed(original, [](std::string& p) { put_u64(p, first_field_at, 1ull << 61); }); },
       "array count 2305843009213693952 exceeds the bytes that remain"},
      {"resealed particle index", [&] { return resealed(original, [&](std::string& p) { std::memset(p.data() + index_at, 0x7f, 4); }); },
       "checkpoint is damaged (particle index)"},
      {"resealed short state", [&] { return resealed(original, [](std::string& p) { p.resize(p.size() - 9); }); }, "checkpoint is"},
      {"truncated header", [&] { return original.substr(0, 50); }, "is truncated: 50 bytes, shorter than the 80-byte header"},
      {"truncated state", [&] { return original.substr(0, original.size() / 2); }, "is truncated: the header announces"},
      {"empty file", [&] { return std::string(); }, "is not a flail checkpoint (0 bytes"},
      {"appended bytes", [&] { return original + "xyz"; }, "has 3 bytes more than the header announces"},
      {"another run's checkpoint", [&] { return read(foreign / "checkpoint.bin"); }, "written for another scenario"},
      {"format 2 file", [&] { return std::string("FLCHOKT1") + original.substr(8); }, "older flail (checkpoint format 2"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const fs::path run = dir / "damaged";
    fs::remove_all(run);
    fs::copy(good, run, fs::copy_options::recursive);
    write(run / "checkpoint.bin", c.bytes());
    const auto before = snapshot(run);
    const Result r = run_flail("run -q --resume " + run.string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("cannot use " + (run / "checkpoint.bin").string() + ": "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("no previous checkpoint"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("The run folder is left as it was"), std::string::npos) << r.output;
    EXPECT_EQ(snapshot(run), before);
  }
  fs::remove_all(dir);
}

// A damaged or missing latest checkpoint: the run resumes from the previous one, says so, and
// ends bitwise as an uninterrupted run does; when both are damaged, exit 2 names both.
TEST(Checkpoint, DamagedLatestFallsBackToThePreviousBitwise) {
  const fs::path dir = temp_dir("fallback_checkpoint");
  write(dir / "full.yaml", beads(3, 2));
  ASSERT_EQ(run_flail("run -q -t 1 " + (dir / "full.yaml").string() + " --out " + (dir / "full").string()).code, 0);
  const fs::path split = stopped_run(dir, "split", 3, 2);
  ASSERT_TRUE(fs::exists(split / "checkpoint.previous.bin"));
  const std::string latest = read(split / "checkpoint.bin");

  const fs::path missing = dir / "missing";
  fs::copy(split, missing, fs::copy_options::recursive);
  fs::remove(missing / "checkpoint.bin");

  std::string damaged = latest;
  damaged[damaged.size() / 2] = static_cast<char>(damaged[damaged.size() / 2] ^ 1);
  write(split / "checkpoint.bin", damaged);
  const Result r = run_flail("run -q -t 1 --resume " + split.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("cannot use " + (split / "checkpoint.bin").string() + ": its state is damaged"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("resuming from the previous checkpoint " + (split / "checkpoint.previous.bin").string()), std::string::npos) << r.output;
  for (const char* f : {"timeseries.csv", "probes.csv"}) EXPECT_EQ(read(split / f), read(dir / "full" / f)) << f;

  const Result m = run_flail("run -q -t 1 --resume " + missing.string());
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_NE(m.output.find((missing / "checkpoint.bin").string() + " is missing"), std::string::npos) << m.output;
  for (const char* f : {"timeseries.csv", "probes.csv"}) EXPECT_EQ(read(missing / f), read(dir / "full" / f)) << f;

  const fs::path both = stopped_run(dir, "both", 3, 2);
  write(both / "checkpoint.bin", damaged);
  write(both / "checkpoint.previous.bin", damaged.substr(0, 100));
  const auto before = snapshot(both);
  const Result b = run_flail("run -q --resume " + both.string());
  EXPECT_EQ(b.code, 2) << b.output;
  EXPECT_NE(b.output.find("cannot use " + (both / "checkpoint.bin").string() + ": its state is damaged"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("cannot use the previous checkpoint " + (both / "checkpoint.previous.bin").string() + ": it is truncated"),
            std::string::npos)
      << b.output;
  EXPECT_EQ(snapshot(both), before);
  fs::remove_all(dir);
}
