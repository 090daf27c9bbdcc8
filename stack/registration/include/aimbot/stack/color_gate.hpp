// Hue/saturation of sRGB colours and the colour-ICP paper's pair rejection.
// The paper converts RGB to HSI through a table of all 2^24 RGB values and
// rejects pairs whose hue or saturation disagree, ignoring intensity so that
// lighting changes do not reject good pairs. We use the HSV hexcone hue and
// saturation (max-min)/max, quantised to 8 bits each (hue step 360/256 deg).
//
// Table: 2^24 entries of 2 bytes = 32 MiB, built once on first use (a
// function-local static: thread-safe), about 0.1 s.
#pragma once

#include <cstdint>

#include "aimbot/hal/point_cloud.hpp"

namespace aimbot::stack {

struct HueSat {
  std::uint8_t hue = 0;         // 0..255 <-> 0..360 deg (0 for greys)
  std::uint8_t saturation = 0;  // 0..255 <-> 0..1
  bool operator==(const HueSat&) const = default;
};

// Direct computation (what the table holds).
HueSat hue_saturation_direct(std::uint8_t r, std::uint8_t g, std::uint8_t b);
// Table look-up (builds the table on the first call).
HueSat hue_saturation(std::uint8_t r, std::uint8_t g, std::uint8_t b);
inline HueSat hue_saturation(const hal::Rgb8& c) { return hue_saturation(c[0], c[1], c[2]); }

// Pair test of the paper: compatible unless the circular hue difference
// exceeds hue_threshold_deg (only when either saturation reaches
// min_saturation_for_hue) or the saturation difference exceeds
// saturation_threshold.
struct ColorGate {
  double hue_threshold_deg = 20.0;
  double saturation_threshold = 0.2;
  double min_saturation_for_hue = 0.15;
  bool compatible(const HueSat& a, const HueSat& b) const;
};

}  // namespace aimbot::stack
