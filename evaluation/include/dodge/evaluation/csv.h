// Strict CSV for numeric tables, and output files that appear only when complete.
// Reading: optional leading '#' comment lines, one header line, then rows of numbers; any
// deviation (wrong header, wrong column count, a non-numeric, NaN or infinite cell) is an
// InputError naming the file, the line and the column. Writing: the shortest text that reads
// back as the same double, so every number round-trips exactly.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace dodge {

struct NumericTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> row_lines;  // 1-based line number of each row in the file
};

// Reads `file`; if `expected_header` is not empty the header must equal it exactly (spaces
// around names are ignored). Cells may be surrounded by spaces.
NumericTable ReadNumericCsv(const std::string& file,
                            const std::vector<std::string>& expected_header = {});

// One line of a text CSV split into cells: commas separate, double quotes quote, "" is a quote.
std::vector<std::string> SplitCsvLine(const std::string& line);

// `s` with every character but letters, digits, '-' and '.' replaced by '_' (file names of
// recordings: "builtin:straight" -> "builtin_straight").
std::string SafeFileName(const std::string& s);

// `s` as a JSON string literal, quotes included: ", \ and control characters escaped.
std::string JsonString(const std::string& s);

// The shortest text that reads back as exactly `x` (std::to_chars).
std::string FormatDouble(double x);

// Writes to a temporary file beside `path` and renames it into place on Commit(); if the
// object is destroyed without Commit() (an exception on the way), the temporary is removed
// and `path` is left untouched.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  std::ofstream& stream() { return out_; }
  void Commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace dodge
