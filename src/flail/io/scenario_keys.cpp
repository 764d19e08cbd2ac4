#include "flail/io/scenario_keys.hpp"

#include "flail/plant/scenario_plant.hpp"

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
      {.name = "bonded_disk_radius_m", .member = &T::bonded_disk_radius, .range = Range::positive(), .required = true, .one_of = 1},
      {.name = "bonded_disk_scale", .member = &T::bonded_disk_scale, .range = Range::left_open(0.0, 1.0), .required = true, .one_of = 1},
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

const KeyTable<ThreshingTrack>& track_keys() {
  static const KeyTable<ThreshingTrack> keys = {
      {.name = "plant", .member = &ThreshingTrack::plant, .integers = {0, 100'000'000}},  // below threshing.feed.plants
      {.name = "label", .member = &ThreshingTrack::label},  // default: "grain 5 of plant 0", "glume 5 half 1 of plant 0"
  };
  return keys;
}

const KeyTable<ThreshingTrack>& tracked_grain_keys() {
  static const KeyTable<ThreshingTrack> keys = {
      {.name = "grain", .member = &ThreshingTrack::spikelet, .integers = {0, 10000}, .required = true},
  };
  return keys;
}

const KeyTable<ThreshingTrack>& tracked_glume_keys() {
  static const KeyTable<ThreshingTrack> keys = {
      {.name = "glume", .member = &ThreshingTrack::spikelet, .integers = {0, 10000}, .required = true},
      {.name = "half", .member = &ThreshingTrack::half, .integers = {0, 1}},
  };
  return keys;
}

const KeyTable<ContactSpec>& contact_keys() {
  using C = ContactSpec;
  auto names = [](const auto& table) {
    std::vector<std::string> out;
    for (const auto& e : table) out.emplace_back(e.name);
    return out;
  };
  static const KeyTable<C> keys = {
      {.name = "normal_model",
       .member = TextAccess<C>{[](const C& c) { return std::string(contact::model_name(contact::normal_models, c.normal_model)); },
                               [](C& c, const std::string& v) { c.normal_model = contact::find_model(contact::normal_models, v)->model; }},
       .choices = names(contact::normal_models)},
      {.name = "characteristic_velocity_m_s", .member = &C::characteristic_velocity, .range = Range::positive()},
      {.name = "rolling_model",
       .member = TextAccess<C>{[](const C& c) { return std::string(contact::model_name(contact::rolling_models, c.rolling_model)); },
                               [](C& c, const std::string& v) { c.rolling_model = contact::find_model(contact::rolling_models, v)->model; }},
       .choices = names(contact::rolling_models)},
      {.name = "rolling_damping_ratio", .member = &C::rolling_damping_ratio, .range = Range::non_negative()},
      {.name = "member_damping",
       .member = TextAccess<C>{[](const C& c) { return std::string(member_damping_name(c.member_damping)); },
                               [](C& c, const std::string& v) { c.member_damping = member_damping_from(v); }},
       .choices = {"contact_point", "body", "shared"}},
  };
  return keys;
}

const KeyTable<WallSpec>& wall_keys() {
  using W = WallSpec;
  static const KeyTable<W> keys = {
      {.name = "name", .member = &W::name},  // default: wall<k>, k its place in the list
      {.name = "type", .member = &W::type, .choices = {"plane", "box", "mesh"}},
      {.name = "material", .member = &W::material, .required = true},
  };
  return keys;
}

const KeyTable<WallSpec>& plane_wall_keys() {
  static const KeyTable<WallSpec> keys = {
      {.name = "point_m", .member = &WallSpec::point}, {.name = "normal", .member = &WallSpec::normal},  // towards the particles, not zero
  };
  return keys;
}

const KeyTable<WallSpec>& box_wall_keys() {
  static const KeyTable<WallSpec> keys = {
      {.name = "min_m", .member = &WallSpec::lower, .required = true},
      {.name = "max_m", .member = &WallSpec::upper, .required = true},  // every component > min_m's
      {.name = "mode", .member = &WallSpec::box_mode, .choices = {"container", "solid"}},
  };
  return keys;
}

const KeyTable<MeshSpec>& stl_keys() {
  static const KeyTable<MeshSpec> keys = {
      {.name = "stl", .member = &MeshSpec::stl, .required = true},
      {.name = "stl_scale", .member = &MeshSpec::stl_scale, .range = Range::positive()},
  };
  return keys;
}

const KeyTable<MeshSpec>& mesh_surface_keys() {
  static const KeyTable<MeshSpec> keys = {
      {.name = "surface_velocity_m_s", .member = &MeshSpec::surface_velocity},
  };
  return keys;
}

const KeyTable<MeshSpec>& plate_keys() {
  using M = MeshSpec;
  static const KeyTable<M> keys = {
      {.name = "centre_m", .member = &M::centre},
      {.name = "normal", .member = &M::normal},
      {.name = "length_direction", .member = &M::length_direction},
      {.name = "length_m", .member = &M::length, .range = Range::positive(), .required = true},
      {.name = "width_m", .member = &M::width, .range = Range::positive(), .required = true},
  };
  return keys;
}

const KeyTable<MeshSpec>& mesh_box_keys() {
  using M = MeshSpec;
  static const KeyTable<M> keys = {
      {.name = "centre_m", .member = &M::centre},
      {.name = "size_m", .member = &M::size, .required = true},
      {.name = "inward", .member = &M::inward},
  };
  return keys;
}

const KeyTable<MeshSpec>& round_keys() {
  using M = MeshSpec;
  static const KeyTable<M> keys = {
      {.name = "base_m", .member = &M::base},
      {.name = "axis", .member = &M::axis},
      {.name = "segments", .member = &M::segments, .integers = {3, 100000}},
  };
  return keys;
}

const KeyTable<MeshSpec>& cylinder_size_keys() {
  using M = MeshSpec;
  static const KeyTable<M> keys = {
      {.name = "radius_m", .member = &M::radius, .range = Range::positive(), .required = true},
      {.name = "length_m", .member = &M::length, .range = Range::positive(), .required = true},
  };
  return keys;
}

const KeyTable<MeshSpec>& cone_size_keys() {
  using M = MeshSpec;
  static const KeyTable<M> keys = {
      {.name = "base_radius_m", .member = &M::radius, .range = Range::non_negative(), .required = true},
      {.name = "top_radius_m", .member = &M::top_radius, .range = Range::non_negative(), .required = true},
      {.name = "height_m", .member = &M::height, .range = Range::positive(), .required = true},
  };
  return keys;
}

const KeyTable<MeshSpec>& capped_keys() {
  static const KeyTable<MeshSpec> keys = {
      {.name = "closed", .member = &MeshSpec::closed},
      {.name = "inward", .member = &MeshSpec::inward},
  };
  return keys;
}

const KeyTable<MeshSpec>& teeth_keys() {
  using M = MeshSpec;
  static const KeyTable<M> keys = {
      {.name = "tooth_columns", .member = &M::tooth_columns, .integers = {0, 1000}},
      {.name = "teeth_per_column", .member = &M::teeth_per_column, .integers = {0, 100000}},
      {.name = "tooth_axial_spacing_m", .member = &M::tooth_axial_spacing, .range = Range::positive()},
      {.name = "tooth_height_m", .member = &M::tooth_height, .range = Range::positive()},
      {.name = "tooth_width_m", .member = &M::tooth_width, .range = Range::positive()},
      {.name = "tooth_thickness_m", .member = &M::tooth_thickness, .range = Range::positive()},
      {.name = "tooth_column_stagger_m", .member = &M::tooth_column_stagger, .range = Range::non_negative()},
  };
  return keys;
}

const KeyTable<MotionSpec>& motion_time_keys() {
  static const KeyTable<MotionSpec> keys = {
      {.name = "start_s", .member = &MotionSpec::start, .range = Range::non_negative()},
      {.name = "stop_s", .member = &MotionSpec::stop, .range = Range::non_negative()},  // after start_s; inf: never stops
  };
  return keys;
}

const KeyTable<MotionSpec>& rotation_keys() {
  static const KeyTable<MotionSpec> keys = {
      {.name = "axis_point_m", .member = &MotionSpec::point}, {.name = "axis", .member = &MotionSpec::axis},  // not zero; normalised
  };
  return keys;
}

// Exactly one of the two; the writer gives rad/s.
const KeyTable<MotionSpec>& rotation_rate_keys() {
  using M = MotionSpec;
  static const KeyTable<M> keys = {
      {.name = "speed_rpm", .member = &M::angular_velocity, .range = Range::open(-1e6, 1e6), .scale = Scale::rpm, .required = true, .one_of = 1},
      {.name = "angular_velocity_rad_s", .member = &M::angular_velocity, .range = Range::open(-1e7, 1e7), .required = true, .one_of = 1},
  };
  return keys;
}

// The slope test's tilting plate: a rotation about the plate's edge.
const KeyTable<MotionSpec>& tilt_keys() {
  using M = MotionSpec;
  static const KeyTable<M> keys = {
      {.name = "edge_point_m", .member = &M::point},
      {.name = "edge_direction", .member = &M::axis},  // not zero; normalised
      {.name = "rate_deg_s", .member = &M::angular_velocity, .range = Range::open(-1e6, 1e6), .scale = Scale::degree_per_s, .required = true},
  };
  return keys;
}

const KeyTable<MotionSpec>& translation_keys() {
  static const KeyTable<MotionSpec> keys = {
      {.name = "velocity_m_s", .member = &MotionSpec::velocity, .required = true},
  };
  return keys;
}

MeshSpec mesh_defaults(const std::string& shape) {
  MeshSpec g;
  g.primitive = shape;
  if (shape == "drum") {
    g.axis = Vec3::UnitX();
    g.segments = 96;
  }
  return g;
}

const KeyTable<ParticleGroupSpec>& group_keys() {
  using G = ParticleGroupSpec;
  static const KeyTable<G> keys = {
      {.name = "name", .member = &G::name},  // default: group<k>, k its place in the list
      {.name = "material", .member = &G::material, .required = true},
      {.name = "fill", .member = &G::fill, .choices = {"lattice", "random", "list"}},
      {.name = "velocity_m_s", .member = &G::velocity},
      {.name = "angular_velocity_rad_s", .member = &G::angular_velocity},
  };
  return keys;
}

const KeyTable<ParticleGroupSpec>& lattice_keys() {
  using G = ParticleGroupSpec;
  static const KeyTable<G> keys = {
      {.name = "count", .member = &G::count, .integers = {0, 100'000'000}},
      {.name = "spacing_m", .member = &G::spacing, .range = Range::non_negative()},  // 0: 2.05 x the largest radius
      {.name = "jitter", .member = &G::jitter, .range = Range::closed(0.0, 1.0)},
  };
  return keys;
}

const KeyTable<ParticleGroupSpec>& random_fill_keys() {
  static const KeyTable<ParticleGroupSpec> keys = {
      {.name = "count", .member = &ParticleGroupSpec::count, .integers = {1, 100'000'000}, .required = true},
  };
  return keys;
}

const KeyTable<ParticleGroupSpec>& bond_radius_keys() {
  using G = ParticleGroupSpec;
  static const KeyTable<G> keys = {
      {.name = "contact_radius_m", .member = &G::contact_radius, .range = Range::positive(), .one_of = 1},
      {.name = "contact_radius_scale", .member = &G::contact_radius_scale, .range = Range::closed(1.0, 100.0), .one_of = 1},
  };
  return keys;
}

const KeyTable<SphereSpec>& sphere_keys() {
  using P = SphereSpec;
  static const KeyTable<P> keys = {
      {.name = "position_m", .member = &P::position, .required = true},
      {.name = "radius_m", .member = &P::radius, .range = Range::positive(), .required = true},
      {.name = "velocity_m_s", .member = &P::velocity},  // default: the group's
      {.name = "angular_velocity_rad_s", .member = &P::angular_velocity},  // default: the group's
  };
  return keys;
}

const KeyTable<SizeDistribution>& fixed_size_keys() {
  static const KeyTable<SizeDistribution> keys = {
      {.name = "value_m", .member = &SizeDistribution::value, .range = Range::positive(), .required = true},
  };
  return keys;
}

const KeyTable<SizeDistribution>& uniform_size_keys() {
  using D = SizeDistribution;
  static const KeyTable<D> keys = {
      {.name = "min_m", .member = &D::min, .range = Range::positive(), .required = true},
      {.name = "max_m", .member = &D::max, .range = Range::positive(), .required = true},
  };
  return keys;
}

const KeyTable<SizeDistribution>& normal_size_keys() {
  using D = SizeDistribution;
  static const KeyTable<D> keys = {
      {.name = "mean_m", .member = &D::mean, .range = Range::positive(), .required = true},
      {.name = "std_m", .member = &D::std_dev, .range = Range::non_negative(), .required = true},
  };
  return keys;
}

const KeyTable<RegionSpec>& box_region_keys() {
  static const KeyTable<RegionSpec> keys = {
      {.name = "min_m", .member = &RegionSpec::lower, .required = true},
      {.name = "max_m", .member = &RegionSpec::upper, .required = true},
  };
  return keys;
}

const KeyTable<RegionSpec>& cylinder_region_keys() {
  using R = RegionSpec;
  static const KeyTable<R> keys = {
      {.name = "base_m", .member = &R::base, .required = true},
      {.name = "axis", .member = &R::axis, .choices = {"x", "y", "z"}},
      {.name = "radius_m", .member = &R::radius, .range = Range::positive(), .required = true},
      {.name = "height_m", .member = &R::height, .range = Range::positive(), .required = true},
  };
  return keys;
}

// Exactly one of count and mass_rate_kg_s; end_s after start_s and direction not zero
// (scenario_io.cpp checks those two).
const KeyTable<FactorySpec>& factory_keys() {
  using F = FactorySpec;
  static const KeyTable<F> keys = {
      {.name = "name", .member = &F::name},  // default: factory<k>, k its place in the list
      {.name = "part", .member = &F::part, .choices = plant::template_parts()},
      {.name = "count", .member = &F::count, .integers = {1, 100'000'000}, .required = true, .one_of = 1},
      {.name = "mass_rate_kg_s", .member = &F::mass_rate, .range = Range::positive(), .required = true, .one_of = 1},
      {.name = "start_s", .member = &F::start, .range = Range::non_negative()},
      {.name = "end_s", .member = &F::end, .range = Range::positive(), .required = true},
      {.name = "velocity_m_s", .member = &F::velocity},
      {.name = "orientation", .member = &F::orientation, .choices = {"aligned", "random", "cone"}},
      {.name = "direction", .member = &F::direction},
      {.name = "cone_angle_deg", .member = &F::cone_angle_deg, .range = Range::closed(0.0, 180.0)},
      {.name = "spin", .member = &F::spin},
      {.name = "seed", .member = &F::seed, .integers = {0, UINT64_MAX >> 1}},  // 0: from the scenario seed and the factory's place
      {.name = "attempts", .member = &F::attempts, .integers = {1, 1'000'000}},
  };
  return keys;
}

const KeyTable<FactorySpec>& factory_region_keys() {
  static const KeyTable<FactorySpec> keys = {
      {.name = "min_m", .member = &FactorySpec::lower, .required = true},
      {.name = "max_m", .member = &FactorySpec::upper, .required = true},  // every component >= min_m's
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
  ThreshingTrack track;
  track.label = "<organ> <n> of plant <plant>";
  describe_keys(out, "threshing.track[]", track_keys(), track);
  describe_keys(out, "threshing.track[]", tracked_grain_keys(), track);
  track.half = 0;
  describe_keys(out, "threshing.track[]", tracked_glume_keys(), track);
  describe_keys(out, "contact", contact_keys(), ContactSpec{});
  WallSpec wall;
  wall.name = "wall<k>";  // k: the entry's place in its list, from 0
  describe_keys(out, "walls[]", wall_keys(), wall);
  describe_keys(out, "walls[type=plane]", plane_wall_keys(), WallSpec{});
  describe_keys(out, "walls[type=box]", box_wall_keys(), WallSpec{});
  describe_keys(out, "walls[type=mesh]", stl_keys(), MeshSpec{});
  describe_keys(out, "walls[type=mesh]", mesh_surface_keys(), MeshSpec{});
  describe_keys(out, "walls[].motion[]", motion_time_keys(), MotionSpec{});
  describe_keys(out, "walls[].motion[type=rotation]", rotation_keys(), MotionSpec{});
  describe_keys(out, "walls[].motion[type=rotation]", rotation_rate_keys(), MotionSpec{});
  describe_keys(out, "walls[].motion[type=tilt]", tilt_keys(), MotionSpec{});
  describe_keys(out, "walls[].motion[type=translation]", translation_keys(), MotionSpec{});
  describe_keys(out, "walls[].primitive[shape=plate]", plate_keys(), mesh_defaults("plate"));
  describe_keys(out, "walls[].primitive[shape=box]", mesh_box_keys(), mesh_defaults("box"));
  for (const char* shape : {"cylinder", "cone", "drum"}) {
    const std::string prefix = std::string("walls[].primitive[shape=") + shape + "]";
    describe_keys(out, prefix, round_keys(), mesh_defaults(shape));
    describe_keys(out, prefix, std::string(shape) == "cone" ? cone_size_keys() : cylinder_size_keys(), mesh_defaults(shape));
    describe_keys(out, prefix, std::string(shape) == "drum" ? teeth_keys() : capped_keys(), mesh_defaults(shape));
  }
  ParticleGroupSpec group;
  group.name = "group<k>";
  describe_keys(out, "particles[]", group_keys(), group);
  describe_keys(out, "particles[fill=lattice]", lattice_keys(), ParticleGroupSpec{});
  describe_keys(out, "particles[fill=random]", random_fill_keys(), ParticleGroupSpec{});
  describe_keys(out, "particles[]", bond_radius_keys(), ParticleGroupSpec{});
  describe_keys(out, "particles[fill=list].spheres[]", sphere_keys(), SphereSpec{});
  describe_keys(out, "particles[].radius[distribution=fixed]", fixed_size_keys(), SizeDistribution{});
  describe_keys(out, "particles[].radius[distribution=uniform]", uniform_size_keys(), SizeDistribution{});
  describe_keys(out, "particles[].radius[distribution=normal]", normal_size_keys(), SizeDistribution{});
  describe_keys(out, "particles[].region[type=box]", box_region_keys(), RegionSpec{});
  describe_keys(out, "particles[].region[type=cylinder]", cylinder_region_keys(), RegionSpec{});
  FactorySpec factory;
  factory.name = "factory<k>";
  describe_keys(out, "factories[]", factory_keys(), factory);
  describe_keys(out, "factories[].region", factory_region_keys(), FactorySpec{});
  return out;
}

}  // namespace flail::io
