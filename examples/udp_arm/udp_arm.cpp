#include "udp_arm.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace subtask::udp_arm {

using plant_node::Clock;

UdpArm::UdpArm(const runtime::RunConfig& config, int port)
    : port_(port), dof_(config.model.dof), q_(config.q0), qd_(VectorN::Zero(config.model.dof)) {
  if (dof_ > UDP_ARM_MAX_JOINTS) throw std::runtime_error("the udp arm carries at most 16 joints");
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_in device{};
  device.sin_family = AF_INET;
  device.sin_port = htons(static_cast<std::uint16_t>(port));
  device.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd_ < 0 || connect(fd_, reinterpret_cast<sockaddr*>(&device), sizeof device) != 0) {
    throw std::runtime_error(name() + ": " + std::strerror(errno));
  }
  // The device sends its states to whoever commands it: brake commands until the first state.
  const auto give_up = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(config.dds.peer_timeout));
  while (true) {
    send(nullptr);
    if (receive(Clock::now() + std::chrono::milliseconds(50))) break;
    if (Clock::now() >= give_up) {
      throw std::runtime_error(name() + " sent no state within " + std::to_string(config.dds.peer_timeout) +
                               " s (is udp_arm_device running on that port?)");
    }
  }
}

UdpArm::~UdpArm() {
  if (fd_ >= 0) close(fd_);
  std::fprintf(stderr, "udp_arm_node: %llu states received, %llu never came (cycles %llu to %llu)\n",
               static_cast<unsigned long long>(received_), static_cast<unsigned long long>(missed()),
               static_cast<unsigned long long>(first_), static_cast<unsigned long long>(newest_));
}

bool UdpArm::receive(Clock::time_point deadline) {
  for (;;) {
    udp_arm_state s{};
    const ssize_t n = recv(fd_, &s, sizeof s, 0);
    if (n == static_cast<ssize_t>(sizeof s) && s.magic == UDP_ARM_STATE_MAGIC && s.joints == static_cast<std::uint32_t>(dof_)) {
      if (s.seq <= newest_) continue;  // late or repeated
      if (first_ == 0) first_ = s.seq;
      newest_ = s.seq;
      ++received_;
      braked_ = s.braked != 0;
      for (int i = 0; i < dof_; ++i) {
        q_[i] = s.q[i];
        qd_[i] = s.qd[i];
      }
      // Newer ones may be queued behind it (a late cycle): take the newest.
      pollfd more{fd_, POLLIN, 0};
      if (poll(&more, 1, 0) > 0) continue;
      return true;
    }
    if (n >= 0) continue;  // not a state of this arm: passed over
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != ECONNREFUSED) return false;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    pollfd wait{fd_, POLLIN, 0};
    poll(&wait, 1, static_cast<int>(std::min<long long>(left, 1000)) + 1);
  }
}

bool UdpArm::wait_cycle(Clock::time_point deadline) { return receive(deadline); }

std::uint64_t UdpArm::missed() const { return received_ == 0 ? 0 : newest_ - first_ + 1 - received_; }

std::string UdpArm::fault() const {
  return "its newest state was cycle " + std::to_string(newest_) + ", " + std::to_string(missed()) + " never came" +
         (braked_ ? "; it reports its brakes on" : "");
}

void UdpArm::send(const VectorN* tau) {
  udp_arm_command c{};
  c.magic = UDP_ARM_COMMAND_MAGIC;
  c.joints = static_cast<std::uint32_t>(dof_);
  c.seq = ++sent_;
  c.brake = tau == nullptr;
  for (int i = 0; tau && i < dof_; ++i) c.tau[i] = (*tau)[i];
  ::send(fd_, &c, sizeof c, 0);  // a lost datagram is the protocol's to survive: never waited for
}

PlantStepStatus UdpArm::step(const VectorN& tau) {
  send(&tau);
  return {};
}

PlantStepStatus UdpArm::step_braked() {
  send(nullptr);
  return {};
}

int device_port_from_environment() {
  const char* text = std::getenv("SUBTASK_UDP_ARM_PORT");
  char* end = nullptr;
  const long port = text ? std::strtol(text, &end, 10) : 0;
  if (!text || *end != '\0' || port < 1 || port > 65535) {
    throw std::runtime_error("SUBTASK_UDP_ARM_PORT must name the udp_arm_device's port on 127.0.0.1 (1-65535)");
  }
  return static_cast<int>(port);
}

}  // namespace subtask::udp_arm
