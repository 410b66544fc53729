// trajectory_node: streams the config's closed curve on DDS, the trajectory node kit
// (trajectory_node.hpp) around it.
#include "subtask/trajectory_node/trajectory_node.hpp"

int main(int argc, char** argv) {
  return subtask::trajectory_node::run_trajectory_node(argc, argv, "trajectory_node",
                                                       "Streams the desired end-effector trajectory on DDS.",
                                                       subtask::trajectory_node::closed_curve());
}
