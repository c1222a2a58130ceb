// Our physics against FIRASim's recorded trials (tests/data/firasim-calibration/, 38 trials of 3
// repetitions): every trial replayed with the default profile at FIRASim's 16 ms frames meets the
// acceptance bounds of the calibration (steady speeds and turn rates 5 %, 63 % rise times 20 %,
// braking distance and turn 20 % of the recorded range, ball deceleration 10 %, wall restitution
// 0.1, the ball's speed after a robot hits it 15 %, robot and ball within 3 cm of a repetition
// after 1 s), but for the known deviations (sim/calibration_comparison.cpp, docs/physics.md),
// each with its reason. The legacy profile fails them, and the measuring code reads FIRASim's
// recordings as the recorder's own analysis (summary.json) did.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "sim/calibration_comparison.h"
#include "sim/physics_profile.h"
#include "tests/support/temp_dir.h"

namespace vsss::sim {
namespace {

constexpr const char* kDataDir = "tests/data/firasim-calibration";

// Every trial of groups A..E (recording-notes.md), so that none can go missing unnoticed.
const std::vector<std::string> kTrials = {"A01_L+5_R+5",
                                          "A02_L+10_R+10",
                                          "A03_L+20_R+20",
                                          "A04_L+30_R+30",
                                          "A05_L+40_R+40",
                                          "A06_L+50_R+50",
                                          "A07_L+70_R+70",
                                          "A08_L-30_R-30",
                                          "A09_L-10_R+10",
                                          "A10_L-30_R+30",
                                          "A11_L-50_R+50",
                                          "A12_L+10_R+30",
                                          "A13_L+20_R+50",
                                          "A14_L+50_R+20",
                                          "B1_fb40_every2",
                                          "B2_fb40_every4",
                                          "B3_fb40_every8",
                                          "B4_turn30_every4",
                                          "C10_endwall_y0.4_v0.5",
                                          "C11_endwall_y0.4_v0.3",
                                          "C1_vx0.3",
                                          "C2_vx0.6",
                                          "C3_vx1.0",
                                          "C4_vx1.5",
                                          "C5_vx2.0",
                                          "C6_diag30_v1.0",
                                          "C7_diag60_v1.0",
                                          "C8_endwall_y0.4_v1.0",
                                          "C9_endwall_y0.4_v2.0",
                                          "D1_push20",
                                          "D2_push40",
                                          "D3_push60",
                                          "D4_spin50_ball_side",
                                          "D5_spin50_ball_front",
                                          "D6_runup_push40",
                                          "D7_runup_push60",
                                          "E1_wall_headon30",
                                          "E2_wall_45deg30"};

const std::vector<TrialRun>& recordings() {
  static const std::vector<TrialRun> runs = read_trial_directory(kDataDir);
  return runs;
}

// The comparison of every trial with a profile, computed once per profile.
const std::map<std::string, TrialComparison>& compared(const std::string& profile) {
  static std::map<std::string, std::map<std::string, TrialComparison>> cache;
  auto [it, added] = cache.try_emplace(profile);
  if (added) {
    for (TrialComparison& c :
         compare_with_recordings(recordings(), physics_profile(profile), FieldGeometry{}))
      it->second.emplace(c.trial, std::move(c));
  }
  return it->second;
}

TEST(FirasimCalibration, TheDataHoldsEveryTrialThreeTimes) {
  std::map<std::string, int> reps;
  for (const TrialRun& r : recordings()) ++reps[r.trial];
  ASSERT_EQ(reps.size(), kTrials.size());
  for (const std::string& t : kTrials) EXPECT_EQ(reps[t], 3) << t;
}

class Trial : public ::testing::TestWithParam<std::string> {};

TEST_P(Trial, MeetsTheBoundsWithTheDefaultProfile) {
  const auto& all = compared("firasim");
  const auto it = all.find(GetParam());
  ASSERT_NE(it, all.end()) << GetParam() << " not in " << kDataDir;
  int judged = 0;
  for (const FigureComparison& f : it->second.figures) {
    if (!f.judged) continue;
    ++judged;
    if (!f.excused.empty()) {
      std::printf("%s %s: %.4g vs %.4g..%.4g, known deviation: %s\n", GetParam().c_str(),
                  f.ours.name.c_str(), f.ours.value, f.recorded_min, f.recorded_max,
                  f.excused.c_str());
      continue;
    }
    EXPECT_TRUE(f.pass) << f.ours.name << ": ours " << f.ours.value << " " << f.ours.unit
                        << ", FIRASim " << f.recorded_mean << " (" << f.recorded_min << ".."
                        << f.recorded_max << ")";
  }
  // Every trial has at least its position after 1 s checked.
  EXPECT_GE(judged, 1);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name;
  for (char c : info.param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}
INSTANTIATE_TEST_SUITE_P(FirasimCalibration, Trial, ::testing::ValuesIn(kTrials), test_name);

// The test can fail: the model before the calibration misses most of the bounds.
TEST(FirasimCalibration, TheLegacyProfileFails) {
  int trials_passing = 0, failed_checks = 0;
  for (const auto& [trial, c] : compared("legacy")) {
    trials_passing += c.pass() ? 1 : 0;
    for (const FigureComparison& f : c.figures) failed_checks += f.judged && !f.pass ? 1 : 0;
  }
  std::printf("legacy profile: %d of %zu trials pass, %d checks fail\n", trials_passing,
              kTrials.size(), failed_checks);
  EXPECT_LT(trials_passing, static_cast<int>(kTrials.size()) / 2);
  EXPECT_GT(failed_checks, 50);
}

// A known deviation that no longer deviates should leave the list.
TEST(FirasimCalibration, KnownDeviationsStillDeviate) {
  for (const KnownDeviation& d : known_deviations()) {
    const auto& all = compared("firasim");
    ASSERT_TRUE(all.count(d.trial)) << d.trial;
    bool found = false;
    for (const FigureComparison& f : all.at(d.trial).figures) {
      if (f.ours.name != d.figure) continue;
      found = true;
      EXPECT_TRUE(f.judged && !f.pass) << d.trial << " " << d.figure << " passes now";
    }
    EXPECT_TRUE(found) << d.trial << " has no figure " << d.figure;
  }
}

// Our measuring code, applied to FIRASim's own rows, gives the recorder's analysis: the figures
// compared are the README's.
TEST(CalibrationMeasurement, ReadsFirasimsRecordingsAsTheRecordersAnalysis) {
  std::ifstream in(std::string(kDataDir) + "/summary.json");
  ASSERT_TRUE(in);
  const nlohmann::json summary = nlohmann::json::parse(in);
  // Figure name -> the analysis' key, per group.
  const std::map<char, std::vector<std::pair<std::string, std::string>>> keys = {
      {'A',
       {{"speed", "v_ss_mps"},
        {"turn", "w_ss_radps"},
        {"rise v", "rise63_v_s"},
        {"rise w", "rise63_w_s"},
        {"brake dist", "brake_dist_m"},
        {"brake turn", "brake_turn_rad"}}},
      {'C', {{"decel", "roll_decel_mps2"}}},
      {'D',
       {{"ball end drive", "ball_speed_end_drive_mps"},
        {"ball +0.5s", "ball_speed_0.5s_after_stop_mps"},
        {"ball peak", "ball_peak_speed_mps"}}},
      {'E', {{"contact t", "contact_t_s"}}}};
  int compared_figures = 0;
  for (const TrialRun& run : recordings()) {
    const std::string group(1, run.group());
    const nlohmann::json& theirs =
        summary.at("groups").at(group).at(run.trial + "#" + std::to_string(run.rep));
    const std::vector<Figure> ours = measure_trial(run);
    const auto value = [&](const std::string& name) {
      for (const Figure& f : ours)
        if (f.name == name) return f.value;
      return std::nan("");
    };
    std::vector<std::pair<double, double>> pairs;  // ours, theirs
    if (keys.count(run.group())) {
      for (const auto& [name, key] : keys.at(run.group())) {
        if (!theirs.contains(key) || theirs.at(key).is_null() || std::isnan(value(name))) continue;
        pairs.emplace_back(value(name), theirs.at(key).get<double>());
      }
    }
    if (run.group() == 'C' && theirs.contains("bounces") && !theirs.at("bounces").empty()) {
      const nlohmann::json& b = theirs.at("bounces").front();
      pairs.emplace_back(value("e first"), b.at("e_normal").get<double>());
      pairs.emplace_back(value("e 0.128s"), b.at("e_normal_0.128s").get<double>());
    }
    for (const auto& [mine, recorded] : pairs) {
      ++compared_figures;
      // The analysis rounds to 4 decimals (and to 3 for e).
      EXPECT_NEAR(mine, recorded, std::max(1e-3 * std::abs(recorded), 6e-4))
          << run.trial << " #" << run.rep;
    }
  }
  EXPECT_GT(compared_figures, 250);
}

TEST(CalibrationTrialCsv, MalformedFilesAreNamedWithTheirLine) {
  test::TempDir dir("vsss-calibration");
  {
    std::ofstream(dir / "not_a_trial.csv") << "a,b,c\n1,2,3\n";
    std::ofstream(dir / "bad.csv")
        << "trial,rep,k,t_sim_s,sent_L_radps,sent_R_radps,robot_x_m,robot_y_m,robot_theta_rad,"
           "robot_vx_mps,robot_vy_mps,robot_w_radps,ball_x_m,ball_y_m,ball_vx_mps,ball_vy_mps\n"
           "A01,1,0,0,1,1,0,0,0,0,0,0,0,0,0,0\n"
           "A01,1,1,0.016,1,1,x,0,0,0,0,0,0,0,0,0\n";
  }
  try {
    read_trial_csv(dir / "bad.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: robot_x_m 'x' is not a number"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_trial_csv(dir / "not_a_trial.csv"), std::runtime_error);
  // A directory reads its trial CSVs and skips the others; bad.csv is one, and it is bad.
  EXPECT_THROW(read_trial_directory(dir.path().string()), std::runtime_error);
}

TEST(CalibrationTrialCsv, ReplayStartsWhereTheRecordingStarts) {
  for (const TrialRun& run : recordings()) {
    if (run.rep != 1 || (run.trial != "A12_L+10_R+30" && run.trial != "C8_endwall_y0.4_v1.0"))
      continue;
    const TrialRun ours = replay_trial(run, PhysicsSettings{}, FieldGeometry{});
    ASSERT_EQ(ours.frames.size(), run.frames.size());
    const int k0 = replay_start_k(run);
    const TrialFrame* a = ours.frame(k0);
    const TrialFrame* b = run.frame(k0);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(distance(a->robot.position_m, b->robot.position_m), 0.0, 1e-6);
    EXPECT_NEAR(distance(a->ball_m, b->ball_m), 0.0, 1e-6);
    EXPECT_NEAR(distance(a->ball_velocity_mps, b->ball_velocity_mps), 0.0, 1e-6);
    EXPECT_EQ(ours.frames.back().k, run.frames.back().k);
  }
}

}  // namespace
}  // namespace vsss::sim
