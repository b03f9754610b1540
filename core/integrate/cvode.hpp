// The reference path: SUNDIALS CVODE (variable-order Adams with Newton iterations on a dense
// linear solver), restarted at every sample because the zero-order-hold commands jump there.
#pragma once

#include <string>

#include "eyeplant/integrate/integrator.hpp"

struct _generic_N_Vector;
struct _generic_SUNMatrix;
struct _generic_SUNLinearSolver;
struct _SUNContext;

namespace eyeplant {

class CvodeIntegrator final : public Integrator {
 public:
  explicit CvodeIntegrator(const PlantModel& model);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void advance(PlantState& s, const Vec6& u, const Vec3& tau_head) override;
  const PlantModel& model() const override { return model_; }
  long rhs_evaluations() const override;

  // Called by CVODE through the C interface.
  int eval(const double* y, double* ydot);
  void record_error(const char* function, const char* message);

 private:
  [[noreturn]] void fail(const char* call, int flag) const;

  const PlantModel& model_;
  int dim_;
  PlantData data_;
  Vec6 u_ = Vec6::Zero();
  Vec3 tau_head_ = Vec3::Zero();
  StateVec x_ = StateVec::Zero();
  StateVec xdot_ = StateVec::Zero();
  std::string last_error_;
  _SUNContext* ctx_ = nullptr;
  _generic_N_Vector* y_ = nullptr;
  _generic_SUNMatrix* jac_ = nullptr;
  _generic_SUNLinearSolver* solver_ = nullptr;
  void* mem_ = nullptr;
  bool initialized_ = false;
  long evaluations_before_ = 0;
};

}  // namespace eyeplant
