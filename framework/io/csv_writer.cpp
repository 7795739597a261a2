#include "framework/io/csv_writer.hpp"

#include <array>
#include <charconv>
#include <ostream>
#include <utility>

#include "framework/core/error.hpp"
#include "framework/io/atomic_file.hpp"

namespace xefg {
namespace {

void append_line(std::string& out, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) out += ',';
    out += csv_escape(cells[i]);
  }
  out += '\n';
}

}  // namespace

std::string format_number(double value) {
  // 32 characters hold the longest shortest-round-trip double ("-2.2250738585072014e-308").
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc()) throw Error("format_number: cannot format a double");
  return std::string(buffer.data(), end);
}

std::string csv_escape(std::string_view cell) {
  const bool needs_quotes =
      cell.find_first_of(",\"\r\n") != std::string_view::npos ||
      (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t' || cell.back() == ' ' || cell.back() == '\t'));
  if (!needs_quotes) return std::string(cell);
  std::string out;
  out.reserve(cell.size() + 2);
  out += '"';
  for (const char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw Error("CsvTable: a table needs at least one column");
}

void CsvTable::add_row(std::vector<std::string> cells) {
  if (cells.size() != columns_.size()) {
    throw Error("CsvTable::add_row: row " + std::to_string(rows_.size() + 1) + " has " + std::to_string(cells.size()) +
                " cells but the table has " + std::to_string(columns_.size()) + " columns (first column '" +
                columns_.front() + "')");
  }
  rows_.push_back(std::move(cells));
}

void CsvTable::add_row_values(const std::vector<double>& values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (const double v : values) cells.push_back(format_number(v));
  add_row(std::move(cells));
}

std::string CsvTable::to_string() const {
  std::string out;
  append_line(out, columns_);
  for (const auto& row : rows_) append_line(out, row);
  return out;
}

void CsvTable::write(const std::filesystem::path& path) const {
  const std::string text = to_string();
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace xefg
