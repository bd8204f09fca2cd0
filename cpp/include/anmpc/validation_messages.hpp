// Host-side: the core's Issues as messages, "field: rule (got value)"; empty
// when there is none. Not part of a microcontroller build (it needs <string>).
#pragma once

#include <string>

#include "anmpc/arm_model.hpp"
#include "anmpc/controller_config.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/validation.hpp"

ANMPC_NAMESPACE_BEGIN

std::string message(const Issue& issue);
std::string validation_error(const ArmParams& params);
std::string validation_error(const ArmModel& model);
std::string validation_error(const ControllerConfig& config);
std::string validation_error(const ControllerConfig& config, const ArmModel& model);

ANMPC_NAMESPACE_END
