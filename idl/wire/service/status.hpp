// The status of every reply (the IDL's STATUS_* codes) and how the core's statuses map onto it, in one place.
#pragma once

#include <cstdint>

#include "eyeplant/eyeplant.h"
#include "eyeplant/planners/planner.hpp"

namespace eyeplant::wire {

enum class ReplyStatus : int32_t {
  Ok = eyeplant_interfaces_srv_dds__STATUS_OK,
  InvalidRequest = eyeplant_interfaces_srv_dds__STATUS_INVALID_REQUEST,
  Unreachable = eyeplant_interfaces_srv_dds__STATUS_UNREACHABLE,
  SolverFailed = eyeplant_interfaces_srv_dds__STATUS_SOLVER_FAILED,
  UnknownSession = eyeplant_interfaces_srv_dds__STATUS_UNKNOWN_SESSION,
  ShuttingDown = eyeplant_interfaces_srv_dds__STATUS_SHUTTING_DOWN,
  InternalError = eyeplant_interfaces_srv_dds__STATUS_INTERNAL_ERROR,
  OutOfRange = eyeplant_interfaces_srv_dds__STATUS_OUT_OF_RANGE,
  OverLimit = eyeplant_interfaces_srv_dds__STATUS_OVER_LIMIT,
};

// "ok", "invalid_request", ... (the names plan JSON and saccades.csv use)
const char* to_string(ReplyStatus s);
// A code from the wire; an unknown one (a newer peer's) reads as an internal error.
ReplyStatus reply_status_from(int32_t code);

ReplyStatus reply_status(PlanStatus s);
// Plan statuses have a reply status each; the others (a session's, the server's own) are reported as a failed solve.
PlanStatus plan_status(ReplyStatus s);

}  // namespace eyeplant::wire
