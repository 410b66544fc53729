// The example driver's device (plant_node/device.hpp): the arm of udp_arm_device, reached over
// UDP on loopback. A cycle begins when the device's state datagram arrives; each cycle's
// command goes back as one datagram. States that never came are counted from the sequence
// numbers; a device silent until the kit's deadline ends the run in the safe state, named.
#pragma once

#include <cstdint>
#include <string>

#include "subtask/plant_node/device.hpp"
#include "udp_arm_protocol.h"

namespace subtask::udp_arm {

class UdpArm final : public plant_node::Device {
 public:
  // Connects to the device on 127.0.0.1:`port` and waits up to dds.peer_timeout for its first
  // state; std::runtime_error naming the port if none comes.
  UdpArm(const runtime::RunConfig& config, int port);
  ~UdpArm() override;
  UdpArm(const UdpArm&) = delete;
  UdpArm& operator=(const UdpArm&) = delete;

  std::string name() const override { return "the udp arm at 127.0.0.1:" + std::to_string(port_); }
  bool can_lockstep() const override { return false; }
  bool wait_cycle(plant_node::Clock::time_point deadline) override;
  std::string fault() const override;
  PlantStepStatus step(const VectorN& tau) override;
  PlantStepStatus step_braked() override;
  const VectorN& q() const override { return q_; }
  const VectorN& qd() const override { return qd_; }

 private:
  bool receive(plant_node::Clock::time_point deadline);  // the newest state, by the deadline
  void send(const VectorN* tau);                          // a torque, or the brake (nullptr)
  std::uint64_t missed() const;  // states that never came, from the first received on

  int port_;
  int dof_;
  int fd_ = -1;
  std::uint64_t first_ = 0, newest_ = 0, received_ = 0, sent_ = 0;  // state sequence numbers, counts
  bool braked_ = true;
  VectorN q_, qd_;
};

// The port of the device, from SUBTASK_UDP_ARM_PORT (std::runtime_error if unset or not a port).
int device_port_from_environment();

}  // namespace subtask::udp_arm
