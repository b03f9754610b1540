#include "eyeplant/experiments/experiment_run.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "eyeplant/common/hash.hpp"
#include "eyeplant/experiments/motor_noise.hpp"
#include "eyeplant/experiments/preferred_torsion.hpp"
#include "eyeplant/io/csv.hpp"
#include "eyeplant/io/run_options.hpp"
#include "eyeplant/io/saccade_table.hpp"
#include "eyeplant/io/sweep_spec_json.hpp"

namespace eyeplant {

namespace {
std::optional<FilterProvenance> filter_provenance(const VelocityFilter& f) {
  if (!f.on()) return std::nullopt;
  return FilterProvenance{f.window, f.order};
}
}  // namespace

const std::vector<std::string>& experiment_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = paradigm_names();
    for (const char* s : {"stimulation-lr-mr", "stimulation-so", "half-angle", "preferred-torsion", "motor-noise"})
      n.push_back(s);
    return n;
  }();
  return names;
}

bool is_paradigm(const std::string& name) {
  const auto& p = paradigm_names();
  return std::find(p.begin(), p.end(), name) != p.end();
}

bool plans_saccades(const std::string& name) { return name == "goals" || name == "motor-noise" || is_paradigm(name); }

void check_experiment_name(const std::string& name) { check_experiment_name(name, experiment_names()); }

Paradigm goals_paradigm(const std::string& path) {
  const CsvTable t = read_csv(path);
  const int gaz = t.column("goal_az_deg"), gel = t.column("goal_el_deg"), saz = t.column("start_az_deg"),
            sel = t.column("start_el_deg");
  if (gaz < 0 || gel < 0) throw std::invalid_argument("'" + path + "' needs the columns goal_az_deg,goal_el_deg");
  if (saz >= 0 || sel >= 0)
    throw std::invalid_argument(
        "'" + path + "': a start per goal is not supported; the saccades of a goals file start at primary position");
  if (t.rows.empty()) throw std::invalid_argument("'" + path + "' holds no goals (a header and no rows)");
  Paradigm p;
  p.name = "goals";
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    for (int c : {gaz, gel})  // beyond 90 deg an angle would wrap onto another gaze; the planner checks the goal range
      if (std::abs(t.rows[i][c]) >= 90.0) {
        std::ostringstream why;
        why << "'" << path << "' row " << i + 2 << ": " << t.header[c] << " = " << t.rows[i][c]
            << " deg is not a gaze angle (within +-90 deg)";
        throw std::invalid_argument(why.str());
      }
    std::string name = "g";
    name += std::to_string(i);
    p.goals.push_back({name, rvec_from_az_el_deg(t.rows[i][gaz], t.rows[i][gel])});
  }
  return p;
}

std::size_t saccades_planned(const ExperimentSetup& s) {
  if (s.name == "goals") return goals_paradigm(s.goals_file).goals.size();
  return is_paradigm(s.name) ? make_paradigm(s.name, s.seed).goals.size() : 0;
}

namespace {
// What decides the run's saccades, as DIR/run.json holds it (io/run_options.hpp).
RunOptions run_options(const ExperimentSetup& s) {
  std::string goals_hash;
  if (!s.goals_file.empty()) {
    std::ifstream in(s.goals_file, std::ios::binary);
    goals_hash = hash_hex(std::string(std::istreambuf_iterator<char>(in), {}));
  }
  return {s.name, s.provenance, goals_hash, filter_provenance(s.measured_filter)};
}

// The files a run writes into its folder, removed by --restart (nothing else in the folder is touched).
void remove_results(const std::filesystem::path& dir) {
  for (const char* f : {"saccades.csv", "trajectories", "summary.json", "results.mat", "figures", "run.json"})
    std::filesystem::remove_all(dir / f);
}
}  // namespace

namespace {
const char* const kStartOver = "; run with --restart to start it over (its results are removed), or give another --out";

// Throws the sentence of a folder that holds a run of other options (`unknown`: options not known yet, left out).
void refuse_other_options(const ExperimentSetup& s, std::size_t done, const std::vector<std::string>& unknown) {
  const std::filesystem::path file = s.out / "run.json";
  if (!std::filesystem::exists(file)) {
    if (done > 0)
      throw std::invalid_argument(
          "'" + s.out.string() + "' holds " + std::to_string(done) +
          " saccade(s) of a run whose options were not recorded (an older eyeplant's), which cannot be checked" +
          kStartOver);
    return;
  }
  const std::optional<std::string> diff = run_options_differences(file, run_options(s), unknown);
  if (!diff) throw std::invalid_argument("'" + file.string() + "' is not JSON" + kStartOver);
  if (!diff->empty())
    throw std::invalid_argument("'" + s.out.string() + "' holds a run made with other options: " + *diff + kStartOver);
}

std::size_t rows_done(const std::filesystem::path& dir) {
  return std::filesystem::exists(dir / "saccades.csv") ? primary_rows(read_saccade_table(dir)) : 0;
}
}  // namespace

void check_run_directory(const ExperimentSetup& s, const std::vector<std::string>& unknown) {
  if (!s.restart && std::filesystem::exists(s.out)) refuse_other_options(s, rows_done(s.out), unknown);
}

std::size_t own_run_directory(const ExperimentSetup& s) {
  if (s.restart) remove_results(s.out);
  std::filesystem::create_directories(s.out);
  const std::size_t done = rows_done(s.out);
  refuse_other_options(s, done, {});
  if (!std::filesystem::exists(s.out / "run.json")) write_run_options(s.out / "run.json", run_options(s));
  return done;
}

ExperimentResult run_experiment(const ExperimentSetup& s, SaccadeService* saccades, const PhysicsRun& physics,
                                const ExperimentProgress& progress) {
  if (s.name != "goals") check_experiment_name(s.name);
  std::filesystem::create_directories(s.out);
  if (plans_saccades(s.name)) own_run_directory(s);
  if (plans_saccades(s.name) && !saccades)
    throw std::invalid_argument("the experiment " + s.name + " needs a planner to plan its saccades");
  if (s.name == "goals" || is_paradigm(s.name)) {
    const Paradigm p = s.name == "goals" ? goals_paradigm(s.goals_file) : make_paradigm(s.name, s.seed);
    std::vector<SaccadeRecord> records = run_paradigm(*saccades, p, s.out, progress, s.base);
    Provenance provenance = s.provenance;
    if (s.measured_filter.on()) {
      for (SaccadeRecord& r : records) {
        r.samples = filtered_samples(r.samples, s.measured_filter);
        for (SaccadeRecord& c : r.corrections) c.samples = filtered_samples(c.samples, s.measured_filter);
      }
      provenance.velocity_filter = filter_provenance(s.measured_filter);
    }
    ExperimentResult r = paradigm_result(s.name, std::move(records), provenance);
    r.planned = p.goals.size();
    return r;
  }
  ExperimentResult r;
  r.experiment = s.name;
  r.provenance = s.provenance;
  if (s.name == "motor-noise") {
    MotorNoiseResult m = motor_noise_experiment(*saccades, s.plant, s.out, s.base, s.seed, {}, progress);
    r.comparison = compare_motor_noise(m);
    r.headlines = motor_noise_headlines(m);
    r.data = std::move(m);
    return r;
  }
  const PlantModel model(s.plant);
  const PretensionSolver pre(model);
  auto take = [&r](auto result) {
    if constexpr (std::is_same_v<decltype(result), PreferredTorsionResult>)
      r.comparison = compare_preferred_torsion_with_seeds(result);
    else
      r.comparison = compare_stimulation_with_seeds(result);
    r.data = std::move(result);
  };
  if (s.name == "preferred-torsion")
    take(preferred_torsion(pre, s.out));
  else if (s.name == "stimulation-lr-mr")
    take(stimulation_lr_mr(pre, physics, s.out));
  else if (s.name == "stimulation-so")
    take(stimulation_so(pre, physics, s.out));
  else
    take(half_angle(pre, physics, s.out));
  return r;
}

}  // namespace eyeplant
