// The start handshake (docs/topics.md). Before step 0 every node publishes a NodeAnnounce on
// `announce`: its role and what it runs (robot digest, joint names, dt, duration, mode, config
// digest). A node announces only once its step endpoints have matched their peers from its own
// side; that is what lets the step topics be VOLATILE (topics.hpp). The plant takes the first
// controller and the first trajectory that announce, and dds.recorders recorders, checks that
// the controller and trajectory run its experiment, and publishes RunStart on `run_start`: go,
// or the reason it refuses, with the accepted nodes. Recorders only announce. The controller
// and the trajectory wait for a RunStart that accepts them and announce again, naming their
// plant; the plant starts once both have. A node of a role already taken (a second plant
// included: it sees the running nodes name another), or a refused run, ends with a message
// naming both nodes and the field that differs.
#pragma once

#include <functional>

#include <optional>
#include <string>

#include "subtask/dds/endpoint.hpp"
#include "subtask/msg/subtaskPubSubTypes.h"
#include "subtask/runtime/run_config.hpp"

namespace subtask::dds {

enum class Role { plant, controller, trajectory, recorder };
// "plant", "controller", ...: the role's name in the topic table (topics.hpp) and the handshake.
const char* role_name(Role role);

// This process's name in the handshake as `role`: "controller_node[PID@HOST]".
std::string node_name(Role role);
// What a node of `role` announces about `config`'s experiment, as `node`.
msg::NodeAnnounce announcement(const runtime::RunConfig& config, Role role, const std::string& node);

class Handshake {
 public:
  // Takes part as `role` in `config`'s experiment (the node's own name is made here).
  Handshake(Participant& participant, const runtime::RunConfig& config, Role role);

  // Call once the node's step endpoints have matched their peers. Announces; then the plant
  // waits for one controller, one trajectory and dds.recorders recorders (within
  // dds.peer_timeout), checks them and publishes RunStart; the controller and trajectory wait
  // for the plant's RunStart; a recorder returns at once. Throws NodeError for a refused run or a
  // mismatch, PeersNotFound for a timeout; false if a stop was requested. A controller or
  // trajectory calls `on_accepted` once the plant has accepted it, before it confirms: the plant
  // steps only after that (the trajectory publishes its first set points there).
  bool start(const std::function<void()>& on_accepted = {});

  const std::string& node_name() const { return name_; }

 private:
  bool start_as_plant();
  bool start_as_peer(const std::function<void()>& accepted);
  // Throws NodeError if `a` shows another plant in this session (its own announcement, or a
  // node that names it as its plant).
  void refuse_if_other_plant(const msg::NodeAnnounce& a) const;
  // The plant's next announcement, checked by refuse_if_other_plant(); PeersNotFound naming
  // `waiting_for` at the deadline; false if a stop was requested.
  bool next_announcement(msg::NodeAnnounce& a, Clock::time_point deadline, const std::string& waiting_for);

  const runtime::RunConfig& config_;
  Role role_;
  std::string name_;
  Writer<msg::NodeAnnounce, msg::NodeAnnouncePubSubType> announce_;
  // The plant reads the announcements and writes RunStart; controller and trajectory read it.
  std::optional<Reader<msg::NodeAnnounce, msg::NodeAnnouncePubSubType>> announcements_;
  std::optional<Writer<msg::RunStart, msg::RunStartPubSubType>> start_out_;
  std::optional<Reader<msg::RunStart, msg::RunStartPubSubType>> start_in_;
};

}  // namespace subtask::dds
