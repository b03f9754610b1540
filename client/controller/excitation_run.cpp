#include "controller/excitation_run.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "eyeplant/robot/recording.hpp"

namespace eyeplant::controller {

namespace {
using Clock = std::chrono::steady_clock;

// One trajectory of the play: where its points lie in the commands, and the bridge's statuses while it played, each
// (states published S, points played P): the bridge publishes its status after the period's state, so state S is the
// one of the period in which point P - 1 was sent.
struct Piece {
  std::size_t begin = 0, n = 0, played = 0;
  std::uint64_t first_sequence = 0;
  std::vector<std::pair<std::uint64_t, std::size_t>> marks;
};

// The state sequence number of the piece's point 0, by the newest status at or before state `seq` (else the first).
std::int64_t point0_state(const Piece& p, std::uint64_t seq) {
  auto at = [](const std::pair<std::uint64_t, std::size_t>& m) {
    return static_cast<std::int64_t>(m.first) - static_cast<std::int64_t>(m.second) + 1;
  };
  std::int64_t s0 = at(p.marks.front());
  for (const auto& m : p.marks)
    if (m.first <= seq) s0 = at(m);
  return s0;
}

// A row as the bridge's recorder writes it, the bridge's mode left empty; the robot's time is the state's period.
void append_row(std::string& csv, const MeasuredState& s, double period_ms, std::uint64_t sent_seq, const Vec6& u) {
  RobotMeasurement m;
  m.t_ms = static_cast<double>(s.sequence) * period_ms;
  m.r = s.r, m.w = s.w, m.motor = s.motor, m.tension = s.tension;
  m.command_sequence = s.command_sequence;
  const RecordedCommand cmd{sent_seq, u};  // the command in, and the same out: a checked trajectory is not clamped
  append_recording_row(csv, s.sequence, m.t_ms, std::nullopt, &cmd, u, s.sequence, &m);
}

// Plays one piece and waits for it: its statuses noted, the states appended; why it stopped the play, or empty.
std::string play_piece(RobotStream& robot, std::span<const Vec6> u, Piece& p, std::vector<MeasuredState>& states,
                       Clock::time_point& last_state, std::chrono::milliseconds silence,
                       const std::function<void(std::size_t)>& tick) {
  p.first_sequence = robot.send_trajectory(u.subspan(p.begin, p.n)).front().sequence;
  const std::uint64_t id = robot.last_trajectory_id();
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const std::vector<MeasuredState> got = robot.take_states();
    const auto now = Clock::now();
    if (!got.empty()) last_state = now;
    states.insert(states.end(), got.begin(), got.end());
    if (const auto st = robot.status(); st && st->trajectory_id == id) {
      using wire::TrajectoryState;
      if (st->trajectory_state == TrajectoryState::Playing && st->trajectory_point > 0 &&
          (p.marks.empty() || p.marks.back().first != st->states_published)) {
        p.marks.emplace_back(st->states_published, st->trajectory_point);
        p.played = st->trajectory_point;
      }
      if (st->trajectory_state == TrajectoryState::Done) {
        p.played = p.n;
        return {};
      }
      if (st->trajectory_state == TrajectoryState::Aborted || st->trajectory_state == TrajectoryState::Refused) {
        p.played = std::min(p.played, st->trajectory_point);
        return std::string("the bridge ") + wire::trajectory_state_name(st->trajectory_state) +
               " the excitation's trajectory: " + st->trajectory_message;
      }
    }
    if (now - last_state > silence)
      return "the bridge sent no state for " + std::to_string(silence.count()) + " ms (stopped, or its robot down)";
    tick(p.begin + p.played);
  }
}

// Which command each state's period had: its index in the commands and the sequence it was sent under.
struct Lined {
  std::size_t index = 0;
  std::uint64_t sent = 0;  // 0: before the play (the motors on the first command, the bridge's hold)
};

// By the bridge's clock (it plays the points): from the period before the first point through the last point played;
// between two pieces the motors keep the last point. Stops, saying why in `stopped`, at a state that shows a point
// applied before it was sent (the states then do not line up with the commands past it).
std::vector<std::pair<const MeasuredState*, Lined>> by_bridge_clock(const std::vector<Piece>& pieces,
                                                                    const std::vector<MeasuredState>& states,
                                                                    std::string& stopped) {
  std::vector<std::pair<const MeasuredState*, Lined>> out;
  std::size_t pi = 0;
  for (const MeasuredState& s : states) {
    while (pi + 1 < pieces.size() && static_cast<std::int64_t>(s.sequence) >= point0_state(pieces[pi + 1], s.sequence))
      ++pi;
    const Piece& p = pieces[pi];
    const std::int64_t k = static_cast<std::int64_t>(s.sequence) - point0_state(p, s.sequence);
    if (k < -1) continue;                                        // before the play
    const bool held = k >= static_cast<std::int64_t>(p.played);  // after the piece: its last point kept
    if (held && (p.played < p.n || pi + 1 == pieces.size())) break;
    const std::size_t i = k < 0 ? p.begin : p.begin + (held ? p.n - 1 : static_cast<std::size_t>(k));
    const std::uint64_t sent = k < 0 ? 0 : p.first_sequence + (i - p.begin);
    if (k >= 0 && s.command_sequence > sent) {
      stopped = "state " + std::to_string(s.sequence) + " shows command " + std::to_string(s.command_sequence) +
                " applied before it was sent: the states cannot be lined up with the commands beyond it";
      break;
    }
    out.push_back({&s, {i, sent}});
  }
  return out;
}

// By the robot's own account (it plays the points on its own clock: the bridge only relays them): each state with
// the point it reports its motors held, and the state before the first such one on the first command.
std::vector<std::pair<const MeasuredState*, Lined>> by_robot_report(const std::vector<Piece>& pieces,
                                                                    const std::vector<MeasuredState>& states) {
  std::vector<std::pair<const MeasuredState*, Lined>> out;
  const MeasuredState* before = nullptr;
  for (const MeasuredState& s : states) {
    const Piece* p = nullptr;
    for (const Piece& q : pieces)
      if (s.command_sequence >= q.first_sequence && s.command_sequence < q.first_sequence + q.n) p = &q;
    if (!p) {
      if (out.empty()) before = &s;
      continue;
    }
    if (out.empty() && before) out.push_back({before, {0, 0}});
    out.push_back({&s, {p->begin + (s.command_sequence - p->first_sequence), s.command_sequence}});
  }
  return out;
}

void write_rows(std::span<const Vec6> u, const std::vector<Piece>& pieces, std::vector<MeasuredState> states,
                bool robot_plays, double period_ms, PlayedRecording& out) {
  std::sort(states.begin(), states.end(), [](const auto& a, const auto& b) { return a.sequence < b.sequence; });
  states.erase(
      std::unique(states.begin(), states.end(), [](const auto& a, const auto& b) { return a.sequence == b.sequence; }),
      states.end());
  const auto rows = robot_plays ? by_robot_report(pieces, states) : by_bridge_clock(pieces, states, out.stopped);
  out.csv = std::string(kRecordHeader) + "\n";
  for (const auto& [s, l] : rows) append_row(out.csv, *s, period_ms, l.sent, u[l.index]);
  out.rows = rows.size();
}
}  // namespace

PlayedRecording play_and_record(RobotStream& robot, const wire::RobotStatusInfo& status, std::span<const Vec6> u,
                                const std::function<void(double, double)>& progress, std::chrono::milliseconds silence,
                                std::size_t chunk) {
  if (u.empty() || chunk == 0) throw std::invalid_argument("play_and_record: nothing to play");
  const double period_ms = 1e3 / status.rate_hz, total_s = static_cast<double>(u.size()) * period_ms * 1e-3;
  const std::size_t n_pieces = (u.size() + chunk - 1) / chunk, size = (u.size() + n_pieces - 1) / n_pieces;
  std::vector<Piece> pieces;
  std::vector<MeasuredState> states;
  PlayedRecording out;
  robot.take_states();  // what came before is not the play's
  auto last_state = Clock::now(), next_report = Clock::now() + std::chrono::seconds(1);
  const auto tick = [&](std::size_t played) {
    if (!progress || Clock::now() < next_report) return;
    next_report += std::chrono::seconds(1);
    progress(static_cast<double>(played) * period_ms * 1e-3, total_s);
  };
  for (std::size_t b = 0; b < u.size() && out.stopped.empty(); b += size) {
    Piece p;
    p.begin = b;
    p.n = std::min(size, u.size() - b);
    out.stopped = play_piece(robot, u, p, states, last_state, silence, tick);
    if (p.marks.empty() && !status.robot_plays_trajectories) {
      if (out.stopped.empty())
        out.stopped =
            "the bridge's status never showed a trajectory playing: its states cannot be lined up with the "
            "commands";
      break;
    }
    out.played_s += static_cast<double>(p.played) * period_ms * 1e-3;
    pieces.push_back(std::move(p));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // the last states on their way
  const std::vector<MeasuredState> last = robot.take_states();
  states.insert(states.end(), last.begin(), last.end());
  if (pieces.empty()) {
    out.csv = std::string(kRecordHeader) + "\n";
    return out;
  }
  write_rows(u, pieces, std::move(states), status.robot_plays_trajectories, period_ms, out);
  return out;
}

}  // namespace eyeplant::controller
