#include "flail/calib/settings_keys.hpp"

namespace flail::calib {

using io::Range;
using io::Scale;

const io::KeyTable<BounceSettings>& bounce_keys() {
  using B = BounceSettings;
  static const io::KeyTable<B> keys = {
      {.name = "drop_height_mm", .member = &B::drop_height, .range = Range::positive(), .scale = Scale::milli},
      {.name = "plate_material", .member = &B::plate_material},
      {.name = "orientation", .member = &B::orientation, .choices = {"random", "aligned", "flat", "upright"}, .one_of = 1},
      // The older key: true is orientation random, false aligned.
      {.name = "random_orientation",
       .member = io::FlagAccess<B>{[](const B& b) { return b.orientation == "random"; },
                                   [](B& b, bool random) { b.orientation = random ? "random" : "aligned"; }},
       .one_of = 1},
      {.name = "drop_reference", .member = &B::drop_reference, .choices = {"lowest_point", "centre_of_mass"}},
      {.name = "release_tilt_deg", .member = &B::release_tilt, .range = Range::closed(0, 90), .scale = Scale::degree},
      {.name = "max_time_s", .member = &B::max_time, .range = Range::non_negative()},
  };
  return keys;
}

const io::KeyTable<InclineSettings>& incline_keys() {
  using I = InclineSettings;
  static const io::KeyTable<I> keys = {
      {.name = "mode", .member = &I::mode, .choices = {"tilting", "bisection"}},
      {.name = "placement", .member = &I::placement, .choices = {"longitudinal", "transverse"}},
      {.name = "yaw_deg", .member = &I::yaw, .range = Range::closed(0, 180), .scale = Scale::degree},
      {.name = "specimens", .member = &I::specimens, .integers = {1, 1000}},
      {.name = "spacing_mm", .member = &I::spacing, .range = Range::non_negative(), .scale = Scale::milli},
      {.name = "plate_length_mm", .member = &I::plate_length, .range = Range::positive(), .scale = Scale::milli},
      {.name = "plate_width_mm", .member = &I::plate_width, .range = Range::positive(), .scale = Scale::milli},
      {.name = "plate_material", .member = &I::plate_material},
      {.name = "start_angle_deg", .member = &I::start_angle, .range = Range::closed(0, 89), .scale = Scale::degree},
      {.name = "tilt_rate_deg_s", .member = &I::tilt_rate, .range = Range::positive(), .scale = Scale::degree},
      {.name = "max_angle_deg", .member = &I::max_angle, .range = Range::left_open(0, 89), .scale = Scale::degree},
      {.name = "settle_time_s", .member = &I::settle_time, .range = Range::non_negative()},
      {.name = "hold_time_s", .member = &I::hold_time, .range = Range::positive()},
      {.name = "threshold_mm", .member = &I::threshold, .range = Range::positive(), .scale = Scale::milli},
      {.name = "onset_fraction", .member = &I::onset_fraction, .range = Range::left_open(0, 1)},
      {.name = "criterion", .member = &I::criterion, .choices = {"displacement", "slip"}},
      {.name = "slip_speed_mm_s", .member = &I::slip_speed, .range = Range::positive(), .scale = Scale::milli},
      {.name = "drop_gap_mm", .member = &I::drop_gap, .range = Range::non_negative(), .scale = Scale::milli},
  };
  return keys;
}

const io::KeyTable<InclineSettings>& incline_bisection_keys() {
  using I = InclineSettings;
  static const io::KeyTable<I> keys = {
      {.name = "low_deg", .member = &I::bisection_low, .range = Range::closed(0, 89), .scale = Scale::degree},
      {.name = "high_deg", .member = &I::bisection_high, .range = Range::left_open(0, 89), .scale = Scale::degree},
      {.name = "tolerance_deg", .member = &I::bisection_tolerance, .range = Range::positive(), .scale = Scale::degree},
  };
  return keys;
}

const io::KeyTable<AccumulationSettings>& accumulation_keys() {
  using A = AccumulationSettings;
  static const io::KeyTable<A> keys = {
      {.name = "method", .member = &A::method, .choices = {"cylinder", "funnel"}},
      {.name = "specimens", .member = &A::specimens, .integers = {1, 10000000}},
      {.name = "cylinder_radius_mm", .member = &A::cylinder_radius, .range = Range::positive(), .scale = Scale::milli},
      {.name = "cylinder_height_mm", .member = &A::cylinder_height, .range = Range::positive(), .scale = Scale::milli},
      {.name = "cylinder_segments", .member = &A::cylinder_segments, .integers = {8, 1024}},
      {.name = "floor_material", .member = &A::floor_material},
      {.name = "cylinder_material", .member = &A::cylinder_material},
      {.name = "fill_spacing_mm", .member = &A::fill_spacing, .range = Range::non_negative(), .scale = Scale::milli},
      {.name = "fill", .member = &A::fill, .choices = {"bounding", "members"}},
      {.name = "fill_gap_mm", .member = &A::fill_gap, .range = Range::non_negative(), .scale = Scale::milli},
      {.name = "settle_time_s", .member = &A::settle_time, .range = Range::non_negative()},
      {.name = "lift_speed_mm_s", .member = &A::lift_speed, .range = Range::positive(), .scale = Scale::milli},
      {.name = "rest_time_s", .member = &A::rest_time, .range = Range::non_negative()},
      {.name = "phases", .member = &A::phases, .choices = {"adaptive", "fixed"}},
      {.name = "rest_speed_mm_s", .member = &A::rest_speed, .range = Range::positive(), .scale = Scale::milli},
      {.name = "rest_hold_s", .member = &A::rest_hold, .range = Range::non_negative()},
      {.name = "lift_clearance_mm", .member = &A::lift_clearance, .range = Range::non_negative(), .scale = Scale::milli},
      {.name = "max_carried_fraction", .member = &A::max_carried_fraction, .range = Range::closed(0.0, 1.0)},
      {.name = "funnel_outlet_radius_mm", .member = &A::funnel_outlet_radius, .range = Range::positive(), .scale = Scale::milli},
      {.name = "funnel_top_radius_mm", .member = &A::funnel_top_radius, .range = Range::positive(), .scale = Scale::milli},
      {.name = "funnel_height_mm", .member = &A::funnel_height, .range = Range::positive(), .scale = Scale::milli},
      {.name = "outlet_height_mm", .member = &A::outlet_height, .range = Range::positive(), .scale = Scale::milli},
      {.name = "discharge_time_s", .member = &A::discharge_time, .range = Range::non_negative()},
  };
  return keys;
}

const io::KeyTable<ReposeOptions>& accumulation_image_keys() {
  using R = ReposeOptions;
  static const io::KeyTable<R> keys = {
      {.name = "pixel_mm", .member = &R::pixel_size, .range = Range::positive(), .scale = Scale::milli},
      {.name = "lower_fraction", .member = &R::lower_fraction, .range = Range::closed(0, 1)},
      {.name = "upper_fraction", .member = &R::upper_fraction, .range = Range::closed(0, 1)},
      {.name = "sectors", .member = &R::sectors, .integers = {1, 3600}},
      {.name = "radial_bin_mm", .member = &R::radial_bin, .range = Range::non_negative(), .scale = Scale::milli},
  };
  return keys;
}

const io::KeyTable<ThreshingSettings>& threshing_settings_keys() {
  using T = ThreshingSettings;
  static const io::KeyTable<T> keys = {
      {.name = "duration_s", .member = &T::duration, .range = Range::non_negative()},
      {.name = "plants", .member = &T::plants, .integers = {0, 1000000}},
      {.name = "drum_speed_rpm", .member = &T::drum_speed_rpm, .range = Range::non_negative(), .default_text = "the scenario's"},
      {.name = "time_step_s", .member = &T::time_step, .range = Range::non_negative()},
      {.name = "output_interval_s", .member = &T::output_interval, .range = Range::non_negative()},
      {.name = "vtk", .member = &T::vtk},
      {.name = "threads", .member = &T::threads, .integers = {0, 1024}},
  };
  return keys;
}

// Plant parts (glume_with_grain, half_glume, grain) take fidelity and spikelet; the proxies
// (sphere, block, cylinder) material and radius_mm, a block count_x and count_y, a cylinder spheres.
const io::KeyTable<SpecimenSpec>& specimen_keys() {
  using S = SpecimenSpec;
  static const io::KeyTable<S> keys = {
      {.name = "kind", .member = &S::kind, .choices = {"glume_with_grain", "half_glume", "grain", "sphere", "block", "cylinder"}},
      {.name = "fidelity", .member = &S::fidelity, .choices = {"full", "medium", "coarse"}},
      {.name = "spikelet", .member = &S::spikelet, .integers = {0, 27}},
      {.name = "material", .member = &S::material},
      {.name = "radius_mm", .member = &S::radius, .range = Range::positive(), .scale = io::Scale::milli},
      {.name = "count_x", .member = &S::count_x, .integers = {1, 100}},
      {.name = "count_y", .member = &S::count_y, .integers = {1, 100}},
      {.name = "spheres", .member = &S::spheres, .integers = {1, 1000}},
  };
  return keys;
}

const io::KeyTable<RigPhysics>& campaign_time_keys() {
  using P = RigPhysics;
  static const io::KeyTable<P> keys = {
      {.name = "rayleigh_fraction", .member = &P::rayleigh_fraction, .range = Range::left_open(0, 1)},
      {.name = "time_step_s", .member = &P::time_step, .range = Range::non_negative()},
  };
  return keys;
}

const io::KeyTable<RigPhysics>& campaign_divergence_keys() {
  using P = RigPhysics;
  static const io::KeyTable<P> keys = {
      {.name = "max_overlap_fraction", .member = &P::max_overlap_fraction, .range = Range::left_open(0, 2)},
  };
  return keys;
}

std::vector<io::KeyInfo> campaign_keys() {
  std::vector<io::KeyInfo> out;
  const RigSpec r;
  io::describe_keys(out, "campaign (bounce): settings", bounce_keys(), r.bounce);
  io::describe_keys(out, "campaign (incline): settings", incline_keys(), r.incline);
  io::describe_keys(out, "campaign (incline): settings.bisection", incline_bisection_keys(), r.incline);
  io::describe_keys(out, "campaign (accumulation): settings", accumulation_keys(), r.accumulation);
  io::describe_keys(out, "campaign (accumulation): settings.image", accumulation_image_keys(), r.accumulation.image);
  io::describe_keys(out, "campaign (threshing): settings", threshing_settings_keys(), r.threshing);
  io::describe_keys(out, "campaign: specimen", specimen_keys(), SpecimenSpec{});
  io::describe_keys(out, "campaign: time", campaign_time_keys(), r.physics);
  io::describe_keys(out, "campaign: divergence", campaign_divergence_keys(), r.physics);
  return out;
}

}  // namespace flail::calib
