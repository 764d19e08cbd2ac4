#include "flail/calib/study.hpp"

#include "flail/calib/text_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "flail/calib/campaign.hpp"
#include "flail/core/error.hpp"
#include "flail/io/yaml_reader.hpp"
#include "flail/output/vtk.hpp"

namespace flail::calib {

namespace fs = std::filesystem;
using io::Range;
using io::YamlMap;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("cannot read {}", path));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool same_pair(const std::pair<std::string, std::string>& p, const std::string& a, const std::string& b) {
  return (p.first == a && p.second == b) || (p.first == b && p.second == a);
}

std::size_t factor_index(const Campaign& c, const std::string& name) {
  for (std::size_t f = 0; f < c.factors.size(); ++f)
    if (c.factors[f].name == name) return f;
  return c.factors.size();
}

// Significant digits for people: 4, without the noise of a double's last bits.
std::string num(double v) {
  if (!std::isfinite(v)) return "—";
  return fmt::format("{:.4g}", v);
}

double jget(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nan("");
  return j[key].get<double>();
}

}  // namespace

Study read_study_file(const std::string& path) {
  const YamlMap root = io::load_yaml_file(path);
  Study s;
  s.file = path;
  s.name = root.text("name");
  const YamlMap scales = root.map("scales");
  // The report ends the note's sentence itself.
  auto sentence = [](std::string t) {
    while (!t.empty() && (t.back() == '.' || t.back() == ' ' || t.back() == '\n')) t.pop_back();
    return t;
  };
  s.reduced_note = sentence(scales.text("reduced", ""));
  s.full_note = sentence(scales.text("full", ""));
  scales.reject_unknown_keys();
  const fs::path base = fs::path(path).parent_path();
  auto resolve = [&](const YamlMap& m, const std::string& key) {
    fs::path p(m.text(key));
    if (p.is_relative()) p = base / p;
    p = fs::absolute(p).lexically_normal();
    if (!fs::is_regular_file(p)) m.fail(key, fmt::format("cannot read the campaign file {}", p.string()));
    return p.string();
  };
  for (const YamlMap& m : root.list_of_maps("steps")) {
    StudyStep step;
    step.name = m.text("name");
    // The step's folder under --out: a plain name (letters, digits, '-', '_', '.'), not '.' or
    // '..' (which would be the study folder or its parent), not report.md/json's stem clash.
    const bool plain =
        !step.name.empty() && step.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.") == std::string::npos;
    if (!plain || step.name.front() == '.' || step.name == "report.md" || step.name == "report.json")
      m.fail("name", "expected a folder name: letters, digits, '-', '_' and '.', not starting with '.'");
    for (const auto& other : s.steps)
      if (other.name == step.name) m.fail("name", fmt::format("step '{}' is listed twice", step.name));
    step.campaign = resolve(m, "campaign");
    if (m.has("full")) step.full = resolve(m, "full");
    step.note = m.text("note", "");
    Campaign c;
    try {
      c = read_campaign_file(step.campaign);
    } catch (const InputError& e) {
      m.fail("campaign", e.what());
    }
    try {
      if (!step.full.empty()) (void)read_campaign_file(step.full);
    } catch (const InputError& e) {
      m.fail("full", e.what());
    }
    for (const YamlMap& f : m.list_of_maps("feed")) {
      StudyFeed feed;
      feed.factor = f.text("factor");
      if (factor_index(c, feed.factor) == c.factors.size())
        f.fail("factor", fmt::format("campaign {} has no factor '{}'", step.campaign, feed.factor));
      feed.parameter = f.choice("parameter", "", {"restitution", "static_friction", "rolling_friction"});
      for (const auto& pair : f.list_of_text_lists("pairs")) {
        if (pair.size() != 2) f.fail("pairs", "expected pairs of two material names");
        feed.pairs.emplace_back(pair[0], pair[1]);
      }
      if (feed.pairs.empty()) f.fail("pairs", "required: the interactions the calibrated value goes to, e.g. [[glume, steel]]");
      // What is fed is what the campaign calibrates: the factor's parameter of the factor's
      // pairs (a typo in a pair would otherwise feed nothing, silently).
      const FactorSpec& factor = c.factors[factor_index(c, feed.factor)];
      if (feed.parameter != factor.parameter)
        f.fail("parameter", fmt::format("factor '{}' of {} varies {}, not {}", feed.factor, step.campaign, factor.parameter, feed.parameter));
      for (const auto& [a, b] : feed.pairs) {
        bool calibrated = false;
        for (const auto& fp : factor.pairs) calibrated = calibrated || same_pair(fp, a, b);
        if (!calibrated) f.fail("pairs", fmt::format("factor '{}' of {} does not vary the pair {}-{}", feed.factor, step.campaign, a, b));
      }
      f.reject_unknown_keys();
      step.feeds.push_back(feed);
    }
    m.reject_unknown_keys();
    s.steps.push_back(step);
  }
  if (s.steps.empty()) root.fail("steps", "required: the campaigns of the study, in order");
  root.reject_unknown_keys();
  return s;
}

std::string apply_feeds(const std::string& campaign_text, const std::vector<std::pair<StudyFeed, double>>& fed) {
  if (fed.empty()) return campaign_text;
  YAML::Node root = YAML::Load(campaign_text);
  YAML::Node interactions = root["interactions"];
  std::string header = "# Written by flail study: the campaign file with these values fed from the steps before it:\n";
  bool any = false;
  for (const auto& [feed, value] : fed) {
    for (const auto& [a, b] : feed.pairs) {
      if (!interactions || !interactions.IsSequence()) continue;
      for (YAML::Node it : interactions) {
        const YAML::Node m = it["materials"];
        if (!m || !m.IsSequence() || m.size() != 2) continue;
        if (!same_pair(std::pair<std::string, std::string>{m[0].as<std::string>(), m[1].as<std::string>()}, a, b)) continue;
        it[feed.parameter] = value;
        header += fmt::format("#   {} {}-{} = {} (factor {})\n", feed.parameter, a, b, value, feed.factor);
        any = true;
      }
    }
  }
  if (!any) return campaign_text;
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << root;
  return header + e.c_str() + "\n";
}

namespace {

struct StepRecord {
  const StudyStep* step = nullptr;
  std::string file;
  std::string status = "not run";  // complete | incomplete | stale | not run
  std::string message;
  Campaign campaign;
  nlohmann::json report;  // the campaign's report.json
  std::vector<std::pair<StudyFeed, double>> fed_in;  // what this step was given
  std::vector<std::pair<StudyFeed, double>> fed_out;  // what it gave
};

std::string design_table(const StepRecord& r) {
  const Campaign& c = r.campaign;
  const nlohmann::json& j = r.report;
  std::string out;
  const bool error_pct = c.design.type == "ccd" && c.analysis.rsm_response == "relative_error_pct";
  const std::string what = error_pct ? "Y = relative error of the mean angle (%)" : c.response;
  out += fmt::format("| point |");
  for (const auto& f : c.factors) out += fmt::format(" {} |", f.name);
  out += fmt::format(" flail {} | sd | study ({}) | flail − study |\n|---|", what, c.study.source.empty() ? "—" : c.study.source);
  for (std::size_t f = 0; f < c.factors.size(); ++f) out += "---|";
  out += "---|---|---|---|\n";
  const auto& points = j.contains("points") ? j["points"] : nlohmann::json::array();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    const double flail = error_pct ? jget(p, "relative_error_pct") : jget(p, "mean");
    const double study = k < c.study.responses.size() ? c.study.responses[k] : std::nan("");
    out += fmt::format("| {} |", p.value("label", std::to_string(k + 1)));
    for (std::size_t f = 0; f < c.factors.size(); ++f)
      out += fmt::format(" {} |", num(p.contains("actual") && f < p["actual"].size() ? p["actual"][f].get<double>() : std::nan("")));
    out += fmt::format(" {} | {} | {} | {} |\n", num(flail), num(error_pct ? std::nan("") : jget(p, "sd")), num(study), num(flail - study));
  }
  return out;
}

std::string calibration_table(const StepRecord& r) {
  const Campaign& c = r.campaign;
  const nlohmann::json& j = r.report;
  std::string out = "| factor | flail | study | flail − study |\n|---|---|---|---|\n";
  const bool have = j.contains("calibrated") && j["calibrated"].is_array();
  for (std::size_t f = 0; f < c.factors.size(); ++f) {
    const double flail = have && f < j["calibrated"].size() && j["calibrated"][f].is_number() ? j["calibrated"][f].get<double>() : std::nan("");
    const double study = f < c.study.calibrated.size() ? c.study.calibrated[f] : std::nan("");
    out += fmt::format("| {} | {} | {} | {} |\n", c.factors[f].name, num(flail), num(study), num(flail - study));
  }
  return out;
}

}  // namespace

namespace {

// A step this command does not run: what its folder holds. A campaign writes report.json
// when it completes; a folder of another campaign text (other fed values) is stale.
void read_folder_status(StepRecord& r, const fs::path& dir) {
  if (read_text(dir / "campaign.yaml") != r.campaign.text) {
    r.status = "stale";
    r.message = "its campaign.yaml is not the text this chain runs now (the values fed to it changed); delete the folder and run the step";
  } else if (fs::exists(dir / "report.json")) {
    r.status = "complete";
  } else {
    std::size_t done = 0;
    std::error_code ec;
    if (fs::is_directory(dir / "runs"))
      for (const auto& e : fs::directory_iterator(dir / "runs", ec)) done += fs::exists(e.path() / "result.json") ? 1 : 0;
    r.status = "incomplete";
    r.message = fmt::format("{} of {} design runs done",
                            std::min<std::size_t>(done, r.campaign.design.points.size() * static_cast<std::size_t>(r.campaign.repeats)),
                            r.campaign.design.points.size() * static_cast<std::size_t>(r.campaign.repeats));
  }
}

// The values a complete step calibrated, fed to the steps after it: recorded in r.fed_out
// and put into `fed` (a later feed of the same parameter and pairs replaces an earlier one).
void collect_feeds(StepRecord& r, const StudyStep& step, std::vector<std::pair<StudyFeed, double>>& fed) {
  if (r.status.rfind("complete", 0) == 0 && r.report.contains("calibrated") && r.report["calibrated"].is_array()) {
    for (const StudyFeed& feed : step.feeds) {
      const std::size_t f = factor_index(r.campaign, feed.factor);
      if (f >= r.report["calibrated"].size() || !r.report["calibrated"][f].is_number()) continue;
      const double value = r.report["calibrated"][f].get<double>();
      r.fed_out.emplace_back(feed, value);
      // A later feed of the same parameter and pairs replaces an earlier one.
      std::erase_if(fed, [&](const auto& x) { return x.first.parameter == feed.parameter && x.first.pairs == feed.pairs; });
      fed.emplace_back(feed, value);
    }
  }
}

// report.md and report.json: every step's tables beside the study's.
void write_study_report(const Study& study, const StudyOptions& options, const std::vector<StepRecord>& records, const fs::path& out) {
  std::string md = fmt::format(
      "# Study `{}`\n\nStudy file `{}`, scale **{}**{}. Each step is a calibration campaign in its own folder; "
      "its calibrated values are fed into the interactions of the steps after it.\n\n",
      study.name, fs::path(study.file).filename().string(), options.scale,
      options.scale == "full" ? (study.full_note.empty() ? "" : ": " + study.full_note)
                              : (study.reduced_note.empty() ? "" : ": " + study.reduced_note));
  nlohmann::json j;
  j["study"] = study.name;
  j["scale"] = options.scale;
  j["steps"] = nlohmann::json::array();
  md += "| step | campaign | status | calibrated (flail) | study |\n|---|---|---|---|---|\n";
  for (const auto& r : records) {
    std::string cal = "—", paper = "—";
    if (r.report.contains("calibrated") && r.report["calibrated"].is_array() && !r.report["calibrated"].empty()) {
      cal.clear();
      for (std::size_t f = 0; f < r.report["calibrated"].size(); ++f)
        cal += (f ? ", " : "") + num(r.report["calibrated"][f].is_number() ? r.report["calibrated"][f].get<double>() : std::nan(""));
    }
    if (!r.campaign.study.calibrated.empty()) {
      paper.clear();
      for (std::size_t f = 0; f < r.campaign.study.calibrated.size(); ++f) paper += (f ? ", " : "") + num(r.campaign.study.calibrated[f]);
    }
    md += fmt::format("| [{}]({}/report.md) | `{}` | {} | {} | {} |\n", r.step->name, r.step->name, fs::path(r.file).filename().string(),
                      r.status == "incomplete" && !r.message.empty() ? "incomplete (" + r.message + ")" : r.status, cal, paper);
  }
  for (const auto& r : records) {
    const Campaign& c = r.campaign;
    md += fmt::format("\n## {}\n\n", r.step->name);
    if (!r.step->note.empty()) md += r.step->note + "\n\n";
    md += fmt::format("Campaign `{}` (rig {}, response `{}`, target {} {}); folder [{}/]({}/report.md); status {}.\n\n",
                      fs::path(r.file).filename().string(), c.rig.rig, c.response, num(c.target), c.target_quantity, r.step->name, r.step->name,
                      r.status);
    if (!r.fed_in.empty()) {
      md += "Values fed from the steps before: ";
      for (std::size_t k = 0; k < r.fed_in.size(); ++k)
        md += fmt::format("{}{} {}–{} = {}", k ? "; " : "", r.fed_in[k].first.parameter, r.fed_in[k].first.pairs.front().first,
                          r.fed_in[k].first.pairs.front().second, num(r.fed_in[k].second));
      md += ".\n\n";
    }
    nlohmann::json sj;
    sj["name"] = r.step->name;
    sj["campaign"] = fs::path(r.file).filename().string();
    sj["status"] = r.status;
    sj["report"] = r.report;
    nlohmann::json fin = nlohmann::json::array();
    for (const auto& [feed, value] : r.fed_in) fin.push_back({{"factor", feed.factor}, {"parameter", feed.parameter}, {"value", value}});
    sj["fed_in"] = fin;
    if (!r.message.empty() && r.status != "complete") sj["message"] = r.message;
    j["steps"].push_back(sj);
    if (r.report.empty()) {
      md += r.status == "not run" ? std::string("Not run yet.\n") : fmt::format("{}: {}.\n", r.status == "stale" ? "Stale" : "Incomplete", r.message);
      continue;
    }
    md += design_table(r) + "\n";
    md += calibration_table(r) + "\n";
    const auto& v = r.report.contains("verification") ? r.report["verification"] : nlohmann::json();
    if (v.is_object()) {
      md += fmt::format("Verification: flail {} ± {} over {} repeats, relative error to the target {} %; the study: {} ({} %).\n",
                        num(jget(v, "mean")), num(jget(v, "sd")), v.value("n", 0), num(jget(v, "relative_error_pct")), num(c.study.verification),
                        num(c.study.verification_error_pct));
    } else {
      md += "No verification (nothing calibrated).\n";
    }
  }
  md +=
      "\n`report.json` holds the same numbers and each campaign's own report.json; every campaign folder holds its "
      "`campaign.yaml` (the text that ran, with the fed values), `results.csv` and the runs.\n";
  io::write_file_atomic((out / "report.md").string(), md);
  io::write_file_atomic((out / "report.json").string(), j.dump(2) + "\n");
}

}  // namespace

StudyOutcome run_study(const Study& study, const StudyOptions& options, Communicator& comm) {
  StudyOutcome outcome;
  if (options.scale != "reduced" && options.scale != "full") throw InputError(fmt::format("--scale {}: expected reduced or full", options.scale));
  for (const auto& name : options.only) {
    bool known = false;
    for (const auto& s : study.steps) known = known || s.name == name;
    if (!known) throw InputError(fmt::format("--step {}: the study has no such step", name));
  }
  const fs::path out = options.out_dir;
  fs::create_directories(out);
  if (comm.rank() == 0) io::write_file_atomic((out / "study.yaml").string(), read_text(study.file));
  std::vector<StepRecord> records;
  std::vector<std::pair<StudyFeed, double>> fed;
  // Steps before the current one that feed values but are not complete: their name and pairs.
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> unfinished_feeders;
  bool stopped = false;
  for (const StudyStep& step : study.steps) {
    StepRecord r;
    r.step = &step;
    r.file = options.scale == "full" && !step.full.empty() ? step.full : step.campaign;
    const bool wanted = options.only.empty() || std::find(options.only.begin(), options.only.end(), step.name) != options.only.end();
    const std::string text = read_text(r.file);
    std::vector<std::pair<StudyFeed, double>> applicable;
    const Campaign plain = read_campaign_string(text, r.file);
    for (const auto& f : fed) {
      bool present = false;
      for (const auto& it : plain.rig.physics.interactions)
        for (const auto& [a, b] : f.first.pairs) present = present || same_pair(it, a, b);
      if (present) applicable.push_back(f);
    }
    r.fed_in = applicable;
    r.campaign = read_campaign_string(apply_feeds(text, applicable), r.file);
    const fs::path dir = out / step.name;
    if (!stopped && wanted) {
      // A step runs only with the values of the steps before it that feed it: one not complete
      // yet would leave this step with its file's values, and its folder stale once that one is.
      for (const auto& [feeder, pairs] : unfinished_feeders)
        for (const auto& [a, b] : pairs)
          for (const auto& it : plain.rig.physics.interactions)
            if (same_pair(it, a, b)) {
              outcome.exit_code = exit_bad_input;
              outcome.message = fmt::format(
                  "step '{}' takes the calibrated {}-{} values of step '{}', which is not complete: run that step first "
                  "(--step {}) or the chain in order",
                  step.name, a, b, feeder, feeder);
              return outcome;
            }
      if (fs::exists(dir / "campaign.yaml") && read_text(dir / "campaign.yaml") != r.campaign.text) {
        outcome.exit_code = exit_bad_input;
        outcome.message = fmt::format(
            "step '{}': the folder {} holds this step run with other values (its campaign.yaml differs from the "
            "text the chain runs now: the values fed to it changed, or its campaign file was edited); "
            "delete that folder to run the step again",
            step.name, dir.string());
        return outcome;
      }
      CampaignOptions co;
      co.out_dir = dir.string();
      co.jobs = options.jobs;
      co.quiet = options.quiet;
      co.stop_after_runs = options.stop_after_runs;
      co.progress_interval = options.progress_interval;
      if (!options.quiet && comm.rank() == 0) {
        fmt::print("flail study: step '{}' ({})\n", step.name, fs::path(r.file).filename().string());
        std::fflush(stdout);
      }
      const CampaignOutcome co_out = run_campaign(r.campaign, co, comm);
      if (co_out.exit_code != 0) {
        outcome.exit_code = co_out.exit_code;
        outcome.message = fmt::format("step '{}': {}", step.name, co_out.message);
        return outcome;
      }
      r.status = co_out.complete ? "complete" : "incomplete";
      r.message = co_out.message;
      if (!co_out.complete) stopped = true;
      comm.barrier();  // rank 0 wrote report.json; every rank reads the calibrated values from it
    } else if (fs::exists(dir / "campaign.yaml")) {
      read_folder_status(r, dir);
    }
    if (r.status != "stale" && fs::exists(dir / "report.json")) {
      try {
        r.report = nlohmann::json::parse(read_text((dir / "report.json").string()));
      } catch (const nlohmann::json::exception&) {
        r.report = nlohmann::json::object();
      }
    }
    collect_feeds(r, step, fed);
    if (!step.feeds.empty() && r.status != "complete") {
      std::vector<std::pair<std::string, std::string>> pairs;
      for (const StudyFeed& feed : step.feeds) pairs.insert(pairs.end(), feed.pairs.begin(), feed.pairs.end());
      unfinished_feeders.emplace_back(step.name, pairs);
    }
    records.push_back(std::move(r));
  }
  outcome.complete = !stopped && options.only.empty();
  if (comm.rank() != 0) return outcome;

  write_study_report(study, options, records, out);
  if (outcome.complete) {
    outcome.message = fmt::format("study '{}' complete: {}", study.name, (out / "report.md").string());
  } else if (!stopped) {
    // --step: the steps asked for ran to the end; the report gives every step's status.
    outcome.message = fmt::format("study '{}': step{} {} done (the others as their folders hold them): {}", study.name,
                                  options.only.size() > 1 ? "s" : "", fmt::join(options.only, ", "), (out / "report.md").string());
  } else {
    outcome.message = fmt::format("study '{}' stopped; run the same command to continue: {}", study.name, (out / "report.md").string());
  }
  return outcome;
}

}  // namespace flail::calib
