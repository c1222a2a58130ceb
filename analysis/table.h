// A table of results: what every analysis hands to a report as a CSV file or an HTML table.
// Column names carry their SI unit ("time_s", "duration_us", "distance_m"), so a CSV file read
// without this program's documentation still says what its numbers are (docs/analysis.md).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace vsss::analysis {

// An empty cell (std::monostate) is a value that does not exist, such as the p99 of no call.
using Cell = std::variant<std::monostate, std::int64_t, double, std::string>;

struct Table {
  std::string name;         // file stem: "role_switches" -> role_switches.csv
  std::string description;  // one line: what the table shows
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;  // each row has columns.size() cells

  // Index of the column named `column`, or nullopt.
  std::optional<std::size_t> column_index(const std::string& column) const;
  // The cell in `row` under `column`; throws std::out_of_range for an unknown column or row.
  const Cell& at(std::size_t row, const std::string& column) const;
};

// A cell as CSV and HTML show it: integers in decimal, doubles in the shortest form that reads
// back to the same value ("inf", "-inf"; NaN is empty), strings as they are.
std::string cell_text(const Cell& c);
// The cell as a number: integers and doubles, nullopt for strings and empty cells.
std::optional<double> cell_number(const Cell& c);

// RFC 4180: a header row, then one line per row; a field holding a comma, a double quote, a
// line break or leading/trailing spaces is quoted, its double quotes doubled. Lines end in "\n"
// (not RFC 4180's "\r\n"): every CSV reader accepts it and the files diff well.
std::string to_csv(const Table& table);
// Writes to_csv(table) to `path`; throws std::runtime_error naming the path when it cannot.
void write_csv(const Table& table, const std::string& path);

}  // namespace vsss::analysis
