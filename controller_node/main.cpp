// controller_node: the general subtask controller on DDS, the controller node kit
// (controller_node.hpp) around the config's controller. A run whose set points stopped coming in
// realtime exits 3: the controller held the arm.
#include "subtask/controller_node/controller_node.hpp"

int main(int argc, char** argv) {
  return subtask::controller_node::run_controller_node(argc, argv, "controller_node",
                                                       "The general subtask controller on DDS.",
                                                       subtask::controller_node::subtask_controller_law);
}
