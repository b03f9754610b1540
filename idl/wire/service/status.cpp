#include "eyeplant/wire/service/status.hpp"

namespace eyeplant::wire {

const char* to_string(ReplyStatus s) {
  switch (s) {
    case ReplyStatus::Ok:
      return "ok";
    case ReplyStatus::InvalidRequest:
      return "invalid_request";
    case ReplyStatus::Unreachable:
      return "unreachable";
    case ReplyStatus::SolverFailed:
      return "solver_failed";
    case ReplyStatus::UnknownSession:
      return "unknown_session";
    case ReplyStatus::ShuttingDown:
      return "shutting_down";
    case ReplyStatus::InternalError:
      return "internal_error";
    case ReplyStatus::OutOfRange:
      return "out_of_range";
    case ReplyStatus::OverLimit:
      return "over_limit";
  }
  return "internal_error";
}

ReplyStatus reply_status_from(int32_t code) {
  switch (code) {
    case eyeplant_interfaces_srv_dds__STATUS_OK:
    case eyeplant_interfaces_srv_dds__STATUS_INVALID_REQUEST:
    case eyeplant_interfaces_srv_dds__STATUS_UNREACHABLE:
    case eyeplant_interfaces_srv_dds__STATUS_SOLVER_FAILED:
    case eyeplant_interfaces_srv_dds__STATUS_UNKNOWN_SESSION:
    case eyeplant_interfaces_srv_dds__STATUS_SHUTTING_DOWN:
    case eyeplant_interfaces_srv_dds__STATUS_INTERNAL_ERROR:
    case eyeplant_interfaces_srv_dds__STATUS_OUT_OF_RANGE:
    case eyeplant_interfaces_srv_dds__STATUS_OVER_LIMIT:
      return static_cast<ReplyStatus>(code);
  }
  return ReplyStatus::InternalError;
}

ReplyStatus reply_status(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok:
      return ReplyStatus::Ok;
    case PlanStatus::InvalidRequest:
      return ReplyStatus::InvalidRequest;
    case PlanStatus::Unreachable:
      return ReplyStatus::Unreachable;
    case PlanStatus::SolverFailed:
      return ReplyStatus::SolverFailed;
    case PlanStatus::OutOfRange:
      return ReplyStatus::OutOfRange;
  }
  return ReplyStatus::InternalError;
}

PlanStatus plan_status(ReplyStatus s) {
  switch (s) {
    case ReplyStatus::Ok:
      return PlanStatus::Ok;
    case ReplyStatus::InvalidRequest:
      return PlanStatus::InvalidRequest;
    case ReplyStatus::Unreachable:
      return PlanStatus::Unreachable;
    case ReplyStatus::OutOfRange:
      return PlanStatus::OutOfRange;
    default:
      return PlanStatus::SolverFailed;
  }
}

}  // namespace eyeplant::wire
