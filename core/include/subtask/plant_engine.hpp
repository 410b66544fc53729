// Plant engines by name (plant.engine): the forward dynamics a simulated arm is stepped with.
// Each engine registers itself where it is defined, with a PlantEngineRegistration at namespace
// scope; the core's own engine, "core", is always there. A program has the engines it links:
// in CMake, subtask::plant_engines links every engine of the build whole, so that the linker
// drops no registration (docs/drivers.md, "Another engine for the simulated arm").
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "subtask/plant.hpp"

namespace subtask {

using PlantMaker = std::function<std::unique_ptr<Plant>(const RobotModel& model, const PlantParams& params)>;

// Registers `make` as the engine `name` during static initialisation. Two engines of one name
// are a build error: std::logic_error, which ends the program before main.
class PlantEngineRegistration {
 public:
  PlantEngineRegistration(const std::string& name, PlantMaker make);
};

// The plant of params.engine; std::invalid_argument naming the engines this program has for a
// name it lacks (the config reader knows every name the project has: docs/configuration.md).
std::unique_ptr<Plant> make_plant(const RobotModel& model, const PlantParams& params);

// The engines this program has, in name order.
std::vector<std::string> plant_engine_names();

}  // namespace subtask
