#include "subtask/urdf_edit.hpp"

#include <tinyxml2.h>

#include <cstdio>
#include <cstring>

namespace subtask {
namespace {

std::string text(double v) {
  char out[32];
  std::snprintf(out, sizeof out, "%.17g", v);
  return out;
}

tinyxml2::XMLElement* find_link(tinyxml2::XMLElement* robot, const std::string& name) {
  for (tinyxml2::XMLElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const char* n = link->Attribute("name");
    if (n != nullptr && name == n) return link;
  }
  return nullptr;
}

// Multiplies the number in `attribute` of `element` (absent: nothing) by `factor`.
void scale(tinyxml2::XMLElement* element, const char* attribute, double factor) {
  if (element == nullptr || element->Attribute(attribute) == nullptr) return;
  element->SetAttribute(attribute, text(element->DoubleAttribute(attribute) * factor).c_str());
}

}  // namespace

std::string edited_urdf(const std::string& urdf, const std::string& source,
                        const std::vector<std::pair<std::string, double>>& scales, const std::string& carrier,
                        const Payload& payload) {
  const auto fail = [&](const std::string& what) { throw ModelError(source + ": " + what); };
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdf.data(), urdf.size()) != tinyxml2::XML_SUCCESS) fail(std::string("not XML: ") + doc.ErrorStr());
  tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::strcmp(robot->Name(), "robot") != 0) fail("not a URDF (its root element is not <robot>)");
  for (const auto& [name, factor] : scales) {
    tinyxml2::XMLElement* link = find_link(robot, name);
    if (link == nullptr) fail("no link '" + name + "' to scale");
    tinyxml2::XMLElement* inertial = link->FirstChildElement("inertial");
    if (inertial == nullptr) continue;
    scale(inertial->FirstChildElement("mass"), "value", factor);
    for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) scale(inertial->FirstChildElement("inertia"), a, factor);
  }
  if (payload.mass > 0.0) {
    if (find_link(robot, carrier) == nullptr) fail("no link '" + carrier + "' to carry the payload");
    if (find_link(robot, kPayloadLink) != nullptr) fail(std::string("already has a link '") + kPayloadLink + "'");
    tinyxml2::XMLElement* link = robot->InsertNewChildElement("link");
    link->SetAttribute("name", kPayloadLink);
    tinyxml2::XMLElement* inertial = link->InsertNewChildElement("inertial");
    const Vector3& c = payload.p_LC;
    inertial->InsertNewChildElement("origin")->SetAttribute("xyz", (text(c.x()) + " " + text(c.y()) + " " + text(c.z())).c_str());
    inertial->InsertNewChildElement("mass")->SetAttribute("value", text(payload.mass).c_str());
    tinyxml2::XMLElement* inertia = inertial->InsertNewChildElement("inertia");
    const Matrix3& I = payload.I_C;
    const std::pair<const char*, double> entries[] = {{"ixx", I(0, 0)}, {"ixy", I(0, 1)}, {"ixz", I(0, 2)},
                                                       {"iyy", I(1, 1)}, {"iyz", I(1, 2)}, {"izz", I(2, 2)}};
    for (const auto& [a, v] : entries) inertia->SetAttribute(a, text(v).c_str());
    tinyxml2::XMLElement* joint = robot->InsertNewChildElement("joint");
    joint->SetAttribute("name", (std::string(kPayloadLink) + "_joint").c_str());
    joint->SetAttribute("type", "fixed");
    joint->InsertNewChildElement("parent")->SetAttribute("link", carrier.c_str());
    joint->InsertNewChildElement("child")->SetAttribute("link", kPayloadLink);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace subtask
