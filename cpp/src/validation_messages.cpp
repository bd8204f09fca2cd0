#include "anmpc/validation_messages.hpp"

#include <sstream>

namespace anmpc {

std::string message(const Issue& issue) {
  if (!issue) return {};
  std::ostringstream out;
  out.precision(17);
  out << issue.field << ": " << issue.rule << " (got " << issue.got << ")";
  return out.str();
}

std::string validation_error(const ArmParams& params) { return message(check(params)); }

std::string validation_error(const ControllerConfig& config) { return message(check(config)); }

}  // namespace anmpc
