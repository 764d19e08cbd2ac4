#include "flail/output/checkpoint_file.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <streambuf>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <xxhash.h>

#include "flail/core/version.hpp"

namespace fs = std::filesystem;

namespace flail::io {

static_assert(std::endian::native == std::endian::little, "checkpoints are little-endian");

namespace {

constexpr std::string_view magic = "FLAILCKP";
// Version 2 and older: a bare uint64 magic ("FLCHOKT1" in the file), no header, no checksum.
constexpr std::string_view old_magic = "FLCHOKT1";
constexpr std::size_t version_bytes = 16;
constexpr std::size_t header_hash_offset = 72;

template <class T>
void put(std::string& out, std::size_t offset, const T& value) {
  std::memcpy(out.data() + offset, &value, sizeof(T));
}

template <class T>
T get(std::string_view in, std::size_t offset) {
  T value;
  std::memcpy(&value, in.data() + offset, sizeof(T));
  return value;
}

std::string hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

}  // namespace

std::uint64_t content_hash(std::string_view bytes) { return XXH3_64bits(bytes.data(), bytes.size()); }

namespace {

// The header of a payload of `size` bytes with hash `hash`, into out[0, checkpoint_header_bytes).
void write_header(char* out, std::uint64_t size, std::uint64_t hash, std::uint64_t scenario_hash, std::uint64_t step, double time) {
  std::string h(checkpoint_header_bytes, '\0');
  h.replace(0, magic.size(), magic);
  put(h, 8, checkpoint_format_version);
  put(h, 12, static_cast<std::uint32_t>(checkpoint_header_bytes));
  const std::string_view version = flail_version;
  h.replace(16, std::min(version.size(), version_bytes - 1), version.substr(0, version_bytes - 1));
  put(h, 32, scenario_hash);
  put(h, 40, step);
  put(h, 48, time);
  put(h, 56, size);
  put(h, 64, hash);
  put(h, header_hash_offset, content_hash(std::string_view(h).substr(0, header_hash_offset)));
  std::memcpy(out, h.data(), checkpoint_header_bytes);
}

}  // namespace

// The payload goes to the temporary file through a 1 MiB buffer and into the hash on its way.
struct CheckpointWriter::Impl : std::streambuf {
  fs::path dir, tmp;
  int fd = -1;
  XXH3_state_t* hash = XXH3_createState();
  std::uint64_t size = 0;
  std::vector<char> buffer = std::vector<char>(1 << 20);
  std::ostream out{this};

  void write_all(const char* data, std::size_t n) {
    while (n > 0) {
      const ssize_t w = ::write(fd, data, n);
      if (w < 0) throw std::runtime_error(fmt::format("cannot write {}: {}", tmp.string(), std::strerror(errno)));
      data += w;
      n -= static_cast<std::size_t>(w);
    }
  }
  bool drain() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    XXH3_64bits_update(hash, pbase(), n);
    size += n;
    write_all(pbase(), n);
    setp(buffer.data(), buffer.data() + buffer.size());
    return true;
  }
  int_type overflow(int_type c) override {
    drain();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }
  void start() { setp(buffer.data(), buffer.data() + buffer.size()); }
};

CheckpointWriter::CheckpointWriter(const fs::path& dir) : impl_(std::make_unique<Impl>()) {
  impl_->dir = dir;
  impl_->tmp = dir / (std::string(latest_checkpoint_name) + ".tmp");
  impl_->fd = ::open(impl_->tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (impl_->fd < 0) throw std::runtime_error(fmt::format("cannot write {}: {}", impl_->tmp.string(), std::strerror(errno)));
  XXH3_64bits_reset(impl_->hash);
  const std::string room(checkpoint_header_bytes, '\0');  // the header, once the payload is known
  impl_->write_all(room.data(), room.size());
  impl_->start();
}

CheckpointWriter::~CheckpointWriter() {
  if (impl_->fd >= 0) {  // not finished: leave no half-written file behind
    ::close(impl_->fd);
    std::error_code ec;
    fs::remove(impl_->tmp, ec);
  }
  XXH3_freeState(impl_->hash);
}

std::ostream& CheckpointWriter::stream() { return impl_->out; }

void CheckpointWriter::finish(std::uint64_t scenario_hash, std::uint64_t step, double time, bool keep_latest) {
  Impl& w = *impl_;
  w.out.flush();
  if (!w.out) throw std::runtime_error(fmt::format("cannot write {}", w.tmp.string()));
  std::string header(checkpoint_header_bytes, '\0');
  write_header(header.data(), w.size, XXH3_64bits_digest(w.hash), scenario_hash, step, time);
  if (::pwrite(w.fd, header.data(), header.size(), 0) != static_cast<ssize_t>(header.size()))
    throw std::runtime_error(fmt::format("cannot write {}: {}", w.tmp.string(), std::strerror(errno)));
  ::fsync(w.fd);
  ::close(w.fd);
  w.fd = -1;
  const fs::path latest = w.dir / latest_checkpoint_name;
  if (keep_latest && fs::exists(latest)) fs::rename(latest, w.dir / previous_checkpoint_name);
  fs::rename(w.tmp, latest);
}

std::string seal_checkpoint(std::string_view payload, std::uint64_t scenario_hash, std::uint64_t step, double time) {
  std::string out(checkpoint_header_bytes, '\0');
  write_header(out.data(), payload.size(), content_hash(payload), scenario_hash, step, time);
  out.append(payload);
  return out;
}

CheckpointHeader open_checkpoint(std::string_view bytes, std::uint64_t scenario_hash) {
  if (bytes.substr(0, old_magic.size()) == old_magic) {
    throw CheckpointError(
        "it was written by an older flail (checkpoint format 2, without header or checksum); this flail "
        "reads format 3 only: start the run again");
  }
  if (bytes.size() < checkpoint_header_bytes) {
    const std::size_t k = std::min(bytes.size(), magic.size());
    if (k > 0 && bytes.substr(0, k) == magic.substr(0, k)) {
      throw CheckpointError(fmt::format("it is truncated: {} bytes, shorter than the {}-byte header", bytes.size(), checkpoint_header_bytes));
    }
    throw CheckpointError(fmt::format("it is not a flail checkpoint ({} bytes, no '{}' header)", bytes.size(), magic));
  }
  if (bytes.substr(0, magic.size()) != magic) throw CheckpointError(fmt::format("it is not a flail checkpoint (no '{}' header)", magic));
  if (get<std::uint64_t>(bytes, header_hash_offset) != content_hash(bytes.substr(0, header_hash_offset))) {
    throw CheckpointError("its header is damaged (header checksum mismatch)");
  }
  CheckpointHeader h;
  h.format_version = get<std::uint32_t>(bytes, 8);
  if (h.format_version != checkpoint_format_version || get<std::uint32_t>(bytes, 12) != checkpoint_header_bytes) {
    throw CheckpointError(
        fmt::format("it has checkpoint format version {}; this flail reads version {}", h.format_version, checkpoint_format_version));
  }
  const std::string_view version = bytes.substr(16, version_bytes);
  h.flail_version = std::string(version.substr(0, version.find('\0')));
  h.scenario_hash = get<std::uint64_t>(bytes, 32);
  h.step = get<std::uint64_t>(bytes, 40);
  h.time = get<double>(bytes, 48);
  h.payload_size = get<std::uint64_t>(bytes, 56);
  h.payload_hash = get<std::uint64_t>(bytes, 64);
  const std::uint64_t held = bytes.size() - checkpoint_header_bytes;
  if (held < h.payload_size) {
    throw CheckpointError(fmt::format("it is truncated: the header announces {} bytes of state, the file holds {}", h.payload_size, held));
  }
  if (held > h.payload_size) {
    throw CheckpointError(fmt::format("it has {} bytes more than the header announces (appended to?)", held - h.payload_size));
  }
  const std::uint64_t actual = content_hash(bytes.substr(checkpoint_header_bytes));
  if (actual != h.payload_hash) {
    throw CheckpointError(fmt::format("its state is damaged (checksum {} in the header, {} over the {} bytes of state)", hex(h.payload_hash),
                                      hex(actual), h.payload_size));
  }
  if (h.flail_version != flail_version) {
    throw CheckpointError(fmt::format("it was written by flail {}; this is flail {}", h.flail_version, flail_version));
  }
  if (h.scenario_hash != scenario_hash) {
    throw CheckpointError("it was written for another scenario than the folder's scenario.resolved.yaml (from another run?)");
  }
  return h;
}

std::string read_checkpoint_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("it cannot be opened: {}", std::strerror(errno)));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw CheckpointError("it cannot be read");
  return bytes;
}

}  // namespace flail::io
