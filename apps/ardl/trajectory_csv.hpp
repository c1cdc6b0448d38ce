// Joint trajectories from a CSV file with a header row (the input of `ardl identify`), parsed
// with Debian's libcsv (RFC 4180: quoted fields, CRLF).
#pragma once

#include <string>

#include <Eigen/Core>

#include "ardl/identification/least_squares.hpp"
#include "ardl/model/model.hpp"

namespace ardl::app {

/// Samples of a CSV file: data.q, data.qd, data.tau (and data.qdd when the file has it) are
/// nv x N, one column per row of the file.
struct TrajectoryCsv {
  JointTrajectoryData data;
  bool has_qdd = false;
  /// The column "t" [s], N entries; empty when the file has none.
  Eigen::VectorXd t;
};

/// Reads the columns `q_J`, `qd_J`, `tau_J` and, if present for every joint, `qdd_J`, where J is
/// a joint's name in `model` or its index 0..nv-1 (the columns `ardl demo` writes), and the
/// optional column `t`. Other columns are ignored (they may hold text). `source` names the text
/// in messages.
/// @throws InvalidArgumentError naming the source, the row (the header is row 1) and the column
///         for: malformed CSV, no header, a missing, duplicated or ambiguous column, qdd columns
///         for some joints only, a row with another number of fields than the header, a used field that is
///         not a finite number, no data rows.
TrajectoryCsv parse_trajectory_csv(const std::string& text, const std::string& source, const Model& model);

/// parse_trajectory_csv of a file's contents. @throws InvalidArgumentError if it cannot be read.
TrajectoryCsv read_trajectory_csv(const std::string& path, const Model& model);

}  // namespace ardl::app
