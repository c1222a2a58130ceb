// The report of a short match: every figure a PNG that decodes at its size, the expected key
// moments snapshotted (the staged goal, each team's slowest tick, switches), every CSV written,
// and index.html referencing every figure and table file that exists and nothing that does not.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "analysis/analysis.h"
#include "reports/html_index.h"
#include "reports/report.h"
#include "simulated_log.h"

namespace vsss::reports {
namespace {

namespace fs = std::filesystem;

class ReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string((testing::test_dir() / "report").string());
    summary_ = new ReportSummary(write_report(testing::simulated_log(), *dir_));
  }
  static void TearDownTestSuite() {
    delete summary_;
    delete dir_;
  }
  static const ReportFile* figure(const std::string& name) {
    for (const ReportFile& f : summary_->figures)
      if (f.name == name) return &f;
    return nullptr;
  }
  static std::string* dir_;
  static ReportSummary* summary_;
};

std::string* ReportTest::dir_ = nullptr;
ReportSummary* ReportTest::summary_ = nullptr;

TEST_F(ReportTest, EveryFigureIsAPngOfItsSize) {
  const std::map<std::string, std::pair<int, int>> sizes{
      {"role_timeline.png", {1200, 86 + 8 * 34 + 60}},  // 6 robots + goals + fouls lanes
      {"tick_time_histogram.png", {900, 520}},
      {"ball_heat_map.png", {820, 620}},
      {"trajectories.png", {3 * 420 + 20, 56 + 2 * (360 + 22) + 10}},
      {"quality.png", {1200, 86 + 6 * 44 + 60}},  // a row per robot
  };
  ASSERT_FALSE(summary_->figures.empty());
  for (const ReportFile& f : summary_->figures) {
    const cv::Mat img = cv::imread((fs::path(*dir_) / f.name).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(img.empty()) << f.name;
    EXPECT_FALSE(f.caption.empty()) << f.name;
    if (f.name.rfind("snapshot_", 0) == 0) {
      EXPECT_EQ(img.cols, 700) << f.name;
      EXPECT_EQ(img.rows, 620) << f.name;
    } else if (sizes.count(f.name)) {
      EXPECT_EQ(img.cols, sizes.at(f.name).first) << f.name;
      EXPECT_EQ(img.rows, sizes.at(f.name).second) << f.name;
    } else {
      EXPECT_GT(img.cols, 100) << f.name;
      EXPECT_GT(img.rows, 100) << f.name;
    }
  }
}

TEST_F(ReportTest, HasEveryChartTreeAndKeyMoment) {
  for (const char* name :
       {"role_timeline.png", "tick_time_histogram.png", "timing_breakdown.png", "ball_heat_map.png",
        "trajectories.png", "quality.png", "tree_yellow_goalkeeper.png", "tree_yellow_main.png",
        "tree_yellow_assistant.png", "tree_blue_goalkeeper.png", "tree_blue_main.png",
        "tree_blue_assistant.png", "snapshot_slowest_tick_yellow.png",
        "snapshot_slowest_tick_blue.png", "tree_slowest_tick_yellow.png",
        "tree_slowest_tick_blue.png"})
    EXPECT_TRUE(figure(name)) << name;
  const ReportFile* goal = figure("snapshot_goal_01.png");
  ASSERT_TRUE(goal);
  EXPECT_NE(goal->caption.find("goal 1 (blue scores"), std::string::npos) << goal->caption;
  EXPECT_FALSE(figure("snapshot_goal_02.png"));
  // Up to four switches a team, as many as the match had.
  const auto match = analysis::analyse(testing::simulated_log());
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    int switches = 0;
    for (const auto& s : match.roles.switches) switches += s.team == team && !s.initial;
    int snapshots = 0;
    for (const ReportFile& f : summary_->figures)
      snapshots += f.name.rfind(fmt::format("snapshot_switch_{}_", to_string(team)), 0) == 0;
    EXPECT_EQ(snapshots, std::min(switches, 4)) << to_string(team);
  }
}

TEST_F(ReportTest, WritesEveryTableAsCsv) {
  const auto tables = analysis::tables(analysis::analyse(testing::simulated_log()));
  ASSERT_EQ(summary_->tables.size(), tables.size());
  for (std::size_t i = 0; i < tables.size(); ++i) {
    std::ifstream in(fs::path(*dir_) / summary_->tables[i].name);
    std::string header;
    ASSERT_TRUE(std::getline(in, header)) << summary_->tables[i].name;
    EXPECT_EQ(summary_->tables[i].name, tables[i].name + ".csv");
    EXPECT_EQ(header.substr(0, tables[i].columns.front().size()), tables[i].columns.front());
  }
}

TEST_F(ReportTest, IndexReferencesEveryFileThatExistsAndOnlyThose) {
  std::ifstream in(summary_->index_html);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string html = ss.str();
  std::set<std::string> referenced;
  const std::regex link("(?:src|href)=\"([^\"#]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it)
    referenced.insert((*it)[1].str());
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(*dir_)) {
    const std::string ext = e.path().extension().string();
    // The SVG of each figure too: the page links it beside the PNG.
    if (ext == ".png" || ext == ".svg" || ext == ".csv") files.insert(e.path().filename().string());
  }
  EXPECT_EQ(referenced, files);
  EXPECT_NE(html.find("<h2 id=\"summary\">"), std::string::npos);
  // The page holds each caption HTML-escaped (a switch's "main -> assistant" has a '>').
  for (const ReportFile& f : summary_->figures)
    EXPECT_NE(html.find(html_escape(f.caption).substr(0, 30)), std::string::npos) << f.name;
}

TEST_F(ReportTest, BudgetOptionReachesTheAnalysis) {
  ReportOptions o;
  o.budget_ms = 0.001;  // every tick is over a budget of one microsecond
  const std::string dir = (testing::test_dir() / "report_tight").string();
  write_report(testing::simulated_log(), dir, o);
  std::ifstream in(fs::path(dir) / "timing_over_budget.csv");
  std::string line;
  int rows = -1;  // the header
  while (std::getline(in, line)) ++rows;
  const auto match = analysis::analyse(testing::simulated_log());
  std::size_t ticks = 0;
  for (const auto& t : match.timing.ticks) ticks += t.total_us.size();
  EXPECT_EQ(static_cast<std::size_t>(rows), ticks);
}

}  // namespace
}  // namespace vsss::reports
