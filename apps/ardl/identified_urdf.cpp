#include "identified_urdf.hpp"

#include <cstdio>
#include <map>

#include <tinyxml2.h>

#include "ardl/core/errors.hpp"
#include "ardl/model/inertial_parameters.hpp"

namespace ardl::app {

namespace {

/// %.17g: the double reads back exactly.
std::string exact(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x == 0.0 ? 0.0 : x);
  return text;
}

std::string triple(const Eigen::Vector3d& v) { return exact(v.x()) + " " + exact(v.y()) + " " + exact(v.z()); }

tinyxml2::XMLElement* child(tinyxml2::XMLElement* parent, const char* name) {
  tinyxml2::XMLElement* e = parent->FirstChildElement(name);
  if (!e) e = parent->InsertNewChildElement(name);
  return e;
}

void write_inertial(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* link, const RigidBodyInertia& b) {
  if (tinyxml2::XMLElement* old = link->FirstChildElement("inertial")) link->DeleteChild(old);
  tinyxml2::XMLElement* inertial = doc.NewElement("inertial");
  link->InsertFirstChild(inertial);
  tinyxml2::XMLElement* origin = inertial->InsertNewChildElement("origin");
  origin->SetAttribute("xyz", triple(b.com).c_str());
  origin->SetAttribute("rpy", "0 0 0");
  inertial->InsertNewChildElement("mass")->SetAttribute("value", exact(b.mass).c_str());
  tinyxml2::XMLElement* inertia = inertial->InsertNewChildElement("inertia");
  const Eigen::Matrix3d& I = b.inertia_com;
  inertia->SetAttribute("ixx", exact(I(0, 0)).c_str());
  inertia->SetAttribute("ixy", exact(I(0, 1)).c_str());
  inertia->SetAttribute("ixz", exact(I(0, 2)).c_str());
  inertia->SetAttribute("iyy", exact(I(1, 1)).c_str());
  inertia->SetAttribute("iyz", exact(I(1, 2)).c_str());
  inertia->SetAttribute("izz", exact(I(2, 2)).c_str());
}

}  // namespace

std::string urdf_with_parameters(const std::string& urdf_path, const Model& model,
                                 const ParameterLayout& layout, const Eigen::VectorXd& theta) {
  if (theta.size() != layout.size())
    throw DimensionError("urdf_with_parameters(): theta has " + std::to_string(theta.size()) +
                         " entries, the layout " + std::to_string(layout.size()));
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(urdf_path.c_str()) != tinyxml2::XML_SUCCESS)
    throw InvalidArgumentError(urdf_path + ": cannot be parsed (" + std::string(doc.ErrorStr()) + ")");
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw InvalidArgumentError(urdf_path + ": no <robot> element");
  std::map<std::string, tinyxml2::XMLElement*> links, joints;
  for (auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link"))
    if (const char* name = e->Attribute("name")) links[name] = e;
  for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"))
    if (const char* name = e->Attribute("name")) joints[name] = e;
  auto find = [&](std::map<std::string, tinyxml2::XMLElement*>& in, const std::string& name, const char* what) {
    const auto it = in.find(name);
    if (it == in.end())
      throw InvalidArgumentError(urdf_path + ": no " + what + " '" + name + "' (the model was loaded from another file)");
    return it->second;
  };
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& body = model.body(i);
    const Vector10d pi = theta.segment<10>(10 * i);
    if (!(pi[0] > 0.0))
      throw PhysicalConsistencyError("urdf_with_parameters(): body '" + body.name + "' has mass " +
                                     exact(pi[0]) + ", a URDF inertial needs a positive mass");
    write_inertial(doc, find(links, body.name, "link"), inertia_from_parameters(pi));
    const JointModel& J = model.joint_model(i);
    const int fv = layout.joint_column(J.idx_v(), "Fv"), fc = layout.joint_column(J.idx_v(), "Fc");
    if ((fv >= 0 || fc >= 0) && J.nv() > 1)
      throw ModelError("urdf_with_parameters(): joint '" + body.joint_name + "' has " + std::to_string(J.nv()) +
                       " velocity coordinates with a friction column each; a URDF joint has one damping and "
                       "one friction");
    if (fv >= 0 || fc >= 0) {
      tinyxml2::XMLElement* dynamics = child(find(joints, body.joint_name, "joint"), "dynamics");
      if (fv >= 0) dynamics->SetAttribute("damping", exact(theta[fv]).c_str());
      if (fc >= 0) dynamics->SetAttribute("friction", exact(theta[fc]).c_str());
    }
  }
  // Links fixed to a moving body: their mass is in the body's parameters now.
  for (const Frame& frame : model.frames()) {
    if (frame.body < 0 || frame.name == model.body(frame.body).name) continue;
    if (const auto it = links.find(frame.name); it != links.end())
      if (tinyxml2::XMLElement* old = it->second->FirstChildElement("inertial")) it->second->DeleteChild(old);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace ardl::app
