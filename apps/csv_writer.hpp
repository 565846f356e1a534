#pragma once
// Result tables: CSV with one header row, written straight to a file.
//
// Numbers are written with std::to_chars' shortest round-trip form: parsing the text gives back
// exactly the double that was computed (full double precision, no digits that carry nothing).
// Non-finite values are written as `nan` / `inf` / `-inf` (a missing flutter point, say), which
// Python's float() and numpy read.
#include <cstdio>
#include <string>
#include <vector>

namespace bladerow::cli {

class CsvWriter {
 public:
  /// Creates `path` and writes the header; throws std::runtime_error if it cannot.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  CsvWriter& add(double v);
  CsvWriter& add(int v);
  CsvWriter& add(long v);
  CsvWriter& add(const std::string& v);  ///< must not contain ',', '"' or a newline
  /// Ends the row; throws std::logic_error when the row has the wrong number of cells.
  void end_row();
  /// Flushes and closes; throws std::runtime_error on a write error (e.g. a full disk).
  void close();

  long rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  void cell(const char* text, std::size_t size);
  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0, in_row_ = 0;
  long rows_ = 0;
  std::string line_;
};

/// Shortest round-trip text of a double (as in the tables).
std::string format_double(double v);

}  // namespace bladerow::cli
