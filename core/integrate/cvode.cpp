#include "eyeplant/integrate/cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <stdexcept>

namespace eyeplant {

namespace {
int cvode_rhs(sunrealtype, N_Vector y, N_Vector ydot, void* user) {
  return static_cast<CvodeIntegrator*>(user)->eval(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

void cvode_error(int, const char*, const char* function, char* msg, void* user) {
  static_cast<CvodeIntegrator*>(user)->record_error(function, msg);
}
}  // namespace

CvodeIntegrator::CvodeIntegrator(const PlantModel& model) : model_(model), dim_(model.state_dim()) {
  if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("CVODE: SUNContext_Create failed");
  y_ = N_VNew_Serial(dim_, ctx_);
  jac_ = SUNDenseMatrix(dim_, dim_, ctx_);
  solver_ = SUNLinSol_Dense(y_, jac_, ctx_);
  mem_ = CVodeCreate(CV_ADAMS, ctx_);
  if (!y_ || !jac_ || !solver_ || !mem_) throw std::runtime_error("CVODE: out of memory while creating the integrator");
  N_VConst(0.0, y_);
  N_VGetArrayPointer(y_)[0] = 1.0;
  int flag = CVodeInit(mem_, cvode_rhs, 0.0, y_);
  if (flag != CV_SUCCESS) fail("CVodeInit", flag);
  CVodeSetUserData(mem_, this);
  CVodeSetErrHandlerFn(mem_, cvode_error, this);
  const IntegratorParams& ip = model_.params().integrator;
  flag = CVodeSStolerances(mem_, ip.cvode_rtol, ip.cvode_atol);
  if (flag != CV_SUCCESS) fail("CVodeSStolerances", flag);
  flag = CVodeSetLinearSolver(mem_, solver_, jac_);
  if (flag != CV_SUCCESS) fail("CVodeSetLinearSolver", flag);
  CVodeSetMaxNumSteps(mem_, 100000);
}

CvodeIntegrator::~CvodeIntegrator() {
  CVodeFree(&mem_);
  SUNLinSolFree(solver_);
  SUNMatDestroy(jac_);
  N_VDestroy(y_);
  SUNContext_Free(&ctx_);
}

int CvodeIntegrator::eval(const double* y, double* ydot) {
  x_.head(dim_) = Eigen::Map<const Eigen::VectorXd>(y, dim_);
  model_.rhs(x_, u_, tau_head_, xdot_, data_);
  Eigen::Map<Eigen::VectorXd>(ydot, dim_) = xdot_.head(dim_);
  return xdot_.head(dim_).allFinite() ? 0 : 1;  // a recoverable error makes CVODE retry a smaller step
}

void CvodeIntegrator::record_error(const char* function, const char* message) {
  last_error_ = std::string(function) + ": " + message;
}

void CvodeIntegrator::fail(const char* call, int flag) const {
  throw std::runtime_error(std::string("CVODE ") + call + " failed (" + CVodeGetReturnFlagName(flag) + ")" +
                           (last_error_.empty() ? "" : ": " + last_error_));
}

void CvodeIntegrator::advance(PlantState& s, const Vec6& u, const Vec3& tau_head) {
  u_ = u;
  tau_head_ = tau_head;
  x_ = s.to_vector();  // entries past dim_ (the head at rest without a head) stay as they are
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y_), dim_) = x_.head(dim_);
  // Restart at each sample: the held command jumps there, and CVODE's history must not straddle the jump.
  int flag = CVodeReInit(mem_, 0.0, y_);
  if (flag != CV_SUCCESS) fail("CVodeReInit", flag);
  const double t_end = model_.params().integrator.sample_time;
  CVodeSetStopTime(mem_, t_end);
  sunrealtype t = 0.0;
  flag = CVode(mem_, t_end, y_, &t, CV_NORMAL);
  if (flag < 0) fail("CVode", flag);
  long n = 0;
  CVodeGetNumRhsEvals(mem_, &n);
  evaluations_before_ += n;
  x_.head(dim_) = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y_), dim_);
  s = PlantState::from_vector(x_);
  s.normalize();
}

long CvodeIntegrator::rhs_evaluations() const { return evaluations_before_; }

}  // namespace eyeplant
