#include "pds_replay/drop_record_csv.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pds_common/input_error.hpp"
#include "pds_common/number_range.hpp"
#include "pds_common/quoted_text.hpp"
#include "pds_common/whole_line.hpp"
#include "pds_replay/drop_record_columns.hpp"
#include "pds_replay/number_text.hpp"

namespace pds::replay::detail {
namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr int kNotAKnownColumn = -1;
constexpr std::size_t kProgressRows = 250000;  // a progress line on stderr per this many rows

std::string lineWhere(std::size_t line_number) { return "line " + std::to_string(line_number); }

std::string readWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the file for reading");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path.string(), "", "read error");
  return text;
}

// Splits on '\n' and drops one trailing '\r' per line, so LF and CRLF files read alike.
std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = text.find('\n', start);
    std::string_view line = text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return lines;
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return fields;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

bool isComment(std::string_view line) {
  const auto trimmed = trimBlanks(line);
  return !trimmed.empty() && trimmed.front() == '#';
}

bool isBlank(std::string_view line) { return trimBlanks(line).empty(); }

struct Header {
  std::size_t line_number = 0;
  std::size_t field_count = 0;
  std::vector<int> column_of_field;  // index into kColumns, or kNotAKnownColumn
};

Header parseHeader(const std::string& file, std::size_t line_number, std::string_view line) {
  Header header;
  header.line_number = line_number;
  const auto names = splitFields(line);
  header.field_count = names.size();
  std::vector<std::optional<std::size_t>> field_of_column(kColumns.size());
  for (std::size_t field = 0; field < names.size(); ++field) {
    const auto name = trimBlanks(names[field]);
    int known = kNotAKnownColumn;
    for (std::size_t c = 0; c < kColumns.size(); ++c)
      if (kColumns[c].name == name) known = static_cast<int>(c);
    if (known != kNotAKnownColumn) {
      auto& seen = field_of_column[static_cast<std::size_t>(known)];
      if (seen)
        throw InputError(file, lineWhere(line_number),
                         "duplicate column '" + std::string(name) + "' (fields " + std::to_string(*seen + 1) + " and " +
                             std::to_string(field + 1) + "); each column may appear once");
      seen = field;
    }
    header.column_of_field.push_back(known);
  }
  std::string missing;
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    if (kColumns[c].required && !field_of_column[c]) {
      if (!missing.empty()) missing += ", ";
      missing += std::string(kColumns[c].name);
    }
  }
  if (!missing.empty())
    throw InputError(file, lineWhere(line_number),
                     "missing required column(s) " + missing + " in the header " + quoteInput(line));
  return header;
}

class RowReader {
 public:
  RowReader(const std::string& file, const Header& header, DropRecord& record)
      : file_(file), header_(header), record_(record) {
    for (std::size_t field = 0; field < header.field_count; ++field) {
      const int c = header.column_of_field[field];
      if (c == kNotAKnownColumn) continue;
      targets_.push_back({field, &kColumns[static_cast<std::size_t>(c)]});
      if (kColumns[static_cast<std::size_t>(c)].name == kTimeColumn) time_field_ = field;
    }
  }

  void read(std::size_t line_number, std::string_view line) {
    const auto fields = splitFields(line);
    if (fields.size() != header_.field_count)
      throw InputError(file_, lineWhere(line_number),
                       "expected " + std::to_string(header_.field_count) +
                           " comma-separated fields as in the header (" + lineWhere(header_.line_number) + "), found " +
                           std::to_string(fields.size()));
    for (const Target& target : targets_) {
      const auto text = trimBlanks(fields[target.field]);
      (record_.*(target.spec->member)).push_back(parseField(line_number, *target.spec, target.field, text));
    }
    checkTime(line_number, trimBlanks(fields[time_field_]));
  }

 private:
  struct Target {
    std::size_t field;
    const ColumnSpec* spec;
  };

  double parseField(std::size_t line_number, const ColumnSpec& spec, std::size_t field, std::string_view text) const {
    if (text.empty()) {
      if (spec.name == kTimeColumn)
        fail(line_number, spec, field, "expected a time, found an empty field; every row needs time_s");
      return std::numeric_limits<double>::quiet_NaN();  // "not measured at this sample"
    }
    const auto value = parseFiniteNumber(text);
    if (!value && isOutOfDoubleRange(text)) fail(line_number, spec, field, outOfDoubleRangeMessage(text));
    if (!value) fail(line_number, spec, field, "expected a finite number, found " + quoteInput(text));
    if (const std::string why = rangeProblem(*spec.range, *value); !why.empty()) fail(line_number, spec, field, why);
    return *value;
  }

  [[noreturn]] void fail(std::size_t line_number, const ColumnSpec& spec, std::size_t field,
                         const std::string& what) const {
    throw InputError(file_, lineWhere(line_number),
                     "column '" + std::string(spec.name) + "' (field " + std::to_string(field + 1) + "): " + what);
  }

  void checkTime(std::size_t line_number, std::string_view text) {
    const double t_s = record_.time_s.back();
    // A valid number, shown as written unless it is too long to echo.
    std::string shown = text.size() <= kQuotedPrefix ? std::string(text) : quoteInput(text);
    if (record_.time_s.size() > 1 && !(t_s > record_.time_s[record_.time_s.size() - 2]))
      throw InputError(file_, lineWhere(line_number),
                       "time_s must strictly increase, got " + shown + " after " + previous_time_text_ + " (line " +
                           std::to_string(previous_time_line_) + ")");
    previous_time_text_ = std::move(shown);
    previous_time_line_ = line_number;
  }

  const std::string& file_;
  const Header& header_;
  DropRecord& record_;
  std::vector<Target> targets_;
  std::size_t time_field_ = 0;  // parseHeader guarantees a time_s column
  std::string previous_time_text_;
  std::size_t previous_time_line_ = 0;
};

}  // namespace

void readDropRecordCsv(const std::filesystem::path& csv_path, DropRecord& record) {
  const std::string file = csv_path.string();
  std::string text = readWholeFile(csv_path);
  if (std::string_view(text).substr(0, kUtf8Bom.size()) == kUtf8Bom) text.erase(0, kUtf8Bom.size());
  const auto lines = splitLines(text);

  std::optional<Header> header;
  std::optional<RowReader> rows;
  // A long record takes a while to read (and far longer to compare): say how far the reading is.
  const bool show_progress = lines.size() > kProgressRows;
  std::size_t rows_read = 0;
  std::size_t pending_blank_line = 0;  // a blank line after the header, an error unless only blanks follow
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::size_t line_number = i + 1;
    const std::string_view line = lines[i];
    if (isComment(line)) continue;
    if (isBlank(line)) {
      if (header && pending_blank_line == 0) pending_blank_line = line_number;
      continue;
    }
    if (!header) {
      header = parseHeader(file, line_number, line);
      rows.emplace(file, *header, record);
      continue;
    }
    if (pending_blank_line != 0)
      throw InputError(file, lineWhere(pending_blank_line),
                       "empty line inside the data (expected " + std::to_string(header->field_count) +
                           " comma-separated fields); only the end of the file may be blank");
    rows->read(line_number, line);
    if (show_progress && ++rows_read % kProgressRows == 0)
      errorLine(file + ": " + std::to_string(rows_read) + " of about " + std::to_string(lines.size()) + " rows read");
  }
  if (!header) throw InputError(file, "", "no header line: the file holds only comments or blank lines");
  if (record.time_s.empty())
    throw InputError(file, "", "no data rows after the header (" + lineWhere(header->line_number) + ")");
}

}  // namespace pds::replay::detail
