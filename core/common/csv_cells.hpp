// The cells of a comma-separated line, as every CSV reader of eyeplant takes them: spreadsheets' and R's habits
// (a byte-order mark, quoted names and numbers, CRLF line ends) accepted.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eyeplant {

// The cells of one line, trimmed and unquoted; they view `line`.
std::vector<std::string_view> split_csv_line(std::string_view line);
// The column names of a header line: a UTF-8 byte-order mark (Excel) dropped, names trimmed and unquoted (R's
// write.csv quotes every name).
std::vector<std::string> csv_header(std::string_view line);
// One cell as a finite number (trimmed, unquoted, a leading '+' allowed); nullopt otherwise.
std::optional<double> csv_number(std::string_view cell);

}  // namespace eyeplant
