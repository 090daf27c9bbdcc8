// The SICK LMS1xx's CoLa-A protocol (issue 13): measurement telegrams parse
// into the HAL's LaserScan with the device's units converted; malformed
// telegrams (short, non-hex, over-wide, missing channel, NaN scale) are
// TelegramErrors naming the field; random mutations never crash; the framer
// survives junk, split reads and cut-off telegrams; the scan counter's
// repeats and jumps are reported.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "aimbot/hal/real/cola_a.hpp"

namespace aimbot::hal::real {
namespace {

std::string hex(unsigned v) {
  char s[16];
  std::snprintf(s, sizeof s, "%X", v);
  return s;
}

// A telegram as an LMS100 sends it: 270 degrees at 0.5 degrees, 50 Hz.
std::string telegram(unsigned scan_counter, const std::vector<unsigned>& mm, const std::string& scale = "3F800000",
                     const std::string& encoders = "0", const std::string& channels8 = "0") {
  std::string t = "sSN LMDscandata 1 1 89A27F 0 0 2E0 ";
  for (const std::string& part : {hex(scan_counter), std::string(" 5E8F1C 5E9C8A 0 0 0 0 0 1388 168 "), encoders, std::string(" 1 DIST1 "), scale,
                                  std::string(" 00000000 FFF92230 1388 "), hex(static_cast<unsigned>(mm.size()))})
    t += part;
  for (const unsigned v : mm) {
    t += ' ';
    t += hex(v);
  }
  t += ' ';
  t += channels8;
  t += " 0 0 0 0 0";
  return t;
}

std::vector<unsigned> ranges(std::size_t n) {
  std::vector<unsigned> mm(n);
  for (std::size_t i = 0; i < n; ++i) mm[i] = static_cast<unsigned>(500 + 10 * i);
  return mm;
}

TEST(ColaA, AMeasurementTelegramBecomesALaserScan) {
  std::vector<unsigned> mm = ranges(541);
  mm[7] = 0;  // no echo
  const ScanTelegram t = parse_scan_telegram(telegram(0x2E4, mm));
  EXPECT_EQ(t.scan_counter, 0x2E4u);
  EXPECT_EQ(t.telegram_counter, 0x2E0u);
  EXPECT_DOUBLE_EQ(t.scan_frequency_hz, 50.0);
  EXPECT_DOUBLE_EQ(t.measurement_frequency_hz, 36000.0);
  ASSERT_EQ(t.ranges_m.size(), 541u);
  EXPECT_FLOAT_EQ(t.ranges_m[0], 0.5f);
  EXPECT_FLOAT_EQ(t.ranges_m[540], 5.9f);
  EXPECT_TRUE(std::isinf(t.ranges_m[7]));
  const LaserScan s = to_laser_scan(t, 12.5);
  EXPECT_EQ(s.stamp, 12.5);
  EXPECT_NEAR(s.angle_min_rad, -135.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(s.angle_max_rad, 135.0 * M_PI / 180.0, 1e-5);
  EXPECT_NEAR(s.angle_increment_rad, 0.5 * M_PI / 180.0, 1e-7);
  EXPECT_NEAR(s.scan_time_s, 0.02, 1e-7);
  EXPECT_TRUE(s.intensities.empty());
}

TEST(ColaA, ScaleFactorEncodersAndAnEightBitRemissionChannel) {
  std::string rssi = "1 RSSI1 3F800000 00000000 FFF92230 1388 3 10 20 FF";
  const ScanTelegram t = parse_scan_telegram(telegram(1, {100, 200, 300}, "40000000", "1 1A2B 3", rssi));
  ASSERT_EQ(t.ranges_m.size(), 3u);
  EXPECT_FLOAT_EQ(t.ranges_m[1], 0.4f) << "scale factor 2.0";
  ASSERT_EQ(t.intensities.size(), 3u);
  EXPECT_FLOAT_EQ(t.intensities[2], 255.0f);
}

void expect_error(const std::string& body, const std::string& needle) {
  try {
    parse_scan_telegram(body);
    ADD_FAILURE() << "accepted: " << body.substr(0, 120);
  } catch (const TelegramError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(ColaA, MalformedTelegramsAreErrorsNamingTheField) {
  const std::string good = telegram(5, ranges(541));
  expect_error(good.substr(0, good.size() / 2), "DIST1");                       // cut off inside the data
  expect_error(good.substr(0, 40), "ends before");                              // cut off in the header
  expect_error(telegram(5, ranges(3), "7FC00000"), "scale factor");             // NaN
  expect_error(telegram(5, ranges(3), "3F8G0000"), "scale factor");             // not hex
  expect_error(telegram(5, {0x12345}), "channel value");                        // wider than 16 bits
  expect_error("sSN LMDscandata 1 1 89A27F 0 0 2E0 5 5E8F1C 5E9C8A 0 0 0 0 0 1388 168 0 0 0 0 0 0 0 0", "no DIST1");
  expect_error(telegram(5, ranges(3), "3F800000", "FFFF"), "encoder");          // 65535 encoders announced
  expect_error("sRA LMPscancfg 1388 1 1388 FFF92230 225510", "not an LMDscandata");
  expect_error("sXX LMDscandata", "command type");
  expect_error("", "ends before");
}

TEST(ColaA, RandomMutationsOfATelegramNeverCrash) {
  const std::string good = telegram(9, ranges(541), "3F800000", "0", "1 RSSI1 3F800000 00000000 FFF92230 1388 2 1 2");
  std::mt19937 rng(7);
  const std::string alphabet = "0123456789ABCDEFG -\x02\x03z";
  int parsed = 0, refused = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string t = good;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits && !t.empty(); ++e) {
      const std::size_t at = rng() % t.size();
      switch (rng() % 3) {
        case 0: t[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: t.erase(at, 1 + rng() % 8); break;
        default: t.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
      }
    }
    try {
      const ScanTelegram s = parse_scan_telegram(t);
      for (const float r : s.ranges_m) ASSERT_TRUE(r > 0.0f) << t;
      ++parsed;
    } catch (const TelegramError&) {
      ++refused;
    }
  }
  // Most mutations break a field; some leave a telegram that still parses
  // (a digit changed in a range).
  EXPECT_GT(refused, 1000);
  EXPECT_GT(parsed, 0);
}

TEST(ColaA, FramerSplitsAStreamWithJunkSplitReadsAndCutOffTelegrams) {
  Framer f;
  const std::string a = frame("sRA STlms 7 0"), b = frame(telegram(1, ranges(4)));
  std::string stream = "junk";
  for (const std::string& part : {a, std::string("\x02") + "cut off", b, std::string("tail")}) stream += part;
  for (std::size_t i = 0; i < stream.size(); i += 3) f.feed(stream.data() + i, std::min<std::size_t>(3, stream.size() - i));
  EXPECT_EQ(*f.next(), "sRA STlms 7 0");
  EXPECT_EQ(parse_scan_telegram(*f.next()).ranges_m.size(), 4u);
  EXPECT_FALSE(f.next());
  EXPECT_EQ(f.dropped_bytes(), std::string("junk").size() + std::string("cut off").size() + 1 + std::string("tail").size());
  const std::string huge(kMaxTelegramBytes + 10, 'A');
  f.feed("\x02", 1);
  f.feed(huge.data(), huge.size());
  f.feed(a.data(), a.size());
  EXPECT_EQ(f.overlong_telegrams(), 1u);
  EXPECT_EQ(*f.next(), "sRA STlms 7 0") << "framing restarts at the next STX";
}

TEST(ColaA, TheScanCounterReportsRepeatsAndLostScans) {
  ScanSequence s;
  EXPECT_EQ(s.add(0xFFFE), ScanSequence::Step::kFirst);
  EXPECT_EQ(s.add(0xFFFF), ScanSequence::Step::kNext);
  EXPECT_EQ(s.add(0x0000), ScanSequence::Step::kNext) << "the 16-bit counter wraps";
  EXPECT_EQ(s.add(0x0000), ScanSequence::Step::kRepeat);
  EXPECT_EQ(s.add(0x0003), ScanSequence::Step::kJump);
  EXPECT_EQ(s.repeats(), 1u);
  EXPECT_EQ(s.lost(), 2u);
  EXPECT_EQ(s.add(0x0001), ScanSequence::Step::kJump) << "back: the device restarted";
  EXPECT_EQ(s.lost(), 2u);
}

}  // namespace
}  // namespace aimbot::hal::real
