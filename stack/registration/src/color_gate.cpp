// The RGB -> hue/saturation table of the colour-ICP paper (see color_gate.hpp).
#include "aimbot/stack/color_gate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace aimbot::stack {

HueSat hue_saturation_direct(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const int mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  HueSat hs;
  if (mx == 0) return hs;
  hs.saturation = static_cast<std::uint8_t>((255 * c + mx / 2) / mx);  // rounded (max-min)/max
  if (c == 0) return hs;
  // Hexcone hue in sixths of the circle, exact in integers until the final rounding.
  double h6;
  if (mx == r) h6 = static_cast<double>(g - b) / c;
  else if (mx == g) h6 = 2.0 + static_cast<double>(b - r) / c;
  else h6 = 4.0 + static_cast<double>(r - g) / c;
  if (h6 < 0) h6 += 6.0;
  hs.hue = static_cast<std::uint8_t>(static_cast<int>(std::lround(h6 * 256.0 / 6.0)) & 0xFF);
  return hs;
}

namespace {

const std::vector<HueSat>& table() {
  static const std::vector<HueSat> t = [] {
    std::vector<HueSat> v(std::size_t{1} << 24);
    for (int r = 0; r < 256; ++r)
      for (int g = 0; g < 256; ++g)
        for (int b = 0; b < 256; ++b)
          v[(static_cast<std::size_t>(r) << 16) | (static_cast<std::size_t>(g) << 8) | static_cast<std::size_t>(b)] =
              hue_saturation_direct(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b));
    return v;
  }();
  return t;
}

}  // namespace

HueSat hue_saturation(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return table()[(static_cast<std::size_t>(r) << 16) | (static_cast<std::size_t>(g) << 8) | b];
}

bool ColorGate::compatible(const HueSat& a, const HueSat& b) const {
  const double ds = std::abs(a.saturation - b.saturation) / 255.0;
  if (ds > saturation_threshold) return false;
  const double min_s = min_saturation_for_hue * 255.0;
  if (a.saturation < min_s && b.saturation < min_s) return true;  // greys: hue undefined
  int dh = std::abs(a.hue - b.hue);
  dh = std::min(dh, 256 - dh);  // circular
  return dh * (360.0 / 256.0) <= hue_threshold_deg;
}

}  // namespace aimbot::stack
