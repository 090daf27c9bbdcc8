// Metrics, pass/fail criteria and the metrics.json shape; report rendering smoke test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/eval/report.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/io/tum.hpp"

namespace ev = aimbot::eval;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = "aimbot_test_metrics_report_" + std::string(info->name()) + "_" + std::to_string(::getpid());
  fs::path d = fs::temp_directory_path() / dir;
  fs::create_directories(d);
  return d / name;
}

bool passes(double value, const std::string& op, double threshold) {
  ev::MetricsReport r;
  r.set("m", value);
  r.criteria.push_back({"m", op, threshold});
  ev::evaluate_criteria(r, "s.yaml");
  return r.criteria[0].passed;
}

}  // namespace

TEST(MetricsReport, OperatorsCompareValueAgainstThreshold) {
  EXPECT_TRUE(passes(1.0, "<", 2.0));
  EXPECT_FALSE(passes(2.0, "<", 2.0));
  EXPECT_TRUE(passes(2.0, "<=", 2.0));
  EXPECT_FALSE(passes(2.1, "<=", 2.0));
  EXPECT_TRUE(passes(3.0, ">", 2.0));
  EXPECT_FALSE(passes(2.0, ">", 2.0));
  EXPECT_TRUE(passes(2.0, ">=", 2.0));
  EXPECT_FALSE(passes(1.9, ">=", 2.0));
  EXPECT_TRUE(passes(0.0, "==", 0.0));
  EXPECT_FALSE(passes(1.0, "==", 0.0));
  EXPECT_TRUE(passes(1.0, "!=", 0.0));
  EXPECT_FALSE(passes(0.0, "!=", 0.0));
  // A NaN metric (e.g. ATE with nothing matched) never passes, not even "!=".
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const char* op : {"<", "<=", ">", ">=", "==", "!="}) EXPECT_FALSE(passes(nan, op, 1.0)) << op;
}

TEST(MetricsReport, UnknownOpIsInputErrorNamingSourceAndCriterion) {
  ev::MetricsReport r;
  r.scenario = "corridor";
  r.set("ate_rmse_m", 0.1);
  r.criteria.push_back({"ate_rmse_m", "<", 1.0});
  r.criteria.push_back({"ate_rmse_m", "=<", 1.0});
  try {
    ev::evaluate_criteria(r, "scenarios/corridor.yaml");
    FAIL() << "expected InputError";
  } catch (const aimbot::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "scenarios/corridor.yaml: criteria[1] (ate_rmse_m): unknown op '=<' (expected < <= > >= == !=)");
  }
  EXPECT_THROW(ev::evaluate_criteria(r), aimbot::InputError);  // falls back to the scenario name
  EXPECT_FALSE(ev::is_valid_op("=<"));
  EXPECT_TRUE(ev::is_valid_op("!="));
}

TEST(MetricsReport, MissingMetricFailsWithNaNAndIsKept) {
  ev::MetricsReport r;
  r.set("collisions", 0);
  r.criteria.push_back({"collisions", "==", 0});
  r.criteria.push_back({"goal_reached", "==", 1});
  ev::evaluate_criteria(r);
  ASSERT_EQ(r.criteria.size(), 2u);
  EXPECT_TRUE(r.criteria[0].passed);
  EXPECT_FALSE(r.criteria[1].passed);
  EXPECT_TRUE(std::isnan(r.criteria[1].value));
  EXPECT_FALSE(r.passed());
  r.set("goal_reached", 1);
  ev::evaluate_criteria(r);
  EXPECT_TRUE(r.passed());
}

TEST(MetricsReport, SetReplacesInPlaceAndKeepsInsertionOrder) {
  ev::MetricsReport r;
  r.set("z", 1);
  r.set("a", 2);
  r.set("z", 3);
  ASSERT_EQ(r.metrics.size(), 2u);
  EXPECT_EQ(r.metrics[0].first, "z");
  EXPECT_EQ(r.get("z"), 3.0);
  EXPECT_EQ(r.get("nope"), std::nullopt);
  EXPECT_TRUE(r.passed());  // no criteria
  r.criteria.push_back({"z", "<", 5});
  EXPECT_FALSE(r.passed()) << "an unevaluated criterion must not pass";
}

TEST(MetricsReport, JsonShapeParsesBack) {
  ev::MetricsReport r;
  r.scenario = "tour_office";
  r.set("path_length_m", 12.5);
  r.set("ate_se2_rmse_m", 0.04);
  r.set("undefined_m", std::numeric_limits<double>::quiet_NaN());
  r.criteria.push_back({"ate_se2_rmse_m", "<", 0.1});
  r.criteria.push_back({"loop_closures", ">=", 1});
  ev::evaluate_criteria(r);
  const fs::path path = scratch("metrics.json");
  ev::write_metrics_json(r, path.string());
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));

  const nlohmann::json j = nlohmann::json::parse(std::ifstream(path));
  EXPECT_EQ(j.at("scenario"), "tour_office");
  EXPECT_EQ(j.at("passed"), false);
  ASSERT_TRUE(j.at("metrics").is_object());
  EXPECT_DOUBLE_EQ(j["metrics"].at("path_length_m").get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(j["metrics"].at("ate_se2_rmse_m").get<double>(), 0.04);
  EXPECT_TRUE(j["metrics"].at("undefined_m").is_null());
  // Insertion order survives in the file text.
  std::ifstream raw(path);
  const std::string text((std::istreambuf_iterator<char>(raw)), {});
  EXPECT_LT(text.find("path_length_m"), text.find("ate_se2_rmse_m"));
  ASSERT_TRUE(j.at("criteria").is_array());
  ASSERT_EQ(j["criteria"].size(), 2u);
  const auto& c0 = j["criteria"][0];
  EXPECT_EQ(c0.at("metric"), "ate_se2_rmse_m");
  EXPECT_EQ(c0.at("op"), "<");
  EXPECT_DOUBLE_EQ(c0.at("threshold").get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(c0.at("value").get<double>(), 0.04);
  EXPECT_EQ(c0.at("passed"), true);
  const auto& c1 = j["criteria"][1];
  EXPECT_EQ(c1.at("metric"), "loop_closures");
  EXPECT_TRUE(c1.at("value").is_null());
  EXPECT_EQ(c1.at("passed"), false);
  EXPECT_EQ(c1.size(), 5u);
}

TEST(Report, RendersPngAndEscapedHtml) {
  aimbot::hal::OccupancyGrid g;
  g.width = 40;
  g.height = 20;
  g.resolution_m = 0.1;
  g.origin = {-1.0, -1.0, 0.0};
  g.cells.assign(800, 0);
  for (int c = 0; c < 40; ++c) g.at(c, 19) = 100;  // wall along the top (highest y)
  for (int c = 0; c < 10; ++c) g.at(c, 0) = -1;
  std::vector<aimbot::hal::StampedPose> path;
  for (int i = 0; i <= 20; ++i) path.push_back(aimbot::io::pose2_to_stamped(i, {-0.5 + 0.15 * i, 0.3 + 0.02 * i, 0.0}));
  const fs::path png = scratch("map.png");
  ev::render_map_png(g, {{"ground truth", path, {0, 120, 255}}}, png.string(), 400);
  ASSERT_TRUE(fs::exists(png));
  std::ifstream in(png, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");

  ev::MetricsReport r;
  r.scenario = "a<b";
  r.set("x_m", 1.0);
  r.criteria.push_back({"x_m", "<", 0.5});
  ev::evaluate_criteria(r);
  const fs::path html = scratch("report.html");
  ev::write_report_html(html.string(), r, {"map.png"}, "Run <1>");
  std::ifstream hin(html);
  const std::string h((std::istreambuf_iterator<char>(hin)), {});
  EXPECT_NE(h.find("<title>Run &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(h.find("a&lt;b"), std::string::npos);
  EXPECT_NE(h.find("FAILED"), std::string::npos);
  EXPECT_NE(h.find("<img src=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos);
  EXPECT_NE(h.find("&lt; 0.5"), std::string::npos);
}
