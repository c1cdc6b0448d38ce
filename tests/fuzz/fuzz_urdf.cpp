// libFuzzer target: URDF text through the loader (load_urdf_string, or load_urdf on a file when
// the first byte is odd), and a model that loads through the algorithms at one state. Every
// outcome but a loaded model or an ardl::Error is a finding: a crash, a sanitizer report, or
// any other exception escaping (libFuzzer reports it as a crash).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

#include "ardl/ardl.hpp"

namespace {

/// One file per process, rewritten for each input.
const std::string& scratch_file() {
  static const std::string path = "/tmp/ardl_fuzz_urdf_" + std::to_string(getpid()) + ".urdf";
  return path;
}

void exercise(const ardl::Model& model) {
  ardl::Workspace ws(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq()), v = Eigen::VectorXd::Zero(model.nv());
  ardl::inverse_dynamics(model, ws, q, v, v);
  ardl::mass_matrix(model, ws, q);
  const ardl::ParameterLayout layout = ardl::ParameterLayout::inertial(model);
  ardl::Workspace wsl(model, layout);
  ardl::inverse_dynamics_regressor(model, wsl, layout, q, v, v);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ardl::Model model = [&] {
      if (size > 0 && (data[0] & 1)) {
        std::ofstream(scratch_file(), std::ios::binary | std::ios::trunc) << text;
        return ardl::io::load_urdf(scratch_file());
      }
      return ardl::io::load_urdf_string(text, "fuzz");
    }();
    exercise(model);
  } catch (const ardl::Error&) {
    // A typed, documented error: the expected answer to a bad file.
  }
  return 0;
}
