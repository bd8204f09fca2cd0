// The sensor model of the simulator: what a real joint encoder reports.
// Per period: Gaussian noise is added to the true angle, the sum is quantized
// to the encoder's count, and the reading is delayed by whole periods.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"

ANMPC_NAMESPACE_BEGIN

struct EncoderConfig {
  static constexpr int max_delay_periods = 100000;

  Real counts_per_rev = 0.0;  // 0: no quantization
  Real noise_std = 0.0;       // rad, per joint, independent
  int delay_periods = 0;
  std::uint64_t seed = 0;
};

// Empty when valid; otherwise "field: rule (got value)".
std::string validation_error(const EncoderConfig& config);

// A standard normal pair for (seed, counter): a pure function, so a run is
// reproducible across repeats, threads and processes (SplitMix64 + Box-Muller).
Vec2 standard_normal_pair(std::uint64_t seed, std::uint64_t counter) noexcept;

class Encoder {
 public:
  // Throws std::invalid_argument naming the field on an invalid config.
  explicit Encoder(const EncoderConfig& config);

  // The reading for control period k of the true angle `theta`; k counts up
  // from 0 by one per call. Until `delay_periods` readings have been taken,
  // the first reading is repeated.
  Vec2 read(std::int64_t k, const Vec2& theta) noexcept;

 private:
  Vec2 sample(std::int64_t k, const Vec2& theta) const noexcept;

  EncoderConfig config_;
  Real step_;                // rad per count; 0 without quantization
  std::vector<Vec2> history_;  // ring of the last delay_periods + 1 readings
};

ANMPC_NAMESPACE_END
