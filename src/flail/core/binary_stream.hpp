#pragma once
// Little helpers to write and read plain data and vectors of plain data to a binary stream
// (checkpoints). Reads check the stream and throw on a short or corrupt file; a count read
// from the stream is checked against the bytes that remain before anything is allocated, so
// a damaged count can neither allocate gigabytes nor loop for long. The stream must be
// seekable (checkpoints are read from memory, see checkpoint_file.hpp).
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "flail/core/types.hpp"

namespace flail::io {

// Types written as raw bytes: trivially copyable ones, and Eigen's fixed 3-vectors (three
// doubles, no padding, but with a user-declared copy constructor).
template <class T>
inline constexpr bool raw_bytes = std::is_trivially_copyable_v<T> || std::is_same_v<T, Vec3> || std::is_same_v<T, Eigen::Vector4d>;

template <class T>
void write_pod(std::ostream& out, const T& value) {
  static_assert(raw_bytes<T>);
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <class T>
void read_pod(std::istream& in, T& value) {
  static_assert(raw_bytes<T>);
  in.read(reinterpret_cast<char*>(&value), sizeof(T));
  if (!in) throw std::runtime_error("checkpoint is truncated");
}

// Bytes left to read in a seekable stream.
inline std::uint64_t remaining_bytes(std::istream& in) {
  const std::istream::pos_type here = in.tellg();
  if (here == std::istream::pos_type(-1)) throw std::runtime_error("checkpoint stream is not seekable");
  in.seekg(0, std::ios::end);
  const std::istream::pos_type end = in.tellg();
  in.seekg(here);
  return static_cast<std::uint64_t>(end - here);
}

// A count of items that take at least `bytes_per_item` bytes each in the stream: refused
// when the stream cannot hold that many (a damaged count), before the caller allocates.
inline std::uint64_t read_count(std::istream& in, std::uint64_t bytes_per_item, const char* what) {
  std::uint64_t n = 0;
  read_pod(in, n);
  if (bytes_per_item > 0 && n > remaining_bytes(in) / bytes_per_item) {
    throw std::runtime_error(std::string("checkpoint is damaged (") + what + " count " + std::to_string(n) + " exceeds the bytes that remain)");
  }
  return n;
}

template <class T>
void write_vector(std::ostream& out, const std::vector<T>& v) {
  static_assert(raw_bytes<T>);
  write_pod(out, static_cast<std::uint64_t>(v.size()));
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T>
void read_vector(std::istream& in, std::vector<T>& v) {
  static_assert(raw_bytes<T>);
  const std::uint64_t n = read_count(in, sizeof(T), "array");
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!in) throw std::runtime_error("checkpoint is truncated");
}

inline void write_string(std::ostream& out, const std::string& s) {
  write_pod(out, static_cast<std::uint64_t>(s.size()));
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

inline void read_string(std::istream& in, std::string& s) {
  const std::uint64_t n = read_count(in, 1, "string");
  s.resize(n);
  in.read(s.data(), static_cast<std::streamsize>(n));
  if (!in) throw std::runtime_error("checkpoint is truncated");
}

// The two directions of a component's one serialise routine (a checkpoint's state written
// once, not as a mirrored write/read pair):
//
//   template <class Archive, class Self> static void serialise(Archive& a, Self& self) {
//     a(self.time_);                      // a plain value or a vector of plain values
//     a.flag(self.ready_);                // a bool, as one byte
//     if constexpr (Archive::reading) { /* checks and derived state after a read */ }
//   }
//
// StateWriter writes what it is given (Self is const); StateReader reads into it. A value a
// routine writes from a local (a count, a magic number) it reads back into that local, so the
// same line both writes and reads it; the routine then checks it when reading.
template <class T>
inline constexpr bool is_vector = false;
template <class T, class A>
inline constexpr bool is_vector<std::vector<T, A>> = true;

class StateWriter {
 public:
  static constexpr bool reading = false;
  explicit StateWriter(std::ostream& out) : out_(out) {}
  template <class T>
  void operator()(const T& value) {
    if constexpr (is_vector<T>) {
      write_vector(out_, value);
    } else {
      write_pod(out_, value);
    }
  }
  void flag(bool value) { write_pod(out_, static_cast<std::uint8_t>(value)); }

 private:
  std::ostream& out_;
};

class StateReader {
 public:
  static constexpr bool reading = true;
  explicit StateReader(std::istream& in) : in_(in) {}
  template <class T>
  void operator()(T& value) {
    if constexpr (is_vector<T>) {
      read_vector(in_, value);
    } else {
      read_pod(in_, value);
    }
  }
  void flag(bool& value) {
    std::uint8_t byte = 0;
    read_pod(in_, byte);
    value = byte != 0;
  }

 private:
  std::istream& in_;
};

}  // namespace flail::io
