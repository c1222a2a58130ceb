// CSV quoting and cell formatting of analysis tables.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "analysis/analysis.h"

namespace vsss::analysis {
namespace {

TEST(AnalysisCsv, QuotesOnlyTheFieldsThatNeedIt) {
  Table t{"t", "quoting", {"plain", "with, comma"}, {}};
  t.rows.push_back({Cell{std::string("a")}, Cell{std::string("b,c")}});
  t.rows.push_back({Cell{std::string("say \"hi\"")}, Cell{std::string("two\nlines")}});
  t.rows.push_back({Cell{std::string(" padded")}, Cell{std::string("cr\rhere")}});
  EXPECT_EQ(to_csv(t),
            "plain,\"with, comma\"\n"
            "a,\"b,c\"\n"
            "\"say \"\"hi\"\"\",\"two\nlines\"\n"
            "\" padded\",\"cr\rhere\"\n");
}

TEST(AnalysisCsv, FormatsNumbersAndEmptyCells) {
  Table t{"t", "numbers", {"i", "d", "e", "inf", "nan"}, {}};
  // Cell by cell: GCC 12 warns falsely (-Wfree-nonheap-object) on an initializer list of
  // variants holding doubles.
  std::vector<Cell> row;
  row.emplace_back(std::int64_t{-42});
  row.emplace_back(0.1);
  row.emplace_back();
  row.emplace_back(-std::numeric_limits<double>::infinity());
  row.emplace_back(std::numeric_limits<double>::quiet_NaN());
  t.rows.push_back(std::move(row));
  EXPECT_EQ(to_csv(t), "i,d,e,inf,nan\n-42,0.1,,-inf,\n");
  EXPECT_EQ(cell_text(Cell{2.5e-7}), "2.5e-07");
  EXPECT_EQ(cell_number(Cell{std::int64_t{3}}), 3.0);
  EXPECT_FALSE(cell_number(Cell{std::string("3")}).has_value());
}

TEST(AnalysisCsv, LooksCellsUpByColumnName) {
  Table t{"t", "lookup", {"a", "b"}, {{Cell{std::int64_t{1}}, Cell{std::int64_t{2}}}}};
  EXPECT_EQ(std::get<std::int64_t>(t.at(0, "b")), 2);
  EXPECT_THROW(t.at(0, "c"), std::out_of_range);
  EXPECT_THROW(t.at(1, "a"), std::out_of_range);
}

TEST(AnalysisCsv, WritesTheFileAndRefusesABadPath) {
  const auto dir = std::filesystem::temp_directory_path() / "vsss_analysis_csv_test";
  std::filesystem::remove_all(dir);
  Table t{"one", "", {"x"}, {{Cell{std::string("y,z")}}}};
  const auto paths = write_csv_files({t}, dir.string());
  ASSERT_EQ(paths.size(), 1u);
  std::ifstream f(paths[0]);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(ss.str(), "x\n\"y,z\"\n");
  EXPECT_THROW(write_csv(t, (dir / "missing" / "dir" / "f.csv").string()), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vsss::analysis
