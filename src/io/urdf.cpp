#include "ardl/io/urdf.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "ardl/core/errors.hpp"
#include "ardl/model/model_builder.hpp"

namespace ardl::io {

namespace {

/// Collects console_bridge messages (urdfdom's only error channel) while it is installed.
/// urdfdom logs an error and still returns a model for some malformed values (a non-numeric or
/// NaN mass or inertia entry, a malformed inertial origin: the inertial is zeroed), so errors are
/// kept apart from warnings: any error refuses the file.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors += (errors.empty() ? "" : "; ") + text;
    else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      warnings += (warnings.empty() ? "" : "; ") + text;
  }
  std::string errors, warnings;
};

std::mutex& parser_mutex() {
  static std::mutex m;
  return m;
}

Eigen::Matrix3d rotation_of(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

Pose pose_of(const urdf::Pose& p) {
  return {rotation_of(p.rotation), Eigen::Vector3d(p.position.x, p.position.y, p.position.z)};
}

/// Declaration order and line numbers of the <link> and <joint> elements, and the links each
/// joint connects (empty where the attribute is missing: urdfdom reports that).
struct Elements {
  std::vector<std::pair<std::string, int>> links, joints;
  std::map<std::string, std::string> joint_type_text;
  std::vector<std::pair<std::string, std::string>> joint_parent_child;  // per joint, in order
};

std::string link_attribute(const tinyxml2::XMLElement* joint, const char* element) {
  const tinyxml2::XMLElement* e = joint->FirstChildElement(element);
  const char* link = e ? e->Attribute("link") : nullptr;
  return link ? link : "";
}

/// The joints must form a tree: no joint from a link to itself, no link that is the child of
/// two joints, no cycle. Checked before urdfdom, whose link graph keeps such files in reference
/// cycles (their memory is never freed), and with the joint's line.
void check_tree(const Elements& e, const std::string& file) {
  std::map<std::string, std::size_t> parent_joint_of;  // child link -> joint index
  for (std::size_t j = 0; j < e.joints.size(); ++j) {
    const auto& [parent, child] = e.joint_parent_child[j];
    const auto& [name, line] = e.joints[j];
    if (parent.empty() || child.empty()) continue;
    if (parent == child)
      throw ModelError("joint connects link '" + child + "' to itself", file, "joint '" + name + "'", line);
    const auto [it, inserted] = parent_joint_of.emplace(child, j);
    if (!inserted)
      throw ModelError("link '" + child + "' is the child of two joints, '" + e.joints[it->second].first +
                           "' (line " + std::to_string(e.joints[it->second].second) + ") and this one",
                       file, "joint '" + name + "'", line);
  }
  // Each link has at most one parent joint now: walking up from any link either ends at a
  // root or comes back to where it started.
  for (const auto& [start, joint] : parent_joint_of) {
    std::string link = start;
    for (std::size_t steps = 0; steps <= parent_joint_of.size(); ++steps) {
      const auto up = parent_joint_of.find(link);
      if (up == parent_joint_of.end()) break;
      link = e.joint_parent_child[up->second].first;
      if (link == start)
        throw ModelError("the joints form a cycle through link '" + start + "'", file,
                         "joint '" + e.joints[joint].first + "'", e.joints[joint].second);
    }
  }
}

/// Offset of the first byte of `text` that does not belong to a well-formed UTF-8 sequence (a
/// lead byte followed by the continuation bytes it announces), or npos. urdfdom parses with
/// TinyXML, which skips the bytes a lead byte announces whatever they are: on such input it
/// reads another element tree than the one checked here (a '<' or a '"' swallowed).
std::size_t invalid_utf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead < 0x80 ? 1 : lead >= 0xC2 && lead <= 0xDF ? 2
                               : lead >= 0xE0 && lead <= 0xEF               ? 3
                               : lead >= 0xF0 && lead <= 0xF4               ? 4
                                                                            : 0;
    if (length == 0 || i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k)
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return i;
    i += length;
  }
  return std::string::npos;
}

/// True unless the XML declaration names an encoding other than UTF-8 (TinyXML then reads
/// byte by byte, as tinyxml2 does).
bool read_as_utf8(const std::string& xml) {
  if (xml.rfind("<?xml", 0) != 0) return true;
  const std::string declaration = xml.substr(0, xml.find("?>"));
  const std::size_t at = declaration.find("encoding");
  if (at == std::string::npos) return true;
  const std::size_t quote = declaration.find_first_of("\"'", at);
  if (quote == std::string::npos) return true;
  std::string value;
  for (std::size_t i = quote + 1; i < declaration.size(); ++i) {
    const char c = declaration[i];
    if (c == '"' || c == '\'') break;
    value += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return value == "utf-8" || value == "utf8";
}

Elements scan(const tinyxml2::XMLDocument& doc) {
  Elements e;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) return e;
  for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    e.links.emplace_back(l->Attribute("name") ? l->Attribute("name") : "", l->GetLineNum());
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "";
    e.joints.emplace_back(name, j->GetLineNum());
    e.joint_type_text[name] = j->Attribute("type") ? j->Attribute("type") : "";
    e.joint_parent_child.emplace_back(link_attribute(j, "parent"), link_attribute(j, "child"));
  }
  return e;
}

JointType joint_type_of(const urdf::Joint& j, const std::string& type_text, const std::string& file,
                        int line) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE: return JointType::Revolute;
    case urdf::Joint::CONTINUOUS: return JointType::Continuous;
    case urdf::Joint::PRISMATIC: return JointType::Prismatic;
    case urdf::Joint::FIXED: return JointType::Fixed;
    case urdf::Joint::FLOATING: return JointType::Floating;
    default:
      throw ModelError("joint type '" + type_text +
                           "' is not supported (supported: revolute, continuous, prismatic, fixed, "
                           "floating)",
                       file, "joint '" + j.name + "'", line);
  }
}

}  // namespace

Model load_urdf_string(const std::string& xml, const std::string& file,
                       const ModelCheckOptions& options) {
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ModelError("the file is empty: no <robot> element", file);
  if (read_as_utf8(xml))
    if (const std::size_t bad = invalid_utf8(xml); bad != std::string::npos) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(xml[bad]));
      throw ModelError(std::string("malformed XML: byte ") + byte +
                           " is not valid UTF-8 (declare another encoding in <?xml ... ?> if the file uses one)",
                       file, "", 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(bad), '\n')));
    }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw ModelError(std::string("malformed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "parse error"),
                     file, "", doc.ErrorLineNum() > 0 ? doc.ErrorLineNum() : -1);
  if (!doc.FirstChildElement("robot"))
    throw ModelError("no <robot> element: not a URDF file", file, "robot");
  const Elements elements = scan(doc);
  check_tree(elements, file);

  urdf::ModelInterfaceSharedPtr urdf_model;
  CapturedLog log;
  {
    std::lock_guard<std::mutex> lock(parser_mutex());
    console_bridge::useOutputHandler(&log);
    try {
      urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      log.errors += (log.errors.empty() ? "" : "; ") + std::string(e.what());
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!urdf_model || !log.errors.empty()) {
    std::string messages = log.errors.empty() ? std::string("no message") : log.errors;
    if (!log.warnings.empty()) messages += " (warnings: " + log.warnings + ")";
    throw ModelError("urdfdom could not parse the model: " + messages, file, "robot");
  }

  ModelBuilder builder(urdf_model->getName(), file);
  for (const auto& [name, line] : elements.links) {
    auto link = urdf_model->getLink(name);
    if (!link) continue;
    LinkSpec spec;
    spec.name = name;
    spec.line = line;
    if (link->inertial) {
      const urdf::Inertial& in = *link->inertial;
      spec.has_inertia = true;
      spec.inertia.mass = in.mass;
      spec.inertia.com = {in.origin.position.x, in.origin.position.y, in.origin.position.z};
      spec.inertia.inertia_com << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      spec.inertia_rotation = rotation_of(in.origin.rotation);
    }
    builder.add_link(spec);
  }
  for (const auto& [name, line] : elements.joints) {
    auto joint = urdf_model->getJoint(name);
    if (!joint) continue;
    JointSpec spec;
    spec.name = name;
    spec.line = line;
    spec.type = joint_type_of(*joint, elements.joint_type_text.at(name), file, line);
    spec.parent = joint->parent_link_name;
    spec.child = joint->child_link_name;
    spec.origin = pose_of(joint->parent_to_joint_origin_transform);
    spec.axis = {joint->axis.x, joint->axis.y, joint->axis.z};
    if (joint->limits) {
      if (spec.type != JointType::Continuous) {
        spec.limits.lower = joint->limits->lower;
        spec.limits.upper = joint->limits->upper;
      }
      if (joint->limits->velocity > 0) spec.limits.velocity = joint->limits->velocity;
      if (joint->limits->effort > 0) spec.limits.effort = joint->limits->effort;
    }
    if (joint->dynamics) spec.dynamics = {joint->dynamics->damping, joint->dynamics->friction, 0.0};
    if (joint->mimic)
      spec.mimic = JointMimic{joint->mimic->joint_name, joint->mimic->multiplier, joint->mimic->offset};
    builder.add_joint(spec);
  }
  return builder.build(options);
}

Model load_urdf(const std::string& path, const ModelCheckOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError("cannot open the file", path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return load_urdf_string(buffer.str(), path, options);
}

}  // namespace ardl::io
