#pragma once
// checkpoint.bin: a checkpoint that proves itself. A fixed 80-byte header, then the payload
// (the run's state, whatever the caller wrote), all little-endian:
//
//   offset  size  field
//        0     8  magic "FLAILCKP"
//        8     4  format version (uint32, checkpoint_format_version)
//       12     4  header size (uint32, 80)
//       16    16  flail version that wrote it (text, zero padded)
//       32     8  scenario hash: XXH3-64 of the resolved scenario YAML the run was started with
//       40     8  step of the checkpoint (uint64)
//       48     8  simulated time of the checkpoint (double, s)
//       56     8  payload size in bytes (uint64)
//       64     8  payload checksum: XXH3-64 of the payload bytes
//       72     8  header checksum: XXH3-64 of bytes 0 .. 71
//       80        payload
//
// XXH3 (libxxhash) finds accidental damage: byte flips, a file cut short, a file from
// another run. It is not a signature: a file forged with valid checksums is read as a
// checkpoint (the payload reader still bounds every count by the bytes that remain).
// Format versions: 3 is the first with this header; the version 2 files of earlier flail
// versions (no header, no checksum) are refused with a message that says so.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace flail::io {

inline constexpr std::uint32_t checkpoint_format_version = 3;
inline constexpr std::size_t checkpoint_header_bytes = 80;

// XXH3-64 of the bytes (the checkpoint's checksums and scenario hash).
std::uint64_t content_hash(std::string_view bytes);

struct CheckpointHeader {
  std::uint32_t format_version = checkpoint_format_version;
  std::string flail_version;
  std::uint64_t scenario_hash = 0;
  std::uint64_t step = 0;
  double time = 0.0;
  std::uint64_t payload_size = 0;
  std::uint64_t payload_hash = 0;
};

// What is wrong with a checkpoint, in words for a message that names the file.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Header (this flail's version, the payload's size and checksum) followed by the payload.
std::string seal_checkpoint(std::string_view payload, std::uint64_t scenario_hash, std::uint64_t step, double time);

// DIR/checkpoint.bin written as the state streams out: into DIR/checkpoint.bin.tmp through a
// small buffer, the payload hashed on its way (no copy of it in memory: a paper-scale state is
// gigabytes); finish() writes the header, fsyncs and renames. With `keep_latest` the checkpoint
// it replaces becomes DIR/checkpoint.previous.bin (renamed first; a crash between the two
// renames leaves the previous one only, which --resume falls back to); without it (the latest
// on disk is not usable) the previous one stays. The file is byte for byte
// seal_checkpoint(payload, ...). An unfinished writer removes its temporary file.
class CheckpointWriter {
 public:
  explicit CheckpointWriter(const std::filesystem::path& dir);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;
  std::ostream& stream();
  void finish(std::uint64_t scenario_hash, std::uint64_t step, double time, bool keep_latest);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Checks the header, the size and both checksums, and that the checkpoint belongs to the
// scenario with this hash; returns the header, the payload is `bytes` after it. Throws
// CheckpointError saying what is wrong (truncated, not a checkpoint, older format, damaged
// header or payload, another flail version, another scenario).
CheckpointHeader open_checkpoint(std::string_view bytes, std::uint64_t scenario_hash);

// The run folder's checkpoints: the latest, and the one before it kept for a fallback.
inline constexpr const char* latest_checkpoint_name = "checkpoint.bin";
inline constexpr const char* previous_checkpoint_name = "checkpoint.previous.bin";

// The whole file; throws CheckpointError when it cannot be read.
std::string read_checkpoint_file(const std::filesystem::path& file);

}  // namespace flail::io
