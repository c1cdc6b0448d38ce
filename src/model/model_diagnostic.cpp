#include "ardl/model/model.hpp"

namespace ardl {

const char* to_string(ModelDiagnostic::Kind kind) {
  switch (kind) {
    case ModelDiagnostic::Kind::ImpossibleInertia: return "impossible inertia";
    case ModelDiagnostic::Kind::MasslessSubtree: return "massless subtree";
    case ModelDiagnostic::Kind::NormalizedAxis: return "normalized axis";
    case ModelDiagnostic::Kind::ZeroWidthLimits: return "zero-width limits";
    case ModelDiagnostic::Kind::MimicJoint: return "mimic joint";
  }
  return "unknown";
}

std::string ModelDiagnostic::to_string() const {
  std::string where;
  if (!file.empty()) where += file + (line >= 0 ? ":" + std::to_string(line) : "") + ": ";
  if (!element.empty()) where += element + ": ";
  return where + message;
}

}  // namespace ardl
