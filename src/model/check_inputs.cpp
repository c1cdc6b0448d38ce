#include "check_inputs.hpp"

#include <sstream>

namespace ardl::detail {

void throw_size(const char* function, const char* argument, Eigen::Index actual,
                Eigen::Index expected, const char* expected_name, const Model& model) {
  std::ostringstream s;
  s << function << "(): " << argument << " has size " << actual << ", expected " << expected_name
    << " = " << expected << " (model \"" << model.name() << "\")";
  throw DimensionError(s.str());
}

void throw_non_finite(const char* function, const char* argument, Eigen::Index index,
                      double value, const Model& model) {
  std::ostringstream s;
  s << function << "(): " << argument << "[" << index << "] is " << value << " (model \""
    << model.name() << "\")";
  throw NonFiniteError(s.str());
}

void throw_non_finite(const char* function, const char* argument, Eigen::Index index,
                      double value) {
  std::ostringstream s;
  s << function << "(): " << argument << "[" << index << "] is " << value;
  throw NonFiniteError(s.str());
}

void throw_non_finite(const char* function, const char* argument, Eigen::Index row,
                      Eigen::Index col, double value) {
  std::ostringstream s;
  s << function << "(): " << argument << "(" << row << ", " << col << ") is " << value;
  throw NonFiniteError(s.str());
}

void throw_invalid_value(const char* function, const char* argument, double value,
                         const char* expected) {
  std::ostringstream s;
  s << function << "(): " << argument << " is " << value << ", expected " << expected;
  throw InvalidArgumentError(s.str());
}

}  // namespace ardl::detail
