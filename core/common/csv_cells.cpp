#include "eyeplant/common/csv_cells.hpp"

#include <charconv>
#include <cmath>

namespace eyeplant {

namespace {
// Trimmed, and without the double quotes R's write.csv and spreadsheets put around a cell.
std::string_view trim(std::string_view cell) {
  const auto b = cell.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  cell = cell.substr(b, cell.find_last_not_of(" \t\r") - b + 1);
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
  return cell;
}
}  // namespace

std::vector<std::string_view> split_csv_line(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t from = 0;;) {
    const std::size_t comma = line.find(',', from);
    cells.push_back(trim(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from)));
    if (comma == std::string_view::npos) break;
    from = comma + 1;
  }
  return cells;
}

std::vector<std::string> csv_header(std::string_view line) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";  // the UTF-8 byte-order mark Excel writes
  if (line.substr(0, kBom.size()) == kBom) line.remove_prefix(kBom.size());
  std::vector<std::string> names;
  for (const std::string_view h : split_csv_line(line)) names.emplace_back(h);
  return names;
}

std::optional<double> csv_number(std::string_view cell) {
  cell = trim(cell);
  if (cell.size() > 1 && cell[0] == '+' && cell[1] != '-')
    cell.remove_prefix(1);  // strtod took "+1"; from_chars does not
  double v = 0.0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace eyeplant
