// A disk that fills while an experiment, a batch or a sweep writes its results (issue 35): on a tmpfs of the test's
// own (a private mount namespace; root only, skipped with a message otherwise) filled so that only part of the final
// outputs fit. Every command exits non-zero naming ENOSPC, leaves no temporary, and every file it left is whole: the
// same size as in a run with room (JSON parses); once room is made, the same command resumes and completes.
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mount.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "service_env.hpp"

using namespace eyeplant;
using eyeplant::test::Process;

namespace {
namespace fs = std::filesystem;

// The disk space each file takes (its blocks, as tmpfs counts them).
std::map<std::string, std::uintmax_t> sizes(const fs::path& dir) {
  std::map<std::string, std::uintmax_t> out;
  for (const auto& f : fs::recursive_directory_iterator(dir))
    if (f.is_regular_file()) out[fs::relative(f.path(), dir).string()] = fs::file_size(f.path());
  return out;
}

std::uintmax_t blocks(const fs::path& dir) {
  std::uintmax_t n = 0;
  for (const auto& [name, size] : sizes(dir)) n += (size + 4095) / 4096 * 4096;
  return n;
}

// A tmpfs of 64 MiB at `dir` in this test process's own mount namespace (gone with the process).
class SmallDisk {
 public:
  explicit SmallDisk(const fs::path& dir) : dir_(dir) {
    fs::create_directories(dir);
    ok_ = geteuid() == 0 && unshare(CLONE_NEWNS) == 0 &&
          mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0 &&
          mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64m") == 0;
  }
  bool ok() const { return ok_; }
  // Empties the disk, then fills it but for `free` bytes.
  void leave_free(std::uintmax_t free) {
    for (const auto& e : fs::directory_iterator(dir_)) fs::remove_all(e.path());
    const std::uintmax_t fill = 64u * 1024 * 1024 - free;
    std::ofstream f(dir_ / "filler", std::ios::binary);
    const std::string block(1 << 20, 'x');
    for (std::uintmax_t left = fill; left > 0;) {
      const std::uintmax_t n = std::min<std::uintmax_t>(left, block.size());
      f.write(block.data(), static_cast<std::streamsize>(n));
      left -= n;
    }
  }
  void make_room() { fs::remove(dir_ / "filler"); }

 private:
  fs::path dir_;
  bool ok_ = false;
};

// What a command left in `got` against the files of a run with room (`whole`): no temporary, every file whole.
void expect_whole_or_absent(const fs::path& got, const fs::path& whole) {
  const auto room = sizes(whole);
  for (const auto& [name, size] : sizes(got)) {
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "a temporary was left: " << name;
    EXPECT_EQ(name.find(".part"), std::string::npos) << "a temporary was left: " << name;
    if (name.ends_with(".json")) {
      std::ifstream in(got / name);
      EXPECT_TRUE(nlohmann::json::accept(in)) << name << " is not whole JSON";
    } else if (room.count(name) && name != "saccades.csv" && name.find("figures/") != 0) {
      EXPECT_EQ(size, room.at(name)) << name << " is cut short";
    } else if (name.find("figures/") == 0 && name.ends_with(".png")) {
      std::ifstream in(got / name, std::ios::binary);
      const std::string b((std::istreambuf_iterator<char>(in)), {});
      EXPECT_TRUE(b.size() > 12 && b.compare(b.size() - 8, 4, "IEND") == 0) << name << " is not a whole PNG";
    } else if (name.ends_with(".mat")) {
      EXPECT_GE(size, room.at(name)) << name << " is cut short";
    }
  }
}

// Runs `with_room` (into `whole`), then `on_disk` (into `out` on the small disk) with the free space at `share` of the
// final outputs (all but saccades.csv, trajectories/ and run.json), then `on_disk` again with room.
void fill_during_final_outputs(const std::vector<std::string>& with_room, const std::vector<std::string>& on_disk,
                               const fs::path& whole, const fs::path& out, SmallDisk& disk, double share,
                               const std::string& log) {
  if (!fs::exists(whole)) {
    const auto [rc, said] = test::run(with_room, log + ".room");
    ASSERT_EQ(rc, 0) << said;
  }
  std::uintmax_t saccades = 0;
  for (const auto& [name, size] : sizes(whole))
    if (name == "saccades.csv" || name == "run.json" || name.find("trajectories/") == 0)
      saccades += (size + 4095) / 4096 * 4096;
  const std::uintmax_t final_outputs = blocks(whole) - saccades;
  fs::remove_all(out);
  disk.leave_free(saccades + static_cast<std::uintmax_t>(share * static_cast<double>(final_outputs)));
  const auto [rc, said] = test::run(on_disk, log, std::chrono::seconds(180));
  EXPECT_NE(rc, 0) << said;
  EXPECT_NE(said.find("No space left on device (ENOSPC"), std::string::npos) << said;
  expect_whole_or_absent(out, whole);
  disk.make_room();
  const auto [again, resumed] = test::run(on_disk, log + ".again", std::chrono::seconds(180));
  ASSERT_EQ(again, 0) << resumed;
  // the saccades were all kept: analysed again, not planned again
  EXPECT_NE(resumed.find("all 24 saccades were done by an earlier run"), std::string::npos) << resumed;
  expect_whole_or_absent(out, whole);
  EXPECT_EQ(sizes(out).size(), sizes(whole).size()) << "the resumed run's files are the run with room's";
}
}  // namespace

TEST(FullDisk, AnExperimentsAndABatchsFinalFilesAreWholeOrAbsentAndResume) {
  const test::ServiceEnv env("full_disk", 156);
  SmallDisk disk(env.dir + "/disk");
  if (!disk.ok()) GTEST_SKIP() << "needs root to mount a small tmpfs in a mount namespace of its own";
  const std::string whole = env.dir + "/whole";
  const std::vector<std::string> experiment = {EYEPLANT_BIN, "experiment", "targets-24",
                                               "--planner",  "linear",     "--out"};
  for (const double share : {0.1, 0.5, 0.9}) {
    std::vector<std::string> room = experiment, small = experiment;
    room.push_back(whole);
    small.push_back(env.dir + "/disk/out");
    fill_during_final_outputs(room, small, whole, env.dir + "/disk/out", disk, share,
                              env.dir + "/experiment-" + std::to_string(share) + ".log");
  }
  auto server = env.server("s1");
  const std::string batch_whole = env.dir + "/batch-whole";
  const auto batch = [&](const std::string& out) {
    return env.client({"batch", "--experiment", "targets-24", "--planner", "linear", "--out", out});
  };
  fill_during_final_outputs(batch(batch_whole), batch(env.dir + "/disk/batch"), batch_whole, env.dir + "/disk/batch",
                            disk, 0.5, env.dir + "/batch.log");
}

// A sweep on a full disk stops (the old one retried a cell 23 543 times in 300 s, leaving a temporary per try) and
// marks no cell done whose files are not whole; with room, the rerun finishes every cell.
TEST(FullDisk, ASweepStopsOnAFullDiskAndAResumeFinishesIt) {
  const test::ServiceEnv env("full_disk_sweep", 157);
  SmallDisk disk(env.dir + "/disk");
  if (!disk.ok()) GTEST_SKIP() << "needs root to mount a small tmpfs in a mount namespace of its own";
  auto server = env.server("s1");
  const std::string spec = env.dir + "/spec.json", out = env.dir + "/disk/sweep";
  std::ofstream(spec) << R"({"experiment": "targets-24", "planner": "linear", "grid": {"beta": [0.006, 0.008, 0.01]}})";
  const auto sweep = env.client({"sweep", spec, "--out", out, "--parallel", "2"});
  disk.leave_free(600 * 1024);  // about a cell and a half
  const auto started = std::chrono::steady_clock::now();
  const auto [rc, said] = test::run(sweep, env.dir + "/sweep.log", std::chrono::seconds(120));
  EXPECT_NE(rc, 0) << said;
  EXPECT_NE(rc, -1) << "the sweep did not stop on a full disk: " << said;
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(90));
  EXPECT_NE(said.find("ENOSPC"), std::string::npos) << said;
  EXPECT_NE(said.find("the sweep stop"), std::string::npos) << said;
  for (const auto& f : fs::recursive_directory_iterator(out))
    EXPECT_EQ(f.path().filename().string().find(".tmp."), std::string::npos) << f.path();
  for (const auto& cell : fs::directory_iterator(out + "/cells"))
    if (fs::exists(cell.path() / "done")) {
      std::ifstream in(cell.path() / "summary.json");
      EXPECT_TRUE(nlohmann::json::accept(in)) << cell.path();
      EXPECT_TRUE(fs::exists(cell.path() / "figures" / "main_sequence.png")) << cell.path();
    }
  disk.make_room();
  const auto [again, finished] = test::run(sweep, env.dir + "/sweep-again.log", std::chrono::seconds(180));
  ASSERT_EQ(again, 0) << finished;
  for (const auto& cell : fs::directory_iterator(out + "/cells")) EXPECT_TRUE(fs::exists(cell.path() / "done"));
  std::ifstream in(out + "/sweep.json");
  EXPECT_EQ(nlohmann::json::parse(in)["cells"].size(), 3u);
}
