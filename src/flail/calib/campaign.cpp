#include "flail/calib/campaign.hpp"
#include "flail/calib/settings_keys.hpp"
#include "flail/calib/text_util.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/io/scenario_keys.hpp"
#include "flail/io/yaml_reader.hpp"

namespace flail::calib {

namespace {

using io::Range;
using io::YamlMap;

const std::vector<std::string> interaction_parameters = {"restitution", "static_friction", "rolling_friction"};
const std::vector<std::string> material_parameters = {"density_kg_m3", "shear_modulus_pa", "poisson_ratio"};
const std::vector<std::string> threshing_parameters = {"bond_critical_stress_pa", "drum_speed_rpm"};

bool contains(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// Shortest decimal with 12 significant digits (levels computed from a range).
double round12(double v) { return std::stod(fmt::format("{:.12g}", v)); }

Range parameter_range(const std::string& p) {
  if (p == "restitution") return Range::left_open(0.0, 1.0);
  if (p == "poisson_ratio") return Range::open(-1.0, 0.5);
  if (p == "density_kg_m3" || p == "shear_modulus_pa") return Range::positive();
  return Range::non_negative();
}

SpecimenSpec read_specimen(const YamlMap& m) {
  SpecimenSpec s;
  io::read_keys(m, specimen_keys(), s);
  m.reject_unknown_keys();
  return s;
}

// `base`: the threshing rig's scenario as read (materials, bond types, drum speed).
// The rig's settings: the keys of its table (settings_keys.cpp), then what depends on others.
void read_settings(const YamlMap& m, RigSpec& r, std::optional<Scenario>& base) {
  if (r.rig == "threshing") {
    ThreshingSettings& t = r.threshing;
    std::filesystem::path path(m.text("scenario"));
    if (path.is_relative()) path = std::filesystem::path(m.file()).parent_path() / path;  // relative to the campaign file
    t.scenario = std::filesystem::absolute(path).lexically_normal().string();
    if (!std::filesystem::is_regular_file(t.scenario)) m.fail("scenario", fmt::format("cannot read the threshing scenario {}", t.scenario));
    io::read_keys(m, threshing_settings_keys(), t);
    try {
      t.scenario_text = read_text(t.scenario);
      base = io::read_scenario_string(t.scenario_text, t.scenario);
    } catch (const InputError& e) {
      m.fail("scenario", e.what());
    }
    if (!base->threshing.enabled) m.fail("scenario", fmt::format("{} has no `threshing` block (docs/threshing.md)", t.scenario));
  } else if (r.rig == "bounce") {
    BounceSettings& b = r.bounce;
    io::read_keys(m, bounce_keys(), b);
  } else if (r.rig == "incline") {
    InclineSettings& in = r.incline;
    io::read_keys(m, incline_keys(), in);
    const YamlMap b = m.map("bisection");
    io::read_keys(b, incline_bisection_keys(), in);
    if (in.bisection_low >= in.bisection_high) b.fail("high_deg", "must be above low_deg");
    b.reject_unknown_keys();
    if (in.start_angle >= in.max_angle) m.fail("max_angle_deg", "must be above start_angle_deg");
  } else {  // accumulation
    AccumulationSettings& a = r.accumulation;
    io::read_keys(m, accumulation_keys(), a);
    if (a.method == "funnel" && a.funnel_top_radius <= a.funnel_outlet_radius)
      m.fail("funnel_top_radius_mm", "must be above funnel_outlet_radius_mm");
    const YamlMap im = m.map("image");
    io::read_keys(im, accumulation_image_keys(), a.image);
    if (a.image.lower_fraction >= a.image.upper_fraction) im.fail("upper_fraction", "must be above lower_fraction");
    im.reject_unknown_keys();
  }
  m.reject_unknown_keys();
}

std::string pair_name(const std::string& a, const std::string& b) { return a + "-" + b; }

void read_design(const YamlMap& m, Campaign& c) {
  DesignSpec& d = c.design;
  const std::size_t k = c.factors.size();
  d.type = m.choice("type", "levels", {"levels", "steepest_ascent", "ccd", "points"});
  if (d.type == "levels") {
    if (k != 1) m.fail("type", fmt::format("a single-factor sweep needs exactly one factor (the campaign has {})", k));
    std::vector<double> levels = m.list_of_numbers("levels", Range{});
    if (levels.empty()) {
      if (!m.has("from")) m.fail("levels", "required: a list of levels, or from/to with step or points");
      const double from = m.number("from", Range{}), to = m.number("to", Range{});
      if (to < from) m.fail("to", "must not be below from");
      if (m.has("step") == m.has("points")) m.fail("step", "give exactly one of step (linear) and points (with spacing: linear | log)");
      if (m.has("step")) {
        const double step = m.number("step", Range::positive());
        const auto n = static_cast<int>(std::floor((to - from) / step + 1e-9));
        // Each level computed from the start (no accumulated rounding), rounded to 12 digits.
        for (int i = 0; i <= n; ++i) levels.push_back(std::round((from + i * step) * 1e12) / 1e12);
      } else {
        const auto n = static_cast<int>(m.integer("points", 5, 2, 1000));
        const bool log = m.choice("spacing", "linear", {"linear", "log"}) == "log";
        if (log && !(from > 0.0)) m.fail("from", "must be > 0 for spacing: log");
        for (int i = 0; i < n; ++i) {
          const double t = static_cast<double>(i) / (n - 1);
          levels.push_back(round12(log ? from * std::pow(to / from, t) : from + t * (to - from)));
        }
      }
    }
    if (levels.size() < 2) m.fail("levels", "need at least two levels");
    for (std::size_t i = 0; i < levels.size(); ++i) d.points.push_back({std::to_string(i + 1), {levels[i]}, {}});
  } else if (d.type == "steepest_ascent") {
    const std::vector<double> start = m.list_of_numbers("start", Range{}), step = m.list_of_numbers("step", Range{});
    if (start.size() != k) m.fail("start", fmt::format("expected {} values (one per factor), got {}", k, start.size()));
    if (step.size() != k) m.fail("step", fmt::format("expected {} values (one per factor), got {}", k, step.size()));
    const auto n = m.integer("points", 5, 2, 100);
    const std::vector<std::string> labels = m.list_of_text("labels");
    if (!labels.empty() && labels.size() != n) m.fail("labels", fmt::format("expected {} labels (one per point)", n));
    for (std::uint64_t i = 0; i < n; ++i) {
      DesignPoint p;
      p.label = labels.empty() ? std::string(1, static_cast<char>('A' + i % 26)) : labels[i];
      for (std::size_t j = 0; j < k; ++j) p.actual.push_back(std::round((start[j] + static_cast<double>(i) * step[j]) * 1e12) / 1e12);
      d.points.push_back(p);
    }
  } else if (d.type == "ccd") {
    if (k < 2) m.fail("type", "a central composite design needs at least two factors");
    d.alpha = m.number("alpha", 1.682, Range::positive());
    d.coded_levels = m.list_of_numbers("coded_levels", Range{});
    if (d.coded_levels.empty()) d.coded_levels = {-d.alpha, -1.0, 0.0, 1.0, d.alpha};
    if (!std::is_sorted(d.coded_levels.begin(), d.coded_levels.end()) || d.coded_levels.size() < 2)
      m.fail("coded_levels", "expected at least two ascending coded levels");
    const auto centre = m.integer("centre_points", 9, 1, 100);
    for (std::size_t j = 0; j < k; ++j) {
      const FactorSpec& f = c.factors[j];
      if (f.levels.empty() && std::isnan(f.low))
        m.fail("type", fmt::format("factor '{}' needs `levels` (actual values at the coded levels) or `low`/`high` for a ccd", f.name));
      if (!f.levels.empty() && f.levels.size() != d.coded_levels.size())
        m.fail("coded_levels", fmt::format("factor '{}' has {} levels for {} coded levels", f.name, f.levels.size(), d.coded_levels.size()));
    }
    // Table 7's order: the 2^k factorial points from (+1, ..., +1), the last factor
    // changing fastest; then the axial points (+alpha, -alpha) factor by factor; then the
    // centre points.
    std::vector<std::vector<double>> coded;
    for (std::size_t i = 0; i < (std::size_t{1} << k); ++i) {
      std::vector<double> x(k);
      for (std::size_t j = 0; j < k; ++j) x[j] = (i >> (k - 1 - j)) & 1 ? -1.0 : 1.0;
      coded.push_back(x);
    }
    for (std::size_t j = 0; j < k; ++j)
      for (double s : {1.0, -1.0}) {
        std::vector<double> x(k, 0.0);
        x[j] = s * d.alpha;
        coded.push_back(x);
      }
    for (std::uint64_t i = 0; i < centre; ++i) coded.emplace_back(k, 0.0);
    for (std::size_t i = 0; i < coded.size(); ++i) {
      DesignPoint p;
      p.label = std::to_string(i + 1);
      p.coded = coded[i];
      for (std::size_t j = 0; j < k; ++j) p.actual.push_back(actual_from_coded(c, j, coded[i][j]));
      d.points.push_back(p);
    }
  } else {
    const auto rows = m.list_of_number_lists("points", Range{});
    if (rows.empty()) m.fail("points", "required: a list of points, each a list of one value per factor");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].size() != k) m.fail("points", fmt::format("point {} has {} values; expected {} (one per factor)", i + 1, rows[i].size(), k));
      d.points.push_back({std::to_string(i + 1), rows[i], {}});
    }
  }
  m.reject_unknown_keys();
  // Every factor value must be a valid parameter value.
  for (const auto& p : d.points)
    for (std::size_t j = 0; j < k; ++j)
      if (!parameter_range(c.factors[j].parameter).contains(p.actual[j]))
        m.fail("type",
               fmt::format("point {}: factor '{}' = {} is not a valid {} ({})", p.label, c.factors[j].name, p.actual[j], c.factors[j].parameter,
                           parameter_range(c.factors[j].parameter).describe()));
}

// The campaign's own materials and interactions (rig physics).
void read_campaign_materials(const YamlMap& top, RigSpec& r) {
  for (const YamlMap& m : top.list_of_maps("materials")) {
    // density_kg_m3 may be left out for a material of the specimen (a plant part): the stiffness
    // is then the campaign's and the density the specimen's, which keeps the part's mass.
    // The scenario's own rows (io/scenario_keys.cpp): the same keys, ranges and defaults.
    Material mat;
    io::read_keys(m, io::material_keys(), mat);
    for (const auto& o : r.physics.materials)
      if (o.name == mat.name) m.fail("name", fmt::format("material '{}' is defined twice", mat.name));
    m.reject_unknown_keys();
    r.physics.materials.push_back(mat);
  }
  for (const YamlMap& m : top.list_of_maps("interactions")) {
    const auto names = m.list_of_text("materials");
    if (names.size() != 2) m.fail("materials", "expected a list of two material names");
    InteractionSpec i{names[0], names[1], {}};
    io::read_keys(m, io::interaction_keys(), i.values);
    for (const auto& o : r.physics.interactions)
      if (same_pair(o, i.material_a, i.material_b))
        m.fail("materials", fmt::format("interaction {} is defined twice", pair_name(names[0], names[1])));
    m.reject_unknown_keys();
    r.physics.interactions.push_back(i);
  }
}

// What a factor may name: the materials defined (campaign, specimen, steel) and whether an
// interaction of two of them is.
struct KnownMaterials {
  std::set<std::string> names;
  std::function<bool(const std::string&, const std::string&)> interaction;
};

FactorSpec read_factor(const YamlMap& m, const RigSpec& r, bool threshing, const std::optional<Scenario>& base, const KnownMaterials& known) {
  const std::set<std::string>& materials = known.names;
  const auto& interaction_known = known.interaction;
  FactorSpec f;
  f.name = m.text("name");
  std::vector<std::string> all = interaction_parameters;
  all.insert(all.end(), material_parameters.begin(), material_parameters.end());
  all.insert(all.end(), threshing_parameters.begin(), threshing_parameters.end());
  f.parameter = m.choice("parameter", "", all);
  if (contains(threshing_parameters, f.parameter) && !threshing)
    m.fail("parameter", fmt::format("'{}' is a parameter of the threshing rig (this campaign's rig is {})", f.parameter, r.rig));
  if (f.parameter == "bond_critical_stress_pa") {
    std::vector<std::string> names;
    for (const auto& b : base->bond_types) names.push_back(b.name);
    f.bond_types = m.list_of_text("bond_types");
    if (f.bond_types.empty())
      m.fail("bond_types", "required: the bond types whose critical normal and shear stress the factor sets, e.g. [half_glume_half_glume]");
    for (const auto& b : f.bond_types)
      if (!contains(names, b)) m.fail("bond_types", fmt::format("bond type '{}' is not in the scenario; it has {}", b, fmt::join(names, ", ")));
  } else if (f.parameter == "drum_speed_rpm") {
    // the drum of the scenario's device: nothing more to name
  } else if (contains(interaction_parameters, f.parameter)) {
    for (const auto& p : m.list_of_text_lists("pairs")) {
      if (p.size() != 2) m.fail("pairs", "each pair is a list of two material names, e.g. [glume, steel]");
      for (const auto& name : p)
        if (!materials.count(name)) m.fail("pairs", fmt::format("material '{}' is not defined (materials, specimen or steel)", name));
      if (!interaction_known(p[0], p[1]))
        m.fail("pairs", fmt::format("interaction {} is not defined (add it to `interactions`)", pair_name(p[0], p[1])));
      f.pairs.emplace_back(p[0], p[1]);
    }
    if (f.pairs.empty()) m.fail("pairs", "required for an interaction parameter: a list of material pairs, e.g. [[glume, steel]]");
  } else {
    f.material = m.text("material");
    if (!materials.count(f.material)) m.fail("material", fmt::format("material '{}' is not defined", f.material));
  }
  f.levels = m.list_of_numbers("levels", parameter_range(f.parameter));
  if (m.has("low") || m.has("high")) {
    f.low = m.number("low", parameter_range(f.parameter));
    f.high = m.number("high", parameter_range(f.parameter));
    if (!(f.low < f.high)) m.fail("high", "must be above low");
  }
  return f;
}

void read_analysis(const YamlMap& top, Campaign& c) {
  const YamlMap an = top.map("analysis");
  c.analysis.fit_degree = static_cast<int>(an.integer("fit_degree", 2, 1, 5));
  c.analysis.fit_scale = an.choice("fit_scale", c.analysis.fit_scale, {"linear", "log"});
  if (c.analysis.fit_scale == "log") {
    if (c.factors.size() != 1) an.fail("fit_scale", "log applies to a single-factor sweep (levels or points)");
    for (const auto& p : c.design.points)
      if (!(p.actual[0] > 0.0)) an.fail("fit_scale", fmt::format("log needs levels > 0; point {} is {}", p.label, p.actual[0]));
  }
  c.analysis.fit_model = an.choice("fit_model", c.analysis.fit_model, {"polynomial", "logistic"});
  if (an.has("fit_bounds")) {
    const std::vector<double> b = an.list_of_numbers("fit_bounds", Range{});
    if (b.size() != 2 || !(b[1] > b[0])) an.fail("fit_bounds", "expected [lower, upper] with upper > lower (the logistic's asymptotes)");
    if (c.analysis.fit_model != "logistic") an.fail("fit_bounds", "applies to fit_model: logistic");
    c.analysis.fit_lower = b[0];
    c.analysis.fit_upper = b[1];
  }
  if (c.analysis.fit_model == "logistic" && (c.design.type != "levels" || c.factors.size() != 1))
    an.fail("fit_model", "logistic applies to a single-factor levels sweep");
  c.analysis.rsm_response = an.choice("rsm_response", c.analysis.rsm_response, {"relative_error_pct", "mean"});
  c.analysis.goal = an.choice("goal", c.analysis.goal, {"minimise", "target"});
  c.analysis.region = an.choice("region", c.analysis.region, {"sphere", "cube"});
  if (c.analysis.goal == "target" && c.analysis.rsm_response != "mean")
    an.fail("goal", "'target' needs rsm_response: mean (a relative error is minimised)");
  an.reject_unknown_keys();
}

void read_verification(const YamlMap& top, Campaign& c, bool threshing, const std::optional<Scenario>& base) {
  const RigSpec& r = c.rig;
  const YamlMap ver = top.map("verification");
  c.verify = ver.boolean("enabled", c.design.type != "steepest_ascent" && c.design.type != "points");
  c.verification_repeats = static_cast<int>(ver.integer("repeats", static_cast<std::uint64_t>(c.repeats), 1, 1000));
  if (ver.has("drum_speed_rpm")) {
    if (!threshing) ver.fail("drum_speed_rpm", fmt::format("a drum-speed sweep needs the threshing rig (this campaign's rig is {})", r.rig));
    if (!c.verify) ver.fail("drum_speed_rpm", "the sweep is run as verification runs; it needs enabled: true");
    for (const auto& f : c.factors)
      if (f.parameter == "drum_speed_rpm") ver.fail("drum_speed_rpm", fmt::format("the drum speed is already factor '{}'", f.name));
    c.sweep.name = "drum_speed_rpm";
    c.sweep.values = ver.list_of_numbers("drum_speed_rpm", Range::non_negative());
    if (c.sweep.values.empty()) ver.fail("drum_speed_rpm", "expected a list of drum speeds (r/min), e.g. [500, 600, 700]");
    c.sweep.base = std::isfinite(r.threshing.drum_speed_rpm) ? r.threshing.drum_speed_rpm : base->threshing.speed_rpm;
  }
  ver.reject_unknown_keys();
}

void read_study_block(const YamlMap& top, Campaign& c) {
  const YamlMap st = top.map("study");
  c.study.source = st.text("source", "");
  c.study.responses = st.list_of_numbers("responses", Range{});
  c.study.calibrated = st.list_of_numbers("calibrated", Range{});
  c.study.verification = st.number("verification", c.study.verification, Range{});
  c.study.verification_error_pct = st.number("verification_error_pct", c.study.verification_error_pct, Range::non_negative());
  if (!c.study.responses.empty() && c.study.responses.size() != c.design.points.size())
    st.fail("responses", fmt::format("expected {} values (one per design point), got {}", c.design.points.size(), c.study.responses.size()));
  if (!c.study.calibrated.empty() && c.study.calibrated.size() != c.factors.size())
    st.fail("calibrated", fmt::format("expected {} values (one per factor)", c.factors.size()));
  st.reject_unknown_keys();
}

Campaign read_campaign(const YamlMap& top, const std::string& file, const std::string& text) {
  Campaign c;
  c.file = file;
  c.text = text;
  c.name = top.text("name");
  RigSpec& r = c.rig;
  r.rig = top.choice("rig", "bounce", {"bounce", "incline", "accumulation", "threshing"});
  const bool threshing = r.rig == "threshing";
  std::optional<Scenario> base;  // threshing: the scenario file as read
  if (threshing) {
    // The scenario holds the plants, the device, the time step and the contact model.
    for (const char* key : {"specimen", "time", "contact", "gravity_m_s2", "divergence"})
      if (top.has(key))
        top.fail(key,
                 "the threshing rig runs its scenario's plants, time step, contact model, gravity and divergence limit; set them in the scenario "
                 "file (settings.scenario), or the step for every run with settings.time_step_s");
  }
  if (!threshing) r.specimen = read_specimen(top.map("specimen"));
  read_settings(top.map("settings"), r, base);
  const YamlMap time = top.map("time");
  io::read_keys(time, campaign_time_keys(), r.physics);
  time.reject_unknown_keys();
  r.physics.contact = io::read_contact_block(top.map("contact"), r.physics.contact);
  r.physics.gravity = top.vector3("gravity_m_s2", r.physics.gravity);
  const YamlMap divergence = top.map("divergence");
  io::read_keys(divergence, campaign_divergence_keys(), r.physics);
  divergence.reject_unknown_keys();
  read_campaign_materials(top, r);
  // The specimen's own materials and interactions (plant parts) count as defined; for the
  // threshing rig, the scenario's.
  Specimen specimen;
  if (threshing) {
    specimen.materials = base->materials;
    specimen.interactions = base->interactions;
  } else {
    try {
      specimen = make_specimen(r.specimen);
    } catch (const InputError& e) {
      top.fail("specimen", e.what());
    }
  }
  std::set<std::string> materials;
  if (!threshing) materials.insert("steel");
  for (const auto& m : r.physics.materials) materials.insert(m.name);
  for (const auto& m : specimen.materials) materials.insert(m.name);
  auto interaction_known = [&](const std::string& a, const std::string& b) {
    auto in = [&](const std::vector<InteractionSpec>& v) {
      return std::any_of(v.begin(), v.end(), [&a = a, &b = b](const InteractionSpec& i) { return same_pair(i, a, b); });
    };
    return in(r.physics.interactions) || in(specimen.interactions);
  };

  for (const YamlMap& m : top.list_of_maps("factors")) {
    FactorSpec f = read_factor(m, r, threshing, base, {materials, interaction_known});
    for (const auto& o : c.factors)
      if (o.name == f.name) m.fail("name", fmt::format("factor '{}' is defined twice", f.name));
    m.reject_unknown_keys();
    c.factors.push_back(f);
  }
  if (c.factors.empty()) top.fail("factors", "required: at least one factor");
  read_design(top.map("design"), c);

  c.repeats = static_cast<int>(top.integer("repeats", 5, 1, 1000));
  const std::uint64_t seed = top.integer("seed", 1, 0, ~0ULL >> 1);
  c.seeds = top.list_of_integers("seeds");
  if (!c.seeds.empty() && c.seeds.size() != static_cast<std::size_t>(c.repeats))
    top.fail("seeds", fmt::format("expected {} seeds (one per repeat), got {}", c.repeats, c.seeds.size()));
  if (c.seeds.empty())
    for (int i = 0; i < c.repeats; ++i) c.seeds.push_back(seed + static_cast<std::uint64_t>(i));
  const auto outputs = rig_outputs(r.rig);
  c.response = top.choice("response", outputs.front(), outputs);
  const YamlMap target = top.map("target");
  c.target = target.number("value", Range{});
  if (c.target == 0.0) target.fail("value", "must not be 0 (relative errors divide by it)");
  c.target_quantity = target.text("quantity", c.response);
  target.reject_unknown_keys();
  read_analysis(top, c);
  read_verification(top, c, threshing, base);
  read_study_block(top, c);
  top.reject_unknown_keys();
  return c;
}

}  // namespace

double actual_from_coded(const Campaign& c, std::size_t j, double coded) {
  const FactorSpec& f = c.factors[j];
  if (f.levels.empty()) return 0.5 * (f.low + f.high) + coded * 0.5 * (f.high - f.low);
  const auto& x = c.design.coded_levels;
  const auto& y = f.levels;
  std::size_t i = 0;
  while (i + 2 < x.size() && coded > x[i + 1]) ++i;
  const double t = (coded - x[i]) / (x[i + 1] - x[i]);
  return y[i] + t * (y[i + 1] - y[i]);
}

Campaign read_campaign_string(const std::string& text, const std::string& name) {
  return read_campaign(io::load_yaml_string(text, name), name, text);
}

Campaign read_campaign_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read the campaign file", path));
  std::ostringstream s;
  s << in.rdbuf();
  return read_campaign(io::load_yaml_string(s.str(), path), path, s.str());
}

std::vector<double> verification_conditions(const Campaign& c) {
  if (!c.sweep.any()) return {std::nan("")};
  std::vector<double> v = c.sweep.values;
  if (std::find(v.begin(), v.end(), c.sweep.base) == v.end()) v.insert(v.begin(), c.sweep.base);
  return v;
}

RigSpec rig_at(const Campaign& c, const std::vector<double>& actual, double condition) {
  RigSpec r = c.rig;
  if (std::isfinite(condition) && c.sweep.name == "drum_speed_rpm") r.threshing.drum_speed_rpm = condition;
  // For interactions and materials only the specimen defines (plant defaults), or the
  // threshing rig's scenario.
  Specimen specimen;
  bool have_specimen = false;
  auto load_defaults = [&]() {
    if (have_specimen) return;
    if (r.rig == "threshing") {
      const Scenario s = io::read_scenario_string(r.threshing.scenario_text, r.threshing.scenario);
      specimen.materials = s.materials;
      specimen.interactions = s.interactions;
    } else {
      specimen = make_specimen(r.specimen);
    }
    have_specimen = true;
  };
  for (std::size_t j = 0; j < c.factors.size(); ++j) {
    const FactorSpec& f = c.factors[j];
    if (f.parameter == "bond_critical_stress_pa") {
      for (const auto& name : f.bond_types) {
        auto it = std::find_if(r.physics.bond_strengths.begin(), r.physics.bond_strengths.end(), [&](const auto& b) { return b.first == name; });
        if (it == r.physics.bond_strengths.end())
          r.physics.bond_strengths.emplace_back(name, actual[j]);
        else
          it->second = actual[j];
      }
    } else if (f.parameter == "drum_speed_rpm") {
      r.threshing.drum_speed_rpm = actual[j];
    } else if (f.is_interaction()) {
      for (const auto& [a, b] : f.pairs) {
        auto it = std::find_if(r.physics.interactions.begin(), r.physics.interactions.end(),
                               [&a = a, &b = b](const InteractionSpec& i) { return same_pair(i, a, b); });
        if (it == r.physics.interactions.end()) {
          load_defaults();
          auto s = std::find_if(specimen.interactions.begin(), specimen.interactions.end(),
                                [&a = a, &b = b](const InteractionSpec& i) { return same_pair(i, a, b); });
          if (s == specimen.interactions.end())
            throw InputError(fmt::format("{}: factor '{}': interaction {} is not defined", c.file, f.name, pair_name(a, b)));
          r.physics.interactions.push_back(*s);
          it = r.physics.interactions.end() - 1;
        }
        if (f.parameter == "restitution")
          it->values.restitution = actual[j];
        else if (f.parameter == "static_friction")
          it->values.static_friction = actual[j];
        else
          it->values.rolling_friction = actual[j];
      }
    } else {
      auto it = std::find_if(r.physics.materials.begin(), r.physics.materials.end(), [&](const Material& m) { return m.name == f.material; });
      if (it == r.physics.materials.end()) {
        load_defaults();
        auto s = std::find_if(specimen.materials.begin(), specimen.materials.end(), [&](const Material& m) { return m.name == f.material; });
        r.physics.materials.push_back(s != specimen.materials.end() ? *s : q235_steel());
        it = r.physics.materials.end() - 1;
      }
      if (f.parameter == "density_kg_m3")
        it->density = actual[j];
      else if (f.parameter == "shear_modulus_pa")
        it->shear_modulus = actual[j];
      else
        it->poisson_ratio = actual[j];
    }
  }
  return r;
}

}  // namespace flail::calib
