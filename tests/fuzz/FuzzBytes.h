// SPDX-License-Identifier: BSD-3-Clause
// The fuzzer's bytes read as numbers and choices, for the libFuzzer targets. Past the end of
// the input every byte reads as 0.
#pragma once

#include <cstddef>
#include <cstdint>

namespace springblend_fuzz
{

struct Bytes
{
  const uint8_t* Data;
  size_t Size;
  size_t At = 0;
  /// A value in [lo, hi] from the next byte.
  double Next(double lo, double hi)
  {
    const uint8_t b = At < Size ? Data[At] : 0;
    ++At;
    return lo + (hi - lo) * (b / 255.0);
  }
  /// One of 0 .. n-1.
  int Choice(int n) { return static_cast<int>(Next(0.0, n - 1e-9)); }
  bool OneIn(int n) { return Choice(n) == 0; }
};

} // namespace springblend_fuzz
