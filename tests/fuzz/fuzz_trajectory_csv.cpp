// libFuzzer target: the CSV reader of `ardl identify` (apps/ardl/trajectory_csv.cpp) on the
// bundled LWR IV. Every input must be read (with matrices of the header's joints and one column
// per row) or refused with InvalidArgumentError; anything else (a crash, a sanitizer report,
// another exception, matrices of the wrong size, a non-finite number read) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "ardl/ardl.hpp"
#include "trajectory_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ardl::Model model = ardl::io::load_urdf(ARDL_FUZZ_URDF);
  try {
    const ardl::app::TrajectoryCsv c =
        ardl::app::parse_trajectory_csv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv", model);
    const Eigen::Index n = c.data.q.cols();
    if (n <= 0 || c.data.q.rows() != model.nv() || c.data.qd.cols() != n || c.data.tau.cols() != n ||
        (c.has_qdd && c.data.qdd.cols() != n) || (c.t.size() != 0 && c.t.size() != n))
      std::abort();
    if (!c.data.q.allFinite() || !c.data.qd.allFinite() || !c.data.tau.allFinite() ||
        (c.has_qdd && !c.data.qdd.allFinite()) || !c.t.allFinite())
      std::abort();
  } catch (const ardl::InvalidArgumentError&) {
  }
  return 0;
}
