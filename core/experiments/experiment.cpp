#include "eyeplant/experiments/experiment.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "eyeplant/io/csv.hpp"
#include "eyeplant/sim/motor_noise.hpp"

namespace eyeplant {

namespace {
SaccadeRecord record_from(const std::string& name, const PlanRequest& req, const Saccade& r) {
  SaccadeRecord rec;
  rec.name = name;
  rec.start = req.start;
  rec.goal = req.goal;
  rec.samples = r.execution.trajectory.samples;
  rec.commands = r.driving_commands();
  rec.feedback = r.execution.feedback;
  for (std::size_t n = 0; n < r.corrections.size(); ++n)
    rec.corrections.push_back(
        record_from(corrective_name(name, n + 1), r.corrections[n].request, r.corrections[n].saccade));
  return rec;
}

SaccadeRecord read_record(const std::filesystem::path& dir, std::size_t index, const std::string& name,
                          const Vec3& goal, bool feedback) {
  SaccadeRecord rec;
  rec.name = name;
  rec.goal = goal;
  rec.feedback = feedback;
  TrajectoryFile t = read_trajectory_csv((dir / "trajectories" / (std::to_string(index) + ".csv")).string());
  rec.samples = std::move(t.samples);
  rec.commands = std::move(t.commands);
  if (rec.samples.empty())
    throw std::runtime_error("the trajectory of saccade " + std::to_string(index) + " in " + dir.string() +
                             " is empty");
  rec.start = rec.samples.front().r;
  return rec;
}

SaccadeRecord read_record(const std::filesystem::path& dir, const SaccadeRow& row) {
  return read_record(dir, row.index, row.name, rvec_from_az_el_deg(row.goal_az_deg, row.goal_el_deg), row.feedback);
}

// The table's corrective saccades of the primary saccade `primary`, read back in the table's order.
std::vector<SaccadeRecord> read_corrections(const std::filesystem::path& dir, const std::vector<SaccadeRow>& rows,
                                            std::size_t primary) {
  std::vector<SaccadeRecord> out;
  for (const SaccadeRow& row : rows)
    if (row.corrective && row.primary == primary && row.status == "ok") out.push_back(read_record(dir, row));
  return out;
}
}  // namespace

std::string corrective_name(const std::string& primary, std::size_t n) { return primary + "-c" + std::to_string(n); }

std::vector<SaccadeRecord> load_records(const std::filesystem::path& dir) {
  std::map<std::size_t, SaccadeRecord> by_index;
  const std::vector<SaccadeRow> rows = read_saccade_table(dir);
  for (const SaccadeRow& row : rows)
    if (row.status == "ok" && !row.corrective) {  // failed plans have no trajectory to analyse
      by_index[row.index] = read_record(dir, row);
      by_index[row.index].corrections = read_corrections(dir, rows, row.index);
    }
  std::vector<SaccadeRecord> out;
  for (auto& [i, r] : by_index) out.push_back(std::move(r));
  return out;
}

std::vector<SaccadeRecord> run_paradigm(SaccadeService& service, const Paradigm& p, const std::filesystem::path& dir,
                                        const ExperimentProgress& progress, const PlanRequest& base) {
  SaccadeTable table(dir);
  const std::vector<SaccadeRow> held = read_saccade_table(dir);
  std::map<std::size_t, SaccadeRecord> records;
  auto request = [&](std::size_t i, const Vec3& start) {
    PlanRequest req = base;
    req.start = start;
    req.goal = p.goals[i].goal;
    req.execution.noise_seed =
        derived_seed(base.execution.noise_seed, i);  // each saccade its own draw of the motor noise
    return req;
  };
  // what an earlier, interrupted run already did is read back (failed plans have no trajectory)
  auto resumed = [&](std::size_t i) {
    if (!table.done().count(i)) return false;
    const auto row =
        std::find_if(held.begin(), held.end(), [&](const SaccadeRow& r) { return r.index == i && !r.corrective; });
    if (row != held.end() && row->status == "ok") {
      SaccadeRecord rec = read_record(dir, i, p.goals[i].name, p.goals[i].goal, row->feedback);
      rec.corrections = read_corrections(dir, held, i);
      records.emplace(i, std::move(rec));
    }
    if (progress) progress(i, p.goals[i].name, nullptr, "");
    return true;
  };
  auto record = [&](std::size_t i, const PlanRequest& req, const Saccade& r, const std::string& source) {
    table.add(i, p.goals[i].name, req, r, source);
    // its corrective saccades after it, each indexed past the paradigm's goals
    for (std::size_t n = 0; n < r.corrections.size(); ++n)
      table.add(p.goals.size() + table.corrective_rows(), corrective_name(p.goals[i].name, n + 1),
                r.corrections[n].request, r.corrections[n].saccade, source, i);
    if (progress) progress(i, p.goals[i].name, &r, source);
    if (r.ok()) records.emplace(i, record_from(p.goals[i].name, req, r));  // a failed plan is left out of the analyses
  };
  if (p.continuous) {
    Vec3 start = Vec3::Zero();
    for (std::size_t i = 0; i < p.goals.size(); ++i) {
      if (!resumed(i)) {
        const std::vector<PlanRequest> one = {request(i, start)};
        service.run(one, [&](std::size_t, Saccade r, const std::string& source) { record(i, one[0], r, source); });
      }
      // in a chain the next saccade starts where this one (or its last corrective saccade) ended; after a failed plan
      // the eye stays where it was
      if (const auto it = records.find(i); it != records.end())
        start = (it->second.corrections.empty() ? it->second : it->second.corrections.back()).samples.back().r;
    }
  } else {
    std::vector<std::size_t> todo;
    std::vector<PlanRequest> requests;
    for (std::size_t i = 0; i < p.goals.size(); ++i)
      if (!resumed(i)) {
        todo.push_back(i);
        requests.push_back(request(i, Vec3::Zero()));
      }
    service.run(requests,
                [&](std::size_t k, Saccade r, const std::string& source) { record(todo[k], requests[k], r, source); });
  }
  std::vector<SaccadeRecord> out;
  for (auto& [i, r] : records) out.push_back(std::move(r));
  return out;
}

}  // namespace eyeplant
