#include "dodge/evaluation/csv.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "dodge/physics/errors.h"

namespace dodge {

namespace {

std::string Trim(const std::string& s) {
  const size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const size_t end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(
        Trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

}  // namespace

NumericTable ReadNumericCsv(const std::string& file,
                            const std::vector<std::string>& expected_header) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open file");
  NumericTable table;
  std::string line;
  int line_number = 0;
  bool have_header = false;
  int blank_line = 0;  // first blank line seen after the header (only allowed at the end)
  while (std::getline(in, line)) {
    ++line_number;
    const std::string trimmed = Trim(line);
    if (!have_header) {
      if (trimmed.empty() || trimmed[0] == '#') continue;
      table.header = SplitCells(trimmed);
      if (!expected_header.empty() && table.header != expected_header) {
        throw InputError(file + ":" + std::to_string(line_number) + ": expected header '" +
                         Join(expected_header) + "', found '" + Join(table.header) + "'");
      }
      have_header = true;
      continue;
    }
    if (trimmed.empty()) {
      if (blank_line == 0) blank_line = line_number;
      continue;
    }
    if (blank_line != 0) {
      throw InputError(file + ":" + std::to_string(blank_line) +
                       ": empty line in the middle of the table");
    }
    const std::vector<std::string> cells = SplitCells(trimmed);
    if (cells.size() != table.header.size()) {
      throw InputError(file + ":" + std::to_string(line_number) + ": expected " +
                       std::to_string(table.header.size()) + " columns, found " +
                       std::to_string(cells.size()));
    }
    std::vector<double> row(cells.size());
    for (size_t c = 0; c < cells.size(); ++c) {
      const std::string& cell = cells[c];
      const char* first = cell.data();
      const char* last = cell.data() + cell.size();
      if (!cell.empty() && *first == '+') ++first;  // from_chars rejects a leading '+'
      const auto [end, ec] = std::from_chars(first, last, row[c]);
      const std::string where = file + ":" + std::to_string(line_number) + ": column '" +
                                table.header[c] + "' (" + std::to_string(c + 1) + "): ";
      if (cell.empty() || ec != std::errc() || end != last) {
        throw InputError(where + "expected a number, found '" + cell + "'");
      }
      if (!std::isfinite(row[c])) {
        throw InputError(where + "expected a finite number, found '" + cell + "'");
      }
    }
    table.rows.push_back(std::move(row));
    table.row_lines.push_back(line_number);
  }
  if (!have_header) throw InputError(file + ": empty file (no header line)");
  return table;
}

std::string FormatDouble(double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), x);
  if (ec != std::errc()) return "nan";
  return std::string(buffer, end);
}

AtomicFileWriter::AtomicFileWriter(std::string path)
    : path_(std::move(path)), temp_path_(path_ + ".partial") {
  out_.open(temp_path_, std::ios::out | std::ios::trunc);
  if (!out_) throw InputError(path_ + ": cannot write (" + temp_path_ + " could not be created)");
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
  }
}

void AtomicFileWriter::Commit() {
  out_.flush();
  if (!out_) throw InputError(path_ + ": write failed");
  out_.close();
  std::error_code ec;
  std::filesystem::rename(temp_path_, path_, ec);
  if (ec) throw InputError(path_ + ": cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

std::string SafeFileName(const std::string& s) {
  std::string out;
  for (char c : s)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
  return out;
}

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace dodge
