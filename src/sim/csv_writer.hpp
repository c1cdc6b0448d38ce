// A buffered CSV file that formats numbers without allocating (internal).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace ardl::sim::detail {

/// x as the shortest text that reads back as the same double (exact round trip; "nan", "inf", "-inf" when not finite) into
/// buf (at least 32 chars); returns the length.
int format_number(char* buf, double x);

class CsvWriter {
 public:
  /// An unopened writer: every call is a no-op.
  CsvWriter() = default;
  /// Opens (truncates) the file. @throws Error if it cannot be opened.
  void open(const std::string& path);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  bool is_open() const { return file_ != nullptr; }
  /// A field (comma-separated from the previous one in the row).
  void field(const char* text);
  void field(double x);
  void end_row();
  /// Hands the buffer to the file and flushes it to the OS.
  void flush();

 private:
  void separator();
  void reserve(std::size_t n);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  bool row_started_ = false;
};

}  // namespace ardl::sim::detail
