#include "subtask/plant_engine.hpp"

#include <map>
#include <stdexcept>

namespace subtask {
namespace {

// Constructed on first use: registrations run in static initialisation, in any order.
std::map<std::string, PlantMaker>& engines() {
  static std::map<std::string, PlantMaker> registry;
  return registry;
}

const PlantEngineRegistration core_engine{
    "core", [](const RobotModel& m, const PlantParams& p) { return std::make_unique<CorePlant>(m, p); }};

}  // namespace

PlantEngineRegistration::PlantEngineRegistration(const std::string& name, PlantMaker make) {
  if (!engines().emplace(name, std::move(make)).second) {
    throw std::logic_error("two plant engines are called '" + name + "'");
  }
}

std::unique_ptr<Plant> make_plant(const RobotModel& model, const PlantParams& params) {
  const auto it = engines().find(params.engine);
  if (it != engines().end()) return it->second(model, params);
  std::string names;
  for (const std::string& n : plant_engine_names()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("plant engine '" + params.engine + "' is not in this program (it has " + names + ")");
}

std::vector<std::string> plant_engine_names() {
  std::vector<std::string> names;
  for (const auto& [name, make] : engines()) names.push_back(name);
  return names;
}

}  // namespace subtask
