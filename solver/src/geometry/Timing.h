// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: wall-clock timing of the solver's phases.
#pragma once

#include <chrono>

namespace springblend
{

/// Seconds since `since`.
inline double SecondsSince(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Adds the wall-clock time of its scope to a total.
class ScopedTimer
{
public:
  explicit ScopedTimer(double& total)
    : Total(total)
    , Start(std::chrono::steady_clock::now())
  {
  }
  ~ScopedTimer() { Total += SecondsSince(Start); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
  double& Total;
  std::chrono::steady_clock::time_point Start;
};

} // namespace springblend
