#include "eyeplant/identify/plant_fit.hpp"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace eyeplant {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;

// The fit's unit of a parameter: 1 % of a scale (k, D, r_sp, I), 0.1 mm of a length (l0, a head insertion
// coordinate) or on the globe (an eye insertion's angle).
double fit_unit(const PlantParams& nominal, int p) {
  if (eye_insertion(p))
    return 1e-4 / eye_insertion_tangent(nominal.cables[static_cast<std::size_t>(insertion_cable(p))].eye_insertion,
                                        insertion_coordinate(p))
                      .norm();
  return p >= kFirstRestLength ? 1e-4 : 0.01 * fit_parameter(nominal, p);
}

// RMS over the periods of the orientation error the residuals stand for: 2 |dr| rad (r in half-radians), in deg.
double rms_deg(const Eigen::VectorXd& res) {
  return res.size() == 0 ? 0.0 : 2.0 * kRadToDeg * res.norm() / std::sqrt(static_cast<double>(res.size() / 3));
}

// The least-squares problem over the free parameters, in fit units about the nominal plant.
struct Problem : Eigen::DenseFunctor<double> {
  Problem(const PlantParams& nominal_plant, const IdentificationData& d, int latency_periods, std::vector<int> params,
          const IdentifyOptions& o)
      : Eigen::DenseFunctor<double>(static_cast<int>(params.size()), static_cast<int>(3 * d.periods())),
        nominal(nominal_plant),
        data(d),
        latency(latency_periods),
        free(std::move(params)),
        central_differences(o.jacobian == IdentifyOptions::Jacobian::CentralDifferences) {}

  PlantParams at(const Eigen::VectorXd& x) const {
    PlantParams p = nominal;
    for (std::size_t j = 0; j < free.size(); ++j)
      set_fit_parameter(p, free[j],
                        fit_parameter(nominal, free[j]) + x(static_cast<Eigen::Index>(j)) * fit_unit(nominal, free[j]));
    return p;
  }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) {
    ++evaluations;
    try {
      trajectory_residuals(at(x), data, latency, f);
    } catch (const std::invalid_argument&) {  // a step to a plant the model refuses (an insertion off the globe)
      f.setOnes(values());                    // as a runaway: the step is rejected
    }
    return 0;
  }
  // the residuals' exact sensitivities (one simulation, counted as one evaluation), scaled to fit units
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) {
    if (central_differences) return df_central(x, jac);
    trajectory_sensitivities(at(x), data, latency, free, fp, jac);
    for (std::size_t j = 0; j < free.size(); ++j) jac.col(static_cast<Eigen::Index>(j)) *= fit_unit(nominal, free[j]);
    ++evaluations;
    return 0;
  }
  // central differences of the simulation, a step of 1e-3 fit units (2 simulations per parameter)
  int df_central(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) {
    constexpr double h = 1e-3;
    Eigen::VectorXd xp = x;
    for (Eigen::Index j = 0; j < x.size(); ++j) {
      xp(j) = x(j) + h;
      (*this)(xp, fp);
      xp(j) = x(j) - h;
      (*this)(xp, fm);
      xp(j) = x(j);
      jac.col(j) = (fp - fm) / (2.0 * h);
    }
    return 0;
  }

  const PlantParams& nominal;
  const IdentificationData& data;
  int latency;
  std::vector<int> free;
  bool central_differences;
  Eigen::VectorXd fp, fm;
  int evaluations = 0;
};

int parameter_count(const IdentifyOptions& o) {
  return o.eye_insertions ? kAllFitParameters : o.insertions ? kFirstEyeInsertion : kFitParameters;
}

// Which parameters the data determine at the nominal plant: those whose unit moves the orientation measurably and
// whose scaled column is not the others' combination (variance inflation of the normalized J^T J, Brun et al. 2001's
// collinearity analysis). Sets held_because of the others.
std::vector<int> identifiable(const PlantParams& nominal, const IdentificationData& data, int latency,
                              const IdentifyOptions& o, std::vector<FittedParameter>& params, int& evaluations) {
  std::vector<int> all;
  for (int p = 0; p < parameter_count(o); ++p)
    if (p < kFitParameters && o.hold[static_cast<std::size_t>(p)])
      params[static_cast<std::size_t>(p)].held_because = "held at nominal by the caller";
    else
      all.push_back(p);
  Problem pr(nominal, data, latency, all, o);
  Eigen::MatrixXd jac(pr.values(), pr.inputs());
  pr.df(Eigen::VectorXd::Zero(pr.inputs()), jac);
  evaluations = pr.evaluations;
  const double periods = static_cast<double>(data.periods());
  std::vector<int> keep;
  std::vector<Eigen::Index> cols;
  char buf[200];
  for (std::size_t j = 0; j < all.size(); ++j) {
    const double s = jac.col(static_cast<Eigen::Index>(j)).norm() / std::sqrt(periods);
    if (s < o.min_sensitivity) {
      std::snprintf(buf, sizeof buf,
                    "the data do not determine it: a change of %s moves the orientation by %.2g deg RMS",
                    all[j] >= kFirstRestLength ? "0.1 mm" : "1 %", 2.0 * kRadToDeg * s);
      params[static_cast<std::size_t>(all[j])].held_because = buf;
    } else {
      keep.push_back(all[j]);
      cols.push_back(static_cast<Eigen::Index>(j));
    }
  }
  for (;;) {
    if (keep.empty()) return keep;
    Eigen::MatrixXd jn(jac.rows(), static_cast<Eigen::Index>(keep.size()));
    for (std::size_t j = 0; j < keep.size(); ++j) jn.col(static_cast<Eigen::Index>(j)) = jac.col(cols[j]).normalized();
    // VIF_i = sum_k v_ik^2 / lambda_k over the eigenpairs of Jn^T Jn: a zero eigenvalue (an exact combination) makes
    // it infinite rather than dropping out as in a pseudo-inverse
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jn.transpose() * jn);
    const Eigen::VectorXd inv_lambda = eig.eigenvalues().cwiseMax(1e-300).cwiseInverse();
    const Eigen::VectorXd vifs = eig.eigenvectors().cwiseAbs2() * inv_lambda;
    Eigen::Index worst = 0;
    const double vif = vifs.maxCoeff(&worst);
    if (vif <= o.max_variance_inflation) return keep;
    std::snprintf(buf, sizeof buf,
                  "the data do not determine it apart from the others: its effect is theirs combined but for a "
                  "fraction %.2g (variance inflation %.3g)",
                  1.0 / std::sqrt(vif), vif);
    params[static_cast<std::size_t>(keep[static_cast<std::size_t>(worst)])].held_because = buf;
    keep.erase(keep.begin() + worst);
    cols.erase(cols.begin() + worst);
  }
}

struct FitOutcome {
  Eigen::VectorXd x;
  double rms_deg = 0.0;
  int iterations = 0;
  Eigen::LevenbergMarquardtSpace::Status status = Eigen::LevenbergMarquardtSpace::NotStarted;
};

FitOutcome fit_at(Problem& pr, const IdentifyOptions& o) {
  FitOutcome out;
  out.x = Eigen::VectorXd::Zero(pr.inputs());
  Eigen::LevenbergMarquardt<Problem> lm(pr);
  lm.setXtol(1e-10);
  lm.setFtol(1e-14);
  out.status = lm.minimizeInit(out.x);
  while (out.status == Eigen::LevenbergMarquardtSpace::NotStarted ||
         out.status == Eigen::LevenbergMarquardtSpace::Running) {
    if (pr.evaluations >= o.max_evaluations) {
      out.status = Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation;
      break;
    }
    out.status = lm.minimizeOneStep(out.x);
  }
  out.iterations = static_cast<int>(lm.iterations());
  Eigen::VectorXd f;
  pr(out.x, f);
  out.rms_deg = rms_deg(f);
  return out;
}

std::string stop_sentence(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case RelativeReductionTooSmall:
    case RelativeErrorTooSmall:
    case RelativeErrorAndReductionTooSmall:
    case XtolTooSmall:
    case FtolTooSmall:
    case CosinusTooSmall:
    case GtolTooSmall:
      return "converged";
    case TooManyFunctionEvaluation:
      return "did not converge within the evaluation budget";
    default:
      return "stopped without converging (Levenberg-Marquardt status " + std::to_string(static_cast<int>(s)) + ")";
  }
}

Vec3 per_axis(double k, const Vec3& inertia) { return Vec3::Constant(k).cwiseQuotient(inertia); }
}  // namespace

namespace {
// Standard errors and correlations of the fitted parameters from sigma^2 (J^T J)^-1 at the optimum x.
void standard_errors(Problem& pr, const Eigen::VectorXd& x, PlantIdentification& r) {
  Eigen::MatrixXd jac(pr.values(), pr.inputs());
  pr.df(x, jac);
  Eigen::VectorXd f;
  pr(x, f);
  const double dof = std::max(1.0, static_cast<double>(f.size()) - static_cast<double>(r.fitted.size()));
  const Eigen::MatrixXd inv = (jac.transpose() * jac).completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::VectorXd sd = inv.diagonal().cwiseSqrt();
  r.correlation = inv.cwiseQuotient(sd * sd.transpose());
  const double sigma = std::sqrt(f.squaredNorm() / dof);
  for (std::size_t j = 0; j < r.fitted.size(); ++j) {
    FittedParameter& fp = r.parameters[static_cast<std::size_t>(r.fitted[j])];
    fp.identified = true;
    fp.fitted = fit_parameter(r.plant, r.fitted[j]);
    fp.standard_error = sigma * sd(static_cast<Eigen::Index>(j)) * fit_unit(pr.nominal, r.fitted[j]);
  }
}

// The fit at x taken as the result: the plant, its residual, the optimizer's stop, the standard errors.
void take_fit(Problem& pr, const FitOutcome& fit, PlantIdentification& r) {
  r.plant = pr.at(fit.x);
  r.rms_deg = fit.rms_deg;
  r.message = stop_sentence(fit.status);
  r.converged = r.message == "converged";
  standard_errors(pr, fit.x, r);
  r.evaluations += pr.evaluations;
}

// Holds and names the insertion coordinates the fit determined only to more than their fit unit (0.1 mm standard
// error): fitted, they would follow the noise. Whether it held any.
bool hold_undetermined_insertions(const PlantParams& nominal, PlantIdentification& r) {
  std::vector<int> keep;
  char buf[160];
  for (int p : r.fitted) {
    FittedParameter& fp = r.parameters[static_cast<std::size_t>(p)];
    const double se_m = fp.standard_error / fit_unit(nominal, p) * 1e-4;  // on the globe for an eye insertion
    if (p < kFitParameters || se_m <= 1e-4) {
      keep.push_back(p);
      continue;
    }
    std::snprintf(buf, sizeof buf, "the data determine it only to %.2g mm (standard error), more than 0.1 mm",
                  1e3 * se_m);
    fp.held_because = buf;
    fp.identified = false;
    fp.fitted = fp.nominal;
    fp.standard_error = 0.0;
  }
  const bool held = keep.size() < r.fitted.size();
  r.fitted = std::move(keep);
  return held;
}

// The residual RMS of a plant on data (NaN for none).
double plant_rms_deg(const PlantParams& p, const IdentificationData& d, int latency) {
  if (d.periods() == 0) return std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd f;
  trajectory_residuals(p, d, latency, f);
  return rms_deg(f);
}
}  // namespace

PlantIdentification identify_plant(const PlantParams& nominal_in, const IdentificationData& data,
                                   const IdentifyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (const std::string why = identification_data_violation(data, o.range, o.min_ms); !why.empty())
    throw std::invalid_argument(why);
  if (o.max_latency_periods < 0) throw std::invalid_argument("the latency searched must be 0 or more periods");
  PlantParams nominal = nominal_in;
  if (o.inertia) nominal.inertia = *o.inertia;
  if (!(nominal.inertia.minCoeff() > 0.0)) throw std::invalid_argument("the inertia held must be positive");

  PlantIdentification r;
  r.inertia_held = nominal.inertia;
  r.parameters.resize(static_cast<std::size_t>(parameter_count(o)));
  for (int p = 0; p < parameter_count(o); ++p) {
    FittedParameter& fp = r.parameters[static_cast<std::size_t>(p)];
    fp.name = fit_parameter_name(p);
    fp.nominal = fp.fitted = fit_parameter(nominal, p);
  }

  const HeldOutSplit split = split_held_out(data, o.held_out);
  const IdentificationData& fit_data = split.fit;
  // the latency: the plant fitted at each whole number of periods, and the one that leaves the least residual
  const int n_lat = o.max_latency_periods + 1;
  r.latency_rms_deg.assign(static_cast<std::size_t>(n_lat), std::numeric_limits<double>::quiet_NaN());
  int latency = 0, nominal_latency = 0;
  for (int l = 0; l < n_lat; ++l) {
    const double rms = plant_rms_deg(nominal, fit_data, l);
    if (l == 0 || rms < r.rms_nominal_deg) r.rms_nominal_deg = rms, nominal_latency = l;
  }
  // what the data determine, at the nominal plant and its best latency
  int jacobian_evaluations = 0;
  r.fitted = identifiable(nominal, fit_data, nominal_latency, o, r.parameters, jacobian_evaluations);
  if (r.fitted.empty()) throw std::invalid_argument("the data determine none of the plant's parameters");
  r.evaluations = jacobian_evaluations + n_lat;
  FitOutcome best;
  for (int l = 0; l < n_lat; ++l) {
    Problem pr(nominal, fit_data, l, r.fitted, o);
    FitOutcome fit = fit_at(pr, o);
    r.evaluations += pr.evaluations;
    r.iterations += fit.iterations;
    r.latency_rms_deg[static_cast<std::size_t>(l)] = fit.rms_deg;
    if (l == 0 || fit.rms_deg < best.rms_deg) best = fit, latency = l;
    if (o.on_latency) o.on_latency(l, fit.rms_deg);
  }

  Problem pr(nominal, fit_data, latency, r.fitted, o);
  take_fit(pr, best, r);
  if ((o.insertions || o.eye_insertions) &&
      hold_undetermined_insertions(nominal, r)) {  // fitted again at that latency without them
    Problem again(nominal, fit_data, latency, r.fitted, o);
    const FitOutcome refit = fit_at(again, o);
    r.iterations += refit.iterations;
    take_fit(again, refit, r);
  }
  r.latency_periods = latency;
  r.nominal_latency_periods = nominal_latency;
  r.nominal = nominal;
  r.held_out_ms = static_cast<double>(split.check.periods()) * 1e3 * data.sample_time;
  r.held_out_rms_nominal_deg = plant_rms_deg(nominal, split.check, nominal_latency);
  r.held_out_rms_deg = plant_rms_deg(r.plant, split.check, latency);
  r.stiffness_to_inertia_nominal = per_axis(nominal_in.cable_stiffness, nominal_in.inertia);
  r.damping_to_inertia_nominal = nominal_in.damping.cwiseQuotient(nominal_in.inertia);
  r.stiffness_to_inertia = per_axis(r.plant.cable_stiffness, r.plant.inertia);
  r.damping_to_inertia = r.plant.damping.cwiseQuotient(r.plant.inertia);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace eyeplant
