// The fuzzing corpus through the loader in the normal build: the inputs that once failed
// (tests/fuzz/regressions) and the seeds (the loader's test files). Each must load or raise an
// ardl::Error; a model that loads must run through the algorithms the fuzz target calls.
#include <gtest/gtest.h>

#include <filesystem>

#include "ardl/ardl.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

std::vector<std::filesystem::path> corpus() {
  namespace fs = std::filesystem;
  const fs::path data = ARDL_TEST_DATA_DIR;
  std::vector<fs::path> files;
  for (const fs::path dir : {data, data / "corpus", data / "bad", data.parent_path() / "fuzz" / "regressions"})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzRegressions, EveryInputLoadsOrRaisesATypedError) {
  const auto files = corpus();
  ASSERT_GE(files.size(), 20u) << "seeds missing";
  int loaded = 0, refused = 0;
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    try {
      const Model model = io::load_urdf(f.string());
      Workspace ws(model);
      const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq()), v = Eigen::VectorXd::Zero(model.nv());
      const Eigen::VectorXd tau = inverse_dynamics(model, ws, q, v, v);
      EXPECT_TRUE(tau.allFinite());
      EXPECT_TRUE(mass_matrix(model, ws, q).allFinite());
      ++loaded;
    } catch (const Error&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "an exception that is not an ardl::Error: " << e.what();
    }
  }
  EXPECT_GT(loaded, 0);
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace ardl::test
