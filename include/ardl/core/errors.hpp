// Exception hierarchy of ARDL. Every public entry point reports bad input with one of these.
#pragma once

#include <stdexcept>
#include <string>

namespace ardl {

/// Base of every exception ARDL throws. Catch `ardl::Error` for all of them; what() names the
/// function, the argument, what was expected and what came.
class Error : public std::runtime_error {
 public:
  /// what() is `what` unchanged (the subclasses prefix their own class name).
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A vector or matrix argument has the wrong size, or an object (workspace, parameter layout,
/// base parameters) was made for a model or layout of another shape.
class DimensionError : public Error {
 public:
  /// what() is "ardl::DimensionError: " followed by `what`.
  explicit DimensionError(const std::string& what) : Error("ardl::DimensionError: " + what) {}
};

/// An input contains NaN or infinity. The algorithms taking a Workspace check finiteness unless
/// Workspace::set_check_finite(false); the other entry points (controllers, filters,
/// identification, base parameters) always check it.
class NonFiniteError : public Error {
 public:
  /// what() is "ardl::NonFiniteError: " followed by `what`.
  explicit NonFiniteError(const std::string& what) : Error("ardl::NonFiniteError: " + what) {}
};

/// A name that the model does not contain, or an argument outside its documented range.
class InvalidArgumentError : public Error {
 public:
  /// what() is "ardl::InvalidArgumentError: " followed by `what`.
  explicit InvalidArgumentError(const std::string& what)
      : Error("ardl::InvalidArgumentError: " + what) {}
};

/// A malformed or inconsistent model: bad file, bad XML, missing link, unknown joint type, ...
/// `file()` is empty for models built in code, `line()` is -1 when unknown.
class ModelError : public Error {
 public:
  /// what() is "ardl::ModelError: file:line: element: message", leaving out the parts that are
  /// empty (`file`, `element`) or unknown (`line` < 0; the line is printed only with a file).
  ModelError(const std::string& message, std::string file = {}, std::string element = {},
             int line = -1)
      : ModelError("ardl::ModelError: ", message, std::move(file), std::move(element), line) {}

  /// The model file (or the source name given to the loader); empty for models built in code.
  const std::string& file() const { return file_; }
  /// The offending element, e.g. "joint 'lwr_joint_2'"; may be empty.
  const std::string& element() const { return element_; }
  /// Line of the element in file(), -1 when unknown.
  int line() const { return line_; }
  /// The message without the class prefix and location.
  const std::string& message() const { return message_; }

 protected:
  /// For subclasses: what() is `prefix` followed by the location and the message, composed as
  /// for the public constructor.
  ModelError(const char* prefix, const std::string& message, std::string file, std::string element,
             int line)
      : Error(prefix + compose(message, file, element, line)),
        file_(std::move(file)),
        element_(std::move(element)),
        line_(line),
        message_(message) {}

 private:
  static std::string compose(const std::string& message, const std::string& file,
                             const std::string& element, int line) {
    std::string where;
    if (!file.empty()) where += file + (line >= 0 ? ":" + std::to_string(line) : "") + ": ";
    if (!element.empty()) where += element + ": ";
    return where + message;
  }

  std::string file_;
  std::string element_;
  int line_;
  std::string message_;
};

/// Inertial data that no physical body can have (negative mass, inertia not positive definite,
/// triangle inequality violated), or a computation that needs physical parameters and got others.
class PhysicalConsistencyError : public ModelError {
 public:
  /// As ModelError, with the prefix "ardl::PhysicalConsistencyError: ".
  PhysicalConsistencyError(const std::string& message, std::string file = {},
                           std::string element = {}, int line = -1)
      : ModelError("ardl::PhysicalConsistencyError: ", message, std::move(file),
                   std::move(element), line) {}
};

}  // namespace ardl
