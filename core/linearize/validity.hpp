// How far the linearization can be trusted (in the manner of 000 Table I / 003 Table 6.2): over random
// perturbation directions n, the largest orientation perturbation delta (deg) such that for every
// perturbation up to delta the linear model's angular acceleration at rest, I^-1 K_eta (delta n), stays
// within `tolerance` of the nonlinear plant's: |alpha_lin - alpha_nl| <= tolerance |alpha_nl|, which bounds
// both the magnitude error and the direction error (asin 0.05 = 2.9 deg at 5 %).
#pragma once

#include "eyeplant/linearize/linearization.hpp"

namespace eyeplant {

struct LinearValidity {
  double median_deg = 0.0;  // the statistic reported beside 000 Table I
  double p10_deg = 0.0;     // 10th percentile over directions
  double min_deg = 0.0;     // the worst direction
  int directions = 0;
};

LinearValidity linear_validity(const PlantModel& model, const Equilibrium& eq, int directions = 200,
                               double tolerance = 0.05, double max_deg = 45.0, unsigned seed = 1);

}  // namespace eyeplant
