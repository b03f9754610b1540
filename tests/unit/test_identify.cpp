// Identification of the plant from its own motion (core/identify): a robot whose plant differs from the model, driven
// by an excitation through the emulated robot (latency on), and the fit that finds its parameters back.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "bridge/bridge.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/identify/excitation.hpp"
#include "eyeplant/identify/plant_fit.hpp"
#include "eyeplant/integrate/integrator.hpp"
#include "eyeplant/plant/plant_perturbation.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/robot/emulated_robot.hpp"
#include "identify_helpers.hpp"

using namespace eyeplant;

namespace {

// A short excitation of core/identify's design (holds at equilibria over the range, PRBS of the motors about each).
ExcitationDesign short_design(int holds = 3) {
  ExcitationDesign d;
  d.holds = holds, d.rest_ms = 100, d.motion_ms = 600;
  return d;
}

// The robot as the fit can see it: k, D and I scaled together (which leaves its motion unchanged) so that I_x is the
// nominal plant's, the one the fit holds.
PlantParams with_held_inertia(const PlantParams& robot, const PlantParams& nominal) {
  const double s = nominal.inertia(0) / robot.inertia(0);
  PlantParams p = robot;
  p.cable_stiffness *= s, p.damping *= s, p.inertia *= s;
  return p;
}
}  // namespace

// Every parameter perturbed (5 %, each rest length by up to 1 mm, each axis's inertia), 2 periods of latency, no
// noise: the fit holds I_x at nominal, so it must find the robot's k, D and I scaled by I_x,nominal / I_x,robot (the
// same ratios to
// the inertia as the robot's), r_sp and every l0 as they are, and the latency.
TEST(Identify, NoiseFreeFitRecoversThePerturbedPlant) {
  const PlantParams nominal = default_plant_params();
  PlantPerturbation pert;
  pert.seed = 5, pert.relative = 0.05, pert.rest_length_m = 1e-3, pert.rest_length_cables = kCables;
  PlantParams robot = perturbed_plant(nominal, pert);
  const IdentificationData data = excited(nominal, robot, short_design(), 2);

  IdentifyOptions o;
  o.max_latency_periods = 5;
  const PlantIdentification id = identify_plant(nominal, data, o);
  EXPECT_TRUE(id.converged) << id.message;
  EXPECT_EQ(id.latency_periods, 2);
  EXPECT_EQ(id.fitted.size(), static_cast<std::size_t>(kFitParameters));
  const PlantParams expected = with_held_inertia(robot, nominal);
  for (int p = 0; p < kFitParameters; ++p) {
    const FittedParameter& fp = id.parameters[static_cast<std::size_t>(p)];
    EXPECT_TRUE(fp.identified) << fp.name << ": " << fp.held_because;
    EXPECT_NEAR(fp.fitted / fit_parameter(expected, p), 1.0, 1e-6) << fp.name;
    EXPECT_EQ(fp.nominal, fit_parameter(nominal, p));
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(id.stiffness_to_inertia(a) / (robot.cable_stiffness / robot.inertia(a)), 1.0, 1e-6);
    EXPECT_NEAR(id.damping_to_inertia(a) / (robot.damping(a) / robot.inertia(a)), 1.0, 1e-6);
  }
  EXPECT_LT(id.rms_deg, 1e-6);
  EXPECT_GT(id.rms_nominal_deg, 0.1);
  // the end of the run, not fitted, is predicted as well
  EXPECT_NEAR(id.held_out_ms, 0.2 * static_cast<double>(data.periods()), 1.0);
  EXPECT_LT(id.held_out_rms_deg, 1e-6);
  EXPECT_GT(id.held_out_rms_nominal_deg, 0.1);
  // a latency one period off leaves a residual the right one does not
  EXPECT_GT(id.latency_rms_deg[1], 1e3 * id.rms_deg);
  EXPECT_GT(id.latency_rms_deg[3], 1e3 * id.rms_deg);
  // the correlations are those of a covariance: unit diagonal, symmetric, within [-1, 1]
  ASSERT_EQ(id.correlation.rows(), kFitParameters);
  for (int i = 0; i < kFitParameters; ++i) {
    EXPECT_NEAR(id.correlation(i, i), 1.0, 1e-9);
    for (int j = 0; j < kFitParameters; ++j) {
      EXPECT_NEAR(id.correlation(i, j), id.correlation(j, i), 1e-9);
      EXPECT_LE(std::abs(id.correlation(i, j)), 1.0 + 1e-9);
    }
  }
}

// The residuals' exact sensitivities (one simulation) against central differences of trajectory_residuals, for every
// parameter kind (k, D, r_sp, I, l0, head insertions, eye insertions' angles; with the insertions free and without), on
// a short recording of a robot 5 % off evaluated at the nominal plant 1 period late: straight cables (analytic
// throughout), wrapped cables (the insertions by differences inside the rhs) and the eye on the head (the reaction on
// the head). The differences' step, 1e-5 of a scale, 1e-7 m or 1e-7 m on the globe, leaves a truncation error ~1e-10
// of a column and rounding ~1e-16 |r| / step, some 1e-8 of the smallest column: columns agree to 1e-7 of their norm.
TEST(Identify, SensitivitiesMatchCentralDifferencesOfTheResiduals) {
  auto step = [](const PlantParams& nominal, int p) {
    if (!eye_insertion(p)) return p >= kFirstRestLength ? 1e-7 : 1e-5 * fit_parameter(nominal, p);
    const Vec3& q = nominal.cables[static_cast<std::size_t>(insertion_cable(p))].eye_insertion;
    return 1e-7 / eye_insertion_tangent(q, insertion_coordinate(p)).norm();  // 1e-7 m on the globe
  };
  PlantPerturbation pert;
  pert.seed = 3, pert.relative = 0.05, pert.rest_length_m = 1e-3, pert.rest_length_cables = kCables;
  ExcitationDesign d = short_design(2);
  d.rest_ms = 20, d.motion_ms = 150;
  for (const char* variant : {"straight", "wrapped", "head"}) {
    PlantParams nominal = default_plant_params();
    nominal.cable_wrapping = std::string(variant) == "wrapped";
    nominal.head.enabled = std::string(variant) == "head";
    const IdentificationData data = excited(nominal, perturbed_plant(nominal, pert), d, 1);
    std::vector<int> all(kAllFitParameters);
    for (int p = 0; p < kAllFitParameters; ++p) all[static_cast<std::size_t>(p)] = p;
    Eigen::VectorXd res, base, plus, minus;
    Eigen::MatrixXd jac, jac_fewer;
    trajectory_sensitivities(nominal, data, 1, all, res, jac);
    trajectory_residuals(nominal, data, 1, base);
    ASSERT_EQ(jac.rows(), base.size());
    EXPECT_EQ((res - base).cwiseAbs().maxCoeff(), 0.0) << "the same simulation";
    double worst = 0.0;
    for (int p = 0; p < kAllFitParameters; ++p) {
      const double h = step(nominal, p);
      PlantParams q = nominal;
      set_fit_parameter(q, p, fit_parameter(nominal, p) + h);
      trajectory_residuals(q, data, 1, plus);
      set_fit_parameter(q, p, fit_parameter(nominal, p) - h);
      trajectory_residuals(q, data, 1, minus);
      const Eigen::VectorXd cd = (plus - minus) / (2.0 * h);
      ASSERT_GT(cd.norm(), 0.0) << fit_parameter_name(p);
      const double rel = (jac.col(p) - cd).norm() / cd.norm();
      EXPECT_LT(rel, 1e-7) << variant << " " << fit_parameter_name(p);
      worst = std::max(worst, rel);
    }
    std::printf("%s: the sensitivities within %.2g of the central differences (worst column)\n", variant, worst);
    // without the insertions free, the same columns
    const std::vector<int> fewer(all.begin(), all.begin() + kFitParameters);
    trajectory_sensitivities(nominal, data, 1, fewer, res, jac_fewer);
    EXPECT_LE((jac_fewer - jac.leftCols(kFitParameters)).norm(), 1e-12 * jac.leftCols(kFitParameters).norm())
        << variant;
  }
}

// A recording in the bridge's format is read back as the runs between periods without a state.
TEST(Identify, RecordingIsCutIntoRunsAtMissingStates) {
  const PlantParams nominal = default_plant_params();
  const IdentificationData data = excited(nominal, nominal, short_design(1), 0);
  const std::string path = testing::TempDir() + "identify_recording.csv";
  write_recording(path, data, 600);
  const IdentificationData back = identification_data_from_recording(path, 200.0);
  ASSERT_EQ(back.episodes.size(), 2u);
  EXPECT_EQ(back.episodes[0].periods(), 599u);                              // rows 0..599
  EXPECT_EQ(back.episodes[1].periods(), data.episodes[0].periods() - 601);  // rows 601..
  const IdentificationEpisode& e = data.episodes[0];
  for (std::size_t i = 0; i < back.episodes[1].r.size(); ++i) {
    EXPECT_LT((back.episodes[1].r[i] - e.r[601 + i]).norm(), 1e-12);
    EXPECT_LT((back.episodes[1].command[i] - e.command[601 + i]).norm(), 1e-8);
  }
  // the runs shorter than the least length asked are left out
  EXPECT_EQ(identification_data_from_recording(path, 500.0).episodes.size(), 1u);
  std::filesystem::remove(path);
  EXPECT_THROW(identification_data_from_recording(path), std::runtime_error);
}

// Too little data, or a motor that sat at its bound, are refused with a sentence before any fit.
TEST(Identify, RefusesTooShortAndSaturated) {
  const PlantParams nominal = default_plant_params();
  ExcitationDesign d = short_design(1);
  d.rest_ms = 50, d.motion_ms = 150;
  const IdentificationData brief = excited(nominal, nominal, d, 0);
  try {
    identify_plant(nominal, brief);
    ADD_FAILURE() << "a 300 ms recording was fitted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos) << e.what();
  }
  IdentifyOptions o;
  Vec6 u0;
  std::vector<Vec6> u = identification_excitation(PlantModel(nominal), short_design(1), &u0);
  o.range.u_max = u0.maxCoeff() + 0.5;  // above every command of the excitation (+-0.4 rad about the hold)
  for (std::size_t i = 100; i < 400; ++i) u[i](LR) = o.range.u_max;  // clamped there by the bridge's safety layer
  const IdentificationData saturated = record(nominal, u0, u, 0);
  try {
    identify_plant(nominal, saturated, o);
    ADD_FAILURE() << "a recording with a saturated motor was fitted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("motor LR is saturated"), std::string::npos) << e.what();
  }
}

// The design's commands stay inside the motor range and under the slew limit, from its first hold on, and drive the
// nominal plant over the range without a runaway: the holds' spread and every motor's motion are in them.
TEST(Identify, ExcitationStaysInRangeAndMovesEveryMotor) {
  const PlantModel model(default_plant_params());
  ExcitationDesign d;
  d.range.u_min = 0.5, d.range.u_max = 6.0;
  // the default motion, and the longer one of `eyeplant identify --seconds 25`
  for (const int motion_ms : {1500, 4575}) {
    d.motion_ms = motion_ms;
    Vec6 u0;
    const std::vector<Vec6> u = identification_excitation(model, d, &u0);
    const double period_ms = 1e3 * model.params().integrator.sample_time;
    EXPECT_NEAR(static_cast<double>(u.size()) * period_ms,
                d.holds * (2 * d.rest_ms + d.motion_ms) + (d.holds - 1) * d.ramp_ms + d.holds * d.ramp_ms / 4, 50.0);
    Vec6 prev = u0, lo = u0, hi = u0;
    for (const Vec6& c : u) {
      EXPECT_GE(c.minCoeff(), d.range.u_min + d.margin - 1e-12);
      EXPECT_LE(c.maxCoeff(), d.range.u_max - d.margin + 1e-12);
      EXPECT_LE((c - prev).cwiseAbs().maxCoeff(), d.max_slew * 1e-3 * period_ms + 1e-12);
      lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
      prev = c;
    }
    EXPECT_GT((hi - lo).minCoeff(), d.amplitude);  // every motor moved
    PlantState s = PlantState::at_rest(Vec3::Zero());
    const std::unique_ptr<Integrator> integ = make_integrator(model);
    double max_deg = 0.0;
    for (const Vec6& c : u) {
      integ->advance(s, c, Vec3::Zero());
      max_deg = std::max(max_deg, rotation_angle(s.eye_in_head) * 180.0 / M_PI);
    }
    EXPECT_GT(max_deg, 0.8 * d.range_deg);
    EXPECT_LT(max_deg, 2.0 * d.range_deg);
  }
  d.holds = 0;
  EXPECT_THROW(identification_excitation(model, d), std::invalid_argument);
}

// A cable paid out so far that it is slack throughout (its motor never excited) has no effect on the motion: its rest
// length is held at nominal and named, not fitted, though the robot's differs; the others are found as they are.
TEST(Identify, SlackCableIsHeldAndNamed) {
  const PlantParams nominal = default_plant_params();
  PlantPerturbation pert;
  pert.seed = 8, pert.relative = 0.05, pert.rest_length_m = 1e-3, pert.rest_length_cables = kCables;
  PlantParams robot = perturbed_plant(nominal, pert);
  robot.inertia(0) = nominal.inertia(0);  // the I_x held is the robot's: k, D and I_y, I_z themselves are found
  ExcitationDesign d = short_design();
  d.excited = {true, true, true, true, true, false};
  d.range.u_min = -8.0;
  Vec6 u0;
  std::vector<Vec6> u = identification_excitation(PlantModel(nominal), d, &u0);
  u0(SO) = -3.0;  // 3 cm of cable paid out, from the start
  for (Vec6& c : u) c(SO) = u0(SO);
  const IdentificationData data = record(robot, u0, u, 1);
  IdentifyOptions o;
  o.range = d.range, o.max_latency_periods = 2;
  const PlantIdentification id = identify_plant(nominal, data, o);
  const FittedParameter& so = id.parameters[kFitParameters - 1];
  ASSERT_EQ(so.name, "rest_length_SO");
  EXPECT_FALSE(so.identified);
  EXPECT_NE(so.held_because.find("do not determine"), std::string::npos) << so.held_because;
  EXPECT_EQ(so.fitted, so.nominal);
  EXPECT_EQ(id.plant.cables[SO].rest_length, nominal.cables[SO].rest_length);
  EXPECT_EQ(id.fitted.size(), static_cast<std::size_t>(kFitParameters - 1));
  EXPECT_EQ(id.latency_periods, 1);
  EXPECT_TRUE(id.converged) << id.message;
  EXPECT_LT(id.rms_deg, 1e-6) << id.evaluations << " evaluations, " << id.iterations << " iterations";
  for (int p : id.fitted)
    EXPECT_NEAR(id.parameters[static_cast<std::size_t>(p)].fitted / fit_parameter(robot, p), 1.0, 1e-6)
        << fit_parameter_name(p);
}

// With only the horizontal pair moving, the rest lengths are not determined apart from one another: the fit holds
// what the collinearity analysis names (at the nominal plant, noise-free) and fits the rest; what it fits is then
// determined (every variance inflation at or below the bound).
TEST(Identify, OnlyTheHorizontalPairExcitedHoldsACollinearParameter) {
  const PlantParams nominal = default_plant_params();
  ExcitationDesign d = short_design(1);
  d.excited = {false, true, false, true, false, false};
  const IdentificationData data = excited(nominal, nominal, d, 0);
  IdentifyOptions o;
  o.max_latency_periods = 1;
  const PlantIdentification id = identify_plant(nominal, data, o);
  int collinear = 0;
  for (const FittedParameter& p : id.parameters)
    if (!p.identified) {
      EXPECT_NE(p.held_because.find("apart from the others"), std::string::npos) << p.name << ": " << p.held_because;
      EXPECT_EQ(p.fitted, p.nominal);
      ++collinear;
    }
  EXPECT_GE(collinear, 1);
  EXPECT_EQ(id.fitted.size() + static_cast<std::size_t>(collinear), static_cast<std::size_t>(kFitParameters));
  // the same data with every motor moving leave nothing to hold
  const PlantIdentification all = identify_plant(nominal, excited(nominal, nominal, short_design(1), 0), o);
  EXPECT_EQ(all.fitted.size(), static_cast<std::size_t>(kFitParameters));
}

// With the sensor noise of a real robot's tracker (0.0005 half-radians on r, the issue's figure; 0.05 rad/s on w) and
// the data of the default design (5 holds over 15 deg), the ratios to the inertia and the spindle radius are found
// within 3 % and the rest lengths within 0.3 mm; the standard errors cover the errors (within 4 SE).
TEST(Identify, NoisyFitIsWithinTheIssuesTolerances) {
  const PlantParams nominal = default_plant_params();
  PlantPerturbation pert;
  pert.seed = 13, pert.relative = 0.05, pert.rest_length_m = 1e-3, pert.rest_length_cables = kCables;
  PlantParams robot = perturbed_plant(nominal, pert);
  ExcitationDesign d;
  d.motion_ms = 1000;
  const IdentificationData data = excited(nominal, robot, d, 3, 5e-4, 0.05);
  IdentifyOptions o;
  o.max_latency_periods = 5;
  const PlantIdentification id = identify_plant(nominal, data, o);
  EXPECT_TRUE(id.converged) << id.message;
  EXPECT_EQ(id.latency_periods, 3);
  // on the held-out end the identified plant's error is the sensor noise's (2 |dr| of 3 components of SD 5e-4:
  // 0.099 deg), the nominal plant's 20 times that
  EXPECT_LT(id.held_out_rms_deg, 0.11);
  EXPECT_GT(id.held_out_rms_nominal_deg, 20.0 * id.held_out_rms_deg);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(id.stiffness_to_inertia(a) / (robot.cable_stiffness / robot.inertia(a)), 1.0, 0.03);
    EXPECT_NEAR(id.damping_to_inertia(a) / (robot.damping(a) / robot.inertia(a)), 1.0, 0.03);
  }
  EXPECT_NEAR(id.plant.spindle_radius / robot.spindle_radius, 1.0, 0.03);
  for (int m = 0; m < kCables; ++m)
    EXPECT_NEAR(id.plant.cables[static_cast<std::size_t>(m)].rest_length,
                robot.cables[static_cast<std::size_t>(m)].rest_length, 3e-4);
  const PlantParams expected = with_held_inertia(robot, nominal);
  for (int p : id.fitted) {
    const FittedParameter& fp = id.parameters[static_cast<std::size_t>(p)];
    EXPECT_GT(fp.standard_error, 0.0) << fp.name;
    EXPECT_LT(std::abs(fp.fitted - fit_parameter(expected, p)), 4.0 * fp.standard_error) << fp.name;
    std::printf("%-16s %12.6g -> %12.6g +- %.3g (robot %.6g)\n", fp.name.c_str(), fp.nominal, fp.fitted,
                fp.standard_error, fit_parameter(expected, p));
  }
  std::printf(
      "latency %d, RMS nominal %.4f deg, identified %.4f deg; held out (%.0f ms): %.4f, %.4f deg; %d "
      "simulations in %.1f s\n",
      id.latency_periods, id.rms_nominal_deg, id.rms_deg, id.held_out_ms, id.held_out_rms_nominal_deg,
      id.held_out_rms_deg, id.evaluations, id.seconds);
}

// A fit stopped by its budget says so rather than passing for converged (`eyeplant identify` then writes no file).
TEST(Identify, AFitOutOfBudgetIsNotConverged) {
  const PlantParams nominal = default_plant_params();
  PlantPerturbation pert;
  pert.seed = 4, pert.relative = 0.05, pert.rest_length_cables = kCables;
  const IdentificationData data = excited(nominal, perturbed_plant(nominal, pert), short_design(1), 0);
  IdentifyOptions o;
  o.max_latency_periods = 0;
  o.max_evaluations = 3;  // the first residual, one Jacobian and a step
  const PlantIdentification id = identify_plant(nominal, data, o);
  EXPECT_FALSE(id.converged);
  EXPECT_EQ(id.message, "did not converge within the evaluation budget");
  EXPECT_GT(id.rms_deg, 1e-6);
}

// Insertion points where the data identify them (--fit-insertions): noise-free, a robot whose MR and LR head
// insertions sit 0.5 mm higher and whose SO's sits 0.5 mm further forward (besides a rest length off) is found back,
// every coordinate identified and each to 1e-6 m; with the sensor noise of a coil (the default 7.5 s design), the
// coordinates the data determine only to more than 0.1 mm are held and named, and those fitted lie within 4
// standard errors of the robot's.
TEST(Identify, HeadInsertionsAreFittedWhereTheDataIdentifyThemAndHeldWhereNot) {
  const PlantParams nominal = default_plant_params();
  PlantParams robot = nominal;
  robot.cables[1].head_insertion.z() += 0.5e-3;
  robot.cables[3].head_insertion.z() += 0.5e-3;
  robot.cables[5].head_insertion.x() += 0.5e-3;
  robot.cables[0].rest_length += 0.5e-3;
  IdentifyOptions o;
  o.max_latency_periods = 0;
  o.insertions = true;
  o.max_evaluations = 4000;
  {
    const PlantIdentification id = identify_plant(nominal, excited(nominal, robot, short_design(), 0), o);
    EXPECT_TRUE(id.converged) << id.message;
    ASSERT_EQ(id.parameters.size(), static_cast<std::size_t>(kFirstEyeInsertion));
    for (int p = kFitParameters; p < kFirstEyeInsertion; ++p) {
      const FittedParameter& fp = id.parameters[static_cast<std::size_t>(p)];
      EXPECT_TRUE(fp.identified) << fp.name << ": " << fp.held_because;
      EXPECT_NEAR(fp.fitted, fit_parameter(robot, p), 1e-6) << fp.name;
    }
    EXPECT_LT(id.rms_deg, 1e-5);
  }
  const PlantIdentification id = identify_plant(nominal, excited(nominal, robot, ExcitationDesign{}, 0, 5e-4, 0.05), o);
  EXPECT_TRUE(id.converged) << id.message;
  int held = 0;
  for (int p = kFitParameters; p < kFirstEyeInsertion; ++p) {
    const FittedParameter& fp = id.parameters[static_cast<std::size_t>(p)];
    if (!fp.identified) {
      ++held;
      EXPECT_NE(fp.held_because.find("determine it only to"), std::string::npos) << fp.name << ": " << fp.held_because;
      continue;
    }
    std::printf("%s: %.4f mm off the robot's (SE %.4f mm)\n", fp.name.c_str(),
                1e3 * (fp.fitted - fit_parameter(robot, p)), 1e3 * fp.standard_error);
    EXPECT_LT(std::abs(fp.fitted - fit_parameter(robot, p)), 4.0 * fp.standard_error) << fp.name;
  }
  std::printf("%d of %d head-insertion coordinates held\n", held, 3 * kCables);
  EXPECT_GT(held, 0);
  // what a held insertion's offset does to the rest lengths fitted in its place (reported, not asserted)
  for (std::size_t c = 0; c < kCables; ++c)
    std::printf("l0[%zu] %.3f mm off the robot's\n", c,
                1e3 * (id.plant.cables[c].rest_length - robot.cables[c].rest_length));
}

// Eye insertions too (--fit-eye-insertions), as the issue's robot has them: a robot whose SO insertion sits 0.5 mm
// further round the globe (its azimuth) and whose MR rest length is 1 mm longer, under the default 7.5 s design.
// Noise-free, every parameter (k, D, r_sp, I, l0, head insertions, eye insertions' azimuth and elevation) is
// identified and found back (1e-6 of a scale, 1e-6 m, or 1e-6 m on the globe). With a coil's noise the moved
// coordinate is fitted to better than 0.1 mm, and every coordinate fitted lies within 4 standard errors of the robot's.
TEST(Identify, EyeInsertionsAreFittedWhereTheDataIdentifyThem) {
  const PlantParams nominal = default_plant_params();
  const int moved = kFirstEyeInsertion + 2 * SO;
  ASSERT_STREQ(fit_parameter_name(moved), "eye_insertion_SO_azimuth");
  // metres on the globe per radian of each eye-insertion angle
  auto on_globe = [&](int p) {
    return eye_insertion_tangent(nominal.cables[static_cast<std::size_t>(insertion_cable(p))].eye_insertion,
                                 insertion_coordinate(p))
        .norm();
  };
  PlantParams robot = nominal;
  set_fit_parameter(robot, moved, fit_parameter(nominal, moved) + 0.5e-3 / on_globe(moved));
  EXPECT_NEAR((robot.cables[SO].eye_insertion - nominal.cables[SO].eye_insertion).norm(), 0.5e-3, 1e-5);
  EXPECT_NEAR(robot.cables[SO].eye_insertion.norm(), nominal.cables[SO].eye_insertion.norm(), 1e-15);
  robot.cables[MR].rest_length += 1e-3;
  IdentifyOptions o;
  o.max_latency_periods = 0;
  o.eye_insertions = true;
  o.max_evaluations = 4000;
  auto error = [&](const PlantIdentification& id, int p) {  // SI, or metres on the globe
    const double e = id.parameters[static_cast<std::size_t>(p)].fitted - fit_parameter(robot, p);
    return eye_insertion(p) ? e * on_globe(p) : e;
  };
  {
    const PlantIdentification id = identify_plant(nominal, excited(nominal, robot, ExcitationDesign{}, 0), o);
    EXPECT_TRUE(id.converged) << id.message;
    ASSERT_EQ(id.parameters.size(), static_cast<std::size_t>(kAllFitParameters));
    for (int p = 0; p < kAllFitParameters; ++p) {
      const FittedParameter& fp = id.parameters[static_cast<std::size_t>(p)];
      EXPECT_TRUE(fp.identified) << fp.name << ": " << fp.held_because;
      EXPECT_LT(std::abs(error(id, p)), p < kFirstRestLength ? 1e-6 * fp.nominal : 1e-6) << fp.name;
    }
    EXPECT_LT(id.rms_deg, 1e-6);
  }
  const PlantIdentification id = identify_plant(nominal, excited(nominal, robot, ExcitationDesign{}, 0, 5e-4, 0.05), o);
  EXPECT_TRUE(id.converged) << id.message;
  const FittedParameter& so = id.parameters[static_cast<std::size_t>(moved)];
  ASSERT_TRUE(so.identified) << so.held_because;
  EXPECT_LT(std::abs(error(id, moved)), 1e-4);
  int held = 0;
  for (int p = kFitParameters; p < kAllFitParameters; ++p) {
    const FittedParameter& fp = id.parameters[static_cast<std::size_t>(p)];
    if (!fp.identified) {
      ++held;
      EXPECT_NE(fp.held_because.find("determine it only to"), std::string::npos) << fp.name << ": " << fp.held_because;
      continue;
    }
    EXPECT_LT(std::abs(fp.fitted - fit_parameter(robot, p)), 4.0 * fp.standard_error) << fp.name;
  }
  std::printf(
      "eye_insertion_SO_azimuth: %.4f mm on the globe off the robot's (SE %.4f mm); %d of %d insertion "
      "coordinates held\n",
      1e3 * error(id, moved), 1e3 * so.standard_error * on_globe(moved), held, kAllFitParameters - kFitParameters);
}
