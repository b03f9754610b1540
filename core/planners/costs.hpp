// The costs of 000 eqs. 20-22 (002 eqs. S7-S9) and the thesis' terms (003 eqs. 5.12-5.13), and their weights.
#pragma once

namespace eyeplant {

struct CostWeights {
  double duration = 1.0;     // lambda_D
  double accuracy = 0.33;    // lambda_A
  double energy = 0.67;      // lambda_E
  double equilibrium = 0.0;  // lambda_eq, 003 eq. 5.12 (linear route)
  double last_input = 0.0;   // lambda_uacc, 003 eq. 5.13
  double beta = 0.01;        // 1/ms, the hyperbolic discount of 000 eq. 20
  int window = 5;            // W of 000 eq. 21 (samples after D)
  double accuracy_scale = 1.0;  // multiplies the state inside the accuracy and equilibrium norms
};

struct Costs {
  double duration = 0.0, accuracy = 0.0, energy = 0.0, equilibrium = 0.0, last_input = 0.0;
  double total = 0.0;  // weighted sum
};

// 000 eq. 20: J_D = 1 - 1 / (1 + beta D), D in ms.
inline double duration_cost(double duration_ms, double beta) { return 1.0 - 1.0 / (1.0 + beta * duration_ms); }

}  // namespace eyeplant
