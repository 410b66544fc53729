// The example arm's wire protocol: one UDP datagram each way per cycle, on loopback, in host byte
// order (the device and its driver share a host). The device sends a StateDatagram every cycle
// to the address its newest CommandDatagram came from; the driver sends a CommandDatagram each
// cycle. Sequence numbers count from 1; a gap is a lost datagram.
#pragma once

#include <cstdint>

namespace subtask::udp_arm {

inline constexpr std::uint32_t kStateMagic = 0x53544154;    // "STAT"
inline constexpr std::uint32_t kCommandMagic = 0x434d4e44;  // "CMND"
inline constexpr int kMaxJoints = 16;

struct StateDatagram {
  std::uint32_t magic = kStateMagic;
  std::uint32_t joints = 0;
  std::uint64_t seq = 0;       // the device's cycle
  std::uint32_t braked = 0;    // 1: the brakes hold every joint (before the first command, or
                               // after the device stopped on its own)
  std::uint32_t reserved = 0;
  double q[kMaxJoints] = {};   // [rad]
  double qd[kMaxJoints] = {};  // [rad/s]
};

struct CommandDatagram {
  std::uint32_t magic = kCommandMagic;
  std::uint32_t joints = 0;
  std::uint64_t seq = 0;        // the driver's count
  std::uint32_t brake = 0;      // 1: lock every joint (tau is not used)
  std::uint32_t reserved = 0;
  double tau[kMaxJoints] = {};  // [N m]
};

}  // namespace subtask::udp_arm
