#include "eyeplant/linearize/tracking_lqr.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "eyeplant/linearize/rhs_jacobian.hpp"

namespace eyeplant {

namespace {
PlantState plant_state(const TrackedState& s) {
  PlantState p = PlantState::at_rest(s.r);
  p.eye_omega_body = p.eye_in_head.toRotationMatrix().transpose() * s.w;  // eye only: w_head = R w_body
  return p;
}

bool within(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
}  // namespace

std::string tracking_weights_violation(const TrackingWeights& w) {
  for (double v : {w.orientation, w.velocity, w.command, w.final_scale})
    if (!within(v, 1e-6, 1e12)) return "the feedback weights must be finite and within 1e-6..1e12";
  return {};
}

TrackingError tracking_error(const TrackedState& planned, const TrackedState& measured) {
  const PlantState p = plant_state(planned), m = plant_state(measured);
  TrackingError dx;
  dx.head<3>() = log_map(p.eye_in_head.conjugate() * m.eye_in_head);  // R = R_bar exp(eta^)
  dx.tail<3>() = m.eye_omega_body - p.eye_omega_body;
  return dx;
}

LinearPlant tracking_step(const PlantModel& model, const TrackedState& planned, const Vec6& u, double dt) {
  const PlantState s = plant_state(planned);
  RhsJacobianX a;
  RhsJacobianU b;
  rhs_jacobians(model, s.to_vector(), u, a, b);
  // d q / d eta of q = q_bar (x) (1, eta / 2): the right inverse of local_rotation_of_quaternion
  const Quat& q = s.eye_in_head;
  Eigen::Matrix<double, 4, 3> dq_deta;
  dq_deta << -q.x(), -q.y(), -q.z(), q.w(), -q.z(), q.y(), q.z(), q.w(), -q.x(), -q.y(), q.x(), q.w();
  dq_deta *= 0.5;
  LinearPlant c;
  c.A = Eigen::MatrixXd::Zero(6, 6);
  c.B = Eigen::MatrixXd::Zero(6, 6);
  c.A.block<3, 3>(0, 0) = -skew(s.eye_omega_body);
  c.A.block<3, 3>(0, 3) = Mat3::Identity();
  c.A.block<3, 3>(3, 0) = a.block<3, 4>(4, 0) * dq_deta;
  c.A.block<3, 3>(3, 3) = a.block<3, 3>(4, 4);
  c.B.block<3, 6>(3, 0) = b.block<3, 6>(4, 0);
  return discretize(c, dt);
}

std::vector<Eigen::MatrixXd> finite_horizon_lqr(const std::vector<LinearPlant>& steps, const Eigen::MatrixXd& q,
                                                const Eigen::MatrixXd& r, const Eigen::MatrixXd& q_final) {
  const Eigen::Index n = q.rows(), m = r.rows();
  if (q.cols() != n || q_final.rows() != n || q_final.cols() != n || r.cols() != m)
    throw std::invalid_argument("LQR: the cost matrices' sizes do not match");
  for (const LinearPlant& s : steps)
    if (s.A.rows() != n || s.A.cols() != n || s.B.rows() != n || s.B.cols() != m)
      throw std::invalid_argument("LQR: a step's A or B does not match the costs' sizes");
  if (r.llt().info() != Eigen::Success) throw std::invalid_argument("LQR: R must be positive definite");
  std::vector<Eigen::MatrixXd> k(steps.size());
  Eigen::MatrixXd p = q_final;
  for (std::size_t i = steps.size(); i-- > 0;) {
    const Eigen::MatrixXd& a = steps[i].A;
    const Eigen::MatrixXd& b = steps[i].B;
    const Eigen::MatrixXd bp = b.transpose() * p;
    k[i] = (r + bp * b).ldlt().solve(bp * a);  // K = (R + B'PB)^-1 B'PA
    p = q + a.transpose() * p * (a - b * k[i]);
    p = 0.5 * (p + p.transpose()).eval();
  }
  return k;
}

std::vector<TrackingGain> tracking_gains(const PlantModel& model, const std::vector<TrackedState>& states,
                                         const std::vector<Vec6>& commands, const TrackingWeights& w) {
  if (model.has_head()) throw std::invalid_argument("feedback gains are for the eye alone, not a plant with the head");
  if (commands.empty() || states.size() != commands.size() + 1)
    throw std::invalid_argument("feedback gains: a plan of N commands needs N + 1 states");
  if (const std::string why = tracking_weights_violation(w); !why.empty()) throw std::invalid_argument(why);
  const double dt = model.params().integrator.sample_time;
  std::vector<LinearPlant> steps;
  steps.reserve(commands.size());
  for (std::size_t k = 0; k < commands.size(); ++k) {
    if (!states[k].r.allFinite() || !states[k].w.allFinite() || !commands[k].allFinite())
      throw std::invalid_argument("feedback gains: point " + std::to_string(k) + " of the plan is not finite");
    steps.push_back(tracking_step(model, states[k], commands[k], dt));
  }
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(6, 6);
  q.diagonal() << Vec3::Constant(w.orientation), Vec3::Constant(w.velocity);
  const Eigen::MatrixXd r = w.command * Eigen::MatrixXd::Identity(6, 6);
  const std::vector<Eigen::MatrixXd> k = finite_horizon_lqr(steps, q, r, w.final_scale * q);
  std::vector<TrackingGain> out(k.size());
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (!k[i].allFinite())
      throw std::runtime_error("feedback gains: the gain at point " + std::to_string(i) + " is not finite");
    out[i] = k[i];
  }
  return out;
}

}  // namespace eyeplant
