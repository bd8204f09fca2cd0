#include "anmpc/encoder.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

ANMPC_NAMESPACE_BEGIN

namespace {

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Uniform in (0, 1]: 53 random bits, never 0, so log() is finite.
Real unit_interval(std::uint64_t bits) noexcept {
  return (static_cast<Real>(bits >> 11) + 1.0) * 0x1.0p-53;
}

}  // namespace

std::string validation_error(const EncoderConfig& c) {
  std::ostringstream out;
  out.precision(17);
  if (!(std::isfinite(c.counts_per_rev) && (c.counts_per_rev == 0.0 || c.counts_per_rev >= 1.0) &&
        c.counts_per_rev == std::floor(c.counts_per_rev))) {
    out << "counts_per_rev: must be a whole number >= 1, or none (got " << c.counts_per_rev << ")";
  } else if (!(std::isfinite(c.noise_std) && c.noise_std >= 0.0)) {
    out << "noise_std: must be finite and >= 0 (got " << c.noise_std << ")";
  } else if (c.delay_periods < 0 || c.delay_periods > EncoderConfig::max_delay_periods) {
    out << "delay_periods: must be in [0, " << EncoderConfig::max_delay_periods << "] (got "
        << c.delay_periods << ")";
  }
  return out.str();
}

Vec2 standard_normal_pair(std::uint64_t seed, std::uint64_t counter) noexcept {
  const std::uint64_t key = splitmix64(seed) ^ (counter * 0xD1B54A32D192ED03ull);
  const std::uint64_t a = splitmix64(key);
  const std::uint64_t b = splitmix64(a ^ 0xA0761D6478BD642Full);
  const Real radius = std::sqrt(-2.0 * std::log(unit_interval(a)));
  const Real angle = two_pi * unit_interval(b);
  return Vec2(radius * std::cos(angle), radius * std::sin(angle));
}

Encoder::Encoder(const EncoderConfig& config)
    : config_(config), step_(0.0) {
  const std::string error = validation_error(config);
  if (!error.empty()) throw std::invalid_argument(error);
  if (config.counts_per_rev > 0.0) step_ = two_pi / config.counts_per_rev;
  history_.assign(static_cast<std::size_t>(config.delay_periods) + 1, Vec2::Zero());
}

Vec2 Encoder::sample(std::int64_t k, const Vec2& theta) const noexcept {
  Vec2 reading = theta;
  if (config_.noise_std > 0.0) {
    reading += config_.noise_std * standard_normal_pair(config_.seed, static_cast<std::uint64_t>(k));
  }
  if (step_ > 0.0) {
    for (int i = 0; i < 2; ++i) reading(i) = step_ * std::round(reading(i) / step_);
  }
  return reading;
}

Vec2 Encoder::read(std::int64_t k, const Vec2& theta) noexcept {
  const auto size = static_cast<std::int64_t>(history_.size());
  const Vec2 now = sample(k, theta);
  if (k == 0) {
    for (Vec2& slot : history_) slot = now;
  }
  history_[static_cast<std::size_t>(k % size)] = now;
  // The slot after k's holds the reading of period k - delay (or the first one).
  return history_[static_cast<std::size_t>((k + 1) % size)];
}

ANMPC_NAMESPACE_END
