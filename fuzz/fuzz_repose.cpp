// The angle-of-repose measurement (calib/repose.hpp). flail reads no image file: the "image"
// is the binarised side view the rig makes from the pile's particles, under the options of the
// campaign's `image:` block. So the input fuzzed is that block (pixel size, floor, height
// fractions, sectors, radial bin) and the pile (positions and radii), decoded from the bytes
// as doubles.
#include <cstring>
#include <vector>

#include "flail/calib/repose.hpp"
#include "flail/core/error.hpp"
#include "fuzz_input.hpp"

namespace {

// Doubles from the bytes, 8 at a time; 0 past the end.
class Doubles {
 public:
  Doubles(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  double next() {
    double v = 0.0;
    if (at_ + sizeof v <= size_) std::memcpy(&v, data_ + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::uint64_t next_bits() {
    std::uint64_t v = 0;
    if (at_ + sizeof v <= size_) std::memcpy(&v, data_ + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::size_t left() const { return at_ < size_ ? (size_ - at_) / sizeof(double) : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Doubles in(data, size);
  flail::calib::ReposeOptions o;
  // As the campaign reader admits them: pixel > 0, fractions in [0, 1], lower < upper,
  // 1 to 3600 sectors, radial bin >= 0.
  o.pixel_size = in.next();
  o.floor = in.next();
  o.lower_fraction = in.next();
  o.upper_fraction = in.next();
  o.sectors = static_cast<int>(in.next_bits() % 3600 + 1);
  o.radial_bin = in.next();
  if (!(o.pixel_size > 0.0) || !(o.radial_bin >= 0.0)) return 0;
  if (!(o.lower_fraction >= 0.0 && o.lower_fraction < o.upper_fraction && o.upper_fraction <= 1.0)) return 0;
  std::vector<flail::Vec3> positions;
  std::vector<double> radii;
  while (in.left() >= 4) {
    const double x = in.next(), y = in.next(), z = in.next();
    positions.emplace_back(x, y, z);
    radii.push_back(in.next());
  }
  try {
    (void)flail::calib::measure_repose(positions, radii, o);
  } catch (const flail::InputError&) {}
  return 0;
}
