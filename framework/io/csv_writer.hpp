// A small CSV table (RFC 4180 quoting, '\n' line ends) written atomically. Every row has exactly
// as many cells as there are columns; cells are stored as text, numbers go through
// format_number, which round-trips: parsing its output gives back the same double.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace xefg {

/// Shortest text that parses back to exactly value (std::to_chars), e.g. "0.1", "1e-12", "3".
/// Non-finite values give "nan", "inf" and "-inf", which pandas and numpy read as such.
std::string format_number(double value);

/// The cell as it must appear in a CSV file: unchanged, or in double quotes (inner quotes
/// doubled) when it contains a comma, a quote, a line break or leading/trailing blanks.
std::string csv_escape(std::string_view cell);

class CsvTable {
 public:
  /// Throws Error if there are no columns.
  explicit CsvTable(std::vector<std::string> columns);

  /// Appends a row; throws Error if cells.size() differs from the number of columns.
  void add_row(std::vector<std::string> cells);
  /// Appends a row of numbers, each formatted with format_number.
  void add_row_values(const std::vector<double>& values);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t n_rows() const { return rows_.size(); }

  /// Header line then one line per row, each ended by '\n'.
  std::string to_string() const;
  /// Writes to_string() to path atomically (see write_file_atomically).
  void write(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace xefg
