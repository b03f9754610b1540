#include "eyeplant/io/saccade_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/printed.hpp"
#include "eyeplant/io/csv.hpp"

namespace eyeplant {

namespace {
// The version before corrective saccades; this one adds kind (primary, corrective), primary and feedback.
constexpr const char* kHeaderBefore =
    "index,name,status,start_az_deg,start_el_deg,goal_az_deg,goal_el_deg,end_az_deg,end_el_deg,end_torsion_deg,"
    "amplitude_deg,direction_deg,duration_ms,peak_velocity_deg_s,final_error_deg,slack,settles,plan_time_ms,source";
const std::string kHeader = std::string(kHeaderBefore) + ",kind,primary,feedback";
constexpr std::size_t kCellsBefore = 19, kCells = 22;

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> c;
  std::string cell;
  std::istringstream cells(line);
  while (std::getline(cells, cell, ',')) c.push_back(cell);
  return c;
}

// The header of DIR/saccades.csv: this version's (true) or the one before (false); throws for any other.
bool header_is_current(std::istream& in, const std::filesystem::path& path, const char* hint) {
  std::string line;
  std::getline(in, line);
  if (line == kHeader || line == kHeaderBefore) return line == kHeader;
  throw std::runtime_error("'" + path.string() + "' is not a saccades.csv of this version" + hint);
}

// A table of the version before, rewritten in this one: its complete rows are primaries without feedback (a partial
// last row of an interrupted write is left out).
void rewrite_in_this_version(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line, text = kHeader + "\n";
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::vector<std::string> c = cells_of(line);
    if (c.size() == kCellsBefore) text += line + ",primary," + c[0] + ",0\n";
  }
  in.close();
  write_file_atomically(path, text);
}
}  // namespace

std::vector<SaccadeRow> read_saccade_table(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "saccades.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("no saccades.csv in " + dir.string());
  const bool current = header_is_current(in, path, "");
  std::vector<SaccadeRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = cells_of(line);
    if (c.size() != (current ? kCells : kCellsBefore)) continue;  // the partial row of an interrupted write
    SaccadeRow r{std::stoul(c[0]), c[1], c[2], c[18], std::stod(c[5]), std::stod(c[6]), c[16] == "1", std::stod(c[17])};
    r.primary = current ? std::stoul(c[20]) : r.index;
    r.corrective = current && c[19] == "corrective";
    r.feedback = current && c[21] == "1";
    rows.push_back(r);
  }
  return rows;
}

std::size_t primary_rows(const std::vector<SaccadeRow>& rows) {
  return static_cast<std::size_t>(
      std::count_if(rows.begin(), rows.end(), [](const SaccadeRow& r) { return !r.corrective; }));
}

SaccadeTable::SaccadeTable(const std::filesystem::path& dir) : dir_(dir) {
  std::filesystem::create_directories(dir / "trajectories");
  const std::filesystem::path path = dir / "saccades.csv";
  const bool existed = std::filesystem::exists(path) && std::filesystem::file_size(path) > 0;
  bool partial_last_line = false;
  if (existed) {
    std::ifstream in(path);
    if (!header_is_current(in, path, "; use another --out")) {
      in.close();
      rewrite_in_this_version(path);
    }
    // a row counts only when complete (an interrupted write leaves a partial last line)
    for (const SaccadeRow& r : read_saccade_table(dir)) {
      if (r.corrective)
        ++corrective_;
      else
        done_.insert(r.index);
    }
    std::ifstream tail(path, std::ios::binary);
    tail.seekg(-1, std::ios::end);
    partial_last_line = tail.get() != '\n';
  }
  f_ = std::fopen(path.c_str(), "a");
  if (!f_) throw std::runtime_error("cannot write '" + path.string() + "'");
  if (!existed) std::fprintf(f_, "%s\n", kHeader.c_str());
  if (partial_last_line) std::fputc('\n', f_);  // close the interrupted row; it stays incomplete and is ignored
  if (std::fflush(f_) != 0) throw WriteError(path, errno);
}

namespace {
std::mutex& rows_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

std::unique_lock<std::mutex> hold_saccade_rows() { return std::unique_lock(rows_mutex()); }

SaccadeTable::~SaccadeTable() {
  if (f_) std::fclose(f_);
}

void SaccadeTable::add(std::size_t index, const std::string& name, const PlanRequest& req, const Saccade& r,
                       const std::string& source, std::optional<std::size_t> corrects) {
  const auto& samples = r.execution.trajectory.samples;
  // the trajectory first, complete (written aside, then renamed), so that a row always has its trajectory
  if (!samples.empty()) {
    const std::filesystem::path path = dir_ / "trajectories" / (std::to_string(index) + ".csv");
    write_trajectory_csv(path.string(), r.execution.trajectory, 0.0, false, r.driving_commands());
  }
  const Vec3 end = samples.empty() ? req.start : samples.back().r;
  // the saccade's rotation (001 eq. 5) from start to end, as horizontal and vertical components
  const Vec3 rot = rvec_rotation_between(req.start, end);
  const double h = azimuth_deg(rot), v = elevation_deg(rot);
  const std::lock_guard row_lock(rows_mutex());
  std::fprintf(f_, "%zu,%s,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%d,%.2f,%.4f,%d,%d,%.3f,%s,%s,%zu,%d\n",
               index, name.c_str(), to_string(r.status), printed(azimuth_deg(req.start), 4),
               printed(elevation_deg(req.start), 4), printed(azimuth_deg(req.goal), 4),
               printed(elevation_deg(req.goal), 4), printed(azimuth_deg(end), 4), printed(elevation_deg(end), 4),
               printed(2.0 * std::atan(end.x()) * kDegPerRad, 4), printed(std::hypot(h, v), 4),
               printed(std::atan2(v, h) * kDegPerRad, 3), r.plan.duration_ms, r.execution.metrics.peak_velocity_deg_s,
               r.execution.metrics.final_error_deg, r.execution.metrics.slack ? 1 : 0,
               r.execution.metrics.settles ? 1 : 0, r.plan.plan_time_ms, source.c_str(),
               corrects ? "corrective" : "primary", corrects.value_or(index), r.execution.feedback ? 1 : 0);
  // a row cut short by a full disk stays incomplete and is ignored on resumption (see the constructor)
  if (std::fflush(f_) != 0 || std::ferror(f_)) throw WriteError(dir_ / "saccades.csv", errno);
  if (corrects)
    ++corrective_;
  else
    done_.insert(index);
}

}  // namespace eyeplant
