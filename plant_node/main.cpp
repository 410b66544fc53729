// plant_node: the simulated arm on DDS, the plant node kit (plant_node.hpp) around the simulated
// arm (simulated_arm.hpp) on the engine plant.engine names. It owns the clock: it publishes
// joint_state k and applies the joint_torque of step k (lockstep), or steps on the wall clock and
// holds the last torque (realtime), publishing plant_status for every step. Its safety
// supervisor takes over when the controller falls silent or a limit is left: the plant then
// holds or brakes the arm, says so in plant_status and on stderr, and exits 3.
#include "subtask/plant_node/plant_node.hpp"
#include "subtask/plant_node/simulated_arm.hpp"

int main(int argc, char** argv) {
  return subtask::plant_node::run_plant_node(argc, argv, "plant_node",
                                             "The simulated arm on DDS; it owns the run's clock.",
                                             subtask::plant_node::simulated_arm());
}
