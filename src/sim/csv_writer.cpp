#include "csv_writer.hpp"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "ardl/core/errors.hpp"

namespace ardl::sim::detail {
namespace {

constexpr std::size_t kBufferSize = 1 << 20;  // written out when full or on flush()

}  // namespace

int format_number(char* buf, double x) {
  if (std::isnan(x)) return static_cast<int>(std::strlen(std::strcpy(buf, "nan")));
  if (std::isinf(x)) return static_cast<int>(std::strlen(std::strcpy(buf, x > 0 ? "inf" : "-inf")));
  // The shortest text that reads back as the same double (Ryu): exact like 17 digits, shorter
  // and faster to write.
  const auto r = std::to_chars(buf, buf + 32, x);
  return static_cast<int>(r.ptr - buf);
}

void CsvWriter::open(const std::string& path) {
  if (file_) std::fclose(file_);
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error("cannot write " + path + ": " + std::strerror(errno));
  path_ = path;
  buffer_.resize(kBufferSize);
  used_ = 0;
  row_started_ = false;
}

CsvWriter::~CsvWriter() {
  if (!file_) return;
  try {
    flush();
  } catch (const Error&) {  // a destructor must not throw; explicit flush() calls report it
  }
  std::fclose(file_);
}

void CsvWriter::reserve(std::size_t n) {
  if (used_ + n <= buffer_.size()) return;
  if (std::fwrite(buffer_.data(), 1, used_, file_) != used_) throw Error("cannot write " + path_);
  used_ = 0;
  if (n > buffer_.size()) buffer_.resize(n);  // a header longer than the buffer
}

void CsvWriter::separator() {
  if (row_started_) buffer_[used_++] = ',';
  row_started_ = true;
}

void CsvWriter::field(const char* text) {
  if (!file_) return;
  const std::size_t n = std::strlen(text);
  reserve(n + 1);
  separator();
  std::memcpy(buffer_.data() + used_, text, n);
  used_ += n;
}

void CsvWriter::field(double x) {
  if (!file_) return;
  reserve(40);
  separator();
  used_ += static_cast<std::size_t>(format_number(buffer_.data() + used_, x));
}

void CsvWriter::end_row() {
  if (!file_) return;
  reserve(1);
  buffer_[used_++] = '\n';
  row_started_ = false;
}

void CsvWriter::flush() {
  if (!file_) return;
  if (used_ && std::fwrite(buffer_.data(), 1, used_, file_) != used_) throw Error("cannot write " + path_);
  used_ = 0;
  std::fflush(file_);
}

}  // namespace ardl::sim::detail
