#include "anmpc/validation_messages.hpp"

#include <sstream>

ANMPC_NAMESPACE_BEGIN

std::string message(const Issue& issue) {
  if (!issue) return {};
  std::ostringstream out;
  out.precision(17);
  out << issue.field << ": " << issue.rule << " (got " << issue.got << ")";
  return out.str();
}

std::string validation_error(const ArmParams& params) { return message(check(params)); }

std::string validation_error(const ArmModel& model) { return message(check(model)); }

std::string validation_error(const ControllerConfig& config) { return message(check(config)); }

std::string validation_error(const ControllerConfig& config, const ArmModel& model) {
  return message(check(config, model));
}

ANMPC_NAMESPACE_END
