#include "trajectory_csv.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <csv.h>

#include "ardl/core/errors.hpp"

namespace ardl::app {

namespace {

constexpr const char* kGroups[] = {"q", "qd", "qdd", "tau"};
constexpr int kGroupCount = 4;
constexpr int kQdd = 2;

/// What libcsv hands over, field by field and row by row. The first error is kept and the
/// later callbacks return at once (libcsv has no way to stop from a callback).
struct Reader {
  const Model* model = nullptr;
  std::string source;
  std::vector<std::string> header;
  std::vector<int> target;  ///< per header column: group * nv + joint, -1 for t, -2 unused
  std::vector<double> values[kGroupCount];  ///< row-major N x nv per group
  std::vector<double> t;
  int row = 0;     ///< the row being read, 1 = the header
  int field = 0;   ///< fields read in this row
  bool has_t = false, has_qdd = false;
  std::string error;

  [[noreturn]] void fail_now(const std::string& what) const {
    throw InvalidArgumentError(source + ": " + what);
  }
  void fail(const std::string& what) {
    if (error.empty()) error = "row " + std::to_string(row) + ": " + what;
  }
  std::string column_name(int c) const {
    return "column '" + header[static_cast<std::size_t>(c)] + "' (" + std::to_string(c + 1) + ")";
  }

  void on_field(const char* text, std::size_t length) {
    if (!error.empty()) return;
    const std::string value(text ? text : "", text ? length : 0);
    if (row == 1) {
      header.push_back(value);
    } else if (field < static_cast<int>(target.size()) && target[static_cast<std::size_t>(field)] != -2) {
      const char* begin = value.c_str();
      char* end = nullptr;
      const double x = std::strtod(begin, &end);
      while (end && (*end == ' ' || *end == '\t')) ++end;
      if (value.empty() || end == begin || *end != '\0') {
        fail(column_name(field) + ": not a number: '" + value.substr(0, 40) + "'");
        return;
      }
      if (!std::isfinite(x)) {
        fail(column_name(field) + ": not finite: '" + value.substr(0, 40) + "'");
        return;
      }
      const int k = target[static_cast<std::size_t>(field)];
      if (k == -1)
        t.push_back(x);
      else
        store(k, x);
    }
    ++field;
  }

  /// Entry (row, joint) of group k / nv, row-major.
  void store(int k, double x) {
    const int nv = model->nv(), group = k / nv, joint = k % nv;
    std::vector<double>& v = values[group];
    const std::size_t base = static_cast<std::size_t>(row - 2) * static_cast<std::size_t>(nv);
    if (v.size() < base + static_cast<std::size_t>(nv)) v.resize(base + static_cast<std::size_t>(nv), 0.0);
    v[base + static_cast<std::size_t>(joint)] = x;
  }

  void on_row_end() {
    if (!error.empty()) return;
    if (row == 1) {
      map_header();
    } else if (field != static_cast<int>(header.size())) {
      fail("has " + std::to_string(field) + " fields, the header " + std::to_string(header.size()));
      return;
    }
    ++row;
    field = 0;
  }

  /// Matches every (group, joint) with a column named group_<joint name> or group_<index>.
  void map_header() {
    const int nv = model->nv();
    std::map<std::string, int> where;
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c].empty()) continue;
      if (!where.emplace(header[c], static_cast<int>(c)).second) {
        fail("column '" + header[c] + "' appears twice (columns " + std::to_string(where[header[c]] + 1) +
             " and " + std::to_string(c + 1) + ")");
        return;
      }
    }
    target.assign(header.size(), -2);
    if (auto it = where.find("t"); it != where.end()) {
      target[static_cast<std::size_t>(it->second)] = -1;
      has_t = true;
    }
    int qdd_found = 0;
    std::string qdd_missing;
    for (int g = 0; g < kGroupCount; ++g) {
      for (int j = 0; j < nv; ++j) {
        const std::string& joint = model->body(j).joint_name;
        const std::string by_name = std::string(kGroups[g]) + "_" + joint;
        const std::string by_index = std::string(kGroups[g]) + "_" + std::to_string(j);
        const auto named = where.find(by_name), indexed = where.find(by_index);
        const bool has_named = named != where.end(), has_indexed = indexed != where.end();
        if (has_named && has_indexed && named->second != indexed->second) {
          fail("columns '" + by_name + "' and '" + by_index + "' both name joint " +
               std::to_string(j) + " ('" + joint + "')");
          return;
        }
        if (!has_named && !has_indexed) {
          if (g == kQdd) {
            if (qdd_missing.empty()) qdd_missing = by_name;
            continue;
          }
          fail("no column '" + by_name + "' (or '" + by_index + "') for joint '" + joint + "'");
          return;
        }
        if (g == kQdd) ++qdd_found;
        target[static_cast<std::size_t>(has_named ? named->second : indexed->second)] = g * nv + j;
      }
    }
    if (qdd_found > 0 && qdd_found < nv) {
      fail("qdd columns for " + std::to_string(qdd_found) + " of " + std::to_string(nv) +
           " joints only (no '" + qdd_missing + "'): give every joint's or none");
      return;
    }
    has_qdd = qdd_found == nv;
  }
};

void field_callback(void* text, std::size_t length, void* data) {
  static_cast<Reader*>(data)->on_field(static_cast<const char*>(text), length);
}

void row_callback(int, void* data) { static_cast<Reader*>(data)->on_row_end(); }

}  // namespace

TrajectoryCsv parse_trajectory_csv(const std::string& text, const std::string& source, const Model& model) {
  Reader reader;
  reader.model = &model;
  reader.source = source;
  reader.row = 1;
  csv_parser parser;
  if (csv_init(&parser, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL) != 0)
    throw InvalidArgumentError(source + ": cannot start the CSV parser");
  const std::size_t parsed = csv_parse(&parser, text.data(), text.size(), field_callback, row_callback, &reader);
  const bool malformed = parsed != text.size() || csv_fini(&parser, field_callback, row_callback, &reader) != 0;
  const int code = csv_error(&parser);
  csv_free(&parser);
  if (!reader.error.empty()) reader.fail_now(reader.error);
  if (malformed)
    reader.fail_now("row " + std::to_string(reader.row) + ": malformed CSV (" + csv_strerror(code) + ")");
  if (reader.header.empty() || reader.target.empty()) reader.fail_now("no header row");
  const int nv = model.nv();
  const int samples = reader.row - 2;
  if (samples <= 0) reader.fail_now("no data rows after the header");

  TrajectoryCsv out;
  out.has_qdd = reader.has_qdd;
  Eigen::MatrixXd* matrices[kGroupCount] = {&out.data.q, &out.data.qd, &out.data.qdd, &out.data.tau};
  for (int g = 0; g < kGroupCount; ++g) {
    if (g == kQdd && !reader.has_qdd) continue;
    reader.values[g].resize(static_cast<std::size_t>(samples) * static_cast<std::size_t>(nv), 0.0);
    *matrices[g] = Eigen::Map<const Eigen::MatrixXd>(reader.values[g].data(), nv, samples);
  }
  if (reader.has_t) out.t = Eigen::Map<const Eigen::VectorXd>(reader.t.data(), samples);
  return out;
}

TrajectoryCsv read_trajectory_csv(const std::string& path, const Model& model) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InvalidArgumentError(path + ": cannot be read");
  std::ostringstream text;
  text << file.rdbuf();
  return parse_trajectory_csv(text.str(), path, model);
}

}  // namespace ardl::app
