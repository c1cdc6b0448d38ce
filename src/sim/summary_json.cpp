#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ardl/core/errors.hpp"
#include "ardl/sim/summary.hpp"
#include "csv_writer.hpp"

namespace ardl::sim {
namespace {

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[40];
  return std::string(buf, static_cast<std::size_t>(detail::format_number(buf, x)));
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string array(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + number(v[i]);
  return out + "]";
}

std::string array(const std::vector<std::string>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + quoted(v[i]);
  return out + "]";
}

void write_phase(std::ostream& os, const PhaseSummary& p, const char* pad) {
  os << pad << "{\n";
  const std::string in = std::string(pad) + "  ";
  os << in << "\"name\": " << quoted(p.name) << ",\n"
     << in << "\"start\": " << number(p.start) << ",\n"
     << in << "\"end\": " << number(p.end) << ",\n"
     << in << "\"completed\": " << (p.completed ? "true" : "false") << ",\n"
     << in << "\"rows\": " << p.rows << ",\n"
     << in << "\"rms_position_error\": " << array(p.rms_position_error) << ",\n"
     << in << "\"max_position_error\": " << array(p.max_position_error) << ",\n"
     << in << "\"rms_velocity_error\": " << array(p.rms_velocity_error) << ",\n"
     << in << "\"max_velocity_error\": " << array(p.max_velocity_error) << ",\n"
     << in << "\"rms_feedback\": " << array(p.rms_feedback) << ",\n"
     << in << "\"rms_feedforward\": " << array(p.rms_feedforward) << ",\n"
     << in << "\"all\": {\"rms_position_error\": " << number(p.rms_position_error_all)
     << ", \"max_position_error\": " << number(p.max_position_error_all)
     << ", \"rms_velocity_error\": " << number(p.rms_velocity_error_all)
     << ", \"max_velocity_error\": " << number(p.max_velocity_error_all)
     << ", \"rms_feedback\": " << number(p.rms_feedback_all)
     << ", \"rms_feedforward\": " << number(p.rms_feedforward_all) << "},\n"
     << in << "\"parameter_error\": " << number(p.parameter_error) << "\n"
     << pad << "}";
}

void write_run(std::ostream& os, const RunSummary& r) {
  const char* in = "      ";
  os << "    {\n"
     << in << "\"name\": " << quoted(r.name) << ",\n"
     << in << "\"controller\": " << quoted(r.controller) << ",\n"
     << in << "\"status\": " << quoted(r.status) << ",\n"
     << in << "\"completed\": " << (r.completed ? "true" : "false") << ",\n"
     << in << "\"simulated_time\": " << number(r.simulated_time) << ",\n"
     << in << "\"control_rate_hz\": " << number(r.control_rate_hz) << ",\n"
     << in << "\"log_rate_hz\": " << number(r.log_rate_hz) << ",\n"
     << in << "\"joints\": " << array(r.joints) << ",\n"
     << in << "\"csv\": " << quoted(r.csv_path) << ",\n"
     << in << "\"parameters_csv\": " << quoted(r.parameters_path) << ",\n"
     << in << "\"timing\": {\"simulation_s\": " << number(r.timing.simulation)
     << ", \"controller_s\": " << number(r.timing.controller)
     << ", \"logging_s\": " << number(r.timing.logging) << ", \"total_s\": " << number(r.timing.total)
     << ", \"real_time_factor\": " << number(r.timing.real_time_factor) << "},\n"
     << in << "\"phases\": [";
  for (std::size_t i = 0; i < r.phases.size(); ++i) {
    os << (i ? ",\n" : "\n");
    write_phase(os, r.phases[i], "        ");
  }
  os << (r.phases.empty() ? "]\n" : "\n      ]\n") << "    }";
}

}  // namespace

void write_summary_json(const std::string& path, const std::vector<RunSummary>& runs) {
  std::ostringstream os;
  os << "{\n  \"runs\": [";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    os << (i ? ",\n" : "\n");
    write_run(os, runs[i]);
  }
  os << (runs.empty() ? "]\n}\n" : "\n  ]\n}\n");
  std::ofstream file(path);
  file << os.str();
  file.flush();
  if (!file) throw Error("cannot write " + path);
}

}  // namespace ardl::sim
