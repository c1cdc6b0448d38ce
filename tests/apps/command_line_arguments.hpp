// Arguments of the command-line tests and fuzzer: one argument per line of a text (no trailing
// newline needed), after the program name "ardl".
#pragma once

#include <string>
#include <vector>

namespace ardl::test {

class Arguments {
 public:
  explicit Arguments(const std::string& text, std::size_t max_arguments = 256) {
    storage_.push_back("ardl");
    std::string item;
    for (const char c : text) {
      if (c == '\n') {
        storage_.push_back(item);
        item.clear();
      } else {
        item += c;
      }
    }
    if (!item.empty()) storage_.push_back(item);
    if (storage_.size() > max_arguments) storage_.resize(max_arguments);
    for (const std::string& s : storage_) pointers_.push_back(s.c_str());
  }
  int argc() const { return static_cast<int>(pointers_.size()); }
  const char* const* argv() const { return pointers_.data(); }

 private:
  std::vector<std::string> storage_;
  std::vector<const char*> pointers_;
};

}  // namespace ardl::test
