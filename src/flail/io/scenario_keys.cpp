#include "flail/io/scenario_keys.hpp"

namespace flail::io {

using Sim = SimulationSpec;
using Dev = ThreshingSpec;

const KeyTable<Sim>& time_keys() {
  static const KeyTable<Sim> keys = {
      {.name = "duration_s", .member = &Sim::duration, .range = Range::positive()},
      {.name = "time_step_s", .member = &Sim::time_step, .range = Range::non_negative()},
      {.name = "rayleigh_fraction", .member = &Sim::rayleigh_fraction, .range = Range::left_open(0.0, 10.0)},
      {.name = "force_time_step", .member = &Sim::force_time_step},
  };
  return keys;
}

const KeyTable<Sim>& neighbour_keys() {
  static const KeyTable<Sim> keys = {
      {.name = "skin_m", .member = &Sim::skin, .range = Range::non_negative()},
      {.name = "prune_fraction", .member = &Sim::prune_fraction, .range = Range::closed(0.0, 1.0)},
  };
  return keys;
}

const KeyTable<Sim>& output_keys() {
  static const KeyTable<Sim> keys = {
      {.name = "vtk", .member = &Sim::write_vtk},
      {.name = "progress_interval_s", .member = &Sim::progress_interval, .range = Range::positive()},
      {.name = "checkpoint_every", .member = &Sim::checkpoint_every, .integers = {0, 1'000'000'000}},
  };
  return keys;
}

const KeyTable<Sim>& divergence_keys() {
  static const KeyTable<Sim> keys = {
      {.name = "max_overlap_fraction", .member = &Sim::max_overlap_fraction, .range = Range::left_open(0.0, 2.0)},
  };
  return keys;
}

const KeyTable<BondsSpec>& bonds_keys() {
  using B = BondsSpec;
  static const KeyTable<B> keys = {
      {.name = "formation_time_s", .member = &B::formation_time, .range = Range::non_negative()},
      {.name = "time_step_fraction", .member = &B::time_step_fraction, .range = Range::left_open(0.0, 1.0)},
      {.name = "contact_while_bonded", .member = &B::contact_while_bonded},
      {.name = "breakable", .member = &B::breakable},
  };
  return keys;
}

// Plant organ materials may leave the density out (0): the plant builder's sphere density,
// which keeps each organ's mass, is used; their stiffness can be overridden.
const KeyTable<Material>& material_keys() {
  static const KeyTable<Material> keys = {
      {.name = "name", .member = &Material::name, .required = true},
      {.name = "density_kg_m3", .member = &Material::density, .range = Range::positive()},
      {.name = "poisson_ratio", .member = &Material::poisson_ratio, .range = Range::open(-1.0, 0.5), .required = true},
      {.name = "shear_modulus_pa", .member = &Material::shear_modulus, .range = Range::positive(), .required = true},
  };
  return keys;
}

const KeyTable<Interaction>& interaction_keys() {
  static const KeyTable<Interaction> keys = {
      {.name = "restitution", .member = &Interaction::restitution, .range = Range::left_open(0.0, 1.0), .required = true},
      {.name = "static_friction", .member = &Interaction::static_friction, .range = Range::non_negative(), .required = true},
      {.name = "rolling_friction", .member = &Interaction::rolling_friction, .range = Range::non_negative()},
  };
  return keys;
}

// Exactly one of bonded_disk_radius_m and bonded_disk_scale (scenario_io.cpp checks it).
const KeyTable<bond::BondType>& bond_type_keys() {
  using T = bond::BondType;
  static const KeyTable<T> keys = {
      {.name = "name", .member = &T::name, .required = true},
      {.name = "normal_stiffness_per_area_n_m3", .member = &T::normal_stiffness_per_area, .range = Range::positive(), .required = true},
      {.name = "shear_stiffness_per_area_n_m3", .member = &T::shear_stiffness_per_area, .range = Range::positive(), .required = true},
      {.name = "critical_normal_stress_pa",
       .member = &T::critical_normal_stress,
       .range = Range::non_negative(),
       .required = true},  // 0: breaks at once
      {.name = "critical_shear_stress_pa", .member = &T::critical_shear_stress, .range = Range::non_negative(), .required = true},
      {.name = "bonded_disk_radius_m", .member = &T::bonded_disk_radius, .range = Range::positive()},
      {.name = "bonded_disk_scale", .member = &T::bonded_disk_scale, .range = Range::left_open(0.0, 1.0)},
      {.name = "damping_ratio", .member = &T::damping_ratio, .range = Range::closed(0.0, 1.0)},
  };
  return keys;
}

const KeyTable<PlantSpec>& plant_entry_keys() {
  static const KeyTable<PlantSpec> keys = {
      {.name = "count", .member = &PlantSpec::count, .integers = {1, 1'000'000}},
      {.name = "origin_m", .member = &PlantSpec::origin},
      {.name = "spacing_m", .member = &PlantSpec::spacing},
      {.name = "velocity_m_s", .member = &PlantSpec::velocity},
  };
  return keys;
}

const KeyTable<Dev>& threshing_keys() {
  static const KeyTable<Dev> keys = {
      {.name = "material", .member = &Dev::material},
      {.name = "stl_scale", .member = &Dev::stl_scale, .range = Range::positive()},
      {.name = "track_interval_s", .member = &Dev::track_interval, .range = Range::non_negative()},
      {.name = "stop_when_clear", .member = &Dev::stop_when_clear},
  };
  return keys;
}

const KeyTable<Dev>& drum_keys() {
  static const KeyTable<Dev> keys = {
      {.name = "tip_diameter_m", .member = &Dev::tip_diameter, .range = Range::positive()},
      {.name = "length_m", .member = &Dev::length, .range = Range::positive()},
      {.name = "speed_rpm", .member = &Dev::speed_rpm, .range = Range::non_negative()},
      {.name = "tooth_columns", .member = &Dev::tooth_columns, .integers = {0, 1000}},
      {.name = "teeth_per_column", .member = &Dev::teeth_per_column, .integers = {0, 1000}},
      {.name = "tooth_height_m", .member = &Dev::tooth_height, .range = Range::positive()},
      {.name = "tooth_width_m", .member = &Dev::tooth_width, .range = Range::positive()},
      {.name = "tooth_thickness_m", .member = &Dev::tooth_thickness, .range = Range::positive()},
      {.name = "tooth_axial_spacing_m", .member = &Dev::tooth_axial_spacing, .range = Range::positive()},
      {.name = "tooth_column_stagger_m", .member = &Dev::tooth_column_stagger, .range = Range::non_negative()},
      {.name = "segments", .member = &Dev::drum_segments, .integers = {8, 100000}},
  };
  return keys;
}

const KeyTable<Dev>& concave_keys() {
  static const KeyTable<Dev> keys = {
      {.name = "clearance_m", .member = &Dev::concave_clearance, .range = Range::positive()},
      {.name = "start_deg", .member = &Dev::concave_start_deg, .range = Range::open(180.0, 270.0)},
      {.name = "wrap_deg", .member = &Dev::concave_wrap_deg, .range = Range::open(0.0, 180.0)},
      {.name = "bar_width_m", .member = &Dev::bar_width, .range = Range::positive()},
      {.name = "bar_depth_m", .member = &Dev::bar_depth, .range = Range::positive()},
      {.name = "bar_gap_m", .member = &Dev::bar_gap, .range = Range::positive()},
      {.name = "wire_thickness_m", .member = &Dev::wire_thickness, .range = Range::positive()},
      {.name = "wire_pitch_m", .member = &Dev::wire_pitch, .range = Range::positive()},
  };
  return keys;
}

const KeyTable<Dev>& cover_keys() {
  static const KeyTable<Dev> keys = {
      {.name = "clearance_m", .member = &Dev::cover_clearance, .range = Range::positive()},
      {.name = "start_deg", .member = &Dev::cover_start_deg, .range = Range::closed(0.0, 180.0)},
      {.name = "end_deg", .member = &Dev::cover_end_deg, .range = Range::closed(0.0, 270.0)},
  };
  return keys;
}

const KeyTable<Dev>& chute_keys() {
  static const KeyTable<Dev> keys = {
      {.name = "length_m", .member = &Dev::chute_length, .range = Range::positive()},
  };
  return keys;
}

const KeyTable<Dev>& receiver_keys() {
  static const KeyTable<Dev> keys = {
      {.name = "bins", .member = &Dev::bins, .integers = {1, 1000}},
      {.name = "depth_m", .member = &Dev::receiver_depth, .range = Range::positive()},
  };
  return keys;
}

const KeyTable<Dev>& feed_keys() {
  static const KeyTable<Dev> keys = {
      {.name = "plants", .member = &Dev::plants, .integers = {1, 100'000'000}},
      {.name = "feed_rate_kg_s", .member = &Dev::feed_rate, .range = Range::positive()},
      {.name = "speed_m_s", .member = &Dev::feed_speed, .range = Range::non_negative()},
      {.name = "start_s", .member = &Dev::feed_start, .range = Range::non_negative()},
      {.name = "orientation", .member = &Dev::orientation, .choices = {"aligned", "cone"}},
      {.name = "cone_angle_deg", .member = &Dev::cone_angle_deg, .range = Range::closed(0.0, 90.0)},
  };
  return keys;
}

std::vector<KeyInfo> scenario_keys() {
  std::vector<KeyInfo> out;
  const Sim sim;
  describe_keys(out, "time", time_keys(), sim);
  describe_keys(out, "neighbour", neighbour_keys(), sim);
  describe_keys(out, "output", output_keys(), sim);
  describe_keys(out, "divergence", divergence_keys(), sim);
  describe_keys(out, "bonds", bonds_keys(), BondsSpec{});
  describe_keys(out, "materials[]", material_keys(), Material{});
  describe_keys(out, "interactions[]", interaction_keys(), Interaction{});
  describe_keys(out, "bond_types[]", bond_type_keys(), bond::BondType{});
  describe_keys(out, "plants[]", plant_entry_keys(), PlantSpec{});
  const Dev dev;
  describe_keys(out, "threshing", threshing_keys(), dev);
  describe_keys(out, "threshing.drum", drum_keys(), dev);
  describe_keys(out, "threshing.concave", concave_keys(), dev);
  describe_keys(out, "threshing.cover", cover_keys(), dev);
  describe_keys(out, "threshing.chute", chute_keys(), dev);
  describe_keys(out, "threshing.receiver", receiver_keys(), dev);
  describe_keys(out, "threshing.feed", feed_keys(), dev);
  return out;
}

}  // namespace flail::io
