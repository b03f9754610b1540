#include "eyeplant/identify/trajectory_residuals.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/linearize/rk4_linearization.hpp"
#include "eyeplant/plant/plant_ranges.hpp"

namespace eyeplant {

namespace {
bool straight(const PlantParams& p, int m) { return !p.cable_wrapping && !(p.pulleys.enabled && m < kRecti); }

// d tau_body / d P_m (head frame) or d tau_body / d Q_m (eye frame) of cable m, in the eye frame: tau = Q x T(l) phi
// with d = P - R Q (002 eqs. S3-S5).
Mat3 insertion_torque_jacobian(const PlantModel& model, const PlantData& pd, const Mat3& r, const Vec6& u, int m,
                               bool eye) {
  const PlantParams& p = model.params();
  const CableParams& c = p.cables[m];
  if (straight(p, m)) {
    const Vec3& q = pd.insertion[m];  // R Q_m
    const Vec3 d = c.head_insertion - q, phi = d / d.norm();
    const double kl = p.cable_stiffness / c.rest_length, t = pd.tension(m);
    const Mat3 df_dd = kl * phi * phi.transpose() + (t / d.norm()) * (Mat3::Identity() - phi * phi.transpose());
    if (!eye) return r.transpose() * skew(q) * df_dd;
    return r.transpose() * (-skew(t * phi) - skew(q) * df_dd) * r;  // d(q x f) with dq = R dQ, dd = -dq
  }
  constexpr double h = 1e-7;  // m, of insertions ~3 cm: truncation and rounding both ~1e-10 relative
  auto torque = [&](const Vec3& step) {
    const CableEval e = model.eval_cable(m, r, u(m), c.eye_insertion + (eye ? step : Vec3::Zero()),
                                         c.head_insertion + (eye ? Vec3::Zero() : step));
    return Vec3(e.leaves.cross(e.tension * e.direction));
  };
  Mat3 j;
  for (int i = 0; i < 3; ++i)
    j.col(i) = r.transpose() * (torque(h * Vec3::Unit(i)) - torque(-h * Vec3::Unit(i))) / (2.0 * h);
  return j;
}

// d r / d q of the rotation vector r = v / w (either sign of the quaternion, 001 eq. 3) at the state's quaternion.
Eigen::Matrix<double, 3, 4> rvec_jacobian(const StateVec& x) {
  Eigen::Matrix<double, 3, 4> h;
  h.col(0) = -x.segment<3>(1) / (x(0) * x(0));
  h.rightCols<3>() = Mat3::Identity() / x(0);
  return h;
}

// The tangent S = d x / d p carried through the samples, and its workspace (no allocation per sample).
struct Tangent {
  explicit Tangent(Eigen::Index params) {
    s.setZero(kStateDim, params);
    pt = f = dk[0] = dk[1] = dk[2] = dk[3] = s;
  }
  ParameterJacobian s, pt, f, dk[4];
  PlantData pd;
};

// S over one sample: each substep's stages as RK4 takes them (dk_i = A_i (S + shift_i h dk_{i-1}) + F_i, S += h
// sum_i weight_i dk_i), then the renormalization's Jacobian. N: the state entries that move (7 without the head).
template <int N>
void advance_tangent(const PlantModel& model, std::span<const Rk4Stage> stages, const Vec6& u, const StateVec& pre,
                     std::span<const int> ps, Tangent& t) {
  const double h = model.params().integrator.sample_time / model.params().integrator.rk4_substeps;
  for (std::size_t j = 0; j < stages.size(); j += 4) {
    for (int i = 0; i < 4; ++i) {
      const Rk4Stage& st = stages[j + static_cast<std::size_t>(i)];
      rhs_parameter_jacobian(model, st.at, u, ps, t.f, t.pd);
      if (i == 0)
        t.pt = t.s;
      else
        t.pt = t.s + (kRk4Shift[i] * h) * t.dk[i - 1];
      t.dk[i].template topRows<N>().noalias() = st.a.template topLeftCorner<N, N>() * t.pt.template topRows<N>();
      t.dk[i].template topRows<N>() += t.f.template topRows<N>();
    }
    t.s += h * (kRk4Weight[0] * t.dk[0] + kRk4Weight[1] * t.dk[1] + kRk4Weight[2] * t.dk[2] + kRk4Weight[3] * t.dk[3]);
  }
  normalization_tangent(pre, t.s);
}

// The residuals, and with jac their sensitivities: one simulation for both.
void residuals(const PlantParams& plant, const IdentificationData& data, int latency, std::span<const int> ps,
               Eigen::VectorXd& out, Eigen::MatrixXd* jac) {
  const Eigen::Index rows = static_cast<Eigen::Index>(3 * data.periods());
  out.resize(rows);
  if (jac) jac->setZero(rows, static_cast<Eigen::Index>(ps.size()));
  const PlantModel model(plant);
  std::vector<Rk4Stage> stages(jac ? static_cast<std::size_t>(4 * plant.integrator.rk4_substeps) : 0);
  Tangent t(static_cast<Eigen::Index>(ps.size()));
  PlantData pd;
  StateVec x, pre;
  Eigen::Index k = 0;
  for (const IdentificationEpisode& e : data.episodes) {
    PlantState s0;
    s0.eye_in_head = quat_from_rvec(e.r[0]);
    s0.eye_omega_body = s0.eye_in_head.toRotationMatrix().transpose() * e.omega[0];
    x = s0.to_vector();
    t.s.setZero();
    bool in_range = true;
    for (std::size_t i = 1; i < e.r.size(); ++i, k += 3) {
      if (in_range) {
        const Vec6& u = e.command[i > static_cast<std::size_t>(latency) ? i - static_cast<std::size_t>(latency) : 0];
        rk4_sample(model, u, x, pre, stages, pd);
        if (jac && model.has_head())
          advance_tangent<kStateDim>(model, stages, u, pre, ps, t);
        else if (jac)
          advance_tangent<kEyeDim>(model, stages, u, pre, ps, t);
        in_range = state_in_range(plant.ranges, PlantState::from_vector(x));
      }
      if (!in_range) {
        out.segment<3>(k) = Vec3::Ones();  // constant: its rows of jac stay zero
        continue;
      }
      out.segment<3>(k) = PlantState::from_vector(x).eye_rvec() - e.r[i];
      if (jac) jac->middleRows<3>(k).noalias() = rvec_jacobian(x) * t.s.topRows<4>();
    }
  }
}
}  // namespace

void rhs_parameter_jacobian(const PlantModel& model, const StateVec& x, const Vec6& u, std::span<const int> ps,
                            ParameterJacobian& f, PlantData& pd) {
  const PlantParams& p = model.params();
  StateVec xdot;
  model.rhs(x, u, Vec3::Zero(), xdot, pd);
  const Mat3 r = Quat(x(0), x(1), x(2), x(3)).normalized().toRotationMatrix();
  const Vec3 w_e = x.segment<3>(4);
  const Vec3 w_rel = model.has_head() ? Vec3(w_e - r.transpose() * x.segment<3>(11)) : w_e;
  const Vec3 inv_i = p.inertia.cwiseInverse();
  // each taut cable's torque per newton of tension, eye frame (002 eq. S3)
  std::array<Vec3, kCables> g;
  for (int m = 0; m < kCables; ++m)
    g[m] = (pd.slack_mask >> m) & 1u ? Vec3::Zero() : Vec3(r.transpose() * pd.insertion[m].cross(pd.direction[m]));
  std::array<Mat3, 2 * kCables> per_insertion;  // head insertions', then eye insertions' (made as needed)
  unsigned made = 0;
  f.setZero(kStateDim, static_cast<Eigen::Index>(ps.size()));
  for (std::size_t j = 0; j < ps.size(); ++j) {
    const int q = ps[j];
    Vec3 dtau = Vec3::Zero();  // d (R' tau - D w_rel) / d p, eye frame
    if (q == 0) {              // T_m = k / l0 (l - l0): linear in k
      for (int m = 0; m < kCables; ++m) dtau += g[m] * (pd.tension(m) / p.cable_stiffness);
    } else if (q <= 3) {
      dtau(q - 1) = -w_rel(q - 1);
    } else if (q == 4) {  // l = path + r_sp u (eq. S4)
      for (int m = 0; m < kCables; ++m) dtau += g[m] * (p.cable_stiffness / p.cables[m].rest_length * u(m));
    } else if (q >= kFirstRestLength && q < kFitParameters) {  // T = k l / l0 - k
      const int m = q - kFirstRestLength;
      const double l0 = p.cables[m].rest_length;
      dtau = g[m] * (-p.cable_stiffness * pd.length(m) / (l0 * l0));
    } else if (q >= kFitParameters) {
      const int m = insertion_cable(q), at = m + (eye_insertion(q) ? kCables : 0);
      if (!((pd.slack_mask >> m) & 1u)) {
        if (!((made >> at) & 1u)) {  // each insertion's 3 x 3 once: d tau / d coordinates, or d tau / d angles
          const Mat3 dq = insertion_torque_jacobian(model, pd, r, u, m, eye_insertion(q));
          per_insertion[at] = dq;
          if (eye_insertion(q))
            for (int c = 0; c < 2; ++c)
              per_insertion[at].col(c) = dq * eye_insertion_tangent(p.cables[m].eye_insertion, c);
          made |= 1u << at;
        }
        dtau = per_insertion[at].col(insertion_coordinate(q));
      }
    }
    const Eigen::Index c = static_cast<Eigen::Index>(j);
    f.col(c).segment<3>(4) = inv_i.cwiseProduct(dtau);
    if (q == 5 || q == 6) {  // I_a: w' = I^-1 (tau_e - w x I w)
      const int a = q - 4;
      f(4 + a, c) -= xdot(4 + a) / p.inertia(a);
      f.col(c).segment<3>(4) -= inv_i.cwiseProduct(w_e.cross(Vec3::Unit(a) * w_e(a)));
    }
    if (model.has_head())  // the eye's torque reacts on the head (003 eq. 3.14)
      f.col(c).segment<3>(11) = -p.head.inertia.cwiseInverse().cwiseProduct(r * dtau);
  }
}

void trajectory_residuals(const PlantParams& plant, const IdentificationData& data, int latency, Eigen::VectorXd& out) {
  residuals(plant, data, latency, {}, out, nullptr);
}

void trajectory_sensitivities(const PlantParams& plant, const IdentificationData& data, int latency,
                              std::span<const int> ps, Eigen::VectorXd& out, Eigen::MatrixXd& jac) {
  if (ps.size() > static_cast<std::size_t>(kMaxSensitivities))
    throw std::invalid_argument("at most " + std::to_string(kMaxSensitivities) + " sensitivities at once");
  residuals(plant, data, latency, ps, out, &jac);
}

}  // namespace eyeplant
